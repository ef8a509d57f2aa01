//! The closed loop plant + controller + reference, and its simulation.

use super::config::{Integrator, SimConfig, step_count, steps_per};
use super::error::{FailureKind, SimError, SimFailure};
use super::ode::{AdaptiveFailure, DormandPrince, rk4_step, rk4_step_from};
use super::trajectory::{Sample, TRUE_DISTURBANCE, Trajectory};
use crate::context::SignalSink;
use crate::controller::{ControlOutput, Controller, SlidingModeController};
use crate::error::ModelError;
use crate::plants::{PerturbedPlant, Plant};
use crate::reference::Reference;
use crate::scalar::{Real, lit, to_f64};
use crate::state::{DesiredState, JointState, OdeState, nan_max};
use nalgebra::SVector;

/// The full closed-loop state: plant (q, q̇) and the controller's state `C` (for the
/// composed SMC, the tuple of its parts' states).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopState<T: Real, const N: usize, C> {
    /// Plant state.
    pub x: JointState<T, N>,
    /// Controller state.
    pub c: C,
}

impl<T: Real, const N: usize, C: OdeState<T>> OdeState<T> for LoopState<T, N, C> {
    fn zero() -> Self {
        Self {
            x: JointState::zero(),
            c: C::zero(),
        }
    }
    fn axpy(&self, h: T, d: &Self) -> Self {
        Self {
            x: self.x.axpy(h, &d.x),
            c: self.c.axpy(h, &d.c),
        }
    }
    fn values(&self) -> impl Iterator<Item = T> + '_ {
        self.x.values().chain(self.c.values())
    }
    fn from_values(values: &mut impl Iterator<Item = T>) -> Option<Self> {
        Some(Self {
            x: JointState::from_values(values)?,
            c: C::from_values(values)?,
        })
    }
    fn max_abs(&self) -> T {
        nan_max(self.x.max_abs(), self.c.max_abs())
    }
}

/// A plant driven by a controller tracking a reference.
#[derive(Debug, Clone, Copy)]
pub struct ClosedLoop<P, C, R> {
    /// The true system.
    pub plant: P,
    /// The controller.
    pub controller: C,
    /// The desired trajectory.
    pub reference: R,
    /// Whether the plant's nominal model is the controller's, so that one evaluation of
    /// it (the controller's [`Context`](crate::context::Context)) serves both.
    shares_nominal: bool,
}

/// The closed-loop state of controller `C` on `N` joints.
pub type StateOf<T, const N: usize, C> = LoopState<T, N, <C as Controller<T, N>>::State>;

/// One evaluation of the closed loop at (t, y).
#[derive(Debug, Clone, Copy)]
pub struct LoopEvaluation<T: Real, const N: usize, C> {
    /// dy/dt.
    pub derivative: LoopState<T, N, C>,
    /// The controller's output.
    pub output: ControlOutput<T, N>,
}

impl<T: Real, const N: usize, C> LoopEvaluation<T, N, C> {
    /// The true lumped disturbance F = q̈ − (Q + P u) (Eq. 6) at this evaluation.
    pub fn true_disturbance(&self) -> SVector<T, N> {
        self.derivative.x.qd - self.output.nominal_acceleration
    }
}

impl<P, C, R> ClosedLoop<P, C, R> {
    /// Composes a closed loop.
    pub fn new(plant: P, controller: C, reference: R) -> Self {
        Self {
            plant,
            controller,
            reference,
            shares_nominal: false,
        }
    }

    /// `true` when the loop evaluates the nominal model once per stage for the controller
    /// and the plant (see [`sharing_nominal_model`](Self::sharing_nominal_model)).
    pub fn shares_nominal_model(&self) -> bool {
        self.shares_nominal
    }
}

impl<M: PartialEq, U, D, S, L, A, O, R>
    ClosedLoop<PerturbedPlant<M, U, D>, SlidingModeController<M, S, L, A, O>, R>
{
    /// Lets the plant reuse the controller's evaluation of the nominal model M0(q),
    /// b0(q, q̇) (its trigonometry) at every stage, when the plant's nominal model equals
    /// the controller's — checked here, so a loop whose models differ keeps evaluating
    /// both. The results are the same to the last bit (the plant solves with the same
    /// M0 and b0 it would compute). Call it again after changing either model.
    pub fn sharing_nominal_model(mut self) -> Self {
        self.shares_nominal = self.plant.nominal == self.controller.model;
        self
    }
}

