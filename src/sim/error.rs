//! The error of a failed run: what failed, when, in which state, and what was recorded.

use super::trajectory::Trajectory;
use crate::error::ModelError;
use crate::scalar::{Real, to_f64};
use crate::state::JointState;
use core::fmt;
use std::vec::Vec;

/// What stopped a run.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum FailureKind<T> {
    /// A state entry became non-finite or exceeded the divergence bound.
    Diverged,
    /// The model or plant could not be evaluated (e.g. a singular mass matrix).
    Model(ModelError),
    /// The controller exposed different signals than at the first sample.
    InconsistentSignals,
    /// A value became NaN or infinite; `source` names where it first appeared
    /// ("initial state", "reference", "control", "plant acceleration",
    /// "controller state rate" or "state").
    NonFinite {
        /// The component whose output was not finite.
        source: &'static str,
    },
    /// The recording would need more memory than the configuration allows
    /// ([`SimConfig::with_memory_limit`](super::SimConfig::with_memory_limit)); refused
    /// before the first step.
    RecordingTooLarge {
        /// Bytes the recording would need.
        bytes: usize,
        /// The limit.
        limit: usize,
    },
    /// The adaptive integrator's step fell below its minimum (step `h`).
    StepSizeUnderflow {
        /// The rejected step.
        h: T,
    },
    /// The adaptive integrator tried as many steps as
    /// [`SimConfig::with_step_limit`](super::SimConfig::with_step_limit) allows.
    StepLimit {
        /// Steps tried (accepted and rejected).
        steps: usize,
    },
}

/// The details of a failed run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimFailure<T: Real, const N: usize> {
    /// What failed.
    pub kind: FailureKind<T>,
    /// The time of the failure (the start of the failing step).
    pub t: T,
    /// The plant state at that time.
    pub state: JointState<T, N>,
    /// The controller's state at that time, as its components in the order of
    /// [`OdeState::values`](crate::state::OdeState::values).
    pub controller: Vec<T>,
    /// Everything recorded up to the failure.
    pub trajectory: Trajectory<T, N>,
}

/// A run that failed; nothing is lost: the failure holds the trajectory so far.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct SimError<T: Real, const N: usize>(pub Box<SimFailure<T, N>>);

impl<T: Real, const N: usize> SimError<T, N> {
    /// What failed.
    pub fn kind(&self) -> FailureKind<T> {
        self.0.kind
    }

    /// When it failed.
    pub fn time(&self) -> T {
        self.0.t
    }

    /// The plant state at the failure.
    pub fn state(&self) -> &JointState<T, N> {
        &self.0.state
    }

    /// The trajectory recorded before the failure.
    pub fn trajectory(&self) -> &Trajectory<T, N> {
        &self.0.trajectory
    }

    /// Takes the trajectory recorded before the failure.
    pub fn into_trajectory(self) -> Trajectory<T, N> {
        self.0.trajectory
    }
}

struct Vector<'a, T>(&'a [T]);

impl<T: Real> fmt::Display for Vector<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, v) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{:.6e}", to_f64(*v))?;
        }
        f.write_str("]")
    }
}

impl<T: Real, const N: usize> fmt::Display for SimFailure<T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.kind {
            FailureKind::Diverged => write!(f, "simulation diverged")?,
            FailureKind::Model(e) => write!(f, "model evaluation failed ({e})")?,
            FailureKind::NonFinite { source } => {
                write!(f, "a non-finite value appeared in the {source}")?
            }
            FailureKind::RecordingTooLarge { bytes, limit } => write!(
                f,
                "the recording would take {bytes} bytes, above the limit of {limit}"
            )?,
            FailureKind::InconsistentSignals => write!(
                f,
                "the controller's recorded signals changed during the run"
            )?,
            FailureKind::StepSizeUnderflow { h } => write!(
                f,
                "adaptive step size fell to {:.3e} below its minimum",
                to_f64(h)
            )?,
            FailureKind::StepLimit { steps } => write!(
                f,
                "the adaptive integrator reached its limit of {steps} steps"
            )?,
        }
        write!(
            f,
            " at t = {}: q = {}, q̇ = {}, controller state = {} ({} samples recorded)",
            self.t,
            Vector(self.state.q.as_slice()),
            Vector(self.state.qd.as_slice()),
            Vector(&self.controller),
            self.trajectory.len()
        )
    }
}
