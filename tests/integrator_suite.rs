//! One integrator suite run on every scheme (Drake's habit): RK4 (`ode::rk4_step`, and the
//! simulator's RK4 loop), Dormand–Prince (its 5th-order solution at fixed steps, and
//! adaptive), and sampled-data control. Problems whose right-hand side depends on y, with
//! known solutions; the measured order of convergence; output times; failure paths.

use nalgebra::{SMatrix, SVector, Vector1, Vector2};
use slidemode::context::{AppliedControl, Context, SignalSink};
use slidemode::controller::{ControlOutput, Controller};
use slidemode::error::ModelError;
use slidemode::plants::Plant;
use slidemode::reference::Reference;
use slidemode::sim::ode::{DormandPrince, rk4_step};
use slidemode::sim::{ClosedLoop, FailureKind, Integrator, SimConfig, Tolerances};
use slidemode::state::{DesiredState, JointState};
use slidemode::surfaces::SurfaceValue;

/// A problem ẏ = f(t, y) on y ∈ ℝ² with its exact solution.
struct Problem {
    name: &'static str,
    f: fn(f64, &Vector2<f64>) -> Vector2<f64>,
    exact: fn(f64) -> Vector2<f64>,
    t_end: f64,
}

/// Damped oscillator ÿ = −ω²y − 2ζωẏ (ω = 2, ζ = 0.1), y(0) = 1, ẏ(0) = 0:
/// y = e^{−ζωt}(cos ω_d t + (ζω/ω_d) sin ω_d t), ω_d = ω√(1 − ζ²).
fn damped(_t: f64, y: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(y[1], -4.0 * y[0] - 0.4 * y[1])
}
fn damped_exact(t: f64) -> Vector2<f64> {
    let (zw, wd) = (0.2, 2.0 * (1.0f64 - 0.01).sqrt());
    let e = (-zw * t).exp();
    let (s, c) = (wd * t).sin_cos();
    let y = e * (c + zw / wd * s);
    // ẏ = −e^{−ζωt}(ω²/ω_d) sin ω_d t.
    Vector2::new(y, -e * 4.0 / wd * s)
}

/// Logistic ẏ1 = y1(1 − y1), y1(0) = 0.1 (y1 = 1/(1 + 9e^{−t})), beside ẏ2 = −y1 y2,
/// y2(0) = 1: ln y2 = −∫y1 = −ln((e^t + 9)/10), so y2 = 10/(e^t + 9).
fn logistic(_t: f64, y: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(y[0] * (1.0 - y[0]), -y[0] * y[1])
}
fn logistic_exact(t: f64) -> Vector2<f64> {
    Vector2::new(1.0 / (1.0 + 9.0 * (-t).exp()), 10.0 / (t.exp() + 9.0))
}

/// Forced and time-varying: ẏ1 = −y1 + sin t, y1(0) = ½ (y1 = (sin t − cos t)/2 + e^{−t});
/// ẏ2 = −cos(t)·y2, y2(0) = 1 (y2 = e^{−sin t}). Its stages see t, so a wrong stage time
/// shows.
fn forced(t: f64, y: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-y[0] + t.sin(), -t.cos() * y[1])
}
fn forced_exact(t: f64) -> Vector2<f64> {
    Vector2::new(0.5 * (t.sin() - t.cos()) + (-t).exp(), (-t.sin()).exp())
}

const PROBLEMS: [Problem; 3] = [
    Problem {
        name: "damped oscillator",
        f: damped,
        exact: damped_exact,
        t_end: 5.0,
    },
    Problem {
        name: "logistic + coupled decay",
        f: logistic,
        exact: logistic_exact,
        t_end: 4.0,
    },
    Problem {
        name: "forced, time-varying",
        f: forced,
        exact: forced_exact,
        t_end: 3.0,
    },
];

/// The error at t_end with fixed step h.
type Scheme = fn(&Problem, f64) -> f64;

