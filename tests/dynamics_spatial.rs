//! Identities of the spatial algebra (Featherstone 2008, ch. 2) on random values.

mod dynamics_support;

use dynamics_support::Rng;
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};
use slidemode::dynamics::spatial::{ArticulatedInertia, Force, Motion, RigidInertia, Transform};

fn v3(rng: &mut Rng) -> Vector3<f64> {
    Vector3::new(
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    )
}

fn rotation(rng: &mut Rng) -> Matrix3<f64> {
    *Rotation3::from_axis_angle(&Unit::new_normalize(v3(rng)), rng.uniform(-3.0, 3.0)).matrix()
}

fn transform(rng: &mut Rng) -> Transform<f64> {
    Transform::new(rotation(rng), v3(rng))
}

fn motion(rng: &mut Rng) -> Motion<f64> {
    Motion::new(v3(rng), v3(rng))
}

fn force(rng: &mut Rng) -> Force<f64> {
    Force::new(v3(rng), v3(rng))
}

fn inertia(rng: &mut Rng) -> RigidInertia<f64> {
    let q = rotation(rng);
    let d = Vector3::new(
        rng.uniform(0.1, 1.0),
        rng.uniform(0.1, 1.0),
        rng.uniform(0.1, 1.0),
    );
    RigidInertia::from_mass_com_inertia(
        rng.uniform(0.5, 2.0),
        v3(rng),
        q * Matrix3::from_diagonal(&d) * q.transpose(),
    )
}

fn close_m(a: &Motion<f64>, b: &Motion<f64>, tol: f64) -> bool {
    (a.angular - b.angular).amax() < tol && (a.linear - b.linear).amax() < tol
}

fn close_f(a: &Force<f64>, b: &Force<f64>, tol: f64) -> bool {
    (a.angular - b.angular).amax() < tol && (a.linear - b.linear).amax() < tol
}

#[test]
fn transforms_are_consistent() {
    let mut rng = Rng(3);
    for _ in 0..100 {
        let (x, y) = (transform(&mut rng), transform(&mut rng));
        let (m, f) = (motion(&mut rng), force(&mut rng));
        assert!(close_m(&x.inv_act_motion(&x.act_motion(&m)), &m, 1e-14));
        assert!(close_f(&x.inv_act_force(&x.act_force(&f)), &f, 1e-14));
        assert!(close_m(
            &x.inverse().act_motion(&m),
            &x.inv_act_motion(&m),
            1e-14
        ));
        // Power does not depend on the frame.
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-14);
        assert!(close_m(
            &x.compose(&y).act_motion(&m),
            &x.act_motion(&y.act_motion(&m)),
            1e-14
        ));
        let p = v3(&mut rng);
        assert!(
            (x.compose(&y).transform_point(&p) - x.transform_point(&y.transform_point(&p))).amax()
                < 1e-14
        );
    }
}

/// By hand: B turned 90° about z and moved by (1, 2, 3) in A; B's point (1, 0, 0) is
/// R x + p = (0, 1, 0) + (1, 2, 3) in A. (Composition and inversion alone cannot tell
/// R x + p from R x − p: both are consistent families of maps.)
#[test]
fn a_transform_maps_a_point_by_its_rotation_then_translation() {
    let rz = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    let x = Transform::new(rz, Vector3::new(1.0, 2.0, 3.0));
    assert_eq!(
        x.transform_point(&Vector3::new(1.0, 0.0, 0.0)),
        Vector3::new(1.0, 3.0, 3.0)
    );
}

