//! Joint-space state x = (x1, x2) = (q, q̇) of Eq. (4) and the tracking errors of Eq. (5).

use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// The manipulator's state x = [x1, x2]ᵀ with x1 = q, x2 = q̇ (Eq. 4 of the paper).
///
/// Kept as two vectors rather than one of size 2N, which stable Rust cannot express
/// for a generic `N`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct JointState<T: Real, const N: usize> {
    /// Joint positions q (rad or m), dim N.
    pub q: SVector<T, N>,
    /// Joint velocities q̇, dim N.
    pub qd: SVector<T, N>,
}

impl<T: Real, const N: usize> JointState<T, N> {
    /// A state from positions and velocities.
    pub fn new(q: SVector<T, N>, qd: SVector<T, N>) -> Self {
        Self { q, qd }
    }

    /// `true` when every entry is finite.
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qd.iter()).all(|x| x.is_finite())
    }
}

/// A desired trajectory sample: x1d = q_d, x2d = q̇_d and its derivative q̈_d = ẋ2d.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct DesiredState<T: Real, const N: usize> {
    /// Desired positions x1d = q_d.
    pub q: SVector<T, N>,
    /// Desired velocities x2d = q̇_d.
    pub qd: SVector<T, N>,
    /// Desired accelerations ẋ2d = q̈_d (used by u_eq, Eq. 20).
    pub qdd: SVector<T, N>,
}

/// Tracking errors of Eq. (5): e1 = x1 − x1d, e2 = x2 − x2d = ė1.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TrackingError<T: Real, const N: usize> {
    /// Position error e1 = q − q_d.
    pub e1: SVector<T, N>,
    /// Velocity error e2 = q̇ − q̇_d.
    pub e2: SVector<T, N>,
}

impl<T: Real, const N: usize> TrackingError<T, N> {
    /// Eq. (5) of the paper.
    pub fn new(x: &JointState<T, N>, xd: &DesiredState<T, N>) -> Self {
        Self {
            e1: x.q - xd.q,
            e2: x.qd - xd.qd,
        }
    }
}

/// A continuous state an integrator can advance (Drake's `ContinuousState`): y + h·ẏ,
/// its zero, and its scalar components for error norms, finite checks and recording.
///
/// Implemented for `()` (a stateless component), every `SMatrix` (so `SVector`),
/// [`JointState`] and tuples of up to four such states, so a composed controller's state
/// is the tuple of its parts' states and the simulator integrates it without allocating.
/// The rate of a state has the same type as the state.
pub trait OdeState<T: Real>: Copy {
    /// The zero element: the rate of a state that does not move, and the state of a
    /// component that starts from rest.
    fn zero() -> Self;

    /// `self + h · d`.
    fn axpy(&self, h: T, d: &Self) -> Self;

    /// The state's scalar components, in a fixed order.
    fn values(&self) -> impl Iterator<Item = T> + '_;

    /// Reads a state from its components in the order of [`values`](Self::values);
    /// `None` if `values` ends early.
    fn from_values(values: &mut impl Iterator<Item = T>) -> Option<Self>;

    /// `true` when every component is finite.
    fn is_finite(&self) -> bool {
        self.values().all(|v| v.is_finite())
    }

    /// The number of scalar components.
    fn dimension(&self) -> usize {
        self.values().count()
    }

    /// The largest |component| (0 for no components), NaN if any component is NaN: the
    /// simulator's divergence test. Composite states override it to avoid chained
    /// iterators in the inner loop.
    fn max_abs(&self) -> T {
        self.values().fold(T::zero(), |m, v| nan_max(m, v.abs()))
    }
}

/// max(a, b) that propagates NaN from either argument (NaN: the one value not comparable with itself).
#[inline]
pub fn nan_max<T: Real>(a: T, b: T) -> T {
    if a.partial_cmp(&a).is_none() || a > b {
        a
    } else {
        b
    }
}

impl<T: Real> OdeState<T> for () {
    fn zero() -> Self {}
    fn axpy(&self, _: T, _: &Self) -> Self {}
    fn values(&self) -> impl Iterator<Item = T> + '_ {
        core::iter::empty()
    }
    fn from_values(_: &mut impl Iterator<Item = T>) -> Option<Self> {
        Some(())
    }
    fn max_abs(&self) -> T {
        T::zero()
    }
}

impl<T: Real, const R: usize, const C: usize> OdeState<T> for SMatrix<T, R, C> {
    fn zero() -> Self {
        Self::zeros()
    }
    fn axpy(&self, h: T, d: &Self) -> Self {
        self + d * h
    }
    fn values(&self) -> impl Iterator<Item = T> + '_ {
        self.iter().copied()
    }
    fn from_values(values: &mut impl Iterator<Item = T>) -> Option<Self> {
        let mut m = Self::zeros();
        for x in m.iter_mut() {
            *x = values.next()?;
        }
        Some(m)
    }
}

