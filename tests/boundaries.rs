//! Values at the edges the rest of the suite does not reach: Eq. (17)'s gate at |s| = σ0,
//! the switching functions' boundary layers, the output count's rounding, the settling
//! time of a hand-made record, and a controller state that diverges on its own.

use nalgebra::{Vector1, Vector2};
use slidemode::adaptation::{
    AdaptationLaw, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, DeadZoneGate, GainSharing,
};
use slidemode::laws::Switching;
use slidemode::metrics::{self, MetricsConfig};
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::{FailureKind, Integrator, Sample, SimConfig, Tolerances, Trajectory};

fn dead_zone(gate: DeadZoneGate) -> DeadZoneAdaptiveLaw<f64> {
    DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
        xi: 2.0,
        sigma0: 0.1,
        initial: 0.0,
        gate,
        sharing: GainSharing::PerJoint,
    })
    .unwrap()
}

#[test]
fn eq17_adapts_strictly_outside_the_dead_zone() {
    // Per joint K̂̇ = ξ sᵢ Yᵢ when |sᵢ| > σ0 (ξ = 2, Y = 1): at |s| = σ0 exactly it is 0.
    let law = dead_zone(DeadZoneGate::Magnitude);
    let k = Vector2::zeros();
    let y = Vector2::repeat(1.0);
    let at = |s: Vector2<f64>| AdaptationLaw::<f64, 2>::state_rate(&law, &k, &s, &y);
    assert_eq!(at(Vector2::new(0.1, -0.1)), Vector2::zeros());
    let above = 0.1 + 1e-12;
    let r = at(Vector2::new(above, -above));
    assert_eq!(r, Vector2::new(2.0 * above, -2.0 * above));
    assert!(law.is_active(above) && !law.is_active(0.1) && law.is_active(-above));
    // Read literally (s > σ0) a negative s never adapts, and s = σ0 neither.
    let literal = dead_zone(DeadZoneGate::Literal);
    assert!(!literal.is_active(0.1) && literal.is_active(above) && !literal.is_active(-1.0));
}

#[test]
fn the_default_regressor_is_minus_the_rates_derivative_in_the_gain() {
    // Constant rate ṡ = −K sw(s): Y = −∂ṡ/∂K = sw(s), from the default K = 0 / K = 1 rule.
    use slidemode::laws::{ConstantRateReachingLaw, ReachingContext, ReachingLaw};
    use slidemode::state::{JointState, TrackingError};
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let zero = Vector2::zeros();
    let (e, x) = (
        TrackingError { e1: zero, e2: zero },
        JointState::new(zero, zero),
    );
    let k = Vector2::new(7.0, 7.0);
    let ctx = ReachingContext {
        gain: &k,
        error: &e,
        state: &x,
        law_state: &(),
    };
    let s = Vector2::new(0.5, -2.0);
    assert_eq!(
        ReachingLaw::<f64, 2>::gain_regressor(&law, &s, &ctx),
        Vector2::new(1.0, -1.0)
    );
    assert_eq!(law.rate(&s, &ctx), Vector2::new(-7.0, 7.0));
}

#[test]
fn boundary_layers_are_one_over_lambda_and_phi() {
    assert_eq!(Switching::tanh(70.0).unwrap().boundary_layer(), 1.0 / 70.0);
    assert_eq!(Switching::tanh(0.5).unwrap().boundary_layer(), 2.0);
    assert_eq!(Switching::saturation(0.25).unwrap().boundary_layer(), 0.25);
    assert_eq!(Switching::<f64>::Sign.boundary_layer(), 0.0);
    // sat(s/Φ) at half the layer is ½; tanh(Λ·(1/Λ)) = tanh 1.
    assert_eq!(Switching::saturation(0.25).unwrap().apply(0.125), 0.5);
    assert_eq!(Switching::tanh(4.0).unwrap().apply(0.25), 1f64.tanh());
    // Only sgn jumps at 0 (the boundary layer is what makes the others continuous).
    assert!(!Switching::<f64>::Sign.is_continuous());
    assert!(Switching::tanh(4.0).unwrap().is_continuous());
    assert!(Switching::saturation(0.25).unwrap().is_continuous());
}

#[test]
fn a_horizon_within_rounding_of_a_whole_number_of_intervals_is_that_number() {
    // 0.5 s + 1 ps at 10 ms: 50 intervals (the picosecond is rounding), 51 samples;
    // 0.505 s: 51 intervals (the last one half as long), 52 samples.
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.01,
    };
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    // 0.504 s: 50.4 intervals, rounded up (not to the nearest) to 51.
    for (t_final, samples) in [(0.5 + 1e-12, 51), (0.505, 52), (0.504, 52)] {
        // A broken law that collapses the step fails fast (10⁵ steps) instead of crawling.
        let cfg = SimConfig::new(t_final, 0.01, Integrator::DormandPrince(tol))
            .unwrap()
            .with_step_limit(100_000)
            .unwrap();
        let traj = cl.simulate(sc.initial_state(), &cfg).unwrap();
        assert_eq!(traj.len(), samples, "t_final = {t_final}");
    }
}

fn record(points: &[(f64, f64)]) -> Trajectory<f64, 1> {
    let mut traj = Trajectory::with_capacity(points.len(), 0);
    for &(t, q) in points {
        let v = |x| Vector1::new(x);
        traj.push(
            Sample {
                t,
                q: v(q),
                qd: v(0.0),
                q_d: v(0.0),
                qd_d: v(0.0),
                u: v(1.0),
            },
            |_| {},
        );
    }
    traj
}

