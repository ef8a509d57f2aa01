//! Every reaching law against its own guarantee, and the checkers rejecting flawed laws.

use nalgebra::SVector;
use proptest::prelude::*;
use slidemode::laws::{
    AnyReachingLaw, ConstantRateReachingLaw, ExponentialReachingLaw, ModifiedReachingLaw,
    ModifiedReachingLawParams, NerlParams, NerlVariant, NewExponentialReachingLaw,
    NovelReachingLaw, NrlMeasure, NrlParams, ReachingContext, ReachingLaw, Switching, sign,
};
use slidemode::verify::harness::{
    DisturbanceSignal, Reach, ReachOutcome, StepPolicy, simulate_reaching,
};
use slidemode::verify::{
    Counterexample, Property, ReachingCheckConfig, ReachingGuarantee, Relation,
    check_reaching_case, check_reaching_law, integrated_reaching_time, reaching_case, run_cases,
    strategies,
};

fn config() -> ReachingCheckConfig {
    ReachingCheckConfig::default()
}

fn paper_law(switching: Switching<f64>) -> ModifiedReachingLaw<f64> {
    ModifiedReachingLaw::new(ModifiedReachingLawParams {
        delta0: 0.5,
        delta1: 0.001,
        theta: 0.1,
        epsilon: 1.0,
        p: 1.0,
        phi: 5.0,
        lambda: 1.6,
        switching,
    })
    .unwrap()
}

fn switchings() -> [Switching<f64>; 3] {
    [
        Switching::Sign,
        Switching::tanh(70.0).unwrap(),
        Switching::saturation(0.05).unwrap(),
    ]
}

/// Runs the full check and fails with the printed counterexample.
fn verify<L, const N: usize>(name: &str, law: &L)
where
    L: ReachingLaw<f64, N, State = ()> + ReachingGuarantee<f64>,
{
    match check_reaching_law::<_, _, N>(law, law, &config()) {
        Ok(report) => {
            for p in [
                Property::Oddness,
                Property::Continuity,
                Property::LyapunovDecrease,
            ] {
                assert!(
                    report.tally(p).is_some_and(|t| t.evaluations > 0),
                    "{name}: {p} never evaluated"
                );
            }
        }
        Err(e) => panic!("{name}:\n{e}"),
    }
}

#[test]
fn constant_rate_law_meets_its_guarantee() {
    for sw in switchings() {
        verify::<_, 2>(
            &format!("constant rate {sw:?}"),
            &ConstantRateReachingLaw::new(sw).unwrap(),
        );
    }
}

#[test]
fn exponential_law_meets_its_guarantee() {
    for sw in switchings() {
        verify::<_, 2>(
            &format!("exponential {sw:?}"),
            &ExponentialReachingLaw::new(2.0, sw).unwrap(),
        );
    }
}

#[test]
fn nerl_meets_its_guarantee() {
    for variant in [NerlVariant::Original, NerlVariant::Printed] {
        for sw in switchings() {
            let law = NewExponentialReachingLaw::new(NerlParams {
                delta: 0.5,
                epsilon: 1.0,
                p: 1.0,
                variant,
                switching: sw,
            })
            .unwrap();
            verify::<_, 2>(&format!("NERL {variant:?} {sw:?}"), &law);
        }
    }
}

#[test]
fn nrl_meets_its_guarantee() {
    for measure in [
        NrlMeasure::PositionErrorNorm,
        NrlMeasure::SlidingVariable,
        NrlMeasure::StateNorm,
    ] {
        for sw in [Switching::Sign, Switching::tanh(70.0).unwrap()] {
            let law = NovelReachingLaw::new(NrlParams {
                k3: 5.0,
                power: 2.0,
                measure,
                switching: sw,
            })
            .unwrap();
            verify::<_, 2>(&format!("NRL {measure:?} {sw:?}"), &law);
        }
    }
}

#[test]
fn modified_law_meets_its_guarantee() {
    for sw in switchings() {
        verify::<_, 2>(&format!("modified {sw:?}"), &paper_law(sw));
    }
}

fn modified_params() -> impl Strategy<Value = ModifiedReachingLaw<f64>> {
    (
        0.05..0.95_f64,
        strategies::magnitude(1e-4, 1.0),
        0.05..0.95_f64,
        strategies::magnitude(0.1, 5.0),
        strategies::magnitude(0.5, 3.0),
        strategies::magnitude(0.1, 20.0),
        strategies::magnitude(0.1, 5.0),
        prop_oneof![
            Just(Switching::Sign),
            (10.0..200.0_f64).prop_map(|l| Switching::Tanh { lambda: l })
        ],
    )
        .prop_map(
            |(delta0, delta1, theta, epsilon, p, phi, lambda, switching)| {
                ModifiedReachingLaw::new(ModifiedReachingLawParams {
                    delta0,
                    delta1,
                    theta,
                    epsilon,
                    p,
                    phi,
                    lambda,
                    switching,
                })
                .unwrap()
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(slidemode::verify::cases(48)))]

    /// Eq. (14) meets its guarantee for random parameters, not only the paper's.
    #[test]
    fn modified_law_meets_its_guarantee_for_any_parameters(
        law in modified_params(),
        case in reaching_case::<2>(&ReachingCheckConfig::default()),
    ) {
        let mut report = slidemode::verify::Report::default();
        if let Err(c) = check_reaching_case(&law, &law, &case, 400, &mut report) {
            return Err(TestCaseError::fail(format!("{law:?}\n{c}")));
        }
    }

    /// NERL (Fallaha et al. 2011): with the original N1 ∈ (∂, 1], K/N1(s) ≥ K, so it is
    /// never slower than the constant-rate law, and reaches no later.
    #[test]
    fn nerl_is_never_slower_than_constant_rate(
        x in strategies::magnitude(1e-9, 1e3),
        k in strategies::gain(0.1, 50.0),
        ratio in 0.0..0.9_f64,
        delta in 0.05..0.95_f64,
    ) {
        let nerl = NewExponentialReachingLaw::new(NerlParams {
            delta, epsilon: 1.0, p: 1.0, variant: NerlVariant::Original, switching: Switching::Sign,
        }).unwrap();
        let constant = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
        prop_assert!(nerl.reaching_speed(k, x) >= k);
        let d = ratio * k;
        let t_nerl = nerl.reaching_time_bound(k, x, d, 0.0).unwrap();
        let t_const = constant.reaching_time_bound(k, x, d, 0.0).unwrap();
        prop_assert!(t_nerl <= t_const * (1.0 + 1e-9), "NERL {t_nerl} > constant rate {t_const}");
    }
}

