//! Lemma 2 as an executable property: the observer's error F̃ = F − F̂ decays as e^{−kt}
//! for a constant F and stays within sup|Ḟ|/k for a bounded-rate one.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::runner::{VerifyError, cases, run_cases};
use crate::context::{AppliedControl, Context};
use crate::error::{ParamError, check};
use crate::observers::{DisturbanceObserver, NullObserver, Observer};
use crate::scalar::Real;
use crate::sim::ode::rk4_step;
use crate::state::{DesiredState, JointState, OdeState};
use nalgebra::SVector;
use proptest::prelude::*;

/// The convergence an observer claims, in the form of Lemma 2.
///
/// Along ẋ2 = a + F(t) (a = Q(x) + P(x)u, the nominal acceleration the observer is told),
/// the error obeys, per joint,
///
/// |F̃ᵢ(t)| ≤ e^{−kᵢt}|F̃ᵢ(0)| + (1 − e^{−kᵢt})·sup|Ḟᵢ|/kᵢ  (kᵢ > 0),
/// |F̃ᵢ(t)| ≤ |F̃ᵢ(0)| + t·sup|Ḟᵢ|                         (kᵢ = 0),
///
/// and F̃ᵢ(t) = F̃ᵢ(0)e^{−kᵢt} exactly when F is constant.
pub trait ObserverGuarantee<T: Real, const N: usize>: Observer<T, N> {
    /// kᵢ ≥ 0 per joint.
    fn error_decay_rate(&self) -> SVector<T, N>;
}

/// Eq. (9)–(11): F̂̇ = ż + Kẋ2 = K(F − F̂), so F̃̇ = Ḟ − KF̃ and kᵢ is the observer gain
/// (Lemma 2; the paper's ref. \[26\]).
impl<T: Real, const N: usize> ObserverGuarantee<T, N> for DisturbanceObserver<T, N> {
    fn error_decay_rate(&self) -> SVector<T, N> {
        *self.gain()
    }
}

/// F̂ = 0, so F̃ = F: no decay (k = 0), and |F(t)| ≤ |F(0)| + t·sup|Ḟ|.
impl<T: Real, const N: usize> ObserverGuarantee<T, N> for NullObserver {
    fn error_decay_rate(&self) -> SVector<T, N> {
        SVector::zeros()
    }
}

/// What [`check_observer`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObserverCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// |F0ᵢ| ≤ this (the constant part of F).
    pub offset: f64,
    /// |Aᵢ| ≤ this (the sinusoidal part of F, A sin(ωt + φ)).
    pub amplitude: f64,
    /// ω range (rad/s).
    pub omega: (f64, f64),
    /// |q̇ᵢ(0)| ≤ this.
    pub velocity: f64,
    /// |nominal acceleration amplitude| ≤ this (a(t) = B sin(νt), ν ∈ [0.1, 5]).
    pub nominal_acceleration: f64,
    /// Simulated horizon in time constants 1/k_min (k = 0: in seconds).
    pub horizon: f64,
}

impl Default for ObserverCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x0b5e_77e5,
            offset: 20.0,
            amplitude: 20.0,
            omega: (0.1, 10.0),
            velocity: 5.0,
            nominal_acceleration: 50.0,
            horizon: 5.0,
        }
    }
}

impl ObserverCheckConfig {
    /// Non-negative magnitudes, a positive ω range, a positive horizon, cases ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::non_negative("offset", self.offset)?;
        check::non_negative("amplitude", self.amplitude)?;
        check::positive_range("omega", self.omega)?;
        check::non_negative("velocity", self.velocity)?;
        check::non_negative("nominal_acceleration", self.nominal_acceleration)?;
        check::positive("horizon", self.horizon)?;
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

/// One random case: F(t) = F0 + A sin(ωt + φ) per joint (A = 0 in one case in three:
/// a constant disturbance), q(0), q̇(0), and a nominal acceleration a(t) = B sin(νt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObserverCase<const N: usize> {
    /// F0.
    pub offset: SVector<f64, N>,
    /// A (all zero: constant F).
    pub amplitude: SVector<f64, N>,
    /// ω.
    pub omega: SVector<f64, N>,
    /// φ.
    pub phase: SVector<f64, N>,
    /// x(0).
    pub initial: JointState<f64, N>,
    /// B.
    pub nominal_amplitude: SVector<f64, N>,
    /// ν.
    pub nominal_omega: SVector<f64, N>,
}

