//! The gain adaptations' boundedness claims: the σ-modification's interval, the
//! projection's invariant [K_min, K_max], and Plestan et al.'s bounded gain; plus their
//! Lyapunov terms for Theorem 1 ([`AdaptationGuarantee`]).

use super::adaptive::AdaptationGuarantee;
use super::counterexample::{Counterexample, Property, Relation, Report};
use super::harness::rk4;
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::adaptation::{AdaptationLaw, PlestanAdaptiveGain, Projection, SigmaModification};
use crate::error::{ParamError, check};
use crate::laws::sign;
use crate::scalar::Real;
use nalgebra::SVector;
use proptest::prelude::*;
use std::format;

/// V_K = Σᵢ K̃ᵢ²/(2ξ): dV_K/dt = K̃·K̇/ξ. Theorem 1's V̇ then carries −σK̃ᵀ(K − K0), ≤ 0
/// when K0 ≤ K1 ≤ K (check with `GainRegion::AtLeastIdeal` and K0 below the ideal range).
impl<T: Real, const N: usize> AdaptationGuarantee<T, N> for SigmaModification<T> {
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, rate: &SVector<T, N>) -> T {
        gain_error.dot(rate) / self.params().xi
    }
    fn admissible_state(&self, sample: &SVector<T, N>) -> SVector<T, N> {
        *sample
    }
}

/// V_K = Σᵢ K̃ᵢ²/(2K̄): outside the band |s| > ε with K > μ and the sgn regressor,
/// K̇ = K̄|s| = K̄ sY cancels Theorem 1's cross term.
impl<T: Real, const N: usize> AdaptationGuarantee<T, N> for PlestanAdaptiveGain<T> {
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, rate: &SVector<T, N>) -> T {
        gain_error.dot(rate) / self.params().k_bar
    }
    fn admissible_state(&self, sample: &SVector<T, N>) -> SVector<T, N> {
        *sample
    }
}

/// The wrapped Lyapunov term with the projected rate; states clamped into the interval.
impl<T: Real, const N: usize, A> AdaptationGuarantee<T, N> for Projection<T, A>
where
    A: AdaptationGuarantee<T, N, State = SVector<T, N>> + Copy,
{
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, rate: &SVector<T, N>) -> T {
        self.inner().gain_lyapunov_rate(gain_error, rate)
    }
    fn admissible_state(&self, sample: &SVector<T, N>) -> SVector<T, N> {
        self.inner().admissible_state(sample).map(|k| self.clamp(k))
    }
}

/// An adaptation whose gain (its state) stays in an interval when |sᵢYᵢ| ≤ M.
pub trait GainIntervalGuarantee<const N: usize>:
    AdaptationLaw<f64, N, State = SVector<f64, N>>
{
    /// [lo, hi] that K stays in from K(0) = `initial` when |sᵢYᵢ| ≤ `drive_bound`.
    fn gain_interval(&self, initial: f64, drive_bound: f64) -> (f64, f64);
}

impl<const N: usize> GainIntervalGuarantee<N> for SigmaModification<f64> {
    fn gain_interval(&self, initial: f64, drive_bound: f64) -> (f64, f64) {
        SigmaModification::gain_interval(self, initial, drive_bound)
    }
}

/// [K_min, K_max] whatever the drive (K(0) is clamped into it).
impl<const N: usize, A> GainIntervalGuarantee<N> for Projection<f64, A>
where
    A: AdaptationLaw<f64, N, State = SVector<f64, N>> + Copy,
{
    fn gain_interval(&self, _: f64, _: f64) -> (f64, f64) {
        (self.params().k_min, self.params().k_max)
    }
}

/// What [`check_gain_interval`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainIntervalCheckConfig {
    /// Random cases (default `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// M: |sᵢYᵢ| ≤ M.
    pub drive_bound: f64,
    /// K(0) drawn in [0, this].
    pub initial: f64,
    /// Simulated horizon (s) of the RK4 run.
    pub horizon: f64,
    /// RK4 steps of the run.
    pub steps: u32,
}

impl Default for GainIntervalCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x9a1_b0d,
            drive_bound: 5.0,
            initial: 20.0,
            horizon: 10.0,
            steps: 2000,
        }
    }
}

impl GainIntervalCheckConfig {
    /// M, K(0) range and horizon > 0; cases, steps ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive("drive_bound", self.drive_bound)?;
        check::positive("initial", self.initial)?;
        check::positive("horizon", self.horizon)?;
        check::at_least_one("cases", self.cases)?;
        check::at_least_one("steps", self.steps)?;
        Ok(())
    }
}

