//! The super-twisting checkers by hand: one case at a time, the step, the envelope, the
//! decrease's tolerance, the reaching-time slack and the step cap, the perturbations and
//! the adaptive law's floor, band and bound, each against a value computed here from the
//! documented formulas; and the ranges the two case strategies draw.

mod strategy_spans;

use nalgebra::{Matrix2, SVector};
use slidemode::laws::{
    AdaptiveSuperTwistingParams, ReachingContext, ReachingLaw, SuperTwistingCertificate,
    SuperTwistingParams, SuperTwistingReachingLaw,
};
use slidemode::verify::{
    AdaptiveSuperTwistingCase, AdaptiveSuperTwistingCheckConfig, Counterexample, Perturbation,
    Property, Report, SuperTwistingCase, SuperTwistingCheckConfig, SuperTwistingGuarantee, Value,
    check_adaptive_super_twisting_case, check_super_twisting_case,
};
use strategy_spans::{sample, spans};

type V1 = SVector<f64, 1>;

/// ṡ = r and v̇ = w, constants: a law that does not act on s.
struct Drifts {
    r: f64,
    w: f64,
}

impl ReachingLaw<f64, 1> for Drifts {
    type State = V1;
    fn rate(&self, _: &V1, _: &ReachingContext<'_, f64, 1, V1>) -> V1 {
        V1::new(self.r)
    }
    fn state_rate(&self, _: &V1, _: &ReachingContext<'_, f64, 1, V1>) -> V1 {
        V1::new(self.w)
    }
}

/// Claims one fixed certificate whatever L.
struct Claims(SuperTwistingCertificate<f64>);

impl SuperTwistingGuarantee for Claims {
    fn certificate(&self, _: f64) -> Option<SuperTwistingCertificate<f64>> {
        Some(self.0)
    }
}

/// k1 = 1.5, k2 = 2: P = [[2k2 + k1²/2, −k1/2], [−k1/2, 1]] = [[5.125, −0.75], [−0.75, 1]].
fn cert() -> SuperTwistingCertificate<f64> {
    let c = SuperTwistingCertificate::new(1.5, 2.0, 0.0).unwrap();
    assert_eq!(c.p, Matrix2::new(5.125, -0.75, -0.75, 1.0));
    c
}

/// V = ζᵀPζ, ζ = (|s|^{1/2} sgn s, x2).
fn lyapunov(p: &Matrix2<f64>, s: f64, x2: f64) -> f64 {
    let z1 = s.abs().sqrt() * s.signum();
    p[(0, 0)] * z1 * z1 + 2.0 * p[(0, 1)] * z1 * x2 + p[(1, 1)] * x2 * x2
}

fn case(
    s0: f64,
    v0: f64,
    f0: f64,
    lipschitz: f64,
    perturbation: Perturbation,
) -> SuperTwistingCase {
    SuperTwistingCase {
        s0,
        v0,
        f0,
        lipschitz,
        perturbation,
        radius: 0.25,
    }
}

fn run<L: ReachingLaw<f64, 1, State = V1>>(
    law: &L,
    claim: &Claims,
    c: &SuperTwistingCase,
) -> (Result<(), Counterexample>, Report) {
    let mut report = Report::default();
    let config = SuperTwistingCheckConfig::default();
    let result = check_super_twisting_case(law, claim, &config, c, &mut report);
    (result, report)
}

