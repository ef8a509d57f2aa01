//! Simulation settings, validated at construction.

use super::ode::Tolerances;
use crate::error::{ParamError, check};
use crate::scalar::{Real, lit, to_f64};

/// How the closed loop is advanced in time.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Integrator<T> {
    /// Fixed-step classical RK4 on plant and controller states together (continuous-time
    /// controller).
    Rk4 {
        /// Step h.
        step: T,
    },
    /// Adaptive Dormand–Prince 5(4) (continuous-time controller). With a discontinuous
    /// switching function (sgn) the step collapses near s = 0: prefer tanh or saturation.
    DormandPrince(Tolerances<T>),
    /// Sampled-data control: the controller runs every `period` with zero-order hold,
    /// its own states (observer z, gain K̂) updated by forward Euler at the samples, as a
    /// digital controller does; the plant is integrated between samples by RK4 with
    /// `substeps` steps per period.
    SampledData {
        /// Sample period T_s.
        period: T,
        /// RK4 steps of the plant per sample period (≥ 1).
        substeps: usize,
    },
}

/// The most integration steps (or sample periods) a run may take: 10¹⁰, hours at the
/// article's 1 µs per step. A longer run is refused at construction.
pub const MAX_STEPS: f64 = 1e10;

/// The most samples a run may record: 5·10⁷ (the recording is allocated before the first
/// step). Record less often (a larger output interval) for longer runs.
pub const MAX_SAMPLES: f64 = 5e7;

/// The most plant substeps per sample period of [`Integrator::SampledData`].
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// A validated simulation configuration.
///
/// Deserialised through [`SimConfigFields`] and the same validation as [`new`](Self::new).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SimConfigFields<T>",
        into = "SimConfigFields<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SimConfig<T> {
    t_final: T,
    output_interval: T,
    integrator: Integrator<T>,
    divergence_bound: T,
    memory_limit: usize,
    step_limit: Option<usize>,
}

/// The least default step limit of the adaptive integrator ([`SimConfig::step_limit`]):
/// 10⁷ steps, seconds to a minute for the crate's arms.
pub const DEFAULT_STEP_LIMIT_FLOOR: usize = 10_000_000;

/// The default cap on a run's recording: 4 GiB.
pub const DEFAULT_MEMORY_LIMIT: usize = 4 << 30;

/// The serialised form of a [`SimConfig`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct SimConfigFields<T: Real> {
    /// End time.
    pub t_final: T,
    /// Recording interval.
    pub output_interval: T,
    /// The integrator.
    pub integrator: Integrator<T>,
    /// The divergence bound (10⁶ when absent).
    #[cfg_attr(feature = "serde", serde(default = "default_divergence_bound"))]
    pub divergence_bound: T,
    /// The recording's memory cap in bytes ([`DEFAULT_MEMORY_LIMIT`] when absent).
    #[cfg_attr(feature = "serde", serde(default = "default_memory_limit"))]
    pub memory_limit: usize,
    /// The adaptive integrator's step limit (≥ 1; the default rule of
    /// [`SimConfig::step_limit`] when absent).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "Option::is_none")
    )]
    pub step_limit: Option<usize>,
}

#[cfg(feature = "serde")]
fn default_divergence_bound<T: Real>() -> T {
    lit(1e6)
}

#[cfg(feature = "serde")]
fn default_memory_limit() -> usize {
    DEFAULT_MEMORY_LIMIT
}

impl<T: Real> TryFrom<SimConfigFields<T>> for SimConfig<T> {
    type Error = ParamError;
    fn try_from(f: SimConfigFields<T>) -> Result<Self, ParamError> {
        let c = Self::new(f.t_final, f.output_interval, f.integrator)?
            .with_divergence_bound(f.divergence_bound)?
            .with_memory_limit(f.memory_limit);
        match f.step_limit {
            Some(steps) => c.with_step_limit(steps),
            None => Ok(c),
        }
    }
}

impl<T: Real> From<SimConfig<T>> for SimConfigFields<T> {
    fn from(c: SimConfig<T>) -> Self {
        Self {
            t_final: c.t_final,
            output_interval: c.output_interval,
            integrator: c.integrator,
            divergence_bound: c.divergence_bound,
            memory_limit: c.memory_limit,
            step_limit: c.step_limit,
        }
    }
}

/// Steps of length `step` that reach `t_final`: t_final/step rounded when within 10⁻⁹
/// (relative) of an integer, else rounded up.
pub(crate) fn step_count(t_final: f64, step: f64) -> f64 {
    let n = t_final / step;
    let r = n.round();
    if (n - r).abs() < 1e-9 * n.max(1.0) {
        r
    } else {
        n.ceil()
    }
}

fn bounded_count(
    name: &'static str,
    n: f64,
    at_most: f64,
    requirement: &'static str,
) -> Result<(), ParamError> {
    if n >= 1.0 && n <= at_most {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value: n,
            requirement,
        })
    }
}

