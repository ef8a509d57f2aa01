//! The closed loop against the reaching law's guarantee: from a simulated run, the
//! observer error and gain it actually had give the law's band and time bound; s must
//! enter the band in time and stay, and the tracking error must follow the surface.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::guarantee::ReachingGuarantee;
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::controller::Controller;
use crate::error::{ParamError, check};
use crate::plants::{ModelUncertainty, Plant, SinusoidalDisturbance};
use crate::reference::Reference;
use crate::sim::{ClosedLoop, SimConfig, TRUE_DISTURBANCE, Trajectory};
use crate::state::JointState;
use nalgebra::SVector;
use proptest::prelude::*;
use std::format;

/// What is claimed of a closed-loop run, per joint i, on the window t ≥ `from`:
///
/// with δᵢ = sup|F̃ᵢ| and Kᵢ = inf K̂ᵢ over the window (F̃ = F − F̂ from the run, Eq. 12),
/// the law's band bᵢ = band(Kᵢ, δᵢ) exists, and with εᵢ = max((1 + `margin`)·bᵢ,
/// `min_band`):
/// 1. |sᵢ| ≤ εᵢ is reached no later than `from` + reaching_time_bound(Kᵢ, sᵢ(from), δᵢ, εᵢ);
/// 2. it stays there to the end of the run;
/// 3. from the entry time t_in on, |e1ᵢ(t)| ≤ e^{−cᵢ(t−t_in)}|e1ᵢ(t_in)| +
///    (εᵢ/cᵢ)(1 − e^{−cᵢ(t−t_in)}) (s = ė1 + c e1 with |s| ≤ ε, Eq. 15), so the error ends
///    within εᵢ/cᵢ.
///
/// This holds because the controller realises ṡ = r(s; K̂) + F̃ exactly
/// ([`crate::controller`]) and every law's speed is nondecreasing in K. The sup and inf
/// are over the recorded samples: record every integration step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopClaim {
    /// Start of the window (e.g. a few observer time constants 1/k).
    pub from: f64,
    /// εᵢ = (1 + margin)·bᵢ at least (> 0: the band itself is only reached asymptotically).
    pub margin: f64,
    /// εᵢ ≥ this (> 0; for sgn laws, whose band is 0, the chattering of a discrete run).
    pub min_band: f64,
}

impl ClosedLoopClaim {
    /// `from` ≥ 0, `margin` > 0, `min_band` > 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::non_negative("from", self.from)?;
        check::positive("margin", self.margin)?;
        check::positive("min_band", self.min_band)?;
        Ok(())
    }
}

/// What a passing run showed, per joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopVerdict<const N: usize> {
    /// δᵢ = sup|F̃ᵢ| on the window.
    pub disturbance_bound: SVector<f64, N>,
    /// Kᵢ = inf K̂ᵢ on the window.
    pub gain: SVector<f64, N>,
    /// εᵢ, the band checked.
    pub band: SVector<f64, N>,
    /// The bound on the entry time.
    pub deadline: SVector<f64, N>,
    /// The recorded entry time t_in.
    pub entered: SVector<f64, N>,
    /// |e1ᵢ| at the end of the run.
    pub final_error: SVector<f64, N>,
}

/// One recorded sample with the signals the claim reads.
#[derive(Clone, Copy)]
struct Row<const N: usize> {
    t: f64,
    e1: SVector<f64, N>,
    s: SVector<f64, N>,
    f_hat: SVector<f64, N>,
    f_true: SVector<f64, N>,
    gain: SVector<f64, N>,
}

fn rows<const N: usize>(traj: &Trajectory<f64, N>) -> Option<std::vec::Vec<Row<N>>> {
    traj.samples
        .iter()
        .enumerate()
        .map(|(k, x)| {
            let at = |name| traj.signal_at(name, k).copied();
            Some(Row {
                t: x.t,
                e1: x.e1(),
                s: at("s")?,
                f_hat: at("F_hat")?,
                f_true: at(TRUE_DISTURBANCE)?,
                gain: at("K")?,
            })
        })
        .collect()
}