const NERL_CLAIM: Property = Property::Custom("NERL (Fallaha et al. 2011): K/N1(s) ≥ K");

/// The printed N1 = ∂ + (1 + ∂)e^{−ε1|s|^{p1}} has N1(0) = 1 + 2∂ > 1: near the surface
/// the printed NERL is slower than the constant-rate law. The checker finds it.
#[test]
fn printed_nerl_is_slower_than_constant_rate_near_the_surface() {
    let nerl = NewExponentialReachingLaw::new(NerlParams {
        delta: 0.5,
        epsilon: 1.0,
        p: 1.0,
        variant: NerlVariant::Printed,
        switching: Switching::Sign,
    })
    .unwrap();
    let strategy = (
        strategies::magnitude(1e-9, 1e3),
        strategies::gain(0.1, 50.0),
    );
    let err = run_cases(64, 1, &strategy, |&(x, k), report| {
        let g = nerl.reaching_speed(k, x);
        report.record(NERL_CLAIM, g - k);
        if g >= k {
            Ok(())
        } else {
            Err(Counterexample::new(
                NERL_CLAIM,
                ("K/N1(|s|)", g),
                Relation::AtLeast,
                k,
                "K (the constant-rate law's speed)",
            )
            .with("|s|", x)
            .with("K", k))
        }
    })
    .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    let slidemode::verify::Value::Scalar(x) = c.input("|s|").unwrap() else {
        panic!()
    };
    // N1(x) > 1 ⇔ (1 + ∂)e^{−x} > 1 − ∂ ⇔ x < ln 3 for ∂ = 0.5, ε1 = p1 = 1.
    assert!(
        *x < 3.0_f64.ln(),
        "the shrunk |s| = {x} should be below ln 3"
    );
    assert!(c.measured.1 < c.bound);
}

/// Fallaha et al.'s undisturbed reaching time (1/K)∫N1 = (1/K)[∂|s0| + (1 − ∂)(1 − e^{−ε|s0|})/ε]
/// (p1 = 1) against the provided quadrature bound.
#[test]
fn nerl_time_bound_matches_the_closed_form() {
    for (delta, eps, k, s0) in [
        (0.5_f64, 1.0_f64, 4.5_f64, 2.0_f64),
        (0.2, 3.0, 1.0, 1e3),
        (0.9, 0.5, 10.0, 1e-6),
    ] {
        let law = NewExponentialReachingLaw::new(NerlParams {
            delta,
            epsilon: eps,
            p: 1.0,
            variant: NerlVariant::Original,
            switching: Switching::Sign,
        })
        .unwrap();
        let exact = (delta * s0 + (1.0 - delta) * (1.0 - (-eps * s0).exp()) / eps) / k;
        let bound = law.reaching_time_bound(k, s0, 0.0, 0.0).unwrap();
        assert!((bound - exact).abs() <= 1e-9 * exact, "{bound} vs {exact}");
    }
}

/// The closed forms of the exponential and NRL laws equal the integral they replace.
#[test]
fn closed_form_bounds_equal_the_integral() {
    let exp = ExponentialReachingLaw::new(2.0, Switching::Sign).unwrap();
    let nrl = NovelReachingLaw::new(NrlParams {
        k3: 5.0,
        power: 2.0,
        measure: NrlMeasure::PositionErrorNorm,
        switching: Switching::Sign,
    })
    .unwrap();
    for (k, s0, d, eps) in [
        (1.0_f64, 10.0_f64, 0.5_f64, 1e-3_f64),
        (4.5, 1e3, 4.0, 0.3),
        (0.1, 1e-3, 0.0, 1e-9),
        (2.0, 5.0, 3.0, 1.0),
    ] {
        let closed = exp.reaching_time_bound(k, s0, d, eps).unwrap();
        let integral = integrated_reaching_time(|x| exp.reaching_speed(k, x), s0, d, eps).unwrap();
        assert!(
            (closed - integral).abs() <= 1e-8 * integral,
            "exponential: {closed} vs {integral}"
        );
        if 5.0 * eps > d {
            let closed = nrl.reaching_time_bound(k, s0, d, eps).unwrap();
            let integral =
                integrated_reaching_time(|x| nrl.reaching_speed(k, x), s0, d, eps).unwrap();
            assert!(
                (closed - integral).abs() <= 1e-8 * integral,
                "NRL: {closed} vs {integral}"
            );
        }
    }
}

