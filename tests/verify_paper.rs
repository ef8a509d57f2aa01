//! The article's own claims: Lemma 1, Remark 2, Eq. (27), Theorem 1 with Assumption 1 —
//! where they hold, and the counterexamples where the proof does not.

use nalgebra::SVector;
use proptest::prelude::*;
use slidemode::adaptation::{
    DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, DeadZoneGate, GainSharing,
};
use slidemode::laws::{
    ModifiedReachingLaw, ModifiedReachingLawParams, ReachingContext, ReachingLaw, Switching,
};
use slidemode::state::{JointState, TrackingError};
use slidemode::verify::harness::{ReachOutcome, StepPolicy, simulate_reaching};
use slidemode::verify::{
    AdaptiveCheckConfig, GainRegion, Property, ReachingGuarantee, SlidingRegion, Value,
    assumption1_reaching_time_bound, cases, check_adaptive_lyapunov, eq27_reaching_time_bound,
    lemma1_settling_time, strategies,
};

const DELTA1: f64 = 0.001;
const SIGMA0: f64 = 0.05;

fn paper_law(switching: Switching<f64>) -> ModifiedReachingLaw<f64> {
    ModifiedReachingLaw::new(ModifiedReachingLawParams {
        delta0: 0.5,
        delta1: DELTA1,
        theta: 0.1,
        epsilon: 1.0,
        p: 1.0,
        phi: 5.0,
        lambda: 1.6,
        switching,
    })
    .unwrap()
}

fn adaptation(gate: DeadZoneGate, sharing: GainSharing, sigma0: f64) -> DeadZoneAdaptiveLaw<f64> {
    DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
        xi: 2.5,
        sigma0,
        initial: 0.0,
        gate,
        sharing,
    })
    .unwrap()
}

fn law_params() -> impl Strategy<Value = ModifiedReachingLaw<f64>> {
    (
        0.05..0.95_f64,
        strategies::magnitude(1e-4, 1.0),
        0.05..0.95_f64,
        strategies::magnitude(0.1, 5.0),
        strategies::magnitude(0.5, 3.0),
        strategies::magnitude(0.1, 20.0),
        strategies::magnitude(0.1, 5.0),
    )
        .prop_map(|(delta0, delta1, theta, epsilon, p, phi, lambda)| {
            ModifiedReachingLaw::new(ModifiedReachingLawParams {
                delta0,
                delta1,
                theta,
                epsilon,
                p,
                phi,
                lambda,
                switching: Switching::Sign,
            })
            .unwrap()
        })
}

