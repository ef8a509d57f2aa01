//! Bad input on every path is a typed error: deserialised configurations are validated as
//! constructed ones, runs too large or too short are refused before they start, and a
//! non-finite value stops a run naming where it appeared.

use nalgebra::Vector2;
use slidemode::metrics::MetricsConfig;
use slidemode::plants::{ModelUncertainty, SinusoidalDisturbance};
use slidemode::reference::{ExponentialTrajectory, Reference, SinusoidalTrajectory};
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::{ClosedLoop, FailureKind, Integrator, SimConfig};
use slidemode::state::{DesiredState, JointState};

fn sim(json: &str) -> Result<SimConfig<f64>, serde_json::Error> {
    serde_json::from_str(json)
}

#[test]
fn a_deserialised_simulation_config_is_validated_like_a_constructed_one() {
    let good =
        r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.001}}}"#;
    let cfg = sim(good).unwrap();
    assert_eq!(
        cfg,
        SimConfig::new(2.0, 0.01, Integrator::Rk4 { step: 1e-3 }).unwrap()
    );
    assert_eq!(cfg.divergence_bound(), 1e6);
    // Round trip.
    assert_eq!(sim(&serde_json::to_string(&cfg).unwrap()).unwrap(), cfg);
    let bad = [
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.0}}}"#,
            "step",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": -1e-3}}}"#,
            "step",
        ),
        (
            r#"{"t_final": -2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.001}}}"#,
            "t_final",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.0, "integrator": {"Rk4": {"step": 0.001}}}"#,
            "output_interval",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"SampledData": {"period": 0.0, "substeps": 1}}}"#,
            "period",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"SampledData": {"period": 0.01, "substeps": 0}}}"#,
            "substeps",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"DormandPrince": {"rtol": 0.0, "atol": 0.0, "initial_step": 1e-3, "min_step": 1e-12, "max_step": 0.1}}}"#,
            "rtol",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"DormandPrince": {"rtol": 1e-6, "atol": 1e-9, "initial_step": 1e-3, "min_step": 0.0, "max_step": 0.1}}}"#,
            "min_step",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"DormandPrince": {"rtol": 1e-6, "atol": 1e-9, "initial_step": 0.0, "min_step": 1e-12, "max_step": 0.1}}}"#,
            "initial_step",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.001}}, "divergence_bound": 0.0}"#,
            "divergence_bound",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.001}}, "stepp": 1}"#,
            "stepp",
        ),
        (
            r#"{"t_final": 2.0, "output_interval": 0.01, "integrator": {"Rk4": {"step": 0.001}}, "step_limit": 0}"#,
            "step_limit",
        ),
    ];
    for (json, name) in bad {
        let e = sim(json).unwrap_err().to_string();
        assert!(e.contains(name), "{json}: {e}");
    }
}

#[test]
fn a_deserialised_simulation_config_keeps_its_memory_and_step_limits() {
    let dopri = r#""integrator": {"DormandPrince": {"rtol": 1e-6, "atol": 1e-9, "initial_step": 1e-3, "min_step": 1e-12, "max_step": 0.1}}"#;
    let cfg = sim(&format!(
        r#"{{"t_final": 2.0, "output_interval": 0.01, {dopri}, "memory_limit": 4096, "step_limit": 500}}"#
    ))
    .unwrap();
    assert_eq!(cfg.memory_limit(), 4096);
    assert_eq!(cfg.step_limit(), Some(500));
    assert_eq!(sim(&serde_json::to_string(&cfg).unwrap()).unwrap(), cfg);
    // Absent, they take the constructor's defaults: 4 GiB, and 100 × t_final / max_step
    // (2000 steps here) raised to the floor of 10⁷.
    let cfg = sim(&format!(
        r#"{{"t_final": 2.0, "output_interval": 0.01, {dopri}}}"#
    ))
    .unwrap();
    assert_eq!(cfg.memory_limit(), 4 << 30);
    assert_eq!(cfg.step_limit(), Some(10_000_000));
    assert!(!serde_json::to_string(&cfg).unwrap().contains("step_limit"));
}

