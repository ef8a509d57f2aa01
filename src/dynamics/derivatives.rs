//! Analytic derivatives of RNEA (∂τ/∂q, ∂τ/∂q̇) and of ABA (∂q̈/∂q, ∂q̈/∂q̇).

use super::chain::{Body, SerialChain, world_axis, world_placements};
use super::error::{DynamicsError, check_finite};
use super::minverse::{MinverseBufs, minverse_solve, with_stack_bufs};
use super::spatial::{ArticulatedInertia, Force, Motion, RigidInertia, Transform};
use super::storage::{Stack, Storage};
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector, Vector3};

/// The RNEA derivatives' workspace, every quantity in the ground frame: per body its
/// placement ⁰X_i, joint axis J_i, velocity and acceleration, the composite inertia and
/// its rate, the composite force, and the columns of Carpentier & Mansard's recursion.
pub(crate) struct RneaDerivativesData<T: Real, S: Storage> {
    pub(crate) o: S::Buf<Transform<T>>,
    pub(crate) axis: S::Buf<Motion<T>>,
    pub(crate) v: S::Buf<Motion<T>>,
    pub(crate) a: S::Buf<Motion<T>>,
    pub(crate) inertia: S::Buf<RigidInertia<T>>,
    pub(crate) inertia_rate: S::Buf<RigidInertia<T>>,
    pub(crate) momentum: S::Buf<Force<T>>,
    pub(crate) f: S::Buf<Force<T>>,
    pub(crate) dv_dq: S::Buf<Motion<T>>,
    pub(crate) da_dq: S::Buf<Motion<T>>,
    pub(crate) da_dv: S::Buf<Motion<T>>,
    pub(crate) df_da: S::Buf<Force<T>>,
    pub(crate) df_dq: S::Buf<Force<T>>,
    pub(crate) df_dv: S::Buf<Force<T>>,
    pub(crate) rate_t_axis: S::Buf<Force<T>>,
    pub(crate) in_subtree: S::Buf<bool>,
}

impl<T: Real, S: Storage> RneaDerivativesData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        let (m, f, i) = (Motion::zero(), Force::zero(), RigidInertia::zero());
        Self {
            o: S::buf(n, Transform::identity()),
            axis: S::buf(n, m),
            v: S::buf(n, m),
            a: S::buf(n, m),
            inertia: S::buf(n, i),
            inertia_rate: S::buf(n, i),
            momentum: S::buf(n, f),
            f: S::buf(n, f),
            dv_dq: S::buf(n, m),
            da_dq: S::buf(n, m),
            da_dv: S::buf(n, m),
            df_da: S::buf(n, f),
            df_dq: S::buf(n, f),
            df_dv: S::buf(n, f),
            rate_t_axis: S::buf(n, f),
            in_subtree: S::buf(n, false),
        }
    }
}

/// The ABA derivatives' workspace, less M⁻¹'s (lent apart, see [`aba_derivatives_into`]).
pub(crate) struct AbaDerivativesData<T: Real, S: Storage> {
    pub(crate) nle: S::Buf<T>,
    pub(crate) rnea: RneaDerivativesData<T, S>,
}

impl<T: Real, S: Storage> AbaDerivativesData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        Self {
            nle: S::buf(n, T::zero()),
            rnea: RneaDerivativesData::new(n),
        }
    }
}