#[test]
fn settling_time_is_the_last_entry_into_the_band() {
    let cfg = MetricsConfig::new(10.0, 0.05).unwrap();
    // Out until t = 1, in at 2, out again at 3, in from 4 on: settles at 4.
    let traj = record(&[
        (0.0, 1.0),
        (1.0, 0.2),
        (2.0, 0.04),
        (3.0, -0.06),
        (4.0, 0.05),
        (5.0, 0.0),
    ]);
    let m = metrics::compute(&traj, &cfg);
    assert_eq!(m.settling_time(0), Some(4.0));
    // On the band's edge counts as inside; a record that ends outside never settles.
    let m = metrics::compute(&record(&[(0.0, 0.05), (1.0, 0.0)]), &cfg);
    assert_eq!(m.settling_time(0), Some(0.0));
    let m = metrics::compute(&record(&[(0.0, 0.0), (1.0, 0.051)]), &cfg);
    assert_eq!(m.settling_time(0), None);
    // ∫u² over [0, 5] with u = 1: EC = 5; ISE by the trapezoidal rule.
    let m = metrics::compute(&traj, &cfg);
    assert!((m.ec[0] - 5.0).abs() < 1e-12);
    let ise = 0.5 * (1.0 + 0.04)
        + 0.5 * (0.04 + 0.0016)
        + 0.5 * (0.0016 + 0.0036)
        + 0.5 * (0.0036 + 0.0025)
        + 0.5 * 0.0025;
    assert!((m.ise[0] - ise).abs() < 1e-12, "{} vs {ise}", m.ise[0]);
}

#[test]
fn a_diverging_adaptive_gain_stops_the_run_with_its_state_in_the_message() {
    // A huge adaptation rate drives K̂1 past a small divergence bound while q stays put.
    let mut sc = PaperScenario::<f64>::paper();
    sc.xi = 1e9;
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let cfg = SimConfig::rk4(1.0, 1e-3)
        .unwrap()
        .with_divergence_bound(1e4)
        .unwrap();
    let err = cl.simulate(sc.initial_state(), &cfg).unwrap_err();
    assert_eq!(err.kind(), FailureKind::Diverged);
    assert!(err.state().is_finite());
    assert!(
        err.0
            .controller
            .iter()
            .any(|v| !v.is_finite() || v.abs() > 1e4)
    );
    let text = err.to_string();
    assert!(text.starts_with("simulation diverged at t = "), "{text}");
    assert!(
        text.contains("q = [") && text.contains("controller state = ["),
        "{text}"
    );
    // Each vector is its entries, comma-separated, in bracketed scientific notation.
    let q = err.state().q;
    let shown = format!("q = [{:.6e}, {:.6e}], q̇ = [", q[0], q[1]);
    assert!(text.contains(&shown), "{shown} not in {text}");
    // The trajectory so far comes with the error, and the message counts it.
    let recorded = err.trajectory().len();
    assert!(recorded > 0);
    assert!(
        text.ends_with(&format!("({recorded} samples recorded)")),
        "{text}"
    );
    assert_eq!(err.into_trajectory().len(), recorded);
}

/// Every index of Eq. (32)–(33) by hand on a record with unequal steps (0.5, 0.75, 0.75),
/// an error that changes sign and a varying u (e = q, q_d = 0): the trapezoidal integrals
/// of u², e², |e|, t|e|, the chattering Σ|Δu| / t_end, and the settling time.
#[test]
fn every_index_by_hand_on_unequal_steps() {
    let record = |points: &[(f64, f64, f64)]| {
        let mut traj = Trajectory::with_capacity(points.len(), 0);
        for &(t, q, u) in points {
            let v = |x| Vector1::new(x);
            let zero = v(0.0);
            traj.push(
                Sample {
                    t,
                    q: v(q),
                    qd: zero,
                    q_d: zero,
                    qd_d: zero,
                    u: v(u),
                },
                |_| {},
            );
        }
        traj
    };
    let traj = record(&[
        (0.0, 0.4, 2.0),
        (0.5, -0.2, -1.0),
        (1.25, 0.1, 3.0),
        (2.0, 0.0, 1.0),
    ]);
    let m = metrics::compute(&traj, &MetricsConfig::new(10.0, 0.15).unwrap());
    // EC: (4 + 1)/2·0.5 + (1 + 9)/2·0.75 + (9 + 1)/2·0.75.
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert!(close(m.ec[0], 8.75), "EC {}", m.ec[0]);
    // ISE: (0.16 + 0.04)/2·0.5 + (0.04 + 0.01)/2·0.75 + 0.01/2·0.75.
    assert!(close(m.ise[0], 0.0725), "ISE {}", m.ise[0]);
    // IAE: (0.4 + 0.2)/2·0.5 + (0.2 + 0.1)/2·0.75 + 0.1/2·0.75.
    assert!(close(m.iae[0], 0.3), "IAE {}", m.iae[0]);
    // ITAE: t|e| = 0, 0.1, 0.125, 0: 0.1/2·0.5 + 0.225/2·0.75 + 0.125/2·0.75.
    assert!(close(m.itae[0], 0.15625), "ITAE {}", m.itae[0]);
    // Chattering: (3 + 4 + 2) / 2.
    assert!(
        close(m.chattering[0], 4.5),
        "chattering {}",
        m.chattering[0]
    );
    // Inside |e| ≤ 0.15 from t = 1.25 on.
    assert_eq!(m.settling_time(0), Some(1.25));
    // One sample at t = 0: no interval, every index 0 (no division by t_end = 0).
    let m = metrics::compute(
        &record(&[(0.0, 0.1, 2.0)]),
        &MetricsConfig::new(10.0, 0.15).unwrap(),
    );
    assert_eq!((m.ec[0], m.chattering[0]), (0.0, 0.0));
    assert_eq!(m.settling_time(0), Some(0.0));
}