impl<P, C, R> ClosedLoop<P, C, R> {
    /// The initial closed-loop state for plant state `x0` at t = 0.
    pub fn initial_state<T: Real, const N: usize>(&self, x0: JointState<T, N>) -> StateOf<T, N, C>
    where
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let xd = self.reference.desired(T::zero());
        LoopState {
            x: x0,
            c: self.controller.initial_state(T::zero(), &x0, &xd),
        }
    }

    /// The closed-loop right-hand side at (t, y): plant and controller evolve together.
    #[inline]
    pub fn evaluate<T: Real, const N: usize>(
        &self,
        t: T,
        y: &StateOf<T, N, C>,
    ) -> Result<LoopEvaluation<T, N, C::State>, ModelError>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        self.evaluate_at(t, &self.reference.desired(t), y)
    }

    /// [`evaluate`](Self::evaluate) with the reference x_d(t) already evaluated (always
    /// inlined: returned through a call, its output is copied three times).
    #[inline(always)]
    fn evaluate_at<T: Real, const N: usize>(
        &self,
        t: T,
        xd: &DesiredState<T, N>,
        y: &StateOf<T, N, C>,
    ) -> Result<LoopEvaluation<T, N, C::State>, ModelError>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
    {
        let output = self.controller.control(t, &y.x, xd, &y.c)?;
        let torque = self.controller.torque(&y.c, &output);
        let qdd = if self.shares_nominal {
            let ctx = &output.context;
            self.plant
                .acceleration_with_nominal(t, &y.x, &torque, &ctx.mass, &ctx.bias)?
        } else {
            self.plant.acceleration(t, &y.x, &torque)?
        };
        let c = self
            .controller
            .loop_state_rate(&y.x, &y.c, &output, &output.applied());
        Ok(LoopEvaluation {
            derivative: LoopState {
                x: JointState { q: y.x.qd, qd: qdd },
                c,
            },
            output,
        })
    }

    /// dy/dt only.
    #[inline]
    pub fn derivative<T: Real, const N: usize>(
        &self,
        t: T,
        y: &StateOf<T, N, C>,
    ) -> Result<StateOf<T, N, C>, ModelError>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        self.evaluate(t, y).map(|e| e.derivative)
    }

    /// One RK4 step of the continuous-time closed loop.
    pub fn rk4_step<T: Real, const N: usize>(
        &self,
        t: T,
        y: &StateOf<T, N, C>,
        h: T,
    ) -> Result<StateOf<T, N, C>, ModelError>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let mut memo = ReferenceMemo::default();
        let k1 = self.evaluate_at(t, &memo.desired(&self.reference, t), y)?;
        self.rk4_step_from(&mut memo, t, y, h, &k1.derivative)
    }

    /// An RK4 step given its first stage; stages 2 and 3 share one evaluation of the
    /// reference at t + h/2, and the memo keeps x_d(t + h) for the next evaluation.
    #[inline]
    fn rk4_step_from<T: Real, const N: usize>(
        &self,
        memo: &mut ReferenceMemo<T, N>,
        t: T,
        y: &StateOf<T, N, C>,
        h: T,
        k1: &StateOf<T, N, C>,
    ) -> Result<StateOf<T, N, C>, ModelError>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let mut f = |t, y: &StateOf<T, N, C>| {
            let xd = memo.desired(&self.reference, t);
            self.evaluate_at(t, &xd, y).map(|e| e.derivative)
        };
        rk4_step_from(&mut f, t, y, h, k1)
    }

    /// Simulates from plant state `x0` at t = 0 over the configured horizon.
    ///
    /// Memory: the trajectory's buffers, sized from the configuration before the first
    /// step; the stepping itself does not allocate. A non-finite or too-large state, a
    /// failed model evaluation or a collapsed adaptive step returns [`SimError`] with the
    /// time, the state and the trajectory recorded so far.
    ///
    /// With RK4 the evaluation at each step's end serves both the record and the next
    /// step's first stage, so recording costs no extra evaluation.
    pub fn simulate<T: Real, const N: usize>(
        &self,
        x0: JointState<T, N>,
        cfg: &SimConfig<T>,
    ) -> Result<Trajectory<T, N>, SimError<T, N>>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let y0 = self.initial_state(x0);
        let mut rec = Recorder {
            traj: Trajectory::default(),
            bound: cfg.divergence_bound(),
            memory_limit: cfg.memory_limit(),
        };
        if !y0.is_finite() {
            let source = "initial state";
            return Err(rec.fail(FailureKind::NonFinite { source }, T::zero(), &y0));
        }
        match *cfg.integrator() {
            Integrator::Rk4 { step } => {
                let (n, per) = step_counts(cfg, step);
                rec.allocate(self, n / per + 2, &y0)?;
                let mut y = y0;
                let mut memo = ReferenceMemo::default();
                let mut ev = self
                    .evaluate(T::zero(), &y)
                    .map_err(|e| rec.fail(FailureKind::Model(e), T::zero(), &y))?;
                rec.record(self, T::zero(), &y, &ev.output, &ev.true_disturbance())?;
                for i in 1..=n {
                    let t0 = time_at(i - 1, step, cfg.t_final());
                    let t1 = time_at(i, step, cfg.t_final());
                    let prev = y;
                    y = self
                        .rk4_step_from(&mut memo, t0, &y, t1 - t0, &ev.derivative)
                        .map_err(|e| rec.fail(self.model_failure(e, t0, t1, &y), t0, &y))?;
                    rec.check(t1, &y, || {
                        self.non_finite_in_step(t0, t1, &prev).unwrap_or("state")
                    })?;
                    let xd = memo.desired(&self.reference, t1);
                    ev = self
                        .evaluate_at(t1, &xd, &y)
                        .map_err(|e| rec.fail(FailureKind::Model(e), t1, &y))?;
                    if i % per == 0 || i == n {
                        rec.record(self, t1, &y, &ev.output, &ev.true_disturbance())?;
                    }
                }
            }
            Integrator::DormandPrince(tol) => {
                let n = cfg.output_count();
                rec.allocate(self, n + 1, &y0)?;
                let mut y = y0;
                rec.record_evaluated(self, T::zero(), &y)?;
                let mut dp = DormandPrince::prevalidated(tol);
                if let Some(steps) = cfg.step_limit() {
                    dp = dp.with_step_limit(steps);
                }
                let mut f = |t, y: &StateOf<T, N, C>| self.derivative(t, y);
                for k in 1..=n {
                    let t0 = time_at(k - 1, cfg.output_interval(), cfg.t_final());
                    let t1 = time_at(k, cfg.output_interval(), cfg.t_final());
                    let prev = y;
                    y = dp.advance(&mut f, t0, y, t1).map_err(|e| match e {
                        AdaptiveFailure::Rhs { t, y, error } => {
                            rec.fail(FailureKind::Model(error), t, &y)
                        }
                        AdaptiveFailure::StepSizeUnderflow { t, y, h } => {
                            rec.fail(FailureKind::StepSizeUnderflow { h }, t, &y)
                        }
                        AdaptiveFailure::StepLimit { t, y, steps } => {
                            rec.fail(FailureKind::StepLimit { steps }, t, &y)
                        }
                    })?;
                    rec.check(t1, &y, || {
                        self.non_finite_in_step(t0, t1, &prev).unwrap_or("state")
                    })?;
                    rec.record_evaluated(self, t1, &y)?;
                }
            }
            Integrator::SampledData { period, substeps } => {
                let (n, per) = step_counts(cfg, period);
                rec.allocate(self, n / per + 2, &y0)?;
                let h_sub = lit::<T>(1.0 / substeps as f64);
                let mut y = y0;
                for i in 0..n {
                    let t0 = time_at(i, period, cfg.t_final());
                    let t1 = time_at(i + 1, period, cfg.t_final());
                    // The controller samples x(t0) and holds u until t1.
                    let xd = self.reference.desired(t0);
                    let out = self
                        .controller
                        .control(t0, &y.x, &xd, &y.c)
                        .map_err(|e| rec.fail(FailureKind::Model(e), t0, &y))?;
                    if i % per == 0 {
                        rec.record_output(self, t0, &y, &out)?;
                    }
                    let rate = self
                        .controller
                        .loop_state_rate(&y.x, &y.c, &out, &out.applied());
                    let torque = self.controller.torque(&y.c, &out);
                    let mut f = |t, x: &JointState<T, N>| {
                        self.plant
                            .acceleration(t, x, &torque)
                            .map(|qdd| JointState { q: x.qd, qd: qdd })
                    };
                    let h = (t1 - t0) * h_sub;
                    let mut x = y.x;
                    for j in 0..substeps {
                        let tj = t0 + h * lit(j as f64);
                        x = rk4_step(&mut f, tj, &x, h)
                            .map_err(|e| rec.fail(FailureKind::Model(e), tj, &y))?;
                    }
                    // Forward-Euler update of the digital controller's states.
                    let prev = y;
                    y = LoopState {
                        x,
                        c: y.c.axpy(t1 - t0, &rate),
                    };
                    rec.check(t1, &y, || {
                        self.non_finite_in_step(t0, t1, &prev).unwrap_or("state")
                    })?;
                }
                rec.record_evaluated(self, cfg.t_final(), &y)?;
            }
        }
        Ok(rec.traj)
    }
}

