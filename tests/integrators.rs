//! RK4 and Dormand–Prince against analytic solutions and against each other.

use nalgebra::{Vector1, Vector2};
use slidemode::adaptation::FixedGain;
use slidemode::controller::SlidingModeController;
use slidemode::laws::{ExponentialReachingLaw, Switching};
use slidemode::observers::NullObserver;
use slidemode::plants::{ModelUncertainty, NoDisturbance, PerturbedPlant, TwoLinkArm};
use slidemode::reference::ExponentialTrajectory;
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::ode::{DormandPrince, rk4_step};
use slidemode::sim::{ClosedLoop, Integrator, SimConfig, Tolerances};
use slidemode::state::JointState;
use slidemode::surfaces::LinearSurface;

fn tol(rtol: f64, atol: f64) -> Tolerances<f64> {
    Tolerances {
        rtol,
        atol,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.1,
    }
}

#[test]
fn harmonic_oscillator_exact_solution() {
    // ÿ = −y, y(0) = 1, ẏ(0) = 0 → y = cos t.
    let mut f = |_t: f64, y: &Vector2<f64>| Ok::<_, ()>(Vector2::new(y[1], -y[0]));
    let mut y = Vector2::new(1.0, 0.0);
    let h = 1e-3;
    for i in 0..10_000 {
        y = rk4_step(&mut f, i as f64 * h, &y, h).unwrap();
    }
    assert!(
        (y[0] - 10f64.cos()).abs() < 1e-11,
        "rk4 {}",
        y[0] - 10f64.cos()
    );
    // A broken step controller fails fast instead of crawling towards min_step.
    let mut dp = DormandPrince::new(tol(1e-10, 1e-12))
        .unwrap()
        .with_step_limit(1_000_000);
    let y = dp
        .advance(&mut f, 0.0, Vector2::new(1.0, 0.0), 10.0)
        .unwrap();
    assert!(
        (y[0] - 10f64.cos()).abs() < 1e-8,
        "dopri {}",
        y[0] - 10f64.cos()
    );
    assert!(dp.stats().accepted > 10);
}

#[test]
fn rk4_integrates_a_cubic_exactly() {
    // ẏ = 3t² + 2t → y = t³ + t² (RK4 is exact for polynomials of degree ≤ 4 in t).
    let mut f = |t: f64, _y: &Vector1<f64>| Ok::<_, ()>(Vector1::new(3.0 * t * t + 2.0 * t));
    let y = rk4_step(&mut f, 0.0, &Vector1::new(0.0), 2.0).unwrap();
    assert!((y[0] - 12.0).abs() < 1e-12);
}

/// With an exact model, no disturbance, no switching gain and no observer, the loop
/// realises ṡ = −k s exactly, so s(t) = s0 e^{−kt} and ė1 = −c e1 + s has the solution
/// e1(t) = (e10 − s0/(c − k)) e^{−ct} + s0/(c − k) e^{−kt}.
#[test]
fn closed_loop_matches_its_analytic_solution_with_both_integrators() {
    let (c, k) = (3.0, 5.0);
    let arm = TwoLinkArm::<f64>::paper();
    let controller = SlidingModeController::new(
        arm,
        LinearSurface::uniform(c).unwrap(),
        ExponentialReachingLaw::new(k, Switching::Sign).unwrap(),
        FixedGain::uniform(0.0).unwrap(),
        NullObserver,
    );
    let plant = PerturbedPlant::new(arm, ModelUncertainty::none(), NoDisturbance);
    let reference = ExponentialTrajectory::paper();
    let cl = ClosedLoop::new(plant, controller, reference);
    let x0 = JointState::new(Vector2::new(2.0, 3.0), Vector2::new(0.5, -1.0));
    let xd0 = slidemode::reference::Reference::desired(&reference, 0.0);
    let e10 = x0.q - xd0.q;
    let s0 = (x0.qd - xd0.qd) + e10 * c;
    let analytic = |t: f64| {
        let b = s0 / (c - k);
        (e10 - b) * (-c * t).exp() + b * (-k * t).exp()
    };
    let rk4 = cl
        .simulate(
            x0,
            &SimConfig::new(3.0, 0.01, Integrator::Rk4 { step: 1e-3 }).unwrap(),
        )
        .unwrap();
    let dp = cl
        .simulate(
            x0,
            &SimConfig::new(3.0, 0.01, Integrator::DormandPrince(tol(1e-10, 1e-12))).unwrap(),
        )
        .unwrap();
    assert_eq!(rk4.len(), dp.len());
    for (a, b) in rk4.samples.iter().zip(&dp.samples) {
        assert!((a.t - b.t).abs() < 1e-12);
        let exact = analytic(a.t);
        assert!(
            (a.e1() - exact).amax() < 1e-9,
            "rk4 t = {}: {}",
            a.t,
            (a.e1() - exact).amax()
        );
        assert!(
            (b.e1() - exact).amax() < 1e-8,
            "dopri t = {}: {}",
            b.t,
            (b.e1() - exact).amax()
        );
    }
}

