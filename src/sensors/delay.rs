//! Measurement delay: the controller is given the state of d seconds ago.

use super::Sensor;
use crate::error::{ParamError, check, validated_params};
use crate::scalar::{Real, lit};
use crate::state::JointState;
use nalgebra::SMatrix;

/// Parameters of [`MeasurementDelay`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct DelayParams<T> {
    /// d > 0 (s).
    pub delay: T,
}

/// A measurement delay of d seconds as a delay line of `K` stages, each a first-order lag
/// of time constant τ = d/K (the "linear chain" of K lags, whose transfer function
/// 1/(1 + sd/K)^K tends to e^{−sd} as K → ∞, from (1 + y/K)^K → e^y):
///
/// ż₁ = (x − z₁)/τ, ż_j = (z_{j−1} − z_j)/τ (j = 2 … K), x_m = z_K,
///
/// on q and q̇ alike, every stage z_j(0) = x(0) (the arm at rest before t = 0).
///
/// - **Sampled data** with period T_s = d/K (e.g. K = 2 for 2 ms at 1 kHz): the
///   framework's forward-Euler update of the controller's states at the samples is
///   z_j ← z_{j−1}, a shift register, so the controller sees x(t_k − d) **exactly**
///   (up to rounding) — what a sensor read over a bus with K cycles of latency delivers.
/// - **Continuous time** (RK4): an approximation of e^{−sd} with the right mean delay d;
///   on a ramp it lags by exactly d once its transient (≈ e^{−t/τ}) has passed.
///
/// The buffer is the state itself, `(SMatrix<T, N, K>, SMatrix<T, N, K>)` for q and q̇:
/// fixed capacity, on the stack, nothing allocated per step.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "DelayParams<T>",
        into = "DelayParams<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct MeasurementDelay<T, const K: usize> {
    p: DelayParams<T>,
}

impl<T: Real, const K: usize> MeasurementDelay<T, K> {
    /// Validates d finite and > 0, and K ≥ 1 stages.
    pub fn new(p: DelayParams<T>) -> Result<Self, ParamError> {
        check::positive("d (measurement delay)", p.delay)?;
        check::at_least_one("K (delay stages)", K)?;
        Ok(Self { p })
    }

    /// A delay of `delay` seconds.
    pub fn of(delay: T) -> Result<Self, ParamError> {
        Self::new(DelayParams { delay })
    }

    /// d.
    pub fn delay(&self) -> T {
        self.p.delay
    }

    /// τ = d/K, one stage's time constant (the sample period for an exact shift).
    pub fn stage_time(&self) -> T {
        self.p.delay / lit(K as f64)
    }
}

validated_params!(impl[T: Real, const K: usize] MeasurementDelay<T, K> => DelayParams<T>, p);

/// The line's stages for q and q̇: column j is z_{j+1}.
type Line<T, const N: usize, const K: usize> = (SMatrix<T, N, K>, SMatrix<T, N, K>);

impl<T: Real, const N: usize, const K: usize> Sensor<T, N> for MeasurementDelay<T, K> {
    type State = Line<T, N, K>;

    fn initial_state(&self, _: T, x: &JointState<T, N>) -> Self::State {
        (
            SMatrix::from_fn(|i, _| x.q[i]),
            SMatrix::from_fn(|i, _| x.qd[i]),
        )
    }

    #[inline]
    fn measure(&self, _: T, _: &JointState<T, N>, z: &Self::State) -> JointState<T, N> {
        JointState::new(z.0.column(K - 1).into(), z.1.column(K - 1).into())
    }

    fn state_rate(&self, _: T, x: &JointState<T, N>, z: &Self::State) -> Self::State {
        let tau = self.stage_time();
        let rate = |line: &SMatrix<T, N, K>, input: &nalgebra::SVector<T, N>| {
            SMatrix::<T, N, K>::from_fn(|i, j| {
                let upstream = if j == 0 { input[i] } else { line[(i, j - 1)] };
                (upstream - line[(i, j)]) / tau
            })
        };
        (rate(&z.0, &x.q), rate(&z.1, &x.qd))
    }
}