/// The harness measures the time, not merely a lower value: with the worst-case
/// disturbance the constant-rate law's |s0|/(K − δ) (Gao & Hung 1993) is attained.
#[test]
fn constant_rate_bound_is_attained_by_the_worst_disturbance() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let (k, d, s0, eps) = (2.0, 1.5, 3.0, 1e-6);
    let bound = law.reaching_time_bound(k, s0, d, eps).unwrap();
    let policy = StepPolicy {
        max_step: bound / 400.0,
        max_relative_change: 0.02,
        max_steps: 100_000,
    };
    let rate = |t: f64, s: f64| -k * sign(s) + d * DisturbanceSignal::Adversarial.fraction(t, s);
    let ReachOutcome::Reached(r) = simulate_reaching(rate, s0, eps, 2.0 * bound, &policy) else {
        panic!("not reached")
    };
    assert!(
        r.t_before <= bound && bound <= r.t_after + 1e-12,
        "[{}, {}] vs {bound}",
        r.t_before,
        r.t_after
    );
}

// ---------------------------------------------------------------------------------
// The checkers can fail: flawed laws and over-optimistic guarantees are rejected.
// ---------------------------------------------------------------------------------

/// ṡ = −K sgn(s) + s/2, claiming the constant-rate guarantee g = K: the destabilising
/// term makes the claim false everywhere, most of all for large |s|.
struct Destabilised;

impl<const N: usize> ReachingLaw<f64, N> for Destabilised {
    type State = ();

    fn rate(&self, s: &SVector<f64, N>, ctx: &ReachingContext<'_, f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] * sign(s[i]) + 0.5 * s[i])
    }
}

impl ReachingGuarantee<f64> for Destabilised {
    fn reaching_speed(&self, gain: f64, _x: f64) -> f64 {
        gain
    }
    fn is_continuous(&self) -> bool {
        false
    }
}

#[test]
fn a_destabilised_law_is_rejected_with_a_readable_counterexample() {
    let err = check_reaching_law::<_, _, 2>(&Destabilised, &Destabilised, &config()).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    let text = c.to_string();
    println!("{text}");
    assert_eq!(c.property, Property::LyapunovDecrease);
    assert!(
        c.measured.1 > c.bound,
        "V̇ = {} should exceed the bound {}",
        c.measured.1,
        c.bound
    );
    for needle in [
        "Lyapunov decrease",
        "s ",
        "K ",
        "δ ",
        "F̃",
        "V̇ᵢ = sᵢ·ṡᵢ",
        "bound",
        "η(|sᵢ|)",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

/// ṡ = −K sgn(s) − 0.1: not odd.
struct Biased;

impl<const N: usize> ReachingLaw<f64, N> for Biased {
    type State = ();

    fn rate(&self, s: &SVector<f64, N>, ctx: &ReachingContext<'_, f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] * sign(s[i]) - 0.1)
    }
}

impl ReachingGuarantee<f64> for Biased {
    fn reaching_speed(&self, gain: f64, _x: f64) -> f64 {
        gain - 0.1
    }
    fn is_continuous(&self) -> bool {
        false
    }
}

#[test]
fn a_biased_law_is_rejected_as_not_odd() {
    let err = check_reaching_law::<_, _, 2>(&Biased, &Biased, &config()).unwrap_err();
    let c = err.counterexample().unwrap();
    println!("{c}");
    assert_eq!(c.property, Property::Oddness);
    assert!(c.measured.1 > 0.19);
}

/// The right law, a guarantee claiming continuity it does not have.
struct ClaimsContinuity(ConstantRateReachingLaw<f64>);

impl ReachingGuarantee<f64> for ClaimsContinuity {
    fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
        self.0.reaching_speed(gain, x)
    }
    fn is_continuous(&self) -> bool {
        true
    }
}

#[test]
fn a_false_continuity_claim_is_rejected() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let err = check_reaching_law::<_, _, 2>(&law, &ClaimsContinuity(law), &config()).unwrap_err();
    let c = err.counterexample().unwrap();
    println!("{c}");
    assert_eq!(c.property, Property::Continuity);
    assert!(c.note.contains("s = 0"));
}

/// The right speed, a reaching-time bound half as long as the truth.
struct HalfTime(ConstantRateReachingLaw<f64>);

impl ReachingGuarantee<f64> for HalfTime {
    fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
        self.0.reaching_speed(gain, x)
    }
    fn is_continuous(&self) -> bool {
        false
    }
    fn reaching_time_bound(&self, gain: f64, s0: f64, d: f64, eps: f64) -> Option<f64> {
        self.0
            .reaching_time_bound(gain, s0, d, eps)
            .map(|t| 0.5 * t)
    }
}

#[test]
fn an_optimistic_time_bound_is_rejected_by_simulation() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let err = check_reaching_law::<_, _, 2>(&law, &HalfTime(law), &config()).unwrap_err();
    let c = err.counterexample().unwrap();
    println!("{c}");
    assert_eq!(c.property, Property::ReachingTime);
    assert!(c.input("s0").is_some() && c.input("ε").is_some() && c.input("disturbance").is_some());
}

#[test]
fn an_invalid_configuration_is_a_typed_error() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let bad = ReachingCheckConfig {
        gain: (5.0, 1.0),
        ..config()
    };
    let err = check_reaching_law::<_, _, 2>(&law, &law, &bad).unwrap_err();
    assert!(
        matches!(err, slidemode::verify::VerifyError::Config(_)),
        "{err}"
    );
}