/// One case of [`check_gain_interval`]: K(0), and the drive sᵢ(t)Yᵢ(t) = M·aᵢ·sin(ωᵢt + φᵢ)
/// (or the constant M·aᵢ when ωᵢ = 0), with s = drive, Y = 1 handed to the adaptation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainIntervalCase<const N: usize> {
    /// K(0) per joint (before the adaptation's own clamping, if any).
    pub initial: SVector<f64, N>,
    /// aᵢ ∈ [−1, 1].
    pub amplitude: SVector<f64, N>,
    /// ωᵢ ≥ 0.
    pub omega: SVector<f64, N>,
    /// φᵢ.
    pub phase: SVector<f64, N>,
}

fn case_strategy<const N: usize>(
    config: &GainIntervalCheckConfig,
) -> impl Strategy<Value = GainIntervalCase<N>> + use<N> {
    let init = config.initial;
    let amp = prop_oneof![
        2 => Just(1.0),
        2 => Just(-1.0),
        3 => -1.0..=1.0f64,
    ];
    let om = prop_oneof![1 => Just(0.0), 3 => 0.01..20.0f64];
    (
        proptest::array::uniform::<_, N>(0.0..=init),
        proptest::array::uniform::<_, N>(amp),
        proptest::array::uniform::<_, N>(om),
        proptest::array::uniform::<_, N>(0.0..core::f64::consts::TAU),
    )
        .prop_map(|(i, a, w, p)| GainIntervalCase {
            initial: SVector::from(i),
            amplitude: SVector::from(a),
            omega: SVector::from(w),
            phase: SVector::from(p),
        })
}

/// Checks the claimed interval on one case: (1) pointwise, at K = lo and K = hi (each
/// joint), the rate points inwards (K̇ ≥ 0 at lo, ≤ 0 at hi) for drives ±M, 0; (2) an RK4
/// run of `steps` steps over `horizon` keeps the gain handed out, `gain(K)`, in [lo, hi]
/// (tolerance 1e-9·(1 + |hi|)), and the state K too, beyond an end by no more than the
/// largest single step taken from inside (a discrete step can cross an end that the
/// continuous-time rate stops at; it must not move further out afterwards).
pub fn check_gain_interval_case<A, const N: usize>(
    adaptation: &A,
    config: &GainIntervalCheckConfig,
    case: &GainIntervalCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    A: GainIntervalGuarantee<N> + ?Sized,
{
    let m = config.drive_bound;
    let ones = SVector::<f64, N>::repeat(1.0);
    for i in 0..N {
        let (lo, hi) = adaptation.gain_interval(case.initial[i], m);
        for (k, inward_up) in [(lo, true), (hi, false)] {
            for drive in [m, -m, 0.0] {
                let mut gain = case.initial;
                gain[i] = k;
                let mut s = SVector::<f64, N>::zeros();
                s[i] = drive;
                let rate = adaptation.state_rate(&gain, &s, &ones)[i];
                let slack = if inward_up { rate } else { -rate };
                report.record(Property::GainBounded, slack);
                if !(slack >= 0.0) {
                    return Err(Counterexample::new(
                        Property::GainBounded,
                        ("K̇ᵢ", rate),
                        if inward_up {
                            Relation::AtLeast
                        } else {
                            Relation::AtMost
                        },
                        0.0,
                        "0 on the interval's boundary (pointing inwards)",
                    )
                    .with("joint", i as f64)
                    .with("Kᵢ", k)
                    .with("sᵢYᵢ", drive)
                    .with("interval", std::vec![lo, hi])
                    .note(if inward_up {
                        "at the lower end the gain still decreases"
                    } else {
                        "at the upper end the gain still increases"
                    }));
                }
            }
        }
    }
    // The RK4 run.
    let drive = |t: f64| {
        SVector::<f64, N>::from_fn(|i, _| {
            let a = case.amplitude[i] * m;
            if case.omega[i] == 0.0 {
                a
            } else {
                a * (case.omega[i] * t + case.phase[i]).sin()
            }
        })
    };
    let f = |t: f64, k: &SVector<f64, N>| adaptation.state_rate(k, &drive(t), &ones);
    let intervals: std::vec::Vec<(f64, f64)> = (0..N)
        .map(|i| adaptation.gain_interval(case.initial[i], m))
        .collect();
    // A projection clamps its initial state into its interval: start there.
    let mut k =
        SVector::<f64, N>::from_fn(|i, _| case.initial[i].clamp(intervals[i].0, intervals[i].1));
    let h = config.horizon / f64::from(config.steps);
    let mut overshoot = SVector::<f64, N>::zeros();
    let mut t = 0.0;
    for _ in 0..=config.steps {
        let g = adaptation.gain(&k);
        for i in 0..N {
            let (lo, hi) = intervals[i];
            let tol = 1e-9 * (1.0 + hi.abs());
            // The state may step over an end by one step's increment from inside (the
            // continuous-time invariance stops it there, not further); the gain handed
            // out may not leave the interval at all.
            let step_tol = tol + overshoot[i];
            for (name, value, tol) in [("Kᵢ(t)", k[i], step_tol), ("gain(K)ᵢ", g[i], tol)] {
                let slack = (value - lo).min(hi - value) + tol;
                report.record(Property::GainBounded, slack);
                if !(slack >= 0.0) {
                    let (relation, bound) = if value > hi {
                        (Relation::AtMost, hi)
                    } else {
                        (Relation::AtLeast, lo)
                    };
                    return Err(Counterexample::new(
                        Property::GainBounded,
                        (name, value),
                        relation,
                        bound,
                        "the claimed interval's end",
                    )
                    .with("joint", i as f64)
                    .with("K(0)", case.initial)
                    .with("drive amplitude a·M", case.amplitude * m)
                    .with("ω", case.omega)
                    .with("t", t)
                    .note(format!("RK4 run, h = {h:.3e}")));
                }
            }
        }
        let increment = rk4(f, t, &k, h, &f(t, &k)) - k;
        for i in 0..N {
            let (lo, hi) = intervals[i];
            if k[i] >= lo && k[i] <= hi {
                overshoot[i] = overshoot[i].max(increment[i].abs());
            }
        }
        k += increment;
        t += h;
    }
    Ok(())
}

/// Checks an adaptation's [`GainIntervalGuarantee`] on `config.cases` random cases (see
/// [`check_gain_interval_case`]).
pub fn check_gain_interval<A, const N: usize>(
    adaptation: &A,
    config: &GainIntervalCheckConfig,
) -> Result<Report, VerifyError>
where
    A: GainIntervalGuarantee<N> + ?Sized,
{
    config.validate()?;
    let strategy = case_strategy::<N>(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_gain_interval_case(adaptation, config, case, report)
    })
}

