//! The composed sliding-mode controller u = u_eq + u_sw of Eq. (20)–(22), and the same
//! controller seen through real actuators and sensors ([`Instrumented`]).

mod instrumented;

pub use instrumented::Instrumented;

use crate::adaptation::AdaptationLaw;
use crate::context::{AppliedControl, Context, SignalSink};
use crate::error::{ModelError, first_non_finite};
use crate::laws::{ReachingContext, ReachingLaw};
use crate::model::RobotModel;
use crate::observers::Observer;
use crate::scalar::Real;
use crate::state::{DesiredState, JointState, OdeState};
use crate::surfaces::{SlidingSurface, SurfaceValue};
use nalgebra::SVector;

/// Why u is not finite: the first non-finite input, else the output itself.
#[cold]
fn non_finite_control<T: Real, const N: usize>(
    x: &JointState<T, N>,
    xd: &DesiredState<T, N>,
    u: &SVector<T, N>,
) -> ModelError {
    let inputs = [
        ("q", &x.q),
        ("qd", &x.qd),
        ("q_d", &xd.q),
        ("qd_d", &xd.qd),
        ("qdd_d", &xd.qdd),
    ];
    for (argument, v) in inputs {
        if let Some(index) = first_non_finite(v.as_slice()) {
            return ModelError::NonFiniteInput { argument, index };
        }
    }
    ModelError::NonFiniteOutput {
        what: "u",
        index: first_non_finite(u.as_slice()).unwrap_or(0),
    }
}

/// Everything one control evaluation produces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOutput<T: Real, const N: usize> {
    /// u = u_eq + u_sw (Eq. 22).
    pub u: SVector<T, N>,
    /// u_eq (Eq. 20).
    pub u_eq: SVector<T, N>,
    /// u_sw (Eq. 21).
    pub u_sw: SVector<T, N>,
    /// The surface's s, Γ, ψ.
    pub surface: SurfaceValue<T, N>,
    /// The reaching law's ṡ target r(s).
    pub reaching_rate: SVector<T, N>,
    /// The reaching law's adaptation regressor Y = −∂r/∂K at s.
    pub regressor: SVector<T, N>,
    /// The switching gain K.
    pub gain: SVector<T, N>,
    /// The observer's estimate F̂.
    pub f_hat: SVector<T, N>,
    /// The evaluation's context (time, states, errors, nominal terms).
    pub context: Context<T, N>,
    /// Q(x) + P(x) u for this u: the nominal model's acceleration, which the observer
    /// needs. Equal to q̈_d − Γ⁻¹ψ + r − F̂ by construction, so no solve is needed.
    pub nominal_acceleration: SVector<T, N>,
}

impl<T: Real, const N: usize> ControlOutput<T, N> {
    /// The sliding variable s.
    pub fn s(&self) -> &SVector<T, N> {
        &self.surface.s
    }

    /// The commanded control with its nominal acceleration, as applied when nothing
    /// stands between the controller and the plant.
    pub fn applied(&self) -> AppliedControl<T, N> {
        AppliedControl {
            u: self.u,
            nominal_acceleration: self.nominal_acceleration,
        }
    }
}

/// A sliding-mode controller composed of a nominal model, a sliding surface, a reaching
/// law, an adaptation law for the switching gain, and a disturbance observer.
///
/// With the surface's ṡ = Γ ë1 + ψ (see [`SlidingSurface`]) and the nominal model
/// ẋ2 = Q(x) + P(x) u + F (Eq. 4), the control
///
/// u_eq = P⁻¹(x) [−Q(x) + ẋ2d − Γ⁻¹ψ]             (Eq. 20, Γ = I and ψ = c ė1 there)
/// u_sw = P⁻¹(x) [r(s; K) − F̂]                    (Eq. 21, r the reaching law)
///
/// gives ṡ = Γ (r(s; K) + F − F̂). Since P⁻¹ = M0 and −P⁻¹Q = C0 q̇ + G0, it is computed as
/// u = M0 (q̈_d − Γ⁻¹ψ + r − F̂) + C0 q̇ + G0, without inverting M0.
///
/// Its state is the tuple of its parts' states (surface, law, adaptation, observer).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SlidingModeController<M, S, R, A, O> {
    /// The nominal model M0, C0, G0.
    pub model: M,
    /// The sliding surface.
    pub surface: S,
    /// The reaching law.
    pub law: R,
    /// The switching-gain adaptation (or a fixed gain).
    pub adaptation: A,
    /// The disturbance observer (or [`NullObserver`](crate::observers::NullObserver)).
    pub observer: O,
}

