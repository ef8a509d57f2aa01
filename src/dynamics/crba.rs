//! The joint-space mass matrix M(q) by the composite-rigid-body algorithm (CRBA).

use super::chain::{Body, SerialChain, joint_transforms};
use super::description::JointType;
use super::rnea::{RneaData, newton_euler};
use super::spatial::{RigidInertia, Transform};
use super::storage::{Stack, Storage};
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// CRBA's workspace: joint transforms and composite inertias.
// The run-time path (std) is its only user: the fixed path builds its arrays in `crba`.
#[cfg_attr(not(feature = "std"), allow(dead_code))]
pub(crate) struct CrbaData<T: Real, S: Storage> {
    pub(crate) x: S::Buf<Transform<T>>,
    pub(crate) composite: S::Buf<RigidInertia<T>>,
}

#[cfg_attr(not(feature = "std"), allow(dead_code))]
impl<T: Real, S: Storage> CrbaData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        Self {
            x: S::buf(n, Transform::identity()),
            composite: S::buf(n, RigidInertia::zero()),
        }
    }
}

/// The joint-space inertia (mass) matrix M(q), N×N symmetric, by the composite-rigid-body
/// algorithm (Featherstone, *Rigid Body Dynamics Algorithms* (2008), Table 6.2; Pinocchio's
/// `crba`), in body coordinates, with the armature J_i added to M_ii as Pinocchio does:
///
/// I_i^c = I_i for every body; then, leaves to root,
/// F = I_i^c S_i,  M_ii = S_iᵀ F + J_i,
/// for each ancestor j of i (walking up, F ← ^λX_k* F at each step): M_ij = M_ji = S_jᵀ F,
/// I_λ(i)^c += ^λX_i* I_i^c ⁱX_λ.
///
/// M_ij = 0 for bodies on different branches of a tree.
///
/// Input: `q` joint positions (dim N). Output: M(q), N×N. No allocation.
#[inline]
pub fn crba<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
) -> SMatrix<T, N, N> {
    let bodies = chain.bodies();
    // The arrays are built from their first values, not filled and then overwritten (the
    // roots' transforms are not read: identity).
    let mut x = [Transform::identity(); N];
    non_root_transforms(bodies, q.as_slice(), &mut x);
    let mut composite: [RigidInertia<T>; N] = core::array::from_fn(|i| bodies[i].inertia);
    let mut m = SMatrix::<T, N, N>::zeros();
    composite_rigid_body(bodies, &x, &mut composite, m.as_mut_slice());
    m
}

/// M(q) and nle(q, q̇) sharing one evaluation of the joint transforms.
#[inline(always)]
pub(crate) fn mass_and_bias<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
) -> (SMatrix<T, N, N>, SVector<T, N>) {
    let mut d = RneaData::<T, Stack<N>>::new(N);
    let mut composite: [RigidInertia<T>; N] = core::array::from_fn(|i| chain.bodies()[i].inertia);
    let mut nle = SVector::<T, N>::zeros();
    let mut m = SMatrix::<T, N, N>::zeros();
    joint_transforms(chain.bodies(), q.as_slice(), &mut d.x);
    newton_euler(
        chain.bodies(),
        &chain.gravity,
        &d.x,
        qd.as_slice(),
        None,
        &mut d.v,
        &mut d.a,
        &mut d.f,
        nle.as_mut_slice(),
    );
    composite_rigid_body(chain.bodies(), &d.x, &mut composite, m.as_mut_slice());
    (m, nle)
}

/// CRBA into `m` (column-major N×N).
#[cfg_attr(not(feature = "std"), allow(dead_code))]
#[inline(always)]
pub(crate) fn crba_into<T: Real, S: Storage>(
    bodies: &[Body<T>],
    d: &mut CrbaData<T, S>,
    q: &[T],
    m: &mut [T],
) {
    non_root_transforms(bodies, q, d.x.as_mut());
    m.fill(T::zero());
    let composite = d.composite.as_mut();
    for (c, b) in composite.iter_mut().zip(bodies) {
        *c = b.inertia;
    }
    composite_rigid_body(bodies, d.x.as_ref(), composite, m);
}

/// ^λX_i(q) for the bodies that have a parent, into `x`: CRBA reads no root's transform
/// (a root's composite inertia goes nowhere and the ancestor walk stops at it), so the
/// roots' `sin_cos` is skipped; their entries of `x` are left as they are.
#[inline(always)]
fn non_root_transforms<T: Real>(bodies: &[Body<T>], q: &[T], x: &mut [Transform<T>]) {
    for ((x, b), &q) in x.iter_mut().zip(bodies).zip(q) {
        if b.parent.is_some() {
            *x = b.joint_transform(q);
        }
    }
}

