//! Invalid parameters are typed errors at construction; a diverging run returns the
//! time, the state and the trajectory so far.

use nalgebra::Vector2;
use slidemode::ParamError;
use slidemode::adaptation::{
    DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, DeadZoneGate, FixedGain, GainSharing,
};
use slidemode::laws::*;
use slidemode::observers::DisturbanceObserver;
use slidemode::plants::{ModelUncertainty, TwoLinkArm, TwoLinkParams};
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::{FailureKind, Integrator, SimConfig, Tolerances};
use slidemode::surfaces::LinearSurface;

fn modified(
    f: impl FnOnce(&mut ModifiedReachingLawParams<f64>),
) -> Result<ModifiedReachingLaw<f64>, ParamError> {
    let mut p = PaperScenario::<f64>::paper().modified;
    f(&mut p);
    ModifiedReachingLaw::new(p)
}

#[test]
fn modified_law_rejects_each_bad_parameter() {
    assert!(modified(|_| {}).is_ok());
    type Edit = fn(&mut ModifiedReachingLawParams<f64>);
    let cases: [(&str, Edit); 9] = [
        ("θ", |p| p.theta = 1.0),
        ("θ", |p| p.theta = 0.0),
        ("∂0", |p| p.delta0 = 1.5),
        ("∂0", |p| p.delta0 = f64::NAN),
        ("∂1", |p| p.delta1 = 0.0),
        ("φ", |p| p.phi = -5.0),
        ("λ", |p| p.lambda = f64::INFINITY),
        ("ε", |p| p.epsilon = 0.0),
        ("Λ", |p| p.switching = Switching::Tanh { lambda: -70.0 }),
    ];
    for (name, f) in cases {
        let e = modified(f).unwrap_err();
        assert_eq!(e.name, name, "{e}");
        assert!(e.to_string().contains(name), "{e}");
    }
}

#[test]
fn other_components_reject_bad_parameters() {
    let e = NewExponentialReachingLaw::new(NerlParams {
        delta: 1.0,
        epsilon: 1.0,
        p: 1.0,
        variant: NerlVariant::Original,
        switching: Switching::Sign,
    })
    .unwrap_err();
    assert_eq!(e.name, "∂");
    assert_eq!(
        DisturbanceObserver::<f64, 2>::uniform(0.0)
            .unwrap_err()
            .name,
        "K (observer gain)"
    );
    assert_eq!(
        LinearSurface::<f64, 2>::new(Vector2::new(3.0, -1.0))
            .unwrap_err()
            .name,
        "c"
    );
    assert_eq!(
        FixedGain::<f64, 2>::uniform(f64::NAN).unwrap_err().name,
        "K"
    );
    assert_eq!(Switching::saturation(0.0).unwrap_err().name, "Φ");
    let dz = |xi| {
        DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
            xi,
            sigma0: 0.0,
            initial: 0.0,
            gate: DeadZoneGate::Magnitude,
            sharing: GainSharing::Shared,
        })
    };
    assert_eq!(dz(-2.5).unwrap_err().name, "ξ");
    let mut arm = TwoLinkParams::<f64>::paper();
    arm.m2 = 0.0;
    assert_eq!(TwoLinkArm::new(arm).unwrap_err().name, "m2");
    assert_eq!(
        ModelUncertainty::<f64>::uniform(-1.0).unwrap_err().name,
        "α_M"
    );
    assert_eq!(
        ExponentialReachingLaw::new(0.0, Switching::<f64>::Sign)
            .unwrap_err()
            .name,
        "k"
    );
}

#[test]
fn simulation_config_rejects_bad_steps() {
    assert_eq!(SimConfig::<f64>::rk4(20.0, 0.0).unwrap_err().name, "step");
    assert_eq!(SimConfig::<f64>::rk4(20.0, -1e-3).unwrap_err().name, "step");
    assert_eq!(
        SimConfig::<f64>::rk4(f64::NAN, 1e-3).unwrap_err().name,
        "t_final"
    );
    assert_eq!(
        SimConfig::new(1.0, 0.0015, Integrator::Rk4 { step: 1e-3 })
            .unwrap_err()
            .name,
        "output_interval"
    );
    assert_eq!(
        SimConfig::new(
            1.0,
            0.01,
            Integrator::SampledData {
                period: 1e-3,
                substeps: 0
            }
        )
        .unwrap_err()
        .name,
        "substeps"
    );
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        initial_step: 1e-3,
        min_step: 1.0,
        max_step: 0.1,
    };
    assert_eq!(
        SimConfig::new(1.0, 0.01, Integrator::DormandPrince(tol))
            .unwrap_err()
            .name,
        "min_step"
    );
}