/// The pointwise disturbance F̃ᵢ = aᵢ·δ·sgn(sᵢ) by hand, with a joint on the surface
/// (sgn 0 = 0: no push there).
#[test]
fn the_pointwise_disturbance_by_hand() {
    use slidemode::state::{JointState, TrackingError};
    use slidemode::verify::ReachingCase;
    let case = ReachingCase {
        s: SVector::from([0.5, 0.0, -2.0]),
        gain: 3.0,
        disturbance_bound: 2.0,
        alignment: SVector::from([1.0, 1.0, 0.5]),
        error: TrackingError {
            e1: SVector::zeros(),
            e2: SVector::zeros(),
        },
        state: JointState::new(SVector::zeros(), SVector::zeros()),
        target_fraction: 0.5,
        signal: DisturbanceSignal::Adversarial,
    };
    assert_eq!(case.disturbance(), SVector::from([2.0, 0.0, -1.0]));
}

// ---------------------------------------------------------------------------------
// The pointwise checks' tolerances by hand: one joint, one case, the slack each check
// records computed from its formula (check_reaching_case's doc), and a flaw just past
// each tolerance rejected.
// ---------------------------------------------------------------------------------

/// One joint at `s` with gain K, bound δ and alignment a (F̃ = a·δ·sgn s), the worst-case
/// reaching signal, ε halfway to the band.
fn hand_case(s: f64, gain: f64, delta: f64, alignment: f64) -> slidemode::verify::ReachingCase<1> {
    use slidemode::state::{JointState, TrackingError};
    slidemode::verify::ReachingCase {
        s: SVector::from([s]),
        gain,
        disturbance_bound: delta,
        alignment: SVector::from([alignment]),
        error: TrackingError {
            e1: SVector::zeros(),
            e2: SVector::zeros(),
        },
        state: JointState::new(SVector::zeros(), SVector::zeros()),
        target_fraction: 0.5,
        signal: DisturbanceSignal::Adversarial,
    }
}

fn min_slack(report: &slidemode::verify::Report, p: Property) -> f64 {
    report.tally(p).expect("the property was checked").min_slack
}

/// ṡ = −K sgn(s) − β: r(−s) + r(s) = −2β, a bias of rounding size; it claims
/// g = K − 2β so that only oddness is at stake.
struct SlightlyBiased(f64);

impl ReachingLaw<f64, 1> for SlightlyBiased {
    type State = ();

    fn rate(&self, s: &SVector<f64, 1>, ctx: &ReachingContext<'_, f64, 1>) -> SVector<f64, 1> {
        SVector::from([-ctx.gain[0] * sign(s[0]) - self.0])
    }
}

impl ReachingGuarantee<f64> for SlightlyBiased {
    fn reaching_speed(&self, gain: f64, _x: f64) -> f64 {
        gain - 2.0 * self.0
    }
    fn is_continuous(&self) -> bool {
        false
    }
}

/// Oddness allows 1e-12·(1 + ‖r(s)‖∞): at K = 0.01, s = −1 (|r| = K − β) a bias of
/// 4e-13 (asymmetry 8e-13) passes with that slack, 6e-13 (1.2e-12) is rejected.
#[test]
fn the_oddness_tolerance_by_hand() {
    let (k, case) = (0.01, hand_case(-1.0, 0.01, 0.0, 1.0));
    let tol = |beta: f64| 1e-12 * (1.0 + (k - beta));
    let law = SlightlyBiased(4e-13);
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &law, &case, 400, &mut report).unwrap();
    let slack = min_slack(&report, Property::Oddness);
    let expected = tol(4e-13) - 8e-13;
    assert!((slack - expected).abs() < 1e-16, "{slack} vs {expected}");

    let law = SlightlyBiased(6e-13);
    let c = check_reaching_case(&law, &law, &case, 400, &mut report).unwrap_err();
    assert_eq!(c.property, Property::Oddness, "{c}");
    assert!((c.measured.1 - 1.2e-12).abs() < 1e-16, "{c}");
    assert!((c.bound - tol(6e-13)).abs() < 1e-18, "{c}");
}

/// Continuity at p = sᵢ allows J(h_small) ≤ 1e-2·J(h_large) + 1e-9·(1 + ‖r‖∞) with
/// h = 1e-12·|sᵢ| and 1e-3·|sᵢ|. The exponential law ṡ = −K sgn(s) − k s at s = 2 has
/// J(h) = 2kh and |r| = K + 2k.
#[test]
fn the_continuity_tolerance_by_hand() {
    let (big_k, k, s) = (1.0, 3.0, 2.0);
    let law = ExponentialReachingLaw::new(k, Switching::Sign).unwrap();
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &law, &hand_case(s, big_k, 0.0, 1.0), 400, &mut report).unwrap();
    let jump = |h: f64| 2.0 * k * h;
    let allowed = 1e-2 * jump(1e-3 * s) + 1e-9 * (1.0 + big_k + k * s);
    let expected = allowed - jump(1e-12 * s);
    let slack = min_slack(&report, Property::Continuity);
    assert!((slack - expected).abs() < 1e-13, "{slack} vs {expected}");
}

/// ṡ = −K sgn(s) below |s| = 2 and −2K sgn(s) from there: faster than the constant rate
/// (it claims g = K), with a jump at |s| = 2 that the continuity check finds.
struct SteppedGain;

impl ReachingLaw<f64, 1> for SteppedGain {
    type State = ();

    fn rate(&self, s: &SVector<f64, 1>, ctx: &ReachingContext<'_, f64, 1>) -> SVector<f64, 1> {
        let factor = if s[0].abs() >= 2.0 { 2.0 } else { 1.0 };
        SVector::from([-factor * ctx.gain[0] * sign(s[0])])
    }
}

