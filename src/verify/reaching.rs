//! Checks a reaching law against its [`ReachingGuarantee`]: oddness, continuity, the
//! reaching condition, the Lyapunov decrease and the finite-time reaching bound.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::guarantee::ReachingGuarantee;
use super::harness::{DisturbanceSignal, ReachOutcome, StepPolicy, simulate_reaching};
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::error::{ParamError, check};
use crate::laws::{ReachingContext, ReachingLaw, sign};
use crate::state::{JointState, TrackingError};
use nalgebra::SVector;
use proptest::prelude::*;
use std::format;

/// One random case of [`check_reaching_law`]: a sliding vector, a gain, a disturbance
/// within its bound, a context, and what the reaching-time simulation starts from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachingCase<const N: usize> {
    /// s, the point the pointwise properties are evaluated at and the reaching
    /// simulation of each joint starts from.
    pub s: SVector<f64, N>,
    /// The gain Kᵢ (the same for every joint).
    pub gain: f64,
    /// δ ≥ 0, the bound |F̃ᵢ| ≤ δ.
    pub disturbance_bound: f64,
    /// aᵢ ∈ [−1, 1]: the pointwise disturbance is F̃ᵢ = aᵢ·δ·sgn(sᵢ) (aᵢ = 1: worst case).
    pub alignment: SVector<f64, N>,
    /// Tracking errors handed to the law (NRL's X is built from them).
    pub error: TrackingError<f64, N>,
    /// State handed to the law.
    pub state: JointState<f64, N>,
    /// f ∈ (0, 1): the simulated target band is ε = b + f·(|sᵢ| − b), b the law's band.
    pub target_fraction: f64,
    /// The disturbance of the reaching simulation. A sinusoid's ω is given in radians
    /// per reaching-time bound (so its period scales with the bound of each joint): the
    /// simulation uses ω / bound.
    pub signal: DisturbanceSignal,
}

impl<const N: usize> ReachingCase<N> {
    /// F̃ at the pointwise evaluation: aᵢ·δ·sgn(sᵢ).
    pub fn disturbance(&self) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.alignment[i] * self.disturbance_bound * sign(self.s[i]))
    }
}

/// What [`check_reaching_law`] samples and how finely it simulates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReachingCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed: the same seed draws the same cases.
    pub seed: u64,
    /// Gain range [K_min, K_max], log-uniform.
    pub gain: (f64, f64),
    /// Disturbance bound as a fraction of the gain: δ = ρK with ρ = 0 one time in five,
    /// else log-uniform in this range.
    pub disturbance_ratio: (f64, f64),
    /// |sᵢ| range, log-uniform (default 1e-9 to 1e3).
    pub sliding: (f64, f64),
    /// |e1ᵢ|, |e2ᵢ| ≤ this in the context.
    pub error: f64,
    /// (|qᵢ| max, |q̇ᵢ| max) in the context.
    pub state: (f64, f64),
    /// The reaching simulation takes at least this many steps per bound (h ≤ bound/steps).
    pub steps: u32,
}

impl Default for ReachingCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x5eed_5eed,
            gain: (0.1, 50.0),
            disturbance_ratio: (1e-6, 0.9),
            sliding: (1e-9, 1e3),
            error: 2.0,
            state: (core::f64::consts::PI, 5.0),
            steps: 400,
        }
    }
}

impl ReachingCheckConfig {
    /// Checks the ranges (positive, min ≤ max), cases ≥ 1 and steps ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("gain", self.gain)?;
        check::positive_range("disturbance_ratio", self.disturbance_ratio)?;
        check::positive_range("sliding", self.sliding)?;
        check::non_negative("error", self.error)?;
        check::non_negative("state.q", self.state.0)?;
        check::non_negative("state.qd", self.state.1)?;
        check::at_least_one("cases", self.cases)?;
        check::at_least_one("steps", self.steps)?;
        Ok(())
    }
}

