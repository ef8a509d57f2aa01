//! URDF → [`ChainDescription`], in Pinocchio's conventions.
//!
//! What the loader does, and why (Pinocchio 4.1's `buildModel` from URDF is the
//! reference: the tests compare the result with the `model` field of its data):
//!
//! - **Frames.** A URDF joint's `<origin xyz rpy>` places the joint frame in the parent
//!   link's frame; `rpy` is fixed-axis roll–pitch–yaw, R = Rz(y)·Ry(p)·Rx(r) (URDF
//!   specification, ROS wiki "urdf/XML/joint"). The child link's frame is the joint
//!   frame, so the joint frame is the body frame of [`BodyDescription`].
//! - **Joints.** `revolute` and `continuous` become [`JointType::Revolute`] (q is the
//!   angle, also for continuous joints, where Pinocchio uses (cos q, sin q)), `prismatic`
//!   becomes [`JointType::Prismatic`], about/along `<axis xyz>` normalised (default
//!   (1, 0, 0); a zero axis is an error). `floating`, `planar` and `spherical` are
//!   errors. `<mimic>` is ignored: a mimic joint is an independent degree of freedom.
//!   `<dynamics damping friction>` are copied into the description.
//! - **Inertials.** A link's `<inertial>` has its own `<origin xyz rpy>`: the COM is `xyz`
//!   and the inertia about the COM, given in the rotated inertial frame, is expressed in
//!   the link frame as I = R·I_inertial·Rᵀ. A missing inertial is zero mass (as in
//!   Pinocchio).
//! - **Fixed joints** are not degrees of freedom: the child link is welded to the moving
//!   body it hangs from, its inertia merged into that body's with the parallel-axis
//!   theorem (as Pinocchio's `Inertia::operator+`); the fixed joint's origin is composed
//!   into the placements of the joints below it. Links welded to the root are ground
//!   (their inertia is dropped).
//! - **Order.** Bodies are numbered depth-first from the root link, a link's child
//!   joints visited in the byte-wise order of their names. That is Pinocchio's order:
//!   its parser walks urdfdom's tree, whose child lists are filled from a
//!   `std::map<std::string, Joint>` (urdfdom_headers, `ModelInterface::initTree`). For a
//!   serial chain it is simply the chain's order.
//! - **Structure.** The links must form one tree: a link with two parents, no root, two
//!   roots, a joint naming an undefined link, and joints unreachable from the root (a
//!   loop) are errors.
//! - **Singular mass matrix.** A moving joint whose subtree has no mass (and, for a
//!   revolute joint, no rotational inertia either) would give M(q) a zero row: error
//!   [`UrdfError::MissingInertial`]. URDF has no armature, so this is checked without
//!   one; a massless body with mass below it (a wrist's intermediate link) is fine.
//! - **Bounds.** A document above [`MAX_URDF_BYTES`], nested
//!   deeper than [`MAX_URDF_DEPTH`](super::MAX_URDF_DEPTH) or with more than
//!   [`MAX_URDF_ELEMENTS`](super::MAX_URDF_ELEMENTS) links and joints is refused with a
//!   typed error before it is built (deep nesting would overflow urdf-rs's recursion).
//! - **Gravity** is Pinocchio's default (0, 0, −9.81) m/s²: URDF has no gravity. Set
//!   [`ChainDescription::gravity`] (and the bodies' `dynamics.armature`) after loading if needed.

