//! Estimators of the lumped disturbance F(t, x) of Eq. (4), (6).

mod any;
mod disturbance_observer;
mod extended_state_observer;
mod finite_time_disturbance_observer;
mod high_gain_observer;
mod levant_differentiator;
mod nonlinear_disturbance_observer;
mod null;

pub use any::AnyObserver;
pub use disturbance_observer::DisturbanceObserver;
#[cfg(feature = "serde")]
pub use disturbance_observer::DisturbanceObserverFields;
pub use extended_state_observer::{ExtendedStateObserver, ExtendedStateObserverParams};
pub use finite_time_disturbance_observer::{
    FiniteTimeDisturbanceObserver, FiniteTimeDisturbanceObserverParams,
};
pub use high_gain_observer::{HighGainObserver, HighGainObserverParams, HighGainStart};
pub use levant_differentiator::{
    DifferentiatorOrder, LevantDifferentiator, LevantDifferentiatorParams,
};
pub use nonlinear_disturbance_observer::{
    NonlinearDisturbanceObserver, NonlinearDisturbanceObserverParams,
};
pub use null::NullObserver;

use crate::context::{AppliedControl, Context, SignalSink};
use crate::scalar::Real;
use crate::state::OdeState;
use nalgebra::SVector;

/// An observer of the lumped disturbance F = ẋ2 − Q(x) − P(x) u (Eq. 6).
///
/// Its own state (the DO's z of Eq. 9, an ESO's (x̂1, x̂2, x̂3), …) evolves with the plant:
/// the simulator integrates [`state_rate`](Self::state_rate), which sees the applied
/// control and the nominal acceleration Q(x) + P(x) u it produces.
pub trait Observer<T: Real, const N: usize> {
    /// The observer's continuous state.
    type State: OdeState<T>;

    /// The state at the start of a run, for the context at t = 0.
    fn initial_state(&self, ctx: &Context<T, N>) -> Self::State;

    /// The estimate F̂ from the state and the context.
    fn estimate(&self, state: &Self::State, ctx: &Context<T, N>) -> SVector<T, N>;

    /// d/dt of the state, given the applied control.
    fn state_rate(
        &self,
        state: &Self::State,
        ctx: &Context<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State;

    /// Exposes the observer's own signals for recording (none by default; F̂ is
    /// recorded by the controller).
    fn signals(&self, state: &Self::State, ctx: &Context<T, N>, sink: &mut dyn SignalSink<T, N>) {
        let _ = (state, ctx, sink);
    }
}

impl<T: Real, const N: usize, O: Observer<T, N> + ?Sized> Observer<T, N> for &O {
    type State = O::State;
    fn initial_state(&self, ctx: &Context<T, N>) -> Self::State {
        (**self).initial_state(ctx)
    }
    fn estimate(&self, state: &Self::State, ctx: &Context<T, N>) -> SVector<T, N> {
        (**self).estimate(state, ctx)
    }
    fn state_rate(
        &self,
        state: &Self::State,
        ctx: &Context<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State {
        (**self).state_rate(state, ctx, applied)
    }
    fn signals(&self, state: &Self::State, ctx: &Context<T, N>, sink: &mut dyn SignalSink<T, N>) {
        (**self).signals(state, ctx, sink)
    }
}