impl ReachingGuarantee<f64> for SteppedGain {
    fn reaching_speed(&self, gain: f64, _x: f64) -> f64 {
        gain
    }
    fn is_continuous(&self) -> bool {
        false
    }
}

#[test]
fn a_jump_away_from_the_surface_is_reported_where_it_is() {
    let mut report = slidemode::verify::Report::default();
    let case = hand_case(2.0, 3.0, 0.0, 1.0);
    let c = check_reaching_case(&SteppedGain, &SteppedGain, &case, 400, &mut report).unwrap_err();
    assert_eq!(c.property, Property::Continuity, "{c}");
    assert_eq!(&*c.note, "r jumps away from s = 0");
    // J = |−2K − (−K)| = K at both step sizes.
    assert_eq!(c.measured.1, 3.0);
    assert_eq!(c.input("J(h_large)"), Some(&3.0.into()));
    assert_eq!(c.input("at sᵢ ="), Some(&2.0.into()));
    assert_eq!(c.input("h_small"), Some(&2e-12.into()));
    assert!((c.bound - (1e-2 * 3.0 + 1e-9 * 7.0)).abs() < 1e-15, "{c}");
    // Below the step the law is the constant-rate law and passes.
    check_reaching_case(
        &SteppedGain,
        &SteppedGain,
        &hand_case(1.0, 3.0, 0.0, 1.0),
        400,
        &mut report,
    )
    .unwrap();
}

/// The constant-rate law at s = −3, K = 2 and the worst-case disturbance (a = 1, δ = 0.5,
/// F̃ = −0.5): V̇ = s(r + F̃) = −3·(2 − 0.5) = −4.5 = −(K − δ)|s| exactly, so the decrease
/// slack is the tolerance 1e-12·|s|·(|r| + δ) = 7.5e-12; a claim 1e-9 faster is rejected.
#[test]
fn the_decrease_tolerance_by_hand() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let case = hand_case(-3.0, 2.0, 0.5, 1.0);
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &law, &case, 400, &mut report).unwrap();
    let slack = min_slack(&report, Property::LyapunovDecrease);
    assert!((slack - 7.5e-12).abs() < 1e-15, "{slack}");

    struct Faster(ConstantRateReachingLaw<f64>);
    impl ReachingGuarantee<f64> for Faster {
        fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
            self.0.reaching_speed(gain, x) + 1e-9
        }
        fn is_continuous(&self) -> bool {
            false
        }
    }
    let c = check_reaching_case(&law, &Faster(law), &case, 400, &mut report).unwrap_err();
    assert_eq!(c.property, Property::LyapunovDecrease, "{c}");
    assert_eq!(c.measured.1, -4.5);
    assert!((c.bound - -(1.5 + 1e-9) * 3.0).abs() < 1e-15, "{c}");
}

/// |a − b| ≤ rel·|b|.
fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// The constant-rate law's claims (Gao & Hung 1993) by hand, K = 2: with sgn, band 0 and
/// t = (|s0| − ε)/(K − δ) for δ < K, nothing for δ ≥ K; with tanh(4s) the band
/// artanh(δ/K)/4, with sat(s/0.25) the band 0.25·δ/K.
#[test]
fn the_constant_rate_guarantee_by_hand() {
    let sgn = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    assert!(!sgn.is_continuous());
    assert_eq!(sgn.band(2.0, 0.5), Some(0.0));
    assert_eq!(sgn.band(2.0, 2.0), None);
    assert!(close(
        sgn.reaching_time_bound(2.0, 3.0, 0.5, 0.1).unwrap(),
        2.9 / 1.5,
        1e-15
    ));
    // A negative ε counts as 0; an |s0| already inside ε takes no time.
    assert!(close(
        sgn.reaching_time_bound(2.0, -3.0, 0.5, -1.0).unwrap(),
        2.0,
        1e-15
    ));
    assert_eq!(sgn.reaching_time_bound(2.0, 0.05, 0.5, 0.1), Some(0.0));
    assert_eq!(sgn.reaching_time_bound(2.0, 3.0, 2.0, 0.0), None);
    let tanh = ConstantRateReachingLaw::new(Switching::tanh(4.0).unwrap()).unwrap();
    assert!(tanh.is_continuous());
    assert!(close(
        tanh.band(2.0, 1.0).unwrap(),
        0.5f64.atanh() / 4.0,
        1e-15
    ));
    assert_eq!(tanh.band(2.0, 2.0), None);
    let sat = ConstantRateReachingLaw::new(Switching::saturation(0.25).unwrap()).unwrap();
    assert!(close(sat.band(2.0, 1.0).unwrap(), 0.125, 1e-15));
    // The enum forwards the claims of the law it holds.
    assert!(!AnyReachingLaw::ConstantRate(sgn).is_continuous());
    assert!(AnyReachingLaw::ConstantRate(tanh).is_continuous());
}

