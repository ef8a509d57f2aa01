//! Rigid-body dynamics of serial manipulators and kinematic trees (Featherstone's
//! algorithms, Pinocchio's conventions and names).
//!
//! [`ChainDescription`] is the plain, run-time-sized description of an arm (what a URDF
//! file or a DH table gives, fixed joints already merged), checked by one validator
//! ([`validate`]). From it one model type, [`Chain<T, S>`], is built with its per-body
//! data on the stack ([`SerialChain<T, N>`], fixed N, allocation-free, `no_std`) or on the
//! heap ([`DynamicChain<T>`], N known at run time). Each algorithm is written once over
//! the model and a workspace (Pinocchio's `Model`/`Data` split):
//!
//! | quantity | fixed N (free function) | run-time N (method, with a [`Workspace`]) |
//! |---|---|---|
//! | τ = RNEA(q, q̇, q̈) | [`rnea`] | `DynamicChain::rnea` |
//! | nle = C q̇ + g | [`nonlinear_effects`] | `nonlinear_effects` |
//! | g(q) | [`generalized_gravity`] | `generalized_gravity` |
//! | M(q) | [`crba`] | `crba` |
//! | q̈ = ABA(q, q̇, τ) | [`aba`] | `aba` |
//! | C(q, q̇) | [`coriolis_matrix`] | `coriolis_matrix` |
//! | M(q)⁻¹ | [`inverse_mass_matrix`] | `inverse_mass_matrix` |
//! | joint placements | [`forward_kinematics`] | `forward_kinematics` |
//! | joint Jacobian | [`joint_jacobian`] | `joint_jacobian` |
//! | ∂τ/∂q, ∂τ/∂q̇ | [`rnea_derivatives`] | `rnea_derivatives` |
//! | ∂q̈/∂q, ∂q̈/∂q̇ | [`aba_derivatives`] | `aba_derivatives` |
//!
//! **Non-finite inputs.** Every run-time-N method, and the fallible fixed-N functions
//! ([`aba`], [`inverse_mass_matrix`], [`aba_derivatives`]), refuse a NaN or infinite
//! input with [`DynamicsError::NonFiniteInput`] (or `ModelError::NonFiniteInput`) naming
//! the argument and entry. The infallible fixed-N functions are total: a non-finite input
//! gives a non-finite output, at no cost to the hot path; the simulator stops a run on
//! it (`FailureKind::NonFinite`). A singular M(q) is one error kind everywhere, naming the
//! first pivot that is not > 0.
//!
//! [`dispatch`] runs fixed-size code (any controller composition) on a chain whose DOF is
//! known only at run time. Chains come from a description, a URDF file
//! ([`load_urdf_file`], feature `urdf`), a DH table ([`DhTable`]) or the article's arm
//! ([`SerialChain::two_link`]).

mod description;

mod aba;
mod builder;
mod chain;
mod coriolis;
mod crba;
mod derivatives;
mod dh;
#[cfg(feature = "std")]
mod dispatch;
mod error;
mod kinematics;
mod minverse;
mod rnea;
#[cfg(feature = "std")]
mod runtime;
pub mod spatial;
mod storage;
mod two_link;
mod validate;

pub use description::{
    BodyDescription, ChainDescription, Inertial, JointDynamics, JointLimits, JointType,
};
#[cfg(feature = "urdf")]
pub mod urdf;
#[cfg(feature = "urdf")]
mod urdf_bounds;
#[cfg(feature = "urdf")]
mod urdf_error;

#[cfg(feature = "urdf")]
pub use urdf::{expect_dof, load_urdf_file, load_urdf_str};
#[cfg(feature = "urdf")]
pub use urdf_bounds::{MAX_URDF_BYTES, MAX_URDF_DEPTH, MAX_URDF_ELEMENTS};
#[cfg(feature = "urdf")]
pub use urdf_error::UrdfError;

pub use aba::aba;
#[cfg(feature = "std")]
pub use chain::DynamicChain;
pub use chain::{Chain, SerialChain};
pub use coriolis::coriolis_matrix;
pub use crba::crba;
pub use derivatives::{aba_derivatives, rnea_derivatives};
pub use dh::{DhConvention, DhLink, DhTable};
#[cfg(feature = "std")]
pub use dispatch::{DofVisitor, MAX_DISPATCH_DOF, dispatch};
pub use error::DynamicsError;
pub use kinematics::{JacobianFrame, forward_kinematics, joint_jacobian};
pub use minverse::inverse_mass_matrix;
pub use rnea::{generalized_gravity, nonlinear_effects, rnea};
#[cfg(feature = "std")]
pub use runtime::Workspace;
#[cfg(feature = "std")]
pub use storage::Heap;
pub use storage::{Stack, Storage};
pub use two_link::two_link_description;
pub use validate::validate;
