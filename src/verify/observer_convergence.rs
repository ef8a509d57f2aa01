//! The convergence claims of the disturbance observers beyond Lemma 2's first-order form:
//! linear error dynamics of any order (the DO, Chen's NDO, the ESO, the high-gain
//! observer) and finite-time exact convergence (Levant's differentiators, the FTDO).
//!
//! [`ObserverGuarantee`](super::ObserverGuarantee) states Lemma 2 (F̃̇ = Ḟ − kF̃). An
//! observer with more states (the ESO's triple pole) or a discontinuous one (a
//! sliding-mode differentiator) does not have that form; [`ConvergenceGuarantee`] lets
//! each state its own claim, and [`check_observer_convergence`] tests it on the same
//! random cases as `check_observer` (ẋ2 = a(t) + F(t), F = F0 + A sin(ωt + φ)).

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::observer::{MAX_OBSERVER_STEPS, ObserverCase, observer_case};
use super::runner::{VerifyError, cases, run_cases};
use crate::context::{AppliedControl, Context};
use crate::error::{ParamError, check};
use crate::observers::{
    AnyObserver, DifferentiatorOrder, DisturbanceObserver, ExtendedStateObserver,
    FiniteTimeDisturbanceObserver, HighGainObserver, LevantDifferentiator,
    NonlinearDisturbanceObserver, NullObserver, Observer,
};
use crate::scalar::Real;
use crate::sim::ode::rk4_step;
use crate::state::{DesiredState, JointState, OdeState};
use nalgebra::{SMatrix, SVector};

/// The largest order of the linear error dynamics a claim may state.
pub const MAX_LINEAR_ORDER: usize = 3;

/// What an observer claims about its error F̃ = F − F̂ along ẋ2 = a + F(t), when started
/// as its `initial_state` does from the measured x(0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ConvergenceClaim<const N: usize> {
    /// Linear error dynamics of order m ≤ [`MAX_LINEAR_ORDER`] in observer form, per joint:
    /// ė_k = −c_k e_1 + e_{k+1} (k < m), ė_m = −c_m e_1 + Ḟ, with e(0) = (0, …, 0, F̃(0))
    /// and F̃ = e_m, exactly, for any F (F̂ = sat(F − e_m, M) when `saturation` is M).
    /// m = 1 is Lemma 2 with k = c_1; m = 0 means F̂ = 0 (F̃ = F).
    Linear {
        /// m.
        order: usize,
        /// c_1 … c_m per joint (row i, columns 0 … m − 1; the rest are not read, and 0 in
        /// the crate's own claims).
        coefficients: SMatrix<f64, N, MAX_LINEAR_ORDER>,
        /// For a constant F: |F̃ᵢ(t)| ≤ |F̃ᵢ(0)|·e^{−λᵢt}·Σ_{k<μ}(λᵢt)^k/k! (an m-fold pole
        /// at −λᵢ when μ = m), as (λ, μ).
        envelope: Option<(SVector<f64, N>, usize)>,
        /// The output saturation M (F̂ clipped to [−M, M]).
        saturation: Option<f64>,
    },
    /// Finite-time exact convergence of an n-th-order sliding-mode differentiator: if
    /// |F^{(n)}ᵢ| ≤ Lᵢ then F̂ᵢ = Fᵢ (to the sampling accuracy `band_factor`·Lᵢ·hⁿ at
    /// step h) for t ≥ Tᵢ = T̄ᵢ·‖σ(0)‖_h, with the homogeneous norm
    /// ‖σ(0)‖_h = max_k(|σ_k(0)|/Lᵢ)^{1/(n+1−k)} of the initial errors σ_1 = −F̃(0),
    /// σ_2 = −Ḟ(0) (the observer starts with z0 = q̇(0) and its derivative estimates 0).
    FiniteTime {
        /// n ∈ {1, 2}.
        order: usize,
        /// Lᵢ.
        lipschitz: SVector<f64, N>,
        /// T̄ᵢ (seconds per unit homogeneous norm).
        settling: SVector<f64, N>,
    },
}

