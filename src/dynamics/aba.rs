//! Forward dynamics q̈ = M⁻¹ (τ − nle) by the articulated-body algorithm (ABA).

use super::chain::{Body, SerialChain};
use super::description::JointType;
use super::error::DynamicsError;
use super::spatial::{ArticulatedInertia, Force, Motion, Transform};
use super::storage::{Stack, Storage};
use crate::error::{ModelError, first_non_finite};
use crate::scalar::Real;
use nalgebra::{SVector, Vector3};

/// ABA's workspace.
pub(crate) struct AbaData<T: Real, S: Storage> {
    pub(crate) x: S::Buf<Transform<T>>,
    pub(crate) v: S::Buf<Motion<T>>,
    pub(crate) c: S::Buf<Motion<T>>,
    pub(crate) ia: S::Buf<ArticulatedInertia<T>>,
    pub(crate) pa: S::Buf<Force<T>>,
    pub(crate) u_axis: S::Buf<Force<T>>,
    pub(crate) inv_d: S::Buf<T>,
    pub(crate) u: S::Buf<T>,
    pub(crate) a: S::Buf<Motion<T>>,
}

impl<T: Real, S: Storage> AbaData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        Self {
            x: S::buf(n, Transform::identity()),
            v: S::buf(n, Motion::zero()),
            c: S::buf(n, Motion::zero()),
            ia: S::buf(n, ArticulatedInertia::zero()),
            pa: S::buf(n, Force::zero()),
            u_axis: S::buf(n, Force::zero()),
            inv_d: S::buf(n, T::zero()),
            u: S::buf(n, T::zero()),
            a: S::buf(n, Motion::zero()),
        }
    }
}

/// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) by the articulated-body algorithm
/// (Featherstone, *Rigid Body Dynamics Algorithms* (2008), Table 7.1; Pinocchio's `aba`),
/// O(N), in body coordinates with the ground accelerating at −g:
///
/// 1. root to leaves: v_i = ⁱX_λ v_λ + S_i q̇_i, c_i = v_i × S_i q̇_i, I_i^A = I_i,
///    p_i^A = v_i ×* I_i v_i;
/// 2. leaves to root: U_i = I_i^A S_i, D_i = S_iᵀ U_i + J_i, u_i = τ_i − S_iᵀ p_i^A,
///    I^a = I_i^A − U_i U_iᵀ / D_i, p^a = p_i^A + I^a c_i + U_i u_i / D_i,
///    I_λ^A += ^λX_i* I^a ⁱX_λ, p_λ^A += ^λX_i* p^a;
/// 3. root to leaves: a'_i = ⁱX_λ a_λ + c_i, q̈_i = (u_i − U_iᵀ a'_i) / D_i,
///    a_i = a'_i + S_i q̈_i.
///
/// The armature J_i enters D_i as in Pinocchio's `aba`, so the result is M⁻¹(τ − nle)
/// for the M of [`crba`](super::crba). Joint friction is not included.
///
/// Inputs: `q` joint positions (dim N), `qd` joint velocities (dim N), `tau` joint
/// torques/forces (dim N). Output: joint accelerations q̈ (dim N). No allocation.
///
/// # Errors
/// [`ModelError::NonFiniteInput`] for a NaN or infinite entry of `q`, `qd` or `tau`;
/// [`ModelError::SingularMassMatrix`] when some D_i is not > 0 (or not finite): the
/// D_i are the pivots of M, so this happens exactly when M(q) is not positive definite
/// (e.g. a massless, armature-free leaf body).
pub fn aba<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    tau: &SVector<T, N>,
) -> Result<SVector<T, N>, ModelError> {
    for (argument, x) in [("q", q), ("qd", qd), ("tau", tau)] {
        if let Some(index) = first_non_finite(x.as_slice()) {
            return Err(ModelError::NonFiniteInput { argument, index });
        }
    }
    let mut d = AbaData::<T, Stack<N>>::new(N);
    let mut qdd = SVector::<T, N>::zeros();
    aba_into(
        chain.bodies(),
        &chain.gravity,
        &mut d,
        q.as_slice(),
        qd.as_slice(),
        tau.as_slice(),
        qdd.as_mut_slice(),
    )
    .map_err(|e| match e {
        DynamicsError::SingularMassMatrix { joint } => {
            ModelError::SingularMassMatrix { pivot: joint }
        }
        // `aba_into` fails only on a pivot; keep the index unknown otherwise.
        _ => ModelError::SingularMassMatrix { pivot: 0 },
    })?;
    Ok(qdd)
}

