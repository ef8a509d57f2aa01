//! The super-twisting laws' claims: Moreno & Osorio's (2012) Lyapunov decrease and
//! finite-time bound for [`SuperTwistingReachingLaw`], and the bounded gain and band of
//! Shtessel, Taleb & Plestan's (2012) adaptive law.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::harness::rk4;
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::error::{ParamError, check};
use crate::laws::{
    AdaptiveSuperTwistingParams, AdaptiveSuperTwistingReachingLaw, ReachingContext, ReachingLaw,
    SuperTwistingCertificate, SuperTwistingReachingLaw,
};
use crate::state::{JointState, TrackingError};
use nalgebra::{SVector, Vector1, Vector3};
use proptest::prelude::*;
use std::format;

/// A super-twisting-type law's claim: for a channel ṡ = r(s; v) + F̃, v̇ = the law's
/// state rate, with |dF̃/dt| ≤ L, the Lyapunov certificate in ζ = (|s|^{1/2}sgn s, v + F̃).
pub trait SuperTwistingGuarantee {
    /// The certificate at Lipschitz bound `lipschitz`, or `None` (no claim).
    fn certificate(&self, lipschitz: f64) -> Option<SuperTwistingCertificate<f64>>;
}

impl SuperTwistingGuarantee for SuperTwistingReachingLaw<f64> {
    fn certificate(&self, lipschitz: f64) -> Option<SuperTwistingCertificate<f64>> {
        SuperTwistingReachingLaw::certificate(self, lipschitz)
    }
}

/// How dF̃/dt = ϱ evolves in a case (|ϱ| ≤ L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Perturbation {
    /// ϱ = a·L (a ramp F̃).
    Constant(f64),
    /// ϱ = a·L·cos(ωt + φ).
    Sinusoid {
        /// a ∈ [−1, 1].
        amplitude: f64,
        /// ω (rad per unit of the bound T).
        omega: f64,
        /// φ.
        phase: f64,
    },
    /// ϱ = L·sgn(∂V/∂x2): the perturbation that slows V most.
    WorstCase,
}

/// What [`check_super_twisting`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingCheckConfig {
    /// Random cases.
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// L range (log-uniform; L = 0 one time in five).
    pub lipschitz: (f64, f64),
    /// |s0| range (log-uniform).
    pub sliding: (f64, f64),
    /// |v0|, |F̃(0)| ≤ this.
    pub integral: f64,
    /// The run stops at V^{1/2} ≤ f·V0^{1/2}, f log-uniform in this range.
    pub radius: (f64, f64),
    /// Steps per bound: h ≤ (remaining bound)/steps.
    pub steps: u32,
}

impl Default for SuperTwistingCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x57_a1_90,
            lipschitz: (0.01, 1.0),
            sliding: (1e-4, 10.0),
            integral: 5.0,
            radius: (0.01, 0.5),
            steps: 400,
        }
    }
}

impl SuperTwistingCheckConfig {
    /// Positive ranges (min ≤ max), radius below 1, cases and steps ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("lipschitz", self.lipschitz)?;
        check::positive_range("sliding", self.sliding)?;
        check::positive_range("radius", self.radius)?;
        check::unit_open("radius", self.radius.1)?;
        check::non_negative("integral", self.integral)?;
        check::at_least_one("cases", self.cases)?;
        check::at_least_one("steps", self.steps)?;
        Ok(())
    }
}

/// One case of [`check_super_twisting`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingCase {
    /// s(0).
    pub s0: f64,
    /// v(0), the law's state.
    pub v0: f64,
    /// F̃(0).
    pub f0: f64,
    /// L.
    pub lipschitz: f64,
    /// ϱ(t).
    pub perturbation: Perturbation,
    /// f: the run stops at V^{1/2} ≤ f·V0^{1/2}.
    pub radius: f64,
}