/// An observer's stated convergence ([`ConvergenceClaim`]).
pub trait ConvergenceGuarantee<T: Real, const N: usize>: Observer<T, N> {
    /// The claim.
    fn convergence(&self) -> ConvergenceClaim<N>;
}

fn linear<const N: usize>(
    order: usize,
    coefficient: impl Fn(usize, usize) -> f64,
    envelope: Option<(SVector<f64, N>, usize)>,
    saturation: Option<f64>,
) -> ConvergenceClaim<N> {
    ConvergenceClaim::Linear {
        order,
        coefficients: SMatrix::from_fn(|i, k| if k < order { coefficient(i, k) } else { 0.0 }),
        envelope,
        saturation,
    }
}

/// F̂ = 0: m = 0.
impl<T: Real, const N: usize> ConvergenceGuarantee<T, N> for NullObserver {
    fn convergence(&self) -> ConvergenceClaim<N> {
        linear(0, |_, _| 0.0, None, None)
    }
}

/// Lemma 2: m = 1, c_1 = k, envelope e^{−kt} (Eq. 9–11).
impl<const N: usize> ConvergenceGuarantee<f64, N> for DisturbanceObserver<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        let k = *self.gain();
        linear(1, |i, _| k[i], Some((k, 1)), None)
    }
}

/// Chen et al. (2000) in the harness's model-free context (M0 = I, b0 = 0): d̃ = F̃ and
/// d̃̇ = −X⁻¹M0⁻¹d̃ + ḋ = −diag(c)F̃ + Ḟ, so m = 1, c_1 = cᵢ. (Along a configuration-
/// dependent M0 the claim is Chen's Lyapunov identity:
/// [`check_chen_convergence`](super::check_chen_convergence).)
impl<const N: usize> ConvergenceGuarantee<f64, N> for NonlinearDisturbanceObserver<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        let c = self.params().c;
        linear(1, |i, _| c[i], Some((c, 1)), None)
    }
}

/// Gao (2003): m = 3, c = (3ω0, 3ω0², ω0³), a triple pole at −ω0.
impl<const N: usize> ConvergenceGuarantee<f64, N> for ExtendedStateObserver<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        let w = self.params().bandwidth;
        linear(3, |i, k| self.gains(i)[k], Some((w, 3)), None)
    }
}

/// Freidovich & Khalil (2008): m = 3, c_k = α_k/ε^k; with α = (3, 3, 1) a triple pole at
/// −1/ε (the envelope is claimed only then). The claim's e(0) = (0, 0, F̃(0)) is that of
/// [`HighGainStart::Measured`](crate::observers::HighGainStart); started with
/// `PositionOnly`, e2(0) = q̇(0) ≠ 0 and the check rejects the claim (the peaking).
impl<const N: usize> ConvergenceGuarantee<f64, N> for HighGainObserver<f64> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        let p = self.params();
        let g = self.gains();
        let envelope = (p.alpha == [3.0, 3.0, 1.0]).then(|| (SVector::repeat(1.0 / p.epsilon), 3));
        linear(3, |_, k| g[k], envelope, p.saturation)
    }
}

/// The settling constants T̄ (n = 1, n = 2) of Levant's differentiators with the default
/// λ's. Levant's theorems prove that T is finite but give no number; these are measured
/// (the smallest T̄ that passes 128 cases of the default check at L = (50, 20), found by
/// bisection: 5.75 and 4.38, `cargo test --test verify_observers calibrate -- --ignored
/// --nocapture`) and rounded up by about 1.4.
pub const LEVANT_SETTLING: [f64; 2] = [8.0, 6.0];
/// The settling constant T̄ of the FTDO's `from_rate_bound` design (α = 2C, λ = √(12C)),
/// measured likewise (0.97) and rounded up.
pub const FTDO_SETTLING: f64 = 1.4;