fn scalar_rate(law: &ModifiedReachingLaw<f64>, k: f64, s: f64) -> f64 {
    let gain = SVector::<f64, 1>::repeat(k);
    let error = TrackingError {
        e1: SVector::zeros(),
        e2: SVector::zeros(),
    };
    let state = JointState {
        q: SVector::zeros(),
        qd: SVector::zeros(),
    };
    let ctx = ReachingContext {
        gain: &gain,
        error: &error,
        state: &state,
        law_state: &(),
    };
    law.rate(&SVector::<f64, 1>::repeat(s), &ctx)[0]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    /// Lemma 1: V̇ ≤ −μV^η ⇒ V reaches ε no later than (V0^{1−η} − ε^{1−η})/(μ(1−η))
    /// ≤ V0^{1−η}/(μ(1−η)); with equality (V̇ = −μV^η) the time is attained.
    #[test]
    fn lemma1_settling_time_bounds_the_simulated_time(
        v0 in strategies::magnitude(1e-6, 1e4),
        mu in strategies::magnitude(1e-2, 1e2),
        eta in 0.05..0.95_f64,
        extra in prop_oneof![Just(0.0), strategies::magnitude(1e-3, 10.0)],
        omega in 1.0..300.0_f64,
    ) {
        let bound = lemma1_settling_time(v0, mu, eta).unwrap();
        // ω in radians per bound, so the forcing's period scales with the horizon.
        let omega = omega / bound;
        let eps = 1e-6 * v0;
        let to_eps = (v0.powf(1.0 - eta) - eps.powf(1.0 - eta)) / (mu * (1.0 - eta));
        let rate = |t: f64, v: f64| -mu * v.max(0.0).powf(eta) - extra * (1.0 + (omega * t).sin());
        let policy = StepPolicy { max_step: (bound / 2000.0).min(0.1 / omega), max_relative_change: 0.02, max_steps: 2_000_000 };
        let ReachOutcome::Reached(r) = simulate_reaching(rate, v0, eps, bound * 1.01, &policy) else {
            return Err(TestCaseError::fail("not reached within Lemma 1's bound"));
        };
        prop_assert!(r.t_before <= to_eps * (1.0 + 1e-6), "t ≥ {} > {to_eps}", r.t_before);
        if extra == 0.0 {
            prop_assert!(r.t_after >= to_eps * (1.0 - 1e-6), "with equality the time {} should be {to_eps}", r.t_after);
        }
    }

    /// Eq. (26)–(27): V = ½s², V̇ ≤ −√2∂1V^{1/2}; Lemma 1 then gives |s0|/∂1.
    #[test]
    fn eq27_bound_is_lemma1_with_v_half_s_squared(law in law_params(), s0 in strategies::sliding_value(1e-9, 1e3)) {
        let d1 = law.params().delta1;
        let lemma = lemma1_settling_time(0.5 * s0 * s0, 2.0_f64.sqrt() * d1, 0.5).unwrap();
        let eq27 = eq27_reaching_time_bound(&law, s0);
        prop_assert!((lemma - eq27).abs() <= 1e-12 * eq27, "{lemma} vs {eq27}");
    }

    /// Remark 2 and Eq. (14): K1/N(s) + ∂1 < K1/∂0 + ∂1 for every s; N(s) > ∂0 and N is
    /// nonincreasing in |s|; 1/N(s) → 0 (so the switching gain → ∂1) as s → 0.
    #[test]
    fn remark2_switching_gain_is_bounded_and_monotone(
        law in law_params(),
        k1 in strategies::gain(1e-3, 1e3),
        s in strategies::sliding_value(1e-9, 1e3),
        factor in 1.0..10.0_f64,
    ) {
        let p = *law.params();
        let gain = law.switching_gain(k1, s);
        let bound = law.switching_gain_bound(k1);
        // Strict in exact arithmetic (N > ∂0); once e^{−ε|s|^p} is below rounding, 1/N
        // rounds to 1/∂0 (± ulps).
        prop_assert!(gain <= bound * (1.0 + 1e-15), "K1/N + ∂1 = {gain} > K1/∂0 + ∂1 = {bound}");
        if p.epsilon * s.abs().powf(p.p) <= 20.0 {
            prop_assert!(gain < bound, "K1/N + ∂1 = {gain} ≥ K1/∂0 + ∂1 = {bound}");
            prop_assert!(law.n(s) > p.delta0);
        }
        prop_assert!(gain >= p.delta1);
        prop_assert!(law.n(s) >= p.delta0 * (1.0 - 1e-15));
        // Nonincreasing N ⇔ nondecreasing 1/N in |s|.
        prop_assert!(law.inverse_n(s * factor) >= law.inverse_n(s) * (1.0 - 1e-12));
        prop_assert!((law.inverse_n(s) - law.inverse_n(-s)).abs() == 0.0);
        // 1/N(s) ≤ |s|^θ e^{ε|s|^p} (the denominator of 1/N is at least e^{−ε|s|^p}), so
        // 1/N → 0 and the switching gain → ∂1 as s → 0.
        prop_assert!(law.inverse_n(s) <= s.abs().powf(p.theta) * (p.epsilon * s.abs().powf(p.p)).exp() * (1.0 + 1e-12));
    }

    /// Remark 2's limits: N(s) → ∂0 as |s| → ∞ and N(s)/(1 + 1/|s|^θ) → 1 as |s| → 0
    /// (so N ≫ 1 there); φ(1 − e^{−λ|s|}) → φ and → 0.
    #[test]
    fn remark2_limits_of_n(law in law_params()) {
        let p = *law.params();
        // |s| with ε|s|^p = 60: e^{−60} ≈ 1e-26.
        let big = (60.0 / p.epsilon).powf(1.0 / p.p);
        let n_big = law.n(big);
        prop_assert!((n_big - p.delta0).abs() <= 1e-20 * (1.0 + big.powf(-p.theta)) + 1e-15, "N({big}) = {n_big}");
        prop_assert!(law.switching_gain(1.0, big) > 1.0, "K1/N(s) > K1 for large |s| (∂0 < 1)");
        let tiny = 1e-12;
        let ratio = law.n(tiny) / (1.0 + tiny.powf(-p.theta));
        prop_assert!((ratio - 1.0).abs() <= 2.0 * p.epsilon * tiny.powf(p.p) + 1e-12, "ratio {ratio}");
        prop_assert!(law.n(tiny) > 1.0);
        prop_assert!((law.proportional_gain(big.max(60.0 / p.lambda)) - p.phi).abs() <= 1e-12 * p.phi);
        prop_assert!(law.proportional_gain(tiny) <= p.phi * p.lambda * tiny * (1.0 + 1e-3));
    }

    /// Eq. (25)–(27) in simulation: under Assumption 1 (|F̃| ≤ K1/N(s)) with K ≥ K1 and
    /// sgn, the time to |s| ≤ ε is at most the integrated bound ∫dx/((K − K1)/N + ∂1 +
    /// φ(1 − e^{−λx})x), which is at most the article's |s0|/∂1.
    #[test]
    fn modified_law_reaches_within_both_bounds_under_assumption1(
        s0 in strategies::sliding_value(1e-6, 1e3),
        k1 in strategies::gain(0.1, 20.0),
        extra in prop_oneof![Just(0.0), strategies::gain(1e-3, 20.0)],
        fraction in strategies::magnitude(1e-9, 0.5),
        adversarial in any::<bool>(),
        omega in 0.1..20.0_f64,
    ) {
        let law = paper_law(Switching::Sign);
        let k = k1 + extra;
        let eps = fraction * s0.abs();
        let tight = assumption1_reaching_time_bound(&law, k, k1, s0, eps).unwrap();
        let article = eq27_reaching_time_bound(&law, s0);
        prop_assert!(tight <= article, "integrated {tight} > article {article}");
        let rate = |t: f64, s: f64| {
            let a = if adversarial { s.signum() } else { (omega * t).sin() };
            scalar_rate(&law, k, s) + a * k1 * law.inverse_n(s)
        };
        let policy = StepPolicy { max_step: (tight / 400.0).min(0.1 / omega), max_relative_change: 0.02, max_steps: 1_000_000 };
        match simulate_reaching(rate, s0, eps, tight * (1.0 + 1e-6), &policy) {
            // The bound is exact for the adversarial F̃: allow rounding (the steps are aligned).
            ReachOutcome::Reached(r) => prop_assert!(r.t_before <= tight * (1.0 + 1e-9), "{} > {tight}", r.t_before),
            other => return Err(TestCaseError::fail(format!("{other:?}: bound {tight}, s0 {s0}, ε {eps}"))),
        }
    }
}

