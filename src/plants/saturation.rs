//! Torque saturation: the drive delivers at most τ_max,i on joint i.

use super::Actuator;
use crate::dynamics::SerialChain;
use crate::error::{ParamError, validated_params};
use crate::scalar::{Real, to_f64};
use nalgebra::SVector;

/// Parameters of [`TorqueSaturation`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SaturationParams<T: Real, const N: usize> {
    /// τ_max,i > 0 per joint (N·m or N); +∞ for a joint without a limit.
    pub limit: SVector<T, N>,
}

/// Input saturation τᵢ = sat(uᵢ) = max(−τ_max,i, min(uᵢ, τ_max,i)) per joint.
///
/// The actuator limit the article names as its open problem (§6: "input saturation and
/// dead zone"); the standard model of a current-limited drive (as in the integrator-windup
/// discussion of Åström & Hägglund, "Advanced PID Control", ISA 2006). Assumption: the
/// limit is symmetric and
/// constant (no torque–speed curve). [`from_chain`](Self::from_chain) takes it from a
/// URDF's `<limit effort>`.
///
/// The controller does not know the limit: its observer is given the commanded u (see
/// [`Instrumented`](crate::controller::Instrumented)), so u − sat(u) appears to it as part
/// of the lumped disturbance, and an adaptive gain driven by |s| winds up while the
/// actuator is saturated unless it is projected
/// ([`Projection`](crate::adaptation::Projection)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SaturationParams<T, N>",
        into = "SaturationParams<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct TorqueSaturation<T: Real, const N: usize> {
    p: SaturationParams<T, N>,
}

impl<T: Real, const N: usize> TorqueSaturation<T, N> {
    /// Validates every τ_max,i > 0 (+∞ allowed: no limit on that joint; NaN refused).
    pub fn new(p: SaturationParams<T, N>) -> Result<Self, ParamError> {
        for &l in p.limit.iter() {
            if l.partial_cmp(&T::zero()) != Some(core::cmp::Ordering::Greater) {
                return Err(ParamError {
                    name: "τ_max",
                    value: to_f64(l),
                    requirement: "> 0 (+inf for no limit)",
                });
            }
        }
        Ok(Self { p })
    }

    /// The same limit τ_max on every joint.
    pub fn uniform(limit: T) -> Result<Self, ParamError> {
        Self::new(SaturationParams {
            limit: SVector::repeat(limit),
        })
    }

    /// The URDF effort limits of a chain (`<limit effort>`; +∞ on a joint without one),
    /// as [`SerialChain::effort_limits`] gives them.
    pub fn from_chain(chain: &SerialChain<T, N>) -> Result<Self, ParamError> {
        Self::new(SaturationParams {
            limit: chain.effort_limits(),
        })
    }

    /// τ_max per joint.
    pub fn limit(&self) -> &SVector<T, N> {
        &self.p.limit
    }

    /// sat(u), per joint.
    #[inline]
    pub fn apply(&self, u: &SVector<T, N>) -> SVector<T, N> {
        u.zip_map(&self.p.limit, |u, l| u.max(-l).min(l))
    }
}

validated_params!(impl[T: Real, const N: usize] TorqueSaturation<T, N> => SaturationParams<T, N>, p);

impl<T: Real, const N: usize> Actuator<T, N> for TorqueSaturation<T, N> {
    type State = ();
    fn initial_state(&self) {}
    #[inline]
    fn torque(&self, u: &SVector<T, N>, _: &()) -> SVector<T, N> {
        self.apply(u)
    }
    fn state_rate(&self, _: &SVector<T, N>, _: &()) {}
}
