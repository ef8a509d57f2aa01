//! Typed errors of the rigid-body dynamics: a [`ChainDescription`](super::ChainDescription)
//! or a DH table that cannot be turned into a chain.

use alloc::string::String;
use thiserror::Error;

/// [`DynamicsError::NonFiniteInput`] for the first NaN or infinite entry of the named
/// arguments.
pub(crate) fn check_finite<T: crate::scalar::Real>(
    args: &[(&'static str, &[T])],
) -> Result<(), DynamicsError> {
    for &(argument, x) in args {
        if let Some(index) = crate::error::first_non_finite(x) {
            return Err(DynamicsError::NonFiniteInput { argument, index });
        }
    }
    Ok(())
}

/// A description of an arm that fails validation.
///
/// `body` is the index in [`ChainDescription::bodies`](super::ChainDescription::bodies)
/// (or the row of a DH table) and `name` the joint's name, so the message points at the
/// offending entry.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// The description has no moving body.
    #[error("the description has no moving body")]
    Empty,

    /// Joint limits that are NaN, inverted (lower > upper) or not positive.
    #[error("body {body} (`{name}`): {what}")]
    InvalidLimits {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// What is wrong.
        what: &'static str,
    },

    /// An argument of a run-time-DOF algorithm whose length is not the chain's DOF.
    #[error("`{argument}` has {found} entries, the chain has {expected} degrees of freedom")]
    DimensionMismatch {
        /// The argument, e.g. `q`.
        argument: &'static str,
        /// The chain's DOF.
        expected: usize,
        /// The length given.
        found: usize,
    },

    /// A workspace made for a chain of another DOF.
    #[error("the workspace is sized for {found} degrees of freedom, the chain has {expected}")]
    WorkspaceMismatch {
        /// The chain's DOF.
        expected: usize,
        /// The workspace's.
        found: usize,
    },

    /// A joint index beyond the chain's bodies.
    #[error("joint index {index} is out of range (the chain has {dof} joints)")]
    JointOutOfRange {
        /// The index given.
        index: usize,
        /// The chain's DOF.
        dof: usize,
    },

    /// M(q) is not positive definite (an articulated-body pivot D_i ≤ 0 or not finite),
    /// e.g. a massless, armature-free leaf body.
    #[error("the mass matrix is singular (the articulated-body pivot D_{joint} is not > 0)")]
    SingularMassMatrix {
        /// The joint whose pivot D_i failed (0-based).
        joint: usize,
    },

    /// An input of an algorithm is NaN or infinite.
    #[error("`{argument}`[{index}] is not finite")]
    NonFiniteInput {
        /// The argument, e.g. `q`.
        argument: &'static str,
        /// The first non-finite entry.
        index: usize,
    },

    /// A DOF beyond what [`dispatch`](super::dispatch) instantiates.
    #[error("the chain has {dof} degrees of freedom; the fixed-size dispatch covers 1..={max}")]
    UnsupportedDof {
        /// The chain's DOF.
        dof: usize,
        /// The largest DOF the dispatch instantiates.
        max: usize,
    },

    /// The description has a different number of moving bodies than the chain's `N`.
    #[error("the chain has N = {expected} joints but the description has {found} moving bodies")]
    DofMismatch {
        /// `N` of the requested `SerialChain<T, N>`.
        expected: usize,
        /// Number of bodies in the description.
        found: usize,
    },

    /// A parent index that is not an earlier body (bodies must be listed parents first).
    #[error(
        "body {body} (`{name}`): parent index {parent} is not an earlier body \
         (parents must come before their children: expected an index in 0..{body} or none)"
    )]
    InvalidParent {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// The parent index given.
        parent: usize,
    },

    /// A number of a body that is NaN or infinite.
    #[error("body {body} (`{name}`): `{field}` is not finite")]
    NonFinite {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// The offending field, e.g. `com`, `placement_rotation`.
        field: &'static str,
    },

    /// The chain's gravity vector is NaN or infinite.
    #[error("gravity {gravity:?} is not finite")]
    NonFiniteGravity {
        /// The gravity given (m/s²).
        gravity: [f64; 3],
    },

    /// A joint axis whose norm is not 1 (or that is zero).
    #[error("body {body} (`{name}`): joint axis has norm {norm}, must be a unit vector")]
    NonUnitAxis {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// ‖axis‖.
        norm: f64,
    },

    /// A placement rotation that is not a proper rotation (RᵀR = 1, det R = +1).
    #[error(
        "body {body} (`{name}`): placement rotation is not a rotation matrix \
         (max |RᵀR − 1| = {orthogonality_error:e}, det = {determinant})"
    )]
    InvalidRotation {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// max |RᵀR − 1| over the entries.
        orthogonality_error: f64,
        /// det R.
        determinant: f64,
    },

    /// A negative mass.
    #[error("body {body} (`{name}`): mass {mass} kg is negative")]
    NegativeMass {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// The mass given.
        mass: f64,
    },

    /// A rotational inertia that is not symmetric.
    #[error(
        "body {body} (`{name}`): inertia about the COM is not symmetric \
         (max |I − Iᵀ| = {asymmetry:e})"
    )]
    AsymmetricInertia {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// max |I_ij − I_ji|.
        asymmetry: f64,
    },

    /// A rotational inertia with a negative eigenvalue.
    #[error(
        "body {body} (`{name}`): inertia about the COM is not positive semi-definite \
         (smallest eigenvalue {min_eigenvalue:e} kg·m²)"
    )]
    InertiaNotPositiveSemidefinite {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// The smallest eigenvalue.
        min_eigenvalue: f64,
    },

    /// A negative armature, damping or friction coefficient.
    #[error("body {body} (`{name}`): `{parameter}` = {value} is negative")]
    NegativeJointParameter {
        /// Index of the body.
        body: usize,
        /// Joint name.
        name: String,
        /// `armature`, `damping` or `friction`.
        parameter: &'static str,
        /// The value given.
        value: f64,
    },
}