impl<T: Real> SimConfig<T> {
    /// Simulate on [0, `t_final`], recording every `output_interval`.
    ///
    /// For [`Integrator::Rk4`] and [`Integrator::SampledData`] the output interval must be
    /// an integer multiple of the step (or period) so records land on steps. A state
    /// entry above 10⁶ in magnitude counts as divergence (see
    /// [`with_divergence_bound`](Self::with_divergence_bound)).
    pub fn new(
        t_final: T,
        output_interval: T,
        integrator: Integrator<T>,
    ) -> Result<Self, ParamError> {
        check::positive("t_final", t_final)?;
        let step = match integrator {
            Integrator::Rk4 { step } => Some(check::positive("step", step)?),
            Integrator::SampledData { period, substeps } => {
                check::positive("period", period)?;
                check::at_least_one("substeps", substeps)?;
                if substeps > MAX_SUBSTEPS {
                    return Err(ParamError {
                        name: "substeps",
                        value: substeps as f64,
                        requirement: "at most 10⁶ per sample period",
                    });
                }
                Some(period)
            }
            Integrator::DormandPrince(tol) => {
                tol.validate()?;
                None
            }
        };
        check::positive("output_interval", output_interval)?;
        let (t, interval) = (to_f64(t_final), to_f64(output_interval));
        if let Some(step) = step {
            steps_per(output_interval, step)?;
            bounded_count(
                "t_final / step",
                step_count(t, to_f64(step)),
                MAX_STEPS,
                "at least 1 and at most 10¹⁰ steps (a step this long or short is refused before the run)",
            )?;
        }
        bounded_count(
            "t_final / output_interval",
            step_count(t, interval),
            MAX_SAMPLES,
            "at least 1 and at most 5·10⁷ recorded intervals",
        )?;
        Ok(Self {
            t_final,
            output_interval,
            integrator,
            divergence_bound: lit(1e6),
            memory_limit: DEFAULT_MEMORY_LIMIT,
            step_limit: None,
        })
    }

    /// Fixed-step RK4 with step `h`, recording every step.
    pub fn rk4(t_final: T, h: T) -> Result<Self, ParamError> {
        Self::new(t_final, h, Integrator::Rk4 { step: h })
    }

    /// Sets the magnitude above which a state entry counts as divergence (> 0).
    pub fn with_divergence_bound(mut self, bound: T) -> Result<Self, ParamError> {
        self.divergence_bound = check::positive("divergence_bound", bound)?;
        Ok(self)
    }

    /// Sets the largest recording (bytes) a run may allocate; a run whose recording would
    /// exceed it is refused before its first step (default [`DEFAULT_MEMORY_LIMIT`]).
    pub fn with_memory_limit(mut self, bytes: usize) -> Self {
        self.memory_limit = bytes;
        self
    }

    /// Caps the steps (accepted and rejected) the adaptive integrator
    /// ([`Integrator::DormandPrince`]) may try over the whole run (≥ 1): a run that needs
    /// more fails with [`FailureKind::StepLimit`](super::FailureKind::StepLimit), its time,
    /// state and trajectory so far, instead of crawling at a collapsing step size (a job
    /// array's task that hangs until its wall-time limit). The fixed-step integrators
    /// ignore it. The default is [`step_limit`](Self::step_limit)'s.
    pub fn with_step_limit(mut self, steps: usize) -> Result<Self, ParamError> {
        check::at_least_one("step_limit", steps)?;
        self.step_limit = Some(steps);
        Ok(self)
    }

    /// The adaptive integrator's step limit (`None` for the fixed-step integrators): the
    /// one set by [`with_step_limit`](Self::with_step_limit), else 100 times the fewest
    /// steps the run can take (t_final / max_step), and at least
    /// [`DEFAULT_STEP_LIMIT_FLOOR`].
    pub fn step_limit(&self) -> Option<usize> {
        let Integrator::DormandPrince(tol) = self.integrator else {
            return None;
        };
        Some(self.step_limit.unwrap_or_else(|| {
            let fewest = step_count(to_f64(self.t_final), to_f64(tol.max_step));
            // Saturating: an f64 past usize::MAX converts to usize::MAX.
            DEFAULT_STEP_LIMIT_FLOOR.max((100.0 * fewest) as usize)
        }))
    }

    /// The recording's memory cap in bytes.
    pub fn memory_limit(&self) -> usize {
        self.memory_limit
    }

    /// End time.
    pub fn t_final(&self) -> T {
        self.t_final
    }

    /// Recording interval.
    pub fn output_interval(&self) -> T {
        self.output_interval
    }

    /// The integrator.
    pub fn integrator(&self) -> &Integrator<T> {
        &self.integrator
    }

    /// The divergence bound.
    pub fn divergence_bound(&self) -> T {
        self.divergence_bound
    }

    /// Number of output intervals in [0, t_final] (the last one may be shorter).
    pub(crate) fn output_count(&self) -> usize {
        // Bounded by MAX_SAMPLES at construction.
        step_count(to_f64(self.t_final), to_f64(self.output_interval)) as usize
    }
}

/// `interval / step` as an integer, or an error if it is not (nearly) one.
pub(crate) fn steps_per<T: Real>(interval: T, step: T) -> Result<usize, ParamError> {
    let n = to_f64(interval) / to_f64(step);
    let r = n.round();
    if r >= 1.0 && (n - r).abs() <= 1e-6 * r {
        Ok(r as usize)
    } else {
        Err(ParamError {
            name: "output_interval",
            value: to_f64(interval),
            requirement: "an integer multiple (>= 1) of the integration step / sample period",
        })
    }
}
