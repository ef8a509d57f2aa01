//! The closed loop of §5 against the reaching law's guarantee: for random initial
//! states, disturbances and ±30 % model errors, s enters the band the law implies (at the
//! gain and observer error the run had) no later than the law's bound, stays, and the
//! tracking error follows the surface into |e1ᵢ| ≤ εᵢ/cᵢ.

use nalgebra::SVector;
use slidemode::plants::{PerturbedPlant, TwoLinkArm};
use slidemode::scenario::{PaperMethod, PaperReading, PaperScenario, ProposedSwitching};
use slidemode::sim::{ClosedLoop, SimConfig};
use slidemode::verify::{
    ClosedLoopCheckConfig, ClosedLoopClaim, Property, ReachingGuarantee, check_closed_loop,
};

fn run(method: PaperMethod, reading: PaperReading<f64>, min_band: f64) {
    let sc = PaperScenario::new(reading);
    let controller = sc.controller(method).unwrap();
    let law = controller.law;
    let slopes = SVector::<f64, 2>::repeat(sc.c);
    // 10 observer time constants (K = 40) before the claim starts.
    let claim = ClosedLoopClaim {
        from: 10.0 / sc.observer_gain,
        margin: 0.5,
        min_band,
    };
    let sim = SimConfig::rk4(5.0, 1e-3).unwrap();
    let build = |case: &slidemode::verify::ClosedLoopCase<2>| {
        Ok(ClosedLoop::new(
            PerturbedPlant::new(TwoLinkArm::new(sc.arm)?, case.uncertainty, case.disturbance),
            sc.controller(method)?,
            sc.reference(),
        ))
    };
    match check_closed_loop(
        build,
        &law,
        &slopes,
        &sim,
        &claim,
        &ClosedLoopCheckConfig::default(),
    ) {
        Ok(report) => {
            println!("{method:?}: {report}");
            for p in [Property::ClosedLoopReaching, Property::ClosedLoopTracking] {
                assert!(report.tally(p).is_some_and(|t| t.evaluations > 0));
            }
        }
        Err(e) => panic!("{method:?}:\n{e}"),
    }
}

#[test]
fn proposed_controller_reaches_its_boundary_layer_and_tracks() {
    run(PaperMethod::Proposed, PaperReading::default(), 1e-3);
}

#[test]
fn proposed_controller_with_sgn_reaches_and_tracks() {
    let reading = PaperReading {
        proposed_switching: ProposedSwitching::Sign,
        ..PaperReading::default()
    };
    // A 1 ms RK4 step leaves |s| chattering at ~h·(K/∂0 + ∂1): the band cannot be below that.
    run(PaperMethod::Proposed, reading, 0.05);
}

#[test]
fn nerl_with_tanh_reaches_its_boundary_layer_and_tracks() {
    run(PaperMethod::Ref24Tanh, PaperReading::default(), 1e-3);
}

/// The article's own run (§5, proposed method, default reading): the verdict's figures
/// (printed) are the ones quoted in docs/verification.md.
#[test]
fn the_papers_run_meets_the_claim() {
    let sc = PaperScenario::<f64>::paper();
    let lp = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let traj = lp
        .simulate(sc.initial_state(), &SimConfig::rk4(20.0, 1e-3).unwrap())
        .unwrap();
    let claim = ClosedLoopClaim {
        from: 10.0 / sc.observer_gain,
        margin: 0.5,
        min_band: 1e-3,
    };
    let mut report = slidemode::verify::Report::default();
    let v = slidemode::verify::check_trajectory(
        &traj,
        &lp.controller.law,
        &SVector::repeat(sc.c),
        &claim,
        &mut report,
    )
    .unwrap_or_else(|c| panic!("{c}"));
    println!("{v:#?}");
    assert!(
        v.final_error
            .iter()
            .zip(v.band.iter())
            .all(|(e, eps)| *e <= eps / sc.c + 1e-6)
    );
    // δ and K are taken over the window t ≥ from only (the observer's start-up excluded).
    let first = traj.samples.iter().position(|x| x.t >= claim.from).unwrap();
    let at = |name, k| traj.signal_at(name, k).copied().unwrap();
    for i in 0..2 {
        let delta = (first..traj.len())
            .map(|k| (at("F", k)[i] - at("F_hat", k)[i]).abs())
            .fold(0.0, f64::max);
        let gain = (first..traj.len())
            .map(|k| at("K", k)[i])
            .fold(f64::INFINITY, f64::min);
        assert_eq!(
            (v.disturbance_bound[i], v.gain[i]),
            (delta, gain),
            "joint {i}"
        );
        // The start-up's observer error is larger than the window's.
        assert!(
            (at("F", 0)[i] - at("F_hat", 0)[i]).abs() > delta,
            "joint {i}"
        );
    }
}