/// The partial derivatives ∂τ/∂q and ∂τ/∂q̇ (N×N each) of the inverse dynamics
/// τ = RNEA(q, q̇, q̈) (∂τ/∂q̈ = M(q), see [`crba`](super::crba)), analytic, by the
/// algorithm of Carpentier & Mansard, "Analytical derivatives of rigid body dynamics
/// algorithms" (RSS 2018), as Pinocchio's `computeRNEADerivatives` runs it.
///
/// Everything is in the ground frame, where a joint axis J_i = ⁰X_i S_i moves with its
/// ancestors' coordinates only through ∂J_i/∂q_k = J_k × J_i, so velocities,
/// accelerations, inertias and forces of a subtree add without transforms:
///
/// 1. root to leaves: v_i = v_λ + J_i q̇_i, a_i = a_λ + J_i q̈_i + v_i × J_i q̇_i
///    (a = −g at the ground), Y_i = ⁰X_i* I_i ⁱX_0, h_i = Y_i v_i,
///    f_i = Y_i a_i + v_i ×* h_i, and the columns ∂v_i/∂q_i = v_λ × J_i,
///    ∂a_i/∂q_i = a_λ × J_i + v_λ × ∂v_i/∂q_i, ∂a_i/∂q̇_i = v_i × J_i + ∂v_i/∂q_i;
/// 2. leaves to root, with Y_i, Ẏ_i = v_i ×* Y_i − Y_i v_i× + (m ↦ m ×* h_i) and F_i
///    summed over subtree(i), and ∂F_i/∂q = Ẏ_i ∂v_i/∂q_i + Y_i ∂a_i/∂q_i + J_i ×* F_i,
///    ∂F_i/∂q̇ = Ẏ_i J_i + Y_i ∂a_i/∂q̇_i: for k in subtree(i)
///    ∂τ_i/∂q_k = J_iᵀ ∂F_k/∂q, ∂τ_i/∂q̇_k = J_iᵀ ∂F_k/∂q̇, and for k ≠ i
///    ∂τ_k/∂q_i = (Y_k J_k)ᵀ ∂a_i/∂q_i + (Ẏ_kᵀ J_k)ᵀ ∂v_i/∂q_i,
///    ∂τ_k/∂q̇_i = (Y_k J_k)ᵀ ∂a_i/∂q̇_i + (Ẏ_kᵀ J_k)ᵀ J_i — each a 6-vector dot product.
///
/// O(N²) with a small constant (no per-pair spatial transform).
///
/// Inputs: `q`, `qd`, `qdd` (dim N). Output: (∂τ/∂q, ∂τ/∂q̇). No allocation.
pub fn rnea_derivatives<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    qdd: &SVector<T, N>,
) -> (SMatrix<T, N, N>, SMatrix<T, N, N>) {
    let mut d = RneaDerivativesData::<T, Stack<N>>::new(N);
    let (mut dq, mut dv) = (SMatrix::<T, N, N>::zeros(), SMatrix::<T, N, N>::zeros());
    rnea_derivatives_into(
        chain.bodies(),
        &chain.gravity,
        &mut d,
        q.as_slice(),
        qd.as_slice(),
        qdd.as_slice(),
        dq.as_mut_slice(),
        dv.as_mut_slice(),
    );
    (dq, dv)
}

/// The partial derivatives ∂q̈/∂q and ∂q̈/∂q̇ (N×N each) of the forward dynamics
/// q̈ = ABA(q, q̇, τ) (∂q̈/∂τ = M⁻¹, see [`inverse_mass_matrix`](super::inverse_mass_matrix)),
/// analytic, as Pinocchio's `computeABADerivatives` (Carpentier & Mansard 2018, §IV-B):
/// differentiating M(q) q̈ + b(q, q̇) = τ at fixed τ gives
///
/// ∂q̈/∂q = −M⁻¹ ∂τ/∂q |_{q̈ = ABA(q, q̇, τ)},  ∂q̈/∂q̇ = −M⁻¹ ∂τ/∂q̇ |_{q̈ = ABA(q, q̇, τ)},
///
/// with M⁻¹ by [`inverse_mass_matrix`](super::inverse_mass_matrix)'s sweeps,
/// q̈ = M⁻¹ (τ − nle(q, q̇)) (the ABA result, as M⁻¹ is at hand) and ∂τ by
/// [`rnea_derivatives`]' recursion; the three share one ground-frame forward kinematics
/// (placements, axes, inertias).
///
/// Inputs: `q`, `qd`, `tau` (dim N). Output: (∂q̈/∂q, ∂q̈/∂q̇). No allocation.
///
/// # Errors
/// [`DynamicsError::NonFiniteInput`] for a NaN or infinite input;
/// [`DynamicsError::SingularMassMatrix`] when M(q) is not positive definite.
pub fn aba_derivatives<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
    qd: &SVector<T, N>,
    tau: &SVector<T, N>,
) -> Result<(SMatrix<T, N, N>, SMatrix<T, N, N>), DynamicsError> {
    check_finite(&[
        ("q", q.as_slice()),
        ("qd", qd.as_slice()),
        ("tau", tau.as_slice()),
    ])?;
    let mut d = AbaDerivativesData::<T, Stack<N>>::new(N);
    let mut ddq = SVector::<T, N>::zeros();
    let mut minv = SMatrix::<T, N, N>::zeros();
    let (mut tq, mut tv) = (SMatrix::<T, N, N>::zeros(), SMatrix::<T, N, N>::zeros());
    let (mut dq, mut dv) = (SMatrix::<T, N, N>::zeros(), SMatrix::<T, N, N>::zeros());
    with_stack_bufs::<T, N, _>(|minverse| {
        aba_derivatives_into(
            chain.bodies(),
            &chain.gravity,
            &mut d,
            minverse,
            [q.as_slice(), qd.as_slice(), tau.as_slice()],
            AbaDerivativesOut {
                ddq: ddq.as_mut_slice(),
                minv: minv.as_mut_slice(),
                dtau_dq: tq.as_mut_slice(),
                dtau_dv: tv.as_mut_slice(),
                dddq_dq: dq.as_mut_slice(),
                dddq_dv: dv.as_mut_slice(),
            },
        )
    })?;
    Ok((dq, dv))
}

