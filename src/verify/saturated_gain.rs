//! Anti-windup under input saturation: on closed-loop runs of the article's controller with
//! saturated actuators, the adaptive gain stays in its claimed interval.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::adaptation::AdaptationLaw;
use crate::controller::Instrumented;
use crate::error::{ParamError, check};
use crate::plants::{
    ModelUncertainty, PerturbedPlant, SinusoidalDisturbance, TorqueSaturation, TwoLinkArm,
};
use crate::scenario::{PaperScenario, article_controller};
use crate::sim::{ClosedLoop, Integrator, SimConfig, Trajectory};
use proptest::prelude::*;
use std::format;

/// What [`check_saturated_gain`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaturatedGainCheckConfig {
    /// Random cases (default `PROPTEST_CASES` or 24).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// τ_max range (N·m, log-uniform), the same limit on both joints.
    pub saturation: (f64, f64),
    /// Range of the factor on the article's disturbance d = [18 cos πt, 10 sin πt].
    pub disturbance: (f64, f64),
    /// Simulated horizon (s).
    pub horizon: f64,
    /// The controller's sample period (s; sampled data, one RK4 step of the arm per period).
    pub period: f64,
}

impl Default for SaturatedGainCheckConfig {
    /// τ_max in [30, 120] N·m (the unsaturated run peaks at 102 N·m; below ≈ 43 N·m the arm
    /// cannot follow the reference), d × [0.5, 1.5], 12 s at 1 kHz.
    fn default() -> Self {
        Self {
            cases: cases(24),
            seed: 0x5a7_9a1,
            saturation: (30.0, 120.0),
            disturbance: (0.5, 1.5),
            horizon: 12.0,
            period: 1e-3,
        }
    }
}

impl SaturatedGainCheckConfig {
    /// Ranges finite, positive and ordered; horizon, period > 0; cases ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("saturation", self.saturation)?;
        check::positive_range("disturbance", self.disturbance)?;
        check::positive("horizon", self.horizon)?;
        check::positive("period", self.period)?;
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

/// One case of [`check_saturated_gain`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SaturatedGainCase {
    /// τ_max (N·m) on both joints.
    pub saturation: f64,
    /// The factor on the article's disturbance.
    pub disturbance: f64,
}

/// Checks that `adaptation`'s gain stays in `interval` = [K_min, K_max] when the article's
/// controller (§5: DO, Eq. 14 with tanh, `adaptation` in place of Eq. 17, c = 3) drives the
/// §5 arm (−20 % model error, d scaled by the case's factor) through a torque saturation of
/// the case's τ_max on both joints ([`Instrumented`], the controller unaware of it), under
/// sampled-data control, from the article's q(0) on its reference.
///
/// Every sample's gain K (the signal `K`, the value handed to the reaching law) must lie in
/// [K_min, K_max] (tolerance 1e-9·(1 + K_max)). A run that stops early (divergence: with a
/// limit too low for the task the arm falls and the observer's state grows) is checked on
/// the samples it recorded. This is the closed-loop half of the projection's claim (the
/// pointwise half, an invariant interval whatever the drive, is
/// [`check_gain_interval`](super::check_gain_interval)); an unprojected Eq. (17), whose
/// K̂̇ = ξ Σ|sᵢ|/N(s) ≥ 0 integrates the |s| that the saturated actuator cannot remove, is
/// rejected with the τ_max, the disturbance and the time at which K̂ left the interval.
pub fn check_saturated_gain<A>(
    adaptation: &A,
    interval: (f64, f64),
    config: &SaturatedGainCheckConfig,
) -> Result<Report, VerifyError>
where
    A: AdaptationLaw<f64, 2> + Copy,
{
    config.validate()?;
    let (k_min, k_max) = interval;
    check::non_negative("K_min", k_min)?;
    check::non_negative("K_max", k_max)?;
    if k_min > k_max {
        return Err(ParamError {
            name: "K_min",
            value: k_min,
            requirement: "an interval with K_min <= K_max",
        }
        .into());
    }
    let (s_lo, s_hi) = config.saturation;
    let (d_lo, d_hi) = config.disturbance;
    let strategy =
        (strategies::magnitude(s_lo, s_hi), d_lo..=d_hi).prop_map(|(saturation, disturbance)| {
            SaturatedGainCase {
                saturation,
                disturbance,
            }
        });
    let sim = SimConfig::new(
        config.horizon,
        config.period,
        Integrator::SampledData {
            period: config.period,
            substeps: 1,
        },
    )?;
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        let traj = saturated_run(adaptation, case, &sim).map_err(|e| {
            Counterexample::new(
                Property::Harness,
                ("parameters accepted", 0.0),
                Relation::Above,
                1.0,
                "1",
            )
            .note(format!("{e}"))
        })?;
        let tol = 1e-9 * (1.0 + k_max);
        for (k, sample) in traj.samples.iter().enumerate() {
            let Some(gain) = traj.signal_at("K", k) else {
                return Err(Counterexample::new(
                    Property::Harness,
                    ("signal K recorded", 0.0),
                    Relation::Above,
                    1.0,
                    "1",
                ));
            };
            for (i, &g) in gain.iter().enumerate() {
                let slack = (g - k_min).min(k_max - g) + tol;
                report.record(Property::GainBounded, slack);
                if !(slack >= 0.0) {
                    let (relation, bound, what) = if g > k_max {
                        (
                            Relation::AtMost,
                            k_max,
                            "K_max, the claimed interval's upper end",
                        )
                    } else {
                        (
                            Relation::AtLeast,
                            k_min,
                            "K_min, the claimed interval's lower end",
                        )
                    };
                    return Err(Counterexample::new(
                        Property::GainBounded,
                        ("K̂ᵢ(t)", g),
                        relation,
                        bound,
                        what,
                    )
                    .with("joint", i as f64)
                    .with("τ_max (N·m)", case.saturation)
                    .with("disturbance factor", case.disturbance)
                    .with("t (s)", sample.t)
                    .with("|e1(t)| (rad)", sample.e1().abs())
                    .note(format!(
                        "article controller on the §5 arm, torque saturated at ±τ_max, \
                         sampled data at {} Hz; the gain winds up while the actuator \
                         cannot remove s",
                        1.0 / config.period
                    )));
                }
            }
        }
        Ok(())
    })
}

/// The saturated closed-loop run of one case (the recorded part if it diverged).
fn saturated_run<A>(
    adaptation: &A,
    case: &SaturatedGainCase,
    sim: &SimConfig<f64>,
) -> Result<Trajectory<f64, 2>, ParamError>
where
    A: AdaptationLaw<f64, 2> + Copy,
{
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm)?;
    let d = SinusoidalDisturbance::<f64, 2>::paper();
    let plant = PerturbedPlant::new(
        arm,
        ModelUncertainty::uniform(sc.uncertainty)?,
        SinusoidalDisturbance::new(d.amplitude * case.disturbance, d.omega, d.phase)?,
    );
    let controller = Instrumented::new(
        article_controller(arm)?.with_adaptation(*adaptation),
        TorqueSaturation::uniform(case.saturation)?,
        (),
    );
    let cl = ClosedLoop::new(plant, controller, sc.reference());
    Ok(match cl.simulate(sc.initial_state(), sim) {
        Ok(traj) => traj,
        Err(e) => e.0.trajectory,
    })
}
