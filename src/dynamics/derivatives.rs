//! Analytic derivatives of RNEA (∂τ/∂q, ∂τ/∂q̇) and of ABA (∂q̈/∂q, ∂q̈/∂q̇).

use super::chain::{Body, SerialChain};
use super::error::{DynamicsError, check_finite};
use super::minverse::{MinverseBufs, minverse_core, with_stack_bufs};
use super::rnea::{RneaData, rnea_into};
use super::spatial::{Force, Motion};
use super::storage::{Stack, Storage};
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector, Vector3};

/// The RNEA derivatives' workspace: RNEA's own, the bodies' momenta, and per body the
/// derivatives of v, a and f along the current joint coordinate.
pub(crate) struct RneaDerivativesData<T: Real, S: Storage> {
    pub(crate) rnea: RneaData<T, S>,
    pub(crate) tau: S::Buf<T>,
    pub(crate) h: S::Buf<Force<T>>,
    pub(crate) dv_q: S::Buf<Motion<T>>,
    pub(crate) da_q: S::Buf<Motion<T>>,
    pub(crate) df_q: S::Buf<Force<T>>,
    pub(crate) dv_v: S::Buf<Motion<T>>,
    pub(crate) da_v: S::Buf<Motion<T>>,
    pub(crate) df_v: S::Buf<Force<T>>,
    pub(crate) in_subtree: S::Buf<bool>,
}