/// Where [`aba_derivatives_into`] writes: q̈, M⁻¹, ∂τ/∂q, ∂τ/∂q̇ at q̈, ∂q̈/∂q, ∂q̈/∂q̇
/// (matrices column-major n×n).
pub(crate) struct AbaDerivativesOut<'a, T> {
    pub(crate) ddq: &'a mut [T],
    pub(crate) minv: &'a mut [T],
    pub(crate) dtau_dq: &'a mut [T],
    pub(crate) dtau_dv: &'a mut [T],
    pub(crate) dddq_dq: &'a mut [T],
    pub(crate) dddq_dv: &'a mut [T],
}

/// ABA derivatives; `input` = [q, q̇, τ], `minverse` M⁻¹'s buffers.
#[inline]
pub(crate) fn aba_derivatives_into<T: Real, S: Storage>(
    bodies: &[Body<T>],
    gravity: &Vector3<T>,
    d: &mut AbaDerivativesData<T, S>,
    minverse: MinverseBufs<'_, T>,
    input: [&[T]; 3],
    out: AbaDerivativesOut<'_, T>,
) -> Result<(), DynamicsError> {
    let [q, qd, tau] = input;
    let n = bodies.len();
    let r = &mut d.rnea;
    kinematics(bodies, r, q, qd);
    // M⁻¹ from the same ground-frame axes and inertias (no second forward kinematics).
    let MinverseBufs {
        axes,
        ia,
        u_axis,
        inv_d,
        f,
        p,
        ..
    } = minverse;
    axes.copy_from_slice(r.axis.as_ref());
    for (a, y) in ia.iter_mut().zip(r.inertia.as_ref()) {
        *a = ArticulatedInertia::from_rigid(y);
    }
    minverse_solve(bodies, axes, ia, u_axis, inv_d, f, p, out.minv)?;
    // q̈ = M⁻¹ (τ − nle), nle = RNEA(q, q̇, 0) from the same kinematics: the ABA result
    // without a separate ABA, M⁻¹ being needed anyway.
    accelerations(bodies, gravity, r, qd, None);
    let nle = d.nle.as_mut();
    torques(bodies, r, nle);
    for (r, &t) in nle.iter_mut().zip(tau) {
        *r = t - *r;
    }
    out.ddq.fill(T::zero());
    for (k, &b) in nle.iter().enumerate() {
        for (o, &m) in out.ddq.iter_mut().zip(&out.minv[k * n..(k + 1) * n]) {
            *o += m * b;
        }
    }
    accelerations(bodies, gravity, r, qd, Some(out.ddq));
    partials(bodies, r, out.dtau_dq, out.dtau_dv);
    neg_product(out.minv, out.dtau_dq, out.dddq_dq);
    neg_product(out.minv, out.dtau_dv, out.dddq_dv);
    Ok(())
}

/// out = −a b for column-major n×n matrices.
#[inline(always)]
fn neg_product<T: Real>(a: &[T], b: &[T], out: &mut [T]) {
    let n = out.len().isqrt();
    for c in 0..n {
        let bc = &b[c * n..c * n + n];
        let oc = &mut out[c * n..c * n + n];
        oc.fill(T::zero());
        for (k, &bk) in bc.iter().enumerate() {
            let ak = &a[k * n..k * n + n];
            for (o, &x) in oc.iter_mut().zip(ak) {
                *o -= x * bk;
            }
        }
    }
}