/// What [`check_plestan_gain`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlestanCheckConfig {
    /// Random cases.
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// δ range (log-uniform): |F̃| ≤ δ.
    pub disturbance: (f64, f64),
    /// |s0| range (log-uniform).
    pub sliding: (f64, f64),
    /// Simulated horizon (s).
    pub horizon: f64,
    /// RK4 step (s).
    pub step: f64,
}

impl Default for PlestanCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(32),
            seed: 0x091e_57a4,
            disturbance: (0.1, 5.0),
            sliding: (1e-3, 5.0),
            horizon: 10.0,
            step: 2e-4,
        }
    }
}

impl PlestanCheckConfig {
    /// Positive ranges with min ≤ max, a positive horizon and step, at least one case.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("disturbance", self.disturbance)?;
        check::positive_range("sliding", self.sliding)?;
        check::positive("horizon", self.horizon)?;
        check::positive("step", self.step)?;
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

/// One case of [`check_plestan_gain`]: s(0), K(0), δ and F̃(t) = δ·a·sin(ωt + φ)
/// (a constant δ·a when ω = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlestanCase {
    /// s(0).
    pub s0: f64,
    /// K(0) as a fraction of δ (in (0, 3)).
    pub k0_ratio: f64,
    /// δ.
    pub delta: f64,
    /// a ∈ [−1, 1].
    pub amplitude: f64,
    /// ω ≥ 0.
    pub omega: f64,
    /// φ.
    pub phase: f64,
}

