//! Guards the `validate()` of every check configuration in `slidemode::verify` (and the
//! interval check `check_saturated_gain` makes on its arguments): each default (or
//! documented valid) configuration passes; every rule, broken alone from it, is refused
//! with the exact parameter name (and offending value); every rule's boundary (a range
//! with min = max, a magnitude exactly 0, a band just below its limit) passes, so that a
//! removed rule or a flipped comparison fails here; and every public check function
//! refuses an invalid configuration with `VerifyError::Config` before running a case.

use core::fmt::Debug;
use nalgebra::SVector;
use slidemode::adaptation::{
    DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, PlestanAdaptiveGain, PlestanGainParams,
    SigmaModification, SigmaModificationParams,
};
use slidemode::error::ParamError;
use slidemode::laws::{
    AdaptiveSuperTwistingParams, AdaptiveSuperTwistingReachingLaw, ConstantRateReachingLaw,
    ModifiedReachingLaw, ModifiedReachingLawParams, SuperTwistingParams, SuperTwistingReachingLaw,
    Switching,
};
use slidemode::observers::{
    DisturbanceObserver, ExtendedStateObserver, NonlinearDisturbanceObserver,
};
use slidemode::plants::{PerturbedPlant, TwoLinkArm, TwoLinkParams};
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::{ClosedLoop, SimConfig};
use slidemode::surfaces::LinearSurface;
use slidemode::verify::{
    AdaptiveCheckConfig, AdaptiveSuperTwistingCheckConfig, ChenCheckConfig, ClosedLoopCase,
    ClosedLoopCheckConfig, ClosedLoopClaim, ConvergenceCheckConfig, GainIntervalCheckConfig,
    ModelCheckConfig, ObserverCheckConfig, PlestanCheckConfig, ReachingCheckConfig, Report,
    SaturatedGainCheckConfig, SlidingRegion, SuperTwistingCheckConfig, SurfaceCheckConfig,
    VerifyError, check_adaptive_lyapunov, check_adaptive_super_twisting,
    check_adaptive_super_twisting_law, check_chen_convergence, check_closed_loop,
    check_gain_interval, check_mass_matrix, check_observer, check_observer_convergence,
    check_plestan_gain, check_reaching_law, check_saturated_gain, check_skew_symmetry,
    check_super_twisting, check_surface,
};

/// A configuration's `validate`.
type Validate<C> = fn(&C) -> Result<(), ParamError>;

const RANGE_ORDER: &str = "a range with min <= max";

/// `a` and `b` are the same value (NaN equal to NaN).
fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

/// `validate(cfg)` refuses `cfg`, naming `name` with the offending `value`; returns the error.
#[track_caller]
fn rejects<C: Debug>(cfg: C, validate: Validate<C>, name: &str, value: f64) -> ParamError {
    match validate(&cfg) {
        Ok(()) => panic!("accepted, but `{name}` = {value} must be refused: {cfg:?}"),
        Err(e) => {
            assert_eq!(e.name, name, "wrong parameter named ({e}) for {cfg:?}");
            assert!(
                same(e.value, value),
                "`{name}`: reported value {} instead of {value} ({e}) for {cfg:?}",
                e.value
            );
            e
        }
    }
}

/// `validate(cfg)` accepts `cfg`.
#[track_caller]
fn accepts<C: Debug>(cfg: C, validate: Validate<C>) {
    if let Err(e) = validate(&cfg) {
        panic!("refused ({e}), but must pass: {cfg:?}");
    }
}

/// `check::positive` on the field `set` writes: 0, a negative, NaN and ±∞ are refused
/// with that value; the smallest positive value and 1 pass.
#[track_caller]
fn positive_rule<C: Copy + Debug>(
    base: C,
    validate: Validate<C>,
    name: &str,
    set: fn(&mut C, f64),
) {
    let with = |v: f64| {
        let mut c = base;
        set(&mut c, v);
        c
    };
    for v in [0.0, -0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = rejects(with(v), validate, name, v);
        assert_eq!(e.requirement, "finite and > 0", "{name} = {v}");
    }
    accepts(with(f64::MIN_POSITIVE), validate);
    accepts(with(1.0), validate);
}