/// The integrated bound is far tighter than |s0|/∂1 for the paper's parameters (printed
/// so the figures in docs/verification.md can be re-measured).
#[test]
fn integrated_bound_versus_article_bound_at_the_paper_parameters() {
    let law = paper_law(Switching::Sign);
    for s0 in [0.01, 0.1, 1.0, 10.0] {
        let article = eq27_reaching_time_bound(&law, s0);
        let tight = assumption1_reaching_time_bound(&law, 4.5, 4.5, s0, 0.0).unwrap();
        let no_disturbance = law.reaching_time_bound(4.5, s0, 0.0, 0.0).unwrap();
        println!(
            "s0 = {s0:>5}: |s0|/∂1 = {article:>8.1} s, Assumption-1 integral = {tight:>8.4} s, δ = 0 integral = {no_disturbance:.4} s"
        );
        assert!(no_disturbance <= tight && tight < article);
    }
}

// ---------------------------------------------------------------------------------
// Theorem 1 (Eq. 23–25): where the proof holds, and where it does not.
// ---------------------------------------------------------------------------------

fn theorem1(region: SlidingRegion, gain_region: GainRegion) -> AdaptiveCheckConfig {
    AdaptiveCheckConfig {
        eta: DELTA1,
        sliding_region: region,
        gain_region,
        ..Default::default()
    }
}

