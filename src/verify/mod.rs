//! Executable stability claims: property checks for reaching laws, adaptation laws,
//! observers and models — the crate's own and a user's.
//!
//! Every claim the article makes (Lemma 1, Lemma 2, Theorem 1, Remark 2, Assumption 1;
//! Eq. 23–27), and the classical ones of the other laws, is a check here that takes the
//! component under test, draws random cases with proptest, and returns a [`Report`] or,
//! shrunk, a [`Counterexample`] that prints the inputs (s, gains, disturbance), the
//! measured value (V̇, a reaching time, …) and the bound it broke.
//!
//! | claim | component states | checker |
//! |---|---|---|
//! | reaching condition, V̇ ≤ −η\|s\|, finite-time bound, oddness, continuity | [`ReachingGuarantee`] | [`check_reaching_law`] |
//! | Theorem 1: V̇ ≤ −η‖s‖₁ for V = ½sᵀs + K̃ᵀK̃/(2ξ) under Assumption 1 | [`AdaptationGuarantee`] | [`check_adaptive_lyapunov`] |
//! | Lemma 2: F̃ decays as e^{−kt}, stays within sup\|Ḟ\|/k | [`ObserverGuarantee`] | [`check_observer`] |
//! | Chen et al. 2000: V̇ = −d̃ᵀ(X + Xᵀ − XᵀṀ0X)d̃ for a constant torque d | [`ChenGuarantee`] | [`check_chen_convergence`] |
//! | observers: exact linear error dynamics (DO, NDO, ESO, HGO), finite-time exactness (Levant, FTDO) | [`ConvergenceGuarantee`] | [`check_observer_convergence`] |
//! | M(q) symmetric positive definite; Ṁ − 2C skew | — | [`check_mass_matrix`], [`check_skew_symmetry`] |
//! | closed loop: s enters the band in time and stays; \|e1\| ends within ε/c | [`ReachingGuarantee`] | [`check_closed_loop`], [`check_trajectory`] |
//! | super-twisting: V̇ ≤ −γV^{1/2}, reaching within 2V0^{1/2}/γ (Moreno & Osorio 2012) | [`SuperTwistingGuarantee`] | [`check_super_twisting`] |
//! | adaptive gain in its interval (σ-modification, projection) | [`GainIntervalGuarantee`] | [`check_gain_interval`] |
//! | Plestan et al. (2010): min(K(0), μ) ≤ K ≤ bound | — | [`check_plestan_gain`] |
//! | anti-windup: under input saturation the closed loop's gain stays in [K_min, K_max] | — | [`check_saturated_gain`] |
//! | surfaces: e2 = v(e1) lies on s = 0; ṡ = Γë1 + ψ; on s = 0, e1 reaches 0 (or the band) by the claimed time | [`SurfaceGuarantee`] | [`check_surface`] |
//! | Lemma 1's settling time V^{1−η}(0)/(μ(1−η)) | — | [`lemma1_settling_time`] |
//!
//! A user's law needs one `impl ReachingLaw` and one `impl ReachingGuarantee` (its
//! reaching speed g(|s|; K) and whether it is continuous); then
//! `check_reaching_law(&law, &law, &ReachingCheckConfig::default())` verifies it
//! (see `examples/verify_custom_law.rs` and `docs/verification.md`).
//!
//! Each checker also exists pointwise (`check_*_case`, `*_at`) for use inside a
//! `proptest!` block with the [`strategies`], and [`run_cases`] runs any pointwise check
//! with shrinking and a readable counterexample. Case counts default to 64 (or
//! `PROPTEST_CASES`); runs are seeded, hence reproducible.
//!
//! Everything here computes in `f64`.

// The checks are written `!(measured <= bound)` on purpose: a NaN must fail them.
#![allow(
    clippy::neg_cmp_op_on_partial_ord,
    reason = "a NaN measurement must fail the check"
)]

mod adaptive;
mod chen;
mod closed_loop;
mod counterexample;
mod gain_bound;
mod guarantee;
mod guarantees;
mod guarantees_laws;
pub mod harness;
mod model;
mod observer;
mod observer_convergence;
pub mod quadrature;
mod reaching;
mod runner;
mod saturated_gain;
pub mod strategies;
mod super_twisting;
mod surface;

pub use adaptive::{
    AdaptationGuarantee, AdaptiveCase, AdaptiveCheckConfig, GainRegion, SlidingRegion,
    adaptive_case, check_adaptive_case, check_adaptive_lyapunov,
};
pub use chen::{
    ChenCase, ChenCheckConfig, ChenGuarantee, check_chen_case, check_chen_convergence, chen_case,
};
pub use closed_loop::{
    ClosedLoopCase, ClosedLoopCheckConfig, ClosedLoopClaim, ClosedLoopVerdict, check_closed_loop,
    check_trajectory, closed_loop_case,
};
pub use counterexample::{Counterexample, Property, PropertyTally, Relation, Report, Value};
pub use gain_bound::{
    GainIntervalCase, GainIntervalCheckConfig, GainIntervalGuarantee, PlestanCase,
    PlestanCheckConfig, check_gain_interval, check_gain_interval_case, check_plestan_case,
    check_plestan_gain,
};
pub use guarantee::{
    ReachingGuarantee, integrated_reaching_time, lemma1_settling_time, monotone_band,
};
pub use guarantees::{assumption1_reaching_time_bound, eq27_reaching_time_bound};
pub use model::{
    ModelCheckConfig, check_mass_matrix, check_skew_symmetry, mass_matrix_at, skew_symmetry_at,
};
pub use observer::{
    MAX_OBSERVER_STEPS, ObserverCase, ObserverCheckConfig, ObserverGuarantee, check_observer,
    check_observer_case, observer_case,
};
pub use observer_convergence::{
    ConvergenceCheckConfig, ConvergenceClaim, ConvergenceGuarantee, FTDO_SETTLING, LEVANT_SETTLING,
    MAX_LINEAR_ORDER, check_convergence_case, check_observer_convergence,
};
pub use reaching::{
    ReachingCase, ReachingCheckConfig, check_reaching_case, check_reaching_law, reaching_case,
};
pub use runner::{VerifyError, cases, run_cases};
pub use saturated_gain::{SaturatedGainCase, SaturatedGainCheckConfig, check_saturated_gain};
pub use super_twisting::{
    AdaptiveSuperTwistingCase, AdaptiveSuperTwistingCheckConfig, Perturbation, SuperTwistingCase,
    SuperTwistingCheckConfig, SuperTwistingGuarantee, adaptive_super_twisting_case,
    check_adaptive_super_twisting, check_adaptive_super_twisting_case,
    check_adaptive_super_twisting_law, check_super_twisting, check_super_twisting_case,
    super_twisting_case,
};
pub use surface::{
    SurfaceCase, SurfaceCheckConfig, SurfaceGuarantee, check_surface, check_surface_case,
    surface_case,
};
