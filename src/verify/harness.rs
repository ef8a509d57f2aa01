//! The verification harness: a scalar RK4 integrator that reports when |s| first
//! reaches a band, and the bounded disturbance signals it is driven with.

use crate::sim::ode::{OdeState, rk4_step_from};
use core::convert::Infallible;
use core::f64::consts::PI;
use nalgebra::Vector1;

/// A disturbance F̃(t, s) with |F̃| ≤ δ, as the checkers feed it to a scalar channel
/// ṡ = r(s) + F̃. Each value is a fraction of the bound δ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DisturbanceSignal {
    /// F̃ = δ·sgn(s): always pushes s away from the surface (the worst case).
    Adversarial,
    /// F̃ = a·δ, |a| ≤ 1.
    Constant(f64),
    /// F̃ = a·δ·sin(ω t + φ), |a| ≤ 1.
    Sinusoid {
        /// a ∈ [−1, 1].
        amplitude: f64,
        /// ω (rad/s).
        omega: f64,
        /// φ (rad).
        phase: f64,
    },
}

impl DisturbanceSignal {
    /// F̃ / δ at time t and sliding value s (in [−1, 1]).
    pub fn fraction(&self, t: f64, s: f64) -> f64 {
        match *self {
            Self::Adversarial => crate::laws::sign(s),
            Self::Constant(a) => a.clamp(-1.0, 1.0),
            Self::Sinusoid {
                amplitude,
                omega,
                phase,
            } => amplitude.clamp(-1.0, 1.0) * (omega * t + phase).sin(),
        }
    }

    /// A short description, for counterexamples.
    pub fn describe(&self) -> std::string::String {
        match *self {
            Self::Adversarial => "F̃ = δ·sgn(s) (adversarial)".into(),
            Self::Constant(a) => std::format!("F̃ = {a:.4}·δ (constant)"),
            Self::Sinusoid {
                amplitude,
                omega,
                phase,
            } => {
                std::format!(
                    "F̃ = {amplitude:.4}·δ·sin({omega:.4}·t + {:.4}π)",
                    phase / PI
                )
            }
        }
    }
}

/// When a simulated |s| first reached the band: within the RK4 step [t_before, t_after].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Start of the step during which |s| reached ε (or s crossed 0): the reaching time
    /// is at least this.
    pub t_before: f64,
    /// End of that step: the reaching time is at most this.
    pub t_after: f64,
    /// Steps taken.
    pub steps: u32,
}

/// The outcome of [`simulate_reaching`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReachOutcome {
    /// |s| reached ε within the horizon.
    Reached(Reach),
    /// |s| was still above ε at the horizon; `s` is its value there.
    NotReached {
        /// s at the horizon.
        s: f64,
    },
    /// The step budget ran out first (the harness, not the law, gave up).
    BudgetExhausted {
        /// Time reached.
        t: f64,
        /// s there.
        s: f64,
    },
}

/// Step-size policy of [`simulate_reaching`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepPolicy {
    /// The largest step h_max.
    pub max_step: f64,
    /// The largest relative change of s per step: h ≤ `max_relative_change`·|s|/|ṡ|, so
    /// RK4's stages never cross s = 0 and stay accurate as |s| shrinks.
    pub max_relative_change: f64,
    /// Step budget.
    pub max_steps: u32,
}

/// One classical RK4 step of ẏ = f(t, y) from its first stage k1 = f(t, y): the crate's
/// [`rk4_step_from`] (Kutta 1901; its order is measured in tests/integrator_suite.rs) for a
/// right-hand side that cannot fail. The checkers' own simulations all step with it.
pub(crate) fn rk4<S: OdeState<f64>>(f: impl Fn(f64, &S) -> S, t: f64, y: &S, h: f64, k1: &S) -> S {
    let Ok(next) = rk4_step_from(&mut |t, y: &S| Ok::<_, Infallible>(f(t, y)), t, y, h, k1);
    next
}

/// Integrates the scalar ODE ṡ = f(t, s) from s(0) = s0 with classical RK4 until |s| ≤ ε
/// or s changes sign (it then crossed the band inside the step), or t reaches `horizon`.
///
/// The step is h = min(h_max, ρ·|s|/|ṡ|, ρ/|∂ṡ/∂s|, horizon − t) (ρ =
/// `max_relative_change`, ∂ṡ/∂s by a one-sided difference): fixed far from the band,
/// shrinking geometrically as s approaches 0, so a discontinuous right-hand side (sgn)
/// is only ever evaluated on one side of s = 0, and short against the local time
/// constant, so RK4's error per step stays ~ρ⁵/120 (a tight bound is met to ~1e-9).
/// Requires ε > 0. Allocation-free.
pub fn simulate_reaching(
    f: impl Fn(f64, f64) -> f64,
    s0: f64,
    epsilon: f64,
    horizon: f64,
    policy: &StepPolicy,
) -> ReachOutcome {
    let (mut t, mut s) = (0.0_f64, s0);
    if s.abs() <= epsilon {
        return ReachOutcome::Reached(Reach {
            t_before: 0.0,
            t_after: 0.0,
            steps: 0,
        });
    }
    let mut steps = 0_u32;
    while t < horizon {
        if steps >= policy.max_steps {
            return ReachOutcome::BudgetExhausted { t, s };
        }
        let rate = f(t, s);
        let mut h = policy.max_step.min(horizon - t);
        if rate != 0.0 {
            h = h.min(policy.max_relative_change * s.abs() / rate.abs());
        }
        let ds = 1e-6 * s.abs();
        let jacobian = ((f(t, s + ds) - rate) / ds).abs();
        if jacobian > 0.0 && jacobian.is_finite() {
            h = h.min(policy.max_relative_change / jacobian);
        }
        let scalar = |t: f64, s: &Vector1<f64>| Vector1::new(f(t, s[0]));
        let next = rk4(scalar, t, &Vector1::new(s), h, &Vector1::new(rate))[0];
        steps += 1;
        if next.abs() <= epsilon || next.signum() != s.signum() {
            return ReachOutcome::Reached(Reach {
                t_before: t,
                t_after: t + h,
                steps,
            });
        }
        t += h;
        s = next;
    }
    ReachOutcome::NotReached { s }
}