#[test]
fn runs_too_long_too_large_or_of_no_step_are_refused_at_construction() {
    // 2·10⁸ recorded samples (30 GB): refused, not allocated.
    let e = SimConfig::rk4(20.0, 1e-7).unwrap_err();
    assert_eq!(e.name, "t_final / output_interval");
    // 10²¹ steps: refused (it would also overflow the step counter).
    let e = SimConfig::new(1e12, 1e3, Integrator::Rk4 { step: 1e-9 }).unwrap_err();
    assert_eq!(e.name, "t_final / step");
    // A step 10¹¹ times the horizon rounds to zero steps: refused.
    let e = SimConfig::rk4(20.0, 1e11 * 20.0).unwrap_err();
    assert_eq!(e.name, "t_final / step");
    let e = SimConfig::new(
        1.0,
        0.1,
        Integrator::SampledData {
            period: 0.1,
            substeps: usize::MAX,
        },
    )
    .unwrap_err();
    assert_eq!(e.name, "substeps");
    // Adaptive runs are bounded by their output count.
    let tol = slidemode::sim::Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.1,
    };
    assert!(SimConfig::new(1e9, 1.0, Integrator::DormandPrince(tol)).is_err());
    // An infinite horizon (unbounded memory once) and a NaN step (one sample, Ok) are
    // refused by name.
    assert_eq!(
        SimConfig::rk4(f64::INFINITY, 1e-3).unwrap_err().name,
        "t_final"
    );
    assert_eq!(SimConfig::rk4(20.0, f64::NAN).unwrap_err().name, "step");
    // One step longer than the horizon is one step, capped at t_final.
    assert!(SimConfig::rk4(1.0, 1.5).is_ok());
}

#[test]
fn a_recording_above_the_memory_limit_is_refused_before_the_first_step() {
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let cfg = SimConfig::rk4(1.0, 1e-3)
        .unwrap()
        .with_memory_limit(100_000);
    let err = cl.simulate(sc.initial_state(), &cfg).unwrap_err();
    let needed = match err.kind() {
        FailureKind::RecordingTooLarge { bytes, limit } => {
            assert_eq!(limit, 100_000);
            assert!(bytes > limit);
            bytes
        }
        k => panic!("expected RecordingTooLarge, got {k:?}"),
    };
    assert_eq!(err.time(), 0.0);
    assert!(err.trajectory().is_empty());
    // The limit is inclusive: exactly the bytes the recording needs is enough, one less not.
    assert!(
        cl.simulate(sc.initial_state(), &cfg.with_memory_limit(needed))
            .is_ok()
    );
    assert!(matches!(
        cl.simulate(sc.initial_state(), &cfg.with_memory_limit(needed - 1))
            .unwrap_err()
            .kind(),
        FailureKind::RecordingTooLarge { .. }
    ));
}

#[test]
fn the_memory_estimate_is_the_recordings_size() {
    // A 1 ms step (RK4) or period (sampled data) recording every 10 ms: 101 samples over
    // 1 s, 201 over 2 s. The refused byte counts grow by 100 samples' worth, and 1 s needs
    // room for its 101 samples and one more (a last, shorter interval).
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    for integrator in [
        Integrator::Rk4 { step: 1e-3 },
        Integrator::SampledData {
            period: 1e-3,
            substeps: 1,
        },
    ] {
        let cfg = |t_final: f64| SimConfig::new(t_final, 0.01, integrator).unwrap();
        let bytes = |t_final: f64| match cl
            .simulate(sc.initial_state(), &cfg(t_final).with_memory_limit(1))
            .unwrap_err()
            .kind()
        {
            FailureKind::RecordingTooLarge { bytes, .. } => bytes,
            k => panic!("expected RecordingTooLarge, got {k:?}"),
        };
        let (one, two) = (bytes(1.0), bytes(2.0));
        assert_eq!((two - one) % 100, 0, "{integrator:?}");
        let per_sample = (two - one) / 100;
        let traj = cl.simulate(sc.initial_state(), &cfg(1.0)).unwrap();
        let recorded = traj.len();
        assert_eq!(recorded, 101, "{integrator:?}");
        assert_eq!(one, per_sample * (recorded + 1), "{integrator:?}");
        // A sample is its fixed fields plus one N-vector per recorded signal (F included).
        let signals = traj.signal_names().count();
        assert_eq!(
            per_sample,
            std::mem::size_of::<slidemode::sim::Sample<f64, 2>>()
                + signals * std::mem::size_of::<Vector2<f64>>()
        );
    }
}