impl<P, C, R> ClosedLoop<P, C, R> {
    /// Which component gives a non-finite value at (t, y): the reference, the control,
    /// the plant's acceleration or the controller's state rate (`None` if all are finite
    /// there). Run only on failure.
    fn non_finite_at<T: Real, const N: usize>(
        &self,
        t: T,
        y: &StateOf<T, N, C>,
    ) -> Option<&'static str>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let xd = self.reference.desired(t);
        let finite = |v: &SVector<T, N>| v.max_abs().is_finite();
        if !(finite(&xd.q) && finite(&xd.qd) && finite(&xd.qdd)) {
            return Some("reference");
        }
        let out = match self.controller.control(t, &y.x, &xd, &y.c) {
            Ok(out) => out,
            Err(ModelError::NonFiniteInput { .. } | ModelError::NonFiniteOutput { .. }) => {
                return Some("control");
            }
            Err(_) => return None,
        };
        if !finite(&out.u) {
            return Some("control");
        }
        let torque = self.controller.torque(&y.c, &out);
        if !finite(&torque) {
            return Some("actuator torque");
        }
        if let Ok(a) = self.plant.acceleration(t, &y.x, &torque)
            && !finite(&a)
        {
            return Some("plant acceleration");
        }
        if !self
            .controller
            .loop_state_rate(&y.x, &y.c, &out, &out.applied())
            .is_finite()
        {
            return Some("controller state rate");
        }
        None
    }

    /// A model error in the step from (t0, y0): a non-finite input (e.g. a NaN reference
    /// that made the mass matrix undefined) when one is found, else the model error.
    fn model_failure<T: Real, const N: usize>(
        &self,
        error: ModelError,
        t0: T,
        t1: T,
        y0: &StateOf<T, N, C>,
    ) -> FailureKind<T>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        match self.non_finite_in_step(t0, t1, y0) {
            Some(source) => FailureKind::NonFinite { source },
            None => FailureKind::Model(error),
        }
    }

    /// The component behind a non-finite value in the step from (t0, y0) to t1, looked
    /// for at both ends of the step.
    fn non_finite_in_step<T: Real, const N: usize>(
        &self,
        t0: T,
        t1: T,
        y0: &StateOf<T, N, C>,
    ) -> Option<&'static str>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        self.non_finite_at(t0, y0)
            .or_else(|| self.non_finite_at(t1, y0))
    }
}