fn rk4(p: &Problem, h: f64) -> f64 {
    let n = (p.t_end / h).round() as usize;
    let mut f = |t, y: &Vector2<f64>| Ok::<_, ()>((p.f)(t, y));
    let mut y = (p.exact)(0.0);
    for i in 0..n {
        y = rk4_step(&mut f, i as f64 * h, &y, h).unwrap();
    }
    (y - (p.exact)(p.t_end)).amax()
}

/// Dormand–Prince with tolerances no step can fail: every step is `max_step` = h, so this
/// is its 5th-order propagated solution at a fixed step.
fn dopri_fixed(p: &Problem, h: f64) -> f64 {
    let mut f = |t, y: &Vector2<f64>| Ok::<_, ()>((p.f)(t, y));
    let tol = Tolerances {
        rtol: 1e30,
        atol: 1e30,
        initial_step: h,
        min_step: h / 10.0,
        max_step: h,
    };
    let mut dp = DormandPrince::new(tol).unwrap();
    let y = dp.advance(&mut f, 0.0, (p.exact)(0.0), p.t_end).unwrap();
    assert_eq!(dp.stats().rejected, 0);
    assert_eq!(dp.stats().accepted, (p.t_end / h).round() as usize);
    (y - (p.exact)(p.t_end)).amax()
}

/// log2(e(h)/e(h/2)) over h, h/2, h/4: the measured orders.
fn orders(scheme: Scheme, p: &Problem, h: f64) -> [f64; 2] {
    let e = [scheme(p, h), scheme(p, h / 2.0), scheme(p, h / 4.0)];
    [(e[0] / e[1]).log2(), (e[1] / e[2]).log2()]
}

#[test]
fn rk4_converges_at_order_four_on_y_dependent_problems() {
    for p in &PROBLEMS {
        for (k, o) in orders(rk4, p, 0.1).iter().enumerate() {
            assert!(
                (3.8..4.3).contains(o),
                "{}: order {o} at halving {k}",
                p.name
            );
        }
    }
}

#[test]
fn dormand_prince_converges_at_order_five_on_y_dependent_problems() {
    for p in &PROBLEMS {
        for (k, o) in orders(dopri_fixed, p, 0.1).iter().enumerate() {
            assert!(
                (4.7..5.6).contains(o),
                "{}: order {o} at halving {k}",
                p.name
            );
        }
    }
}

#[test]
fn adaptive_dormand_prince_meets_its_tolerance_and_lands_on_the_end() {
    for p in &PROBLEMS {
        for rtol in [1e-6, 1e-9] {
            let mut f = |t, y: &Vector2<f64>| Ok::<_, ()>((p.f)(t, y));
            let tol = Tolerances {
                rtol,
                atol: rtol * 1e-2,
                initial_step: 1e-3,
                min_step: 1e-12,
                max_step: 0.5,
            };
            // A broken step controller fails fast instead of crawling towards min_step.
            let mut dp = DormandPrince::new(tol).unwrap().with_step_limit(1_000_000);
            let y = dp.advance(&mut f, 0.0, (p.exact)(0.0), p.t_end).unwrap();
            let err = (y - (p.exact)(p.t_end)).amax();
            // A local-error controller: the global error is within a few hundred tolerances.
            assert!(err < 300.0 * rtol, "{} at rtol {rtol}: {err}", p.name);
            assert!(err > 0.0);
        }
    }
}

#[test]
fn rk4_conserves_the_pendulums_energy_to_order_four() {
    // θ̈ = −(g/l) sin θ, E = ½θ̇² − (g/l) cos θ; the energy drift over 10 s shrinks by
    // ≈ 2⁴ when h halves.
    let w2 = 9.81;
    let energy = |y: &Vector2<f64>| 0.5 * y[1] * y[1] - w2 * y[0].cos();
    let drift = |h: f64| {
        let mut f = |_t, y: &Vector2<f64>| Ok::<_, ()>(Vector2::new(y[1], -w2 * y[0].sin()));
        let mut y = Vector2::new(2.5, 0.0);
        let e0 = energy(&y);
        for i in 0..(10.0 / h).round() as usize {
            y = rk4_step(&mut f, i as f64 * h, &y, h).unwrap();
        }
        (energy(&y) - e0).abs()
    };
    let (a, b) = (drift(0.02), drift(0.01));
    assert!(a > 1e-9, "drift {a}");
    // At least the method's order; measured ≈ 5 here (the h⁴ term of the energy error
    // nearly averages out over whole swings).
    let order = (a / b).log2();
    assert!((3.8..5.3).contains(&order), "energy drift order {order}");
}