#[test]
fn diverging_run_reports_time_state_and_trajectory_so_far() {
    // An observer gain far beyond RK4's stability limit at this step (K h = 100 ≫ 2.8).
    let mut sc = PaperScenario::<f64>::paper();
    sc.observer_gain = 1e5;
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let err = cl
        .simulate(
            sc.initial_state(),
            &SimConfig::new(5.0, 0.01, Integrator::Rk4 { step: 1e-3 }).unwrap(),
        )
        .unwrap_err();
    assert_eq!(err.kind(), FailureKind::Diverged);
    assert!(err.time() > 0.0 && err.time() < 5.0, "t = {}", err.time());
    let traj = err.trajectory();
    assert!(!traj.is_empty());
    assert!(traj.last().unwrap().t < err.time());
    let msg = err.to_string();
    assert!(
        msg.contains("diverged") && msg.contains("t = ") && msg.contains("q = ["),
        "{msg}"
    );
}

#[test]
fn adaptive_step_collapse_is_reported() {
    // sgn switching at a fine tolerance: the step collapses at the first surface crossing.
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Ref24).unwrap();
    let tol = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
        initial_step: 1e-3,
        min_step: 1e-9,
        max_step: 0.1,
    };
    let err = cl
        .simulate(
            sc.initial_state(),
            &SimConfig::new(5.0, 0.01, Integrator::DormandPrince(tol)).unwrap(),
        )
        .unwrap_err();
    assert!(
        matches!(err.kind(), FailureKind::StepSizeUnderflow { .. }),
        "{err}"
    );
    assert!(!err.trajectory().is_empty());
}

#[test]
fn a_run_past_its_step_limit_fails_with_its_trajectory_so_far() {
    // The article's closed loop under Dormand–Prince (max_step 1e-3: at least 1000 steps
    // for 1 s) with a limit of 200 steps: a typed failure before t = 1, naming the limit,
    // with what was recorded up to it; a zero limit is refused.
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Ref24).unwrap();
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        initial_step: 1e-4,
        min_step: 1e-12,
        max_step: 1e-3,
    };
    let cfg = SimConfig::new(1.0, 0.01, Integrator::DormandPrince(tol)).unwrap();
    // The default: 100 × t_final / max_step = 10⁵, below the floor of 10⁷.
    assert_eq!(
        cfg.step_limit(),
        Some(slidemode::sim::DEFAULT_STEP_LIMIT_FLOOR)
    );
    let long = SimConfig::new(1e6, 1.0, Integrator::DormandPrince(tol)).unwrap();
    assert_eq!(long.step_limit(), Some(100_000_000_000));
    let rk4 = SimConfig::rk4(1.0, 1e-3).unwrap();
    assert_eq!(rk4.with_step_limit(5).unwrap().step_limit(), None);
    assert!(cfg.with_step_limit(0).is_err());
    let limited = cfg.with_step_limit(200).unwrap();
    assert_eq!(limited.step_limit(), Some(200));
    let err = cl.simulate(sc.initial_state(), &limited).unwrap_err();
    assert_eq!(err.kind(), FailureKind::StepLimit { steps: 200 });
    assert!(err.time() > 0.0 && err.time() < 1.0, "t = {}", err.time());
    let traj = err.trajectory();
    assert!(!traj.is_empty() && traj.last().unwrap().t <= err.time());
    assert!(err.to_string().contains("limit of 200 steps"), "{err}");
    // The same run with room to spare completes.
    let done = cl
        .simulate(sc.initial_state(), &cfg.with_step_limit(1_000_000).unwrap())
        .unwrap();
    assert!((done.last().unwrap().t - 1.0).abs() < 1e-12);
}

#[test]
fn deserialised_parameters_are_validated_too() {
    let law = modified(|_| {}).unwrap();
    let json = serde_json::to_string(&law).unwrap();
    let back: ModifiedReachingLaw<f64> = serde_json::from_str(&json).unwrap();
    assert_eq!(back, law);
    let bad = json.replace("\"theta\":0.1", "\"theta\":1.5");
    assert_ne!(bad, json);
    let err = serde_json::from_str::<ModifiedReachingLaw<f64>>(&bad).unwrap_err();
    assert!(err.to_string().contains("θ"), "{err}");
}
