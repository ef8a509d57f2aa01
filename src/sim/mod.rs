//! Closed-loop simulation: fixed-step RK4, adaptive Dormand–Prince 5(4), and
//! sampled-data control with zero-order hold.

mod closed_loop;
mod config;
mod error;
pub mod ode;
mod trajectory;

pub use closed_loop::{ClosedLoop, LoopEvaluation, LoopState, StateOf};
pub use config::{
    DEFAULT_MEMORY_LIMIT, DEFAULT_STEP_LIMIT_FLOOR, Integrator, MAX_SAMPLES, MAX_STEPS,
    MAX_SUBSTEPS, SimConfig, SimConfigFields,
};
pub use error::{FailureKind, SimError, SimFailure};
pub use ode::{OdeState, StepStats, Tolerances};
pub use trajectory::{Sample, SampleRef, TRUE_DISTURBANCE, Trajectory};