/// The strategy [`check_reaching_law`] draws its cases from. Assumes a validated config.
pub fn reaching_case<const N: usize>(
    config: &ReachingCheckConfig,
) -> impl Strategy<Value = ReachingCase<N>> + use<N> {
    let ratio = prop_oneof![
        4 => strategies::magnitude(config.disturbance_ratio.0, config.disturbance_ratio.1),
        1 => Just(0.0),
    ];
    (
        strategies::sliding_vector::<N>(config.sliding.0, config.sliding.1),
        strategies::gain(config.gain.0, config.gain.1),
        ratio,
        strategies::alignment_vector::<N>(),
        strategies::tracking_error::<N>(config.error),
        strategies::joint_state::<N>(config.state.0, config.state.1),
        strategies::magnitude(1e-6, 0.5),
        strategies::disturbance_signal((1.0, 300.0)),
    )
        .prop_map(
            |(s, gain, ratio, alignment, error, state, target_fraction, signal)| ReachingCase {
                s,
                gain,
                disturbance_bound: ratio * gain,
                alignment,
                error,
                state,
                target_fraction,
                signal,
            },
        )
}

/// Relative tolerance of the simulated reaching time against the bound.
const TIME_TOLERANCE: f64 = 1e-4;

/// The small and large half-widths of the continuity test, relative to |sᵢ| (see
/// [`check_reaching_case`]).
const JUMP_SMALL: f64 = 1e-12;
const JUMP_LARGE: f64 = 1e-3;

fn jump<L: ReachingLaw<f64, N, State = ()> + ?Sized, const N: usize>(
    law: &L,
    ctx: &ReachingContext<'_, f64, N>,
    s: &SVector<f64, N>,
    i: usize,
    at: f64,
    h: f64,
) -> f64 {
    let (mut a, mut b) = (*s, *s);
    a[i] = at + h;
    b[i] = at - h;
    (law.rate(&a, ctx) - law.rate(&b, ctx)).amax()
}