/// Checks [`ClosedLoopClaim`] on one recorded run. `slopes` are the surface's cᵢ.
pub fn check_trajectory<G, const N: usize>(
    traj: &Trajectory<f64, N>,
    guarantee: &G,
    slopes: &SVector<f64, N>,
    claim: &ClosedLoopClaim,
    report: &mut Report,
) -> Result<ClosedLoopVerdict<N>, Counterexample>
where
    G: ReachingGuarantee<f64> + ?Sized,
{
    let Some(rows) = rows(traj) else {
        return Err(Counterexample::new(
            Property::Harness,
            ("signals s, F_hat, F, K recorded", 0.0),
            Relation::Above,
            1.0,
            "1",
        )
        .note("the trajectory lacks one of the signals s, F_hat, F, K"));
    };
    let start = rows.iter().position(|x| x.t >= claim.from);
    let Some(start) = start.filter(|&k| k + 1 < rows.len()) else {
        return Err(Counterexample::new(
            Property::Harness,
            ("samples after `from`", 0.0),
            Relation::Above,
            1.0,
            "1",
        )
        .note("the run ends before the claim's window starts"));
    };
    let window = &rows[start..];
    let mut v = ClosedLoopVerdict {
        disturbance_bound: SVector::zeros(),
        gain: SVector::zeros(),
        band: SVector::zeros(),
        deadline: SVector::zeros(),
        entered: SVector::zeros(),
        final_error: SVector::zeros(),
    };
    for i in 0..N {
        let delta = window
            .iter()
            .map(|x| (x.f_true[i] - x.f_hat[i]).abs())
            .fold(0.0, f64::max);
        let k = window
            .iter()
            .map(|x| x.gain[i])
            .fold(f64::INFINITY, f64::min);
        let c = slopes[i];
        let s0 = window[0].s[i];
        let base = |cx: Counterexample| {
            cx.with("joint", i as f64)
                .with("window from t", window[0].t)
                .with("δ = sup|F̃ᵢ|", delta)
                .with("K = inf K̂ᵢ", k)
                .with("sᵢ(from)", s0)
        };
        let Some(b) = guarantee.band(k, delta) else {
            return Err(base(Counterexample::new(
                Property::ClosedLoopReaching,
                ("band", f64::INFINITY),
                Relation::Below,
                f64::INFINITY,
                "a finite band",
            ))
            .note("the law claims no band at the gain and observer error this run had"));
        };
        let eps = ((1.0 + claim.margin) * b).max(claim.min_band);
        let Some(t_bound) = guarantee.reaching_time_bound(k, s0, delta, eps) else {
            return Err(base(Counterexample::new(
                Property::ClosedLoopReaching,
                ("time bound", f64::INFINITY),
                Relation::Below,
                f64::INFINITY,
                "a finite bound",
            ))
            .with("ε", eps)
            .note("the law gives no reaching-time bound for this ε"));
        };
        let deadline = window[0].t + t_bound;
        let base = |cx: Counterexample| {
            base(cx)
                .with("band b", b)
                .with("ε", eps)
                .with("deadline", deadline)
        };
        let Some(k_in) = window.iter().position(|x| x.s[i].abs() <= eps) else {
            return Err(base(Counterexample::new(
                Property::ClosedLoopReaching,
                ("t(|sᵢ| ≤ ε)", f64::INFINITY),
                Relation::AtMost,
                deadline,
                "the deadline",
            ))
            .note(format!(
                "|sᵢ| never entered ε; at the end |sᵢ| = {:.6e}",
                window[window.len() - 1].s[i].abs()
            )));
        };
        // The entry happened after the previous sample.
        let t_prev = if k_in == 0 {
            window[0].t
        } else {
            window[k_in - 1].t
        };
        // Only a run that starts outside the band tests the deadline.
        if k_in > 0 {
            report.record(Property::ClosedLoopReaching, deadline - t_prev);
        }
        if !(t_prev <= deadline) {
            return Err(base(Counterexample::new(
                Property::ClosedLoopReaching,
                ("t(|sᵢ| ≤ ε)", window[k_in].t),
                Relation::AtMost,
                deadline,
                "from + the law's reaching_time_bound",
            )));
        }
        let inside = &window[k_in..];
        if let Some(out) = inside.iter().find(|x| x.s[i].abs() > eps * (1.0 + 1e-9)) {
            return Err(base(Counterexample::new(
                Property::ClosedLoopReaching,
                ("|sᵢ| after entry", out.s[i].abs()),
                Relation::AtMost,
                eps,
                "ε (the band must be kept)",
            ))
            .with("entered at t", inside[0].t)
            .with("left at t", out.t));
        }
        let (t_in, e_in) = (inside[0].t, inside[0].e1[i].abs());
        // At t_in the bound holds with equality; check from the next sample on.
        for x in &inside[1..] {
            let decay = (-c * (x.t - t_in)).exp();
            let bound = decay * e_in + eps / c * (1.0 - decay) + 1e-6;
            let e = x.e1[i].abs();
            report.record(Property::ClosedLoopTracking, bound - e);
            if !(e <= bound) {
                return Err(base(Counterexample::new(
                    Property::ClosedLoopTracking,
                    ("|e1ᵢ(t)|", e),
                    Relation::AtMost,
                    bound,
                    "e^{−c(t−t_in)}|e1ᵢ(t_in)| + (ε/c)(1 − e^{−c(t−t_in)}) + 1e-6",
                ))
                .with("t", x.t)
                .with("t_in", t_in)
                .with("c", c));
            }
        }
        let last = &inside[inside.len() - 1];
        v.disturbance_bound[i] = delta;
        v.gain[i] = k;
        v.band[i] = eps;
        v.deadline[i] = deadline;
        v.entered[i] = t_in;
        v.final_error[i] = last.e1[i].abs();
    }
    Ok(v)
}