/// The strategy [`check_super_twisting`] draws from: |s0| log-uniform in `sliding`, either
/// sign; v0, F̃(0) uniform in ±`integral`; L log-uniform in `lipschitz` (0 one time in
/// five); the three perturbations equally often (a sinusoid's a ∈ [−1, 1], ω ∈ [0.5, 50),
/// φ ∈ [0, 2π)); f log-uniform in `radius`. Assumes a validated config.
pub fn super_twisting_case(
    config: &SuperTwistingCheckConfig,
) -> impl Strategy<Value = SuperTwistingCase> + use<> {
    let l = prop_oneof![
        4 => strategies::magnitude(config.lipschitz.0, config.lipschitz.1),
        1 => Just(0.0),
    ];
    let pert = prop_oneof![
        2 => (-1.0..=1.0f64).prop_map(Perturbation::Constant),
        2 => (-1.0..=1.0f64, 0.5..50.0f64, 0.0..core::f64::consts::TAU).prop_map(
            |(amplitude, omega, phase)| Perturbation::Sinusoid { amplitude, omega, phase }
        ),
        2 => Just(Perturbation::WorstCase),
    ];
    let x = config.integral;
    (
        strategies::magnitude(config.sliding.0, config.sliding.1),
        prop_oneof![Just(1.0), Just(-1.0)],
        -x..=x,
        -x..=x,
        l,
        pert,
        strategies::magnitude(config.radius.0, config.radius.1),
    )
        .prop_map(
            |(s, sg, v0, f0, lipschitz, perturbation, radius)| SuperTwistingCase {
                s0: s * sg,
                v0,
                f0,
                lipschitz,
                perturbation,
                radius,
            },
        )
}

/// ṡ and v̇ of a one-joint law with state v.
fn law_rates<L>(law: &L, s: f64, v: f64) -> (f64, f64)
where
    L: ReachingLaw<f64, 1, State = SVector<f64, 1>> + ?Sized,
{
    let gain = Vector1::new(0.0);
    let error = TrackingError {
        e1: Vector1::zeros(),
        e2: Vector1::zeros(),
    };
    let state = JointState::new(Vector1::zeros(), Vector1::zeros());
    let law_state = Vector1::new(v);
    let ctx = ReachingContext {
        gain: &gain,
        error: &error,
        state: &state,
        law_state: &law_state,
    };
    let sv = Vector1::new(s);
    (law.rate(&sv, &ctx)[0], law.state_rate(&sv, &ctx)[0])
}

fn rho(
    p: &Perturbation,
    l: f64,
    bound: f64,
    t: f64,
    cert: &SuperTwistingCertificate<f64>,
    s: f64,
    x2: f64,
) -> f64 {
    match *p {
        Perturbation::Constant(a) => a * l,
        Perturbation::Sinusoid {
            amplitude,
            omega,
            phase,
        } => amplitude * l * (omega / bound.max(1e-300) * t + phase).cos(),
        Perturbation::WorstCase => {
            let z = SuperTwistingCertificate::zeta(s, x2);
            l * crate::laws::sign((cert.p * z)[1])
        }
    }
}