/// The right loop, a guarantee claiming three times the law's speed: its deadlines are
/// too early and the closed-loop check says so.
struct ThreeTimesFaster(slidemode::laws::AnyReachingLaw<f64>);

impl ReachingGuarantee<f64> for ThreeTimesFaster {
    fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
        3.0 * self.0.reaching_speed(gain, x)
    }
    fn is_continuous(&self) -> bool {
        true
    }
}

#[test]
fn an_overclaimed_law_misses_its_closed_loop_deadline() {
    let sc = PaperScenario::<f64>::paper();
    let law = ThreeTimesFaster(sc.controller(PaperMethod::Ref24Tanh).unwrap().law);
    let claim = ClosedLoopClaim {
        from: 10.0 / sc.observer_gain,
        margin: 0.5,
        min_band: 1e-3,
    };
    let build = |case: &slidemode::verify::ClosedLoopCase<2>| {
        Ok(ClosedLoop::new(
            PerturbedPlant::new(TwoLinkArm::new(sc.arm)?, case.uncertainty, case.disturbance),
            sc.controller(PaperMethod::Ref24Tanh)?,
            sc.reference(),
        ))
    };
    let sim = SimConfig::rk4(5.0, 1e-3).unwrap();
    let err = check_closed_loop(
        build,
        &law,
        &SVector::repeat(sc.c),
        &sim,
        &claim,
        &ClosedLoopCheckConfig::default(),
    )
    .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::ClosedLoopReaching);
    assert!(c.input("q(0)").is_some() && c.input("α_M, α_C, α_G").is_some());
}

/// Assumption 1 (Eq. 19), |F̃| ≤ K1/N(s), asks the observer error to vanish as s → 0
/// (1/N(0) = 0), which a time-varying disturbance does not allow. Along the article's own
/// run it nevertheless holds at every recorded instant: with θ = 0.1, 1/N(s) ≈ |s|^θ decays
/// so slowly that K1/N(s) ≥ sup|F̃| down to a tiny |s| = s*, which the sampled s never
/// comes that close to. Measured with K1 = the run's largest K̂1.
#[test]
fn assumption1_along_the_papers_run() {
    let sc = PaperScenario::<f64>::paper();
    let lp = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let slidemode::laws::AnyReachingLaw::Modified(law) = lp.controller.law else {
        panic!("the proposed law")
    };
    let traj = lp
        .simulate(sc.initial_state(), &SimConfig::rk4(20.0, 1e-3).unwrap())
        .unwrap();
    let k1 = traj.signal("K").unwrap().map(|k| k[0]).fold(0.0, f64::max);
    let from = 10.0 / sc.observer_gain;
    // (s, F − F̂) at each sample after `from`.
    let window: Vec<_> = traj
        .iter()
        .filter(|x| x.t >= from)
        .map(|x| {
            let s = *x.signal("s").unwrap();
            (s, x.signal("F").unwrap() - x.signal("F_hat").unwrap())
        })
        .collect();
    let sup_f = window.iter().map(|(_, f)| f.amax()).fold(0.0, f64::max);
    // K1/N(s) is increasing in |s|: below s* it is smaller than sup|F̃|.
    let s_star = slidemode::verify::monotone_band(|x| k1 * law.inverse_n(x), sup_f).unwrap();
    let (mut violated, mut below, mut total) = (0, 0, 0);
    let mut min_s = f64::INFINITY;
    for (s, f_tilde) in &window {
        for i in 0..2 {
            total += 1;
            min_s = min_s.min(s[i].abs());
            below += usize::from(s[i].abs() < s_star);
            violated += usize::from(f_tilde[i].abs() > k1 * law.inverse_n(s[i]));
        }
    }
    println!(
        "K1 = max K̂1 = {k1:.4}, sup|F̃| = {sup_f:.4} after t = {from} s: K1/N(s) < sup|F̃| only for |s| < s* = {s_star:.3e}; \
         smallest recorded |sᵢ| = {min_s:.3e}; {below} of {total} joint-samples below s*, {violated} violate Eq. (19)"
    );
    assert!(s_star > 0.0, "Eq. (19) cannot hold at s = 0 unless F̃ = 0");
    assert_eq!(violated, 0, "Eq. (19) failed at recorded instants");
}

