//! The run-time-DOF path: a controller and the simulator on a robot whose DOF the
//! program learns only when it reads the URDF (through `dispatch`), the fixed-joint merge
//! (welded vs locked fingers), and the typed errors of the run-time calls.

mod dynamics_support;

use dynamics_support::Rng;
use dynamics_support::pinocchio_reference::{description, max_rel_err, repo_path};
use nalgebra::SVector;
use slidemode::adaptation::{DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, FixedGain};
use slidemode::controller::SlidingModeController;
use slidemode::dynamics::{
    DofVisitor, DynamicChain, DynamicsError, MAX_DISPATCH_DOF, SerialChain, dispatch,
    load_urdf_file,
};
use slidemode::laws::{ModifiedReachingLaw, ModifiedReachingLawParams, Switching};
use slidemode::observers::{DisturbanceObserver, NullObserver};
use slidemode::plants::{ModelUncertainty, NoDisturbance, PerturbedPlant};
use slidemode::reference::SinusoidalTrajectory;
use slidemode::sim::{ClosedLoop, SimConfig};
use slidemode::state::JointState;
use slidemode::surfaces::LinearSurface;
use std::error::Error;

/// What a closed-loop run reports: the DOF it ran with, and the largest |e1| at the start
/// and over the last 0.5 s.
#[derive(Debug)]
struct Run {
    dof: usize,
    initial_error: f64,
    final_error: f64,
}

/// The article's controller (DO + modified reaching law + Eq. 17 adaptation, or a fixed
/// gain without observer) on the chain, against the chain with a −20 % model error,
/// tracking a slow sinusoid from 0.1 rad off it, 2 s by RK4 at 1 ms.
struct Track {
    with_observer: bool,
}

impl DofVisitor<f64> for Track {
    type Output = Result<Run, Box<dyn Error>>;

    fn visit<const N: usize>(self, chain: SerialChain<f64, N>) -> Self::Output {
        let surface = LinearSurface::uniform(3.0)?;
        let law =
            ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::tanh(70.0)?))?;
        let plant = PerturbedPlant::new(chain, ModelUncertainty::uniform(-0.2)?, NoDisturbance);
        let reference = SinusoidalTrajectory {
            center: SVector::<f64, N>::from_fn(|i, _| 0.3 - 0.1 * i as f64),
            amplitude: SVector::repeat(0.2),
            omega: SVector::repeat(1.0),
            phase: SVector::zeros(),
        };
        let x0 = JointState::new(reference.center + SVector::repeat(0.1), SVector::zeros());
        let cfg = SimConfig::rk4(2.0, 1e-3)?;
        let traj = if self.with_observer {
            let controller = SlidingModeController::new(
                chain,
                surface,
                law,
                DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?,
                DisturbanceObserver::uniform(40.0)?,
            );
            ClosedLoop::new(plant, controller, reference).simulate(x0, &cfg)?
        } else {
            let controller = SlidingModeController::new(
                chain,
                surface,
                law,
                FixedGain::uniform(50.0)?,
                NullObserver,
            );
            ClosedLoop::new(plant, controller, reference).simulate(x0, &cfg)?
        };
        let e: Vec<f64> = traj.series(|s| s.e1().amax()).collect();
        Ok(Run {
            dof: N,
            initial_error: e[0],
            final_error: e[e.len() - e.len() / 4..]
                .iter()
                .copied()
                .fold(0.0, f64::max),
        })
    }
}

#[test]
fn controllers_run_on_a_dof_read_at_run_time() {
    for file in [
        "robots/twolink_pointmass.urdf",
        "robots/ur5.urdf",
        "robots/panda_arm7.urdf",
        "tests/data/panda_erd_original.urdf",
    ] {
        let desc = load_urdf_file(repo_path(file)).unwrap();
        let chain = DynamicChain::from_description(&desc).unwrap();
        for with_observer in [true, false] {
            let run = dispatch(&chain, Track { with_observer }).unwrap().unwrap();
            println!("{file} (observer: {with_observer}): {run:?}");
            assert_eq!(run.dof, desc.bodies.len(), "{file}");
            assert!(run.initial_error >= 0.099, "{file}: {run:?}");
            assert!(run.final_error < 0.03, "{file}: did not track: {run:?}");
        }
    }
}