/// Checks one case: an RK4 run of (s, v, F̃) — the law's own `rate` and `state_rate`,
/// ṡ = r + F̃, Ḟ̃ = ϱ, x2 = v + F̃ — until V^{1/2} ≤ r = f·V0^{1/2}. At every step's state
/// with s ≠ 0 the exact V̇ (from the law's rates) must satisfy V̇ ≤ −γV^{1/2} (relative
/// tolerance 1e-9), and V^{1/2}(t) must stay under the envelope V0^{1/2} − γt/2 (plus
/// 1e-3·V0^{1/2} for the discrete sgn), so r is reached within 2(V0^{1/2} − r)/γ.
/// Steps: the smallest of (remaining bound)/steps, 0.002·z/|ẋ2| and 0.002·z²/|ṡ|,
/// z = max(|s|^{1/2}, |x2|), at least 1e-9·bound; a run still short of r after 400 000
/// steps is a `SuperTwistingReachingTime` counterexample that notes its step count.
pub fn check_super_twisting_case<L, G>(
    law: &L,
    guarantee: &G,
    config: &SuperTwistingCheckConfig,
    case: &SuperTwistingCase,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    L: ReachingLaw<f64, 1, State = SVector<f64, 1>> + ?Sized,
    G: SuperTwistingGuarantee + ?Sized,
{
    let l = case.lipschitz;
    let Some(cert) = guarantee.certificate(l) else {
        report.declare(Property::SuperTwistingLyapunovDecrease);
        return Ok(());
    };
    let gamma = cert.gamma;
    let x20 = case.v0 + case.f0;
    let v0 = cert.lyapunov(case.s0, x20);
    let root0 = v0.sqrt();
    let radius = case.radius * root0;
    let bound = cert.reaching_time(case.s0, x20, radius);
    let base = |c: Counterexample| {
        c.with("s0", case.s0)
            .with("v0", case.v0)
            .with("F̃(0)", case.f0)
            .with("L", l)
            .with("perturbation", format!("{:?}", case.perturbation))
            .with("γ", gamma)
    };
    if !(bound > 0.0) {
        return Ok(());
    }
    // The run: V̇ ≤ −γV^{1/2} at every step's state (exact rates, no integration
    // error), and V^{1/2}(t) under the envelope V0^{1/2} − γt/2 that the bound integrates.
    let f = |t: f64, y: &Vector3<f64>| {
        let (sd, vd) = law_rates(law, y[0], y[1]);
        let r = rho(&case.perturbation, l, bound, t, &cert, y[0], y[1] + y[2]);
        Vector3::new(sd + y[2], vd, r)
    };
    let mut y = Vector3::new(case.s0, case.v0, case.f0);
    let mut t = 0.0;
    let min_step = bound * 1e-9;
    let envelope_tol = 1e-3 * root0;
    let mut n = 0u64;
    loop {
        let x2 = y[1] + y[2];
        let root = cert.lyapunov(y[0], x2).sqrt();
        if root <= radius {
            report.record(Property::SuperTwistingReachingTime, bound - t);
            return Ok(());
        }
        let k1 = f(t, &y);
        if y[0] != 0.0 {
            let v_dot = cert.lyapunov_rate(y[0], x2, k1[0], k1[1] + k1[2]);
            let allowed = -gamma * root;
            let tol = 1e-9 * (v_dot.abs() + allowed.abs());
            report.record(
                Property::SuperTwistingLyapunovDecrease,
                allowed + tol - v_dot,
            );
            if !(v_dot <= allowed + tol) {
                return Err(base(Counterexample::new(
                    Property::SuperTwistingLyapunovDecrease,
                    ("V̇", v_dot),
                    Relation::AtMost,
                    allowed,
                    "−γ·V^{1/2}",
                ))
                .with("t", t)
                .with("s(t)", y[0])
                .with("x2(t) = v + F̃", x2)
                .with("ϱ(t)", k1[2]));
            }
        }
        let envelope = root0 - 0.5 * gamma * t + envelope_tol;
        if !(root <= envelope) || n > 400_000 {
            return Err(base(Counterexample::new(
                Property::SuperTwistingReachingTime,
                ("V^{1/2}(t)", root),
                Relation::AtMost,
                envelope,
                "V0^{1/2} − γt/2 (+1e-3·V0^{1/2}): r reached within 2(V0^{1/2} − r)/γ",
            ))
            .with("r", radius)
            .with("t", t)
            .with("bound", bound)
            .note(format!("{n} RK4 steps")));
        }
        // Steps: a fraction of the remaining bound, and of the state's own time scales
        // (z/|ẋ2| and z²/|ṡ| with z = max(|s|^{1/2}, |x2|)).
        let z = y[0].abs().sqrt().max(x2.abs());
        let remaining = 2.0 * (root - radius) / gamma;
        let h = (remaining / f64::from(config.steps))
            .min(0.002 * z / (k1[1] + k1[2]).abs().max(1e-300))
            .min(0.002 * z * z / k1[0].abs().max(1e-300))
            .max(min_step);
        y = rk4(f, t, &y, h, &k1);
        t += h;
        n += 1;
    }
}

/// Checks a super-twisting law against its certificate on `config.cases` random cases
/// (see [`check_super_twisting_case`]).
pub fn check_super_twisting<L, G>(
    law: &L,
    guarantee: &G,
    config: &SuperTwistingCheckConfig,
) -> Result<Report, VerifyError>
where
    L: ReachingLaw<f64, 1, State = SVector<f64, 1>> + ?Sized,
    G: SuperTwistingGuarantee + ?Sized,
{
    config.validate()?;
    let strategy = super_twisting_case(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_super_twisting_case(law, guarantee, config, case, report)
    })
}

/// What [`check_adaptive_super_twisting`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSuperTwistingCheckConfig {
    /// Random cases.
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// L range (log-uniform): |dF̃/dt| ≤ L.
    pub lipschitz: (f64, f64),
    /// |s0| range (log-uniform).
    pub sliding: (f64, f64),
    /// |F̃(0)| ≤ this.
    pub disturbance: f64,
    /// Simulated horizon T (s).
    pub horizon: f64,
    /// RK4 step (s).
    pub step: f64,
}

impl Default for AdaptiveSuperTwistingCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(32),
            seed: 0xa57a,
            lipschitz: (0.1, 2.0),
            sliding: (1e-2, 5.0),
            disturbance: 2.0,
            horizon: 40.0,
            step: 1e-3,
        }
    }
}

impl AdaptiveSuperTwistingCheckConfig {
    /// Positive ranges with min ≤ max, |F̃(0)| bound ≥ 0, a positive horizon and step, at
    /// least one case.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("lipschitz", self.lipschitz)?;
        check::positive_range("sliding", self.sliding)?;
        check::non_negative("disturbance", self.disturbance)?;
        check::positive("horizon", self.horizon)?;
        check::positive("step", self.step)?;
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

/// One case of [`check_adaptive_super_twisting`]: F̃(t) = F̃(0) + (aL/ω)(sin(ωt + φ) −
/// sin φ) (a ramp F̃(0) + aLt when ω = 0), so |dF̃/dt| ≤ L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSuperTwistingCase {
    /// s(0).
    pub s0: f64,
    /// F̃(0).
    pub f0: f64,
    /// L.
    pub lipschitz: f64,
    /// a ∈ [−1, 1].
    pub amplitude: f64,
    /// ω ≥ 0 (0: a ramp).
    pub omega: f64,
    /// φ.
    pub phase: f64,
}

/// Checks Shtessel, Taleb & Plestan's claim on one scalar run of
/// ṡ = r(s; v, α) + F̃(t), (v̇, α̇) = the law's state rate, RK4 with step h over T:
///
/// 1. α(t) ≥ min(α(0), α_m) − c·h − 1e-9 (the gain law's floor, less one step's overshoot);
/// 2. |s| ≤ μ is reached by T/2 (the real sliding band);
/// 3. the gain is bounded: sup α on [T/2, T] ≤ sup α on [0, T/2] + 10·c·h,
///    c = ω1(γ1/2)^{1/2} (once the band is reached the gain does not wind up).
pub fn check_adaptive_super_twisting_case<L>(
    law: &L,
    params: &AdaptiveSuperTwistingParams<f64>,
    config: &AdaptiveSuperTwistingCheckConfig,
    case: &AdaptiveSuperTwistingCase,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    L: ReachingLaw<f64, 1, State = (SVector<f64, 1>, SVector<f64, 1>)> + ?Sized,
{
    let p = *params;
    let speed = p.omega1 * (p.gamma1 / 2.0).sqrt();
    let h = config.step;
    let horizon = config.horizon;
    let f_tilde = |t: f64| {
        let a = case.amplitude * case.lipschitz;
        if case.omega == 0.0 {
            case.f0 + a * t
        } else {
            case.f0 + a / case.omega * ((case.omega * t + case.phase).sin() - case.phase.sin())
        }
    };
    let gain = Vector1::new(0.0);
    let error = TrackingError {
        e1: Vector1::zeros(),
        e2: Vector1::zeros(),
    };
    let state = JointState::new(Vector1::zeros(), Vector1::zeros());
    let rhs = |t: f64, y: &Vector3<f64>| {
        let law_state = (Vector1::new(y[1]), Vector1::new(y[2]));
        let ctx = ReachingContext {
            gain: &gain,
            error: &error,
            state: &state,
            law_state: &law_state,
        };
        let s = Vector1::new(y[0]);
        let (vd, ad) = law.state_rate(&s, &ctx);
        Vector3::new(law.rate(&s, &ctx)[0] + f_tilde(t), vd[0], ad[0])
    };
    let init = law.initial_state();
    let mut y = Vector3::new(case.s0, init.0[0], init.1[0]);
    // A discrete step can overshoot α_m by one step of −c·h.
    let floor = init.1[0].min(p.alpha_min) - speed * h - 1e-9;
    let base = |c: Counterexample| {
        c.with("s0", case.s0)
            .with("F̃(0)", case.f0)
            .with("L", case.lipschitz)
            .with("a", case.amplitude)
            .with("ω", case.omega)
    };
    let steps = (horizon / h).ceil() as u64;
    let half = steps / 2;
    let (mut sup_first, mut sup_second) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut reached: Option<f64> = None;
    let mut t = 0.0;
    for n in 0..=steps {
        let alpha = y[2];
        report.record(Property::AdaptiveSuperTwisting, alpha - floor);
        if !(alpha >= floor) {
            return Err(base(Counterexample::new(
                Property::AdaptiveSuperTwisting,
                ("α(t)", alpha),
                Relation::AtLeast,
                floor,
                "min(α(0), α_m) − c·h",
            ))
            .with("t", t));
        }
        if reached.is_none() && y[0].abs() <= p.mu {
            reached = Some(t);
        }
        if n <= half {
            sup_first = sup_first.max(alpha);
        } else {
            sup_second = sup_second.max(alpha);
        }
        if n == half && reached.is_none() {
            return Err(base(Counterexample::new(
                Property::AdaptiveSuperTwisting,
                ("|s(T/2)|", y[0].abs()),
                Relation::AtMost,
                p.mu,
                "μ: the band reached by T/2",
            ))
            .with("α(T/2)", alpha)
            .note(format!("|s| > μ over [0, {t:.3}]")));
        }
        if n == steps {
            break;
        }
        y = rk4(rhs, t, &y, h, &rhs(t, &y));
        t += h;
    }
    let allowed = sup_first + 10.0 * speed * h;
    report.record(Property::GainBounded, allowed - sup_second);
    if !(sup_second <= allowed) {
        return Err(base(Counterexample::new(
            Property::GainBounded,
            ("sup α on [T/2, T]", sup_second),
            Relation::AtMost,
            allowed,
            "sup α on [0, T/2] + 10·c·h: the gain does not wind up",
        ))
        .with("t(|s| ≤ μ)", reached.unwrap_or(f64::NAN)));
    }
    Ok(())
}

/// Checks an adaptive super-twisting law against the claim of Shtessel, Taleb & Plestan
/// with parameters `params` (μ, α_m, ω1, γ1; usually `law.params()`) on `config.cases`
/// random perturbations with |dF̃/dt| ≤ L (see [`check_adaptive_super_twisting_case`]).
/// Holds under conditions: the horizon must be long enough for α to outgrow the
/// perturbation (2εα > L + 2L²/α², the condition of [`SuperTwistingCertificate`], is
/// reached after about (α_c − α(0))/c).
pub fn check_adaptive_super_twisting<L>(
    law: &L,
    params: &AdaptiveSuperTwistingParams<f64>,
    config: &AdaptiveSuperTwistingCheckConfig,
) -> Result<Report, VerifyError>
where
    L: ReachingLaw<f64, 1, State = (SVector<f64, 1>, SVector<f64, 1>)> + ?Sized,
{
    config.validate()?;
    let strategy = adaptive_super_twisting_case(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_adaptive_super_twisting_case(law, params, config, case, report)
    })
}