/// A recorded run written by hand, one joint, samples every 0.25 s (binary-exact times):
/// s, e1 = q (q_d = 0), K̂ = 2.5, F = 1 and F̂ = 0 before t = 0.5, 0.5 from then on.
fn hand_run(s: [f64; 9], e1: [f64; 9]) -> slidemode::sim::Trajectory<f64, 1> {
    use nalgebra::Vector1;
    let mut traj = slidemode::sim::Trajectory::with_capacity(9, 4);
    for k in 0..9 {
        let t = 0.25 * k as f64;
        let v = |x| Vector1::new(x);
        traj.push(
            slidemode::sim::Sample {
                t,
                q: v(e1[k]),
                qd: v(0.0),
                q_d: v(0.0),
                qd_d: v(0.0),
                u: v(0.0),
            },
            |sink| {
                sink.signal("s", &v(s[k]));
                sink.signal("F_hat", &v(if t < 0.5 { 0.0 } else { 0.5 }));
                sink.signal("F", &v(1.0));
                sink.signal("K", &v(2.5));
            },
        );
    }
    traj
}

const HAND_S: [f64; 9] = [2.0, 1.5, 1.0625, 0.6, 0.2, 0.05, 0.04, 0.03, 0.02];
const HAND_E: [f64; 9] = [0.5, 0.4, 0.3, 0.2, 0.15, 0.1, 0.07, 0.05, 0.04];

/// check_trajectory on a run written by hand, for the constant-rate law with sgn (band 0,
/// t ≤ (|s0| − ε)/(K − δ)): the window starts at from = 0.5 (δ = 0.5 there, 1 before);
/// ε = min_band = 0.0625; deadline 0.5 + (1.0625 − 0.0625)/(2.5 − 0.5) = 1; |s| enters ε
/// at 1.25, the sample before it is at the deadline exactly; then the tracking bound
/// e^{−c(t−t_in)}|e1(t_in)| + (ε/c)(1 − e^{−c(t−t_in)}) + 1e-6 with c = 2.
#[test]
fn a_hand_written_run_and_each_way_it_can_fail() {
    use slidemode::laws::{ConstantRateReachingLaw, Switching};
    use slidemode::verify::{Report, check_trajectory};
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let slopes = SVector::from([2.0]);
    let claim = ClosedLoopClaim {
        from: 0.5,
        margin: 0.5,
        min_band: 0.0625,
    };
    let check = |s, e, claim: &ClosedLoopClaim| {
        let mut report = Report::default();
        let r = check_trajectory(&hand_run(s, e), &law, &slopes, claim, &mut report);
        (r, report)
    };
    let (v, report) = check(HAND_S, HAND_E, &claim);
    let v = v.unwrap_or_else(|c| panic!("{c}"));
    assert_eq!(
        (v.disturbance_bound[0], v.gain[0], v.band[0], v.deadline[0]),
        (0.5, 2.5, 0.0625, 1.0)
    );
    assert_eq!((v.entered[0], v.final_error[0]), (1.25, 0.04));
    let reaching = report.tally(Property::ClosedLoopReaching).unwrap();
    assert_eq!((reaching.evaluations, reaching.min_slack), (1, 0.0));
    let tracking_slack = [(1.5, 0.07), (1.75, 0.05), (2.0, 0.04)]
        .map(|(t, e)| {
            let decay = (-2.0 * (t - 1.25f64)).exp();
            decay * 0.1 + 0.0625 / 2.0 * (1.0 - decay) + 1e-6 - e
        })
        .into_iter()
        .fold(f64::INFINITY, f64::min);
    let tracking = report.tally(Property::ClosedLoopTracking).unwrap();
    assert_eq!(tracking.evaluations, 3);
    assert!((tracking.min_slack - tracking_slack).abs() < 1e-15);

    let with = |k: usize, x: f64, of: [f64; 9]| {
        let mut a = of;
        a[k] = x;
        a
    };
    let fails = |s, e, claim: &ClosedLoopClaim| check(s, e, claim).0.unwrap_err();
    // Entered one sample late: the sample before the entry (1.25) is past the deadline.
    let c = fails(with(5, 0.07, HAND_S), HAND_E, &claim);
    assert_eq!(c.property, Property::ClosedLoopReaching);
    assert_eq!((c.measured.1, c.bound), (1.5, 1.0));
    // Left the band after entering.
    let c = fails(with(7, 0.07, HAND_S), HAND_E, &claim);
    assert_eq!(
        (c.property, c.measured.1, c.bound),
        (Property::ClosedLoopReaching, 0.07, 0.0625)
    );
    // On the band's edge (and within its 1e-9 relative tolerance) is inside.
    for edge in [0.0625, 0.0625 * (1.0 + 5e-10), 0.0625 * (1.0 + 1e-9)] {
        check(with(7, edge, HAND_S), HAND_E, &claim)
            .0
            .unwrap_or_else(|c| panic!("{c}"));
    }
    // Tracking: |e1(1.75)| = 0.06 above its bound 0.05654….
    let c = fails(HAND_S, with(7, 0.06, HAND_E), &claim);
    assert_eq!(
        (c.property, c.measured.1),
        (Property::ClosedLoopTracking, 0.06)
    );
    // Never entered.
    let c = fails(
        [2.0, 1.5, 1.0, 0.8, 0.6, 0.4, 0.3, 0.2, 0.1],
        HAND_E,
        &claim,
    );
    assert_eq!(
        (c.property, c.measured.1),
        (Property::ClosedLoopReaching, f64::INFINITY)
    );
    // A run that starts inside the band has no deadline to test.
    let (_, report) = check(with(2, 0.05, HAND_S), HAND_E, &claim);
    assert!(
        report
            .tally(Property::ClosedLoopReaching)
            .is_none_or(|t| t.evaluations == 0)
    );
    // From t = 0 the window holds the observer's start-up too: δ = 1.
    let early = ClosedLoopClaim { from: 0.0, ..claim };
    let (v, _) = check(HAND_S, HAND_E, &early);
    assert_eq!(
        v.unwrap_or_else(|c| panic!("{c}")).disturbance_bound[0],
        1.0
    );
    // A window of one sample (from = the last time) is refused.
    let late = ClosedLoopClaim { from: 2.0, ..claim };
    assert_eq!(fails(HAND_S, HAND_E, &late).property, Property::Harness);
}