impl<const N: usize> ObserverCase<N> {
    /// The disturbance Fᵢ(t) = F0ᵢ + Aᵢ sin(ωᵢt + φᵢ).
    pub fn disturbance(&self, t: f64) -> SVector<f64, N> {
        SVector::from_fn(|i, _| {
            self.offset[i] + self.amplitude[i] * (self.omega[i] * t + self.phase[i]).sin()
        })
    }
    /// The nominal acceleration aᵢ(t) = Bᵢ sin(νᵢt).
    pub fn nominal(&self, t: f64) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.nominal_amplitude[i] * (self.nominal_omega[i] * t).sin())
    }
    /// sup|Ḟᵢ| = |Aᵢ|ωᵢ.
    pub fn rate_bound(&self) -> SVector<f64, N> {
        self.amplitude.abs().component_mul(&self.omega)
    }
}

fn vector<const N: usize>(
    s: impl Strategy<Value = f64> + Clone,
) -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(s).prop_map(SVector::from)
}

/// The strategy [`check_observer`] draws from. Assumes a validated config.
pub fn observer_case<const N: usize>(
    config: &ObserverCheckConfig,
) -> impl Strategy<Value = ObserverCase<N>> + use<N> {
    let c = *config;
    let amplitude = prop_oneof![
        2 => vector::<N>(-c.amplitude..=c.amplitude),
        1 => Just(SVector::<f64, N>::zeros()),
    ];
    (
        vector::<N>(-c.offset..=c.offset),
        amplitude,
        vector::<N>(c.omega.0..=c.omega.1),
        vector::<N>(0.0..core::f64::consts::TAU),
        vector::<N>(-1.0..=1.0_f64),
        vector::<N>(-c.velocity..=c.velocity),
        vector::<N>(-c.nominal_acceleration..=c.nominal_acceleration),
        vector::<N>(0.1..=5.0_f64),
    )
        .prop_map(
            |(offset, amplitude, omega, phase, q, qd, nominal_amplitude, nominal_omega)| {
                ObserverCase {
                    offset,
                    amplitude,
                    omega,
                    phase,
                    initial: JointState { q, qd },
                    nominal_amplitude,
                    nominal_omega,
                }
            },
        )
}

/// The most RK4 steps [`check_observer_case`] and
/// [`check_convergence_case`](super::check_convergence_case) take on one case (10⁷: seconds).
pub const MAX_OBSERVER_STEPS: f64 = 1e7;

