//! Lemma 2: the disturbance observer's error decays as e^{−Kt} for a constant
//! disturbance and stays within sup|Ḟ|/K for a bounded-rate one.

use nalgebra::{SVector, Vector2};
use slidemode::context::{AppliedControl, Context};
use slidemode::observers::{DisturbanceObserver, NullObserver, Observer};
use slidemode::verify::{ObserverCheckConfig, ObserverGuarantee, Property, check_observer};

#[test]
fn lemma2_holds_for_the_paper_observer() {
    let observer = DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap();
    let report = check_observer(&observer, &ObserverCheckConfig::default())
        .unwrap_or_else(|e| panic!("{e}"));
    println!("{report}");
    for p in [
        Property::ObserverErrorBound,
        Property::ObserverExponentialDecay,
    ] {
        assert!(
            report.tally(p).is_some_and(|t| t.evaluations > 0),
            "{p} never evaluated"
        );
    }
}

#[test]
fn lemma2_holds_for_unequal_gains() {
    for gains in [Vector2::new(1.0, 100.0), Vector2::new(5.0, 0.5)] {
        let observer = DisturbanceObserver::new(gains).unwrap();
        check_observer(&observer, &ObserverCheckConfig::default())
            .unwrap_or_else(|e| panic!("{gains}: {e}"));
    }
}

#[test]
fn no_observer_meets_the_k_equals_zero_bound() {
    check_observer::<_, 2>(&NullObserver, &ObserverCheckConfig::default())
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn an_overclaimed_decay_rate_is_rejected() {
    // The observer of Eq. (11) with a claim twice as fast as the truth.
    let observer = ClaimsRate(DisturbanceObserver::uniform(40.0).unwrap(), 80.0);
    let err = check_observer(&observer, &ObserverCheckConfig::default()).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert!(matches!(
        c.property,
        Property::ObserverErrorBound | Property::ObserverExponentialDecay
    ));
    assert!(c.measured.1 > c.bound);
    assert!(c.input("F̃(0)").is_some() && c.input("t").is_some());
}

/// For a constant disturbance Lemma 2's bound is attained: F̃(t) = F̃(0)e^{−Kt} exactly, so
/// the smallest slack of both properties is the checker's rounding tolerance alone (a
/// loosened bound or a mis-recorded slack shows as a large margin here).
#[test]
fn lemma2_is_tight_for_a_constant_disturbance() {
    let observer = DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap();
    let config = ObserverCheckConfig {
        amplitude: 0.0,
        cases: 16,
        ..ObserverCheckConfig::default()
    };
    let report = check_observer(&observer, &config).unwrap_or_else(|e| panic!("{e}"));
    println!("{report}");
    for p in [
        Property::ObserverErrorBound,
        Property::ObserverExponentialDecay,
    ] {
        let t = report.tally(p).expect("evaluated");
        assert!(t.evaluations > 0, "{p} never evaluated");
        assert!(
            (0.0..1e-5).contains(&t.min_slack),
            "{p}: smallest slack {} (the bound is attained)",
            t.min_slack
        );
    }
}

/// The cases check_observer draws span the configured ranges, both signs: F0 ∈ ±offset,
/// A ∈ ±amplitude (zero in about one case in three), ω in its range, φ ∈ [0, 2π),
/// q(0) ∈ ±1, q̇(0) ∈ ±velocity, B ∈ ±nominal_acceleration, ν ∈ [0.1, 5].
#[test]
fn the_observer_cases_span_their_ranges() {
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::TestRunner;
    let config = ObserverCheckConfig::default();
    let strategy = slidemode::verify::observer_case::<2>(&config);
    let mut runner = TestRunner::deterministic();
    let cases: Vec<_> = (0..300)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();
    let spans = |what: &str, values: Vec<f64>, lo: f64, hi: f64| {
        let (min, max) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        assert!(
            min >= lo && max <= hi,
            "{what}: [{min}, {max}] outside [{lo}, {hi}]"
        );
        let w = hi - lo;
        assert!(
            min < lo + 0.1 * w && max > hi - 0.1 * w,
            "{what}: [{min}, {max}] only"
        );
    };
    let all = |f: fn(&slidemode::verify::ObserverCase<2>) -> SVector<f64, 2>| {
        cases
            .iter()
            .flat_map(|c| f(c).iter().copied().collect::<Vec<_>>())
            .collect::<Vec<_>>()
    };
    spans("F0", all(|c| c.offset), -config.offset, config.offset);
    spans(
        "A",
        all(|c| c.amplitude),
        -config.amplitude,
        config.amplitude,
    );
    spans("ω", all(|c| c.omega), config.omega.0, config.omega.1);
    spans("φ", all(|c| c.phase), 0.0, std::f64::consts::TAU);
    spans("q(0)", all(|c| c.initial.q), -1.0, 1.0);
    spans(
        "q̇(0)",
        all(|c| c.initial.qd),
        -config.velocity,
        config.velocity,
    );
    let b = config.nominal_acceleration;
    spans("B", all(|c| c.nominal_amplitude), -b, b);
    spans("ν", all(|c| c.nominal_omega), 0.1, 5.0);
    let constant = cases
        .iter()
        .filter(|c| c.amplitude == SVector::<f64, 2>::zeros())
        .count();
    assert!((60..140).contains(&constant), "{constant} of 300 constant");
}

/// The observer of Eq. (11) claiming the rate `k`.
struct ClaimsRate(DisturbanceObserver<f64, 2>, f64);

impl Observer<f64, 2> for ClaimsRate {
    type State = SVector<f64, 2>;
    fn initial_state(&self, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.initial_state(ctx)
    }
    fn estimate(&self, z: &SVector<f64, 2>, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.estimate(z, ctx)
    }
    fn state_rate(
        &self,
        z: &SVector<f64, 2>,
        ctx: &Context<f64, 2>,
        applied: &AppliedControl<f64, 2>,
    ) -> SVector<f64, 2> {
        self.0.state_rate(z, ctx, applied)
    }
}

impl ObserverGuarantee<f64, 2> for ClaimsRate {
    fn error_decay_rate(&self) -> SVector<f64, 2> {
        SVector::repeat(self.1)
    }
}

/// The simulated horizon is `horizon`/min k at the step 0.01/max(k, ω, ν, 1/horizon): with
/// k = 40, ω = 1 and ν ≤ 5, 0.125 s at h = 2.5e-4, so each case evaluates Lemma 2 at every
/// step for both joints. A claimed k = 1e-12 (a horizon of 5·10¹² s) is refused before
/// simulating, a `Harness` counterexample.
#[test]
fn the_simulated_horizon_follows_the_claimed_rate() {
    let config = ObserverCheckConfig {
        cases: 1,
        omega: (1.0, 1.0),
        ..ObserverCheckConfig::default()
    };
    let observer = DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap();
    let report = check_observer(&observer, &config).unwrap_or_else(|e| panic!("{e}"));
    let (t_end, h) = (config.horizon / 40.0, 0.01 / 40.0);
    let (mut t, mut steps) = (0.0, 0u64);
    while t < t_end {
        t += h;
        steps += 1;
    }
    let evaluations = report
        .tally(Property::ObserverErrorBound)
        .unwrap()
        .evaluations;
    assert_eq!(evaluations, 2 * steps);
    let slow = ClaimsRate(observer, 1e-12);
    let err = check_observer(&slow, &config).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::Harness);
    assert!(c.measured.1 > slidemode::verify::MAX_OBSERVER_STEPS, "{c}");
}