#[test]
fn theorem1_holds_outside_the_dead_zone() {
    let law = paper_law(Switching::Sign);
    for sharing in [GainSharing::Shared, GainSharing::PerJoint] {
        let a = adaptation(DeadZoneGate::Magnitude, sharing, SIGMA0);
        let cfg = theorem1(SlidingRegion::OutsideBand(SIGMA0), GainRegion::Any);
        if let Err(e) = check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg) {
            panic!("{sharing:?}:\n{e}");
        }
    }
}

#[test]
fn theorem1_holds_everywhere_once_the_gain_estimate_exceeds_k1() {
    let law = paper_law(Switching::Sign);
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, SIGMA0);
    let cfg = theorem1(SlidingRegion::Anywhere, GainRegion::AtLeastIdeal);
    check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn theorem1_holds_everywhere_without_a_dead_zone() {
    let law = paper_law(Switching::Sign);
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, 0.0);
    let cfg = theorem1(SlidingRegion::Anywhere, GainRegion::Any);
    check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_or_else(|e| panic!("{e}"));
}

fn scalar(v: &Value) -> f64 {
    match v {
        Value::Scalar(x) => *x,
        other => panic!("not a scalar: {other}"),
    }
}

fn vector(v: &Value) -> Vec<f64> {
    match v {
        Value::Vector(x) => x.clone(),
        other => panic!("not a vector: {other}"),
    }
}

/// Inside the dead zone (|s| ≤ σ0) the adaptation stops, the term (K̂1 − K1)|s|/N(s) of
/// Eq. (25) no longer cancels, and with K̂1 < K1 Assumption 1 allows an F̃ that makes V̇
/// positive: the proof's step from Eq. (24) to (25) needs |s| > σ0 or K̂1 ≥ K1.
#[test]
fn theorem1_counterexample_inside_the_dead_zone() {
    let law = paper_law(Switching::Sign);
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, SIGMA0);
    let cfg = theorem1(SlidingRegion::Anywhere, GainRegion::Any);
    let err = check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::AdaptiveLyapunovDecrease);
    assert!(c.measured.1 > c.bound);
    let s = vector(c.input("s").unwrap());
    let k_hat = vector(c.input("K̂").unwrap())[0];
    let k1 = scalar(c.input("K1 (ideal)").unwrap());
    assert!(
        s.iter().any(|x| x.abs() <= SIGMA0),
        "some joint must be inside the dead zone: {s:?}"
    );
    assert!(k_hat < k1, "K̂ = {k_hat} must be below K1 = {k1}");
}

/// Eq. (17) as printed adapts only for s > σ0: a negative s outside the dead zone does
/// not raise the gain, and the same cancellation fails.
#[test]
fn theorem1_counterexample_for_the_literal_gate_with_negative_s() {
    let law = paper_law(Switching::Sign);
    let a = adaptation(DeadZoneGate::Literal, GainSharing::Shared, SIGMA0);
    let cfg = theorem1(SlidingRegion::OutsideBand(SIGMA0), GainRegion::Any);
    let err = check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    let s = vector(c.input("s").unwrap());
    assert!(
        s.iter().any(|&x| x < -SIGMA0),
        "a joint must have s < −σ0: {s:?}"
    );
    // Where the literal gate adapts (every s > σ0), the claim holds.
    let cfg = theorem1(SlidingRegion::Above(SIGMA0), GainRegion::Any);
    check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_or_else(|e| panic!("{e}"));
}