use super::description::{
    BodyDescription, ChainDescription, Inertial, JointDynamics, JointLimits, JointType,
};
use super::urdf_bounds::{self, MAX_URDF_BYTES};
use super::urdf_error::UrdfError;
use nalgebra::{Matrix3, SymmetricEigen, Vector3};
use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// Pinocchio's default gravity (m/s²), used because URDF does not specify one.
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Reads the URDF file at `path` and builds its [`ChainDescription`].
///
/// See the [module documentation](self) for the conventions. Errors name the file.
///
/// ```
/// use slidemode::dynamics::load_urdf_file;
/// let arm = load_urdf_file("robots/ur5.urdf")?;
/// assert_eq!(arm.bodies.len(), 6);
/// assert_eq!(arm.bodies[0].name, "shoulder_pan_joint");
/// # Ok::<(), slidemode::dynamics::UrdfError>(())
/// ```
pub fn load_urdf_file(path: impl AsRef<Path>) -> Result<ChainDescription, UrdfError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let io = |source| UrdfError::Io {
        file: file.clone(),
        source,
    };
    // Read at most one byte past the limit: a huge file is refused, not loaded.
    let mut xml = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_URDF_BYTES as u64 + 1).read_to_string(&mut xml))
        .map_err(io)?;
    load_urdf_str(&xml, &file)
}

/// Builds the [`ChainDescription`] of the URDF document `xml`; `name` stands for the
/// file in error messages.
///
/// ```
/// use slidemode::dynamics::{load_urdf_str, JointType};
/// let xml = r#"<robot name="pendulum">
///   <link name="base"/>
///   <joint name="hinge" type="continuous">
///     <parent link="base"/> <child link="rod"/> <axis xyz="0 1 0"/>
///   </joint>
///   <link name="rod">
///     <inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
///       <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
///   </link>
/// </robot>"#;
/// let arm = load_urdf_str(xml, "pendulum.urdf")?;
/// assert_eq!(arm.bodies[0].joint, JointType::Revolute);
/// assert_eq!(arm.bodies[0].inertial.com, [0.0, 0.0, -0.5]);
/// # Ok::<(), slidemode::dynamics::UrdfError>(())
/// ```
pub fn load_urdf_str(xml: &str, name: &str) -> Result<ChainDescription, UrdfError> {
    urdf_bounds::check_text(xml, name)?;
    let robot = urdf_rs::read_from_string(xml).map_err(|e| {
        // urdf-rs reports an unknown joint type without the joint: find it.
        match unknown_joint_type(xml) {
            Some((joint, kind)) => UrdfError::UnknownJointType {
                file: name.to_string(),
                joint,
                kind,
            },
            None => UrdfError::Parse {
                file: name.to_string(),
                message: e.to_string(),
            },
        }
    })?;
    urdf_bounds::check_counts(robot.links.len(), robot.joints.len(), name)?;
    Loader::new(&robot, name).build()
}

/// The first `<joint name=… type=…>` whose type is not one of URDF's seven, if any.
///
/// A best-effort scan of the raw text, used only to word an error after urdf-rs has
/// rejected the document.
fn unknown_joint_type(xml: &str) -> Option<(String, String)> {
    const KNOWN: [&str; 7] = [
        "revolute",
        "continuous",
        "prismatic",
        "fixed",
        "floating",
        "planar",
        "spherical",
    ];
    // One pass over the occurrences: the scan ends whatever the text holds.
    for (at, open) in xml.match_indices("<joint") {
        let rest = &xml[at + open.len()..];
        if !rest.starts_with(|c: char| c.is_whitespace()) {
            continue;
        }
        let tag = &rest[..rest.find('>').unwrap_or(rest.len())];
        let (mut name, mut kind) = (None, None);
        let mut attrs = tag;
        while let Some(eq) = attrs.find('=') {
            let key = attrs[..eq].trim();
            let value = attrs[eq + 1..].trim_start();
            let Some(quote) = value.chars().next().filter(|c| *c == '"' || *c == '\'') else {
                break;
            };
            let Some(end) = value[1..].find(quote) else {
                break;
            };
            match key {
                "name" => name = Some(&value[1..1 + end]),
                "type" => kind = Some(&value[1..1 + end]),
                _ => {}
            }
            attrs = &value[end + 2..];
        }
        if let (Some(name), Some(kind)) = (name, kind)
            && !KNOWN.contains(&kind)
        {
            return Some((name.to_string(), kind.to_string()));
        }
    }
    None
}