// ---- the simulator's own loops, on the damped oscillator as a 1-DOF plant ----

/// q̈ = −4q − 0.4q̇ + u: the damped oscillator as a plant.
struct Oscillator;

impl Plant<f64, 1> for Oscillator {
    fn acceleration(
        &self,
        _t: f64,
        x: &JointState<f64, 1>,
        u: &Vector1<f64>,
    ) -> Result<Vector1<f64>, ModelError> {
        Ok(Vector1::new(-4.0 * x.q[0] - 0.4 * x.qd[0] + u[0]))
    }
}

/// q̈ = cos t + u, time-varying: from (1, 0) with u = 0, q = 2 − cos t, q̇ = sin t.
struct Forced;

impl Plant<f64, 1> for Forced {
    fn acceleration(
        &self,
        t: f64,
        _: &JointState<f64, 1>,
        u: &Vector1<f64>,
    ) -> Result<Vector1<f64>, ModelError> {
        Ok(Vector1::new(t.cos() + u[0]))
    }
}

/// A plant that fails from t = 0.5 s on.
struct FailsLate;

impl Plant<f64, 1> for FailsLate {
    fn acceleration(
        &self,
        t: f64,
        x: &JointState<f64, 1>,
        u: &Vector1<f64>,
    ) -> Result<Vector1<f64>, ModelError> {
        if t >= 0.5 {
            Err(ModelError::SingularMassMatrix { pivot: 0 })
        } else {
            Oscillator.acceleration(t, x, u)
        }
    }
}

/// q̈ = q̇²: q̇ = 1/(1 − t) from q̇(0) = 1, infinite at t = 1.
struct BlowsUp;

impl Plant<f64, 1> for BlowsUp {
    fn acceleration(
        &self,
        _t: f64,
        x: &JointState<f64, 1>,
        _u: &Vector1<f64>,
    ) -> Result<Vector1<f64>, ModelError> {
        Ok(Vector1::new(x.qd[0] * x.qd[0]))
    }
}

/// A controller with a state that integrates ζ̇ = −ζ + q and applies u = 0, so the plant's
/// solution is known and the controller state's is too (checked through its signal).
struct Watcher;

impl Controller<f64, 1> for Watcher {
    type State = Vector1<f64>;
    fn initial_state(
        &self,
        _: f64,
        _: &JointState<f64, 1>,
        _: &DesiredState<f64, 1>,
    ) -> Vector1<f64> {
        Vector1::zeros()
    }
    fn control(
        &self,
        t: f64,
        x: &JointState<f64, 1>,
        xd: &DesiredState<f64, 1>,
        _: &Vector1<f64>,
    ) -> Result<ControlOutput<f64, 1>, ModelError> {
        let zero = Vector1::zeros();
        Ok(ControlOutput {
            u: zero,
            u_eq: zero,
            u_sw: zero,
            surface: SurfaceValue {
                s: zero,
                gamma: Vector1::new(1.0),
                psi: zero,
                psi_over_gamma: zero,
            },
            reaching_rate: zero,
            regressor: zero,
            gain: zero,
            f_hat: zero,
            context: Context::without_model(t, x, xd),
            nominal_acceleration: zero,
        })
    }
    fn state_rate(
        &self,
        c: &Vector1<f64>,
        out: &ControlOutput<f64, 1>,
        _: &AppliedControl<f64, 1>,
    ) -> Vector1<f64> {
        out.context.x.q - c
    }
    fn signals(
        &self,
        c: &Vector1<f64>,
        _: &ControlOutput<f64, 1>,
        sink: &mut dyn SignalSink<f64, 1>,
    ) {
        sink.signal("zeta", c);
    }
    fn nominal_acceleration(
        &self,
        _: &JointState<f64, 1>,
        _: &Vector1<f64>,
    ) -> Result<Vector1<f64>, ModelError> {
        Ok(Vector1::zeros())
    }
}