/// The simulated controller uses tanh(Λs) (Remark 4, Λ = 70), but the adaptation keeps
/// the regressor sgn(s)/N(s): the term K̂1|s|(1 − tanh(Λ|s|))/N(s) survives in V̇, and
/// inside the boundary layer it beats ∂1|s|. Theorem 1 is then a boundary-layer result.
#[test]
fn theorem1_with_tanh_fails_inside_the_boundary_layer() {
    let law = paper_law(Switching::tanh(70.0).unwrap());
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, 0.0);
    let cfg = theorem1(SlidingRegion::Anywhere, GainRegion::AtLeastIdeal);
    let err = check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    let s = vector(c.input("s").unwrap());
    assert!(
        s.iter().any(|x| x.abs() < 5.0 / 70.0),
        "a joint must be within a few 1/Λ: {s:?}"
    );
}

/// Outside a few boundary layers the tanh version keeps Theorem 1's rate: with K̂ ≤ 50
/// (K1 ≤ 20), V̇ ≤ −∂1‖s‖₁ once every |sᵢ| > 5/Λ (2000-case searches find
/// counterexamples at 3/Λ and none from 4/Λ; see docs/verification.md).
#[test]
fn theorem1_with_tanh_holds_outside_five_boundary_layers() {
    let law = paper_law(Switching::tanh(70.0).unwrap());
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, 0.0);
    let cfg = theorem1(SlidingRegion::OutsideBand(5.0 / 70.0), GainRegion::Any);
    check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).unwrap_or_else(|e| panic!("{e}"));
}

/// Where, in multiples of the boundary layer 1/Λ, the tanh version starts to keep
/// Theorem 1's rate (K̂ ≤ 50, K1 ≤ 20). Prints the scan; `PROPTEST_CASES` sets its depth.
#[test]
fn theorem1_with_tanh_boundary_scan() {
    let law = paper_law(Switching::tanh(70.0).unwrap());
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, 0.0);
    let mut verdicts = Vec::new();
    for k in 1..=6 {
        let cfg = theorem1(SlidingRegion::OutsideBand(k as f64 / 70.0), GainRegion::Any);
        let holds = check_adaptive_lyapunov::<_, _, 2>(&law, &a, &cfg).is_ok();
        println!(
            "every |sᵢ| > {k}/Λ: {}",
            if holds { "holds" } else { "counterexample" }
        );
        verdicts.push(holds);
    }
    assert!(
        !verdicts[0],
        "inside one boundary layer the claim must fail"
    );
    assert!(
        verdicts[4] && verdicts[5],
        "beyond five boundary layers it must hold"
    );
}

/// V_K of Eq. (23) by hand: a shared gain counts its one K̃1 once (K̃1·K̂̇1/ξ), a per-joint
/// gain sums over the joints, and a law of no joints has V̇_K = 0 and an empty state.
#[test]
fn the_gain_lyapunov_rate_of_eq23_by_hand() {
    use slidemode::verify::AdaptationGuarantee;
    let law = |sharing| {
        DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
            xi: 2.0,
            sharing,
            ..DeadZoneAdaptiveParams::paper()
        })
        .unwrap()
    };
    let (shared, per_joint) = (law(GainSharing::Shared), law(GainSharing::PerJoint));
    let (error, rate) = (SVector::from([3.0, 5.0]), SVector::from([4.0, 7.0]));
    // Shared: only entry 0 (every entry holds the same K̂1): 3·4/2.
    assert_eq!(shared.gain_lyapunov_rate(&error, &rate), 6.0);
    // Per joint: (3·4 + 5·7)/2.
    assert_eq!(per_joint.gain_lyapunov_rate(&error, &rate), 23.5);
    let sample = SVector::from([1.5, 9.0]);
    assert_eq!(shared.admissible_state(&sample), SVector::from([1.5, 1.5]));
    assert_eq!(per_joint.admissible_state(&sample), sample);
    for law in [shared, per_joint] {
        let none = SVector::<f64, 0>::zeros();
        assert_eq!(law.gain_lyapunov_rate(&none, &none), 0.0);
        assert_eq!(law.admissible_state(&none), none);
    }
}

