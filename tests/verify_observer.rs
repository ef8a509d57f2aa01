//! Lemma 2: the disturbance observer's error decays as e^{−Kt} for a constant
//! disturbance and stays within sup|Ḟ|/K for a bounded-rate one.

mod strategy_spans;

use nalgebra::{SVector, Vector2};
use slidemode::context::{AppliedControl, Context};
use slidemode::observers::{DisturbanceObserver, NullObserver, Observer};
use slidemode::state::{DesiredState, JointState};
use slidemode::verify::{
    Counterexample, ObserverCase, ObserverCheckConfig, ObserverGuarantee, Property, Report, Value,
    check_observer, check_observer_case,
};
use strategy_spans::{joints, sample, spans};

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
    let config = ObserverCheckConfig::default();
    let cases = sample(&slidemode::verify::observer_case::<2>(&config), 300);
    let all = |f: fn(&ObserverCase<2>) -> SVector<f64, 2>| joints(&cases, f);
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
/// step for both joints (the step budget's refusal: `the_step_count_by_hand`).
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
}

/// F(t) = F0 + A sin(ωt + φ) and a(t) = B sin(νt), joint by joint.
#[test]
fn the_case_signals_by_hand() {
    let case = hand_case(Vector2::new(4.0, -2.0), Vector2::new(1.5, 0.5));
    let t = 0.7f64;
    let f = case.disturbance(t);
    assert_eq!(f[0], 4.0 + 1.5 * (2.0 * t + 0.3).sin());
    assert_eq!(f[1], -2.0 + 0.5 * (3.0 * t + 1.1).sin());
    let a = case.nominal(t);
    assert_eq!(a[0], 6.0 * (0.5 * t).sin());
    assert_eq!(a[1], -2.0 * (0.25 * t).sin());
    assert_eq!(case.rate_bound(), Vector2::new(3.0, 1.5));
}

fn hand_case(offset: Vector2<f64>, amplitude: Vector2<f64>) -> ObserverCase<2> {
    ObserverCase {
        offset,
        amplitude,
        omega: Vector2::new(2.0, 3.0),
        phase: Vector2::new(0.3, 1.1),
        initial: JointState::new(Vector2::new(0.2, -0.4), Vector2::new(1.0, -3.0)),
        nominal_amplitude: Vector2::new(6.0, -2.0),
        nominal_omega: Vector2::new(0.5, 0.25),
    }
}

fn vector(c: &Counterexample, name: &str) -> Vector2<f64> {
    match c.input(name) {
        Some(Value::Vector(v)) if v.len() == 2 => Vector2::new(v[0], v[1]),
        other => panic!("{name}: {other:?} in\n{c}"),
    }
}

fn scalar(c: &Counterexample, name: &str) -> f64 {
    match c.input(name) {
        Some(Value::Scalar(x)) => *x,
        other => panic!("{name}: {other:?} in\n{c}"),
    }
}

/// A counterexample names its whole case: rebuilt from its inputs, the case fails again
/// the same way, and F̃(0) = F(0) − F̂(0) of that case.
#[test]
fn a_counterexample_rebuilds_its_case() {
    let observer = ClaimsRate(DisturbanceObserver::uniform(40.0).unwrap(), 80.0);
    let config = ObserverCheckConfig::default();
    let c = check_observer(&observer, &config)
        .unwrap_err()
        .counterexample()
        .expect("a counterexample")
        .clone();
    let case = ObserverCase {
        offset: vector(&c, "F0"),
        amplitude: vector(&c, "A"),
        omega: vector(&c, "ω"),
        phase: vector(&c, "φ"),
        initial: JointState::new(vector(&c, "q(0)"), vector(&c, "q̇(0)")),
        nominal_amplitude: vector(&c, "B"),
        nominal_omega: vector(&c, "ν"),
    };
    let again = check_observer_case(&observer, config.horizon, &case, &mut Report::default())
        .expect_err("the rebuilt case fails too");
    assert_eq!(again, c);
    let xd = DesiredState {
        q: Vector2::zeros(),
        qd: Vector2::zeros(),
        qdd: Vector2::zeros(),
    };
    let ctx = Context::without_model(0.0, &case.initial, &xd);
    let f_hat0 = observer.estimate(&observer.initial_state(&ctx), &ctx);
    assert_eq!(vector(&c, "F̃(0)"), case.disturbance(0.0) - f_hat0);
}