fn scalar(c: &Counterexample, name: &str) -> f64 {
    match c.input(name) {
        Some(Value::Scalar(x)) => *x,
        other => panic!("{name}: {other:?} in\n{c}"),
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

/// The first step is the smallest of (remaining bound)/steps, 0.002·z/|ẋ2| and
/// 0.002·z²/|ṡ| (z = max(|s|^{1/2}, |x2|)); each law below leaves s = 0 at t = 0 (no V̇
/// there) and fails right after the first step, so the counterexample's t is that step.
#[test]
fn the_first_step_is_the_smallest_of_the_three_time_scales() {
    let claim = Claims(cert());
    let gamma = claim.0.gamma;
    let (v0, f0) = (1.75, 0.25);
    let x2 = v0 + f0;
    let root0 = lyapunov(&claim.0.p, 0.0, x2).sqrt();
    assert_eq!(root0, 2.0);
    // r = 0.25·V0^{1/2}: the remaining bound 2(V0^{1/2} − r)/γ over 400 steps.
    let by_bound = 2.0 * (root0 - 0.25 * root0) / gamma / 400.0;

    // ṡ = ẋ2 = 0: s stays at 0 and V stays V0, so only the envelope
    // V0^{1/2} − γt/2 + 1e-3·V0^{1/2} can refute it, at t = h (γh/2 > 1e-3·V0^{1/2}).
    let stalls = Drifts { r: -f0, w: 0.0 };
    let (result, _) = run(
        &stalls,
        &claim,
        &case(0.0, v0, f0, 0.0, Perturbation::Constant(0.0)),
    );
    let c = result.expect_err("a run stalled at s = 0 with x2 ≠ 0 reaches nothing");
    assert_eq!(c.property, Property::SuperTwistingReachingTime, "{c}");
    assert_eq!(scalar(&c, "t"), by_bound, "{c}");
    assert_eq!(c.measured.1, root0, "{c}");
    assert!(
        close(
            c.bound,
            root0 - 0.5 * gamma * by_bound + 1e-3 * root0,
            1e-15
        ),
        "{c}"
    );
    assert_eq!(scalar(&c, "r"), 0.25 * root0, "{c}");
    assert_eq!(&*c.note, "1 RK4 steps", "{c}");

    // ṡ(0) = 0, ẋ2 = v̇ + ϱ = 6 + 4: h = 0.002·|x2|/10, then V̇ > 0 at t = h.
    let pushed = Drifts { r: -f0, w: 6.0 };
    let (result, _) = run(
        &pushed,
        &claim,
        &case(0.0, v0, f0, 4.0, Perturbation::Constant(1.0)),
    );
    let c = result.expect_err("x2 pushed away from 0");
    assert_eq!(c.property, Property::SuperTwistingLyapunovDecrease, "{c}");
    let h = 0.002 * x2 / 10.0;
    assert!(h < by_bound);
    assert!(close(scalar(&c, "t"), h, 1e-15), "{c}");
    assert_eq!(scalar(&c, "ϱ(t)"), 4.0, "{c}");

    // ẋ2 = 0, ṡ = −10: h = 0.002·x2²/10, and s < 0 against x2 > 0 raises V.
    let leaves = Drifts { r: -10.0, w: 0.0 };
    let (result, _) = run(
        &leaves,
        &claim,
        &case(0.0, x2, 0.0, 0.0, Perturbation::Constant(0.0)),
    );
    let c = result.expect_err("s driven away from 0");
    assert_eq!(c.property, Property::SuperTwistingLyapunovDecrease, "{c}");
    let h = 0.002 * x2 * x2 / 10.0;
    assert!(h < by_bound);
    assert!(close(scalar(&c, "t"), h, 1e-15), "{c}");
    assert!(close(scalar(&c, "s(t)"), -10.0 * h, 1e-12), "{c}");
}

/// ϱ = a·L·cos(ωt/T + φ) with T the case's bound 2(V0^{1/2} − r)/γ: read at t = h, the
/// first step 0.002·|x2|/|v̇ + ϱ(0)|.
#[test]
fn the_sinusoidal_perturbation_by_hand() {
    let claim = Claims(cert());
    let (v0, f0, l) = (1.75, 0.25, 5.0);
    let (amplitude, omega, phase) = (0.8, 40.0, 0.7);
    let pushed = Drifts { r: -f0, w: 6.0 };
    let c0 = case(
        0.0,
        v0,
        f0,
        l,
        Perturbation::Sinusoid {
            amplitude,
            omega,
            phase,
        },
    );
    let (result, _) = run(&pushed, &claim, &c0);
    let c = result.expect_err("x2 pushed away from 0");
    let x2 = v0 + f0;
    let bound = 2.0 * (2.0 - 0.5) / claim.0.gamma;
    let h = 0.002 * x2 / (6.0 + amplitude * l * phase.cos());
    assert!(close(scalar(&c, "t"), h, 1e-15), "{c}");
    let rho = amplitude * l * (omega / bound * h + phase).cos();
    assert!(close(scalar(&c, "ϱ(t)"), rho, 1e-14), "{c}: ϱ(h) = {rho}");
}

/// The worst case ϱ = L·sgn(∂V/∂x2) = L·sgn(P21ζ1 + P22x2), and V̇ = 2ζᵀPζ̇ with
/// ζ̇ = (ṡ/(2|s|^{1/2}), v̇ + ϱ), at t = 0 against a claim of 100 times the certificate's γ.
#[test]
fn the_worst_case_perturbation_and_the_decrease_by_hand() {
    let law = SuperTwistingReachingLaw::new(SuperTwistingParams { k1: 1.5, k2: 2.0 }).unwrap();
    let mut over = cert();
    over.gamma *= 100.0;
    let claim = Claims(over);
    let p = over.p;
    // s0 = 1 (ζ1 = 1): ∂V/∂x2 ∝ −0.75 + x2.
    for (v0, f0, rho) in [(0.5, 0.5, 0.5), (0.5, -0.5, -0.5), (0.5, 0.25, 0.0)] {
        let (result, report) = run(
            &law,
            &claim,
            &case(1.0, v0, f0, 0.5, Perturbation::WorstCase),
        );
        let c = result.expect_err("γ overclaimed a hundredfold");
        assert_eq!(c.property, Property::SuperTwistingLyapunovDecrease, "{c}");
        assert_eq!(scalar(&c, "t"), 0.0, "{c}");
        assert_eq!(scalar(&c, "ϱ(t)"), rho, "x2 = {}: {c}", v0 + f0);
        let x2 = v0 + f0;
        // ṡ = −k1|s|^{1/2}sgn s + v + F̃ = −1.5 + x2, v̇ = −k2 sgn s = −2.
        let zd = (-1.5 + x2) / 2.0;
        let xd = -2.0 + rho;
        let v_dot =
            2.0 * ((p[(0, 0)] * zd + p[(0, 1)] * xd) + x2 * (p[(1, 0)] * zd + p[(1, 1)] * xd));
        assert!(close(c.measured.1, v_dot, 1e-14), "{c}: V̇ = {v_dot}");
        let allowed = -over.gamma * lyapunov(&p, 1.0, x2).sqrt();
        assert!(close(c.bound, allowed, 1e-14), "{c}");
        // The one evaluation's slack: −γV^{1/2} + tol − V̇, tol = 1e-9(|V̇| + γV^{1/2}).
        let tally = report
            .tally(Property::SuperTwistingLyapunovDecrease)
            .unwrap();
        assert_eq!(tally.evaluations, 1);
        let tol = 1e-9 * (v_dot.abs() + allowed.abs());
        assert!(
            (tally.min_slack - (allowed + tol - v_dot)).abs() < 1e-12,
            "{tally:?}"
        );
    }
}

/// V̇ ≤ −γV^{1/2} holds within 1e-9·(|V̇| + γV^{1/2}): a claim V̇ misses by 1e-9·|V̇| is
/// not refuted at t = 0, one it misses by 3e-9·|V̇| is.
#[test]
fn the_decrease_tolerance_is_relative() {
    let law = SuperTwistingReachingLaw::new(SuperTwistingParams { k1: 1.5, k2: 2.0 }).unwrap();
    let p = cert().p;
    let (s0, v0, f0) = (1.0, 0.5, 0.5);
    // ζ = (1, 1), ζ̇ = ((−1.5 + 1)/2, −2).
    let v_dot: f64 =
        2.0 * ((p[(0, 0)] * -0.25 + p[(0, 1)] * -2.0) + (p[(1, 0)] * -0.25 + p[(1, 1)] * -2.0));
    assert_eq!(v_dot, -3.1875);
    let root = lyapunov(&p, s0, v0 + f0).sqrt();
    for (miss, refuted_at_start) in [(1e-9, false), (3e-9, true)] {
        let mut claimed = cert();
        claimed.gamma = v_dot.abs() * (1.0 + miss) / root;
        let (result, report) = run(
            &law,
            &Claims(claimed),
            &case(s0, v0, f0, 0.0, Perturbation::Constant(0.0)),
        );
        let first = report
            .tally(Property::SuperTwistingLyapunovDecrease)
            .unwrap();
        let tol = 1e-9 * (2.0 + miss) * v_dot.abs();
        match result {
            Err(c) if scalar(&c, "t") == 0.0 => {
                assert!(refuted_at_start, "missed by {miss}·|V̇|: {c}");
                assert_eq!(first.evaluations, 1);
                assert!(
                    (first.min_slack - (tol - miss * v_dot.abs())).abs() < 1e-13,
                    "{first:?}"
                );
            }
            _ => assert!(
                !refuted_at_start,
                "missed by {miss}·|V̇| and not refuted at t = 0"
            ),
        }
    }
}

/// At s = x2 = 0 there is nothing to reach: no evaluation is counted.
#[test]
fn a_case_at_the_origin_counts_nothing() {
    let law = SuperTwistingReachingLaw::new(SuperTwistingParams { k1: 1.5, k2: 2.0 }).unwrap();
    let (result, report) = run(
        &law,
        &Claims(cert()),
        &case(0.0, 0.0, 0.0, 0.3, Perturbation::WorstCase),
    );
    result.unwrap();
    assert!(report.properties.is_empty(), "{report:?}");
}

/// ṡ = r, (v̇, α̇) = (0, a): a law that leaves s alone and moves its gain at a fixed rate.
struct FixedRates {
    r: f64,
    alpha_rate: f64,
    alpha0: f64,
}

impl ReachingLaw<f64, 1> for FixedRates {
    type State = (V1, V1);
    fn initial_state(&self) -> Self::State {
        (V1::zeros(), V1::new(self.alpha0))
    }
    fn rate(&self, _: &V1, _: &ReachingContext<'_, f64, 1, Self::State>) -> V1 {
        V1::new(self.r)
    }
    fn state_rate(&self, _: &V1, _: &ReachingContext<'_, f64, 1, Self::State>) -> Self::State {
        (V1::zeros(), V1::new(self.alpha_rate))
    }
}

/// c = ω1(γ1/2)^{1/2} = 20·2 = 40; μ = 0.05, α_m = 0.05.
fn ast_params() -> AdaptiveSuperTwistingParams<f64> {
    AdaptiveSuperTwistingParams {
        omega1: 20.0,
        gamma1: 8.0,
        mu: 0.05,
        alpha_min: 0.05,
        epsilon: 1.0,
        eta: 0.5,
        alpha0: 0.3,
    }
}

/// T = 2 s, h = 1/1024 s (T/2 after exactly 1024 steps).
fn ast_config() -> AdaptiveSuperTwistingCheckConfig {
    AdaptiveSuperTwistingCheckConfig {
        horizon: 2.0,
        step: 1.0 / 1024.0,
        ..Default::default()
    }
}

fn ast_case(s0: f64, f0: f64, amplitude: f64, omega: f64, phase: f64) -> AdaptiveSuperTwistingCase {
    AdaptiveSuperTwistingCase {
        s0,
        f0,
        lipschitz: 2.0,
        amplitude,
        omega,
        phase,
    }
}

fn run_ast(
    law: &FixedRates,
    case: &AdaptiveSuperTwistingCase,
) -> (Result<(), Counterexample>, Report) {
    let mut report = Report::default();
    let result =
        check_adaptive_super_twisting_case(law, &ast_params(), &ast_config(), case, &mut report);
    (result, report)
}

/// A constant gain inside the band: the floor min(α(0), α_m) − c·h − 1e-9 and the bound
/// sup α on [0, T/2] + 10·c·h, each slack by hand.
#[test]
fn the_adaptive_floor_and_bound_slacks_by_hand() {
    let c = 40.0;
    let h = 1.0 / 1024.0;
    let law = FixedRates {
        r: 0.0,
        alpha_rate: 0.0,
        alpha0: 0.3,
    };
    let (result, report) = run_ast(&law, &ast_case(0.01, 0.0, 0.0, 0.0, 0.0));
    result.unwrap();
    let floor = report.tally(Property::AdaptiveSuperTwisting).unwrap();
    assert_eq!(floor.evaluations, 2049);
    assert!(
        (floor.min_slack - (0.3 - (0.05 - c * h - 1e-9))).abs() < 1e-15,
        "{floor:?}"
    );
    let bound = report.tally(Property::GainBounded).unwrap();
    assert_eq!(bound.evaluations, 1);
    assert!((bound.min_slack - 10.0 * c * h).abs() < 1e-15, "{bound:?}");
}

/// A gain that grows at 1/s from inside the band winds up: sup α on [T/2, T] = α(0) + T
/// against α(0) + T/2 + 10·c·h, and the band was first reached at t = 0.
#[test]
fn a_growing_gain_is_refuted_with_its_sups_by_hand() {
    let law = FixedRates {
        r: 0.0,
        alpha_rate: 1.0,
        alpha0: 0.3,
    };
    let (result, _) = run_ast(&law, &ast_case(0.01, 0.0, 0.0, 0.0, 0.0));
    let c = result.expect_err("α winds up");
    assert_eq!(c.property, Property::GainBounded, "{c}");
    assert!((c.measured.1 - 2.3).abs() < 1e-12, "{c}");
    assert!(
        (c.bound - (1.3 + 10.0 * 40.0 / 1024.0)).abs() < 1e-12,
        "{c}"
    );
    assert_eq!(scalar(&c, "t(|s| ≤ μ)"), 0.0, "{c}");
}

/// ṡ = F̃(t) alone (the law does nothing): s(T/2) = s0 + ∫₀^{T/2} F̃, with
/// F̃ = F̃(0) + aLt (ω = 0) or F̃(0) + (aL/ω)(sin(ωt + φ) − sin φ).
#[test]
fn the_perturbation_integrates_to_s_by_hand() {
    let law = FixedRates {
        r: 0.0,
        alpha_rate: 0.0,
        alpha0: 0.3,
    };
    // aL = 0.25·2 (L = 2 in every case here).
    let (s0, f0, a) = (0.1, 0.2, 0.25);
    let al = a * 2.0;
    let (omega, phase) = (3.0f64, 0.4f64);
    let t = 1.0;
    let ramp = s0 + f0 * t + al * t * t / 2.0;
    let sine = s0
        + f0 * t
        + al / omega * ((phase.cos() - (omega * t + phase).cos()) / omega - t * phase.sin());
    for (omega, phase, expected) in [(0.0, 0.0, ramp), (omega, phase, sine)] {
        let (result, _) = run_ast(&law, &ast_case(s0, f0, a, omega, phase));
        let c = result.expect_err("s drifts outside the band");
        assert_eq!(c.property, Property::AdaptiveSuperTwisting, "{c}");
        assert!(
            (c.measured.1 - expected).abs() < 1e-10,
            "ω = {omega}: {c}, expected {expected}"
        );
        assert_eq!(c.bound, 0.05);
    }
}

/// A run that reaches: s stays at 0 while x2 = v + F̃ falls at 1/s from 2, so V^{1/2} = x2
/// reaches r = 0.25·2 at t* = 1.5 s, within one step (0.002·x2 ≤ 4 ms) after which the
/// slack bound − t is recorded, bound = 2(2 − 0.5)/γ.
#[test]
fn the_reaching_time_slack_by_hand() {
    let claim = Claims(cert());
    let falls = Drifts { r: -0.25, w: -1.0 };
    let (result, report) = run(
        &falls,
        &claim,
        &case(0.0, 1.75, 0.25, 0.0, Perturbation::Constant(0.0)),
    );
    result.unwrap();
    let bound = 2.0 * (2.0 - 0.5) / claim.0.gamma;
    let slack = report
        .tally(Property::SuperTwistingReachingTime)
        .unwrap()
        .min_slack;
    let late = (bound - 1.5) - slack;
    assert!(
        (0.0..=0.004).contains(&late),
        "slack {slack}, bound − t* = {}",
        bound - 1.5
    );
}

/// The cases check_super_twisting draws span their documented ranges: |s0| in `sliding`
/// with both signs, v0 and F̃(0) in ±`integral`, L in `lipschitz` (0 about one time in
/// five), each perturbation about a third of the time, f in `radius`.
#[test]
fn the_super_twisting_cases_span_their_ranges() {
    let config = SuperTwistingCheckConfig::default();
    let cases = sample(&slidemode::verify::super_twisting_case(&config), 600);
    let x = config.integral;
    spans(
        "s0 > 0",
        cases.iter().map(|c| c.s0).filter(|&s| s > 0.0),
        config.sliding.0,
        config.sliding.1,
    );
    spans(
        "−s0 > 0",
        cases.iter().map(|c| -c.s0).filter(|&s| s > 0.0),
        config.sliding.0,
        config.sliding.1,
    );
    spans("v0", cases.iter().map(|c| c.v0), -x, x);
    spans("F̃(0)", cases.iter().map(|c| c.f0), -x, x);
    let l: Vec<f64> = cases
        .iter()
        .map(|c| c.lipschitz)
        .filter(|&l| l > 0.0)
        .collect();
    assert!(
        (60..180).contains(&(cases.len() - l.len())),
        "{} with L = 0",
        cases.len() - l.len()
    );
    spans("L", l, config.lipschitz.0, config.lipschitz.1);
    spans(
        "f",
        cases.iter().map(|c| c.radius),
        config.radius.0,
        config.radius.1,
    );
    let worst = cases
        .iter()
        .filter(|c| c.perturbation == Perturbation::WorstCase)
        .count();
    let sines = cases
        .iter()
        .filter(|c| matches!(c.perturbation, Perturbation::Sinusoid { .. }))
        .count();
    assert!(
        (150..250).contains(&worst) && (150..250).contains(&sines),
        "{worst}, {sines}"
    );
}

/// The cases check_adaptive_super_twisting draws span theirs: |s0| in `sliding` with both
/// signs, F̃(0) in ±`disturbance`, L in `lipschitz`, a ∈ [−1, 1], ω = 0 about one time in
/// four else in [0.1, 10), φ ∈ [0, 2π).
#[test]
fn the_adaptive_super_twisting_cases_span_their_ranges() {
    let config = AdaptiveSuperTwistingCheckConfig::default();
    let cases = sample(
        &slidemode::verify::adaptive_super_twisting_case(&config),
        600,
    );
    let (lo, hi) = config.sliding;
    spans(
        "s0 > 0",
        cases.iter().map(|c| c.s0).filter(|&s| s > 0.0),
        lo,
        hi,
    );
    spans(
        "−s0 > 0",
        cases.iter().map(|c| -c.s0).filter(|&s| s > 0.0),
        lo,
        hi,
    );
    let d = config.disturbance;
    spans("F̃(0)", cases.iter().map(|c| c.f0), -d, d);
    spans(
        "L",
        cases.iter().map(|c| c.lipschitz),
        config.lipschitz.0,
        config.lipschitz.1,
    );
    spans("a", cases.iter().map(|c| c.amplitude), -1.0, 1.0);
    let ramps = cases.iter().filter(|c| c.omega == 0.0).count();
    assert!((100..200).contains(&ramps), "{ramps} ramps");
    spans(
        "ω",
        cases.iter().map(|c| c.omega).filter(|&w| w > 0.0),
        0.1,
        10.0,
    );
    spans(
        "φ",
        cases.iter().map(|c| c.phase),
        0.0,
        std::f64::consts::TAU,
    );
}

/// A run still short of r after 400 000 steps gives up: with 4·10⁹ steps per bound the
/// step is its floor 1e-9·bound, and x2 falling at 1/s is 15 ms along when the count runs
/// out, far from r (at 1.5 s).
#[test]
fn a_run_gives_up_after_400_000_steps() {
    let claim = Claims(cert());
    let falls = Drifts { r: -0.25, w: -1.0 };
    let config = SuperTwistingCheckConfig {
        steps: 4_000_000_000,
        ..SuperTwistingCheckConfig::default()
    };
    let c0 = case(0.0, 1.75, 0.25, 0.0, Perturbation::Constant(0.0));
    let c = check_super_twisting_case(&falls, &claim, &config, &c0, &mut Report::default())
        .unwrap_err();
    assert_eq!(c.property, Property::SuperTwistingReachingTime, "{c}");
    assert_eq!(&*c.note, "400001 RK4 steps", "{c}");
    let bound = 2.0 * (2.0 - 0.5) / claim.0.gamma;
    assert!(
        (scalar(&c, "t") - 400_001.0 * 1e-9 * bound).abs() < 1e-9,
        "{c}"
    );
}