/// `check::non_negative` on the field `set` writes: a negative (even the smallest), NaN and
/// ±∞ are refused with that value; exactly 0 and 1 pass.
#[track_caller]
fn non_negative_rule<C: Copy + Debug>(
    base: C,
    validate: Validate<C>,
    name: &str,
    set: fn(&mut C, f64),
) {
    let with = |v: f64| {
        let mut c = base;
        set(&mut c, v);
        c
    };
    for v in [
        -1.0,
        -f64::MIN_POSITIVE,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let e = rejects(with(v), validate, name, v);
        assert_eq!(e.requirement, "finite and >= 0", "{name} = {v}");
    }
    accepts(with(0.0), validate);
    accepts(with(1.0), validate);
}

/// `check::finite` on the field `set` writes: NaN and ±∞ are refused; any finite value
/// (negative, 0) passes.
#[track_caller]
fn finite_rule<C: Copy + Debug>(base: C, validate: Validate<C>, name: &str, set: fn(&mut C, f64)) {
    let with = |v: f64| {
        let mut c = base;
        set(&mut c, v);
        c
    };
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let e = rejects(with(v), validate, name, v);
        assert_eq!(e.requirement, "finite", "{name} = {v}");
    }
    for v in [-5.0, 0.0, 5.0] {
        accepts(with(v), validate);
    }
}

/// `check::at_least_one` on the count `set` writes: 0 is refused, 1 passes.
#[track_caller]
fn count_rule<C: Copy + Debug>(base: C, validate: Validate<C>, name: &str, set: fn(&mut C, u32)) {
    let with = |n: u32| {
        let mut c = base;
        set(&mut c, n);
        c
    };
    let e = rejects(with(0), validate, name, 0.0);
    assert_eq!(e.requirement, ">= 1", "{name}");
    accepts(with(1), validate);
}

/// A positive range (lo, hi) on the field `set` writes, whose valid value is `valid`:
/// each end finite and > 0 (refused with that end's value), lo ≤ hi (refused with lo);
/// a single point (lo, lo) or (hi, hi) passes.
#[track_caller]
fn range_rule<C: Copy + Debug>(
    base: C,
    validate: Validate<C>,
    name: &str,
    valid: (f64, f64),
    set: fn(&mut C, (f64, f64)),
) {
    let (lo, hi) = valid;
    assert!(0.0 < lo && lo < hi, "the test needs lo < hi: {valid:?}");
    let with = |r: (f64, f64)| {
        let mut c = base;
        set(&mut c, r);
        c
    };
    for v in [0.0, -1.0, f64::NAN, f64::NEG_INFINITY] {
        let e = rejects(with((v, hi)), validate, name, v);
        assert_eq!(e.requirement, "finite and > 0", "{name} min = {v}");
    }
    // An infinite min is checked as an end (it is also above hi).
    rejects(with((f64::INFINITY, hi)), validate, name, f64::INFINITY);
    // The max: refused as an end, not as the order (lo > 0 = hi would name lo's value).
    for v in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = rejects(with((lo, v)), validate, name, v);
        assert_eq!(e.requirement, "finite and > 0", "{name} max = {v}");
    }
    // The order, refused with the min.
    let e = rejects(with((hi, lo)), validate, name, hi);
    assert_eq!(e.requirement, RANGE_ORDER, "{name}");
    let just_above = lo + lo * 1e-12;
    let e = rejects(with((just_above, lo)), validate, name, just_above);
    assert_eq!(e.requirement, RANGE_ORDER, "{name}");
    // A single point is a range.
    accepts(with((lo, lo)), validate);
    accepts(with((hi, hi)), validate);
    accepts(with(valid), validate);
}

/// The `ParamError` inside `VerifyError::Config`; panics on a counterexample or success.
#[track_caller]
fn config_error(r: Result<Report, VerifyError>) -> ParamError {
    match r {
        Err(VerifyError::Config(e)) => e,
        Err(other) => panic!("expected a configuration error, got: {other}"),
        Ok(report) => panic!("expected a configuration error, the check ran: {report}"),
    }
}

/// The check refused its configuration, naming `name`.
#[track_caller]
fn refused_config(r: Result<Report, VerifyError>, name: &str, value: f64) {
    let e = config_error(r);
    assert_eq!(e.name, name, "{e}");
    assert!(same(e.value, value), "{e}: value {} not {value}", e.value);
}

