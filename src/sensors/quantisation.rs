//! Encoder quantisation: positions (and velocities) known to one count.

use super::Sensor;
use crate::error::{ParamError, check, validated_params};
use crate::scalar::{Real, lit};
use crate::state::JointState;
use nalgebra::SVector;

/// Parameters of [`Quantisation`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct QuantisationParams<T> {
    /// Δq > 0: one encoder count (rad or m).
    pub position_step: T,
    /// Δq̇ ≥ 0: the velocity resolution (0: the velocity is not quantised).
    pub velocity_step: T,
}

/// Uniform mid-tread quantisation, q_m = Δq·round(q/Δq) and q̇_m = Δq̇·round(q̇/Δq̇) per
/// joint (an incremental encoder of resolution Δq; Widrow & Kollár, "Quantization Noise",
/// Cambridge 2008, ch. 1). The error is at most Δ/2 and, for a signal that moves over many
/// counts, roughly uniform with standard deviation Δ/√12.
///
/// [`encoder`](Self::encoder) gives the usual pair: Δq = 2π/counts per revolution and the
/// velocity a backward difference over one sample period T_s, whose resolution is Δq/T_s.
/// Assumption: the quantised velocity is a rounding of the true one (the backward
/// difference's lag of T_s/2 is not modelled; add a [`MeasurementDelay`](super::MeasurementDelay)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "QuantisationParams<T>",
        into = "QuantisationParams<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct Quantisation<T> {
    p: QuantisationParams<T>,
}

impl<T: Real> Quantisation<T> {
    /// Validates Δq finite and > 0, Δq̇ finite and ≥ 0.
    pub fn new(p: QuantisationParams<T>) -> Result<Self, ParamError> {
        check::positive("Δq (position quantisation step)", p.position_step)?;
        check::non_negative("Δq̇ (velocity quantisation step)", p.velocity_step)?;
        Ok(Self { p })
    }

    /// An encoder of `counts` counts per revolution read every `period` seconds:
    /// Δq = 2π/counts, Δq̇ = Δq/period.
    pub fn encoder(counts: T, period: T) -> Result<Self, ParamError> {
        check::positive("encoder counts per revolution", counts)?;
        check::positive("encoder sample period", period)?;
        let dq = lit::<T>(core::f64::consts::TAU) / counts;
        Self::new(QuantisationParams {
            position_step: dq,
            velocity_step: dq / period,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &QuantisationParams<T> {
        &self.p
    }

    /// x quantised to the nearest count.
    pub fn apply<const N: usize>(&self, x: &JointState<T, N>) -> JointState<T, N> {
        let round = |v: &SVector<T, N>, step: T| {
            if step > T::zero() {
                v.map(|v| (v / step).round() * step)
            } else {
                *v
            }
        };
        JointState::new(
            round(&x.q, self.p.position_step),
            round(&x.qd, self.p.velocity_step),
        )
    }
}

validated_params!(impl[T: Real] Quantisation<T> => QuantisationParams<T>, p);

impl<T: Real, const N: usize> Sensor<T, N> for Quantisation<T> {
    type State = ();
    fn initial_state(&self, _: T, _: &JointState<T, N>) {}
    #[inline]
    fn measure(&self, _: T, x: &JointState<T, N>, _: &()) -> JointState<T, N> {
        self.apply(x)
    }
    fn state_rate(&self, _: T, _: &JointState<T, N>, _: &()) {}
}