/// Checks that `desc` has exactly `n` degrees of freedom (for callers that fix N at
/// compile time); `file` names the source in the error.
///
/// ```
/// use slidemode::dynamics::{expect_dof, load_urdf_file, UrdfError};
/// let arm = load_urdf_file("robots/panda_arm7.urdf")?;
/// expect_dof(&arm, 7, "robots/panda_arm7.urdf")?;
/// assert!(matches!(
///     expect_dof(&arm, 6, "robots/panda_arm7.urdf"),
///     Err(UrdfError::DofMismatch { expected: 6, found: 7, .. })
/// ));
/// # Ok::<(), UrdfError>(())
/// ```
pub fn expect_dof(desc: &ChainDescription, n: usize, file: &str) -> Result<(), UrdfError> {
    if desc.bodies.len() == n {
        Ok(())
    } else {
        Err(UrdfError::DofMismatch {
            file: file.to_string(),
            expected: n,
            found: desc.bodies.len(),
        })
    }
}

/// A rigid transform: a frame's rotation `r` (parent ← frame) and origin `p` in its
/// parent.
#[derive(Clone, Copy)]
struct Pose {
    r: Matrix3<f64>,
    p: Vector3<f64>,
}

impl Pose {
    const IDENTITY: Pose = Pose {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        p: Vector3::new(0.0, 0.0, 0.0),
    };

    /// The URDF `<origin xyz rpy>`: R = Rz(y)·Ry(p)·Rx(r), fixed-axis roll–pitch–yaw
    /// (URDF specification; urdfdom `Rotation::setFromRPY`).
    fn from_urdf(o: &urdf_rs::Pose) -> Pose {
        Pose {
            r: rpy_matrix(o.rpy[0], o.rpy[1], o.rpy[2]),
            p: Vector3::from(o.xyz.0),
        }
    }

    /// `self · other`: `other` is given in `self`'s frame.
    fn compose(&self, other: &Pose) -> Pose {
        Pose {
            r: self.r * other.r,
            p: self.r * other.p + self.p,
        }
    }
}