/// Checks Plestan et al.'s bounded gain in the closed loop ṡ = −K sgn(s) + F̃(t),
/// |F̃| ≤ δ, K̇ = the adaptation's rate (with Y = sgn(s)), integrated by RK4 with step
/// `config.step` over `config.horizon`: at every step min(K(0), μ) ≤ K ≤
/// [`PlestanAdaptiveGain::gain_bound`] (tolerance 1e-6 relative plus K̄·|s|max·h for the
/// discrete sgn).
///
/// The adaptation under test may be any with `State = SVector<f64, 1>`; `claim` is the
/// law whose bounds are claimed (usually the same `PlestanAdaptiveGain`).
pub fn check_plestan_gain<A>(
    adaptation: &A,
    claim: &PlestanAdaptiveGain<f64>,
    config: &PlestanCheckConfig,
) -> Result<Report, VerifyError>
where
    A: AdaptationLaw<f64, 1, State = SVector<f64, 1>> + ?Sized,
{
    config.validate()?;
    let strategy = (
        strategies::magnitude(config.sliding.0, config.sliding.1),
        prop_oneof![Just(1.0), Just(-1.0)],
        0.05..3.0f64,
        strategies::magnitude(config.disturbance.0, config.disturbance.1),
        -1.0..=1.0f64,
        prop_oneof![1 => Just(0.0), 3 => 0.1..20.0f64],
        0.0..core::f64::consts::TAU,
    )
        .prop_map(
            |(s, sg, k0_ratio, delta, amplitude, omega, phase)| PlestanCase {
                s0: s * sg,
                k0_ratio,
                delta,
                amplitude,
                omega,
                phase,
            },
        );
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_plestan_case(adaptation, claim, config, case, report)
    })
}

/// [`check_plestan_gain`] on one case: the RK4 run of ṡ = −K sgn(s) + F̃(t), K̇ = the
/// adaptation's rate, from s(0) = s0 and K(0) = k0_ratio·δ, with step `config.step` over
/// `config.horizon`; at every step min(K(0), μ) − 1e-9 ≤ K ≤ hi + 1e-6·hi + K̄·max(|s0|,
/// ε)·h, hi = [`PlestanAdaptiveGain::gain_bound`]. For use inside a user's own `proptest!`.
pub fn check_plestan_case<A>(
    adaptation: &A,
    claim: &PlestanAdaptiveGain<f64>,
    config: &PlestanCheckConfig,
    case: &PlestanCase,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    A: AdaptationLaw<f64, 1, State = SVector<f64, 1>> + ?Sized,
{
    let p = *claim.params();
    let k0 = case.k0_ratio * case.delta;
    let h = config.step;
    let Some(hi) = claim.gain_bound(k0, case.s0, case.delta) else {
        report.declare(Property::GainBounded);
        return Ok(());
    };
    let lo = k0.min(p.mu);
    let f_tilde = |t: f64| {
        let a = case.amplitude * case.delta;
        if case.omega == 0.0 {
            a
        } else {
            a * (case.omega * t + case.phase).sin()
        }
    };
    let rhs = |t: f64, y: &nalgebra::Vector2<f64>| {
        let s = SVector::<f64, 1>::new(y[0]);
        let k = SVector::<f64, 1>::new(y[1]);
        let g = adaptation.gain(&k)[0];
        let kd = adaptation.state_rate(&k, &s, &SVector::<f64, 1>::new(sign(y[0])))[0];
        nalgebra::Vector2::new(-g * sign(y[0]) + f_tilde(t), kd)
    };
    let mut y = nalgebra::Vector2::new(case.s0, k0);
    let steps = (config.horizon / h).ceil() as u64;
    let mut t = 0.0;
    let s_max = case.s0.abs().max(p.epsilon);
    let tol_hi = 1e-6 * hi + p.k_bar * s_max * h;
    for _ in 0..steps {
        let k = y[1];
        report.record(Property::GainBounded, (hi + tol_hi - k).min(k - lo + 1e-9));
        if !(k <= hi + tol_hi) || !(k >= lo - 1e-9) {
            let (relation, bound) = if k > hi {
                (Relation::AtMost, hi)
            } else {
                (Relation::AtLeast, lo)
            };
            return Err(Counterexample::new(
                Property::GainBounded,
                ("K(t)", k),
                relation,
                bound,
                "Plestan's bound: min(K(0), μ) ≤ K ≤ gain_bound(K(0), s0, δ)",
            )
            .with("s0", case.s0)
            .with("K(0)", k0)
            .with("δ", case.delta)
            .with("F̃ amplitude", case.amplitude * case.delta)
            .with("ω", case.omega)
            .with("t", t)
            .with("s(t)", y[0]));
        }
        y = rk4(rhs, t, &y, h, &rhs(t, &y));
        t += h;
    }
    Ok(())
}
