//! The article's 2-DOF arm as a rigid-body chain equals the closed-form `TwoLinkArm`
//! (textbook M, textbook C, physical G), and the rest of the crate runs on the chain.

mod dynamics_support;

use dynamics_support::{Rng, rel_err};
use nalgebra::{SVector, Vector2};
use slidemode::RobotModel;
use slidemode::controller::Controller;
use slidemode::dynamics::{
    BodyDescription, ChainDescription, SerialChain, aba, nonlinear_effects, two_link_description,
};
use slidemode::plants::{
    CoriolisForm, GravityForm, InertiaForm, ModelUncertainty, PerturbedPlant, Plant,
    SinusoidalDisturbance, TwoLinkArm, TwoLinkParams,
};
use slidemode::scenario::{ArticleController, article_controller};
use slidemode::state::{DesiredState, JointState};

fn physical_params() -> TwoLinkParams<f64> {
    TwoLinkParams {
        inertia: InertiaForm::Textbook,
        coriolis: CoriolisForm::Textbook,
        gravity: GravityForm::Physical,
        ..TwoLinkParams::paper()
    }
}

fn states(n: usize) -> Vec<(Vector2<f64>, Vector2<f64>, Vector2<f64>)> {
    let mut rng = Rng(29);
    (0..n)
        .map(|_| {
            (
                rng.vector(-3.2, 3.2),
                rng.vector(-3.0, 3.0),
                rng.vector(-20.0, 20.0),
            )
        })
        .collect()
}