/// The exponential law's claims by hand, k = 2, K = 1, sgn: band max(0, (δ − K)/k) and
/// t = (1/k) ln((k|s0| + K − δ)/(kε + K − δ)), nothing when kε + K − δ ≤ 0.
#[test]
fn the_exponential_guarantee_by_hand() {
    let sgn = ExponentialReachingLaw::new(2.0, Switching::Sign).unwrap();
    assert!(!sgn.is_continuous());
    assert_eq!(sgn.band(1.0, 3.0), Some(1.0));
    assert_eq!(sgn.band(1.0, 0.5), Some(0.0));
    let t = sgn.reaching_time_bound(1.0, -3.0, 0.5, 0.2).unwrap();
    assert!(close(t, (6.5f64 / 0.9).ln() / 2.0, 1e-15), "{t}");
    assert_eq!(sgn.reaching_time_bound(1.0, 0.1, 0.5, 0.2), Some(0.0));
    // ε at the band (kε + K − δ = 0) and below it: no bound.
    assert_eq!(sgn.reaching_time_bound(1.0, 3.0, 3.0, 1.0), None);
    assert_eq!(sgn.reaching_time_bound(1.0, 3.0, 3.0, 0.5), None);
    let tanh = ExponentialReachingLaw::new(2.0, Switching::tanh(4.0).unwrap()).unwrap();
    assert!(tanh.is_continuous());
}

/// The NERL and the modified law claim continuity exactly when their switching is
/// continuous.
#[test]
fn nerl_and_modified_claim_continuity_with_a_continuous_switching() {
    for (sw, continuous) in [
        (Switching::Sign, false),
        (Switching::tanh(4.0).unwrap(), true),
    ] {
        let nerl = NewExponentialReachingLaw::new(NerlParams {
            delta: 0.5,
            epsilon: 1.0,
            p: 1.0,
            variant: NerlVariant::Original,
            switching: sw,
        })
        .unwrap();
        assert_eq!(nerl.is_continuous(), continuous, "{sw:?}");
        assert_eq!(paper_law(sw).is_continuous(), continuous, "{sw:?}");
    }
}

/// The NRL's claims (Eq. 31) by hand, k3 = 5, p = 2, K = 2: g(x) = 5x, plus 2x² when
/// X = |s|. With X = ‖e1‖: band δ/k3 and t = (1/k3) ln((k3|s0| − δ)/(k3ε − δ)). With X = |s|
/// and sgn: g(x) = 3 at x = 1/2 (the band for δ = 3), and the time is
/// ∫_ε^{s0} dx/(2x² + 5x − δ) = (1/√(25 + 8δ)) ln((x − r1)/(x − r2)) between the bounds,
/// r1,2 = (−5 ± √(25 + 8δ))/4.
#[test]
fn the_nrl_guarantee_by_hand() {
    let nrl = |measure, switching| {
        NovelReachingLaw::new(NrlParams {
            k3: 5.0,
            power: 2.0,
            measure,
            switching,
        })
        .unwrap()
    };
    let errors = nrl(NrlMeasure::PositionErrorNorm, Switching::Sign);
    let sliding = nrl(NrlMeasure::SlidingVariable, Switching::Sign);
    assert!(!errors.is_continuous());
    assert!(sliding.is_continuous());
    assert!(nrl(NrlMeasure::PositionErrorNorm, Switching::tanh(4.0).unwrap()).is_continuous());
    assert!(close(errors.reaching_speed(2.0, 0.5), 2.5, 1e-15));
    assert!(close(sliding.reaching_speed(2.0, 0.5), 3.0, 1e-15));
    assert!(close(errors.band(2.0, 1.0).unwrap(), 0.2, 1e-15));
    assert!(close(sliding.band(2.0, 3.0).unwrap(), 0.5, 1e-15));
    let t = errors.reaching_time_bound(2.0, 2.0, 1.0, 0.5).unwrap();
    assert!(close(t, 6f64.ln() / 5.0, 1e-15), "{t}");
    assert_eq!(errors.reaching_time_bound(2.0, 2.0, 1.0, 0.2), None);
    assert_eq!(errors.reaching_time_bound(2.0, 0.1, 1.0, 0.2), Some(0.0));
    let root = 33f64.sqrt();
    let (r1, r2) = ((-5.0 + root) / 4.0, (-5.0 - root) / 4.0);
    let f = |x: f64| ((x - r1) / (x - r2)).ln() / root;
    let t = sliding.reaching_time_bound(2.0, 2.0, 1.0, 0.5).unwrap();
    assert!(
        close(t, f(2.0) - f(0.5), 1e-9),
        "{t} vs {}",
        f(2.0) - f(0.5)
    );
}

/// The disturbance signals by hand: sgn(s)·δ, a clamped constant, a clamped sinusoid
/// −1·sin(2·0.25 + 0.5) = −sin 1, and their descriptions.
#[test]
fn the_disturbance_signals_by_hand() {
    use DisturbanceSignal::*;
    assert_eq!(Adversarial.fraction(3.0, 0.3), 1.0);
    assert_eq!(Adversarial.fraction(3.0, -2.0), -1.0);
    assert_eq!(Constant(0.5).fraction(1.0, 1.0), 0.5);
    assert_eq!(Constant(-3.0).fraction(1.0, 1.0), -1.0);
    assert_eq!(Constant(3.0).fraction(1.0, 1.0), 1.0);
    let wave = Sinusoid {
        amplitude: -2.0,
        omega: 2.0,
        phase: 0.5,
    };
    assert_eq!(wave.fraction(0.25, 7.0), -(1f64.sin()));
    assert_eq!(Adversarial.describe(), "F̃ = δ·sgn(s) (adversarial)");
    assert_eq!(Constant(0.5).describe(), "F̃ = 0.5000·δ (constant)");
    let quarter = Sinusoid {
        amplitude: 0.5,
        omega: 2.0,
        phase: std::f64::consts::FRAC_PI_4,
    };
    assert_eq!(quarter.describe(), "F̃ = 0.5000·δ·sin(2.0000·t + 0.2500π)");
}