fn arm() -> TwoLinkArm<f64> {
    TwoLinkArm::new(TwoLinkParams::paper()).unwrap()
}

// ---------------------------------------------------------------------------------------
// AdaptiveCheckConfig (src/verify/adaptive.rs)

#[test]
fn adaptive_default_is_valid() {
    accepts(
        AdaptiveCheckConfig::default(),
        AdaptiveCheckConfig::validate,
    );
}

#[test]
fn adaptive_every_rule_rejects_and_its_boundary_passes() {
    let d = AdaptiveCheckConfig::default();
    let v: Validate<AdaptiveCheckConfig> = AdaptiveCheckConfig::validate;
    range_rule(d, v, "ideal_gain", d.ideal_gain, |c, r| c.ideal_gain = r);
    range_rule(d, v, "gain", d.gain, |c, r| c.gain = r);
    range_rule(d, v, "sliding", d.sliding, |c, r| c.sliding = r);
    non_negative_rule(d, v, "η", |c, x| c.eta = x);
    non_negative_rule(d, v, "error", |c, x| c.error = x);
    non_negative_rule(d, v, "state.q", |c, x| c.state.0 = x);
    non_negative_rule(d, v, "state.qd", |c, x| c.state.1 = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn adaptive_region_band_must_be_non_negative_and_below_the_sliding_max() {
    let d = AdaptiveCheckConfig::default();
    let v: Validate<AdaptiveCheckConfig> = AdaptiveCheckConfig::validate;
    let max = d.sliding.1;
    let regions: [fn(f64) -> SlidingRegion; 2] = [SlidingRegion::OutsideBand, SlidingRegion::Above];
    for region in regions {
        let with = |b: f64| AdaptiveCheckConfig {
            sliding_region: region(b),
            ..d
        };
        for b in [-1.0, -f64::MIN_POSITIVE, f64::NAN, f64::INFINITY] {
            let e = rejects(with(b), v, "region band", b);
            assert_eq!(e.requirement, "finite and >= 0", "{b}");
        }
        // b = 0 and b just below the max pass; b at or above the max is refused.
        accepts(with(0.0), v);
        accepts(with(max.next_down()), v);
        for b in [max, max.next_up(), 2.0 * max] {
            let e = rejects(with(b), v, "region band", b);
            assert_eq!(e.requirement, "below the |s| range's max", "{b}");
        }
        // The band is compared with the max of the |s| range, not its min.
        let e = rejects(
            AdaptiveCheckConfig {
                sliding: (0.5, 0.5),
                ..with(0.5)
            },
            v,
            "region band",
            0.5,
        );
        assert_eq!(e.requirement, "below the |s| range's max");
        accepts(
            AdaptiveCheckConfig {
                sliding: (1e-3, 1.0),
                ..with(0.5)
            },
            v,
        );
    }
    // Anywhere has no band, whatever the |s| range.
    accepts(
        AdaptiveCheckConfig {
            sliding_region: SlidingRegion::Anywhere,
            sliding: (1e-9, 1e-9),
            ..d
        },
        v,
    );
}

#[test]
fn check_adaptive_lyapunov_refuses_an_invalid_config_before_running() {
    let law = ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::Sign)).unwrap();
    let adaptation = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap();
    let config = AdaptiveCheckConfig {
        cases: 1,
        eta: -1.0,
        ..Default::default()
    };
    refused_config(
        check_adaptive_lyapunov::<_, _, 2>(&law, &adaptation, &config),
        "η",
        -1.0,
    );
    let config = AdaptiveCheckConfig {
        cases: 1,
        sliding_region: SlidingRegion::OutsideBand(2e3),
        ..Default::default()
    };
    refused_config(
        check_adaptive_lyapunov::<_, _, 2>(&law, &adaptation, &config),
        "region band",
        2e3,
    );
}

// ---------------------------------------------------------------------------------------
// ChenCheckConfig (src/verify/chen.rs)

#[test]
fn chen_default_is_valid() {
    accepts(ChenCheckConfig::default(), ChenCheckConfig::validate);
}