/// Levant (1998, 2003): finite-time exactness for |F^{(n)}| ≤ L.
impl<const N: usize> ConvergenceGuarantee<f64, N> for LevantDifferentiator<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        let p = self.params();
        let n = p.order.n();
        let t_bar = match p.order {
            DifferentiatorOrder::First => LEVANT_SETTLING[0],
            DifferentiatorOrder::Second => LEVANT_SETTLING[1],
        };
        ConvergenceClaim::FiniteTime {
            order: n,
            lipschitz: p.lipschitz,
            settling: SVector::repeat(t_bar),
        }
    }
}

/// Levant (1998)'s theorem with the observer's C: finite-time exactness for |Ḟ| ≤ C.
impl<const N: usize> ConvergenceGuarantee<f64, N> for FiniteTimeDisturbanceObserver<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        ConvergenceClaim::FiniteTime {
            order: 1,
            lipschitz: self.params().rate_bound,
            settling: SVector::repeat(FTDO_SETTLING),
        }
    }
}

/// The claim of whichever observer the enum holds.
impl<const N: usize> ConvergenceGuarantee<f64, N> for AnyObserver<f64, N> {
    fn convergence(&self) -> ConvergenceClaim<N> {
        match self {
            Self::Null(o) => ConvergenceGuarantee::<f64, N>::convergence(o),
            Self::Disturbance(o) => o.convergence(),
            Self::Nonlinear(o) => o.convergence(),
            Self::ExtendedState(o) => o.convergence(),
            Self::HighGain(o) => ConvergenceGuarantee::<f64, N>::convergence(o),
            Self::Levant(o) => o.convergence(),
            Self::FiniteTime(o) => o.convergence(),
        }
    }
}

/// What [`check_observer_convergence`] samples and how it judges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConvergenceCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// |F0ᵢ| ≤ this.
    pub offset: f64,
    /// |Aᵢ| ≤ this (for a finite-time claim clipped to |A|ωⁿ ≤ L).
    pub amplitude: f64,
    /// ω range (rad/s).
    pub omega: (f64, f64),
    /// |q̇ᵢ(0)| ≤ this.
    pub velocity: f64,
    /// |B| ≤ this (a(t) = B sin νt).
    pub nominal_acceleration: f64,
    /// Linear claims: the horizon in slowest time constants 1/minᵢ c_m^{1/m} (seconds for
    /// m = 0). Finite-time claims: seconds simulated after the claimed T.
    pub horizon: f64,
    /// Finite-time claims: the RK4 step h (s).
    pub step: f64,
    /// Finite-time claims: the accuracy band after T is `band_factor`·L·hⁿ.
    pub band_factor: f64,
    /// Linear claims: the relative tolerance.
    pub tolerance: f64,
}

impl Default for ConvergenceCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0xc0_4e_e4_6e,
            offset: 20.0,
            amplitude: 20.0,
            omega: (0.1, 10.0),
            velocity: 5.0,
            nominal_acceleration: 50.0,
            horizon: 5.0,
            step: 1e-4,
            band_factor: 4.0,
            tolerance: 1e-7,
        }
    }
}

impl ConvergenceCheckConfig {
    /// Non-negative magnitudes, a positive ω range, positive horizon, step, factors.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::non_negative("offset", self.offset)?;
        check::non_negative("amplitude", self.amplitude)?;
        check::positive_range("omega", self.omega)?;
        check::non_negative("velocity", self.velocity)?;
        check::non_negative("nominal_acceleration", self.nominal_acceleration)?;
        check::positive("horizon", self.horizon)?;
        check::positive("step", self.step)?;
        check::positive("band_factor", self.band_factor)?;
        check::positive("tolerance", self.tolerance)?;
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }

    fn observer_config(&self) -> super::ObserverCheckConfig {
        super::ObserverCheckConfig {
            cases: self.cases,
            seed: self.seed,
            offset: self.offset,
            amplitude: self.amplitude,
            omega: self.omega,
            velocity: self.velocity,
            nominal_acceleration: self.nominal_acceleration,
            horizon: self.horizon,
        }
    }
}

