//! M(q)⁻¹ directly, by an articulated-body recursion (no M formed, no factorisation).

use super::chain::{Body, SerialChain, world_axis, world_placements};
use super::error::{DynamicsError, check_finite};
use super::spatial::{ArticulatedInertia, Force, Motion, Transform};
use super::storage::Storage;
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// M⁻¹'s workspace, all in the ground frame: placements, joint axes J_i, articulated
/// inertias, U_i and 1/D_i, and per body one force and one acceleration for each column
/// of M⁻¹.
// The run-time path (std) is its only user.
#[cfg_attr(not(feature = "std"), allow(dead_code))]
pub(crate) struct MinverseData<T: Real, S: Storage> {
    pub(crate) o: S::Buf<Transform<T>>,
    pub(crate) axes: S::Buf<Motion<T>>,
    pub(crate) ia: S::Buf<ArticulatedInertia<T>>,
    pub(crate) u_axis: S::Buf<Force<T>>,
    pub(crate) inv_d: S::Buf<T>,
    /// F_i(k) at `i * n + k`.
    pub(crate) f: S::Square<Force<T>>,
    /// P_i(k) at `i * n + k`.
    pub(crate) p: S::Square<Motion<T>>,
}

#[cfg_attr(not(feature = "std"), allow(dead_code))]
impl<T: Real, S: Storage> MinverseData<T, S> {
    #[inline(always)]
    pub(crate) fn new(n: usize) -> Self {
        Self {
            o: S::buf(n, Transform::identity()),
            axes: S::buf(n, Motion::zero()),
            ia: S::buf(n, ArticulatedInertia::zero()),
            u_axis: S::buf(n, Force::zero()),
            inv_d: S::buf(n, T::zero()),
            f: S::square(n, Force::zero()),
            p: S::square(n, Motion::zero()),
        }
    }

    /// The buffers, lent.
    #[inline(always)]
    pub(crate) fn bufs(&mut self) -> MinverseBufs<'_, T> {
        MinverseBufs {
            o: self.o.as_mut(),
            axes: self.axes.as_mut(),
            ia: self.ia.as_mut(),
            u_axis: self.u_axis.as_mut(),
            inv_d: self.inv_d.as_mut(),
            f: self.f.as_mut(),
            p: self.p.as_mut(),
        }
    }
}

/// The inverse of the joint-space inertia matrix, M(q)⁻¹ (N×N, symmetric, armature
/// included), without forming M: ABA (Featherstone, *Rigid Body Dynamics Algorithms*
/// (2008), Table 7.1) run on the unit torques τ = e_k for all k at once, with q̇ = 0 and
/// no gravity — Carpentier, "Analytical inverse of the joint space inertia matrix"
/// (2018), Pinocchio's `computeMinverse`. As in Pinocchio, everything is in the ground
/// frame (J_i = ⁰X_i S_i the joint axes, I_i the body inertias there), so articulated
/// inertias and forces add up without transforms:
///
/// 1. leaves to root: Iᴬ_i = I_i + Σ_children Iᵃ_c, U_i = Iᴬ_i J_i,
///    D_i = J_iᵀ U_i + J_i (armature), Iᵃ_i = Iᴬ_i − U_i U_iᵀ / D_i; and for every
///    column k ≥ i (F_i(k) the bias force of unit torque k on subtree i):
///    (M⁻¹)_ik ← w_ik = (δ_ik − J_iᵀ F_i(k)) / D_i, F_λ(k) += F_i(k) + U_i w_ik;
/// 2. root to leaves: (M⁻¹)_ik = w_ik − U_iᵀ P_λ(k) / D_i, P_i(k) = P_λ(k) + J_i (M⁻¹)_ik.
///
/// Only k ≥ i is computed (the rest by symmetry); O(N²).
///
/// Input: `q` (dim N). Output: M⁻¹, N×N. No allocation.
///
/// # Errors
/// [`DynamicsError::NonFiniteInput`] for a NaN or infinite `q`;
/// [`DynamicsError::SingularMassMatrix`] when some D_i is not > 0 (M not positive
/// definite).
pub fn inverse_mass_matrix<T: Real, const N: usize>(
    chain: &SerialChain<T, N>,
    q: &SVector<T, N>,
) -> Result<SMatrix<T, N, N>, DynamicsError> {
    check_finite(&[("q", q.as_slice())])?;
    let mut m = SMatrix::<T, N, N>::zeros();
    with_stack_bufs::<T, N, _>(|bufs| {
        minverse_core(chain.bodies(), bufs, q.as_slice(), m.as_mut_slice())
    })?;
    Ok(m)
}

/// M⁻¹ into the column-major `minv`.
#[cfg_attr(not(feature = "std"), allow(dead_code))]
#[inline]
pub(crate) fn minverse_into<T: Real, S: Storage>(
    bodies: &[Body<T>],
    d: &mut MinverseData<T, S>,
    q: &[T],
    minv: &mut [T],
) -> Result<(), DynamicsError> {
    minverse_core(bodies, d.bufs(), q, minv)
}

/// [`MinverseData`]'s buffers, borrowed: the fixed path lends it locals of its own frame
/// (no workspace struct to build and move), the run-time path its `Workspace`.
pub(crate) struct MinverseBufs<'a, T: Real> {
    pub(crate) o: &'a mut [Transform<T>],
    pub(crate) axes: &'a mut [Motion<T>],
    pub(crate) ia: &'a mut [ArticulatedInertia<T>],
    pub(crate) u_axis: &'a mut [Force<T>],
    pub(crate) inv_d: &'a mut [T],
    pub(crate) f: &'a mut [Force<T>],
    pub(crate) p: &'a mut [Motion<T>],
}