struct Rest;

impl Reference<f64, 1> for Rest {
    fn desired(&self, _: f64) -> DesiredState<f64, 1> {
        DesiredState {
            q: Vector1::zeros(),
            qd: Vector1::zeros(),
            qdd: Vector1::zeros(),
        }
    }
}

fn x0() -> JointState<f64, 1> {
    JointState::new(Vector1::new(1.0), Vector1::zeros())
}

fn sim_error<P: Plant<f64, 1>>(plant: P, integrator: Integrator<f64>, interval: f64) -> f64 {
    let cfg = SimConfig::new(5.0, interval, integrator).unwrap();
    let traj = ClosedLoop::new(plant, Watcher, Rest)
        .simulate(x0(), &cfg)
        .unwrap();
    let last = traj.last().unwrap();
    assert_eq!(last.t, 5.0);
    let exact = damped_exact(5.0);
    (Vector2::new(last.q[0], last.qd[0]) - exact).amax()
}

#[test]
fn the_simulators_rk4_loop_converges_at_order_four() {
    // The loop reuses each step's last evaluation as the next step's first stage.
    let e: Vec<f64> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| sim_error(Oscillator, Integrator::Rk4 { step: h }, 0.1))
        .collect();
    for w in e.windows(2) {
        let o = (w[0] / w[1]).log2();
        assert!((3.8..4.3).contains(&o), "order {o} ({e:?})");
    }
}

#[test]
fn sampled_data_substeps_are_taken_at_their_own_times() {
    // A time-varying plant: each substep must see its own t, or the order drops to 1.
    let e: Vec<f64> = [1, 2, 4]
        .iter()
        .map(|&n| {
            let cfg = SimConfig::new(
                5.0,
                0.1,
                Integrator::SampledData {
                    period: 0.1,
                    substeps: n,
                },
            )
            .unwrap();
            let last = *ClosedLoop::new(Forced, Watcher, Rest)
                .simulate(x0(), &cfg)
                .unwrap()
                .last()
                .unwrap();
            let exact = Vector2::new(2.0 - 5f64.cos(), 5f64.sin());
            (Vector2::new(last.q[0], last.qd[0]) - exact).amax()
        })
        .collect();
    for w in e.windows(2) {
        let o = (w[0] / w[1]).log2();
        assert!((3.8..4.3).contains(&o), "order {o} ({e:?})");
    }
}

#[test]
fn sampled_data_plant_substeps_converge_at_order_four() {
    // u = 0 is held, so the plant's RK4 substeps alone set the error.
    let e: Vec<f64> = [1, 2, 4]
        .iter()
        .map(|&n| {
            sim_error(
                Oscillator,
                Integrator::SampledData {
                    period: 0.1,
                    substeps: n,
                },
                0.1,
            )
        })
        .collect();
    for w in e.windows(2) {
        let o = (w[0] / w[1]).log2();
        assert!((3.8..4.3).contains(&o), "order {o} ({e:?})");
    }
}

#[test]
fn adaptive_loop_meets_its_tolerance() {
    let tol = Tolerances {
        rtol: 1e-9,
        atol: 1e-12,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.1,
    };
    assert!(sim_error(Oscillator, Integrator::DormandPrince(tol), 0.1) < 1e-7);
}