/// ABA into `qdd`.
#[inline]
pub(crate) fn aba_into<T: Real, S: Storage>(
    bodies: &[Body<T>],
    gravity: &Vector3<T>,
    d: &mut AbaData<T, S>,
    q: &[T],
    qd: &[T],
    tau: &[T],
    qdd: &mut [T],
) -> Result<(), DynamicsError> {
    let n = bodies.len();
    let (x, v, c, ia, pa) = (
        d.x.as_mut(),
        d.v.as_mut(),
        d.c.as_mut(),
        d.ia.as_mut(),
        d.pa.as_mut(),
    );
    for i in 0..n {
        let b = &bodies[i];
        x[i] = b.joint_transform(q[i]);
        let vp = match b.parent {
            Some(p) => x[i].inv_act_motion(&v[p]),
            None => Motion::zero(),
        };
        v[i] = vp + b.axis_motion(qd[i]);
        c[i] = b.cross_axis(&v[i], qd[i]);
        ia[i] = ArticulatedInertia::from_rigid(&b.inertia);
        pa[i] = v[i].cross_force(&b.inertia.apply(&v[i]));
    }

    let (u_axis, inv_d, u) = (d.u_axis.as_mut(), d.inv_d.as_mut(), d.u.as_mut());
    for i in (0..n).rev() {
        let b = &bodies[i];
        u_axis[i] = column(b, &ia[i]);
        inv_d[i] = pivot_inverse(b, &u_axis[i], i)?;
        u[i] = tau[i] - b.project(&pa[i]);
        if let Some(p) = b.parent {
            let mut ia_a = ia[i];
            ia_a.sub_rank_one(&u_axis[i], inv_d[i]);
            let pa_a = pa[i] + ia_a.apply(&c[i]) + u_axis[i] * (u[i] * inv_d[i]);
            let to_parent = ia_a.transformed(&x[i]);
            ia[p] += to_parent;
            let fp = x[i].act_force(&pa_a);
            pa[p] += fp;
        }
    }

    let a = d.a.as_mut();
    let a0 = Motion::new(Vector3::zeros(), -gravity);
    for i in 0..n {
        let b = &bodies[i];
        let ap = b.parent.map_or(a0, |p| a[p]);
        let a_prime = x[i].inv_act_motion(&ap) + c[i];
        qdd[i] = (u[i] - a_prime.dot(&u_axis[i])) * inv_d[i];
        a[i] = a_prime + b.axis_motion(qdd[i]);
    }
    Ok(())
}

/// 1 / D_i with D_i = S_iᵀ U_i + J_i, the articulated-body pivot.
///
/// # Errors
/// [`DynamicsError::SingularMassMatrix`] (naming joint `i`) unless D_i > 0 and finite.
#[inline]
pub(crate) fn pivot_inverse<T: Real>(
    b: &Body<T>,
    u_axis: &Force<T>,
    i: usize,
) -> Result<T, DynamicsError> {
    let d = b.project(u_axis) + b.armature;
    // `!(d > 0)` also rejects NaN.
    if !(d > T::zero() && d.is_finite()) {
        return Err(DynamicsError::SingularMassMatrix { joint: i });
    }
    Ok(T::one() / d)
}

/// U = I^A S for the joint's unit axis: a column of the 6×6 inertia, no products.
#[inline]
pub(crate) fn column<T: Real>(b: &Body<T>, ia: &ArticulatedInertia<T>) -> Force<T> {
    match b.joint {
        // S = (e_z, 0): (A e_z, Bᵀ e_z).
        JointType::Revolute => Force::new(
            ia.aa.column(2).into_owned(),
            Vector3::new(ia.al[(2, 0)], ia.al[(2, 1)], ia.al[(2, 2)]),
        ),
        // S = (0, e_z): (B e_z, D e_z).
        JointType::Prismatic => {
            Force::new(ia.al.column(2).into_owned(), ia.ll.column(2).into_owned())
        }
    }
}
