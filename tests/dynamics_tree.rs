//! A branched tree with prismatic joints and unaligned axes (what no reference data file
//! covers): the algorithms against each other and against properties of the equations of
//! motion — M from CRBA, its derivatives by central differences, and g = ∇U.

mod dynamics_support;

use dynamics_support::{Rng, rel_err};
use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Unit, Vector3};
use slidemode::dynamics::{
    BodyDescription, ChainDescription, JacobianFrame, JointType, SerialChain, aba, aba_derivatives,
    coriolis_matrix, crba, forward_kinematics, generalized_gravity, inverse_mass_matrix,
    joint_jacobian, nonlinear_effects, rnea, rnea_derivatives,
};

const N: usize = 7;
/// Two branches from the root body and one from body 1: 0 → {1, 5}, 1 → {2, 3}, 3 → 4, 5 → 6.
const PARENTS: [Option<usize>; N] = [None, Some(0), Some(1), Some(1), Some(3), Some(0), Some(5)];
const PRISMATIC: [bool; N] = [false, false, true, false, false, true, false];

fn unit(rng: &mut Rng) -> Vector3<f64> {
    Vector3::new(
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    )
    .normalize()
}

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

fn random_tree(rng: &mut Rng) -> ChainDescription {
    let bodies = (0..N)
        .map(|i| {
            let axis = unit(rng).into();
            let name = format!("b{i}");
            let b = if PRISMATIC[i] {
                BodyDescription::prismatic(name, PARENTS[i], axis)
            } else {
                BodyDescription::revolute(name, PARENTS[i], axis)
            };
            let r = *Rotation3::from_axis_angle(
                &Unit::new_normalize(unit(rng)),
                rng.uniform(-3.0, 3.0),
            )
            .matrix();
            // Principal moments of a point cloud (y+z, x+z, x+y) satisfy the triangle inequality.
            let (x, y, z) = (
                rng.uniform(0.01, 0.2),
                rng.uniform(0.01, 0.2),
                rng.uniform(0.01, 0.2),
            );
            let q = *Rotation3::from_axis_angle(
                &Unit::new_normalize(unit(rng)),
                rng.uniform(-3.0, 3.0),
            )
            .matrix();
            let inertia =
                q * Matrix3::from_diagonal(&Vector3::new(y + z, x + z, x + y)) * q.transpose();
            let t = Vector3::new(
                rng.uniform(-0.4, 0.4),
                rng.uniform(-0.4, 0.4),
                rng.uniform(-0.4, 0.4),
            );
            let com = [
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.2, 0.2),
                rng.uniform(-0.2, 0.2),
            ];
            b.with_placement(rows(&r), t.into())
                .with_inertia(rng.uniform(0.5, 3.0), com, rows(&inertia))
                .with_armature(rng.uniform(0.0, 0.1))
        })
        .collect();
    ChainDescription {
        name: "tree".into(),
        bodies,
        gravity: [0.3, -1.0, -9.81],
    }
}

#[test]
fn tree_with_prismatic_and_unaligned_joints_is_consistent() {
    let mut rng = Rng(11);
    let chain = SerialChain::<f64, N>::from_description(&random_tree(&mut rng)).unwrap();
    assert_eq!(chain.joint_type(2), Ok(JointType::Prismatic));
    let h = 1e-6;
    let (mut algebra, mut inverse, mut passivity, mut christoffel, mut gradient) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..50 {
        let q: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let v: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let a: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let m = crba(&chain, &q);
        assert_eq!(m, m.transpose());
        assert!(m.cholesky().is_some(), "M not positive definite");
        // Bodies on different branches do not couple: 2 (under 1) and 5, 6 (under 0).
        for (i, j) in [(2, 5), (2, 6), (4, 5), (3, 6)] {
            assert_eq!(m[(i, j)], 0.0);
            assert_eq!(coriolis_matrix(&chain, &q, &v)[(i, j)], 0.0);
        }
        let nle = nonlinear_effects(&chain, &q, &v);
        let g = generalized_gravity(&chain, &q);
        let tau = rnea(&chain, &q, &v, &a);
        algebra = algebra.max(rel_err(&(m * a + nle), &tau));
        algebra = algebra.max(rel_err(
            &rnea(&chain, &q, &SVector::zeros(), &SVector::zeros()),
            &g,
        ));
        inverse = inverse.max(rel_err(&aba(&chain, &q, &v, &tau).unwrap(), &a));
        let c = coriolis_matrix(&chain, &q, &v);
        algebra = algebra.max(rel_err(&(c * v), &(nle - g)));

        // From M alone (Lagrange): C(q, q̇) q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q, and Ṁ = C + Cᵀ.
        let m_dot = (crba(&chain, &(q + v * h)) - crba(&chain, &(q - v * h))) / (2.0 * h);
        let dq = |i: usize| SVector::<f64, N>::ith(i, h);
        let kinetic_gradient = SVector::<f64, N>::from_fn(|i, _| {
            let dm = (crba(&chain, &(q + dq(i))) - crba(&chain, &(q - dq(i)))) / (2.0 * h);
            0.5 * v.dot(&(dm * v))
        });
        christoffel = christoffel.max(rel_err(&(m_dot * v - kinetic_gradient), &(nle - g)));
        passivity = passivity.max(rel_err(&(c + c.transpose()), &m_dot));

        // g = ∂U/∂q, so its Jacobian is symmetric.
        let jac = SMatrix::<f64, N, N>::from_fn(|r, col| {
            (generalized_gravity(&chain, &(q + dq(col)))[r]
                - generalized_gravity(&chain, &(q - dq(col)))[r])
                / (2.0 * h)
        });
        gradient = gradient.max(rel_err(&jac, &jac.transpose()));
    }
    println!(
        "tree: algebra {algebra:.1e}, ABA(RNEA) {inverse:.1e}, Christoffel (fd) {christoffel:.1e}, \
         Mdot = C + C^T (fd) {passivity:.1e}, dg/dq symmetric (fd) {gradient:.1e}"
    );
    assert!(algebra <= 1e-12, "{algebra:e}");
    assert!(inverse <= 1e-10, "{inverse:e}");
    assert!(christoffel <= 1e-7, "{christoffel:e}");
    assert!(passivity <= 1e-7, "{passivity:e}");
    assert!(gradient <= 1e-7, "{gradient:e}");
}