/// Theorem 1 at a case with one joint on the surface (s₂ = 0, where sgn s₂ = 0 and the
/// worst-case F̃₂ = a₂K1|Y₂|sgn s₂ vanishes): V̇ is finite and the claim holds at K̂ ≥ K1.
#[test]
fn theorem1_case_with_a_joint_on_the_surface() {
    use slidemode::verify::{AdaptiveCase, Report, check_adaptive_case};
    let law = paper_law(Switching::Sign);
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, SIGMA0);
    let case = AdaptiveCase {
        s: SVector::from([0.3, 0.0]),
        gain_sample: SVector::from([5.0, 5.0]),
        ideal_gain: 2.0,
        alignment: SVector::from([1.0, 1.0]),
        error: TrackingError {
            e1: SVector::zeros(),
            e2: SVector::zeros(),
        },
        state: JointState::new(SVector::zeros(), SVector::zeros()),
    };
    let mut report = Report::default();
    check_adaptive_case(&law, &a, 0.0, &case, &mut report).unwrap_or_else(|c| panic!("{c}"));
    let tally = report.tally(Property::AdaptiveLyapunovDecrease).unwrap();
    assert!(
        tally.min_slack.is_finite() && tally.min_slack > 0.0,
        "{tally:?}"
    );
}

/// Theorem 1's V̇ at one case by hand, for the constant-rate law rᵢ = −K̂ sgn sᵢ
/// (Yᵢ = sgn sᵢ) with Eq. (17)'s shared gain (σ0 = 0, ξ = 2.5): s = (0.5, −0.25), K̂ = 3,
/// K1 = 2, alignment (1, −1), so F̃ = (2, 2), r = (−3, 3), sᵀ(r + F̃) = −1.75, K̂̇ = ξ·0.75
/// and V̇_K = K̃·K̂̇/ξ = 0.75: V̇ = −1. The tolerance is 1e-10·(Σ|sᵢ|(|rᵢ| + |F̃ᵢ|) + |V̇_K|)
/// = 4.5e-10. The claim V̇ ≤ −η‖s‖₁ (‖s‖₁ = 0.75) holds at η = 0 and 1, fails at η = 2.
#[test]
fn theorem1_case_by_hand() {
    use slidemode::laws::ConstantRateReachingLaw;
    use slidemode::verify::{AdaptiveCase, Report, check_adaptive_case};
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let a = adaptation(DeadZoneGate::Magnitude, GainSharing::Shared, 0.0);
    let case = AdaptiveCase {
        s: SVector::from([0.5, -0.25]),
        gain_sample: SVector::from([3.0, 3.0]),
        ideal_gain: 2.0,
        alignment: SVector::from([1.0, -1.0]),
        error: TrackingError {
            e1: SVector::zeros(),
            e2: SVector::zeros(),
        },
        state: JointState::new(SVector::zeros(), SVector::zeros()),
    };
    let tol = 4.5e-10;
    for (eta, slack) in [(0.0, 1.0 + tol), (1.0, 0.25 + tol)] {
        let mut report = Report::default();
        check_adaptive_case(&law, &a, eta, &case, &mut report).unwrap_or_else(|c| panic!("{c}"));
        let t = report.tally(Property::AdaptiveLyapunovDecrease).unwrap();
        assert!(
            (t.min_slack - slack).abs() < 1e-14,
            "η = {eta}: slack {}",
            t.min_slack
        );
    }
    let c = check_adaptive_case(&law, &a, 2.0, &case, &mut Report::default()).unwrap_err();
    assert_eq!(c.property, Property::AdaptiveLyapunovDecrease);
    assert!(
        (c.measured.1 + 1.0).abs() < 1e-14 && (c.bound + 1.5).abs() < 1e-14,
        "{c}"
    );
}