#[test]
fn outputs_land_on_multiples_of_the_interval_and_on_t_final() {
    for integrator in [
        Integrator::Rk4 { step: 0.01 },
        Integrator::SampledData {
            period: 0.01,
            substeps: 2,
        },
        Integrator::DormandPrince(Tolerances {
            rtol: 1e-8,
            atol: 1e-10,
            initial_step: 1e-3,
            min_step: 1e-12,
            max_step: 0.05,
        }),
    ] {
        let cfg = SimConfig::new(1.05, 0.1, integrator).unwrap();
        let traj = ClosedLoop::new(Oscillator, Watcher, Rest)
            .simulate(x0(), &cfg)
            .unwrap();
        let t: Vec<f64> = traj.times().collect();
        assert_eq!(t.len(), 12, "{integrator:?}: {t:?}");
        for (k, tk) in t.iter().take(11).enumerate() {
            assert!((tk - 0.1 * k as f64).abs() < 1e-12, "{integrator:?}: {t:?}");
        }
        assert_eq!(t[11], 1.05);
        // The controller's state ζ̇ = −ζ + q is recorded and integrated with the plant:
        // ζ(t) = ∫₀ᵗ e^{−(t−τ)} q(τ) dτ, positive while q > 0 early on.
        let zeta = traj.signal_at("zeta", 3).unwrap()[0];
        assert!(zeta > 0.0 && zeta < 0.3, "ζ(0.3) = {zeta}");
    }
}

#[test]
fn the_controller_state_is_integrated_at_the_schemes_order() {
    // ζ̇ = −ζ + q with q from the oscillator: the largest error over the recorded samples
    // at h and h/2, against a run at h/64.
    let zeta = |h: f64| -> Vec<f64> {
        let cfg = SimConfig::new(4.0, 0.25, Integrator::Rk4 { step: h }).unwrap();
        let traj = ClosedLoop::new(Oscillator, Watcher, Rest)
            .simulate(x0(), &cfg)
            .unwrap();
        traj.signal("zeta").unwrap().map(|z| z[0]).collect()
    };
    let reference = zeta(0.25 / 256.0);
    let err = |h: f64| {
        zeta(h)
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let o = (err(0.0625) / err(0.03125)).log2();
    assert!((3.7..4.4).contains(&o), "order {o}");
}

#[test]
fn failures_name_the_time_and_keep_the_samples_on_every_scheme() {
    let tol = Tolerances {
        rtol: 1e-8,
        atol: 1e-10,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.01,
    };
    for integrator in [
        Integrator::Rk4 { step: 0.01 },
        Integrator::SampledData {
            period: 0.01,
            substeps: 2,
        },
        Integrator::DormandPrince(tol),
    ] {
        let cfg = SimConfig::new(2.0, 0.01, integrator).unwrap();
        // A model error at t = 0.5 s.
        let err = ClosedLoop::new(FailsLate, Watcher, Rest)
            .simulate(x0(), &cfg)
            .unwrap_err();
        assert_eq!(
            err.kind(),
            FailureKind::Model(ModelError::SingularMassMatrix { pivot: 0 }),
            "{integrator:?}"
        );
        assert!(
            err.time() <= 0.5 + 1e-12 && err.time() > 0.45,
            "{integrator:?}: t = {}",
            err.time()
        );
        assert!(
            err.trajectory().len() >= 45,
            "{integrator:?}: {}",
            err.trajectory().len()
        );
        assert!(err.trajectory().last().unwrap().t <= err.time() + 1e-12);
        // A finite-time blow-up at t = 1 s: divergence is caught before, with the state.
        let err = ClosedLoop::new(BlowsUp, Watcher, Rest)
            .simulate(JointState::new(Vector1::zeros(), Vector1::new(1.0)), &cfg)
            .unwrap_err();
        assert_eq!(err.kind(), FailureKind::Diverged, "{integrator:?}");
        // Caught within a step of t = 1 s (|q̇| passes 10⁶ or the stage values overflow).
        assert!(
            (0.99..=1.02).contains(&err.time()),
            "{integrator:?}: t = {}",
            err.time()
        );
        assert!(err.state().qd[0].abs() > 1e6 || !err.state().qd[0].is_finite());
    }
}

#[test]
fn a_collapsing_adaptive_step_is_a_typed_failure() {
    // ẏ = −sgn(y)·1: the discontinuity at y = 0 (t = 1) cannot meet rtol = 1e-12 with a
    // step above 1e-6.
    let mut f =
        |_t: f64, y: &SVector<f64, 1>| Ok::<_, ()>(SMatrix::<f64, 1, 1>::new(-y[0].signum() * 1.0));
    let tol = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
        initial_step: 1e-2,
        min_step: 1e-6,
        max_step: 0.1,
    };
    // The step limit only bounds a broken step control (without `min_step` it would crawl
    // at t = 1); the run fails by underflow long before it.
    let mut dp = DormandPrince::new(tol).unwrap().with_step_limit(100_000);
    let r = dp.advance(&mut f, 0.0, SVector::<f64, 1>::new(1.0), 2.0);
    match r {
        Err(slidemode::sim::ode::AdaptiveFailure::StepSizeUnderflow { t, h, .. }) => {
            assert!((t - 1.0).abs() < 1e-3, "t = {t}");
            assert!(h < 1e-6);
        }
        other => panic!("expected a step-size underflow, got {other:?}"),
    }
}

