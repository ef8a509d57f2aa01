//! The chain model `Chain<T, S>`: immutable, validated parameters of a kinematic tree of
//! one-DOF joints (Pinocchio's `Model`), stored on the stack ([`SerialChain<T, N>`], fixed
//! N) or on the heap ([`DynamicChain<T>`], N known at run time). The algorithms take it
//! with a workspace (Pinocchio's `Data`): on the stack of each call for the fixed path, a
//! [`Workspace`](super::Workspace) allocated once for the run-time path.

use super::description::{ChainDescription, JointLimits, JointType};
use super::error::DynamicsError;
use super::spatial::{Force, Motion, RigidInertia, Transform};
use super::storage::{Stack, Storage};
use super::validate::{axis_frame, mat3, validate, vec3};
use crate::error::ModelError;
use crate::laws::sign;
use crate::model::RobotModel;
use crate::plants::Plant;
use crate::scalar::{Real, lit, to_f64};
use crate::state::JointState;
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// One moving body of a chain, in its *joint-aligned* frame (see [`Chain`]): the joint
/// turns about, or slides along, the frame's z axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Body<T: Real> {
    pub(crate) parent: Option<usize>,
    pub(crate) joint: JointType,
    /// Placement of this body's frame in the parent's at q = 0.
    pub(crate) placement: Transform<T>,
    /// Spatial inertia in this body's frame.
    pub(crate) inertia: RigidInertia<T>,
    /// Rotor inertia J_i (on M's diagonal), viscous damping, Coulomb friction.
    pub(crate) armature: T,
    pub(crate) damping: T,
    pub(crate) friction: T,
    /// Q_i: the joint-aligned body frame's orientation in the description's joint frame
    /// (identity when the axis is +z).
    pub(crate) frame: Matrix3<T>,
    pub(crate) limits: JointLimits,
}

impl<T: Real> Body<T> {
    fn placeholder() -> Self {
        Self {
            parent: None,
            joint: JointType::Revolute,
            placement: Transform::identity(),
            inertia: RigidInertia::zero(),
            armature: T::zero(),
            damping: T::zero(),
            friction: T::zero(),
            frame: Matrix3::identity(),
            limits: JointLimits::default(),
        }
    }
}

impl<T: Real> Body<T> {
    /// ^λX_i(q) = placement · joint(q): for a revolute joint R = R_p Rz(q), p = p_p; for a
    /// prismatic one R = R_p, p = p_p + q R_p e_z (Pinocchio's `liMi`).
    #[inline(always)]
    pub(crate) fn joint_transform(&self, q: T) -> Transform<T> {
        let r = &self.placement.rotation;
        match self.joint {
            JointType::Revolute => {
                let (s, c) = crate::scalar::sin_cos(q);
                let (c0, c1) = (r.column(0), r.column(1));
                let n0 = c0 * c + c1 * s;
                let n1 = c1 * c - c0 * s;
                Transform::new(
                    Matrix3::from_columns(&[n0, n1, r.column(2).into_owned()]),
                    self.placement.translation,
                )
            }
            JointType::Prismatic => {
                Transform::new(*r, self.placement.translation + r.column(2) * q)
            }
        }
    }

    /// S s, the joint's motion subspace S (Featherstone 2008, ch. 4, joint models) times
    /// a joint rate s: (s e_z, 0) for a revolute joint, (0, s e_z) for a prismatic one.
    #[inline(always)]
    pub(crate) fn axis_motion(&self, s: T) -> Motion<T> {
        let z = T::zero();
        match self.joint {
            JointType::Revolute => Motion::new(Vector3::new(z, z, s), Vector3::zeros()),
            JointType::Prismatic => Motion::new(Vector3::zeros(), Vector3::new(z, z, s)),
        }
    }

    /// v × (S s), without multiplying by the zeros of S.
    #[inline(always)]
    pub(crate) fn cross_axis(&self, v: &Motion<T>, s: T) -> Motion<T> {
        // a × (s e_z) = s (a_y, −a_x, 0).
        let cz = |a: &Vector3<T>| Vector3::new(a.y * s, -a.x * s, T::zero());
        match self.joint {
            JointType::Revolute => Motion::new(cz(&v.angular), cz(&v.linear)),
            JointType::Prismatic => Motion::new(Vector3::zeros(), cz(&v.angular)),
        }
    }

