//! Actuator dead zone: commands below a threshold produce no torque.

use super::Actuator;
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// Parameters of [`ActuatorDeadZone`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct DeadZoneParams<T: Real, const N: usize> {
    /// Half-width δᵢ ≥ 0 per joint (N·m or N).
    pub width: SVector<T, N>,
}

/// The symmetric unit-slope dead zone per joint (Tao & Kokotović, "Adaptive control of
/// plants with unknown dead-zones", IEEE TAC 39(1), 1994, with both slopes 1):
///
/// τᵢ = uᵢ − δᵢ if uᵢ > δᵢ; 0 if |uᵢ| ≤ δᵢ; uᵢ + δᵢ if uᵢ < −δᵢ.
///
/// The other actuator nonlinearity the article names as open (§6). It models static
/// friction in a gear train or a drive's current deadband. Assumptions: symmetric,
/// constant, no hysteresis.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "DeadZoneParams<T, N>",
        into = "DeadZoneParams<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ActuatorDeadZone<T: Real, const N: usize> {
    p: DeadZoneParams<T, N>,
}

impl<T: Real, const N: usize> ActuatorDeadZone<T, N> {
    /// Validates every δᵢ finite and ≥ 0.
    pub fn new(p: DeadZoneParams<T, N>) -> Result<Self, ParamError> {
        for &w in p.width.iter() {
            check::non_negative("δ (dead-zone half-width)", w)?;
        }
        Ok(Self { p })
    }

    /// The same half-width δ on every joint.
    pub fn uniform(width: T) -> Result<Self, ParamError> {
        Self::new(DeadZoneParams {
            width: SVector::repeat(width),
        })
    }

    /// δ per joint.
    pub fn width(&self) -> &SVector<T, N> {
        &self.p.width
    }

    /// The dead zone applied to u, per joint.
    #[inline]
    pub fn apply(&self, u: &SVector<T, N>) -> SVector<T, N> {
        u.zip_map(&self.p.width, |u, d| {
            if u > d {
                u - d
            } else if u < -d {
                u + d
            } else {
                T::zero()
            }
        })
    }
}

validated_params!(impl[T: Real, const N: usize] ActuatorDeadZone<T, N> => DeadZoneParams<T, N>, p);

impl<T: Real, const N: usize> Actuator<T, N> for ActuatorDeadZone<T, N> {
    type State = ();
    fn initial_state(&self) {}
    #[inline]
    fn torque(&self, u: &SVector<T, N>, _: &()) -> SVector<T, N> {
        self.apply(u)
    }
    fn state_rate(&self, _: &SVector<T, N>, _: &()) {}
}