/// A random closed-loop scenario: initial state, model error and external disturbance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopCase<const N: usize> {
    /// x(0).
    pub initial: JointState<f64, N>,
    /// α_M, α_C, α_G of Eq. (2).
    pub uncertainty: ModelUncertainty<f64>,
    /// d(t) of Eq. (1).
    pub disturbance: SinusoidalDisturbance<f64, N>,
}

/// What [`check_closed_loop`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosedLoopCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 16: each is a full simulation).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// Centre of q(0) (added to each joint's random offset).
    pub q_center: f64,
    /// |qᵢ(0) − q_center| ≤ this.
    pub q_spread: f64,
    /// |q̇ᵢ(0)| ≤ this.
    pub qd_max: f64,
    /// |α| ≤ this for each model error (the issue: ±30 %).
    pub uncertainty: f64,
    /// |dᵢ| amplitude ≤ this.
    pub disturbance: f64,
    /// ω range of d (rad/s).
    pub omega: (f64, f64),
}

impl Default for ClosedLoopCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(16),
            seed: 0xc105_ed10,
            q_center: 0.0,
            q_spread: core::f64::consts::PI,
            qd_max: 2.0,
            uncertainty: 0.3,
            disturbance: 18.0,
            omega: (0.5, core::f64::consts::TAU),
        }
    }
}

impl ClosedLoopCheckConfig {
    /// Finite, non-negative magnitudes; |α| < 1; a positive ω range; cases ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::finite("q_center", self.q_center)?;
        check::non_negative("q_spread", self.q_spread)?;
        check::non_negative("qd_max", self.qd_max)?;
        check::non_negative("disturbance", self.disturbance)?;
        check::positive_range("omega", self.omega)?;
        if !(self.uncertainty >= 0.0 && self.uncertainty < 1.0) {
            return Err(ParamError {
                name: "uncertainty",
                value: self.uncertainty,
                requirement: "in [0, 1)",
            });
        }
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

fn vector<const N: usize>(lo: f64, hi: f64) -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(lo..=hi).prop_map(SVector::from)
}

/// The strategy [`check_closed_loop`] draws from. Assumes a validated config.
pub fn closed_loop_case<const N: usize>(
    config: &ClosedLoopCheckConfig,
) -> impl Strategy<Value = ClosedLoopCase<N>> + use<N> {
    let c = *config;
    (
        vector::<N>(c.q_center - c.q_spread, c.q_center + c.q_spread),
        vector::<N>(-c.qd_max, c.qd_max),
        strategies::model_uncertainty(c.uncertainty),
        vector::<N>(-c.disturbance, c.disturbance),
        vector::<N>(c.omega.0, c.omega.1),
        vector::<N>(0.0, core::f64::consts::TAU),
    )
        .prop_map(
            |(q, qd, uncertainty, amplitude, omega, phase)| ClosedLoopCase {
                initial: JointState { q, qd },
                uncertainty,
                disturbance: SinusoidalDisturbance {
                    amplitude,
                    omega,
                    phase,
                },
            },
        )
}

/// Simulates `build(case)` on random cases and checks [`ClosedLoopClaim`] on each run
/// ([`check_trajectory`]); a failed simulation (divergence, singular M) is a
/// counterexample too. `sim` should record every step.
pub fn check_closed_loop<G, B, P, C, R, const N: usize>(
    build: B,
    guarantee: &G,
    slopes: &SVector<f64, N>,
    sim: &SimConfig<f64>,
    claim: &ClosedLoopClaim,
    config: &ClosedLoopCheckConfig,
) -> Result<Report, VerifyError>
where
    G: ReachingGuarantee<f64> + ?Sized,
    B: Fn(&ClosedLoopCase<N>) -> Result<ClosedLoop<P, C, R>, ParamError>,
    P: Plant<f64, N>,
    C: Controller<f64, N>,
    R: Reference<f64, N>,
{
    config.validate()?;
    claim.validate()?;
    let strategy = closed_loop_case::<N>(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        let describe = |cx: Counterexample| {
            cx.with("q(0)", case.initial.q)
                .with("q̇(0)", case.initial.qd)
                .with(
                    "α_M, α_C, α_G",
                    std::vec![
                        case.uncertainty.mass,
                        case.uncertainty.coriolis,
                        case.uncertainty.gravity
                    ],
                )
                .with("d amplitude", case.disturbance.amplitude)
                .with("d ω", case.disturbance.omega)
        };
        let lp = build(case).map_err(|e| {
            describe(Counterexample::new(
                Property::Harness,
                ("build", 1.0),
                Relation::AtMost,
                0.0,
                "0",
            ))
            .note(format!("the closed loop could not be built: {e}"))
        })?;
        let traj = lp.simulate(case.initial, sim).map_err(|e| {
            describe(Counterexample::new(
                Property::ClosedLoopReaching,
                ("simulated until t", e.time()),
                Relation::AtMost,
                sim.t_final(),
                "t_final (the run must complete)",
            ))
            .note(format!("{e}"))
        })?;
        check_trajectory(&traj, guarantee, slopes, claim, report)
            .map(|_| ())
            .map_err(describe)
    })
}