/// Runs `f` on [`MinverseBufs`] lent from arrays local to this call: the fixed path's
/// workspace, built where it is used (a workspace struct returned by value is built and
/// then copied, ~7 KB for the Panda's N × N force and motion buffers).
#[inline(always)]
pub(crate) fn with_stack_bufs<T: Real, const N: usize, R>(
    f: impl FnOnce(MinverseBufs<'_, T>) -> R,
) -> R {
    let mut o = [Transform::identity(); N];
    let mut axes = [Motion::zero(); N];
    let mut ia = [ArticulatedInertia::zero(); N];
    let mut u_axis = [Force::zero(); N];
    let mut inv_d = [T::zero(); N];
    let mut fc = [[Force::zero(); N]; N];
    let mut pc = [[Motion::zero(); N]; N];
    f(MinverseBufs {
        o: &mut o,
        axes: &mut axes,
        ia: &mut ia,
        u_axis: &mut u_axis,
        inv_d: &mut inv_d,
        f: fc.as_flattened_mut(),
        p: pc.as_flattened_mut(),
    })
}

/// M⁻¹ into the column-major `minv`, on borrowed buffers.
#[inline(always)]
pub(crate) fn minverse_core<T: Real>(
    bodies: &[Body<T>],
    d: MinverseBufs<'_, T>,
    q: &[T],
    minv: &mut [T],
) -> Result<(), DynamicsError> {
    let n = bodies.len();
    let MinverseBufs {
        o,
        axes,
        ia,
        u_axis,
        inv_d,
        f: fc,
        p: pc,
    } = d;
    world_placements(bodies, q, o);
    for i in 0..n {
        let b = &bodies[i];
        axes[i] = world_axis(b.joint, &o[i]);
        ia[i] = ArticulatedInertia::from_rigid(&b.inertia.transformed(&o[i]));
    }
    minverse_solve(bodies, axes, ia, u_axis, inv_d, fc, pc, minv)
}

/// The two sweeps of [`inverse_mass_matrix`] from the ground-frame joint axes `axes` and
/// body inertias `ia` (overwritten by the articulated inertias), for a caller that has
/// them already (the ABA derivatives).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn minverse_solve<T: Real>(
    bodies: &[Body<T>],
    axes: &[Motion<T>],
    ia: &mut [ArticulatedInertia<T>],
    u_axis: &mut [Force<T>],
    inv_d: &mut [T],
    fc: &mut [Force<T>],
    pc: &mut [Motion<T>],
    minv: &mut [T],
) -> Result<(), DynamicsError> {
    let n = bodies.len();
    for i in 0..n {
        fc[i * n + i..(i + 1) * n].fill(Force::zero());
    }
    for i in (0..n).rev() {
        let b = &bodies[i];
        u_axis[i] = ia[i].apply(&axes[i]);
        let dii = axes[i].dot(&u_axis[i]) + b.armature;
        // `!(d > 0)` also rejects NaN.
        if !(dii > T::zero() && dii.is_finite()) {
            return Err(DynamicsError::SingularMassMatrix { joint: i });
        }
        inv_d[i] = T::one() / dii;
        let (ji, ui, inv) = (axes[i], u_axis[i], inv_d[i]);
        match b.parent {
            Some(p) => {
                let mut ia_a = ia[i];
                ia_a.sub_rank_one(&ui, inv);
                ia[p] += ia_a;
                let (fi, fp) = pair(fc, n, i, p);
                for k in i..n {
                    let delta = if k == i { T::one() } else { T::zero() };
                    let w = (delta - ji.dot(&fi[k])) * inv;
                    minv[i + k * n] = w;
                    fp[k] += fi[k] + ui * w;
                }
            }
            None => {
                let fi = &fc[i * n..(i + 1) * n];
                for k in i..n {
                    let delta = if k == i { T::one() } else { T::zero() };
                    minv[i + k * n] = (delta - ji.dot(&fi[k])) * inv;
                }
            }
        }
    }
    for i in 0..n {
        let (ji, ui, inv) = (axes[i], u_axis[i], inv_d[i]);
        match bodies[i].parent {
            Some(p) => {
                let (pi, pp) = pair(pc, n, i, p);
                for k in i..n {
                    let a = pp[k];
                    let w = minv[i + k * n] - a.dot(&ui) * inv;
                    minv[i + k * n] = w;
                    minv[k + i * n] = w;
                    pi[k] = a + ji * w;
                }
            }
            None => {
                let pi = &mut pc[i * n..(i + 1) * n];
                for k in i..n {
                    let w = minv[i + k * n];
                    minv[k + i * n] = w;
                    pi[k] = ji * w;
                }
            }
        }
    }
    Ok(())
}

/// Rows i and p (p < i) of an n-column row-major buffer, both mutable.
#[inline(always)]
fn pair<E>(rows: &mut [E], n: usize, i: usize, p: usize) -> (&mut [E], &mut [E]) {
    debug_assert!(p < i);
    let (head, tail) = rows.split_at_mut(i * n);
    (&mut tail[..n], &mut head[p * n..(p + 1) * n])
}
