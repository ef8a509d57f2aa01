use super::{ReachingContext, ReachingLaw, Switching};
use crate::error::{ParamError, check};
use crate::scalar::Real;
use nalgebra::SVector;

/// The exponential reaching law ṡ = −K sgn(s) − k s (Gao & Hung, IEEE TIE 40(1), 1993),
/// cited in the paper's introduction.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "ExponentialLawFields<T>",
        into = "ExponentialLawFields<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ExponentialReachingLaw<T> {
    k: T,
    switching: Switching<T>,
}

impl<T: Real> ExponentialReachingLaw<T> {
    /// `k` (> 0) is the exponential (proportional) rate.
    pub fn new(k: T, switching: Switching<T>) -> Result<Self, ParamError> {
        switching.validate()?;
        Ok(Self {
            k: check::positive("k", k)?,
            switching,
        })
    }

    /// The proportional rate k.
    pub fn k(&self) -> T {
        self.k
    }

    /// The switching function.
    pub fn switching(&self) -> Switching<T> {
        self.switching
    }
}

/// The serialised form of an [`ExponentialReachingLaw`], validated by its `new`.
#[cfg(feature = "serde")]
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(
    deny_unknown_fields,
    bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
)]
pub struct ExponentialLawFields<T: Real> {
    /// The proportional rate k (> 0).
    pub k: T,
    /// The switching function.
    pub switching: Switching<T>,
}

#[cfg(feature = "serde")]
impl<T: Real> TryFrom<ExponentialLawFields<T>> for ExponentialReachingLaw<T> {
    type Error = ParamError;
    fn try_from(f: ExponentialLawFields<T>) -> Result<Self, ParamError> {
        Self::new(f.k, f.switching)
    }
}

#[cfg(feature = "serde")]
impl<T: Real> From<ExponentialReachingLaw<T>> for ExponentialLawFields<T> {
    fn from(l: ExponentialReachingLaw<T>) -> Self {
        Self {
            k: l.k,
            switching: l.switching,
        }
    }
}

impl<T: Real, const N: usize> ReachingLaw<T, N> for ExponentialReachingLaw<T> {
    type State = ();

    /// ṡᵢ = −Kᵢ sw(sᵢ) − k sᵢ.
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] * self.switching.apply(s[i]) - self.k * s[i])
    }
}