/// M⁻¹, the Jacobians and the derivatives on the tree (what the reference data does not
/// cover: branches, prismatic joints, unaligned axes): M⁻¹ M = 1; the Jacobians against
/// central differences of the forward kinematics; ∂τ/∂q, ∂τ/∂q̇, ∂q̈/∂q, ∂q̈/∂q̇ against
/// central differences of RNEA and ABA (h = 1e-6: the differences' own error ≈ 1e-9).
#[test]
fn tree_kinematics_inverse_and_derivatives() {
    let mut rng = Rng(11);
    let chain = SerialChain::<f64, N>::from_description(&random_tree(&mut rng)).unwrap();
    let h = 1e-6;
    let e = |i: usize| SVector::<f64, N>::ith(i, h);
    let (mut inverse, mut jacobian, mut drnea, mut daba) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..20 {
        let q: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let v: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let a: SVector<f64, N> = rng.vector(-2.0, 2.0);
        let minv = inverse_mass_matrix(&chain, &q).unwrap();
        inverse = inverse.max(rel_err(&(minv * crba(&chain, &q)), &SMatrix::identity()));

        for joint in [2, 4, 6] {
            // Column k: the joint frame's linear velocity (world axes) and angular
            // velocity for q̇ = e_k, by central differences of its placement.
            let world =
                joint_jacobian(&chain, &q, joint, JacobianFrame::LocalWorldAligned).unwrap();
            let local = joint_jacobian(&chain, &q, joint, JacobianFrame::Local).unwrap();
            let o = forward_kinematics(&chain, &q)[joint];
            let fd = SMatrix::<f64, 6, N>::from_fn(|r, k| {
                let (p, m) = (
                    forward_kinematics(&chain, &(q + e(k)))[joint],
                    forward_kinematics(&chain, &(q - e(k)))[joint],
                );
                if r < 3 {
                    (p.translation[r] - m.translation[r]) / (2.0 * h)
                } else {
                    // Ṙ Rᵀ = ω×.
                    let w = (p.rotation - m.rotation) / (2.0 * h) * o.rotation.transpose();
                    [w[(2, 1)], w[(0, 2)], w[(1, 0)]][r - 3]
                }
            });
            jacobian = jacobian.max(rel_err(&world, &fd));
            let rt = o.rotation.transpose();
            let mut rotated = world;
            for k in 0..N {
                let lin = rt * world.fixed_view::<3, 1>(0, k);
                let ang = rt * world.fixed_view::<3, 1>(3, k);
                rotated.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
                rotated.fixed_view_mut::<3, 1>(3, k).copy_from(&ang);
            }
            jacobian = jacobian.max(rel_err(&local, &rotated));
        }

        let (dq, dv) = rnea_derivatives(&chain, &q, &v, &a);
        let fd_q = SMatrix::<f64, N, N>::from_fn(|r, k| {
            (rnea(&chain, &(q + e(k)), &v, &a)[r] - rnea(&chain, &(q - e(k)), &v, &a)[r])
                / (2.0 * h)
        });
        let fd_v = SMatrix::<f64, N, N>::from_fn(|r, k| {
            (rnea(&chain, &q, &(v + e(k)), &a)[r] - rnea(&chain, &q, &(v - e(k)), &a)[r])
                / (2.0 * h)
        });
        drnea = drnea.max(rel_err(&dq, &fd_q)).max(rel_err(&dv, &fd_v));

        let tau = rnea(&chain, &q, &v, &a);
        let (dq, dv) = aba_derivatives(&chain, &q, &v, &tau).unwrap();
        let fwd = |q: &SVector<f64, N>, v: &SVector<f64, N>| aba(&chain, q, v, &tau).unwrap();
        let fd_q = SMatrix::<f64, N, N>::from_fn(|r, k| {
            (fwd(&(q + e(k)), &v)[r] - fwd(&(q - e(k)), &v)[r]) / (2.0 * h)
        });
        let fd_v = SMatrix::<f64, N, N>::from_fn(|r, k| {
            (fwd(&q, &(v + e(k)))[r] - fwd(&q, &(v - e(k)))[r]) / (2.0 * h)
        });
        daba = daba.max(rel_err(&dq, &fd_q)).max(rel_err(&dv, &fd_v));
    }
    println!(
        "tree: M⁻¹ M = 1 {inverse:.1e}, Jacobians vs fd {jacobian:.1e}, \
         RNEA derivatives vs fd {drnea:.1e}, ABA derivatives vs fd {daba:.1e}"
    );
    assert!(inverse <= 1e-10, "{inverse:e}");
    assert!(jacobian <= 1e-7, "{jacobian:e}");
    assert!(drnea <= 1e-7, "{drnea:e}");
    assert!(daba <= 1e-6, "{daba:e}");
}