/// The drawn cases span the configured ranges: q(0) ∈ q_center ± q_spread, |q̇(0)| ≤
/// qd_max, |α| ≤ uncertainty, |dᵢ| ≤ disturbance, ω in its range and φ ∈ [0, 2π], each
/// reaching both ends (within 10 % of its width) over 300 cases.
#[test]
fn the_drawn_cases_span_the_configured_ranges() {
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::TestRunner;
    use slidemode::verify::{ClosedLoopCase, closed_loop_case};
    let config = ClosedLoopCheckConfig {
        q_center: 0.4,
        q_spread: 1.5,
        qd_max: 2.0,
        uncertainty: 0.3,
        disturbance: 18.0,
        omega: (0.5, 6.0),
        ..ClosedLoopCheckConfig::default()
    };
    let strategy = closed_loop_case::<2>(&config);
    let mut runner = TestRunner::deterministic();
    let cases: Vec<ClosedLoopCase<2>> = (0..300)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();
    type Draw = fn(&ClosedLoopCase<2>) -> [f64; 2];
    let ranges: [(&str, Draw, f64, f64); 8] = [
        ("q(0)", |c| c.initial.q.into(), -1.1, 1.9),
        ("q̇(0)", |c| c.initial.qd.into(), -2.0, 2.0),
        ("α_M", |c| [c.uncertainty.mass; 2], -0.3, 0.3),
        ("α_C", |c| [c.uncertainty.coriolis; 2], -0.3, 0.3),
        ("α_G", |c| [c.uncertainty.gravity; 2], -0.3, 0.3),
        ("amplitude", |c| c.disturbance.amplitude.into(), -18.0, 18.0),
        ("ω", |c| c.disturbance.omega.into(), 0.5, 6.0),
        (
            "φ",
            |c| c.disturbance.phase.into(),
            0.0,
            core::f64::consts::TAU,
        ),
    ];
    for (name, draw, lo, hi) in ranges {
        let values: Vec<f64> = cases.iter().flat_map(draw).collect();
        let (min, max) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        let margin = 1e-12 * (1.0 + lo.abs().max(hi.abs()));
        assert!(
            min >= lo - margin && max <= hi + margin,
            "{name}: drawn in [{min}, {max}], configured [{lo}, {hi}]"
        );
        let near = 0.1 * (hi - lo);
        assert!(
            min < lo + near && max > hi - near,
            "{name}: only [{min}, {max}] of [{lo}, {hi}]"
        );
    }
}
