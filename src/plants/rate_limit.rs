//! Torque rate limit: the drive's torque cannot change faster than R N·m/s.

use super::Actuator;
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// Parameters of [`TorqueRateLimit`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct RateLimitParams<T: Real, const N: usize> {
    /// Rᵢ > 0 per joint: the largest |τ̇ᵢ| (N·m/s).
    pub rate: SVector<T, N>,
    /// T_a > 0 (s): the time constant with which τ follows u below the rate limit.
    pub time_constant: T,
}

/// A slew-rate-limited drive (the continuous form of the discrete rate limiter
/// τ_{k+1} = τ_k + clamp(u_k − τ_k, −R T_s, R T_s) of digital drives; e.g. MATLAB/Simulink's
/// "Rate Limiter" block): per joint
///
/// τ̇ᵢ = clamp((uᵢ − τᵢ)/T_a, −Rᵢ, Rᵢ), τ(0) = 0, and the arm receives τ.
///
/// So |τ̇ᵢ| ≤ Rᵢ always, and below the limit τ follows u as a first-order lag with time
/// constant T_a (a current loop's bandwidth 1/(2πT_a)). Under
/// [`SampledData`](crate::sim::Integrator::SampledData) its state is updated by forward
/// Euler at the samples with the controller's; with T_a = T_s the update is exactly the
/// discrete rate limiter above (τ is then the previous sample's limited command, held over
/// the period). Keep T_a ≥ T_s/2 there (forward Euler of the lag is stable for
/// T_s < 2T_a), and T_a well above an RK4 step in continuous runs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "RateLimitParams<T, N>",
        into = "RateLimitParams<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct TorqueRateLimit<T: Real, const N: usize> {
    p: RateLimitParams<T, N>,
}

impl<T: Real, const N: usize> TorqueRateLimit<T, N> {
    /// Validates every Rᵢ and T_a finite and > 0.
    pub fn new(p: RateLimitParams<T, N>) -> Result<Self, ParamError> {
        check::all_positive("R (torque rate limit)", &p.rate)?;
        check::positive("T_a (rate limiter time constant)", p.time_constant)?;
        Ok(Self { p })
    }

    /// The same limit R on every joint.
    pub fn uniform(rate: T, time_constant: T) -> Result<Self, ParamError> {
        Self::new(RateLimitParams {
            rate: SVector::repeat(rate),
            time_constant,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &RateLimitParams<T, N> {
        &self.p
    }
}

validated_params!(impl[T: Real, const N: usize] TorqueRateLimit<T, N> => RateLimitParams<T, N>, p);

impl<T: Real, const N: usize> Actuator<T, N> for TorqueRateLimit<T, N> {
    /// τ, the torque the drive delivers.
    type State = SVector<T, N>;

    fn initial_state(&self) -> SVector<T, N> {
        SVector::zeros()
    }

    #[inline]
    fn torque(&self, _: &SVector<T, N>, tau: &SVector<T, N>) -> SVector<T, N> {
        *tau
    }

    #[inline]
    fn state_rate(&self, u: &SVector<T, N>, tau: &SVector<T, N>) -> SVector<T, N> {
        let ta = self.p.time_constant;
        SVector::from_fn(|i, _| {
            ((u[i] - tau[i]) / ta)
                .max(-self.p.rate[i])
                .min(self.p.rate[i])
        })
    }
}