#[test]
fn the_adaptive_step_limit_stops_a_run_where_it_is_reached() {
    // ẏ = −y from 1 on [0, 10] at rtol = 1e-10 and max_step = 0.1 takes at least 100
    // accepted steps; with a limit of 40 it stops after 40 tried steps, at the time and
    // state reached, which are on the exact solution e^{−t}.
    let mut f = |_t: f64, y: &SVector<f64, 1>| Ok::<_, ()>(-*y);
    let tol = Tolerances {
        rtol: 1e-10,
        atol: 1e-12,
        initial_step: 1e-3,
        min_step: 1e-9,
        max_step: 0.1,
    };
    let mut dp = DormandPrince::new(tol).unwrap().with_step_limit(40);
    match dp.advance(&mut f, 0.0, SVector::<f64, 1>::new(1.0), 10.0) {
        Err(slidemode::sim::ode::AdaptiveFailure::StepLimit { t, y, steps }) => {
            assert_eq!(steps, 40);
            assert_eq!(dp.stats().accepted + dp.stats().rejected, 40);
            assert!(t > 0.0 && t < 10.0, "t = {t}");
            assert!((y[0] - (-t).exp()).abs() < 1e-8, "y({t}) = {}", y[0]);
        }
        other => panic!("expected the step limit, got {other:?}"),
    }
    // Without the limit (or with a generous one) the same run completes.
    let mut dp = DormandPrince::new(tol).unwrap().with_step_limit(10_000);
    let y = dp
        .advance(&mut f, 0.0, SVector::<f64, 1>::new(1.0), 10.0)
        .unwrap();
    assert!((y[0] - (-10.0f64).exp()).abs() < 1e-9);
    assert!(dp.stats().accepted >= 100);
}

/// Tolerances for the two tests below: tight enough that ẏ = −y on [0, 5] takes tens of
/// steps.
const TIGHT: Tolerances<f64> = Tolerances {
    rtol: 1e-8,
    atol: 1e-10,
    initial_step: 1e-3,
    min_step: 1e-12,
    max_step: 1.0,
};

/// The step control's error norm is a root mean square over the components (Hairer,
/// Nørsett & Wanner, *Solving ODEs I*, §II.4, Eq. 4.11): two identical copies of ẏ = −y
/// (whose mean of two equal squares is exact) take exactly the steps of one, to the same
/// values.
#[test]
fn the_error_norm_is_a_root_mean_square_over_the_components() {
    let mut one = DormandPrince::new(TIGHT).unwrap();
    let mut minus = |_t: f64, y: &SVector<f64, 1>| Ok::<_, ()>(-*y);
    let y1 = one
        .advance(&mut minus, 0.0, SVector::<f64, 1>::new(1.0), 5.0)
        .unwrap();
    let mut two = DormandPrince::new(TIGHT).unwrap();
    let mut minus2 = |_t: f64, y: &SVector<f64, 2>| Ok::<_, ()>(-*y);
    let y2 = two
        .advance(&mut minus2, 0.0, SVector::<f64, 2>::repeat(1.0), 5.0)
        .unwrap();
    assert!(one.stats().accepted > 10, "{:?}", one.stats());
    assert_eq!(one.stats(), two.stats());
    assert_eq!(y2, SVector::<f64, 2>::repeat(y1[0]));
}

