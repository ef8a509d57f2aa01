//! The anti-windup claim under input saturation: the projected Eq. (17) keeps its gain in
//! [K_min, K_max] on saturated closed-loop runs; the unprojected law is rejected with a
//! counterexample that names the saturation level and the time K̂ left the interval.

use slidemode::adaptation::{
    DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, Projection, ProjectionParams,
};
use slidemode::verify::{
    Property, Relation, SaturatedGainCheckConfig, Value, check_saturated_gain,
};

fn dead_zone() -> DeadZoneAdaptiveLaw<f64> {
    DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap()
}

/// [0, 10]: above the K̂1 ≈ 4.5 of the unsaturated article run (its Table 2 value too).
fn projected() -> Projection<f64, DeadZoneAdaptiveLaw<f64>> {
    Projection::new(ProjectionParams {
        k_min: 0.0,
        k_max: 10.0,
        inner: dead_zone(),
    })
    .unwrap()
}

#[test]
fn the_projected_gain_stays_in_its_interval_under_saturation() {
    let cfg = SaturatedGainCheckConfig::default();
    let report = check_saturated_gain(&projected(), (0.0, 10.0), &cfg).unwrap();
    let tally = report.tally(Property::GainBounded).unwrap();
    println!("{report}");
    // Every sample of every case: 24 cases × 12 001 samples × 2 joints (fewer if a run
    // with a very low limit diverged and was checked on its recorded part).
    assert!(tally.evaluations > 24 * 2 * 1000, "{tally:?}");
    // The bound is reached (slack 0 up to the tolerance): the projection did act.
    assert!(tally.min_slack < 1e-6, "{tally:?}");
}

#[test]
fn the_unprojected_law_winds_up_and_is_rejected() {
    let cfg = SaturatedGainCheckConfig::default();
    let err = check_saturated_gain(&dead_zone(), (0.0, 10.0), &cfg).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::GainBounded);
    assert_eq!(c.relation, Relation::AtMost);
    assert_eq!(c.bound, 10.0);
    assert!(c.measured.1 > 10.0, "{c}");
    // Shrunk towards a saturation level at which the arm still cannot follow.
    let Some(&Value::Scalar(tau)) = c.input("τ_max (N·m)") else {
        panic!("τ_max missing: {c}");
    };
    assert!((30.0..=60.0).contains(&tau), "{c}");
    let text = c.to_string();
    for needle in ["K̂ᵢ(t)", "τ_max", "K_max", "t (s)", "winds up"] {
        assert!(text.contains(needle), "{needle} missing from:\n{text}");
    }
    println!("{text}");
}

#[test]
fn an_invalid_configuration_is_an_error_before_any_run() {
    let cfg = SaturatedGainCheckConfig {
        saturation: (50.0, 10.0),
        ..SaturatedGainCheckConfig::default()
    };
    assert!(check_saturated_gain(&projected(), (0.0, 10.0), &cfg).is_err());
    let cfg = SaturatedGainCheckConfig::default();
    assert!(check_saturated_gain(&projected(), (-1.0, 10.0), &cfg).is_err());
}

/// A fixed gain K = (3, 4) over 50 ms: each joint's slack min(K − K_min, K_max − K) plus
/// the tolerance 1e-9·(1 + K_max) by hand — at the upper end K_max = 4 the slack is the
/// tolerance itself, 0.5e-9·K_max beyond it still passes, and a K_min 2e-9·(1 + K_max)
/// above K1 = 3 is refuted at the lower end.
#[test]
fn the_interval_slack_and_tolerance_by_hand() {
    use nalgebra::Vector2;
    use slidemode::adaptation::FixedGain;
    let cfg = SaturatedGainCheckConfig {
        cases: 1,
        horizon: 0.05,
        ..SaturatedGainCheckConfig::default()
    };
    let gain = FixedGain::new(Vector2::new(3.0, 4.0)).unwrap();
    let tol = |k_max: f64| 1e-9 * (1.0 + k_max);
    let report = check_saturated_gain(&gain, (2.5, 4.0), &cfg).unwrap();
    let tally = report.tally(Property::GainBounded).unwrap();
    assert_eq!(tally.evaluations, 2 * 51, "{tally:?}");
    assert_eq!(tally.min_slack, tol(4.0), "{tally:?}");
    let below = 4.0 / (1.0 + 0.5e-9);
    let report = check_saturated_gain(&gain, (2.5, below), &cfg).unwrap();
    let slack = report.tally(Property::GainBounded).unwrap().min_slack;
    assert!(
        (slack - ((below - 4.0) + tol(below))).abs() < 1e-20,
        "{slack}"
    );
    let k_min = 3.0 + 2.0 * tol(4.0);
    let err = check_saturated_gain(&gain, (k_min, 4.0), &cfg).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(
        (c.property, c.relation, c.bound),
        (Property::GainBounded, Relation::AtLeast, k_min),
        "{c}"
    );
    assert_eq!(c.measured.1, 3.0);
    assert_eq!(c.input("joint"), Some(&0.0.into()));
}

/// The case's factor scales the article's disturbance: the unprojected K̂, which integrates
/// |s|, first passes K_max = 4 sooner under a stronger one. Measured (τ_max = 10⁴ N·m, never
/// reached): at t = 0.202 s with d × 0.5 and 0.191 s with d × 1.5; the counterexample names
/// the factor.
#[test]
fn a_stronger_disturbance_winds_the_gain_up_sooner() {
    let first_exit = |factor: f64| {
        let cfg = SaturatedGainCheckConfig {
            cases: 1,
            saturation: (1e4, 1e4),
            disturbance: (factor, factor),
            ..SaturatedGainCheckConfig::default()
        };
        let err = check_saturated_gain(&dead_zone(), (0.0, 4.0), &cfg).unwrap_err();
        let c = err.counterexample().expect("a counterexample").clone();
        assert_eq!(c.input("disturbance factor"), Some(&factor.into()), "{c}");
        let Some(&Value::Scalar(t)) = c.input("t (s)") else {
            panic!("t missing: {c}");
        };
        t
    };
    let (weak, strong) = (first_exit(0.5), first_exit(1.5));
    assert!(
        strong + 0.005 < weak,
        "d × 1.5 at {strong} s, d × 0.5 at {weak} s"
    );
}