#[test]
fn deserialised_plant_reference_and_metrics_parameters_are_validated() {
    // Valid files read back as the constructors build them.
    let d: SinusoidalDisturbance<f64, 2> =
        serde_json::from_str(r#"{"amplitude": [18, 10], "omega": [3, 3], "phase": [0, 0]}"#)
            .unwrap();
    assert_eq!(d.bound(), 18.0);
    let m: MetricsConfig<f64> =
        serde_json::from_str(r#"{"horizon": 20, "settling_band": 0.05}"#).unwrap();
    assert_eq!(m, MetricsConfig::new(20.0, 0.05).unwrap());
    // Out-of-range values are the constructors' errors, unknown or missing keys serde's.
    // (JSON cannot write NaN or infinity; the constructors refuse them from other formats.)
    let e: ExponentialTrajectory<f64, 2, 2> = serde_json::from_str(
        &serde_json::to_string(&ExponentialTrajectory::<f64, 2, 2>::paper()).unwrap(),
    )
    .unwrap();
    assert_eq!(e, ExponentialTrajectory::paper());
    let cases: [(Result<(), String>, &str); 6] = [
        (serde_json::from_str::<MetricsConfig<f64>>(r#"{"horizon": 0, "settling_band": 0.05}"#).map(|_| ()).map_err(|e| e.to_string()), "t_f"),
        (serde_json::from_str::<MetricsConfig<f64>>(r#"{"horizon": 20, "settling_band": -1}"#).map(|_| ()).map_err(|e| e.to_string()), "settling band"),
        (serde_json::from_str::<ModelUncertainty<f64>>(r#"{"mass": -1.5, "coriolis": 0, "gravity": 0}"#).map(|_| ()).map_err(|e| e.to_string()), "α_M"),
        (serde_json::from_str::<ExponentialTrajectory<f64, 2, 2>>(r#"{"offset": [1, 1], "coefficients": [1, 1, 1, 1], "rate": [1, 2]}"#).map(|_| ()).map_err(|e| e.to_string()), "rate"),
        (serde_json::from_str::<SinusoidalTrajectory<f64, 2>>(r#"{"center": [0, 0], "amplitude": [1, 1], "omega": [1, 1], "phase": [0, 0], "extra": 1}"#).map(|_| ()).map_err(|e| e.to_string()), "extra"),
        (serde_json::from_str::<SinusoidalDisturbance<f64, 2>>(r#"{"amplitude": [1, 1], "omega": [1, 1]}"#).map(|_| ()).map_err(|e| e.to_string()), "phase"),
    ];
    for (r, what) in cases {
        let e = r.unwrap_err();
        assert!(e.contains(what), "{what}: {e}");
    }
}

/// A reference that turns NaN after t = 0.25 s.
struct Broken(ExponentialTrajectory<f64, 2, 2>);

impl Reference<f64, 2> for Broken {
    fn desired(&self, t: f64) -> DesiredState<f64, 2> {
        let mut xd = self.0.desired(t);
        if t > 0.25 {
            xd.qdd[1] = f64::NAN;
        }
        xd
    }
}

#[test]
fn a_non_finite_value_stops_the_run_naming_its_source_and_time() {
    let sc = PaperScenario::<f64>::paper();
    let cfg = SimConfig::rk4(1.0, 1e-3).unwrap();
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let nan = JointState::new(Vector2::new(f64::NAN, 3.0), Vector2::zeros());
    let err = cl.simulate(nan, &cfg).unwrap_err();
    assert_eq!(
        err.kind(),
        FailureKind::NonFinite {
            source: "initial state"
        }
    );
    assert_eq!(err.time(), 0.0);
    let broken = ClosedLoop::new(cl.plant, cl.controller, Broken(sc.reference()));
    let err = broken.simulate(sc.initial_state(), &cfg).unwrap_err();
    assert_eq!(
        err.kind(),
        FailureKind::NonFinite {
            source: "reference"
        }
    );
    // The step from 0.25 s, whose later stages see the NaN.
    assert!((err.time() - 0.25).abs() < 1e-9, "t = {}", err.time());
    assert_eq!(err.trajectory().len(), 251);
    assert!(
        err.to_string()
            .contains("non-finite value appeared in the reference")
    );
}

fn parse_err<V: serde::de::DeserializeOwned>(json: &str) -> String {
    match serde_json::from_str::<V>(json) {
        Ok(_) => panic!("{json} was accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn deserialised_switching_laws_and_observers_are_validated() {
    use slidemode::laws::{ConstantRateReachingLaw, ExponentialReachingLaw, Switching};
    use slidemode::observers::DisturbanceObserver;
    // Valid files give what the constructors give.
    let sw: Switching<f64> = serde_json::from_str(r#"{"Tanh": {"lambda": 70}}"#).unwrap();
    assert_eq!(sw, Switching::tanh(70.0).unwrap());
    let law: ExponentialReachingLaw<f64> =
        serde_json::from_str(r#"{"k": 5, "switching": "Sign"}"#).unwrap();
    assert_eq!(
        law,
        ExponentialReachingLaw::new(5.0, Switching::Sign).unwrap()
    );
    let obs: DisturbanceObserver<f64, 2> = serde_json::from_str(r#"{"gain": [40, 40]}"#).unwrap();
    assert_eq!(obs, DisturbanceObserver::uniform(40.0).unwrap());
    let f0 = Vector2::new(1.0, -2.0);
    let text = serde_json::to_string(&obs.with_initial_estimate(f0).unwrap()).unwrap();
    let back: DisturbanceObserver<f64, 2> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, obs.with_initial_estimate(f0).unwrap());
    // Values the constructors refuse are refused, naming the parameter.
    let cases = [
        (
            parse_err::<Switching<f64>>(r#"{"Tanh": {"lambda": -70}}"#),
            "Λ",
        ),
        (
            parse_err::<Switching<f64>>(r#"{"Saturation": {"phi": 0}}"#),
            "Φ",
        ),
        (
            parse_err::<Switching<f64>>(r#"{"Tanh": {"lambda": 1, "mu": 2}}"#),
            "mu",
        ),
        (
            parse_err::<ExponentialReachingLaw<f64>>(r#"{"k": 0, "switching": "Sign"}"#),
            "k",
        ),
        (
            parse_err::<ExponentialReachingLaw<f64>>(
                r#"{"k": 1, "switching": {"Saturation": {"phi": -1}}}"#,
            ),
            "Φ",
        ),
        (
            parse_err::<ConstantRateReachingLaw<f64>>(r#"{"switching": {"Tanh": {"lambda": 0}}}"#),
            "Λ",
        ),
        (
            parse_err::<DisturbanceObserver<f64, 2>>(r#"{"gain": [40, -1]}"#),
            "observer gain",
        ),
        (
            parse_err::<DisturbanceObserver<f64, 2>>(r#"{"gain": [40, 40], "initial": [0, 0]}"#),
            "initial",
        ),
        (
            parse_err::<slidemode::observers::AnyObserver<f64, 2>>(
                r#"{"Disturbance": {"gain": [0, 40]}}"#,
            ),
            "observer gain",
        ),
    ];
    for (e, what) in cases {
        assert!(e.contains(what), "{what}: {e}");
    }
}

#[test]
fn tolerances_that_would_never_finish_are_refused_by_every_consumer() {
    use slidemode::sim::Tolerances;
    use slidemode::sim::ode::DormandPrince;
    let good = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        initial_step: 1e-3,
        min_step: 1e-12,
        max_step: 0.1,
    };
    let bad = [
        (
            Tolerances {
                rtol: 0.0,
                atol: 0.0,
                ..good
            },
            "rtol",
        ),
        (
            Tolerances {
                min_step: 0.0,
                ..good
            },
            "min_step",
        ),
        (
            Tolerances {
                initial_step: 0.0,
                ..good
            },
            "initial_step",
        ),
        (
            Tolerances {
                max_step: f64::NAN,
                ..good
            },
            "max_step",
        ),
        (
            Tolerances {
                min_step: 0.2,
                ..good
            },
            "min_step",
        ),
    ];
    // min_step = max_step is allowed (one step size); only min_step > max_step is refused.
    let pinned = Tolerances {
        min_step: 0.1,
        ..good
    };
    assert!(pinned.validate().is_ok());
    assert!(SimConfig::new(1.0, 0.1, Integrator::DormandPrince(pinned)).is_ok());
    for (tol, name) in bad {
        assert_eq!(tol.validate().unwrap_err().name, name);
        assert_eq!(
            DormandPrince::<f64, nalgebra::Vector1<f64>>::new(tol)
                .unwrap_err()
                .name,
            name
        );
        let e = SimConfig::new(1.0, 0.1, Integrator::DormandPrince(tol)).unwrap_err();
        assert_eq!(e.name, name);
    }
    // A step below the resolution of t fails instead of spinning: at t = 1e9 a step of
    // 1e-8 does not change t in f64 (its spacing there is 1.2e-7).
    let mut dp = DormandPrince::<f64, nalgebra::Vector1<f64>>::new(Tolerances {
        initial_step: 1e-8,
        max_step: 1e-8,
        ..good
    })
    .unwrap();
    let mut f = |_t: f64, y: &nalgebra::Vector1<f64>| Ok::<_, ()>(-y);
    let r = dp.advance(&mut f, 1e9, nalgebra::Vector1::new(1.0), 1e9 + 1.0);
    assert!(
        matches!(
            r,
            Err(slidemode::sim::ode::AdaptiveFailure::StepSizeUnderflow { .. })
        ),
        "{r:?}"
    );
}

/// The controller step as an embedded caller uses it: a NaN or infinite measurement or
/// reference is a typed error naming it, never a NaN torque.
#[test]
fn the_controller_step_refuses_a_non_finite_measurement_or_reference() {
    use slidemode::ModelError;
    use slidemode::controller::Controller;
    let sc = PaperScenario::<f64>::paper();
    let ctrl = sc.controller(PaperMethod::Proposed).unwrap();
    let reference = sc.reference();
    let (x0, xd0) = (sc.initial_state(), reference.desired(0.0));
    let c0 = ctrl.initial_state(0.0, &x0, &xd0);
    assert!(ctrl.control(0.0, &x0, &xd0, &c0).is_ok());
    let mut x = x0;
    x.qd[1] = f64::NAN;
    assert_eq!(
        ctrl.control(0.0, &x, &xd0, &c0).unwrap_err(),
        ModelError::NonFiniteInput {
            argument: "qd",
            index: 1
        }
    );
    let mut x = x0;
    x.q[0] = f64::INFINITY;
    assert_eq!(
        ctrl.control(0.0, &x, &xd0, &c0).unwrap_err(),
        ModelError::NonFiniteInput {
            argument: "q",
            index: 0
        }
    );
    let mut xd = xd0;
    xd.qdd[0] = f64::NAN;
    assert_eq!(
        ctrl.control(0.0, &x0, &xd, &c0).unwrap_err(),
        ModelError::NonFiniteInput {
            argument: "qdd_d",
            index: 0
        }
    );
    // Finite inputs but a NaN controller state (the observer's z₂): the output is named.
    // u_sw = M0 (r − F̂) and M0 is full, so F̂₂ = NaN makes u₁ NaN already: index 0.
    let mut c = c0;
    c.3[1] = f64::NAN;
    assert_eq!(
        ctrl.control(0.0, &x0, &xd0, &c).unwrap_err(),
        ModelError::NonFiniteOutput {
            what: "u",
            index: 0
        }
    );
}