/// On the paper's loop with tanh switching (smooth), fixed-step RK4 and the adaptive
/// integrator agree; the sampled-data loop approaches them as the period shrinks.
#[test]
fn paper_loop_rk4_dopri_and_sampled_data_agree() {
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Ref24Tanh).unwrap();
    let x0 = sc.initial_state();
    let rk4 = cl
        .simulate(
            x0,
            &SimConfig::new(3.0, 0.01, Integrator::Rk4 { step: 1e-4 }).unwrap(),
        )
        .unwrap();
    let dp = cl
        .simulate(
            x0,
            &SimConfig::new(3.0, 0.01, Integrator::DormandPrince(tol(1e-9, 1e-11))).unwrap(),
        )
        .unwrap();
    let max_diff = rk4
        .samples
        .iter()
        .zip(&dp.samples)
        .map(|(a, b)| (a.q - b.q).amax())
        .fold(0.0, f64::max);
    assert!(max_diff < 1e-6, "RK4 vs DOPRI: {max_diff}");
    let diff_at = |period: f64| {
        let cfg = SimConfig::new(
            3.0,
            0.01,
            Integrator::SampledData {
                period,
                substeps: 2,
            },
        )
        .unwrap();
        let sd = cl.simulate(x0, &cfg).unwrap();
        sd.samples
            .iter()
            .zip(&rk4.samples)
            .map(|(a, b)| (a.q - b.q).amax())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (diff_at(1e-3), diff_at(1e-4));
    assert!(
        fine < coarse,
        "ZOH error should shrink with the period: {fine} vs {coarse}"
    );
    assert!(fine < 1e-3, "sampled-data at 0.1 ms: {fine}");
}

/// A recording by hand: a sample's errors, a series, and the push rule (the first sample
/// fixes the signals; a later one must send the same, or nothing is appended).
#[test]
fn a_trajectory_records_by_hand() {
    use slidemode::context::SignalSink;
    use slidemode::sim::{Sample, Trajectory};
    let at = |t: f64| Sample::<f64, 1> {
        t,
        q: Vector1::new(3.0 * t),
        qd: Vector1::new(5.0),
        q_d: Vector1::new(t),
        qd_d: Vector1::new(1.0),
        u: Vector1::new(-t),
    };
    // e1 = q − q_d = 2t, e2 = q̇ − q̇_d = 4.
    assert_eq!(at(2.0).e1(), Vector1::new(4.0));
    assert_eq!(at(2.0).e2(), Vector1::new(4.0));
    let mut traj = Trajectory::<f64, 1>::with_capacity(3, 0);
    assert!(traj.is_empty());
    assert!(traj.push(at(0.0), |_| {}));
    assert!(traj.push(at(0.5), |_| {}));
    assert_eq!(traj.series(|s| s.u[0]).collect::<Vec<_>>(), [0.0, -0.5]);
    // Recorded without signals, so a later sample that sends one is refused.
    let sends = |sink: &mut dyn SignalSink<f64, 1>| sink.signal("s", &Vector1::new(1.0));
    assert!(!traj.push(at(1.0), sends));
    assert_eq!(traj.len(), 2);
    assert!(traj.signal("s").is_none());
    // Recorded with two signals, so a later sample that sends only the first is refused.
    let mut traj = Trajectory::<f64, 1>::with_capacity(3, 2);
    let both = |sink: &mut dyn SignalSink<f64, 1>| {
        sink.signal("a", &Vector1::new(1.0));
        sink.signal("b", &Vector1::new(2.0));
    };
    assert!(traj.push(at(0.0), both));
    let first = |sink: &mut dyn SignalSink<f64, 1>| sink.signal("a", &Vector1::new(3.0));
    assert!(!traj.push(at(0.5), first));
    let again = |sink: &mut dyn SignalSink<f64, 1>| {
        sink.signal("a", &Vector1::new(3.0));
        sink.signal("b", &Vector1::new(4.0));
    };
    assert!(traj.push(at(0.5), again));
    assert!(!traj.is_empty());
    assert_eq!(traj.len(), 2);
    assert_eq!(traj.times().collect::<Vec<_>>(), [0.0, 0.5]);
    assert_eq!(traj.last(), Some(&at(0.5)));
    let second = traj.get(1).unwrap();
    assert_eq!(second.signal("a"), Some(&Vector1::new(3.0)));
    assert_eq!(second.signal("b"), Some(&Vector1::new(4.0)));
    assert!(traj.get(2).is_none());
    // Sample k's signals are values k·2 and k·2 + 1 (at k = 2, unlike k = 1, (k + 1)·2 is
    // not (k + 1) + 2).
    let third = |sink: &mut dyn SignalSink<f64, 1>| {
        sink.signal("a", &Vector1::new(5.0));
        sink.signal("b", &Vector1::new(6.0));
    };
    assert!(traj.push(at(1.0), third));
    let last = traj.get(2).unwrap();
    assert_eq!(last.signal("a"), Some(&Vector1::new(5.0)));
    assert_eq!(last.signal("b"), Some(&Vector1::new(6.0)));
}