impl<T: Real, const N: usize> OdeState<T> for JointState<T, N> {
    fn zero() -> Self {
        Self::new(SVector::zeros(), SVector::zeros())
    }
    fn axpy(&self, h: T, d: &Self) -> Self {
        Self {
            q: self.q + d.q * h,
            qd: self.qd + d.qd * h,
        }
    }
    fn values(&self) -> impl Iterator<Item = T> + '_ {
        self.q.iter().chain(self.qd.iter()).copied()
    }
    fn from_values(values: &mut impl Iterator<Item = T>) -> Option<Self> {
        Some(Self::new(
            OdeState::from_values(values)?,
            OdeState::from_values(values)?,
        ))
    }
    fn max_abs(&self) -> T {
        nan_max(self.q.max_abs(), self.qd.max_abs())
    }
}

macro_rules! tuple_state {
    ($($name:ident . $idx:tt),+) => {
        impl<T: Real, $($name: OdeState<T>),+> OdeState<T> for ($($name,)+) {
            fn zero() -> Self {
                ($($name::zero(),)+)
            }
            fn axpy(&self, h: T, d: &Self) -> Self {
                ($(self.$idx.axpy(h, &d.$idx),)+)
            }
            fn values(&self) -> impl Iterator<Item = T> + '_ {
                let it = core::iter::empty();
                $(let it = it.chain(self.$idx.values());)+
                it
            }
            fn from_values(values: &mut impl Iterator<Item = T>) -> Option<Self> {
                Some(($($name::from_values(values)?,)+))
            }
            fn max_abs(&self) -> T {
                let m = T::zero();
                $(let m = nan_max(m, self.$idx.max_abs());)+
                m
            }
        }
    };
}

tuple_state!(A.0);
tuple_state!(A.0, B.1);
tuple_state!(A.0, B.1, C.2);
tuple_state!(A.0, B.1, C.2, D.3);

/// A fixed-capacity state that holds any component state of at most `N·K` components:
/// the state of the run-time-choice enums (`AnyReachingLaw`, `AnyObserver`, …), whose
/// variants have states of different types. Unused entries stay zero.
pub type PackedState<T, const N: usize, const K: usize> = SMatrix<T, N, K>;

/// Writes `state` into a [`PackedState`] (column-major, unused entries zero).
///
/// Returns `None` when the state has more than `N·K` components (the enums' tests check
/// that every variant fits).
pub fn pack<T: Real, S: OdeState<T>, const N: usize, const K: usize>(
    state: &S,
) -> Option<PackedState<T, N, K>> {
    let mut m = PackedState::<T, N, K>::zeros();
    let mut slots = m.iter_mut();
    for v in state.values() {
        *slots.next()? = v;
    }
    Some(m)
}

/// Reads a component state back from a [`PackedState`] written by [`pack`].
pub fn unpack<T: Real, S: OdeState<T>, const N: usize, const K: usize>(
    packed: &PackedState<T, N, K>,
) -> Option<S> {
    S::from_values(&mut packed.iter().copied())
}

/// [`pack`] for the crate's own enums, whose variants' states fit by construction
/// (`tests/any_states.rs` checks every variant).
pub(crate) fn packed<T: Real, S: OdeState<T>, const N: usize, const K: usize>(
    state: &S,
) -> PackedState<T, N, K> {
    pack(state).expect("a variant's state fits its enum's packed capacity")
}

/// [`unpack`] for the crate's own enums (see [`packed`]).
pub(crate) fn unpacked<T: Real, S: OdeState<T>, const N: usize, const K: usize>(
    state: &PackedState<T, N, K>,
) -> S {
    unpack(state).expect("a packed state holds at least its variant's components")
}

#[cfg(test)]
mod tests {
    use super::JointState;
    use nalgebra::Vector2;

    #[test]
    fn a_joint_state_is_finite_when_every_position_and_velocity_is() {
        let finite = JointState::new(Vector2::new(1.0, -2.0), Vector2::new(0.0, 3.0));
        assert!(finite.is_finite());
        for bad in [f64::NAN, f64::INFINITY] {
            let mut x = finite;
            x.q[1] = bad;
            assert!(!x.is_finite(), "q = {}", x.q);
            let mut x = finite;
            x.qd[0] = bad;
            assert!(!x.is_finite(), "q̇ = {}", x.qd);
        }
    }
}