/// (number of steps to reach t_final, steps per output interval); both bounded at the
/// configuration's construction.
fn step_counts<T: Real>(cfg: &SimConfig<T>, step: T) -> (usize, usize) {
    let per = steps_per(cfg.output_interval(), step).unwrap_or(1);
    (
        step_count(to_f64(cfg.t_final()), to_f64(step)) as usize,
        per,
    )
}

/// t = i·h, computed from the index (no accumulated round-off), capped at t_final.
fn time_at<T: Real>(i: usize, h: T, t_final: T) -> T {
    (h * lit(i as f64)).min(t_final)
}

/// The last evaluation of the reference, reused when the same time comes again (RK4's
/// stages 2 and 3 share t + h/2; a step's last stage and the next step's first share t).
struct ReferenceMemo<T: Real, const N: usize> {
    last: Option<(T, DesiredState<T, N>)>,
}

impl<T: Real, const N: usize> Default for ReferenceMemo<T, N> {
    fn default() -> Self {
        Self { last: None }
    }
}

impl<T: Real, const N: usize> ReferenceMemo<T, N> {
    #[inline]
    fn desired<R: Reference<T, N>>(&mut self, reference: &R, t: T) -> DesiredState<T, N> {
        match self.last {
            Some((tl, xd)) if tl == t => xd,
            _ => {
                let xd = reference.desired(t);
                self.last = Some((t, xd));
                xd
            }
        }
    }
}

/// Counts the signals a controller exposes (to size the recording before the run).
struct SignalCount(usize);

impl<T: Real, const N: usize> SignalSink<T, N> for SignalCount {
    fn signal(&mut self, _: &'static str, _: &SVector<T, N>) {
        self.0 += 1;
    }
}

