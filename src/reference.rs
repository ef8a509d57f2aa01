//! Desired trajectories q_d(t) with analytic derivatives.

use crate::error::{ParamError, check};
use crate::scalar::Real;
use crate::state::DesiredState;
use nalgebra::{SMatrix, SVector};

/// A desired joint trajectory: q_d(t), q̇_d(t), q̈_d(t).
pub trait Reference<T: Real, const N: usize> {
    /// The desired state at time `t`.
    fn desired(&self, t: T) -> DesiredState<T, N>;
}

impl<T: Real, const N: usize, R: Reference<T, N> + ?Sized> Reference<T, N> for &R {
    fn desired(&self, t: T) -> DesiredState<T, N> {
        (**self).desired(t)
    }
}

/// q_d,i(t) = aᵢ + Σₖ bᵢₖ e^{−λₖ t}: a constant plus K decaying exponentials.
///
/// The paper's q_d = [1.25 − 1.4e^{−t} + 0.35e^{−4t}, 1.25 + e^{−t} − 0.25e^{−4t}]ᵀ (§5)
/// is [`ExponentialTrajectory::paper`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "ExponentialFields<T, N, K>",
        into = "ExponentialFields<T, N, K>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ExponentialTrajectory<T: Real, const N: usize, const K: usize> {
    offset: SVector<T, N>,
    coefficients: SMatrix<T, N, K>,
    rates: SVector<T, K>,
}

impl<T: Real, const N: usize, const K: usize> ExponentialTrajectory<T, N, K> {
    /// Offsets a, coefficients b (N×K) and decay rates λ (all finite).
    pub fn new(
        offset: SVector<T, N>,
        coefficients: SMatrix<T, N, K>,
        rates: SVector<T, K>,
    ) -> Result<Self, ParamError> {
        check::all_finite("offset", &offset)?;
        coefficients
            .iter()
            .try_for_each(|&x| check::finite("coefficient", x).map(|_| ()))?;
        check::all_finite("rate", &rates)?;
        Ok(Self {
            offset,
            coefficients,
            rates,
        })
    }
}

/// The serialised form of an [`ExponentialTrajectory`], validated by its `new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct ExponentialFields<T: Real, const N: usize, const K: usize> {
    /// Offsets a.
    pub offset: SVector<T, N>,
    /// Coefficients b (N×K).
    pub coefficients: SMatrix<T, N, K>,
    /// Decay rates λ.
    pub rates: SVector<T, K>,
}

impl<T: Real, const N: usize, const K: usize> TryFrom<ExponentialFields<T, N, K>>
    for ExponentialTrajectory<T, N, K>
{
    type Error = ParamError;
    fn try_from(f: ExponentialFields<T, N, K>) -> Result<Self, ParamError> {
        Self::new(f.offset, f.coefficients, f.rates)
    }
}

impl<T: Real, const N: usize, const K: usize> From<ExponentialTrajectory<T, N, K>>
    for ExponentialFields<T, N, K>
{
    fn from(r: ExponentialTrajectory<T, N, K>) -> Self {
        Self {
            offset: r.offset,
            coefficients: r.coefficients,
            rates: r.rates,
        }
    }
}

impl<T: Real> ExponentialTrajectory<T, 2, 2> {
    /// The article's desired trajectory (§5).
    pub fn paper() -> Self {
        let l = crate::scalar::lit::<T>;
        Self {
            offset: SVector::<T, 2>::new(l(1.25), l(1.25)),
            coefficients: SMatrix::<T, 2, 2>::new(l(-1.4), l(0.35), l(1.0), l(-0.25)),
            rates: SVector::<T, 2>::new(l(1.0), l(4.0)),
        }
    }
}

impl<T: Real, const N: usize, const K: usize> Reference<T, N> for ExponentialTrajectory<T, N, K> {
    fn desired(&self, t: T) -> DesiredState<T, N> {
        let e = self.rates.map(|l| (-l * t).exp());
        let l = self.rates;
        let de = -l.component_mul(&e);
        let dde = l.component_mul(&l).component_mul(&e);
        DesiredState {
            q: self.offset + self.coefficients * e,
            qd: self.coefficients * de,
            qdd: self.coefficients * dde,
        }
    }
}

/// q_d,i(t) = cᵢ + aᵢ sin(ωᵢ t + φᵢ): a smooth periodic joint-space trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SinusoidalTrajectoryFields<T, N>",
        into = "SinusoidalTrajectoryFields<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SinusoidalTrajectory<T: Real, const N: usize> {
    /// Centres cᵢ.
    pub center: SVector<T, N>,
    /// Amplitudes aᵢ.
    pub amplitude: SVector<T, N>,
    /// Angular frequencies ωᵢ.
    pub omega: SVector<T, N>,
    /// Phases φᵢ.
    pub phase: SVector<T, N>,
}