    /// I S for a rigid-body inertia I: for S = (e_z, 0) it is (I_O e_z, e_z × h), for
    /// S = (0, e_z) it is (h × e_z, m e_z) — a column of the 6×6 inertia, no products.
    #[inline(always)]
    pub(crate) fn inertia_column(&self, i: &RigidInertia<T>) -> Force<T> {
        let h = &i.first_moment;
        let z = T::zero();
        match self.joint {
            JointType::Revolute => Force::new(
                i.rotational.column(2).into_owned(),
                Vector3::new(-h.y, h.x, z),
            ),
            JointType::Prismatic => {
                Force::new(Vector3::new(h.y, -h.x, z), Vector3::new(z, z, i.mass))
            }
        }
    }

    /// Sᵀ (X* f), X = `x` acting on a force, computing only that component of X* f
    /// (see [`Transform::act_force`]): n_z = R₂·n + p_x (R₁·f) − p_y (R₀·f) for a
    /// revolute joint, f_z = R₂·f for a prismatic one (R_r the rows of R).
    #[inline(always)]
    pub(crate) fn project_transformed(&self, x: &Transform<T>, f: &Force<T>) -> T {
        let (r, p) = (&x.rotation, &x.translation);
        let row_dot =
            |i: usize, v: &Vector3<T>| r[(i, 0)] * v.x + r[(i, 1)] * v.y + r[(i, 2)] * v.z;
        match self.joint {
            JointType::Revolute => {
                row_dot(2, &f.angular) + p.x * row_dot(1, &f.linear) - p.y * row_dot(0, &f.linear)
            }
            JointType::Prismatic => row_dot(2, &f.linear),
        }
    }

    /// Sᵀ f: the joint's component of a force.
    #[inline(always)]
    pub(crate) fn project(&self, f: &Force<T>) -> T {
        match self.joint {
            JointType::Revolute => f.angular.z,
            JointType::Prismatic => f.linear.z,
        }
    }
}

/// The joint axis of a body whose frame is placed at `o` in the ground frame: the
/// column J_i = ⁰X_i S_i of the body Jacobian, in the ground frame.
#[inline(always)]
pub(crate) fn world_axis<T: Real>(joint: JointType, o: &Transform<T>) -> Motion<T> {
    let z = o.rotation.column(2).into_owned();
    match joint {
        JointType::Revolute => Motion::new(z, o.translation.cross(&z)),
        JointType::Prismatic => Motion::new(Vector3::zeros(), z),
    }
}

/// A rigid-body tree of one-DOF joints (revolute or prismatic, about any axis), with
/// link inertias, gravity, rotor (armature) inertia, optional joint friction and joint
/// limits; `S` says where its per-body arrays live. Use the aliases:
/// [`SerialChain<T, N>`] (N fixed at compile time, on the stack, `no_std`,
/// allocation-free) and [`DynamicChain<T>`] (N read from a file at run time).
///
/// Built from a [`ChainDescription`] (Pinocchio's conventions, see
/// [`BodyDescription`](super::BodyDescription)) by [`from_description`](Self::from_description),
/// which validates it ([`validate`](super::validate)). The model is immutable.
///
/// Precomputed at construction: each body's spatial inertia (m, m c, I_O) and its
/// placement. Each body frame is also rotated (once, exactly for ±x/±y/±z axes) so that
/// the joint axis becomes its z axis — every joint is then "RZ" or "PZ", whose motion
/// subspace is a unit vector. Joint-space quantities (M, C, g, τ, q̈) do not depend on
/// the choice of body frames, so they equal those of the description; placements and
/// Jacobians are turned back into the description's joint frames.
///
/// # Dynamics
///
/// M(q) q̈ + C(q, q̇) q̇ + g(q) [+ τ_f(q̇)] = τ, where M includes the armature on its
/// diagonal (as Pinocchio's crba/rnea/aba do) and τ_f enters only when enabled by
/// [`with_joint_friction`](Self::with_joint_friction) (Pinocchio ignores damping and
/// friction, and so do the free-function algorithms).
///
/// # Example
///
/// ```
/// use slidemode::dynamics::{SerialChain, crba, rnea};
/// use slidemode::plants::TwoLinkParams;
/// use nalgebra::Vector2;
///
/// let arm = SerialChain::<f64, 2>::two_link(&TwoLinkParams::paper()).unwrap();
/// let (q, v, a) = (Vector2::new(0.3, -0.2), Vector2::new(1.0, 0.5), Vector2::new(0.1, 0.2));
/// let tau = rnea(&arm, &q, &v, &a);
/// let m = crba(&arm, &q);
/// // τ = M a + nle
/// let nle = slidemode::dynamics::nonlinear_effects(&arm, &q, &v);
/// assert!((tau - (m * a + nle)).amax() < 1e-12);
/// ```
pub struct Chain<T: Real, S: Storage> {
    pub(crate) bodies: S::Buf<Body<T>>,
    pub(crate) gravity: Vector3<T>,
    friction_in_model: bool,
}