#[test]
fn chain_equals_closed_form_arm() {
    let p = physical_params();
    let arm = TwoLinkArm::new(p).unwrap();
    let chain = SerialChain::<f64, 2>::two_link(&p).unwrap();
    let mut worst = [0.0f64; 4];
    for (q, v, tau) in states(500) {
        let errs = [
            rel_err(&chain.mass_matrix(&q), &arm.mass_matrix(&q)),
            rel_err(&chain.coriolis_matrix(&q, &v), &arm.coriolis_matrix(&q, &v)),
            rel_err(&chain.gravity(&q), &arm.gravity(&q)),
            rel_err(
                &chain.forward_dynamics(&q, &v, &tau).unwrap(),
                &arm.forward_dynamics(&q, &v, &tau).unwrap(),
            ),
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    println!(
        "chain vs TwoLinkArm: M {:.1e}, C {:.1e}, G {:.1e}, ddq {:.1e}",
        worst[0], worst[1], worst[2], worst[3]
    );
    assert!(worst.iter().all(|&e| e <= 1e-12), "{worst:?}");
}

/// The printed G of Eq. (29) (cos q2 in g1) is not what a rigid body gives: the chain
/// differs from it by (m1 + m2) g r1 (cos q1 − cos q2), as the reference README says.
#[test]
fn chain_gravity_is_the_physical_form_not_the_printed_one() {
    let printed = TwoLinkArm::new(TwoLinkParams {
        gravity: GravityForm::Printed,
        ..physical_params()
    })
    .unwrap();
    let chain = SerialChain::<f64, 2>::two_link(&TwoLinkParams::paper()).unwrap();
    let p = TwoLinkParams::<f64>::paper();
    let q = Vector2::new(0.4, 1.3);
    let diff = chain.gravity(&q) - printed.gravity(&q);
    let expected = (p.m1 + p.m2) * p.g * p.r1 * (q[0].cos() - q[1].cos());
    assert!(
        (diff[0] - expected).abs() < 1e-12 && diff[1].abs() < 1e-12,
        "{diff}"
    );
}

fn paper_controller<M: RobotModel<f64, 2>>(model: M) -> ArticleController<M, f64, 2> {
    article_controller(model).unwrap()
}

/// The controller and the perturbed plant run on the chain unchanged and give what they
/// give on the closed-form arm.
#[test]
fn controller_and_plant_run_on_the_chain() {
    let p = physical_params();
    let arm = TwoLinkArm::new(p).unwrap();
    let chain = SerialChain::<f64, 2>::two_link(&p).unwrap();
    let (on_arm, on_chain) = (paper_controller(arm), paper_controller(chain));
    let uncertainty = ModelUncertainty::uniform(-0.2).unwrap();
    let plant_arm = PerturbedPlant::new(arm, uncertainty, SinusoidalDisturbance::paper());
    let plant_chain = PerturbedPlant::new(chain, uncertainty, SinusoidalDisturbance::paper());
    for (k, (q, v, qdd)) in states(200).into_iter().enumerate() {
        let x = JointState::new(q, v);
        let xd = DesiredState {
            q: Vector2::new(1.0, 1.5),
            qd: Vector2::zeros(),
            qdd: qdd * 0.01,
        };
        let c = on_arm.initial_state(0.0, &x, &xd);
        let (oa, oc) = (
            on_arm.control(0.0, &x, &xd, &c).unwrap(),
            on_chain.control(0.0, &x, &xd, &c).unwrap(),
        );
        assert!(rel_err(&oc.u, &oa.u) <= 1e-12, "u: {} vs {}", oc.u, oa.u);
        let (ra, rc) = (
            on_arm.state_rate(&c, &oa, &oa.applied()),
            on_chain.state_rate(&c, &oc, &oc.applied()),
        );
        assert!(rel_err(&rc.3, &ra.3) <= 1e-12 && rel_err(&rc.2, &ra.2) <= 1e-12);
        let t = k as f64 * 0.01;
        let (aa, ac) = (
            plant_arm.acceleration(t, &x, &oa.u).unwrap(),
            plant_chain.acceleration(t, &x, &oa.u).unwrap(),
        );
        assert!(rel_err(&ac, &aa) <= 1e-10, "plant: {ac} vs {aa}");
    }
}

/// Friction is a model term that enters only when enabled.
#[test]
fn joint_friction_only_when_enabled() {
    let mut d: ChainDescription = two_link_description(&TwoLinkParams::<f64>::paper());
    d.bodies[0].dynamics.damping = 0.7;
    d.bodies[0].dynamics.friction = 0.3;
    d.bodies[1] = BodyDescription {
        dynamics: slidemode::dynamics::JointDynamics {
            damping: 0.2,
            friction: 1.1,
            ..d.bodies[1].dynamics
        },
        ..d.bodies[1].clone()
    };
    let plain = SerialChain::<f64, 2>::from_description(&d).unwrap();
    assert!(!plain.joint_friction_enabled());
    let with = plain.with_joint_friction(true);
    let (q, v, tau) = (
        Vector2::new(0.3, -1.0),
        Vector2::new(2.0, -0.5),
        Vector2::new(4.0, -3.0),
    );

    let friction = with.joint_friction(&v);
    assert_eq!(friction, Vector2::new(0.7 * 2.0 + 0.3, 0.2 * -0.5 - 1.1));
    assert_eq!(
        with.joint_friction(&Vector2::zeros()),
        Vector2::zeros(),
        "sgn(0) = 0"
    );

    // Disabled: Pinocchio's dynamics (damping and friction ignored).
    assert_eq!(plain.bias(&q, &v), nonlinear_effects(&plain, &q, &v));
    assert_eq!(
        plain.forward_dynamics(&q, &v, &tau).unwrap(),
        aba(&plain, &q, &v, &tau).unwrap()
    );
    // Enabled: M q̈ + nle + τ_f = τ, in the model and in the plant.
    assert_eq!(
        with.bias(&q, &v),
        nonlinear_effects(&with, &q, &v) + friction
    );
    assert_eq!(with.mass_and_bias(&q, &v).1, with.bias(&q, &v));
    assert_eq!(plain.mass_and_bias(&q, &v).1, plain.bias(&q, &v));
    let qdd = with.forward_dynamics(&q, &v, &tau).unwrap();
    let residual = with.mass_matrix(&q) * qdd + nonlinear_effects(&with, &q, &v) + friction - tau;
    assert!(residual.amax() < 1e-12, "{residual}");
    let x = JointState::new(q, v);
    assert_eq!(with.acceleration(0.0, &x, &tau).unwrap(), qdd);
    // C and g never include it.
    assert_eq!(with.coriolis_matrix(&q, &v), plain.coriolis_matrix(&q, &v));
    assert_eq!(with.gravity(&q), plain.gravity(&q));
}

/// Gravity is a parameter: the arm in a horizontal plane has no gravity torque.
#[test]
fn gravity_is_a_parameter() {
    let chain = SerialChain::<f64, 2>::two_link(&TwoLinkParams::paper()).unwrap();
    let horizontal = chain
        .with_gravity(nalgebra::Vector3::new(0.0, 0.0, -9.8))
        .unwrap();
    let q: SVector<f64, 2> = Vector2::new(0.8, -0.3);
    assert!(horizontal.gravity(&q).amax() < 1e-15);
    assert!(chain.gravity(&q).amax() > 1.0);
    assert_eq!(
        *horizontal.gravity_vector(),
        nalgebra::Vector3::new(0.0, 0.0, -9.8)
    );
}

#[test]
fn chain_parameters_are_the_articles() {
    let chain = SerialChain::<f64, 2>::two_link(&TwoLinkParams::paper()).unwrap();
    assert_eq!(chain.total_mass(), 0.5 + 1.5);
    assert_eq!(chain.armature(), Vector2::new(5.0, 5.0));
    assert_eq!(
        *chain.gravity_vector(),
        nalgebra::Vector3::new(0.0, -9.8, 0.0)
    );
    assert_eq!((chain.parent(0), chain.parent(1)), (Ok(None), Ok(Some(0))));
    assert_eq!(
        chain.parent(2),
        Err(slidemode::dynamics::DynamicsError::JointOutOfRange { index: 2, dof: 2 })
    );
    assert_eq!(chain.damping(), Vector2::zeros());
    assert_eq!(chain.coulomb_friction(), Vector2::zeros());
}

/// The true arm of Eq. (1) with a separate relative error on each term, against the
/// formula evaluated here from the nominal M0, C0 q̇, G0:
/// q̈ = [(1 + α_M) M0]⁻¹ (u + d − (1 + α_C) C0 q̇ − (1 + α_G) G0), for every pattern of
/// equal and distinct α (each takes its own path in `PerturbedPlant`) and the uniform one.
#[test]
fn per_term_model_error_by_the_formula() {
    let arm = TwoLinkArm::new(physical_params()).unwrap();
    let disturbance = SinusoidalDisturbance::paper();
    let (t, u) = (0.3, Vector2::new(4.0, -2.5));
    for (k, (q, v, _)) in states(20).into_iter().enumerate() {
        let x = JointState::new(q, v);
        let (m0, b0) = arm.mass_and_bias(&q, &v);
        let g0 = arm.gravity(&q);
        let d = slidemode::plants::Disturbance::torque(&disturbance, t, &x);
        for (am, ac, ag) in [
            (0.1, -0.2, 0.3),
            (0.1, 0.1, -0.3),
            (0.1, -0.2, -0.2),
            (-0.3, 0.2, -0.3),
            (-0.2, -0.2, -0.2),
        ] {
            let plant =
                PerturbedPlant::new(arm, ModelUncertainty::new(am, ac, ag).unwrap(), disturbance);
            let rhs = u + d - (b0 - g0) * (1.0 + ac) - g0 * (1.0 + ag);
            let want = (m0 * (1.0 + am)).try_inverse().unwrap() * rhs;
            let got = plant.acceleration(t, &x, &u).unwrap();
            let given = plant
                .acceleration_with_nominal(t, &x, &u, &m0, &b0)
                .unwrap();
            for (what, a) in [("acceleration", got), ("with nominal", given)] {
                assert!(
                    rel_err(&a, &want) <= 1e-10,
                    "state {k}, α = ({am}, {ac}, {ag}), {what}: {a} vs {want}"
                );
            }
        }
    }
}

/// m11 of Eq. (29) by hand at the article's parameters (m1 = 0.5, m2 = 1.5, r1 = 1,
/// r2 = 0.5, j1 = 5) and q2 = π/3: printed (m1 + m2) r2² + 2 m2 r1 r2 cos q2 + j1 = 6.25,
/// textbook (m1 + m2) r1² + m2 r2² + 2 m2 r1 r2 cos q2 + j1 = 8.125 (paper-notes #4).
#[test]
fn m11_of_each_inertia_form_by_hand() {
    let q = Vector2::new(0.4, std::f64::consts::FRAC_PI_3);
    for (inertia, m11) in [(InertiaForm::Printed, 6.25), (InertiaForm::Textbook, 8.125)] {
        let arm = TwoLinkArm::new(TwoLinkParams {
            inertia,
            ..TwoLinkParams::paper()
        })
        .unwrap();
        let m = arm.mass_matrix(&q);
        assert!((m[(0, 0)] - m11).abs() < 1e-12, "{inertia:?}: {m}");
    }
}

/// C(q, q̇) of Eq. (29) by hand at the article's parameters, q2 = π/6 (h = m2 r1 r2 sin q2
/// = 0.375) and q̇ = (2, −3): printed [[−h q̇1, −2h q̇1], [0, h q̇2]], textbook
/// [[−h q̇2, −h(q̇1 + q̇2)], [h q̇1, 0]] (paper-notes #5).
#[test]
fn coriolis_of_each_form_by_hand() {
    let (q, qd) = (
        Vector2::new(0.7, std::f64::consts::FRAC_PI_6),
        Vector2::new(2.0, -3.0),
    );
    for (coriolis, want) in [
        (CoriolisForm::Printed, [[-0.75, -1.5], [0.0, -1.125]]),
        (CoriolisForm::Textbook, [[1.125, 0.375], [0.75, 0.0]]),
    ] {
        let arm = TwoLinkArm::new(TwoLinkParams {
            coriolis,
            ..TwoLinkParams::paper()
        })
        .unwrap();
        let c = arm.coriolis_matrix(&q, &qd);
        for (i, row) in want.iter().enumerate() {
            for (j, w) in row.iter().enumerate() {
                assert!(
                    (c[(i, j)] - w).abs() < 1e-12,
                    "{coriolis:?} C[{i}][{j}]: {c}"
                );
            }
        }
    }
}

/// The closed-form 2×2 solve names the pivot that fails: m11 not positive and finite is
/// pivot 0 (even when the determinant would also fail), a non-positive determinant pivot 1.
#[test]
fn the_two_by_two_solve_names_its_failing_pivot() {
    use nalgebra::Matrix2;
    use slidemode::ModelError;
    let arm = TwoLinkArm::new(physical_params()).unwrap();
    let (b, tau) = (Vector2::zeros(), Vector2::new(1.0, 1.0));
    for (m, pivot) in [
        (Matrix2::new(-1.0, 0.0, 0.0, 1.0), 0),
        (Matrix2::new(0.0, 0.0, 0.0, 1.0), 0),
        (Matrix2::new(1.0, 1.0, 1.0, 1.0), 1),
        (Matrix2::new(f64::INFINITY, 0.0, 0.0, 1.0), 0),
        (Matrix2::new(f64::NAN, 0.0, 0.0, 1.0), 0),
        (Matrix2::new(1.0, 2.0, 2.0, 1.0), 1),
        (Matrix2::new(1.0, 0.0, 0.0, f64::INFINITY), 1),
    ] {
        assert_eq!(
            arm.solve_dynamics(&m, &b, &tau),
            Err(ModelError::SingularMassMatrix { pivot }),
            "{m}"
        );
    }
    assert_eq!(
        arm.solve_dynamics(&Matrix2::new(2.0, 1.0, 1.0, 1.0), &b, &tau),
        Ok(Vector2::new(0.0, 1.0))
    );
}

/// G(q) of Eq. (29) by hand with r1 = 2 (the article's r1 = 1 hides a missing factor r1)
/// at q = (0, π/3): physical g1 = [(m1 + m2) r1 cos q1 + m2 r2 cos(q1 + q2)] g = 42.875,
/// printed (cos q2 in the first term) 23.275; g2 = m2 r2 g cos(q1 + q2) = 3.675.
#[test]
fn gravity_of_each_form_by_hand() {
    let q = Vector2::new(0.0, std::f64::consts::FRAC_PI_3);
    for (gravity, g1) in [
        (GravityForm::Physical, 42.875),
        (GravityForm::Printed, 23.275),
    ] {
        let arm = TwoLinkArm::new(TwoLinkParams {
            r1: 2.0,
            gravity,
            ..TwoLinkParams::paper()
        })
        .unwrap();
        let g = arm.gravity(&q);
        assert!(
            (g[0] - g1).abs() < 1e-12 && (g[1] - 3.675).abs() < 1e-12,
            "{gravity:?}: {g}"
        );
    }
}
