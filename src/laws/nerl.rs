use super::{ReachingContext, ReachingLaw, Switching};
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// Which N1(s) of Eq. (30) to use (paper-notes #2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NerlVariant {
    /// N1 = ∂ + (1 − ∂) e^{−ε1|s|^{p1}}, as in Fallaha et al. (IEEE TIE 58(2), 2011):
    /// N1(0) = 1, N1(∞) = ∂.
    #[default]
    Original,
    /// N1 = ∂ + (1 + ∂) e^{−ε1|s|^{p1}}, as the article prints it (N1(0) = 1 + 2∂).
    Printed,
}

/// Parameters of the NERL, Eq. (30).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NerlParams<T> {
    /// ∂ ∈ (0, 1) (§5: 0.5).
    pub delta: T,
    /// ε1 > 0 (§5: 1).
    pub epsilon: T,
    /// p1 > 0 (§5: 1).
    pub p: T,
    /// N1 variant.
    pub variant: NerlVariant,
    /// sgn (row "\[24\]") or tanh (row "\[24\] using tanh").
    pub switching: Switching<T>,
}

/// The new exponential reaching law (NERL) of Eq. (30): ṡ = −K/N1(s) · sgn(s).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "NerlParams<T>", into = "NerlParams<T>")
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NewExponentialReachingLaw<T> {
    p: NerlParams<T>,
}

impl<T: Real> NewExponentialReachingLaw<T> {
    /// Validates ∂ ∈ (0, 1), ε1 > 0, p1 > 0 and the switching function.
    pub fn new(p: NerlParams<T>) -> Result<Self, ParamError> {
        check::unit_open("∂", p.delta)?;
        check::positive("ε1", p.epsilon)?;
        check::positive("p1", p.p)?;
        p.switching.validate()?;
        Ok(Self { p })
    }

    /// The parameters.
    pub fn params(&self) -> &NerlParams<T> {
        &self.p
    }

    /// N1(s) of Eq. (30).
    pub fn n1(&self, s: T) -> T {
        let p = &self.p;
        let e = (-p.epsilon * s.abs().powf(p.p)).exp();
        match p.variant {
            NerlVariant::Original => p.delta + (T::one() - p.delta) * e,
            NerlVariant::Printed => p.delta + (T::one() + p.delta) * e,
        }
    }
}

validated_params!(impl[T: Real] NewExponentialReachingLaw<T> => NerlParams<T>, p);

impl<T: Real, const N: usize> ReachingLaw<T, N> for NewExponentialReachingLaw<T> {
    type State = ();

    /// Eq. (30): ṡᵢ = −Kᵢ / N1(sᵢ) · sw(sᵢ).
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] / self.n1(s[i]) * self.p.switching.apply(s[i]))
    }
}
