//! Reaching laws: the desired ṡ as a function of s (Eq. 13, 14, 30, 31 and Gao's).
//!
//! A law is one `impl` of [`ReachingLaw`]; the switching gain K it multiplies comes from
//! an [`AdaptationLaw`](crate::adaptation::AdaptationLaw) (fixed or adaptive), so every law
//! can run with or without adaptation.

mod adaptive_super_twisting;
mod any;
mod boundary_layer;
mod constant_rate;
mod exponential;
mod modified;
mod nerl;
mod nrl;
mod power_rate;
mod super_twisting;
mod switching;

pub use adaptive_super_twisting::{AdaptiveSuperTwistingParams, AdaptiveSuperTwistingReachingLaw};
pub use any::AnyReachingLaw;
pub use boundary_layer::{BoundaryLayerParams, BoundaryLayerReachingLaw};
pub use constant_rate::ConstantRateReachingLaw;
#[cfg(feature = "serde")]
pub use exponential::ExponentialLawFields;
pub use exponential::ExponentialReachingLaw;
pub use modified::{ModifiedReachingLaw, ModifiedReachingLawParams};
pub use nerl::{NerlParams, NerlVariant, NewExponentialReachingLaw};
pub use nrl::{NovelReachingLaw, NrlMeasure, NrlParams};
pub use power_rate::{PowerRateParams, PowerRateReachingLaw};
pub use super_twisting::{
    SuperTwistingCertificate, SuperTwistingParams, SuperTwistingReachingLaw, signed_sqrt,
};
#[cfg(feature = "serde")]
pub use switching::SwitchingFields;
pub use switching::{Switching, sign};

use crate::context::SignalSink;
use crate::scalar::Real;
use crate::state::{JointState, OdeState, TrackingError};
use nalgebra::SVector;

/// What a reaching law may look at besides s: the gain, the errors, the state, and its
/// own state `law_state` (`S = ()` for the stateless laws, so their signatures need not
/// name it).
#[derive(Debug, Clone, Copy)]
pub struct ReachingContext<'a, T: Real, const N: usize, S = ()> {
    /// The current switching gain Kᵢ per joint (K̂1 of Eq. 21 when adaptive).
    pub gain: &'a SVector<T, N>,
    /// Tracking errors e1, e2 (Eq. 5); NRL's X (Eq. 31) is built from them.
    pub error: &'a TrackingError<T, N>,
    /// The measured state x = (q, q̇).
    pub state: &'a JointState<T, N>,
    /// The law's own state (e.g. super-twisting's integral term v).
    pub law_state: &'a S,
}

impl<'a, T: Real, const N: usize, S> ReachingContext<'a, T, N, S> {
    /// The same context with another gain.
    pub fn with_gain(&self, gain: &'a SVector<T, N>) -> Self {
        Self { gain, ..*self }
    }

    /// The same context with another law state (of another type).
    pub fn with_law_state<'b, U>(&self, law_state: &'b U) -> ReachingContext<'b, T, N, U>
    where
        'a: 'b,
    {
        ReachingContext {
            gain: self.gain,
            error: self.error,
            state: self.state,
            law_state,
        }
    }
}

/// A reaching law ṡ = r(s; K): the rate at which s is driven to the surface s = 0.
///
/// The controller of Eq. (20)–(22) realises ṡ = Γ(r(s) + F̃) (F̃ the observer's error, Γ
/// the surface's ∂s/∂e2 > 0), so a law with sᵢ rᵢ(s) < 0 outside a band reaches that band
/// despite |F̃ᵢ| small enough.
///
/// A stateless law is one `impl` with `type State = ();` and [`rate`](Self::rate). A law
/// with its own continuous state (super-twisting's v) also gives
/// [`initial_state`](Self::initial_state) and [`state_rate`](Self::state_rate); the
/// simulator integrates it with the plant, and the law itself is never mutated, so it can
/// be evaluated at every stage of a Runge–Kutta step.
///
/// Assumption: rᵢ depends on the gain through Kᵢ only (true of every law here).
pub trait ReachingLaw<T: Real, const N: usize> {
    /// The law's own continuous state (`()` for none).
    type State: OdeState<T>;

    /// The state at the start of a run (zero by default).
    fn initial_state(&self) -> Self::State {
        Self::State::zero()
    }

    /// The desired ṡ (dim N) at s.
    fn rate(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> SVector<T, N>;

    /// The adaptation regressor Yᵢ = −∂ṡᵢ/∂Kᵢ, used by gain adaptation (K̂̇ ∝ sᵢ Yᵢ).
    ///
    /// The default evaluates r at K = 0 and K = 1, exact for laws affine in K (all here).
    fn gain_regressor(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> SVector<T, N> {
        let zero = SVector::zeros();
        let one = SVector::repeat(T::one());
        self.rate(s, &ctx.with_gain(&zero)) - self.rate(s, &ctx.with_gain(&one))
    }

    /// [`rate`](Self::rate) and [`gain_regressor`](Self::gain_regressor) together; the
    /// controller calls this once per evaluation, so a law can share work between them.
    fn rate_and_regressor(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> (SVector<T, N>, SVector<T, N>) {
        (self.rate(s, ctx), self.gain_regressor(s, ctx))
    }

    /// d/dt of the law's state at s (zero by default).
    fn state_rate(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> Self::State {
        let _ = (s, ctx);
        Self::State::zero()
    }

    /// Exposes the law's own signals for recording (none by default).
    fn signals(&self, state: &Self::State, sink: &mut dyn SignalSink<T, N>) {
        let _ = (state, sink);
    }
}

impl<T: Real, const N: usize, L: ReachingLaw<T, N> + ?Sized> ReachingLaw<T, N> for &L {
    type State = L::State;
    fn initial_state(&self) -> Self::State {
        (**self).initial_state()
    }
    fn rate(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> SVector<T, N> {
        (**self).rate(s, ctx)
    }
    fn gain_regressor(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> SVector<T, N> {
        (**self).gain_regressor(s, ctx)
    }
    fn rate_and_regressor(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> (SVector<T, N>, SVector<T, N>) {
        (**self).rate_and_regressor(s, ctx)
    }
    fn state_rate(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N, Self::State>,
    ) -> Self::State {
        (**self).state_rate(s, ctx)
    }
    fn signals(&self, state: &Self::State, sink: &mut dyn SignalSink<T, N>) {
        (**self).signals(state, sink)
    }
}