/// Evaluates every claim of `guarantee` for `law` on one case, recording slacks in
/// `report`. For use inside a user's own `proptest!` with [`reaching_case`].
///
/// Per joint i (K = `case.gain`, δ = `case.disturbance_bound`, b = band(K, δ)):
/// - oddness: ‖r(−s) + r(s)‖∞ ≤ 1e-12·(1 + ‖r(s)‖∞);
/// - continuity: the jump J(h) = ‖r(s + h eᵢ) − r(s − h eᵢ)‖∞ at p = sᵢ (and at p = 0 if
///   the law claims continuity) shrinks as h goes from 1e-3 to 1e-12 (times |sᵢ| at
///   p = sᵢ, times 1 at p = 0): J(small) ≤ 1e-2·J(large) + 1e-9(1 + ‖r‖∞). A jump keeps J
///   constant; a Hölder-continuous law of exponent > 2/9 passes;
/// - decrease: with F̃ᵢ = aᵢδ sgn(sᵢ), sᵢṡᵢ ≤ −η(|sᵢ|)|sᵢ| + 1e-12·|sᵢ|(|rᵢ| + δ) for every
///   sᵢ ≠ 0 (η = `decrease_rate`, negative inside the band);
/// - reaching condition: sᵢṡᵢ < 0 when |sᵢ| > b(1 + 1e-9);
/// - reaching time: from sᵢ, with the other joints frozen and F̃ = δ·signal(t, s), the RK4
///   harness reaches |sᵢ| ≤ ε = b + f(|sᵢ| − b) > 0 (a claimed time ≤ 0 or NaN is
///   refuted outright, since |sᵢ| > ε) in a step that starts no later than
///   (1 + 1e-4)·bound (h ≤ bound/`steps`, ≤ 0.5 % change of s and 0.005 local time
///   constants per step, 0.1/ω for a sinusoid; the 1e-4 covers RK4's loss of order where
///   r has a kink, e.g. saturation at |s| = Φ).
pub fn check_reaching_case<L, G, const N: usize>(
    law: &L,
    guarantee: &G,
    case: &ReachingCase<N>,
    steps: u32,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    L: ReachingLaw<f64, N, State = ()> + ?Sized,
    G: ReachingGuarantee<f64> + ?Sized,
{
    let gain_vec = SVector::<f64, N>::repeat(case.gain);
    let ctx = ReachingContext {
        gain: &gain_vec,
        error: &case.error,
        state: &case.state,
        law_state: &(),
    };
    let s = case.s;
    let (k, delta) = (case.gain, case.disturbance_bound);
    let r = law.rate(&s, &ctx);
    let f_tilde = case.disturbance();
    let base = |c: Counterexample| {
        c.with("s", s)
            .with("K", k)
            .with("δ", delta)
            .with("F̃", f_tilde)
    };

    // Oddness.
    let r_neg = law.rate(&(-s), &ctx);
    let odd = (r_neg + r).amax();
    let odd_tol = 1e-12 * (1.0 + r.amax());
    report.record(Property::Oddness, odd_tol - odd);
    if !(odd <= odd_tol) {
        return Err(base(Counterexample::new(
            Property::Oddness,
            ("‖r(−s) + r(s)‖∞", odd),
            Relation::AtMost,
            odd_tol,
            "1e-12·(1 + ‖r(s)‖∞)",
        ))
        .with("r(s)", r)
        .with("r(−s)", r_neg));
    }

    // Continuity.
    let noise = 1e-9 * (1.0 + r.amax());
    for i in 0..N {
        let mut points = [(s[i], s[i].abs()), (0.0, 1.0)];
        let count = if guarantee.is_continuous() { 2 } else { 1 };
        for (at, scale) in points.iter_mut().take(count) {
            let small = jump(law, &ctx, &s, i, *at, JUMP_SMALL * *scale);
            let large = jump(law, &ctx, &s, i, *at, JUMP_LARGE * *scale);
            let allowed = 1e-2 * large + noise;
            report.record(Property::Continuity, allowed - small);
            if !(small <= allowed) {
                let note = if *at == 0.0 {
                    "the guarantee claims continuity at s = 0 (is_continuous), but r jumps there"
                } else {
                    "r jumps away from s = 0"
                };
                return Err(base(Counterexample::new(
                    Property::Continuity,
                    ("jump J(h_small)", small),
                    Relation::AtMost,
                    allowed,
                    "1e-2·J(h_large) + 1e-9·(1 + ‖r‖∞)",
                ))
                .with("joint", i as f64)
                .with("at sᵢ =", *at)
                .with("h_small", JUMP_SMALL * *scale)
                .with("J(h_large)", large)
                .note(note));
            }
        }
    }

    // Decrease and reaching condition.
    let band = guarantee.band(k, delta);
    for i in 0..N {
        if s[i] == 0.0 {
            continue;
        }
        let x = s[i].abs();
        let v_dot = s[i] * (r[i] + f_tilde[i]);
        let eta = guarantee.decrease_rate(k, delta, x);
        let bound = -eta * x;
        let tol = 1e-12 * x * (r[i].abs() + delta);
        report.record(Property::LyapunovDecrease, bound + tol - v_dot);
        if !(v_dot <= bound + tol) {
            return Err(base(Counterexample::new(
                Property::LyapunovDecrease,
                ("V̇ᵢ = sᵢ·ṡᵢ", v_dot),
                Relation::AtMost,
                bound,
                "−η(|sᵢ|)·|sᵢ| with η = g(|sᵢ|; K) − δ",
            ))
            .with("joint", i as f64)
            .with("η(|sᵢ|)", eta)
            .with("rᵢ(s)", r[i]));
        }
        if let Some(b) = band
            && x > b * (1.0 + 1e-9)
        {
            report.record(Property::ReachingCondition, -v_dot);
            if !(v_dot < 0.0) {
                return Err(base(Counterexample::new(
                    Property::ReachingCondition,
                    ("sᵢ·ṡᵢ", v_dot),
                    Relation::Below,
                    0.0,
                    "0 outside the band",
                ))
                .with("joint", i as f64)
                .with("band b", b));
            }
        }
    }

    // Finite-time reaching, one joint at a time.
    let Some(b) = band else {
        report.declare(Property::ReachingTime);
        return Ok(());
    };
    for i in 0..N {
        let x0 = s[i].abs();
        if x0 <= b {
            continue;
        }
        let epsilon = b + case.target_fraction * (x0 - b);
        let Some(bound) = guarantee.reaching_time_bound(k, s[i], delta, epsilon) else {
            continue;
        };
        // ε = 0 (f = 0 on a band of 0) cannot be reached by a numerical run.
        if !(epsilon > 0.0) {
            continue;
        }
        if !(bound > 0.0) {
            // |sᵢ| > ε, so no time at all (or NaN) is a claim no run can meet.
            return Err(base(Counterexample::new(
                Property::ReachingTime,
                ("claimed t(|s| ≤ ε)", bound),
                Relation::Above,
                0.0,
                "0: |s0| > ε takes time",
            ))
            .with("joint", i as f64)
            .with("s0", s[i])
            .with("ε", epsilon)
            .with("band b", b));
        }
        let signal = match case.signal {
            DisturbanceSignal::Sinusoid {
                amplitude,
                omega,
                phase,
            } => DisturbanceSignal::Sinusoid {
                amplitude,
                omega: omega / bound,
                phase,
            },
            other => other,
        };
        let rate = |t: f64, xi: f64| {
            let mut si = s;
            si[i] = xi;
            law.rate(&si, &ctx)[i] + delta * signal.fraction(t, xi)
        };
        let mut max_step = bound / f64::from(steps);
        if let DisturbanceSignal::Sinusoid { omega, .. } = signal {
            max_step = max_step.min(0.1 / omega);
        }
        let policy = StepPolicy {
            max_step,
            max_relative_change: 0.005,
            max_steps: 200_000,
        };
        let horizon = bound * (1.0 + TIME_TOLERANCE);
        let with_inputs = |c: Counterexample| {
            base(c)
                .with("joint", i as f64)
                .with("s0", s[i])
                .with("ε", epsilon)
                .with("band b", b)
                .with("disturbance", signal.describe())
        };
        match simulate_reaching(rate, s[i], epsilon, horizon, &policy) {
            ReachOutcome::Reached(reach) => {
                report.record(Property::ReachingTime, bound - reach.t_before);
            }
            ReachOutcome::NotReached { s: s_end } => {
                return Err(with_inputs(Counterexample::new(
                    Property::ReachingTime,
                    ("t(|s| ≤ ε)", f64::INFINITY),
                    Relation::AtMost,
                    bound,
                    "the law's reaching_time_bound",
                ))
                .note(format!(
                    "|s| was still {:.6e} > ε at t = {horizon:.6e}",
                    s_end.abs()
                )));
            }
            ReachOutcome::BudgetExhausted { t, s: s_end } => {
                return Err(with_inputs(Counterexample::new(
                    Property::Harness,
                    ("t reached", t),
                    Relation::AtMost,
                    horizon,
                    "the horizon",
                ))
                .note(format!(
                    "the harness used its 2e5 steps before t = {horizon:.6e} (s = {s_end:.6e})"
                )));
            }
        }
    }
    Ok(())
}

/// Checks every claim of `guarantee` for `law` on `config.cases` random cases
/// (see [`check_reaching_case`] for what is checked and with which tolerances).
///
/// A law that implements [`ReachingGuarantee`] itself is passed twice:
/// `check_reaching_law(&law, &law, &config)`; a separate `guarantee` checks a law against
/// a claim made elsewhere.
///
/// ```
/// use slidemode::laws::{ConstantRateReachingLaw, Switching};
/// use slidemode::verify::{ReachingCheckConfig, check_reaching_law};
///
/// let law = ConstantRateReachingLaw::new(Switching::Sign)?;
/// let config = ReachingCheckConfig { cases: 16, ..Default::default() };
/// let report = check_reaching_law::<_, _, 2>(&law, &law, &config)?;
/// println!("{report}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_reaching_law<L, G, const N: usize>(
    law: &L,
    guarantee: &G,
    config: &ReachingCheckConfig,
) -> Result<Report, VerifyError>
where
    L: ReachingLaw<f64, N, State = ()> + ?Sized,
    G: ReachingGuarantee<f64> + ?Sized,
{
    config.validate()?;
    let strategy = reaching_case::<N>(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_reaching_case(law, guarantee, case, config.steps, report)
    })
}