impl<T: Real, const N: usize> SinusoidalTrajectory<T, N> {
    /// A validated trajectory (all entries finite).
    pub fn new(
        center: SVector<T, N>,
        amplitude: SVector<T, N>,
        omega: SVector<T, N>,
        phase: SVector<T, N>,
    ) -> Result<Self, ParamError> {
        check::all_finite("center", &center)?;
        check::all_finite("amplitude", &amplitude)?;
        check::all_finite("omega", &omega)?;
        check::all_finite("phase", &phase)?;
        Ok(Self {
            center,
            amplitude,
            omega,
            phase,
        })
    }
}

/// The serialised form of a [`SinusoidalTrajectory`], validated by its `new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct SinusoidalTrajectoryFields<T: Real, const N: usize> {
    /// Centres cᵢ.
    pub center: SVector<T, N>,
    /// Amplitudes aᵢ.
    pub amplitude: SVector<T, N>,
    /// Angular frequencies ωᵢ.
    pub omega: SVector<T, N>,
    /// Phases φᵢ.
    pub phase: SVector<T, N>,
}

impl<T: Real, const N: usize> TryFrom<SinusoidalTrajectoryFields<T, N>>
    for SinusoidalTrajectory<T, N>
{
    type Error = ParamError;
    fn try_from(f: SinusoidalTrajectoryFields<T, N>) -> Result<Self, ParamError> {
        Self::new(f.center, f.amplitude, f.omega, f.phase)
    }
}

impl<T: Real, const N: usize> From<SinusoidalTrajectory<T, N>>
    for SinusoidalTrajectoryFields<T, N>
{
    fn from(r: SinusoidalTrajectory<T, N>) -> Self {
        Self {
            center: r.center,
            amplitude: r.amplitude,
            omega: r.omega,
            phase: r.phase,
        }
    }
}

impl<T: Real, const N: usize> Reference<T, N> for SinusoidalTrajectory<T, N> {
    fn desired(&self, t: T) -> DesiredState<T, N> {
        let arg = SVector::<T, N>::from_fn(|i, _| self.omega[i] * t + self.phase[i]);
        let sin = arg.map(|a| a.sin());
        let cos = arg.map(|a| a.cos());
        let w = self.omega;
        DesiredState {
            q: self.center + self.amplitude.component_mul(&sin),
            qd: self.amplitude.component_mul(&w).component_mul(&cos),
            qdd: -self
                .amplitude
                .component_mul(&w)
                .component_mul(&w)
                .component_mul(&sin),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{ExponentialTrajectory, Reference, SinusoidalTrajectory};
    use core::f64::consts::PI;
    use nalgebra::Vector2;

    #[test]
    fn a_sinusoid_by_hand() {
        // At t = 0.5 the arguments ωt + φ are π/6 and π/2: joint 1 (c = 1, a = 2, ω = 2):
        // q = 1 + 2·½ = 2, q̇ = 2·2·(√3/2) = 2√3, q̈ = −2·4·½ = −4; joint 2 (c = −1,
        // a = ½, ω = 1): q = −½, q̇ = 0, q̈ = −½.
        let r = SinusoidalTrajectory::new(
            Vector2::new(1.0, -1.0),
            Vector2::new(2.0, 0.5),
            Vector2::new(2.0, 1.0),
            Vector2::new(PI / 6.0 - 1.0, PI / 2.0 - 0.5),
        )
        .unwrap();
        let d = r.desired(0.5);
        assert!((d.q - Vector2::new(2.0, -0.5)).amax() < 1e-15, "{}", d.q);
        assert!(
            (d.qd - Vector2::new(2.0 * 3f64.sqrt(), 0.0)).amax() < 1e-15,
            "{}",
            d.qd
        );
        assert!(
            (d.qdd - Vector2::new(-4.0, -0.5)).amax() < 1e-14,
            "{}",
            d.qdd
        );
    }

    #[test]
    fn the_papers_trajectory_by_hand() {
        // q_d = (1.25 − 1.4e^{−t} + 0.35e^{−4t}, 1.25 + e^{−t} − 0.25e^{−4t}) (§5): at t = 0
        // q_d = (0.2, 2), q̇_d = (1.4 − 1.4, −1 + 1) = 0 (it starts at rest),
        // q̈_d = (−1.4 + 0.35·16, 1 − 0.25·16) = (4.2, −3).
        let d = ExponentialTrajectory::<f64, 2, 2>::paper().desired(0.0);
        assert!((d.q - Vector2::new(0.2, 2.0)).amax() < 1e-15, "{}", d.q);
        assert!(d.qd.amax() < 1e-15, "{}", d.qd);
        assert!(
            (d.qdd - Vector2::new(4.2, -3.0)).amax() < 1e-14,
            "{}",
            d.qdd
        );
        // At t = ln 2 (e^{−t} = 1/2, e^{−4t} = 1/16): q_d = (1.25 − 0.7 + 0.35/16,
        // 1.25 + 0.5 − 0.25/16) = (0.571875, 1.734375).
        let d = ExponentialTrajectory::<f64, 2, 2>::paper().desired(2f64.ln());
        assert!(
            (d.q - Vector2::new(0.571875, 1.734375)).amax() < 1e-15,
            "{}",
            d.q
        );
    }
}