/// The harness's step policy by hand. ṡ = −s³ from 1: ρ|s|/|ṡ| = ρ/s² but
/// ρ/|∂ṡ/∂s| = ρ/(3s²) binds, so the step that reaches ε = 1/2 (at t = (1/ε² − 1)/2 = 1.5)
/// is ρ/(3 s(t_before)²) with s(t) = (1 + 2t)^{−1/2}. ṡ = −s with h_max = 0.1 binding up
/// to the horizon 0.25: the last step is shortened to land on it, s = e^{−0.25} (to RK4
/// error, 1.4e-7 in three steps; a step past the horizon gives e^{−0.3}).
#[test]
fn the_harness_step_policy_by_hand() {
    let policy = StepPolicy {
        max_step: 1.0,
        max_relative_change: 0.01,
        max_steps: 100_000,
    };
    let ReachOutcome::Reached(r) = simulate_reaching(|_, s| -s * s * s, 1.0, 0.5, 10.0, &policy)
    else {
        panic!("ṡ = −s³ reaches 1/2 at t = 1.5");
    };
    assert!(r.t_before <= 1.5 && 1.5 <= r.t_after, "{r:?}");
    let s_before = (1.0 + 2.0 * r.t_before).powf(-0.5);
    let h = r.t_after - r.t_before;
    let expected = 0.01 / (3.0 * s_before * s_before);
    assert!((h - expected).abs() <= 1e-4 * expected, "{h} vs {expected}");
    let policy = StepPolicy {
        max_step: 0.1,
        max_relative_change: 0.5,
        max_steps: 100,
    };
    match simulate_reaching(|_, s| -s, 1.0, 1e-3, 0.25, &policy) {
        ReachOutcome::NotReached { s } => {
            assert!((s - (-0.25f64).exp()).abs() < 1e-6, "{s}")
        }
        other => panic!("expected no reach by t = 0.25, got {other:?}"),
    }
    // ṡ = −1 from 1 with h = 0.1 (ρ|s|/|ṡ| ≥ 0.45, no slope): the 6th step crosses ε = 0.45,
    // and the steps are counted.
    let ReachOutcome::Reached(r) = simulate_reaching(|_, _| -1.0, 1.0, 0.45, 10.0, &policy) else {
        panic!("ṡ = −1 reaches 0.45 at t = 0.55");
    };
    assert_eq!(r.steps, 6, "{r:?}");
    assert!(
        (r.t_before - 0.5).abs() < 1e-12 && (r.t_after - 0.6).abs() < 1e-12,
        "{r:?}"
    );
    // A jump just above s (a difference quotient of −∞) bounds no step: it is skipped, not
    // read as a step of ρ/∞ = 0 that would never advance.
    let jump = |_: f64, s: f64| if s > 1.0 { -f64::MAX } else { -1.0 };
    assert!(
        matches!(
            simulate_reaching(jump, 1.0, 0.45, 10.0, &policy),
            ReachOutcome::Reached(Reach { steps: 6, .. })
        ),
        "a jump above s stalled the harness"
    );
}

/// ṡ = −c·s.
struct Proportional(f64);

impl ReachingLaw<f64, 1> for Proportional {
    type State = ();

    fn rate(&self, s: &SVector<f64, 1>, _: &ReachingContext<'_, f64, 1>) -> SVector<f64, 1> {
        SVector::from([-self.0 * s[0]])
    }
}

/// Claims no speed (η = 0) but the band `b` and the time `t` to every ε.
struct ClaimsBand {
    b: f64,
    t: Option<f64>,
}

impl ReachingGuarantee<f64> for ClaimsBand {
    fn reaching_speed(&self, _: f64, _: f64) -> f64 {
        0.0
    }
    fn is_continuous(&self) -> bool {
        true
    }
    fn band(&self, _: f64, _: f64) -> Option<f64> {
        Some(self.b)
    }
    fn reaching_time_bound(&self, _: f64, _: f64, _: f64, _: f64) -> Option<f64> {
        self.t
    }
}

/// The reaching condition sᵢṡᵢ < 0 holds from |sᵢ| > b(1 + 1e-9): a law at rest (ṡ = 0)
/// passes at b(1 + 5e-10) and at b(1 + 1e-9) itself, and is refuted at b(1 + 2e-9) with
/// sᵢṡᵢ = 0; a law ṡ = −cs records the slack −sᵢṡᵢ = cs² there.
#[test]
fn the_band_edge_by_hand() {
    let b = 0.5;
    let claim = ClaimsBand { b, t: None };
    let mut report = slidemode::verify::Report::default();
    for x in [b * (1.0 + 5e-10), b * (1.0 + 1e-9)] {
        check_reaching_case(
            &Proportional(0.0),
            &claim,
            &hand_case(x, 1.0, 0.0, 1.0),
            400,
            &mut report,
        )
        .unwrap_or_else(|c| panic!("|s| = {x}: {c}"));
        assert!(
            report.tally(Property::ReachingCondition).is_none(),
            "|s| = {x} is inside"
        );
    }
    let x = b * (1.0 + 2e-9);
    let c = check_reaching_case(
        &Proportional(0.0),
        &claim,
        &hand_case(-x, 1.0, 0.0, 1.0),
        400,
        &mut report,
    )
    .unwrap_err();
    assert_eq!(c.property, Property::ReachingCondition, "{c}");
    assert_eq!((c.measured.1, c.bound), (0.0, 0.0), "{c}");
    assert_eq!(c.input("band b"), Some(&b.into()));
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(
        &Proportional(3.0),
        &claim,
        &hand_case(-x, 1.0, 0.0, 1.0),
        400,
        &mut report,
    )
    .unwrap();
    let slack = min_slack(&report, Property::ReachingCondition);
    assert!(close(slack, 3.0 * x * x, 1e-15), "{slack}");
}