/// `advance` integrates any positive interval, however far from t = 0: ẏ = 1 over
/// [10⁶, 10⁶ + 2⁻²⁰] (both ends exact) gains 2⁻²⁰ in one step. Its end-of-interval slack is
/// relative to the interval's length, not to t.
#[test]
fn a_short_interval_far_from_the_origin_is_integrated() {
    let (t0, dt) = (1e6, 2f64.powi(-20));
    let mut dp = DormandPrince::new(TIGHT).unwrap();
    let mut one = |_t: f64, _: &SVector<f64, 1>| Ok::<_, ()>(SVector::<f64, 1>::new(1.0));
    let y = dp
        .advance(&mut one, t0, SVector::<f64, 1>::zeros(), t0 + dt)
        .unwrap();
    assert!((y[0] - dt).abs() < 1e-12 * dt, "{}", y[0]);
    assert_eq!(dp.stats().accepted, 1);
}

/// ẏ = 1: every step's error estimate is 0 (to rounding), so each accepted step grows h by
/// the largest factor, 5, up to `max_step`.
fn unit_slope(_t: f64, _: &SVector<f64, 1>) -> Result<SVector<f64, 1>, ()> {
    Ok(SVector::<f64, 1>::new(1.0))
}

/// A zero-length advance returns the state as it is, with no step.
#[test]
fn a_zero_length_advance_is_the_identity() {
    let mut dp = DormandPrince::new(TIGHT).unwrap();
    let y0 = SVector::<f64, 1>::new(3.0);
    assert_eq!(dp.advance(&mut unit_slope, 2.0, y0, 2.0).unwrap(), y0);
    assert_eq!(dp.stats(), Default::default());
}

/// The step size carries over between calls, and a final step shortened to land on t1
/// does not shrink it. ẏ = 1 from h = 0.1 (max 10): steps 0.1 and 0.5 reach t = 0.6 with
/// h = 2.5, then 0.4 lands on 1, keeping 2.5; so [1, 3.25] is one step of 2.25 (a kept
/// h = 0.4·5 = 2 would take two).
#[test]
fn the_step_size_survives_a_shortened_final_step() {
    let tol = Tolerances {
        initial_step: 0.1,
        max_step: 10.0,
        ..TIGHT
    };
    let mut dp = DormandPrince::new(tol).unwrap();
    let y = dp
        .advance(&mut unit_slope, 0.0, SVector::<f64, 1>::zeros(), 1.0)
        .unwrap();
    assert!((y[0] - 1.0).abs() < 1e-14);
    assert_eq!((dp.stats().accepted, dp.stats().rejected), (3, 0));
    let y = dp.advance(&mut unit_slope, 1.0, y, 3.25).unwrap();
    assert!((y[0] - 3.25).abs() < 1e-14);
    assert_eq!((dp.stats().accepted, dp.stats().rejected), (4, 0));
}

