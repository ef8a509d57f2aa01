//! Typed errors of the URDF loader ([`load_urdf_file`](super::load_urdf_file),
//! [`load_urdf_str`](super::load_urdf_str), [`expect_dof`](super::expect_dof)).

use thiserror::Error;

/// A URDF file that cannot be turned into a [`ChainDescription`](super::ChainDescription).
///
/// Every variant names the file (`file`: the path, or the name given to
/// [`load_urdf_str`](super::load_urdf_str)) and the joint or link at fault.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{file}: cannot read the file: {source}")]
    Io {
        /// The file.
        file: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// Not well-formed XML, or not a URDF robot (urdf-rs's message).
    #[error("{file}: malformed URDF: {message}")]
    Parse {
        /// The file.
        file: String,
        /// urdf-rs's description of the problem.
        message: String,
    },
    /// A joint type this loader does not model (`floating`, `planar`, `spherical`).
    #[error(
        "{file}: joint `{joint}` has type `{kind}`, which is not supported \
         (only revolute, continuous, prismatic and fixed joints are)"
    )]
    UnsupportedJoint {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
        /// Its URDF type.
        kind: &'static str,
    },
    /// A joint type that URDF does not define (e.g. `hinge`).
    #[error("{file}: joint `{joint}` has unknown type `{kind}`")]
    UnknownJointType {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
        /// The type as written.
        kind: String,
    },
    /// A revolute or prismatic joint whose `<axis xyz>` is the zero vector.
    #[error("{file}: joint `{joint}` has a zero axis; it cannot be normalised")]
    ZeroAxis {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
    },
    /// A number that is NaN or infinite (origins, axes, masses, inertias).
    #[error("{file}: {element} contains a value that is not finite")]
    NonFinite {
        /// The file.
        file: String,
        /// Where, e.g. "origin of joint `j1`".
        element: String,
    },
    /// A link's inertial is not physical.
    #[error("{file}: inertial of link `{link}` is invalid: {reason}")]
    InvalidInertial {
        /// The file.
        file: String,
        /// The link.
        link: String,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A moving link with no `<inertial>` (or a zero one) and nothing with mass or
    /// inertia below it: M(q) would have a zero row and column.
    ///
    /// Pinocchio reads a missing inertial as zero mass; that is accepted here too as
    /// long as the joint still moves something (a massless intermediate link of a
    /// wrist is fine). A URDF cannot carry an armature, so an armature-only joint has
    /// to be built from a [`ChainDescription`](super::ChainDescription) directly.
    #[error(
        "{file}: moving link `{link}` (joint `{joint}`) has no inertial (or a zero one) \
         and no mass or inertia hangs below it, so the mass matrix would be singular"
    )]
    MissingInertial {
        /// The file.
        file: String,
        /// The link without mass.
        link: String,
        /// The joint that moves it.
        joint: String,
    },
    /// A joint names a link that the file does not define.
    #[error("{file}: joint `{joint}` refers to link `{link}`, which is not defined")]
    UnknownLink {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
        /// The missing link.
        link: String,
    },
    /// Two `<link>` elements with the same name.
    #[error("{file}: link `{link}` is defined twice")]
    DuplicateLink {
        /// The file.
        file: String,
        /// The link.
        link: String,
    },
    /// Two `<joint>` elements with the same name.
    #[error("{file}: joint `{joint}` is defined twice")]
    DuplicateJoint {
        /// The file.
        file: String,
        /// The joint.
        joint: String,
    },
    /// A link that is the child of two joints (a closed chain).
    #[error("{file}: link `{link}` has two parents (joints `{first}` and `{second}`)")]
    MultipleParents {
        /// The file.
        file: String,
        /// The link.
        link: String,
        /// The first joint naming it as child.
        first: String,
        /// The second joint naming it as child.
        second: String,
    },
    /// Every link is some joint's child: there is no root.
    #[error("{file}: no root link (every link is the child of a joint)")]
    NoRoot {
        /// The file.
        file: String,
    },
    /// More than one link is no joint's child: the robot is not one tree.
    #[error("{file}: more than one root link: {}", roots.join(", "))]
    MultipleRoots {
        /// The file.
        file: String,
        /// The parentless links.
        roots: Vec<String>,
    },
    /// Joints that cannot be reached from the root: they form a kinematic loop.
    #[error("{file}: joint `{joint}` is part of a kinematic loop")]
    Loop {
        /// The file.
        file: String,
        /// A joint on the loop.
        joint: String,
    },
    /// The file has no revolute, continuous or prismatic joint.
    #[error("{file}: no moving joint (revolute, continuous or prismatic)")]
    NoMovingJoint {
        /// The file.
        file: String,
    },
    /// The caller needs `expected` degrees of freedom; the file has `found`.
    #[error("{file}: expected {expected} moving joints, found {found}")]
    DofMismatch {
        /// The file.
        file: String,
        /// The number the caller asked for.
        expected: usize,
        /// The number of moving joints in the file.
        found: usize,
    },
    /// The document is larger than [`MAX_URDF_BYTES`](super::MAX_URDF_BYTES).
    #[error("{file}: {bytes} bytes, above the limit of {limit} for a URDF document")]
    TooLarge {
        /// The file.
        file: String,
        /// Its size.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// Elements nested deeper than [`MAX_URDF_DEPTH`](super::MAX_URDF_DEPTH).
    #[error("{file}:{line}: elements nested deeper than {limit} levels")]
    TooDeep {
        /// The file.
        file: String,
        /// The line of the first element too deep.
        line: usize,
        /// The limit.
        limit: usize,
    },
    /// More links and joints than [`MAX_URDF_ELEMENTS`](super::MAX_URDF_ELEMENTS).
    #[error("{file}: {count} links and joints, above the limit of {limit}")]
    TooManyElements {
        /// The file.
        file: String,
        /// Links plus joints.
        count: usize,
        /// The limit.
        limit: usize,
    },
}