#[test]
fn dispatch_beyond_its_range_is_an_error() {
    let mut desc = description("twolink_rigid");
    let body = desc.bodies[1].clone();
    while desc.bodies.len() <= MAX_DISPATCH_DOF {
        let mut b = body.clone();
        b.parent = Some(desc.bodies.len() - 1);
        desc.bodies.push(b);
    }
    let chain = DynamicChain::from_description(&desc).unwrap();
    let e = dispatch(
        &chain,
        Track {
            with_observer: true,
        },
    )
    .unwrap_err();
    assert_eq!(
        e,
        DynamicsError::UnsupportedDof {
            dof: MAX_DISPATCH_DOF + 1,
            max: MAX_DISPATCH_DOF
        }
    );
    assert!(e.to_string().contains("1..=12"), "{e}");
}

/// The Panda of `robots/panda_arm7.urdf` is the 9-DOF original with both prismatic
/// fingers welded at 0: its M, g, nle and τ are the 7×7 / 7-entry blocks of the
/// 9-DOF model's at finger position, velocity and acceleration 0 (the fixed-joint merge:
/// mass, COM and inertia by the parallel-axis theorem).
#[test]
fn welded_fingers_equal_locked_fingers() {
    let load = |f| DynamicChain::from_description(&load_urdf_file(repo_path(f)).unwrap()).unwrap();
    let (arm7, arm9) = (
        load("robots/panda_arm7.urdf"),
        load("tests/data/panda_erd_original.urdf"),
    );
    let (mut w7, mut w9) = (arm7.workspace(), arm9.workspace());
    let mut rng = Rng(11);
    let mut worst = 0.0f64;
    let pad = |x: &[f64]| -> Vec<f64> { x.iter().copied().chain([0.0, 0.0]).collect() };
    let mut vec7 = |scale: f64| {
        (0..7)
            .map(|_| rng.uniform(-scale, scale))
            .collect::<Vec<_>>()
    };
    for _ in 0..50 {
        let (q, v, a) = (vec7(3.1), vec7(1.5), vec7(1.5));
        let (q9, v9, a9) = (pad(&q), pad(&v), pad(&a));
        let m7 = arm7.crba(&mut w7, &q).unwrap().clone();
        let m9 = arm9
            .crba(&mut w9, &q9)
            .unwrap()
            .view((0, 0), (7, 7))
            .clone_owned();
        worst = worst.max(max_rel_err(m7.as_slice(), m9.as_slice()));
        let g7 = arm7.generalized_gravity(&mut w7, &q).unwrap().clone();
        let g9 = arm9.generalized_gravity(&mut w9, &q9).unwrap();
        worst = worst.max(max_rel_err(g7.as_slice(), &g9.as_slice()[..7]));
        let nle7 = arm7.nonlinear_effects(&mut w7, &q, &v).unwrap().clone();
        let nle9 = arm9.nonlinear_effects(&mut w9, &q9, &v9).unwrap();
        worst = worst.max(max_rel_err(nle7.as_slice(), &nle9.as_slice()[..7]));
        let tau7 = arm7.rnea(&mut w7, &q, &v, &a).unwrap().clone();
        let tau9 = arm9.rnea(&mut w9, &q9, &v9, &a9).unwrap();
        worst = worst.max(max_rel_err(tau7.as_slice(), &tau9.as_slice()[..7]));
    }
    println!("panda 7 vs 9 locked: {worst:.1e}");
    assert!(
        worst <= 1e-12,
        "welded vs locked fingers differ by {worst:e}"
    );
}

#[test]
fn wrong_sizes_are_errors() {
    let chain = DynamicChain::from_description(&description("ur5")).unwrap();
    let mut ws = chain.workspace();
    let six = [0.0; 6];
    let e = chain.rnea(&mut ws, &[0.0; 5], &six, &six).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::DimensionMismatch {
            argument: "q",
            expected: 6,
            found: 5
        }
    );
    let e = chain.aba(&mut ws, &six, &six, &[0.0; 7]).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::DimensionMismatch {
            argument: "tau",
            expected: 6,
            found: 7
        }
    );
    let e = chain
        .aba_derivatives(&mut ws, &six, &[0.0; 2], &six)
        .unwrap_err();
    assert_eq!(
        e,
        DynamicsError::DimensionMismatch {
            argument: "qd",
            expected: 6,
            found: 2
        }
    );
    let e = chain
        .joint_jacobian(&mut ws, &six, 6, slidemode::dynamics::JacobianFrame::Local)
        .unwrap_err();
    assert_eq!(e, DynamicsError::JointOutOfRange { index: 6, dof: 6 });
    let small = DynamicChain::from_description(&description("twolink_rigid")).unwrap();
    let mut small_ws = small.workspace();
    let e = chain.crba(&mut small_ws, &six).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::WorkspaceMismatch {
            expected: 6,
            found: 2
        }
    );
    assert!(e.to_string().contains('6'), "{e}");
    let mut empty = description("ur5");
    empty.bodies.clear();
    assert_eq!(
        DynamicChain::<f64>::from_description(&empty).unwrap_err(),
        DynamicsError::Empty
    );
}

