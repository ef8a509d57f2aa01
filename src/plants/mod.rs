//! The true system the simulator integrates (Eq. 1–4): a nominal model plus an
//! uncertainty (δM, δC, δG of Eq. 2) plus an external disturbance d(t); and the
//! actuators between the controller's command and the arm ([`Actuator`]: saturation,
//! dead zone, rate limit).

mod actuator;
mod dead_zone;
mod disturbance;
mod perturbed;
mod rate_limit;
mod saturation;
mod two_link;

pub use actuator::Actuator;
pub use dead_zone::{ActuatorDeadZone, DeadZoneParams};
pub use rate_limit::{RateLimitParams, TorqueRateLimit};
pub use saturation::{SaturationParams, TorqueSaturation};

pub use disturbance::{
    ConstantDisturbance, Disturbance, NoDisturbance, SinusoidFields, SinusoidalDisturbance,
};
pub use perturbed::{
    LinkUncertainty, LinkUncertaintyFields, ModelUncertainty, PerturbedPlant, UncertaintyFields,
};
pub use two_link::{CoriolisForm, GravityForm, InertiaForm, TwoLinkArm, TwoLinkParams};

use crate::error::ModelError;
use crate::scalar::Real;
use crate::state::JointState;
use nalgebra::{SMatrix, SVector};

/// The real manipulator: q̈ = f(t, q, q̇, u), disturbance and model error included.
///
/// Eq. (1): M(q) q̈ + C(q, q̇) q̇ + G(q) = u + d, with M = M0 + δM etc. (Eq. 2).
pub trait Plant<T: Real, const N: usize> {
    /// Joint accelerations q̈ at time `t`, state `x` and control torque `u`.
    fn acceleration(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError>;

    /// [`acceleration`](Self::acceleration) given the plant's own nominal terms M0(q),
    /// b0(q, q̇) at x, already evaluated by the caller. A caller passes them only when they
    /// are this plant's nominal model's (see `ClosedLoop::sharing_nominal_model`); the
    /// default ignores them.
    fn acceleration_with_nominal(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
        mass: &SMatrix<T, N, N>,
        bias: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        let _ = (mass, bias);
        self.acceleration(t, x, u)
    }
}

impl<T: Real, const N: usize, P: Plant<T, N> + ?Sized> Plant<T, N> for &P {
    fn acceleration(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        (**self).acceleration(t, x, u)
    }
    fn acceleration_with_nominal(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
        mass: &SMatrix<T, N, N>,
        bias: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        (**self).acceleration_with_nominal(t, x, u, mass, bias)
    }
}