/// RNEA derivatives into the column-major `dq`, `dv` (see [`rnea_derivatives`]).
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn rnea_derivatives_into<T: Real, S: Storage>(
    bodies: &[Body<T>],
    gravity: &Vector3<T>,
    d: &mut RneaDerivativesData<T, S>,
    q: &[T],
    qd: &[T],
    qdd: &[T],
    dq: &mut [T],
    dv: &mut [T],
) {
    kinematics(bodies, d, q, qd);
    accelerations(bodies, gravity, d, qd, Some(qdd));
    partials(bodies, d, dq, dv);
}

/// The forward pass's part that does not depend on q̈, in the ground frame: ⁰X_i, the
/// axis J_i = ⁰X_i S_i, v_i = v_λ + J_i q̇_i, the inertia Y_i, its momentum h_i = Y_i v_i
/// and rate Ẏ_i = v_i ×* Y_i − Y_i v_i×, ∂v_i/∂q_i = v_λ × J_i and
/// ∂a_i/∂q̇_i = v_i × J_i + ∂v_i/∂q_i (v_λ = 0 at a root).
#[inline(always)]
fn kinematics<T: Real, S: Storage>(
    bodies: &[Body<T>],
    d: &mut RneaDerivativesData<T, S>,
    q: &[T],
    qd: &[T],
) {
    let o = d.o.as_mut();
    world_placements(bodies, q, o);
    let (axis, v, inertia) = (d.axis.as_mut(), d.v.as_mut(), d.inertia.as_mut());
    let (rate, momentum) = (d.inertia_rate.as_mut(), d.momentum.as_mut());
    let (dv_dq, da_dv) = (d.dv_dq.as_mut(), d.da_dv.as_mut());
    for (i, b) in bodies.iter().enumerate() {
        let j = world_axis(b.joint, &o[i]);
        axis[i] = j;
        let vp = b.parent.map_or(Motion::zero(), |p| v[p]);
        v[i] = vp + j * qd[i];
        inertia[i] = b.inertia.transformed(&o[i]);
        momentum[i] = inertia[i].apply(&v[i]);
        rate[i] = inertia[i].rate(&v[i]);
        dv_dq[i] = vp.cross(&j);
        da_dv[i] = v[i].cross(&j) + dv_dq[i];
    }
}

/// The forward pass's part that depends on q̈ (`None` for 0), in the ground frame:
/// a_i = a_λ + J_i q̈_i + v_i × J_i q̇_i (a = −g at the ground: gravity as a base
/// acceleration), f_i = Y_i a_i + v_i ×* h_i and ∂a_i/∂q_i = a_λ × J_i + v_λ × ∂v_i/∂q_i.
#[inline(always)]
fn accelerations<T: Real, S: Storage>(
    bodies: &[Body<T>],
    gravity: &Vector3<T>,
    d: &mut RneaDerivativesData<T, S>,
    qd: &[T],
    qdd: Option<&[T]>,
) {
    let (axis, v, inertia, momentum) = (
        d.axis.as_ref(),
        d.v.as_ref(),
        d.inertia.as_ref(),
        d.momentum.as_ref(),
    );
    let (a, f, dv_dq, da_dq) = (
        d.a.as_mut(),
        d.f.as_mut(),
        d.dv_dq.as_ref(),
        d.da_dq.as_mut(),
    );
    let a0 = Motion::new(Vector3::zeros(), -gravity);
    for (i, b) in bodies.iter().enumerate() {
        let j = axis[i];
        let (vp, ap) = match b.parent {
            Some(p) => (v[p], a[p]),
            None => (Motion::zero(), a0),
        };
        a[i] = ap + v[i].cross(&(j * qd[i]));
        if let Some(qdd) = qdd {
            a[i] += j * qdd[i];
        }
        f[i] = inertia[i].apply(&a[i]) + v[i].cross_force(&momentum[i]);
        da_dq[i] = ap.cross(&j) + vp.cross(&dv_dq[i]);
    }
}