/// A point mass on the joint axis passes validation but gives M = 0: ABA, M⁻¹ and the
/// ABA derivatives report it instead of returning NaN, on both paths.
#[test]
fn singular_mass_matrix_is_an_error() {
    let mut d = description("twolink_armature");
    d.bodies.truncate(1);
    d.bodies[0].dynamics.armature = 0.0;
    d.bodies[0].inertial.com = [0.0, 0.0, 0.7]; // on the z axis of the joint
    let chain = DynamicChain::from_description(&d).unwrap();
    let mut ws = chain.workspace();
    assert_eq!(chain.crba(&mut ws, &[0.2]).unwrap()[(0, 0)], 0.0);
    // One body: its pivot D_0 is the one that fails.
    let singular = Err(DynamicsError::SingularMassMatrix { joint: 0 });
    assert_eq!(
        chain.aba(&mut ws, &[0.2], &[0.0], &[1.0]).map(|_| ()),
        singular
    );
    assert_eq!(
        chain.inverse_mass_matrix(&mut ws, &[0.2]).map(|_| ()),
        singular
    );
    assert_eq!(
        chain
            .aba_derivatives(&mut ws, &[0.2], &[0.0], &[1.0])
            .map(|_| ()),
        singular
    );
    let fixed = SerialChain::<f64, 1>::from_description(&d).unwrap();
    let q = SVector::<f64, 1>::new(0.2);
    assert_eq!(
        slidemode::dynamics::inverse_mass_matrix(&fixed, &q).map(|_| ()),
        singular
    );
    assert_eq!(
        slidemode::dynamics::aba(&fixed, &q, &q, &q),
        Err(slidemode::ModelError::SingularMassMatrix { pivot: 0 })
    );
}

/// A NaN or infinite input is a typed error naming the argument and entry on every
/// fallible entry point of both paths, never an `Ok` full of NaN; the total (infallible)
/// fixed-size functions propagate it (NaN in, NaN out), documented.
#[test]
fn non_finite_inputs_are_typed_errors_on_both_paths() {
    let d = description("ur5");
    let chain = DynamicChain::from_description(&d).unwrap();
    let mut ws = chain.workspace();
    let ok = [0.1; 6];
    let mut bad = ok;
    bad[3] = f64::NAN;
    let err = |argument| Err(DynamicsError::NonFiniteInput { argument, index: 3 });
    assert_eq!(chain.rnea(&mut ws, &ok, &bad, &ok).map(|_| ()), err("qd"));
    assert_eq!(
        chain.nonlinear_effects(&mut ws, &bad, &ok).map(|_| ()),
        err("q")
    );
    assert_eq!(
        chain.generalized_gravity(&mut ws, &bad).map(|_| ()),
        err("q")
    );
    assert_eq!(chain.crba(&mut ws, &bad).map(|_| ()), err("q"));
    assert_eq!(chain.aba(&mut ws, &ok, &ok, &bad).map(|_| ()), err("tau"));
    assert_eq!(
        chain.coriolis_matrix(&mut ws, &ok, &bad).map(|_| ()),
        err("qd")
    );
    assert_eq!(
        chain.inverse_mass_matrix(&mut ws, &bad).map(|_| ()),
        err("q")
    );
    assert_eq!(
        chain.forward_kinematics(&mut ws, &bad).map(|_| ()),
        err("q")
    );
    assert_eq!(
        chain.rnea_derivatives(&mut ws, &ok, &ok, &bad).map(|_| ()),
        err("qdd")
    );
    assert_eq!(
        chain.aba_derivatives(&mut ws, &bad, &ok, &ok).map(|_| ()),
        err("q")
    );
    let mut inf = ok;
    inf[3] = f64::INFINITY;
    assert_eq!(chain.aba(&mut ws, &inf, &ok, &ok).map(|_| ()), err("q"));

    let fixed = SerialChain::<f64, 6>::from_description(&d).unwrap();
    let (okv, badv) = (SVector::from(ok), SVector::from(bad));
    assert_eq!(
        slidemode::dynamics::aba(&fixed, &okv, &badv, &okv),
        Err(slidemode::ModelError::NonFiniteInput {
            argument: "qd",
            index: 3
        })
    );
    assert_eq!(
        slidemode::dynamics::inverse_mass_matrix(&fixed, &badv).map(|_| ()),
        err("q")
    );
    assert_eq!(
        slidemode::dynamics::aba_derivatives(&fixed, &okv, &okv, &badv).map(|_| ()),
        err("tau")
    );
    assert!(slidemode::dynamics::rnea(&fixed, &badv, &okv, &okv)[0].is_nan());
}