/// With no decay claimed (k = 0) the run lasts `horizon` seconds at h = 0.01/max(ω, ν,
/// 1/horizon): ω = ν = 0.01 and a 100 s horizon give h = 1 s exactly, 100 steps, each
/// joint evaluated at each.
#[test]
fn the_step_count_by_hand() {
    let mut case = hand_case(Vector2::new(4.0, -2.0), Vector2::new(1.5, 0.5));
    case.omega = Vector2::repeat(0.01);
    case.nominal_omega = Vector2::repeat(0.01);
    let mut report = Report::default();
    check_observer_case::<_, 2>(&NullObserver, 100.0, &case, &mut report).unwrap();
    let tally = report.tally(Property::ObserverErrorBound).unwrap();
    assert_eq!(tally.evaluations, 200);
    // A claimed rate of 7.5e-5 would run T = 5/7.5e-5 s at h = 0.01/max(ω = 3, ν): 2·10⁷
    // steps, refused before the run (twice the budget: a run that short would pass, so
    // a budget that failed to refuse it shows here rather than as a hang).
    let slow = ClaimsRate(DisturbanceObserver::uniform(40.0).unwrap(), 7.5e-5);
    let c = check_observer_case(
        &slow,
        5.0,
        &hand_case(Vector2::zeros(), Vector2::zeros()),
        &mut Report::default(),
    )
    .unwrap_err();
    assert_eq!(c.property, Property::Harness, "{c}");
    assert!((c.measured.1 - 2e7).abs() <= 1e-8 * c.measured.1, "{c}");
}

/// ż = 0 from z(0) = 2 and F̂ = 3 + d·t, whatever the measurements, claiming rate `k`.
struct Fixed {
    k: f64,
    drift: f64,
}

impl Observer<f64, 1> for Fixed {
    type State = SVector<f64, 1>;
    fn initial_state(&self, _: &Context<f64, 1>) -> SVector<f64, 1> {
        SVector::repeat(2.0)
    }
    fn estimate(&self, _: &SVector<f64, 1>, ctx: &Context<f64, 1>) -> SVector<f64, 1> {
        SVector::repeat(3.0 + self.drift * ctx.t)
    }
    fn state_rate(
        &self,
        _: &SVector<f64, 1>,
        _: &Context<f64, 1>,
        _: &AppliedControl<f64, 1>,
    ) -> SVector<f64, 1> {
        SVector::zeros()
    }
}

impl ObserverGuarantee<f64, 1> for Fixed {
    fn error_decay_rate(&self) -> SVector<f64, 1> {
        SVector::repeat(self.k)
    }
}

fn case1(offset: f64, amplitude: f64, omega: f64) -> ObserverCase<1> {
    ObserverCase {
        offset: SVector::repeat(offset),
        amplitude: SVector::repeat(amplitude),
        omega: SVector::repeat(omega),
        phase: SVector::zeros(),
        initial: JointState::new(SVector::zeros(), SVector::zeros()),
        nominal_amplitude: SVector::repeat(1.0),
        nominal_omega: SVector::repeat(0.5),
    }
}

/// Lemma 2's bound e^{−kt}|F̃(0)| + (1 − e^{−kt})·|A|ω/k and its tolerance
/// 1e-8·(1 + ‖z‖∞ + |F̂| + |F| + |F̃(0)|), by hand at the first step, where an observer
/// that does not track F = 4 + sin t (F̃ = 1 + sin t) but claims k = 1 fails.
#[test]
fn the_error_bound_and_its_slack_by_hand() {
    let observer = Fixed { k: 1.0, drift: 0.0 };
    let mut report = Report::default();
    let c = check_observer_case(&observer, 5.0, &case1(4.0, 1.0, 1.0), &mut report).unwrap_err();
    assert_eq!(c.property, Property::ObserverErrorBound, "{c}");
    // h = 0.01/max(k = 1, ω = 1, ν = 0.5, 1/5).
    let h = 0.01f64;
    assert_eq!(scalar(&c, "t"), h);
    let f_tilde = 1.0 + h.sin();
    let bound = (-h).exp() * 1.0 + (1.0 - (-h).exp()) * 1.0 / 1.0;
    assert!((c.measured.1 - f_tilde).abs() < 1e-15, "{c}");
    assert!((c.bound - bound).abs() < 1e-15, "{c}");
    let tally = report.tally(Property::ObserverErrorBound).unwrap();
    assert_eq!(tally.evaluations, 1);
    let tol = 1e-8 * (1.0 + 2.0 + 3.0 + (4.0 + h.sin()) + 1.0);
    assert!(
        (tally.min_slack - (bound + tol - f_tilde)).abs() < 1e-15,
        "{tally:?}"
    );
}

/// For a constant F the exact decay F̃(0)e^{−kt} is checked to the same tolerance: an
/// estimate drifting by 1e-9·t (k = 0, F = 5, F̂ = 3 + 1e-9·t) stays inside it, with its
/// smallest slack at the last step, tol − 1e-9·t.
#[test]
fn the_exact_decay_slack_by_hand() {
    let observer = Fixed {
        k: 0.0,
        drift: 1e-9,
    };
    let mut report = Report::default();
    check_observer_case(&observer, 10.0, &case1(5.0, 0.0, 0.1), &mut report).unwrap();
    // h = 0.01/max(ω = 0.1, ν = 0.5, 1/10) = 0.02 s over 10 s: 500 steps, the last at
    // t = 500·h.
    let t = 500.0 * (0.01 / 0.5);
    let tol = 1e-8 * (1.0 + 2.0 + (3.0 + 1e-9 * t) + 5.0 + 2.0);
    let tally = report.tally(Property::ObserverExponentialDecay).unwrap();
    assert_eq!(tally.evaluations, 500);
    assert!(
        (tally.min_slack - (tol - 1e-9 * t)).abs() < 1e-15,
        "{tally:?}: t = {t}"
    );
}
