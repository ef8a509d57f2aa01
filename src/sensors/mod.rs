//! What the controller measures: the [`Sensor`] trait, the perfect sensor `()`,
//! composition by tuples, and the effects of real sensors — band-limited noise
//! ([`SensorNoise`]), encoder quantisation ([`Quantisation`]) and a measurement delay
//! ([`MeasurementDelay`]).
//!
//! A sensor maps the plant's true state x to the state x_m the controller is given. Used
//! through [`Instrumented`](crate::controller::Instrumented), which also carries the
//! actuators between the controller and the arm.

mod delay;
mod noise;
mod quantisation;

pub use delay::{DelayParams, MeasurementDelay};
pub use noise::{NOISE_COMPONENTS, NoiseParams, SensorNoise};
pub use quantisation::{Quantisation, QuantisationParams};

use crate::scalar::Real;
use crate::state::{JointState, OdeState};

/// A sensor: x_m = m(t, x, ζ), ζ̇ = f(t, x, ζ), with x the plant's true state.
///
/// The state ζ (a delay line) is integrated with the controller's state; under
/// [`SampledData`](crate::sim::Integrator::SampledData) it is updated by forward Euler at
/// the samples, as a digital controller's buffers are.
///
/// `()` is the perfect sensor (x_m = x). A tuple `(A, B)` (or `(A, B, C)`) applies A first:
/// x_m = m_B(m_A(x)), B's state driven by A's output; `(noise, quantisation, delay)` is a
/// noisy encoder read over a bus: delay(quantise(x + noise)).
pub trait Sensor<T: Real, const N: usize> {
    /// The sensor's state (`()` for a static map).
    type State: OdeState<T>;

    /// ζ(0) for the arm at `x` at time `t`, at rest before it (a delay line holds x).
    fn initial_state(&self, t: T, x: &JointState<T, N>) -> Self::State;

    /// What the controller is given at time `t` for the true state `x`.
    fn measure(&self, t: T, x: &JointState<T, N>, state: &Self::State) -> JointState<T, N>;

    /// ζ̇ at time `t` and true state `x`.
    fn state_rate(&self, t: T, x: &JointState<T, N>, state: &Self::State) -> Self::State;
}

/// The perfect sensor: x_m = x.
impl<T: Real, const N: usize> Sensor<T, N> for () {
    type State = ();
    fn initial_state(&self, _: T, _: &JointState<T, N>) {}
    #[inline]
    fn measure(&self, _: T, x: &JointState<T, N>, _: &()) -> JointState<T, N> {
        *x
    }
    fn state_rate(&self, _: T, _: &JointState<T, N>, _: &()) {}
}

impl<T: Real, const N: usize, S: Sensor<T, N> + ?Sized> Sensor<T, N> for &S {
    type State = S::State;
    fn initial_state(&self, t: T, x: &JointState<T, N>) -> Self::State {
        (**self).initial_state(t, x)
    }
    fn measure(&self, t: T, x: &JointState<T, N>, state: &Self::State) -> JointState<T, N> {
        (**self).measure(t, x, state)
    }
    fn state_rate(&self, t: T, x: &JointState<T, N>, state: &Self::State) -> Self::State {
        (**self).state_rate(t, x, state)
    }
}

/// A then B.
impl<T: Real, const N: usize, A: Sensor<T, N>, B: Sensor<T, N>> Sensor<T, N> for (A, B) {
    type State = (A::State, B::State);
    fn initial_state(&self, t: T, x: &JointState<T, N>) -> Self::State {
        let a = self.0.initial_state(t, x);
        let b = self.1.initial_state(t, &self.0.measure(t, x, &a));
        (a, b)
    }
    #[inline]
    fn measure(&self, t: T, x: &JointState<T, N>, z: &Self::State) -> JointState<T, N> {
        self.1.measure(t, &self.0.measure(t, x, &z.0), &z.1)
    }
    fn state_rate(&self, t: T, x: &JointState<T, N>, z: &Self::State) -> Self::State {
        let a = self.0.measure(t, x, &z.0);
        (
            self.0.state_rate(t, x, &z.0),
            self.1.state_rate(t, &a, &z.1),
        )
    }
}

/// A, then B, then C.
impl<T, const N: usize, A, B, C> Sensor<T, N> for (A, B, C)
where
    T: Real,
    A: Sensor<T, N>,
    B: Sensor<T, N>,
    C: Sensor<T, N>,
{
    type State = (A::State, B::State, C::State);
    fn initial_state(&self, t: T, x: &JointState<T, N>) -> Self::State {
        let a = self.0.initial_state(t, x);
        let xa = self.0.measure(t, x, &a);
        let b = self.1.initial_state(t, &xa);
        let c = self.2.initial_state(t, &self.1.measure(t, &xa, &b));
        (a, b, c)
    }
    #[inline]
    fn measure(&self, t: T, x: &JointState<T, N>, z: &Self::State) -> JointState<T, N> {
        let a = self.0.measure(t, x, &z.0);
        self.2.measure(t, &self.1.measure(t, &a, &z.1), &z.2)
    }
    fn state_rate(&self, t: T, x: &JointState<T, N>, z: &Self::State) -> Self::State {
        let a = self.0.measure(t, x, &z.0);
        let b = self.1.measure(t, &a, &z.1);
        (
            self.0.state_rate(t, x, &z.0),
            self.1.state_rate(t, &a, &z.1),
            self.2.state_rate(t, &b, &z.2),
        )
    }
}