#[test]
fn chen_every_rule_rejects_and_its_boundary_passes() {
    let d = ChenCheckConfig::default();
    let v: Validate<ChenCheckConfig> = ChenCheckConfig::validate;
    non_negative_rule(d, v, "disturbance", |c, x| c.disturbance = x);
    non_negative_rule(d, v, "amplitude", |c, x| c.amplitude = x);
    positive_rule(d, v, "omega", |c, x| c.omega = x);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    positive_rule(d, v, "step", |c, x| c.step = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_chen_convergence_refuses_an_invalid_config_before_running() {
    let ndo = NonlinearDisturbanceObserver::<f64, 2>::uniform(20.0).unwrap();
    // A negative step, not 0: were the refusal missed, h = 0 would never end the run.
    let config = ChenCheckConfig {
        cases: 1,
        step: -1e-3,
        ..Default::default()
    };
    refused_config(check_chen_convergence(&ndo, &arm(), &config), "step", -1e-3);
}

// ---------------------------------------------------------------------------------------
// ClosedLoopClaim and ClosedLoopCheckConfig (src/verify/closed_loop.rs)

/// The claim of tests/verify_closed_loop.rs (10 observer time constants at K = 40).
fn claim() -> ClosedLoopClaim {
    ClosedLoopClaim {
        from: 0.25,
        margin: 0.5,
        min_band: 1e-3,
    }
}

#[test]
fn closed_loop_claim_documented_example_is_valid() {
    accepts(claim(), ClosedLoopClaim::validate);
}

#[test]
fn closed_loop_claim_every_rule_rejects_and_its_boundary_passes() {
    let v: Validate<ClosedLoopClaim> = ClosedLoopClaim::validate;
    non_negative_rule(claim(), v, "from", |c, x| c.from = x);
    positive_rule(claim(), v, "margin", |c, x| c.margin = x);
    positive_rule(claim(), v, "min_band", |c, x| c.min_band = x);
}

#[test]
fn closed_loop_default_is_valid() {
    accepts(
        ClosedLoopCheckConfig::default(),
        ClosedLoopCheckConfig::validate,
    );
}

#[test]
fn closed_loop_every_rule_rejects_and_its_boundary_passes() {
    let d = ClosedLoopCheckConfig::default();
    let v: Validate<ClosedLoopCheckConfig> = ClosedLoopCheckConfig::validate;
    finite_rule(d, v, "q_center", |c, x| c.q_center = x);
    non_negative_rule(d, v, "q_spread", |c, x| c.q_spread = x);
    non_negative_rule(d, v, "qd_max", |c, x| c.qd_max = x);
    non_negative_rule(d, v, "disturbance", |c, x| c.disturbance = x);
    range_rule(d, v, "omega", d.omega, |c, r| c.omega = r);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn closed_loop_uncertainty_must_lie_in_zero_to_one_half_open() {
    let d = ClosedLoopCheckConfig::default();
    let v: Validate<ClosedLoopCheckConfig> = ClosedLoopCheckConfig::validate;
    let with = |u: f64| ClosedLoopCheckConfig {
        uncertainty: u,
        ..d
    };
    for u in [
        1.0,
        1.0f64.next_up(),
        2.0,
        -f64::MIN_POSITIVE,
        -0.5,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ] {
        let e = rejects(with(u), v, "uncertainty", u);
        assert_eq!(e.requirement, "in [0, 1)", "{u}");
    }
    for u in [0.0, 0.3, 1.0f64.next_down()] {
        accepts(with(u), v);
    }
}

#[test]
fn check_closed_loop_refuses_an_invalid_config_or_claim_before_running() {
    let sc = PaperScenario::<f64>::paper();
    let law = sc.controller(PaperMethod::Proposed).unwrap().law;
    let slopes = SVector::<f64, 2>::repeat(sc.c);
    let sim = SimConfig::rk4(0.01, 1e-3).unwrap();
    // Never called: the configuration is refused first.
    let build = |case: &ClosedLoopCase<2>| {
        Ok(ClosedLoop::new(
            PerturbedPlant::new(TwoLinkArm::new(sc.arm)?, case.uncertainty, case.disturbance),
            sc.controller(PaperMethod::Proposed)?,
            sc.reference(),
        ))
    };
    let config = ClosedLoopCheckConfig {
        cases: 1,
        ..Default::default()
    };
    let bad_config = ClosedLoopCheckConfig {
        uncertainty: 1.0,
        ..config
    };
    refused_config(
        check_closed_loop(build, &law, &slopes, &sim, &claim(), &bad_config),
        "uncertainty",
        1.0,
    );
    let bad_claim = ClosedLoopClaim {
        margin: 0.0,
        ..claim()
    };
    refused_config(
        check_closed_loop(build, &law, &slopes, &sim, &bad_claim, &config),
        "margin",
        0.0,
    );
}

// ---------------------------------------------------------------------------------------
// GainIntervalCheckConfig (src/verify/gain_bound.rs)

#[test]
fn gain_interval_default_is_valid() {
    accepts(
        GainIntervalCheckConfig::default(),
        GainIntervalCheckConfig::validate,
    );
}

#[test]
fn gain_interval_every_rule_rejects_and_its_boundary_passes() {
    let d = GainIntervalCheckConfig::default();
    let v: Validate<GainIntervalCheckConfig> = GainIntervalCheckConfig::validate;
    positive_rule(d, v, "drive_bound", |c, x| c.drive_bound = x);
    positive_rule(d, v, "initial", |c, x| c.initial = x);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
    count_rule(d, v, "steps", |c, n| c.steps = n);
}

#[test]
fn check_gain_interval_refuses_an_invalid_config_before_running() {
    let sigma = SigmaModification::new(SigmaModificationParams {
        xi: 2.5,
        sigma: 0.5,
        k0: 3.0,
        initial: 1.0,
    })
    .unwrap();
    let config = GainIntervalCheckConfig {
        cases: 1,
        steps: 0,
        ..Default::default()
    };
    refused_config(check_gain_interval::<_, 2>(&sigma, &config), "steps", 0.0);
    let config = GainIntervalCheckConfig {
        cases: 1,
        drive_bound: -5.0,
        ..Default::default()
    };
    refused_config(
        check_gain_interval::<_, 2>(&sigma, &config),
        "drive_bound",
        -5.0,
    );
}

// ---------------------------------------------------------------------------------------
// PlestanCheckConfig (src/verify/gain_bound.rs)

fn plestan() -> PlestanAdaptiveGain<f64> {
    PlestanAdaptiveGain::new(PlestanGainParams {
        k_bar: 10.0,
        epsilon: 0.05,
        mu: 0.2,
        initial: 1.0,
    })
    .unwrap()
}

#[test]
fn plestan_every_rule_rejects_and_its_boundary_passes() {
    let d = PlestanCheckConfig::default();
    accepts(d, PlestanCheckConfig::validate);
    let v: Validate<PlestanCheckConfig> = PlestanCheckConfig::validate;
    range_rule(d, v, "disturbance", d.disturbance, |c, r| c.disturbance = r);
    range_rule(d, v, "sliding", d.sliding, |c, r| c.sliding = r);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    positive_rule(d, v, "step", |c, x| c.step = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_plestan_gain_refuses_an_invalid_config_before_running() {
    // A reversed range (it used to panic in the sampling strategy); each rule is
    // plestan_every_rule_rejects_and_its_boundary_passes'.
    let p = plestan();
    let config = PlestanCheckConfig {
        cases: 1,
        sliding: (5.0, 1e-3),
        ..Default::default()
    };
    refused_config(check_plestan_gain(&p, &p, &config), "sliding", 5.0);
}

// ---------------------------------------------------------------------------------------
// ModelCheckConfig (src/verify/model.rs)

#[test]
fn model_default_is_valid() {
    accepts(ModelCheckConfig::default(), ModelCheckConfig::validate);
}

#[test]
fn model_every_rule_rejects_and_its_boundary_passes() {
    let d = ModelCheckConfig::default();
    let v: Validate<ModelCheckConfig> = ModelCheckConfig::validate;
    non_negative_rule(d, v, "q_max", |c, x| c.q_max = x);
    non_negative_rule(d, v, "qd_max", |c, x| c.qd_max = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_mass_matrix_refuses_an_invalid_config_before_running() {
    let config = ModelCheckConfig {
        cases: 1,
        q_max: -1.0,
        ..Default::default()
    };
    refused_config(check_mass_matrix(&arm(), &config), "q_max", -1.0);
}

#[test]
fn check_skew_symmetry_refuses_an_invalid_config_before_running() {
    let config = ModelCheckConfig {
        cases: 1,
        qd_max: f64::NAN,
        ..Default::default()
    };
    refused_config(check_skew_symmetry(&arm(), &config), "qd_max", f64::NAN);
}

// ---------------------------------------------------------------------------------------
// ObserverCheckConfig (src/verify/observer.rs)

#[test]
fn observer_default_is_valid() {
    accepts(
        ObserverCheckConfig::default(),
        ObserverCheckConfig::validate,
    );
}

#[test]
fn observer_every_rule_rejects_and_its_boundary_passes() {
    let d = ObserverCheckConfig::default();
    let v: Validate<ObserverCheckConfig> = ObserverCheckConfig::validate;
    non_negative_rule(d, v, "offset", |c, x| c.offset = x);
    non_negative_rule(d, v, "amplitude", |c, x| c.amplitude = x);
    range_rule(d, v, "omega", d.omega, |c, r| c.omega = r);
    non_negative_rule(d, v, "velocity", |c, x| c.velocity = x);
    non_negative_rule(d, v, "nominal_acceleration", |c, x| {
        c.nominal_acceleration = x
    });
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_observer_refuses_an_invalid_config_before_running() {
    let observer = DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap();
    let config = ObserverCheckConfig {
        cases: 1,
        omega: (10.0, 0.1),
        ..Default::default()
    };
    let e = config_error(check_observer(&observer, &config));
    assert_eq!((e.name, e.value), ("omega", 10.0));
    assert_eq!(e.requirement, RANGE_ORDER);
}

// ---------------------------------------------------------------------------------------
// ConvergenceCheckConfig (src/verify/observer_convergence.rs)

#[test]
fn convergence_default_is_valid() {
    accepts(
        ConvergenceCheckConfig::default(),
        ConvergenceCheckConfig::validate,
    );
}

#[test]
fn convergence_every_rule_rejects_and_its_boundary_passes() {
    let d = ConvergenceCheckConfig::default();
    let v: Validate<ConvergenceCheckConfig> = ConvergenceCheckConfig::validate;
    non_negative_rule(d, v, "offset", |c, x| c.offset = x);
    non_negative_rule(d, v, "amplitude", |c, x| c.amplitude = x);
    range_rule(d, v, "omega", d.omega, |c, r| c.omega = r);
    non_negative_rule(d, v, "velocity", |c, x| c.velocity = x);
    non_negative_rule(d, v, "nominal_acceleration", |c, x| {
        c.nominal_acceleration = x
    });
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    positive_rule(d, v, "step", |c, x| c.step = x);
    positive_rule(d, v, "band_factor", |c, x| c.band_factor = x);
    positive_rule(d, v, "tolerance", |c, x| c.tolerance = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_observer_convergence_refuses_an_invalid_config_before_running() {
    let eso = ExtendedStateObserver::<f64, 2>::uniform(50.0).unwrap();
    let config = ConvergenceCheckConfig {
        cases: 1,
        tolerance: 0.0,
        ..Default::default()
    };
    refused_config(check_observer_convergence(&eso, &config), "tolerance", 0.0);
}

// ---------------------------------------------------------------------------------------
// ReachingCheckConfig (src/verify/reaching.rs)

#[test]
fn reaching_default_is_valid() {
    accepts(
        ReachingCheckConfig::default(),
        ReachingCheckConfig::validate,
    );
}

#[test]
fn reaching_every_rule_rejects_and_its_boundary_passes() {
    let d = ReachingCheckConfig::default();
    let v: Validate<ReachingCheckConfig> = ReachingCheckConfig::validate;
    range_rule(d, v, "gain", d.gain, |c, r| c.gain = r);
    range_rule(d, v, "disturbance_ratio", d.disturbance_ratio, |c, r| {
        c.disturbance_ratio = r
    });
    range_rule(d, v, "sliding", d.sliding, |c, r| c.sliding = r);
    non_negative_rule(d, v, "error", |c, x| c.error = x);
    non_negative_rule(d, v, "state.q", |c, x| c.state.0 = x);
    non_negative_rule(d, v, "state.qd", |c, x| c.state.1 = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
    count_rule(d, v, "steps", |c, n| c.steps = n);
}

#[test]
fn check_reaching_law_refuses_an_invalid_config_before_running() {
    let law = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let config = ReachingCheckConfig {
        cases: 1,
        gain: (0.0, 50.0),
        ..Default::default()
    };
    refused_config(
        check_reaching_law::<_, _, 2>(&law, &law, &config),
        "gain",
        0.0,
    );
}

// ---------------------------------------------------------------------------------------
// SaturatedGainCheckConfig (src/verify/saturated_gain.rs)

#[test]
fn saturated_gain_default_is_valid() {
    accepts(
        SaturatedGainCheckConfig::default(),
        SaturatedGainCheckConfig::validate,
    );
}

#[test]
fn saturated_gain_every_rule_rejects_and_its_boundary_passes() {
    let d = SaturatedGainCheckConfig::default();
    let v: Validate<SaturatedGainCheckConfig> = SaturatedGainCheckConfig::validate;
    range_rule(d, v, "saturation", d.saturation, |c, r| c.saturation = r);
    range_rule(d, v, "disturbance", d.disturbance, |c, r| c.disturbance = r);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    positive_rule(d, v, "period", |c, x| c.period = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_saturated_gain_refuses_an_invalid_config_or_interval_before_running() {
    let law = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap();
    // Valid, and short: were a refusal missed, one 10-step run would follow.
    let config = SaturatedGainCheckConfig {
        cases: 1,
        horizon: 0.01,
        ..Default::default()
    };
    let bad = SaturatedGainCheckConfig {
        period: 0.0,
        ..config
    };
    refused_config(check_saturated_gain(&law, (0.0, 10.0), &bad), "period", 0.0);
    refused_config(
        check_saturated_gain(&law, (-1.0, 10.0), &config),
        "K_min",
        -1.0,
    );
    refused_config(
        check_saturated_gain(&law, (0.0, f64::NAN), &config),
        "K_max",
        f64::NAN,
    );
    refused_config(
        check_saturated_gain(&law, (0.0, -10.0), &config),
        "K_max",
        -10.0,
    );
    // A reversed interval is a configuration error, not a counterexample.
    refused_config(
        check_saturated_gain(&law, (10.0, 5.0), &config),
        "K_min",
        10.0,
    );
    // A one-point interval is valid (it reaches the run, which leaves it).
    assert!(!matches!(
        check_saturated_gain(&law, (5.0, 5.0), &config),
        Err(VerifyError::Config(_))
    ));
}

// ---------------------------------------------------------------------------------------
// SuperTwistingCheckConfig (src/verify/super_twisting.rs)

#[test]
fn super_twisting_default_is_valid() {
    accepts(
        SuperTwistingCheckConfig::default(),
        SuperTwistingCheckConfig::validate,
    );
}

#[test]
fn super_twisting_every_rule_rejects_and_its_boundary_passes() {
    let d = SuperTwistingCheckConfig::default();
    let v: Validate<SuperTwistingCheckConfig> = SuperTwistingCheckConfig::validate;
    range_rule(d, v, "lipschitz", d.lipschitz, |c, r| c.lipschitz = r);
    range_rule(d, v, "sliding", d.sliding, |c, r| c.sliding = r);
    range_rule(d, v, "radius", d.radius, |c, r| c.radius = r);
    non_negative_rule(d, v, "integral", |c, x| c.integral = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
    count_rule(d, v, "steps", |c, n| c.steps = n);
}

#[test]
fn super_twisting_radius_max_must_be_below_one() {
    let d = SuperTwistingCheckConfig::default();
    let v: Validate<SuperTwistingCheckConfig> = SuperTwistingCheckConfig::validate;
    let with = |hi: f64| SuperTwistingCheckConfig {
        radius: (d.radius.0, hi),
        ..d
    };
    for hi in [1.0, 1.0f64.next_up(), 2.0] {
        let e = rejects(with(hi), v, "radius", hi);
        assert_eq!(e.requirement, "in the open interval (0, 1)", "{hi}");
    }
    accepts(with(1.0f64.next_down()), v);
    // Also as a single point just below 1.
    accepts(
        SuperTwistingCheckConfig {
            radius: (0.999, 0.999),
            ..d
        },
        v,
    );
}

fn st() -> SuperTwistingReachingLaw<f64> {
    SuperTwistingReachingLaw::new(SuperTwistingParams { k1: 1.5, k2: 2.0 }).unwrap()
}

#[test]
fn check_super_twisting_refuses_an_invalid_config_before_running() {
    let law = st();
    let config = SuperTwistingCheckConfig {
        cases: 1,
        radius: (0.01, 1.0),
        ..Default::default()
    };
    refused_config(check_super_twisting(&law, &law, &config), "radius", 1.0);
    let config = SuperTwistingCheckConfig {
        cases: 1,
        integral: -5.0,
        ..Default::default()
    };
    refused_config(check_super_twisting(&law, &law, &config), "integral", -5.0);
}

// ---------------------------------------------------------------------------------------
// AdaptiveSuperTwistingCheckConfig (src/verify/super_twisting.rs)

fn ast() -> AdaptiveSuperTwistingReachingLaw<f64> {
    AdaptiveSuperTwistingReachingLaw::new(AdaptiveSuperTwistingParams {
        omega1: 20.0,
        gamma1: 2.0,
        mu: 0.05,
        alpha_min: 0.05,
        epsilon: 1.0,
        eta: 0.5,
        alpha0: 0.1,
    })
    .unwrap()
}

#[test]
fn adaptive_super_twisting_every_rule_rejects_and_its_boundary_passes() {
    let d = AdaptiveSuperTwistingCheckConfig::default();
    accepts(d, AdaptiveSuperTwistingCheckConfig::validate);
    let v: Validate<AdaptiveSuperTwistingCheckConfig> = AdaptiveSuperTwistingCheckConfig::validate;
    range_rule(d, v, "lipschitz", d.lipschitz, |c, r| c.lipschitz = r);
    range_rule(d, v, "sliding", d.sliding, |c, r| c.sliding = r);
    non_negative_rule(d, v, "disturbance", |c, x| c.disturbance = x);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    positive_rule(d, v, "step", |c, x| c.step = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
}

#[test]
fn check_adaptive_super_twisting_refuses_an_invalid_config_before_running() {
    // A reversed range (it used to panic in the sampling strategy); each rule is
    // adaptive_super_twisting_every_rule_rejects_and_its_boundary_passes'.
    let law = ast();
    let config = AdaptiveSuperTwistingCheckConfig {
        cases: 1,
        lipschitz: (2.0, 0.1),
        ..Default::default()
    };
    refused_config(
        check_adaptive_super_twisting(&law, law.params(), &config),
        "lipschitz",
        2.0,
    );
    refused_config(
        check_adaptive_super_twisting_law(&law, &config),
        "lipschitz",
        2.0,
    );
}

// ---------------------------------------------------------------------------------------
// SurfaceCheckConfig (src/verify/surface.rs)

#[test]
fn surface_default_is_valid() {
    accepts(SurfaceCheckConfig::default(), SurfaceCheckConfig::validate);
}

#[test]
fn surface_every_rule_rejects_and_its_boundary_passes() {
    let d = SurfaceCheckConfig::default();
    let v: Validate<SurfaceCheckConfig> = SurfaceCheckConfig::validate;
    range_rule(d, v, "e1", d.e1, |c, r| c.e1 = r);
    range_rule(d, v, "e2", d.e2, |c, r| c.e2 = r);
    non_negative_rule(d, v, "zeta", |c, x| c.zeta = x);
    non_negative_rule(d, v, "acceleration", |c, x| c.acceleration = x);
    positive_rule(d, v, "horizon", |c, x| c.horizon = x);
    count_rule(d, v, "cases", |c, n| c.cases = n);
    count_rule(d, v, "steps", |c, n| c.steps = n);
}

#[test]
fn check_surface_refuses_an_invalid_config_before_running() {
    let surface = LinearSurface::<f64, 2>::uniform(3.0).unwrap();
    let config = SurfaceCheckConfig {
        cases: 1,
        steps: 0,
        ..Default::default()
    };
    refused_config(check_surface(&surface, &config), "steps", 0.0);
    let config = SurfaceCheckConfig {
        cases: 1,
        e2: (5.0, 1e-3),
        ..Default::default()
    };
    let e = config_error(check_surface(&surface, &config));
    assert_eq!((e.name, e.value, e.requirement), ("e2", 5.0, RANGE_ORDER));
}