/// F(t) and Ḟ(t) of `case` with its amplitudes replaced by `amplitude` (clipped for a
/// finite-time claim): F = F0 + A sin(ωt + φ), Ḟ = Aω cos(ωt + φ).
fn disturbance<const N: usize>(
    case: &ObserverCase<N>,
    amplitude: &SVector<f64, N>,
    t: f64,
) -> [SVector<f64, N>; 2] {
    let case = ObserverCase {
        amplitude: *amplitude,
        ..*case
    };
    let rate = SVector::from_fn(|i, _| {
        amplitude[i] * case.omega[i] * (case.omega[i] * t + case.phase[i]).cos()
    });
    [case.disturbance(t), rate]
}

/// One simulation of the observer on ẋ2 = a + F (M0 = I, b0 = 0, so u = a), with an
/// extra state of type `E` integrated alongside; `visit(t, F, F̂, z_scale, extra)` runs
/// after every step and may stop the run with a counterexample. A run of more than
/// [`MAX_OBSERVER_STEPS`] steps (a claimed pole near 0, or a settling time that long) is a
/// `Harness` counterexample before it starts.
#[allow(clippy::too_many_arguments)]
fn simulate<O, E, const N: usize>(
    observer: &O,
    case: &ObserverCase<N>,
    amplitude: &SVector<f64, N>,
    h: f64,
    t_end: f64,
    extra0: E,
    extra_rate: impl Fn(f64, &E) -> E,
    mut visit: impl FnMut(
        f64,
        &SVector<f64, N>,
        &SVector<f64, N>,
        f64,
        &E,
    ) -> Result<(), Counterexample>,
) -> Result<(), Counterexample>
where
    O: Observer<f64, N> + ?Sized,
    E: OdeState<f64>,
{
    let xd = DesiredState {
        q: SVector::zeros(),
        qd: SVector::zeros(),
        qdd: SVector::zeros(),
    };
    let ctx_at = |t: f64, x: &JointState<f64, N>| Context::without_model(t, x, &xd);
    let x0 = case.initial;
    let mut y = (x0, observer.initial_state(&ctx_at(0.0, &x0)), extra0);
    let mut deriv = |t: f64, y: &(JointState<f64, N>, O::State, E)| {
        let a = case.nominal(t);
        let applied = AppliedControl {
            u: a,
            nominal_acceleration: a,
        };
        let f = disturbance(case, amplitude, t)[0];
        Ok::<_, core::convert::Infallible>((
            JointState::new(y.0.qd, a + f),
            observer.state_rate(&y.1, &ctx_at(t, &y.0), &applied),
            extra_rate(t, &y.2),
        ))
    };
    let steps = (t_end / h).ceil();
    if !(steps <= MAX_OBSERVER_STEPS) {
        return Err(Counterexample::new(
            Property::Harness,
            ("RK4 steps", steps),
            Relation::AtMost,
            MAX_OBSERVER_STEPS,
            "the step budget",
        )
        .with("T", t_end)
        .with("h", h)
        .note("the claim's time scales make the simulated horizon too long"));
    }
    for k in 0..steps as u64 {
        let t = k as f64 * h;
        let Ok(next) = rk4_step(&mut deriv, t, &y, h);
        y = next;
        let t = (k + 1) as f64 * h;
        let z_scale = y.1.values().fold(0.0, |m: f64, v| m.max(v.abs()));
        let f = disturbance(case, amplitude, t)[0];
        let f_hat = observer.estimate(&y.1, &ctx_at(t, &y.0));
        visit(t, &f, &f_hat, z_scale, &y.2)?;
    }
    Ok(())
}