/// The fixed-size chain of N joints: stack storage, allocation-free, `no_std`.
pub type SerialChain<T, const N: usize> = Chain<T, Stack<N>>;

/// The run-time-DOF chain (N known when the URDF is read): heap storage, used with a
/// [`Workspace`](super::Workspace) allocated once.
#[cfg(feature = "std")]
pub type DynamicChain<T = f64> = Chain<T, super::storage::Heap>;

impl<T: Real, S: Storage> Clone for Chain<T, S> {
    fn clone(&self) -> Self {
        Self {
            bodies: self.bodies.clone(),
            gravity: self.gravity,
            friction_in_model: self.friction_in_model,
        }
    }
}

impl<T: Real, const N: usize> Copy for Chain<T, Stack<N>> {}

impl<T: Real, S: Storage> PartialEq for Chain<T, S> {
    fn eq(&self, o: &Self) -> bool {
        self.bodies.as_ref() == o.bodies.as_ref()
            && self.gravity == o.gravity
            && self.friction_in_model == o.friction_in_model
    }
}

impl<T: Real, S: Storage> core::fmt::Debug for Chain<T, S> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Chain")
            .field("bodies", &self.bodies.as_ref())
            .field("gravity", &self.gravity)
            .field("friction_in_model", &self.friction_in_model)
            .finish()
    }
}

impl<T: Real, S: Storage> Chain<T, S> {
    /// Builds the chain from a description, validating it with
    /// [`validate`](super::validate); for [`SerialChain<T, N>`], `bodies.len()` must
    /// also be N ([`DynamicsError::DofMismatch`]).
    pub fn from_description(desc: &ChainDescription) -> Result<Self, DynamicsError> {
        let n = desc.bodies.len();
        if let Some(expected) = S::FIXED
            && expected != n
        {
            return Err(DynamicsError::DofMismatch { expected, found: n });
        }
        validate(desc)?;
        let mut bodies = S::buf(n, Body::placeholder());
        for (i, (out, b)) in bodies.as_mut().iter_mut().zip(&desc.bodies).enumerate() {
            debug_assert!(b.parent.is_none_or(|p| p < i));
            let frame = axis_frame(&vec3(&b.axis));
            let parent_frame = b.parent.map_or_else(Matrix3::identity, |p| {
                axis_frame(&vec3(&desc.bodies[p].axis))
            });
            // Joint-aligned frames: child' = child · Q_i, so
            // ^λ'X_i' = Q_λᵀ · placement · Q_i and body quantities rotate by Q_iᵀ.
            let rotation = parent_frame.tr_mul(&mat3(&b.placement_rotation)) * frame;
            let translation = parent_frame.tr_mul(&vec3(&b.placement_translation));
            let com = frame.tr_mul(&vec3(&b.inertial.com));
            let ic = mat3(&b.inertial.inertia_about_com);
            let ic = frame.tr_mul(&((ic + ic.transpose()) * 0.5)) * frame;
            let inertia = RigidInertia::from_mass_com_inertia(b.inertial.mass, com, ic);
            *out = Body {
                parent: b.parent,
                joint: b.joint,
                placement: Transform::new(rotation.map(lit), translation.map(lit)),
                inertia: RigidInertia {
                    mass: lit(inertia.mass),
                    first_moment: inertia.first_moment.map(lit),
                    rotational: inertia.rotational.map(lit),
                },
                armature: lit(b.dynamics.armature),
                damping: lit(b.dynamics.damping),
                friction: lit(b.dynamics.friction),
                frame: frame.map(lit),
                limits: b.limits,
            };
        }
        Ok(Self {
            bodies,
            gravity: vec3(&desc.gravity).map(lit),
            friction_in_model: false,
        })
    }

    /// The bodies, parents first.
    #[inline(always)]
    pub(crate) fn bodies(&self) -> &[Body<T>] {
        self.bodies.as_ref()
    }

    /// Number of degrees of freedom (moving joints).
    pub fn dof(&self) -> usize {
        self.bodies().len()
    }