#[test]
fn cross_products_commute_with_transforms() {
    let mut rng = Rng(4);
    for _ in 0..100 {
        let x = transform(&mut rng);
        let (m1, m2, f) = (motion(&mut rng), motion(&mut rng), force(&mut rng));
        let lhs = x.act_motion(&m1).cross(&x.act_motion(&m2));
        assert!(close_m(&lhs, &x.act_motion(&m1.cross(&m2)), 1e-14));
        let lhs = x.act_motion(&m1).cross_force(&x.act_force(&f));
        assert!(close_f(&lhs, &x.act_force(&m1.cross_force(&f)), 1e-14));
        // crf = −crmᵀ: m2 · (m1 ×* f) = −(m1 × m2) · f.
        assert!((m2.dot(&m1.cross_force(&f)) + m1.cross(&m2).dot(&f)).abs() < 1e-14);
    }
}

#[test]
fn inertias_transform_as_x_star_i_x_inverse() {
    let mut rng = Rng(5);
    for _ in 0..100 {
        let (x, i, m) = (transform(&mut rng), inertia(&mut rng), motion(&mut rng));
        // I_A (X m) = X* (I_B m).
        let lhs = i.transformed(&x).apply(&x.act_motion(&m));
        assert!(close_f(&lhs, &x.act_force(&i.apply(&m)), 1e-13));
        // The 6×6 form and its transform agree with the rigid-body form.
        let a = ArticulatedInertia::from_rigid(&i);
        assert!(close_f(&a.apply(&m), &i.apply(&m), 1e-14));
        let lhs = a.transformed(&x).apply(&m);
        assert!(close_f(&lhs, &i.transformed(&x).apply(&m), 1e-13));
        // Kinetic energy ½ mᵀ I m > 0 for m ≠ 0.
        assert!(m.dot(&i.apply(&m)) > 0.0);
    }
}

/// d𝐈/dt for a body moving with spatial velocity v, against a central difference of
/// the inertia carried along the screw motion x(t) = R(t) x + p(t), R = exp(t ω×),
/// p = t v_O + ½ t² ω × v_O + O(t³).
#[test]
fn inertia_rate_matches_a_finite_difference() {
    let mut rng = Rng(6);
    let h = 1e-5;
    for _ in 0..50 {
        let (i, v) = (inertia(&mut rng), motion(&mut rng));
        let carried = |t: f64| {
            let r = *Rotation3::new(v.angular * t).matrix();
            let p = v.linear * t + v.angular.cross(&v.linear) * (0.5 * t * t);
            i.transformed(&Transform::new(r, p))
        };
        let (a, b) = (carried(h), carried(-h));
        let rate = i.rate(&v);
        assert!(((a.first_moment - b.first_moment) / (2.0 * h) - rate.first_moment).amax() < 1e-8);
        assert!(((a.rotational - b.rotational) / (2.0 * h) - rate.rotational).amax() < 1e-8);
        assert_eq!(rate.mass, 0.0);
    }
}

#[test]
fn rank_one_update_removes_the_joint_direction() {
    // (I − U Uᵀ/D) S = 0 when U = I S and D = Sᵀ U: the articulated inertia ABA passes
    // to the parent cannot resist motion along the joint.
    let mut rng = Rng(8);
    let i = inertia(&mut rng);
    let s = motion(&mut rng);
    let u = i.apply(&s);
    let d = s.dot(&u);
    let mut a = ArticulatedInertia::from_rigid(&i);
    a.sub_rank_one(&u, 1.0 / d);
    assert!(close_f(&a.apply(&s), &Force::zero(), 1e-13));
}

/// Two bodies rigidly joined carry the sum of their inertias: (I_a + I_b)v = I_a v + I_b v
/// for every motion v (mass, first moment and rotational part all add), and `+=` agrees.
#[test]
fn inertias_add_as_their_momenta() {
    let mut rng = Rng(11);
    for _ in 0..50 {
        let (a, b, v) = (inertia(&mut rng), inertia(&mut rng), motion(&mut rng));
        let sum = a + b;
        let want = a.apply(&v) + b.apply(&v);
        assert!(close_f(&sum.apply(&v), &want, 1e-12));
        let mut acc = a;
        acc += b;
        assert!(close_f(&acc.apply(&v), &want, 1e-12));
    }
}