impl<M, S, R, A, O> SlidingModeController<M, S, R, A, O> {
    /// Composes a controller from its parts.
    pub fn new(model: M, surface: S, law: R, adaptation: A, observer: O) -> Self {
        Self {
            model,
            surface,
            law,
            adaptation,
            observer,
        }
    }

    /// The same controller with another surface.
    pub fn with_surface<S2>(self, surface: S2) -> SlidingModeController<M, S2, R, A, O> {
        let Self {
            model,
            law,
            adaptation,
            observer,
            ..
        } = self;
        SlidingModeController::new(model, surface, law, adaptation, observer)
    }

    /// The same controller with another reaching law.
    pub fn with_law<R2>(self, law: R2) -> SlidingModeController<M, S, R2, A, O> {
        let Self {
            model,
            surface,
            adaptation,
            observer,
            ..
        } = self;
        SlidingModeController::new(model, surface, law, adaptation, observer)
    }

    /// The same controller with another adaptation.
    pub fn with_adaptation<A2>(self, adaptation: A2) -> SlidingModeController<M, S, R, A2, O> {
        let Self {
            model,
            surface,
            law,
            observer,
            ..
        } = self;
        SlidingModeController::new(model, surface, law, adaptation, observer)
    }

    /// The same controller with another observer.
    pub fn with_observer<O2>(self, observer: O2) -> SlidingModeController<M, S, R, A, O2> {
        let Self {
            model,
            surface,
            law,
            adaptation,
            ..
        } = self;
        SlidingModeController::new(model, surface, law, adaptation, observer)
    }
}

/// A controller the simulator can run: its state, its control and its state's rate.
///
/// [`SlidingModeController`] implements it for any composition of parts; a user's own
/// controller structure can implement it directly.
pub trait Controller<T: Real, const N: usize> {
    /// The controller's continuous state (for [`SlidingModeController`], the tuple of its
    /// parts' states).
    type State: OdeState<T>;

    /// The initial controller state at t, x(t), x_d(t).
    fn initial_state(&self, t: T, x: &JointState<T, N>, xd: &DesiredState<T, N>) -> Self::State;

    /// The control of Eq. (20)–(22) at time `t`, state `x`, reference `xd` and
    /// controller state `c`.
    ///
    /// # Errors
    /// A model error; for [`SlidingModeController`], also a non-finite control:
    /// [`ModelError::NonFiniteInput`] naming the measured or desired quantity (`q`, `qd`,
    /// `q_d`, `qd_d`, `qdd_d`) and joint when one is NaN or infinite, else
    /// [`ModelError::NonFiniteOutput`] (a component produced it from finite inputs).
    fn control(
        &self,
        t: T,
        x: &JointState<T, N>,
        xd: &DesiredState<T, N>,
        c: &Self::State,
    ) -> Result<ControlOutput<T, N>, ModelError>;