    /// The same chain under another gravity (m/s², in the ground frame).
    pub fn with_gravity(mut self, gravity: Vector3<T>) -> Result<Self, DynamicsError> {
        if !gravity.iter().all(|g| g.is_finite()) {
            return Err(DynamicsError::NonFiniteGravity {
                gravity: gravity.map(to_f64).into(),
            });
        }
        self.gravity = gravity;
        Ok(self)
    }

    /// Includes (`true`) or leaves out (`false`, the default) the joint friction
    /// τ_f(q̇) = b ∘ q̇ + f_c ∘ sgn(q̇) in the fixed-size chain's [`RobotModel::bias`] and
    /// forward dynamics (and so in its [`Plant`] acceleration). The free-function
    /// algorithms never include it.
    pub fn with_joint_friction(mut self, enabled: bool) -> Self {
        self.friction_in_model = enabled;
        self
    }

    /// Whether the joint friction enters the model's dynamics.
    pub fn joint_friction_enabled(&self) -> bool {
        self.friction_in_model
    }

    /// Gravity's linear acceleration in the ground frame (m/s²).
    pub fn gravity_vector(&self) -> &Vector3<T> {
        &self.gravity
    }

    fn body(&self, i: usize) -> Result<&Body<T>, DynamicsError> {
        self.bodies().get(i).ok_or(DynamicsError::JointOutOfRange {
            index: i,
            dof: self.dof(),
        })
    }

    /// The parent of body `i` (`None`: the ground).
    ///
    /// # Errors
    /// [`DynamicsError::JointOutOfRange`] if `i >= dof()`.
    pub fn parent(&self, i: usize) -> Result<Option<usize>, DynamicsError> {
        self.body(i).map(|b| b.parent)
    }

    /// The type of joint `i`.
    ///
    /// # Errors
    /// [`DynamicsError::JointOutOfRange`] if `i >= dof()`.
    pub fn joint_type(&self, i: usize) -> Result<JointType, DynamicsError> {
        self.body(i).map(|b| b.joint)
    }

    /// The limits of joint `i` (from the description, e.g. a URDF `<limit>`).
    ///
    /// # Errors
    /// [`DynamicsError::JointOutOfRange`] if `i >= dof()`.
    pub fn limits(&self, i: usize) -> Result<&JointLimits, DynamicsError> {
        self.body(i).map(|b| &b.limits)
    }

    /// Total mass of the moving bodies (kg).
    pub fn total_mass(&self) -> T {
        self.bodies()
            .iter()
            .fold(T::zero(), |m, b| m + b.inertia.mass)
    }

    /// The same chain with stack storage of N joints (for [`dispatch`](super::dispatch)).
    ///
    /// # Errors
    /// [`DynamicsError::DofMismatch`] when `dof() != N`.
    pub fn to_fixed<const N: usize>(&self) -> Result<SerialChain<T, N>, DynamicsError> {
        let b = self.bodies();
        if b.len() != N {
            return Err(DynamicsError::DofMismatch {
                expected: N,
                found: b.len(),
            });
        }
        Ok(Chain {
            bodies: core::array::from_fn(|i| b[i]),
            gravity: self.gravity,
            friction_in_model: self.friction_in_model,
        })
    }
}

impl<T: Real, const N: usize> SerialChain<T, N> {
    fn per_joint(&self, f: impl Fn(&Body<T>) -> T) -> SVector<T, N> {
        SVector::from_fn(|i, _| f(&self.bodies[i]))
    }

    /// Rotor (armature) inertia per joint, added to M's diagonal (kg·m² or kg).
    pub fn armature(&self) -> SVector<T, N> {
        self.per_joint(|b| b.armature)
    }

    /// Viscous damping coefficients b per joint.
    pub fn damping(&self) -> SVector<T, N> {
        self.per_joint(|b| b.damping)
    }

    /// Coulomb friction torques f_c per joint.
    pub fn coulomb_friction(&self) -> SVector<T, N> {
        self.per_joint(|b| b.friction)
    }

    /// Lower and upper position limits per joint; −∞ / +∞ where the joint has none.
    pub fn position_limits(&self) -> (SVector<T, N>, SVector<T, N>) {
        let (lo, hi) = (f64::NEG_INFINITY, f64::INFINITY);
        (
            self.per_joint(|b| lit(b.limits.position.map_or(lo, |p| p.0))),
            self.per_joint(|b| lit(b.limits.position.map_or(hi, |p| p.1))),
        )
    }

