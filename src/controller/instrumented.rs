//! A controller seen through real hardware: its torque through actuators, its
//! measurements through sensors.

use super::{ControlOutput, Controller};
use crate::context::{AppliedControl, SignalSink};
use crate::error::ModelError;
use crate::plants::Actuator;
use crate::scalar::Real;
use crate::sensors::Sensor;
use crate::state::{DesiredState, JointState};
use nalgebra::SVector;

/// `controller` as it runs on an arm: it measures x_m = sensor(x) and commands u; the arm
/// receives τ = actuator(u).
///
/// Its state is (controller's, actuator's, sensor's), so a rate limiter's output and a
/// delay line are integrated with the controller's own states, by the simulator's
/// integrator (forward Euler at the samples under
/// [`SampledData`](crate::sim::Integrator::SampledData)).
///
/// **What the controller knows.** Nothing of the hardware: it computes u from x_m, and its
/// observer is given the *commanded* u ([`ControlOutput::applied`]) — a controller cannot
/// integrate a torque it does not measure, and the article's DO (Eq. 11) is written for the
/// u it outputs. The difference τ − u (saturation, dead zone, rate limit) therefore enters
/// the lumped disturbance F that the observer estimates (Eq. 6, the simulator's recorded
/// true F is q̈ − (Q + P u) with the commanded u), and |s| that the actuator cannot remove
/// keeps driving an adaptive gain: under saturation use
/// [`Projection`](crate::adaptation::Projection) (the crate's one anti-windup).
///
/// The simulator applies [`torque`](Controller::torque) and records it as the sample's u;
/// the commanded u is the signal `u_cmd`, the measured q the signal `q_measured`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Instrumented<C, A, S> {
    /// The controller.
    pub controller: C,
    /// What stands between its u and the arm (`()`: nothing).
    pub actuator: A,
    /// What stands between the arm and its measurement (`()`: nothing).
    pub sensor: S,
}

impl<C, A, S> Instrumented<C, A, S> {
    /// `controller` with `actuator` and `sensor`.
    pub fn new(controller: C, actuator: A, sensor: S) -> Self {
        Self {
            controller,
            actuator,
            sensor,
        }
    }
}

impl<T, const N: usize, C, A, S> Controller<T, N> for Instrumented<C, A, S>
where
    T: Real,
    C: Controller<T, N>,
    A: Actuator<T, N>,
    S: Sensor<T, N>,
{
    /// (controller, actuator, sensor).
    type State = (C::State, A::State, S::State);

    /// The sensor at rest at x, the actuator at rest, the controller started from what the
    /// sensor then gives.
    fn initial_state(&self, t: T, x: &JointState<T, N>, xd: &DesiredState<T, N>) -> Self::State {
        let sensor = self.sensor.initial_state(t, x);
        let xm = self.sensor.measure(t, x, &sensor);
        (
            self.controller.initial_state(t, &xm, xd),
            self.actuator.initial_state(),
            sensor,
        )
    }

    /// The controller's output for the measured state (its u is the command).
    #[inline]
    fn control(
        &self,
        t: T,
        x: &JointState<T, N>,
        xd: &DesiredState<T, N>,
        c: &Self::State,
    ) -> Result<ControlOutput<T, N>, ModelError> {
        let xm = self.sensor.measure(t, x, &c.2);
        self.controller.control(t, &xm, xd, &c.0)
    }

    /// Without the plant's true state the sensor's state is driven by the measured one
    /// (`out.context.x`), which is right for a static sensor only; the simulator calls
    /// [`loop_state_rate`](Controller::loop_state_rate) with the true state.
    fn state_rate(
        &self,
        c: &Self::State,
        out: &ControlOutput<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State {
        self.loop_state_rate(&out.context.x, c, out, applied)
    }

    /// The controller's rate with the commanded u (see the type's docs), the actuator's
    /// for the command, the sensor's for the true state `x`.
    #[inline]
    fn loop_state_rate(
        &self,
        x: &JointState<T, N>,
        c: &Self::State,
        out: &ControlOutput<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State {
        let command = self.controller.torque(&c.0, out);
        (
            self.controller.loop_state_rate(x, &c.0, out, applied),
            self.actuator.state_rate(&command, &c.1),
            self.sensor.state_rate(out.context.t, x, &c.2),
        )
    }

    /// The controller's signals, then `u_cmd` (the command) and `q_measured`.
    fn signals(&self, c: &Self::State, out: &ControlOutput<T, N>, sink: &mut dyn SignalSink<T, N>) {
        self.controller.signals(&c.0, out, sink);
        sink.signal("u_cmd", &self.controller.torque(&c.0, out));
        sink.signal("q_measured", &out.context.x.q);
    }

    fn nominal_acceleration(
        &self,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        self.controller.nominal_acceleration(x, u)
    }

    /// The actuator's torque for the controller's command.
    #[inline]
    fn torque(&self, c: &Self::State, out: &ControlOutput<T, N>) -> SVector<T, N> {
        self.actuator
            .torque(&self.controller.torque(&c.0, out), &c.1)
    }
}
