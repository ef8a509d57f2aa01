use super::Observer;
use crate::context::{AppliedControl, Context};
use crate::error::{ParamError, check};
use crate::scalar::Real;
use nalgebra::SVector;

/// The disturbance observer (DO) of Eq. (9)–(11), with observer gain K = diag(kᵢ) > 0:
///
/// ż = −K [Q(x) + P(x) u] − K F̂,  F̂ = z + K x2.
///
/// The auxiliary state z (Eq. 9) removes the need for the acceleration. For a constant F
/// the error F̃ = F − F̂ obeys F̃̇ = −K F̃ (Lemma 2), so it decays as e^{−kᵢ t}; for a
/// bounded-rate F it stays within sup|Ḟᵢ|/kᵢ.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "DisturbanceObserverFields<T, N>",
        into = "DisturbanceObserverFields<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct DisturbanceObserver<T: Real, const N: usize> {
    gain: SVector<T, N>,
    initial_estimate: SVector<T, N>,
}

impl<T: Real, const N: usize> DisturbanceObserver<T, N> {
    /// Gains kᵢ > 0 per joint; F̂(0) = 0 (so z(0) = −K q̇(0)).
    pub fn new(gain: SVector<T, N>) -> Result<Self, ParamError> {
        check::all_positive("K (observer gain)", &gain)?;
        Ok(Self {
            gain,
            initial_estimate: SVector::zeros(),
        })
    }

    /// The same gain k for every joint (the paper: K = 40).
    pub fn uniform(k: T) -> Result<Self, ParamError> {
        Self::new(SVector::repeat(k))
    }

    /// Starts the observer from the estimate F̂(0) instead of 0.
    pub fn with_initial_estimate(mut self, f0: SVector<T, N>) -> Result<Self, ParamError> {
        check::all_finite("F̂(0)", &f0)?;
        self.initial_estimate = f0;
        Ok(self)
    }

    /// The observer gains kᵢ.
    pub fn gain(&self) -> &SVector<T, N> {
        &self.gain
    }
}

/// The serialised form of a [`DisturbanceObserver`], validated by its constructors
/// (`initial_estimate` defaults to 0).
#[cfg(feature = "serde")]
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(
    deny_unknown_fields,
    bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
)]
pub struct DisturbanceObserverFields<T: Real, const N: usize> {
    /// Gains kᵢ > 0.
    pub gain: SVector<T, N>,
    /// F̂(0), finite.
    #[serde(default = "SVector::zeros")]
    pub initial_estimate: SVector<T, N>,
}

#[cfg(feature = "serde")]
impl<T: Real, const N: usize> TryFrom<DisturbanceObserverFields<T, N>>
    for DisturbanceObserver<T, N>
{
    type Error = ParamError;
    fn try_from(f: DisturbanceObserverFields<T, N>) -> Result<Self, ParamError> {
        Self::new(f.gain)?.with_initial_estimate(f.initial_estimate)
    }
}

#[cfg(feature = "serde")]
impl<T: Real, const N: usize> From<DisturbanceObserver<T, N>> for DisturbanceObserverFields<T, N> {
    fn from(o: DisturbanceObserver<T, N>) -> Self {
        Self {
            gain: o.gain,
            initial_estimate: o.initial_estimate,
        }
    }
}

impl<T: Real, const N: usize> Observer<T, N> for DisturbanceObserver<T, N> {
    /// z (Eq. 9).
    type State = SVector<T, N>;

    /// z(0) = F̂(0) − K x2(0) (Eq. 9 at t = 0).
    fn initial_state(&self, ctx: &Context<T, N>) -> SVector<T, N> {
        self.initial_estimate - self.gain.component_mul(&ctx.x.qd)
    }

    /// Eq. (11), second line: F̂ = z + K x2.
    fn estimate(&self, z: &SVector<T, N>, ctx: &Context<T, N>) -> SVector<T, N> {
        z + self.gain.component_mul(&ctx.x.qd)
    }

    /// Eq. (11), first line: ż = −K (Q + P u) − K F̂.
    fn state_rate(
        &self,
        z: &SVector<T, N>,
        ctx: &Context<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> SVector<T, N> {
        -self
            .gain
            .component_mul(&(applied.nominal_acceleration + self.estimate(z, ctx)))
    }
}