    /// Velocity limit per joint; +∞ where the joint has none.
    pub fn velocity_limits(&self) -> SVector<T, N> {
        self.per_joint(|b| lit(b.limits.velocity.unwrap_or(f64::INFINITY)))
    }

    /// Effort (torque/force) limit per joint; +∞ where the joint has none.
    pub fn effort_limits(&self) -> SVector<T, N> {
        self.per_joint(|b| lit(b.limits.effort.unwrap_or(f64::INFINITY)))
    }

    /// The joint friction torque τ_f(q̇) = b ∘ q̇ + f_c ∘ sgn(q̇) (viscous damping b and
    /// Coulomb friction f_c per joint, sgn(0) = 0), dim N. It opposes the motion: it
    /// enters the dynamics as M q̈ + C q̇ + g + τ_f = τ. A model term, not a law of nature:
    /// the Coulomb part is discontinuous at q̇ = 0.
    pub fn joint_friction(&self, qd: &SVector<T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| {
            let b = &self.bodies[i];
            b.damping * qd[i] + b.friction * sign(qd[i])
        })
    }

    /// `b + τ_f(q̇)` when friction is enabled, else `b`.
    fn add_friction(&self, b: SVector<T, N>, qd: &SVector<T, N>) -> SVector<T, N> {
        if self.friction_in_model {
            b + self.joint_friction(qd)
        } else {
            b
        }
    }
}

/// M q̈ + C q̇ + g = τ by the chain's algorithms: `mass_matrix` = [`crba`](super::crba),
/// `coriolis_matrix` = [`coriolis_matrix`](super::coriolis_matrix), `gravity` =
/// [`generalized_gravity`](super::generalized_gravity), `bias` =
/// [`nonlinear_effects`](super::nonlinear_effects) (RNEA with q̈ = 0), `mass_and_bias` =
/// both on one set of joint transforms, and `forward_dynamics` = [`aba`](super::aba).
/// With joint friction enabled, `bias` (and `mass_and_bias`) add τ_f(q̇) and
/// `forward_dynamics` subtracts it from τ (`coriolis_matrix` and `gravity` never
/// include it).
impl<T: Real, const N: usize> RobotModel<T, N> for SerialChain<T, N> {
    fn mass_matrix(&self, q: &SVector<T, N>) -> SMatrix<T, N, N> {
        super::crba(self, q)
    }

    fn coriolis_matrix(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SMatrix<T, N, N> {
        super::coriolis_matrix(self, q, qd)
    }

    fn gravity(&self, q: &SVector<T, N>) -> SVector<T, N> {
        super::generalized_gravity(self, q)
    }

    fn bias(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SVector<T, N> {
        self.add_friction(super::nonlinear_effects(self, q, qd), qd)
    }

    /// CRBA and RNEA (q̈ = 0) sharing one evaluation of the joint transforms.
    fn mass_and_bias(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> (SMatrix<T, N, N>, SVector<T, N>) {
        let (m, nle) = super::crba::mass_and_bias(self, q, qd);
        (m, self.add_friction(nle, qd))
    }

    fn forward_dynamics(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        if self.friction_in_model {
            super::aba(self, q, qd, &(tau - self.joint_friction(qd)))
        } else {
            super::aba(self, q, qd, tau)
        }
    }
}

/// The chain as the simulator's true arm, with no model error or disturbance:
/// q̈ = ABA(q, q̇, u) (friction included when enabled). Wrap it in a
/// [`PerturbedPlant`](crate::plants::PerturbedPlant) for δM, δC, δG and d(t).
impl<T: Real, const N: usize> Plant<T, N> for SerialChain<T, N> {
    fn acceleration(
        &self,
        _t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        self.forward_dynamics(&x.q, &x.qd, u)
    }
}

/// ^λX_i(q) for every body into `x`: its placement in its parent's frame.
#[inline(always)]
pub(crate) fn joint_transforms<T: Real>(bodies: &[Body<T>], q: &[T], x: &mut [Transform<T>]) {
    for ((x, b), &q) in x.iter_mut().zip(bodies).zip(q) {
        *x = b.joint_transform(q);
    }
}

/// ⁰X_i(q) for every body into `o`: the placement of each body frame in the ground frame.
#[inline(always)]
pub(crate) fn world_placements<T: Real>(bodies: &[Body<T>], q: &[T], o: &mut [Transform<T>]) {
    for i in 0..bodies.len() {
        let b = &bodies[i];
        let x = b.joint_transform(q[i]);
        o[i] = match b.parent {
            Some(p) => o[p].compose(&x),
            None => x,
        };
    }
}
