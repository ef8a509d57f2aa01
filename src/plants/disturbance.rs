//! External disturbance torques d(t, x) of Eq. (1).

use crate::error::{ParamError, check};
use crate::scalar::Real;
use crate::state::JointState;
use nalgebra::SVector;

/// An external disturbance torque d(t, x) acting on the joints (Eq. 1).
pub trait Disturbance<T: Real, const N: usize> {
    /// The torque d at time `t` and state `x`.
    fn torque(&self, t: T, x: &JointState<T, N>) -> SVector<T, N>;
}

/// d = 0.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct NoDisturbance;

impl<T: Real, const N: usize> Disturbance<T, N> for NoDisturbance {
    fn torque(&self, _t: T, _x: &JointState<T, N>) -> SVector<T, N> {
        SVector::zeros()
    }
}

/// A constant torque d = d0.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct ConstantDisturbance<T: Real, const N: usize>(pub SVector<T, N>);

impl<T: Real, const N: usize> Disturbance<T, N> for ConstantDisturbance<T, N> {
    fn torque(&self, _t: T, _x: &JointState<T, N>) -> SVector<T, N> {
        self.0
    }
}

/// dᵢ(t) = aᵢ sin(ωᵢ t + φᵢ) per joint.
///
/// The paper's d = [18 cos(πt), 10 sin(πt)]ᵀ (§5) is a = (18, 10), ω = (π, π),
/// φ = (π/2, 0); see [`SinusoidalDisturbance::paper`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SinusoidFields<T, N>",
        into = "SinusoidFields<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SinusoidalDisturbance<T: Real, const N: usize> {
    /// Amplitudes aᵢ (N·m).
    pub amplitude: SVector<T, N>,
    /// Angular frequencies ωᵢ (rad/s).
    pub omega: SVector<T, N>,
    /// Phases φᵢ (rad).
    pub phase: SVector<T, N>,
}

impl<T: Real, const N: usize> SinusoidalDisturbance<T, N> {
    /// A validated sinusoidal disturbance (all entries finite).
    pub fn new(
        amplitude: SVector<T, N>,
        omega: SVector<T, N>,
        phase: SVector<T, N>,
    ) -> Result<Self, ParamError> {
        check::all_finite("amplitude", &amplitude)?;
        check::all_finite("omega", &omega)?;
        check::all_finite("phase", &phase)?;
        Ok(Self {
            amplitude,
            omega,
            phase,
        })
    }

    /// The bound sup‖d‖∞ = maxᵢ |aᵢ|.
    pub fn bound(&self) -> T {
        self.amplitude.amax()
    }
}

/// The serialised form of a [`SinusoidalDisturbance`], validated by its `new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SinusoidFields<T: Real, const N: usize> {
    /// Amplitudes aᵢ.
    pub amplitude: SVector<T, N>,
    /// Angular frequencies ωᵢ.
    pub omega: SVector<T, N>,
    /// Phases φᵢ.
    pub phase: SVector<T, N>,
}

impl<T: Real, const N: usize> TryFrom<SinusoidFields<T, N>> for SinusoidalDisturbance<T, N> {
    type Error = ParamError;
    fn try_from(f: SinusoidFields<T, N>) -> Result<Self, ParamError> {
        Self::new(f.amplitude, f.omega, f.phase)
    }
}

impl<T: Real, const N: usize> From<SinusoidalDisturbance<T, N>> for SinusoidFields<T, N> {
    fn from(d: SinusoidalDisturbance<T, N>) -> Self {
        Self {
            amplitude: d.amplitude,
            omega: d.omega,
            phase: d.phase,
        }
    }
}

impl<T: Real> SinusoidalDisturbance<T, 2> {
    /// The paper's d = [18 cos(πt), 10 sin(πt)]ᵀ (§5).
    pub fn paper() -> Self {
        let pi = T::pi();
        Self {
            amplitude: SVector::<T, 2>::new(crate::scalar::lit(18.0), crate::scalar::lit(10.0)),
            omega: SVector::<T, 2>::new(pi, pi),
            phase: SVector::<T, 2>::new(T::frac_pi_2(), T::zero()),
        }
    }
}

impl<T: Real, const N: usize> Disturbance<T, N> for SinusoidalDisturbance<T, N> {
    fn torque(&self, t: T, _x: &JointState<T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| self.amplitude[i] * (self.omega[i] * t + self.phase[i]).sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// dᵢ = aᵢ sin(ωᵢ t + φᵢ) by hand, at frequencies and phases where ω t + φ differs from
    /// ω + t + φ and from ω t · φ.
    #[test]
    fn the_sinusoid_by_hand() {
        let d = SinusoidalDisturbance::new(
            SVector::from([2.0, 3.0]),
            SVector::from([4.0, 0.5]),
            SVector::from([0.25, -1.0]),
        )
        .unwrap();
        let x = JointState::new(SVector::zeros(), SVector::zeros());
        let want = [2.0 * 2.25f64.sin(), 3.0 * (-0.75f64).sin()];
        assert_eq!(d.torque(0.5, &x), SVector::from(want));
        // The article's d = [18 cos πt, 10 sin πt] at t = 1/3: [9, 5√3].
        let paper = SinusoidalDisturbance::<f64, 2>::paper().torque(1.0 / 3.0, &x);
        assert!((paper - SVector::from([9.0, 5.0 * 3f64.sqrt()])).amax() < 1e-12);
    }
}