/// R = Rz(yaw)·Ry(pitch)·Rx(roll).
fn rpy_matrix(roll: f64, pitch: f64, yaw: f64) -> Matrix3<f64> {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Matrix3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Mass, centre of mass and rotational inertia about the COM, in one frame.
#[derive(Clone, Copy)]
struct RigidInertia {
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl RigidInertia {
    /// The same body seen from a frame in which its own frame has pose `x`:
    /// c' = R c + p, I' = R I Rᵀ (rotation of a second-order tensor).
    fn transformed(&self, x: &Pose) -> RigidInertia {
        RigidInertia {
            mass: self.mass,
            com: x.r * self.com + x.p,
            inertia: x.r * self.inertia * x.r.transpose(),
        }
    }
}

/// The rigid union of two bodies given in one frame (parallel-axis theorem):
/// m = m_a + m_b, c = (m_a c_a + m_b c_b)/m,
/// I_c = I_a + I_b + (m_a m_b / m)(|d|² 1 − d dᵀ) with d = c_a − c_b.
///
/// Featherstone, Rigid Body Dynamics Algorithms (2008), Sec. 2.13 (inertia of a
/// composite body) with Eq. (2.63); it is Pinocchio's `Inertia::operator+`. Two
/// massless bodies give c = c_a and I = I_a + I_b (massless rotational inertia is
/// the same about every point).
fn merge(a: &RigidInertia, b: &RigidInertia) -> RigidInertia {
    let mass = a.mass + b.mass;
    if mass <= 0.0 {
        return RigidInertia {
            mass,
            com: a.com,
            inertia: a.inertia + b.inertia,
        };
    }
    let d = a.com - b.com;
    let shift =
        (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * (a.mass * b.mass / mass);
    RigidInertia {
        mass,
        com: (a.com * a.mass + b.com * b.mass) / mass,
        inertia: a.inertia + b.inertia + shift,
    }
}

/// Where a link is welded: to the ground, or to moving body `k`; with the link frame's
/// pose in that body's (or the root link's) frame.
#[derive(Clone, Copy)]
enum Anchor {
    Ground(Pose),
    Body(usize, Pose),
}

/// One pass over a parsed URDF.
struct Loader<'a> {
    robot: &'a urdf_rs::Robot,
    file: &'a str,
}

impl<'a> Loader<'a> {
    fn new(robot: &'a urdf_rs::Robot, file: &'a str) -> Self {
        Loader { robot, file }
    }

    fn file(&self) -> String {
        self.file.to_string()
    }

    fn build(&self) -> Result<ChainDescription, UrdfError> {
        let robot = self.robot;
        let link_index = self.index_links()?;
        self.check_joint_names()?;
        let inertials = robot
            .links
            .iter()
            .map(|l| self.link_inertia(l))
            .collect::<Result<Vec<_>, _>>()?;

        // Joint-local checks first, in file order.
        let mut origins = Vec::with_capacity(robot.joints.len());
        for j in &robot.joints {
            origins.push(self.check_joint(j)?);
        }

        // The tree: parent/child link indices, one parent per link, one root.
        let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
        let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
        let mut ends = Vec::with_capacity(robot.joints.len());
        for (ji, j) in robot.joints.iter().enumerate() {
            let find = |link: &str| {
                link_index
                    .get(link)
                    .copied()
                    .ok_or_else(|| UrdfError::UnknownLink {
                        file: self.file(),
                        joint: j.name.clone(),
                        link: link.to_string(),
                    })
            };
            let parent = find(&j.parent.link)?;
            let child = find(&j.child.link)?;
            if parent == child {
                return Err(UrdfError::Loop {
                    file: self.file(),
                    joint: j.name.clone(),
                });
            }
            if let Some(first) = parent_joint[child] {
                return Err(UrdfError::MultipleParents {
                    file: self.file(),
                    link: j.child.link.clone(),
                    first: robot.joints[first].name.clone(),
                    second: j.name.clone(),
                });
            }
            parent_joint[child] = Some(ji);
            child_joints[parent].push(ji);
            ends.push((parent, child));
        }
        let roots: Vec<usize> = (0..robot.links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        let root = match roots.as_slice() {
            [] => return Err(UrdfError::NoRoot { file: self.file() }),
            [r] => *r,
            _ => {
                return Err(UrdfError::MultipleRoots {
                    file: self.file(),
                    roots: roots.iter().map(|&l| robot.links[l].name.clone()).collect(),
                });
            }
        };
        // Pinocchio's child order (urdfdom keeps joints in a std::map by name).
        for children in &mut child_joints {
            children.sort_by(|&a, &b| {
                robot.joints[a]
                    .name
                    .as_bytes()
                    .cmp(robot.joints[b].name.as_bytes())
            });
        }

        // Depth-first walk from the root (explicit stack: no recursion limit).
        let mut anchors: Vec<Option<Anchor>> = vec![None; robot.links.len()];
        anchors[root] = Some(Anchor::Ground(Pose::IDENTITY));
        let mut bodies: Vec<BodyDescription> = Vec::new();
        let mut body_inertia: Vec<RigidInertia> = Vec::new();
        let mut body_link: Vec<usize> = Vec::new();
        let mut visited = vec![false; robot.joints.len()];
        let mut stack: Vec<usize> = child_joints[root].iter().rev().copied().collect();
        while let Some(ji) = stack.pop() {
            visited[ji] = true;
            let j = &robot.joints[ji];
            let (parent, child) = ends[ji];
            let parent_anchor =
                anchors[parent].expect("a parent link is reached before its children");
            let (body_of_parent, link_pose) = match parent_anchor {
                Anchor::Ground(p) => (None, p),
                Anchor::Body(k, p) => (Some(k), p),
            };
            let joint_pose = link_pose.compose(&origins[ji]);
            let own = inertials[child];
            match joint_kind(&j.joint_type) {
                JointKind::Fixed => {
                    anchors[child] = Some(match body_of_parent {
                        None => Anchor::Ground(joint_pose),
                        Some(k) => {
                            body_inertia[k] =
                                merge(&body_inertia[k], &own.transformed(&joint_pose));
                            Anchor::Body(k, joint_pose)
                        }
                    });
                }
                JointKind::Moving(joint) => {
                    let k = bodies.len();
                    let axis = Vector3::from(j.axis.xyz.0).normalize();
                    let (damping, friction) = j
                        .dynamics
                        .as_ref()
                        .map_or((0.0, 0.0), |d| (d.damping, d.friction));
                    bodies.push(BodyDescription {
                        name: j.name.clone(),
                        parent: body_of_parent,
                        joint,
                        axis: axis.into(),
                        placement_rotation: rows(&joint_pose.r),
                        placement_translation: joint_pose.p.into(),
                        inertial: Inertial::default(),
                        dynamics: JointDynamics {
                            armature: 0.0,
                            damping,
                            friction,
                        },
                        limits: joint_limits(j),
                    });
                    body_inertia.push(own);
                    body_link.push(child);
                    anchors[child] = Some(Anchor::Body(k, Pose::IDENTITY));
                }
                JointKind::Unsupported(_) => unreachable!("rejected by check_joint"),
            }
            stack.extend(child_joints[child].iter().rev().copied());
        }
        if let Some(ji) = visited.iter().position(|v| !v) {
            return Err(UrdfError::Loop {
                file: self.file(),
                joint: robot.joints[ji].name.clone(),
            });
        }
        if bodies.is_empty() {
            return Err(UrdfError::NoMovingJoint { file: self.file() });
        }
        for (b, y) in bodies.iter_mut().zip(&body_inertia) {
            // Finite links can still weld into an infinite body (two masses of 1e308).
            let finite =
                y.mass.is_finite() && y.com.iter().chain(y.inertia.iter()).all(|v| v.is_finite());
            if !finite {
                return Err(UrdfError::NonFinite {
                    file: self.file(),
                    element: format!("the inertia of body `{}` with its welded links", b.name),
                });
            }
            b.inertial = Inertial {
                mass: y.mass,
                com: y.com.into(),
                inertia_about_com: rows(&y.inertia),
            };
        }
        self.check_not_massless(&bodies, &body_link)?;
        Ok(ChainDescription {
            name: robot.name.clone(),
            bodies,
            gravity: DEFAULT_GRAVITY,
        })
    }

    fn index_links(&self) -> Result<HashMap<&'a str, usize>, UrdfError> {
        let mut index = HashMap::with_capacity(self.robot.links.len());
        for (i, l) in self.robot.links.iter().enumerate() {
            if index.insert(l.name.as_str(), i).is_some() {
                return Err(UrdfError::DuplicateLink {
                    file: self.file(),
                    link: l.name.clone(),
                });
            }
        }
        Ok(index)
    }

    fn check_joint_names(&self) -> Result<(), UrdfError> {
        let mut seen = HashMap::with_capacity(self.robot.joints.len());
        for j in &self.robot.joints {
            if seen.insert(j.name.as_str(), ()).is_some() {
                return Err(UrdfError::DuplicateJoint {
                    file: self.file(),
                    joint: j.name.clone(),
                });
            }
        }
        Ok(())
    }

    /// The joint's type is supported, its numbers finite, its axis non-zero; returns
    /// its origin.
    fn check_joint(&self, j: &urdf_rs::Joint) -> Result<Pose, UrdfError> {
        if let JointKind::Unsupported(kind) = joint_kind(&j.joint_type) {
            return Err(UrdfError::UnsupportedJoint {
                file: self.file(),
                joint: j.name.clone(),
                kind,
            });
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if !finite(&j.origin.xyz.0) || !finite(&j.origin.rpy.0) {
            return Err(UrdfError::NonFinite {
                file: self.file(),
                element: format!("origin of joint `{}`", j.name),
            });
        }
        if matches!(joint_kind(&j.joint_type), JointKind::Moving(_)) {
            if !finite(&j.axis.xyz.0) {
                return Err(UrdfError::NonFinite {
                    file: self.file(),
                    element: format!("axis of joint `{}`", j.name),
                });
            }
            if Vector3::from(j.axis.xyz.0).norm() == 0.0 {
                return Err(UrdfError::ZeroAxis {
                    file: self.file(),
                    joint: j.name.clone(),
                });
            }
        }
        Ok(Pose::from_urdf(&j.origin))
    }

    /// The link's inertial in the link frame: com = origin.xyz, I = R I_inertial Rᵀ.
    fn link_inertia(&self, l: &urdf_rs::Link) -> Result<RigidInertia, UrdfError> {
        let inl = &l.inertial;
        let i = &inl.inertia;
        let values = [inl.mass.value, i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz];
        let origin = inl.origin.xyz.0.iter().chain(&inl.origin.rpy.0);
        if !values.iter().chain(origin).all(|x| x.is_finite()) {
            return Err(UrdfError::NonFinite {
                file: self.file(),
                element: format!("inertial of link `{}`", l.name),
            });
        }
        let invalid = |reason| UrdfError::InvalidInertial {
            file: self.file(),
            link: l.name.clone(),
            reason,
        };
        if inl.mass.value < 0.0 {
            return Err(invalid("negative mass"));
        }
        let inertia = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        // Positive semi-definite up to rounding of the printed digits.
        let tol = 1e-12 * (1.0 + inertia.trace().abs());
        if SymmetricEigen::new(inertia).eigenvalues.min() < -tol {
            return Err(invalid(
                "the rotational inertia is not positive semi-definite",
            ));
        }
        let own = RigidInertia {
            mass: inl.mass.value,
            com: Vector3::zeros(),
            inertia,
        };
        Ok(own.transformed(&Pose::from_urdf(&inl.origin)))
    }

    /// Rejects a moving joint that moves nothing (see
    /// [`massless_joint`](super::validate::massless_joint)); names the link.
    fn check_not_massless(
        &self,
        bodies: &[BodyDescription],
        body_link: &[usize],
    ) -> Result<(), UrdfError> {
        match super::validate::massless_joint(bodies) {
            None => Ok(()),
            Some(k) => Err(UrdfError::MissingInertial {
                file: self.file(),
                link: self.robot.links[body_link[k]].name.clone(),
                joint: bodies[k].name.clone(),
            }),
        }
    }
}

/// The joint's `<limit>`: position limits for `revolute` and `prismatic` joints when
/// both are finite and lower < upper (a `continuous` joint has none; urdf-rs reads an absent `<limit>` as
/// all zeros), velocity and effort limits when > 0.
fn joint_limits(j: &urdf_rs::Joint) -> JointLimits {
    let l = &j.limit;
    let bounded = !matches!(j.joint_type, urdf_rs::JointType::Continuous);
    let positive = |x: f64| (x > 0.0 && x.is_finite()).then_some(x);
    JointLimits {
        position: (bounded && l.lower.is_finite() && l.upper.is_finite() && l.lower < l.upper)
            .then_some((l.lower, l.upper)),
        velocity: positive(l.velocity),
        effort: positive(l.effort),
    }
}

enum JointKind {
    Fixed,
    Moving(JointType),
    Unsupported(&'static str),
}

fn joint_kind(t: &urdf_rs::JointType) -> JointKind {
    use urdf_rs::JointType as U;
    match t {
        U::Revolute | U::Continuous => JointKind::Moving(JointType::Revolute),
        U::Prismatic => JointKind::Moving(JointType::Prismatic),
        U::Fixed => JointKind::Fixed,
        U::Floating => JointKind::Unsupported("floating"),
        U::Planar => JointKind::Unsupported("planar"),
        U::Spherical => JointKind::Unsupported("spherical"),
    }
}

/// Row-major array of a 3×3 matrix.
fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}