/// τ_i = J_iᵀ F_i with F_i the force of subtree(i) (summed into `d.f`, leaves to root;
/// no transform, every force being in the ground frame).
#[inline(always)]
fn torques<T: Real, S: Storage>(
    bodies: &[Body<T>],
    d: &mut RneaDerivativesData<T, S>,
    tau: &mut [T],
) {
    let (axis, f) = (d.axis.as_ref(), d.f.as_mut());
    for i in (0..bodies.len()).rev() {
        tau[i] = axis[i].dot(&f[i]);
        if let Some(p) = bodies[i].parent {
            let fi = f[i];
            f[p] += fi;
        }
    }
}

/// The backward pass of Carpentier & Mansard (2018), Pinocchio's
/// `ComputeRNEADerivativesBackwardStep`, leaves to root with the composite inertia Y_i,
/// its rate Ẏ_i (plus the momentum term m ↦ m ×* h_i) and force F_i of subtree(i):
///
/// ∂F/∂q̈ (i) = Y_i J_i, ∂F/∂q (i) = Ẏ_i ∂v_i/∂q_i + Y_i ∂a_i/∂q_i,
/// ∂F/∂q̇ (i) = Ẏ_i J_i + Y_i ∂a_i/∂q̇_i; for k in subtree(i):
/// ∂τ_i/∂q_k = J_iᵀ ∂F/∂q (k), ∂τ_i/∂q̇_k = J_iᵀ ∂F/∂q̇ (k), and for k ≠ i
/// ∂τ_k/∂q_i = ∂F/∂q̈ (k)ᵀ ∂a_i/∂q_i + (Ẏ_kᵀ J_k)ᵀ ∂v_i/∂q_i,
/// ∂τ_k/∂q̇_i = ∂F/∂q̈ (k)ᵀ ∂a_i/∂q̇_i + (Ẏ_kᵀ J_k)ᵀ J_i; then ∂F/∂q (i) += J_i ×* F_i.
#[inline(always)]
fn partials<T: Real, S: Storage>(
    bodies: &[Body<T>],
    d: &mut RneaDerivativesData<T, S>,
    dq: &mut [T],
    dv: &mut [T],
) {
    let n = bodies.len();
    let axis = d.axis.as_ref();
    let (inertia, rate, momentum, f) = (
        d.inertia.as_mut(),
        d.inertia_rate.as_mut(),
        d.momentum.as_mut(),
        d.f.as_mut(),
    );
    let (dv_dq, da_dq, da_dv) = (d.dv_dq.as_ref(), d.da_dq.as_ref(), d.da_dv.as_ref());
    let (df_da, df_dq, df_dv, rate_t_axis) = (
        d.df_da.as_mut(),
        d.df_dq.as_mut(),
        d.df_dv.as_mut(),
        d.rate_t_axis.as_mut(),
    );
    let in_subtree = d.in_subtree.as_mut();
    dq.fill(T::zero());
    dv.fill(T::zero());
    for i in (0..n).rev() {
        let j = axis[i];
        let (y, h) = (&inertia[i], &momentum[i]);
        let dy = |m: &Motion<T>| rate[i].apply(m) + m.cross_force(h);
        df_da[i] = y.apply(&j);
        df_dq[i] = dy(&dv_dq[i]) + y.apply(&da_dq[i]);
        df_dv[i] = dy(&j) + y.apply(&da_dv[i]);
        // Ẏ_iᵀ J_i: the rate part is symmetric, the momentum part antisymmetric.
        rate_t_axis[i] = rate[i].apply(&j) - j.cross_force(h);
        in_subtree[i] = true;
        for k in i..n {
            if k > i {
                in_subtree[k] = bodies[k].parent.is_some_and(|p| p >= i && in_subtree[p]);
                if !in_subtree[k] {
                    continue;
                }
                dq[k + i * n] = da_dq[i].dot(&df_da[k]) + dv_dq[i].dot(&rate_t_axis[k]);
                dv[k + i * n] = da_dv[i].dot(&df_da[k]) + j.dot(&rate_t_axis[k]);
            }
            dq[i + k * n] = j.dot(&df_dq[k]);
            dv[i + k * n] = j.dot(&df_dv[k]);
        }
        df_dq[i] += j.cross_force(&f[i]);
        if let Some(p) = bodies[i].parent {
            let (yi, ri, hi, fi) = (inertia[i], rate[i], momentum[i], f[i]);
            inertia[p] += yi;
            rate[p] += ri;
            momentum[p] += hi;
            f[p] += fi;
        }
    }
}