/// Two chains are equal exactly when their bodies, gravity and joint-friction setting are:
/// each one differing alone makes them unequal, on both storages.
#[test]
fn chains_are_equal_exactly_when_bodies_gravity_and_friction_are() {
    let d = description("twolink_armature");
    let chain = DynamicChain::from_description(&d).unwrap();
    assert_eq!(chain, DynamicChain::from_description(&d).unwrap());
    let mut heavier = d.clone();
    heavier.bodies[1].inertial.mass *= 2.0;
    assert_ne!(chain, DynamicChain::from_description(&heavier).unwrap());
    let lunar = chain
        .clone()
        .with_gravity(nalgebra::Vector3::new(0.0, 0.0, -1.62))
        .unwrap();
    assert_ne!(chain, lunar);
    let toggled = chain
        .clone()
        .with_joint_friction(!chain.joint_friction_enabled());
    assert_ne!(chain, toggled);
    assert!(!chain.joint_friction_enabled() && toggled.joint_friction_enabled());
    // Each joint's limits are the description's.
    for (i, body) in d.bodies.iter().enumerate() {
        assert_eq!(chain.limits(i), Ok(&body.limits));
    }
    assert_ne!(d.bodies[0].limits, Default::default());
    let fixed = SerialChain::<f64, 2>::from_description(&d).unwrap();
    assert_eq!(fixed, chain.to_fixed::<2>().unwrap());
    assert_ne!(fixed, lunar.to_fixed::<2>().unwrap());
}

/// The debug form (written by hand: the storage is generic) shows every field, whatever
/// the storage.
#[test]
fn a_chain_debug_form_shows_its_fields() {
    let chain = DynamicChain::<f64>::from_description(&description("twolink_armature")).unwrap();
    let with_friction = chain.clone().with_joint_friction(true);
    let fixed = with_friction.to_fixed::<2>().unwrap();
    for (text, enabled) in [
        (format!("{chain:?}"), false),
        (format!("{with_friction:?}"), true),
        (format!("{fixed:?}"), true),
    ] {
        assert!(
            text.starts_with("Chain { bodies: [Body { parent: None"),
            "{text}"
        );
        assert!(text.contains("gravity: [[0.0, -9.8, 0.0]]"), "{text}");
        assert!(
            text.ends_with(&format!("friction_in_model: {enabled} }}")),
            "{text}"
        );
    }
}

/// A forest (a body on the world, and a second root carrying a child): M is block
/// diagonal and M⁻¹ from the two-sweep algorithm inverts it, on both paths (the second
/// root's sweep reads its own row, which its child filled). Its workspace is sized for,
/// and shows, its 3 DOF.
#[test]
fn a_forest_inverts_its_mass_matrix() {
    let mut d = description("twolink_armature");
    let mut child = d.bodies[1].clone();
    child.name = "child".into();
    child.parent = Some(1);
    d.bodies[1].parent = None;
    d.bodies.push(child);
    let q = [0.3, -0.7, 1.1];
    let chain = DynamicChain::from_description(&d).unwrap();
    let mut ws = chain.workspace();
    assert_eq!(ws.dof(), 3);
    assert_eq!(format!("{ws:?}"), "Workspace { dof: 3, .. }");
    let m = chain.crba(&mut ws, &q).unwrap().clone();
    assert_eq!((m[(0, 1)], m[(0, 2)]), (0.0, 0.0));
    assert_ne!(m[(1, 2)], 0.0);
    let minv = chain.inverse_mass_matrix(&mut ws, &q).unwrap().clone();
    let err = (&minv * &m - nalgebra::DMatrix::<f64>::identity(3, 3)).amax();
    assert!(err < 1e-12, "|M⁻¹M − 1| = {err:e}");
    let fixed = SerialChain::<f64, 3>::from_description(&d).unwrap();
    let qs = SVector::<f64, 3>::from(q);
    let minv = slidemode::dynamics::inverse_mass_matrix(&fixed, &qs).unwrap();
    let m = slidemode::dynamics::crba(&fixed, &qs);
    let err = (minv * m - nalgebra::Matrix3::identity()).amax();
    assert!(err < 1e-12, "fixed: |M⁻¹M − 1| = {err:e}");
}