/// Simulates the observer on one case and checks Lemma 2's bound at every RK4 step (and
/// the exact decay when F is constant).
///
/// The plant is ẋ1 = x2, ẋ2 = a(t) + F(t); the observer's ż = `state_rate(z, x, a(t))`.
/// It runs over T = `horizon`/min kᵢ>0 (T = `horizon` seconds if all kᵢ = 0) in ⌈T/h⌉ steps
/// of h = 0.01/max(kᵢ, ωᵢ, νᵢ, 1/T); a case that would take more than
/// [`MAX_OBSERVER_STEPS`] steps is a `Harness` counterexample. Tolerance per joint:
/// 1e-8·(1 + ‖z‖∞ + |F̂ᵢ| + |Fᵢ| + |F̃ᵢ(0)|) (RK4's error at this step is orders of
/// magnitude below it). A counterexample carries the whole case (F0, A, ω, φ, q(0), q̇(0),
/// B, ν), so the failing run can be rebuilt.
pub fn check_observer_case<O, const N: usize>(
    observer: &O,
    horizon: f64,
    case: &ObserverCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    O: ObserverGuarantee<f64, N> + ?Sized,
{
    let k = observer.error_decay_rate();
    let k_min = k
        .iter()
        .copied()
        .filter(|&x| x > 0.0)
        .fold(f64::INFINITY, f64::min);
    let t_end = if k_min.is_finite() {
        horizon / k_min
    } else {
        horizon
    };
    let fastest = k
        .iter()
        .chain(case.omega.iter())
        .chain(case.nominal_omega.iter())
        .fold(1.0 / t_end, |m, &x| m.max(x));
    let h = 0.01 / fastest;
    // A claimed rate near 0 (k = 1e-12: a horizon of 5·10¹² s) would run for ever.
    let steps = t_end / h;
    if !(steps <= MAX_OBSERVER_STEPS) {
        return Err(Counterexample::new(
            Property::Harness,
            ("RK4 steps", steps),
            Relation::AtMost,
            MAX_OBSERVER_STEPS,
            "the step budget",
        )
        .with("k", k)
        .note("the claimed decay rates make the simulated horizon too long"));
    }
    let rate_bound = case.rate_bound();
    let constant = case.amplitude.iter().all(|&a| a == 0.0);

    // The observer sees the measured state only; the reference and the model are
    // irrelevant to it (M0 = I, b0 = 0, so u = Q + P u = a(t)).
    let xd = DesiredState {
        q: SVector::zeros(),
        qd: SVector::zeros(),
        qdd: SVector::zeros(),
    };
    let ctx_at = |t: f64, x: &JointState<f64, N>| Context::without_model(t, x, &xd);
    let x0 = case.initial;
    let mut y = (x0, observer.initial_state(&ctx_at(0.0, &x0)));
    let f_tilde0 = case.disturbance(0.0) - observer.estimate(&y.1, &ctx_at(0.0, &x0));
    let mut deriv = |t: f64, y: &(JointState<f64, N>, O::State)| {
        let a = case.nominal(t);
        let applied = AppliedControl {
            u: a,
            nominal_acceleration: a,
        };
        let x = JointState::new(y.0.qd, a + case.disturbance(t));
        Ok::<_, core::convert::Infallible>((
            x,
            observer.state_rate(&y.1, &ctx_at(t, &y.0), &applied),
        ))
    };
    // Counted steps at t = n·h: no accumulated rounding, and the loop ends whatever t is.
    let n_steps = steps.ceil() as usize;
    for n in 0..n_steps {
        let Ok(next) = rk4_step(&mut deriv, n as f64 * h, &y, h);
        y = next;
        let t = (n + 1) as f64 * h;
        let (x, z) = (&y.0, &y.1);
        let z_scale = z.values().fold(0.0, |m: f64, v| m.max(v.abs()));

        let f = case.disturbance(t);
        let f_hat = observer.estimate(z, &ctx_at(t, x));
        let f_tilde = f - f_hat;
        for i in 0..N {
            let decay = (-k[i] * t).exp();
            let forced = if k[i] > 0.0 { (1.0 - decay) / k[i] } else { t };
            let bound = decay * f_tilde0[i].abs() + forced * rate_bound[i];
            let tol = 1e-8 * (1.0 + z_scale + f_hat[i].abs() + f[i].abs() + f_tilde0[i].abs());
            report.record(Property::ObserverErrorBound, bound + tol - f_tilde[i].abs());
            let cx = |c: Counterexample| {
                c.with("joint", i as f64)
                    .with("t", t)
                    .with("k", k)
                    .with("F0", case.offset)
                    .with("A", case.amplitude)
                    .with("ω", case.omega)
                    .with("φ", case.phase)
                    .with("q(0)", case.initial.q)
                    .with("q̇(0)", case.initial.qd)
                    .with("B", case.nominal_amplitude)
                    .with("ν", case.nominal_omega)
                    .with("F̃(0)", f_tilde0)
                    .with("F̃(t)", f_tilde)
            };
            if !(f_tilde[i].abs() <= bound + tol) {
                return Err(cx(Counterexample::new(
                    Property::ObserverErrorBound,
                    ("|F̃ᵢ(t)|", f_tilde[i].abs()),
                    Relation::AtMost,
                    bound,
                    "e^{−kt}|F̃(0)| + (1 − e^{−kt})·sup|Ḟ|/k",
                )));
            }
            if constant {
                let exact = f_tilde0[i] * decay;
                let err = (f_tilde[i] - exact).abs();
                report.record(Property::ObserverExponentialDecay, tol - err);
                if !(err <= tol) {
                    return Err(cx(Counterexample::new(
                        Property::ObserverExponentialDecay,
                        ("|F̃ᵢ(t) − F̃ᵢ(0)e^{−kt}|", err),
                        Relation::AtMost,
                        tol,
                        "the tolerance",
                    )));
                }
            }
        }
    }
    Ok(())
}

/// Checks Lemma 2 as the observer states it ([`ObserverGuarantee`]) on random cases.
///
/// ```
/// use slidemode::observers::DisturbanceObserver;
/// use slidemode::verify::{ObserverCheckConfig, check_observer};
///
/// let observer = DisturbanceObserver::<f64, 2>::uniform(40.0)?; // the paper's K = 40
/// let report = check_observer(&observer, &ObserverCheckConfig { cases: 8, ..Default::default() })?;
/// println!("{report}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_observer<O, const N: usize>(
    observer: &O,
    config: &ObserverCheckConfig,
) -> Result<Report, VerifyError>
where
    O: ObserverGuarantee<f64, N> + ?Sized,
{
    config.validate()?;
    let strategy = observer_case::<N>(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_observer_case(observer, config.horizon, case, report)
    })
}