/// ṡ = −s from s0 = 2 with the band b = 0.5 and f = 0.5: ε = b + f(|s0| − b) = 1.25,
/// reached at t* = ln(2/1.25). A claim of 1 s records the slack 1 − t_before, t_before
/// within one step (≤ 0.5 % of s, ≤ 1/400 s) before t*; a claim of 0.2 s is refuted with
/// that ε, and a claim of 0 s or NaN outright.
#[test]
fn the_reaching_time_slack_and_target_by_hand() {
    let law = Proportional(1.0);
    let case = hand_case(2.0, 1.0, 0.0, 1.0);
    let t_star = (2.0f64 / 1.25).ln();
    let mut report = slidemode::verify::Report::default();
    let claim = |t| ClaimsBand { b: 0.5, t: Some(t) };
    check_reaching_case(&law, &claim(1.0), &case, 400, &mut report).unwrap();
    let slack = min_slack(&report, Property::ReachingTime);
    assert!(
        slack >= 1.0 - t_star && slack <= 1.0 - t_star + 0.005,
        "{slack} vs {}",
        1.0 - t_star
    );

    let c = check_reaching_case(&law, &claim(0.2), &case, 400, &mut report).unwrap_err();
    assert_eq!(c.property, Property::ReachingTime, "{c}");
    assert_eq!(c.input("ε"), Some(&1.25.into()), "{c}");
    assert_eq!(c.bound, 0.2);
    for t in [0.0, -1.0, f64::NAN] {
        let c = check_reaching_case(&law, &claim(t), &case, 400, &mut report).unwrap_err();
        assert_eq!(c.property, Property::ReachingTime, "{c}");
        assert_eq!(c.relation, slidemode::verify::Relation::Above, "{c}");
        assert_eq!(c.measured.1.to_bits(), t.to_bits(), "{c}");
        assert_eq!(c.input("ε"), Some(&1.25.into()), "{c}");
    }
}

/// The reaching run applies the worst case against the motion: ṡ = −s + δ sgn s with
/// δ = 0.6 from s0 = 2 to ε = 1.25 takes t* = ln(1.4/0.65) ≈ 0.767 s (ln 1.6 ≈ 0.470 s
/// undisturbed, ln(2.6/1.85) ≈ 0.340 s with the disturbance helping), so a claim of 0.8 s
/// holds with slack 0.8 − t_before (t_before within one step of t*) and 0.6 s is refuted.
#[test]
fn the_reaching_run_meets_the_worst_case_disturbance() {
    let law = Proportional(1.0);
    let case = hand_case(2.0, 1.0, 0.6, 1.0);
    let claim = |t| ClaimsBand { b: 0.5, t: Some(t) };
    let t_star = (1.4f64 / 0.65).ln();
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &claim(0.8), &case, 400, &mut report).unwrap();
    let slack = min_slack(&report, Property::ReachingTime);
    assert!(
        slack >= 0.8 - t_star && slack <= 0.8 - t_star + 0.005,
        "{slack} vs {}",
        0.8 - t_star
    );
    let c = check_reaching_case(&law, &claim(0.6), &case, 400, &mut report).unwrap_err();
    assert_eq!(c.property, Property::ReachingTime, "{c}");
    assert_eq!(c.bound, 0.6);
}

/// ε = 0 (a band of 0 and a target fraction of 0) is a band no numerical run reaches
/// (ṡ = −s only tends to 0): the reaching time is not simulated, and the pointwise
/// properties are still checked.
#[test]
fn a_target_band_of_zero_is_not_simulated() {
    let law = Proportional(1.0);
    let mut case = hand_case(2.0, 1.0, 0.0, 1.0);
    case.target_fraction = 0.0;
    let claim = ClaimsBand {
        b: 0.0,
        t: Some(1.0),
    };
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &claim, &case, 400, &mut report).unwrap();
    assert!(
        report
            .tally(Property::ReachingTime)
            .is_none_or(|t| t.evaluations == 0),
        "{report}"
    );
    assert!(min_slack(&report, Property::ReachingCondition) > 0.0);
}

/// The reaching run's step is at most bound/`steps` (and moves |s| by at most 0.5 %): with
/// `steps` = 4000 and a claim of 1 s, ṡ = −s from 2 reaches ε = 0.6 + 0.5·(2 − 0.6) = 1.3
/// at t* = ln(2/1.3) ≈ 0.4308 s with t_before within 2.5e-4 s of it (the 0.5 % rule alone
/// steps by 5e-3 s, and would stop at 0.430 s, 7.8e-4 s before).
#[test]
fn the_reaching_run_steps_at_most_bound_over_steps() {
    let law = Proportional(1.0);
    let case = hand_case(2.0, 1.0, 0.0, 1.0);
    let claim = ClaimsBand {
        b: 0.6,
        t: Some(1.0),
    };
    let t_star = (2.0f64 / 1.3).ln();
    let mut report = slidemode::verify::Report::default();
    check_reaching_case(&law, &claim, &case, 4000, &mut report).unwrap();
    let slack = min_slack(&report, Property::ReachingTime);
    assert!(
        slack >= 1.0 - t_star && slack <= 1.0 - t_star + 2.5e-4 * (1.0 + 1e-9),
        "{slack} vs {}",
        1.0 - t_star
    );
}