    /// d/dt of the controller state, given the output of [`control`](Self::control) at
    /// the same state and the control actually applied (with its nominal acceleration).
    fn state_rate(
        &self,
        c: &Self::State,
        out: &ControlOutput<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State;

    /// Exposes the named signals of one evaluation for recording.
    fn signals(&self, c: &Self::State, out: &ControlOutput<T, N>, sink: &mut dyn SignalSink<T, N>);

    /// The nominal model's acceleration Q(x) + P(x) u, for the simulator's record of the
    /// true F (Eq. 6) and for a control that differs from the commanded one.
    fn nominal_acceleration(
        &self,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError>;

    /// The torque that reaches the plant when the controller outputs `out` at state `c`:
    /// the commanded `out.u`, unless actuators stand between the controller and the plant
    /// ([`Instrumented`]). The simulator applies this torque.
    #[inline]
    fn torque(&self, c: &Self::State, out: &ControlOutput<T, N>) -> SVector<T, N> {
        let _ = c;
        out.u
    }

    /// d/dt of the controller state inside the closed loop, where the plant's true state
    /// `x` is known too: [`state_rate`](Self::state_rate), unless part of the state is
    /// driven by the plant itself (a sensor's delay line, [`Instrumented`]). The simulator
    /// calls this one.
    #[inline]
    fn loop_state_rate(
        &self,
        x: &JointState<T, N>,
        c: &Self::State,
        out: &ControlOutput<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State {
        let _ = x;
        self.state_rate(c, out, applied)
    }
}

/// The state of a [`SlidingModeController`]: (surface, law, adaptation, observer).
pub type SmcState<T, const N: usize, S, R, A, O> = (
    <S as SlidingSurface<T, N>>::State,
    <R as ReachingLaw<T, N>>::State,
    <A as AdaptationLaw<T, N>>::State,
    <O as Observer<T, N>>::State,
);

impl<M, S, R, A, O> SlidingModeController<M, S, R, A, O> {
    fn reaching_context<'a, T: Real, const N: usize>(
        gain: &'a SVector<T, N>,
        ctx: &'a Context<T, N>,
        law_state: &'a R::State,
    ) -> ReachingContext<'a, T, N, R::State>
    where
        R: ReachingLaw<T, N>,
    {
        ReachingContext {
            gain,
            error: &ctx.error,
            state: &ctx.x,
            law_state,
        }
    }
}

impl<T, const N: usize, M, S, R, A, O> Controller<T, N> for SlidingModeController<M, S, R, A, O>
where
    T: Real,
    M: RobotModel<T, N>,
    S: SlidingSurface<T, N>,
    R: ReachingLaw<T, N>,
    A: AdaptationLaw<T, N>,
    O: Observer<T, N>,
{
    type State = SmcState<T, N, S, R, A, O>;

    fn initial_state(&self, t: T, x: &JointState<T, N>, xd: &DesiredState<T, N>) -> Self::State {
        let ctx = Context::new(&self.model, t, x, xd);
        (
            self.surface.initial_state(&ctx),
            self.law.initial_state(),
            self.adaptation.initial_state(),
            self.observer.initial_state(&ctx),
        )
    }

    #[inline]
    fn control(
        &self,
        t: T,
        x: &JointState<T, N>,
        xd: &DesiredState<T, N>,
        c: &Self::State,
    ) -> Result<ControlOutput<T, N>, ModelError> {
        let ctx = Context::new(&self.model, t, x, xd);
        let surface = self.surface.evaluate(&c.0, &ctx);
        let gain = self.adaptation.gain(&c.2);
        let f_hat = self.observer.estimate(&c.3, &ctx);
        let (r, regressor) = self
            .law
            .rate_and_regressor(&surface.s, &Self::reaching_context(&gain, &ctx, &c.1));
        // Eq. (20): P⁻¹[−Q + ẋ2d − Γ⁻¹ψ] = M0 (q̈_d − Γ⁻¹ψ) + C0 q̇ + G0.
        let u_eq = ctx.mass * (xd.qdd - surface.psi_over_gamma) + ctx.bias;
        // Eq. (21): P⁻¹[r(s) − F̂].
        let u_sw = ctx.mass * (r - f_hat);
        let u = u_eq + u_sw;
        // One check on the hot path; the culprit is looked for only on failure.
        if !u.max_abs().is_finite() {
            return Err(non_finite_control(x, xd, &u));
        }
        let nominal_acceleration = xd.qdd - surface.psi_over_gamma + r - f_hat;
        Ok(ControlOutput {
            u,
            u_eq,
            u_sw,
            surface,
            reaching_rate: r,
            regressor,
            gain,
            f_hat,
            context: ctx,
            nominal_acceleration,
        })
    }

    #[inline]
    fn state_rate(
        &self,
        c: &Self::State,
        out: &ControlOutput<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> Self::State {
        let ctx = &out.context;
        let s = &out.surface.s;
        (
            self.surface.state_rate(&c.0, ctx),
            self.law
                .state_rate(s, &Self::reaching_context(&out.gain, ctx, &c.1)),
            self.adaptation.state_rate(&c.2, s, &out.regressor),
            self.observer.state_rate(&c.3, ctx, applied),
        )
    }

    /// s, u_eq, u_sw, F̂ and K, then each part's own signals.
    fn signals(&self, c: &Self::State, out: &ControlOutput<T, N>, sink: &mut dyn SignalSink<T, N>) {
        sink.signal("s", &out.surface.s);
        sink.signal("u_eq", &out.u_eq);
        sink.signal("u_sw", &out.u_sw);
        sink.signal("F_hat", &out.f_hat);
        sink.signal("K", &out.gain);
        self.surface.signals(&c.0, sink);
        self.law.signals(&c.1, sink);
        self.adaptation.signals(&c.2, sink);
        self.observer.signals(&c.3, &out.context, sink);
    }

    fn nominal_acceleration(
        &self,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        self.model.forward_dynamics(&x.q, &x.qd, u)
    }
}