/// Table 6.2 of Featherstone (2008) from the joint transforms ^λX_i(q) (the roots' are
/// not read) and `composite` holding the bodies' own inertias I_i on entry, into the
/// column-major `m`, which must be zero on entry (the entries of bodies on different
/// branches are not written).
#[inline(always)]
pub(crate) fn composite_rigid_body<T: Real>(
    bodies: &[Body<T>],
    x: &[Transform<T>],
    composite: &mut [RigidInertia<T>],
    m: &mut [T],
) {
    let n = bodies.len();
    for i in (0..n).rev() {
        let b = &bodies[i];
        // F = I_i^c S_i, the force that a unit q̈_i demands of subtree(i).
        let mut f = b.inertia_column(&composite[i]);
        m[i + i * n] = b.project(&f) + b.armature;
        let mut k = i;
        while let Some(j) = bodies[k].parent {
            let mji = if bodies[j].parent.is_some() {
                f = x[k].act_force(&f);
                bodies[j].project(&f)
            } else {
                // At the root only S_jᵀ (X* F) is needed, not the whole X* F.
                bodies[j].project_transformed(&x[k], &f)
            };
            m[j + i * n] = mji;
            m[i + j * n] = mji;
            k = j;
        }
        if let Some(p) = b.parent {
            let parent = &bodies[p];
            if parent.parent.is_some() {
                let to_parent = composite[i].transformed(&x[i]);
                composite[p] += to_parent;
            } else {
                // A root's composite inertia enters M only through M_pp = S_pᵀ I_p^c S_p:
                // I_O(2, 2) for a revolute joint, m for a prismatic one; only that entry
                // is accumulated (the rest of `composite[p]` is not read).
                let ci = &composite[i];
                match parent.joint {
                    JointType::Revolute => {
                        let zz = ci.transformed_zz(&x[i]);
                        composite[p].rotational[(2, 2)] += zz;
                    }
                    JointType::Prismatic => {
                        let m = ci.mass;
                        composite[p].mass += m;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::crba;
    use crate::dynamics::{BodyDescription, ChainDescription, SerialChain, inverse_mass_matrix};
    use nalgebra::{SMatrix, SVector};

    /// A 3-body chain whose root joint is prismatic or revolute (the root is the one body
    /// whose composite inertia CRBA accumulates only in part), with offset placements
    /// and centres of mass.
    fn chain(root_prismatic: bool) -> SerialChain<f64, 3> {
        let axis = [0.36, 0.48, 0.8]; // unit: 0.1296 + 0.2304 + 0.64 = 1
        let root = if root_prismatic {
            BodyDescription::prismatic("b0", None, axis)
        } else {
            BodyDescription::revolute("b0", None, axis)
        };
        // A rotation of 90° about x: (x, y, z) ↦ (x, −z, y).
        let rx = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
        let diag = |a: f64, b: f64, c: f64| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        let bodies = vec![
            root.with_inertia(2.0, [0.1, 0.0, 0.05], diag(0.02, 0.03, 0.04))
                .with_armature(0.01),
            BodyDescription::revolute("b1", Some(0), [0.0, 1.0, 0.0])
                .with_placement(rx, [0.2, 0.1, 0.3])
                .with_inertia(1.5, [0.0, 0.2, -0.1], diag(0.05, 0.01, 0.05)),
            BodyDescription::revolute("b2", Some(1), [1.0, 0.0, 0.0])
                .with_placement(rx, [0.0, 0.4, 0.0])
                .with_inertia(0.7, [0.15, 0.0, 0.0], diag(0.01, 0.02, 0.02)),
        ];
        let desc = ChainDescription {
            name: "root test".into(),
            bodies,
            gravity: [0.0, 0.0, -9.81],
        };
        SerialChain::from_description(&desc).unwrap()
    }

    #[test]
    fn root_entry_is_the_total_mass_for_a_prismatic_root_and_m_inverts_minv() {
        let q = SVector::<f64, 3>::new(0.3, -0.7, 1.1);
        for prismatic in [true, false] {
            let c = chain(prismatic);
            let m = crba(&c, &q);
            if prismatic {
                // The whole chain translates rigidly along the root axis: M_00 = Σ m + J_0
                // = 2 + 1.5 + 0.7 + 0.01.
                assert!((m[(0, 0)] - 4.21).abs() < 1e-14, "M_00 = {}", m[(0, 0)]);
            }
            // M⁻¹ by the articulated-body recursion (no CRBA inside) inverts M.
            let err = (inverse_mass_matrix(&c, &q).unwrap() * m - SMatrix::<f64, 3, 3>::identity())
                .abs()
                .max();
            assert!(
                err < 1e-12,
                "prismatic root {prismatic}: |M⁻¹ M − 1| = {err:e}"
            );
        }
    }
}