/// The strategy [`check_adaptive_super_twisting`] draws from: |s0| log-uniform in
/// `sliding`, either sign; F̃(0) uniform in ±`disturbance`; L log-uniform in `lipschitz`;
/// a ∈ [−1, 1]; ω = 0 (a ramp) one time in four, else uniform in [0.1, 10); φ ∈ [0, 2π).
/// Assumes a validated config.
pub fn adaptive_super_twisting_case(
    config: &AdaptiveSuperTwistingCheckConfig,
) -> impl Strategy<Value = AdaptiveSuperTwistingCase> + use<> {
    let d = config.disturbance;
    (
        strategies::magnitude(config.sliding.0, config.sliding.1),
        prop_oneof![Just(1.0), Just(-1.0)],
        -d..=d,
        strategies::magnitude(config.lipschitz.0, config.lipschitz.1),
        -1.0..=1.0f64,
        prop_oneof![1 => Just(0.0), 3 => 0.1..10.0f64],
        0.0..core::f64::consts::TAU,
    )
        .prop_map(|(s, sg, f0, lipschitz, amplitude, omega, phase)| {
            AdaptiveSuperTwistingCase {
                s0: s * sg,
                f0,
                lipschitz,
                amplitude,
                omega,
                phase,
            }
        })
}

/// [`check_adaptive_super_twisting`] of a law against its own parameters.
pub fn check_adaptive_super_twisting_law(
    law: &AdaptiveSuperTwistingReachingLaw<f64>,
    config: &AdaptiveSuperTwistingCheckConfig,
) -> Result<Report, VerifyError> {
    check_adaptive_super_twisting(law, law.params(), config)
}
