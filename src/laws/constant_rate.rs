use super::{ReachingContext, ReachingLaw, Switching};
use crate::error::ParamError;
use crate::scalar::Real;
use nalgebra::SVector;

/// The constant-rate reaching law of Eq. (13): ṡ = −K sgn(s), K > 0 (Gao & Hung 1993).
///
/// Reaches s = 0 from s0 within |s0|/(K − δ) when |F̃| ≤ δ < K.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
// Deserialising validates: the only field is a `Switching`, which checks itself.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ConstantRateReachingLaw<T> {
    switching: Switching<T>,
}

impl<T: Real> ConstantRateReachingLaw<T> {
    /// With the given switching function (sgn in Eq. 13).
    pub fn new(switching: Switching<T>) -> Result<Self, ParamError> {
        switching.validate()?;
        Ok(Self { switching })
    }

    /// The switching function.
    pub fn switching(&self) -> Switching<T> {
        self.switching
    }
}

impl<T: Real, const N: usize> ReachingLaw<T, N> for ConstantRateReachingLaw<T> {
    type State = ();

    /// Eq. (13): ṡᵢ = −Kᵢ sw(sᵢ).
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] * self.switching.apply(s[i]))
    }
}