struct Recorder<T: Real, const N: usize> {
    traj: Trajectory<T, N>,
    bound: T,
    memory_limit: usize,
}

impl<T: Real, const N: usize> Recorder<T, N> {
    fn fail<S: OdeState<T>>(
        &mut self,
        kind: FailureKind<T>,
        t: T,
        y: &LoopState<T, N, S>,
    ) -> SimError<T, N> {
        SimError(Box::new(SimFailure {
            kind,
            t,
            state: y.x,
            controller: y.c.values().collect(),
            trajectory: core::mem::take(&mut self.traj),
        }))
    }

    /// Divergence test of the state reached at `t`; `source` names the component behind
    /// a non-finite value (evaluated only then).
    fn check<S: OdeState<T>>(
        &mut self,
        t: T,
        y: &LoopState<T, N, S>,
        source: impl FnOnce() -> &'static str,
    ) -> Result<(), SimError<T, N>> {
        let size = y.max_abs();
        if size.is_finite() && size <= self.bound {
            Ok(())
        } else if size.is_finite() {
            Err(self.fail(FailureKind::Diverged, t, y))
        } else {
            let source = source();
            Err(self.fail(FailureKind::NonFinite { source }, t, y))
        }
    }

    /// Sizes the trajectory for `n` samples of the controller's signals at y0 (+ F).
    fn allocate<P, C, R>(
        &mut self,
        cl: &ClosedLoop<P, C, R>,
        n: usize,
        y0: &StateOf<T, N, C>,
    ) -> Result<(), SimError<T, N>>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let xd = cl.reference.desired(T::zero());
        let out = cl
            .controller
            .control(T::zero(), &y0.x, &xd, &y0.c)
            .map_err(|e| self.fail(FailureKind::Model(e), T::zero(), y0))?;
        let mut count = SignalCount(1);
        cl.controller.signals(&y0.c, &out, &mut count);
        let per_sample =
            core::mem::size_of::<Sample<T, N>>() + count.0 * core::mem::size_of::<SVector<T, N>>();
        let bytes = n.saturating_mul(per_sample);
        if bytes > self.memory_limit {
            let limit = self.memory_limit;
            return Err(self.fail(
                FailureKind::RecordingTooLarge { bytes, limit },
                T::zero(),
                y0,
            ));
        }
        self.traj = Trajectory::with_capacity(n, count.0);
        Ok(())
    }

    /// Records (t, y), evaluating the loop there.
    fn record_evaluated<P, C, R>(
        &mut self,
        cl: &ClosedLoop<P, C, R>,
        t: T,
        y: &StateOf<T, N, C>,
    ) -> Result<(), SimError<T, N>>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let ev = cl
            .evaluate(t, y)
            .map_err(|e| self.fail(FailureKind::Model(e), t, y))?;
        self.record(cl, t, y, &ev.output, &ev.true_disturbance())
    }

    /// Records (t, y) with the control `out` held there (sampled data): the plant's
    /// acceleration under the torque that reaches it gives the true F.
    fn record_output<P, C, R>(
        &mut self,
        cl: &ClosedLoop<P, C, R>,
        t: T,
        y: &StateOf<T, N, C>,
        out: &ControlOutput<T, N>,
    ) -> Result<(), SimError<T, N>>
    where
        P: Plant<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let qdd = cl
            .plant
            .acceleration(t, &y.x, &cl.controller.torque(&y.c, out))
            .map_err(|e| self.fail(FailureKind::Model(e), t, y))?;
        self.record(cl, t, y, out, &(qdd - out.nominal_acceleration))
    }

    /// Records (t, y) with the control `out` applied there and the true F (Eq. 6).
    fn record<P, C, R>(
        &mut self,
        cl: &ClosedLoop<P, C, R>,
        t: T,
        y: &StateOf<T, N, C>,
        out: &ControlOutput<T, N>,
        f_true: &SVector<T, N>,
    ) -> Result<(), SimError<T, N>>
    where
        C: Controller<T, N>,
    {
        let xd = &out.context.xd;
        let sample = Sample {
            t,
            q: y.x.q,
            qd: y.x.qd,
            q_d: xd.q,
            qd_d: xd.qd,
            u: cl.controller.torque(&y.c, out),
        };
        let pushed = self.traj.push(sample, |sink| {
            cl.controller.signals(&y.c, out, sink);
            sink.signal(TRUE_DISTURBANCE, f_true);
        });
        if pushed {
            Ok(())
        } else {
            Err(self.fail(FailureKind::InconsistentSignals, t, y))
        }
    }
}
