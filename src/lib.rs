//! # slidemode
//!
//! Design, simulate and verify sliding-mode controllers (SMC) for robot manipulators.
//!
//! The crate starts from one article — an adaptive *modified reaching law* SMC with a
//! disturbance observer for a 2-DOF arm — and generalises it into small traits that
//! compose, generic over the scalar `T` ([`Real`]: `f32`, `f64`) and the number of
//! joints `N`:
//!
//! | trait | job | paper |
//! |---|---|---|
//! | [`RobotModel`] | nominal M0, C0, G0 → Q(x), P(x) | Eq. 2–4 |
//! | [`Plant`](plants::Plant) | the true arm the simulator integrates | Eq. 1–3 |
//! | [`Observer`](observers::Observer) | estimate of the lumped disturbance F | Eq. 6–11 |
//! | [`SlidingSurface`](surfaces::SlidingSurface) | s from the tracking errors | Eq. 5, 15, 16 |
//! | [`ReachingLaw`](laws::ReachingLaw) | the desired ṡ | Eq. 13, 14, 30, 31 |
//! | [`AdaptationLaw`](adaptation::AdaptationLaw) | the switching gain's evolution | Eq. 17 |
//! | [`Controller`](controller::Controller) | u = u_eq + u_sw | Eq. 20–22 |
//!
//! ## Composing a controller
//!
//! The paper's controller (DO + modified reaching law + Eq. 17 adaptation) on its arm;
//! swap any part — e.g. `NewExponentialReachingLaw`, `FixedGain`, `NullObserver` — and
//! the rest is unchanged:
//!
//! ```
//! use slidemode::adaptation::{DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams};
//! use slidemode::{controller::SlidingModeController, laws::*, observers::DisturbanceObserver};
//! use slidemode::{plants::TwoLinkArm, scenario::PaperScenario, sim::*, surfaces::LinearSurface};
//!
//! let sc = PaperScenario::<f64>::paper(); // §5: plant, d(t), q_d(t), q(0), gains
//! let law = ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::tanh(70.0)?))?;
//! let adaptation = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?; // Eq. (17), ξ = 2.5
//! let controller = SlidingModeController::new(TwoLinkArm::new(sc.arm)?, LinearSurface::uniform(3.0)?,
//!     law, adaptation, DisturbanceObserver::uniform(40.0)?); // Eq. (20)–(22), (11)
//! let traj = ClosedLoop::new(sc.plant()?, controller, sc.reference())
//!     .simulate(sc.initial_state(), &SimConfig::rk4(5.0, 1e-3)?)?;
//! assert!(traj.last().unwrap().e1().amax() < 0.05); // tracking within 0.05 rad at t = 5 s
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The controller side and the fixed-size rigid-body chain (`dynamics::SerialChain`) are
//! `no_std` (disable the default `std` feature; the chain's description needs `alloc`);
//! the simulator, metrics, scenarios and the run-time-DOF chain need `std`.
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

extern crate alloc;

pub mod adaptation;
pub mod context;
pub mod controller;
pub mod dynamics;
pub mod error;
pub mod laws;
#[cfg(feature = "std")]
pub mod metrics;
pub mod model;
pub mod observers;
pub mod plants;
pub mod reference;
pub mod scalar;
#[cfg(feature = "std")]
pub mod scenario;
pub mod sensors;
#[cfg(feature = "std")]
pub mod sim;
pub mod state;
pub mod surfaces;
#[cfg(feature = "verify")]
pub mod verify;

pub use error::{ModelError, ParamError};
pub use model::RobotModel;
pub use scalar::Real;
