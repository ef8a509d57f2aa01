//! What stands between the controller's commanded torque and the arm: the [`Actuator`]
//! trait, the ideal actuator `()`, and composition by tuples.

use crate::scalar::Real;
use crate::state::OdeState;
use nalgebra::SVector;

/// An actuator: the torque τ that reaches the arm for the commanded torque u, possibly with
/// a state of its own (a rate limiter's output).
///
/// τ = a(u, ζ), ζ̇ = f(u, ζ). The state ζ is integrated with the controller's state (the
/// loop integrates plant and controller states only; see
/// [`Instrumented`](crate::controller::Instrumented)), so under
/// [`SampledData`](crate::sim::Integrator::SampledData) it is updated by forward Euler at the
/// samples and τ is held between them, as in a digital drive.
///
/// `()` is the ideal actuator (τ = u). A tuple `(A, B)` (or `(A, B, C)`) is the chain
/// that applies A first: τ = b(a(u)). A current-controlled drive is
/// `(saturation, rate_limit, dead_zone)`, dead zone ∘ rate limit ∘ saturation: the torque
/// reference is limited, the current loop slews towards it, and stiction takes its share
/// at the output. The order matters: a rate limiter placed *before* the saturation
/// integrates the unlimited command, its state winds up beyond τ_max, and the torque stays
/// pinned at the limit for (u − τ_max)/R after the command reverses — enough to destabilise
/// the article's loop (`examples/nonideal`, docs/robustness.md).
pub trait Actuator<T: Real, const N: usize> {
    /// The actuator's state (`()` for a static map).
    type State: OdeState<T>;

    /// ζ(0): the drive at rest, τ = 0, when it is switched on at t = 0.
    fn initial_state(&self) -> Self::State;

    /// The torque that reaches the arm for the command `u` at state `state`.
    fn torque(&self, u: &SVector<T, N>, state: &Self::State) -> SVector<T, N>;

    /// ζ̇ for the command `u` at state `state`.
    fn state_rate(&self, u: &SVector<T, N>, state: &Self::State) -> Self::State;
}

/// The ideal actuator: τ = u.
impl<T: Real, const N: usize> Actuator<T, N> for () {
    type State = ();
    fn initial_state(&self) {}
    #[inline]
    fn torque(&self, u: &SVector<T, N>, _: &()) -> SVector<T, N> {
        *u
    }
    fn state_rate(&self, _: &SVector<T, N>, _: &()) {}
}

impl<T: Real, const N: usize, A: Actuator<T, N> + ?Sized> Actuator<T, N> for &A {
    type State = A::State;
    fn initial_state(&self) -> Self::State {
        (**self).initial_state()
    }
    fn torque(&self, u: &SVector<T, N>, state: &Self::State) -> SVector<T, N> {
        (**self).torque(u, state)
    }
    fn state_rate(&self, u: &SVector<T, N>, state: &Self::State) -> Self::State {
        (**self).state_rate(u, state)
    }
}

/// A then B: τ = b(a(u, ζa), ζb); B's state is driven by A's output.
impl<T: Real, const N: usize, A: Actuator<T, N>, B: Actuator<T, N>> Actuator<T, N> for (A, B) {
    type State = (A::State, B::State);
    fn initial_state(&self) -> Self::State {
        (self.0.initial_state(), self.1.initial_state())
    }
    #[inline]
    fn torque(&self, u: &SVector<T, N>, z: &Self::State) -> SVector<T, N> {
        self.1.torque(&self.0.torque(u, &z.0), &z.1)
    }
    fn state_rate(&self, u: &SVector<T, N>, z: &Self::State) -> Self::State {
        let a = self.0.torque(u, &z.0);
        (self.0.state_rate(u, &z.0), self.1.state_rate(&a, &z.1))
    }
}

/// A, then B, then C.
impl<T, const N: usize, A, B, C> Actuator<T, N> for (A, B, C)
where
    T: Real,
    A: Actuator<T, N>,
    B: Actuator<T, N>,
    C: Actuator<T, N>,
{
    type State = (A::State, B::State, C::State);
    fn initial_state(&self) -> Self::State {
        (
            self.0.initial_state(),
            self.1.initial_state(),
            self.2.initial_state(),
        )
    }
    #[inline]
    fn torque(&self, u: &SVector<T, N>, z: &Self::State) -> SVector<T, N> {
        let a = self.0.torque(u, &z.0);
        self.2.torque(&self.1.torque(&a, &z.1), &z.2)
    }
    fn state_rate(&self, u: &SVector<T, N>, z: &Self::State) -> Self::State {
        let a = self.0.torque(u, &z.0);
        let b = self.1.torque(&a, &z.1);
        (
            self.0.state_rate(u, &z.0),
            self.1.state_rate(&a, &z.1),
            self.2.state_rate(&b, &z.2),
        )
    }
}