/// Σ_{k<μ} x^k/k!.
fn truncated_exp(x: f64, mu: usize) -> f64 {
    let (mut term, mut sum) = (1.0, 0.0);
    for k in 0..mu {
        sum += term;
        term *= x / (k + 1) as f64;
    }
    sum
}

/// Checks a [`ConvergenceClaim`] on one case (see [`check_observer_convergence`]).
pub fn check_convergence_case<O, const N: usize>(
    observer: &O,
    config: &ConvergenceCheckConfig,
    case: &ObserverCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    O: ConvergenceGuarantee<f64, N> + ?Sized,
{
    match observer.convergence() {
        ConvergenceClaim::Linear {
            order,
            coefficients,
            envelope,
            saturation,
        } => check_linear(
            observer,
            config,
            case,
            order,
            &coefficients,
            envelope,
            saturation,
            report,
        ),
        ConvergenceClaim::FiniteTime {
            order,
            lipschitz,
            settling,
        } => check_finite_time(observer, config, case, order, &lipschitz, &settling, report),
    }
}

#[allow(clippy::too_many_arguments)]
fn check_linear<O, const N: usize>(
    observer: &O,
    config: &ConvergenceCheckConfig,
    case: &ObserverCase<N>,
    order: usize,
    c: &SMatrix<f64, N, MAX_LINEAR_ORDER>,
    envelope: Option<(SVector<f64, N>, usize)>,
    saturation: Option<f64>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    O: Observer<f64, N> + ?Sized,
{
    if order > MAX_LINEAR_ORDER {
        return Err(Counterexample::new(
            Property::ObserverLinearErrorDynamics,
            ("m", order as f64),
            Relation::AtMost,
            MAX_LINEAR_ORDER as f64,
            "the largest order the checker integrates",
        )
        .note("the claim's order is not supported"));
    }
    // Time scales of the claimed poles: c_k^{1/k} (the ESO: 3^{1/k}ω0).
    let scale = |i: usize, k: usize| c[(i, k)].abs().powf(1.0 / (k + 1) as f64);
    let fastest = (0..N)
        .flat_map(|i| (0..order).map(move |k| (i, k)))
        .map(|(i, k)| scale(i, k))
        .chain(case.omega.iter().copied())
        .chain(case.nominal_omega.iter().copied())
        .fold(1.0, f64::max);
    let slowest = if order == 0 {
        1.0
    } else {
        (0..N)
            .map(|i| scale(i, order - 1))
            .fold(f64::INFINITY, f64::min)
    };
    let t_end = config.horizon / slowest;
    let h = (0.01 / fastest).min(t_end / 100.0);
    let amplitude = case.amplitude;
    let constant = amplitude.iter().all(|&a| a == 0.0);

    let x0 = case.initial;
    let xd = DesiredState {
        q: SVector::zeros(),
        qd: SVector::zeros(),
        qdd: SVector::zeros(),
    };
    let ctx0 = Context::without_model(0.0, &x0, &xd);
    let f_tilde0 = disturbance(case, &amplitude, 0.0)[0]
        - observer.estimate(&observer.initial_state(&ctx0), &ctx0);
    // e(0) = (0, …, 0, F̃(0)) in column m − 1.
    let e0 = SMatrix::<f64, N, MAX_LINEAR_ORDER>::from_fn(|i, k| {
        if order > 0 && k == order - 1 {
            f_tilde0[i]
        } else {
            0.0
        }
    });
    let error_rate = |t: f64, e: &SMatrix<f64, N, MAX_LINEAR_ORDER>| {
        let f_dot = disturbance(case, &amplitude, t)[1];
        SMatrix::<f64, N, MAX_LINEAR_ORDER>::from_fn(|i, k| {
            if k >= order {
                0.0
            } else {
                let next = if k + 1 < order {
                    e[(i, k + 1)]
                } else {
                    f_dot[i]
                };
                -c[(i, k)] * e[(i, 0)] + next
            }
        })
    };
    simulate(
        observer,
        case,
        &amplitude,
        h,
        t_end,
        e0,
        error_rate,
        |t, f, f_hat, z_scale, e| {
            for i in 0..N {
                let e_m = if order == 0 { f[i] } else { e[(i, order - 1)] };
                let mut claimed = f[i] - e_m;
                if let Some(m) = saturation {
                    claimed = claimed.clamp(-m, m);
                }
                let err = (f_hat[i] - claimed).abs();
                let tol = config.tolerance * (1.0 + z_scale + f[i].abs() + f_tilde0[i].abs());
                report.record(Property::ObserverLinearErrorDynamics, tol - err);
                let coefficients = SVector::<f64, MAX_LINEAR_ORDER>::from_fn(|k, _| c[(i, k)]);
                let cx = |cx: Counterexample| {
                    cx.with("joint", i as f64)
                        .with("t", t)
                        .with("m", order as f64)
                        .with("c", coefficients)
                        .with("F0", case.offset)
                        .with("A", case.amplitude)
                        .with("ω", case.omega)
                        .with("F̃(0)", f_tilde0)
                        .with("F̂(t)", *f_hat)
                };
                if !(err <= tol) {
                    return Err(cx(Counterexample::new(
                        Property::ObserverLinearErrorDynamics,
                        ("|F̂ᵢ(t) − (F − e_m)ᵢ(t)|", err),
                        Relation::AtMost,
                        tol,
                        "the tolerance",
                    )));
                }
                if let (true, Some((rate, mu))) = (constant, envelope) {
                    let bound =
                        f_tilde0[i].abs() * (-rate[i] * t).exp() * truncated_exp(rate[i] * t, mu);
                    let f_tilde = (f[i] - f_hat[i]).abs();
                    report.record(Property::ObserverExponentialEnvelope, bound + tol - f_tilde);
                    if !(f_tilde <= bound + tol) {
                        return Err(cx(Counterexample::new(
                            Property::ObserverExponentialEnvelope,
                            ("|F̃ᵢ(t)|", f_tilde),
                            Relation::AtMost,
                            bound,
                            "|F̃(0)|·e^{−λt}·Σ_{k<μ}(λt)^k/k!",
                        )
                        .with("λ", rate)
                        .with("μ", mu as f64)));
                    }
                }
            }
            Ok(())
        },
    )
}

fn check_finite_time<O, const N: usize>(
    observer: &O,
    config: &ConvergenceCheckConfig,
    case: &ObserverCase<N>,
    order: usize,
    lipschitz: &SVector<f64, N>,
    settling: &SVector<f64, N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    O: Observer<f64, N> + ?Sized,
{
    if !(1..=2).contains(&order) {
        return Err(Counterexample::new(
            Property::ObserverFiniteTimeExactness,
            ("n", order as f64),
            Relation::AtMost,
            2.0,
            "the orders the checker supports (1, 2)",
        ));
    }
    // |F^{(n)}| = |A|ωⁿ ≤ L: clip the amplitudes.
    let amplitude = SVector::<f64, N>::from_fn(|i, _| {
        let a = case.amplitude[i];
        let peak = a.abs() * case.omega[i].powi(order as i32);
        if peak > lipschitz[i] {
            a * lipschitz[i] / peak
        } else {
            a
        }
    });
    let x0 = case.initial;
    let xd = DesiredState {
        q: SVector::zeros(),
        qd: SVector::zeros(),
        qdd: SVector::zeros(),
    };
    let ctx0 = Context::without_model(0.0, &x0, &xd);
    let d0 = disturbance(case, &amplitude, 0.0);
    let f_tilde0 = d0[0] - observer.estimate(&observer.initial_state(&ctx0), &ctx0);
    let settle = SVector::<f64, N>::from_fn(|i, _| {
        let l = lipschitz[i];
        let norm = match order {
            1 => f_tilde0[i].abs() / l,
            _ => (f_tilde0[i].abs() / l).sqrt().max(d0[1][i].abs() / l),
        };
        settling[i] * norm
    });
    let t_end = settle.max() + config.horizon;
    let h = config.step;
    simulate(
        observer,
        case,
        &amplitude,
        h,
        t_end,
        (),
        |_, _| (),
        |t, f, f_hat, _, _| {
            for i in 0..N {
                if t < settle[i] {
                    continue;
                }
                let band = config.band_factor * lipschitz[i] * h.powi(order as i32)
                    + 1e-9 * (1.0 + f[i].abs());
                let err = (f[i] - f_hat[i]).abs();
                report.record(Property::ObserverFiniteTimeExactness, band - err);
                if !(err <= band) {
                    return Err(Counterexample::new(
                        Property::ObserverFiniteTimeExactness,
                        ("|F̃ᵢ(t)|", err),
                        Relation::AtMost,
                        band,
                        "band_factor·L·hⁿ after the claimed T",
                    )
                    .with("joint", i as f64)
                    .with("t", t)
                    .with("T", settle)
                    .with("n", order as f64)
                    .with("L", *lipschitz)
                    .with("F0", case.offset)
                    .with("A (clipped)", amplitude)
                    .with("ω", case.omega)
                    .with("F̃(0)", f_tilde0)
                    .with("F̂(t)", *f_hat));
                }
            }
            Ok(())
        },
    )
}

/// Checks the observer's [`ConvergenceClaim`] on random cases.
///
/// The plant is ẋ1 = x2, ẋ2 = a(t) + F(t) with F = F0 + A sin(ωt + φ) (A = 0 one case in
/// three) and a(t) = B sin νt the nominal acceleration the observer is told (M0 = I,
/// b0 = 0). Linear claims: RK4 at h = 0.01/(fastest of c_k^{1/k}, ω, ν) of the plant, the
/// observer and the claimed error ODE together; every step F̂ must equal the claim's
/// F − e_m to `tolerance`·(1 + |z| + |F| + |F̃(0)|), and for a constant F stay within the
/// envelope. Finite-time claims: RK4 at `step`, F's amplitude clipped to |F^{(n)}| ≤ L;
/// every step after the claimed T, |F̃ᵢ| ≤ `band_factor`·Lᵢ·hⁿ. A case that would take
/// more than [`MAX_OBSERVER_STEPS`] steps (a claimed c_m near 0 makes the horizon
/// `horizon`/c_m^{1/m} that long) is a `Harness` counterexample, not a hang.
///
/// ```
/// use slidemode::observers::ExtendedStateObserver;
/// use slidemode::verify::{ConvergenceCheckConfig, check_observer_convergence};
///
/// let eso = ExtendedStateObserver::<f64, 2>::uniform(50.0)?;
/// let config = ConvergenceCheckConfig { cases: 4, ..Default::default() };
/// println!("{}", check_observer_convergence(&eso, &config)?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_observer_convergence<O, const N: usize>(
    observer: &O,
    config: &ConvergenceCheckConfig,
) -> Result<Report, VerifyError>
where
    O: ConvergenceGuarantee<f64, N> + ?Sized,
{
    config.validate()?;
    let strategy = observer_case::<N>(&config.observer_config());
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_convergence_case(observer, config, case, report)
    })
}

#[cfg(test)]
mod tests {
    use super::truncated_exp;

    /// Σ_{k<μ} x^k/k! term by term: μ = 0 is the empty sum, μ = 4 at x = 3 is
    /// 1 + 3 + 9/2 + 27/6 = 13, and large μ tends to eˣ.
    #[test]
    fn the_truncated_exponential_by_hand() {
        assert_eq!(truncated_exp(3.0, 0), 0.0);
        assert_eq!(truncated_exp(3.0, 1), 1.0);
        assert_eq!(truncated_exp(3.0, 2), 4.0);
        assert_eq!(truncated_exp(3.0, 4), 13.0);
        assert!((truncated_exp(0.5, 30) - 0.5f64.exp()).abs() < 1e-15);
    }
}