impl<T: Real, S: Storage> RneaDerivativesData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        Self {
            rnea: RneaData::new(n),
            tau: S::buf(n, T::zero()),
            h: S::buf(n, Force::zero()),
            dv_q: S::buf(n, Motion::zero()),
            da_q: S::buf(n, Motion::zero()),
            df_q: S::buf(n, Force::zero()),
            dv_v: S::buf(n, Motion::zero()),
            da_v: S::buf(n, Motion::zero()),
            df_v: S::buf(n, Force::zero()),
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
/// τ = RNEA(q, q̇, q̈) (∂τ/∂q̈ = M(q), see [`crba`](super::crba)), analytic: Pinocchio's
/// `computeRNEADerivatives` (Carpentier & Mansard, "Analytical derivatives of rigid body
/// dynamics algorithms", RSS 2018) computes the same matrices.
///
/// Here the derivatives are propagated through the body-frame recursion of
/// Featherstone's Table 5.1 (forward-mode chain rule, exact up to rounding), one joint
/// coordinate j at a time. With ∂(ⁱX_λ m)/∂q_i = (ⁱX_λ m) × S_i and
/// ∂(^λX_i* f)/∂q_i = ^λX_i* (S_i ×* f), for every body i in the subtree of j:
///
/// - ∂v_i = ⁱX_λ ∂v_λ + δ_ij (ⁱX_λ v_λ) × S_i along q_j, ⁱX_λ ∂v_λ + δ_ij S_i along q̇_j;
/// - ∂a_i = ⁱX_λ ∂a_λ + ∂v_i × S_i q̇_i + δ_ij (ⁱX_λ a_λ) × S_i along q_j
///   (+ δ_ij v_i × S_i instead of the last term along q̇_j);
/// - ∂f_i = I_i ∂a_i + ∂v_i ×* I_i v_i + v_i ×* I_i ∂v_i;
///
/// then leaves to root ∂F_λ += ^λX_i* ∂F_i (+ δ_ij ^λX_i* (S_i ×* F_i) along q_j) up to
/// the root, and ∂τ_i = S_iᵀ ∂F_i. O(N²) (a serial chain: N(N+1)/2 body steps).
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
/// with M⁻¹ by [`inverse_mass_matrix`](super::inverse_mass_matrix), q̈ = M⁻¹ (τ − nle(q, q̇)) (the ABA result, by
/// one RNEA and a product since M⁻¹ is at hand) and ∂τ by [`rnea_derivatives`].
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
    // q̈ = M⁻¹ (τ − nle): one RNEA and a product instead of a separate ABA, as M⁻¹ is
    // needed anyway.
    minverse_core(bodies, minverse, q, out.minv)?;
    let nle = d.nle.as_mut();
    rnea_into(bodies, gravity, &mut d.rnea.rnea, q, qd, None, nle);
    for (r, &t) in nle.iter_mut().zip(tau) {
        *r = t - *r;
    }
    out.ddq.fill(T::zero());
    for (k, &b) in nle.iter().enumerate() {
        for (o, &m) in out.ddq.iter_mut().zip(&out.minv[k * n..(k + 1) * n]) {
            *o += m * b;
        }
    }
    rnea_derivatives_into(
        bodies,
        gravity,
        &mut d.rnea,
        q,
        qd,
        out.ddq,
        out.dtau_dq,
        out.dtau_dv,
    );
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

/// RNEA derivatives into the column-major `dq`, `dv`.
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
    let n = bodies.len();
    rnea_into(
        bodies,
        gravity,
        &mut d.rnea,
        q,
        qd,
        Some(qdd),
        d.tau.as_mut(),
    );
    let (x, v, a, f) = (
        d.rnea.x.as_ref(),
        d.rnea.v.as_ref(),
        d.rnea.a.as_ref(),
        d.rnea.f.as_ref(),
    );
    let h = d.h.as_mut();
    for i in 0..n {
        h[i] = bodies[i].inertia.apply(&v[i]);
    }
    let (dv_q, da_q, df_q) = (d.dv_q.as_mut(), d.da_q.as_mut(), d.df_q.as_mut());
    let (dv_v, da_v, df_v) = (d.dv_v.as_mut(), d.da_v.as_mut(), d.df_v.as_mut());
    let in_subtree = d.in_subtree.as_mut();
    let a0 = Motion::new(Vector3::zeros(), -gravity);
    dq.fill(T::zero());
    dv.fill(T::zero());
    let one = T::one();
    for j in 0..n {
        for i in j..n {
            let b = &bodies[i];
            in_subtree[i] = i == j || b.parent.is_some_and(|p| p >= j && in_subtree[p]);
            if !in_subtree[i] {
                continue;
            }
            let (pv_q, pa_q, pv_v, pa_v) = match b.parent {
                Some(p) if i != j => (
                    x[i].inv_act_motion(&dv_q[p]),
                    x[i].inv_act_motion(&da_q[p]),
                    x[i].inv_act_motion(&dv_v[p]),
                    x[i].inv_act_motion(&da_v[p]),
                ),
                _ => {
                    let (vp, ap) = match b.parent {
                        Some(p) => (x[i].inv_act_motion(&v[p]), x[i].inv_act_motion(&a[p])),
                        None => (Motion::zero(), x[i].inv_act_motion(&a0)),
                    };
                    (
                        b.cross_axis(&vp, one),
                        b.cross_axis(&ap, one),
                        b.axis_motion(one),
                        b.cross_axis(&v[i], one),
                    )
                }
            };
            dv_q[i] = pv_q;
            da_q[i] = pa_q + b.cross_axis(&dv_q[i], qd[i]);
            dv_v[i] = pv_v;
            da_v[i] = pa_v + b.cross_axis(&dv_v[i], qd[i]);
            let inertia = &b.inertia;
            df_q[i] = inertia.apply(&da_q[i])
                + dv_q[i].cross_force(&h[i])
                + v[i].cross_force(&inertia.apply(&dv_q[i]));
            df_v[i] = inertia.apply(&da_v[i])
                + dv_v[i].cross_force(&h[i])
                + v[i].cross_force(&inertia.apply(&dv_v[i]));
        }
        for i in (j + 1..n).rev() {
            if !in_subtree[i] {
                continue;
            }
            let b = &bodies[i];
            dq[i + j * n] = b.project(&df_q[i]);
            dv[i + j * n] = b.project(&df_v[i]);
            let p = b
                .parent
                .expect("a body of j's subtree other than j has a parent");
            let (fq, fv) = (x[i].act_force(&df_q[i]), x[i].act_force(&df_v[i]));
            df_q[p] += fq;
            df_v[p] += fv;
        }
        let b = &bodies[j];
        dq[j + j * n] = b.project(&df_q[j]);
        dv[j + j * n] = b.project(&df_v[j]);
        if b.parent.is_some() {
            let mut carry_q = x[j].act_force(&(df_q[j] + b.axis_motion(one).cross_force(&f[j])));
            let mut carry_v = x[j].act_force(&df_v[j]);
            let mut k = b.parent;
            while let Some(i) = k {
                let bi = &bodies[i];
                dq[i + j * n] = bi.project(&carry_q);
                dv[i + j * n] = bi.project(&carry_v);
                if bi.parent.is_some() {
                    carry_q = x[i].act_force(&carry_q);
                    carry_v = x[i].act_force(&carry_v);
                }
                k = bi.parent;
            }
        }
    }
}