/// ...but a shortened final step whose error asks for a smaller step does shrink it. On
/// ẏ = t⁴ the 5th-order solution is exact and the embedded 4th-order one misses by
/// h·Σ eᵢ·(t + cᵢh)⁴ = h⁵·Σ eᵢcᵢ⁴ = (71/270000)·h⁵ at every t (Σ eᵢcᵢᵏ = 0 for k ≤ 3;
/// eᵢ, cᵢ from Dormand & Prince's Table 2). With atol = (71/270000)/0.9 (rtol ≈ 0) a step
/// of 1 has error norm 0.9: accepted, with factor 0.9·0.9^(−1/5) ≈ 0.919. From h = 2,
/// [0, 1] is one shortened step that leaves h ≈ 0.919, so [1, 2] takes two steps (0.919,
/// whose norm 0.9·0.919⁵ ≈ 0.59 keeps h, then the remaining 0.081); a kept h = 2 would
/// take one.
#[test]
fn a_shortened_final_step_that_needs_a_smaller_step_shrinks_it() {
    let tol = Tolerances {
        rtol: 1e-300,
        atol: 71.0 / 270000.0 / 0.9,
        initial_step: 2.0,
        min_step: 1e-6,
        max_step: 10.0,
    };
    let mut quartic = |t: f64, _: &SVector<f64, 1>| Ok::<_, ()>(SVector::<f64, 1>::new(t.powi(4)));
    let mut dp = DormandPrince::new(tol).unwrap();
    let y = dp
        .advance(&mut quartic, 0.0, SVector::<f64, 1>::zeros(), 1.0)
        .unwrap();
    assert!((y[0] - 0.2).abs() < 1e-15, "{y}");
    assert_eq!((dp.stats().accepted, dp.stats().rejected), (1, 0));
    let y = dp.advance(&mut quartic, 1.0, y, 2.0).unwrap();
    assert!((y[0] - 6.4).abs() < 1e-14, "{y}");
    assert_eq!((dp.stats().accepted, dp.stats().rejected), (3, 0));
}
/// Rejected steps count, towards the stats and the step limit: ẏ = 1 is undefined (NaN)
/// past t = 0.3, so from h = 1 on [0, 1] the first try is rejected (its factor is the
/// smallest, 0.2) and h = 0.2 = `min_step` is still allowed: accepted, to t = 0.2, h = 1;
/// then 0.8 is rejected and 0.16 < `min_step` fails there.
#[test]
fn rejections_count_and_the_smallest_step_is_allowed() {
    let mut f = |t: f64, y: &SVector<f64, 1>| {
        Ok::<_, ()>(if t > 0.3 {
            SVector::<f64, 1>::new(f64::NAN)
        } else {
            unit_slope(t, y)?
        })
    };
    let tol = Tolerances {
        initial_step: 1.0,
        min_step: 0.2,
        max_step: 1.0,
        ..TIGHT
    };
    let mut dp = DormandPrince::new(tol).unwrap();
    match dp.advance(&mut f, 0.0, SVector::<f64, 1>::zeros(), 1.0) {
        Err(slidemode::sim::ode::AdaptiveFailure::StepSizeUnderflow { t, y, h }) => {
            assert_eq!(t, 0.2);
            assert!((y[0] - 0.2).abs() < 1e-15, "{y}");
            assert!((h - 0.16).abs() < 1e-15, "{h}");
        }
        other => panic!("expected a step-size underflow, got {other:?}"),
    }
    assert_eq!((dp.stats().accepted, dp.stats().rejected), (1, 2));
    // With a limit of 2 tried steps the same run stops after the accepted one: the
    // rejection counts.
    let mut dp = DormandPrince::new(tol).unwrap().with_step_limit(2);
    match dp.advance(&mut f, 0.0, SVector::<f64, 1>::zeros(), 1.0) {
        Err(slidemode::sim::ode::AdaptiveFailure::StepLimit { t, steps, .. }) => {
            assert_eq!((t, steps), (0.2, 2));
        }
        other => panic!("expected the step limit, got {other:?}"),
    }
}

/// A step that would not move t (below its resolution) is an error, not a silent no-op:
/// at t = 1, h = 0.75·2⁻⁵³ rounds t + h back to 1.
#[test]
fn a_step_below_the_resolution_of_t_is_an_error() {
    let h0 = 0.75 * 2f64.powi(-53);
    let tol = Tolerances {
        initial_step: h0,
        min_step: 1e-300,
        ..TIGHT
    };
    let mut dp = DormandPrince::new(tol).unwrap();
    match dp.advance(&mut unit_slope, 1.0, SVector::<f64, 1>::zeros(), 2.0) {
        Err(slidemode::sim::ode::AdaptiveFailure::StepSizeUnderflow { t, h, .. }) => {
            assert_eq!((t, h), (1.0, h0));
        }
        other => panic!("expected a step-size underflow, got {other:?}"),
    }
}
