//! Theorem 1 as an executable property: the Lyapunov function V = ½sᵀs + V_K(K̃) of
//! Eq. (23) decreases as Eq. (25) claims, for any reaching law with any adaptation law.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::runner::{VerifyError, cases, run_cases};
use super::strategies;
use crate::adaptation::{
    AdaptationLaw, AnyAdaptation, DeadZoneAdaptiveLaw, FixedGain, GainSharing,
};
use crate::error::{ParamError, check};
use crate::laws::{ReachingContext, ReachingLaw, sign};
use crate::scalar::Real;
use crate::state::{JointState, OdeState, TrackingError, packed, unpacked};
use nalgebra::SVector;
use proptest::prelude::*;

/// The gain part of a Lyapunov function V = ½sᵀs + V_K(K̃), K̃ = K̂ − K1 (Eq. 18, 23), as
/// an adaptation law states it so that Theorem 1's V̇ can be evaluated.
pub trait AdaptationGuarantee<T: Real, const N: usize>: AdaptationLaw<T, N> {
    /// dV_K/dt = ∇V_K(K̃)·K̂̇ at gain error `gain_error` and state rate `state_rate`;
    /// Eq. (24)'s (1/ξ)·K̃1·K̂̇1 for the paper's shared gain.
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, state_rate: &Self::State) -> T;

    /// A state this law can hold, made from an arbitrary gain `sample` (a shared gain
    /// has every entry equal): the checker draws K̂ through it.
    fn admissible_state(&self, sample: &SVector<T, N>) -> Self::State;
}

/// V_K = K̃1²/(2ξ) for a shared gain (Eq. 23), Σᵢ K̃1ᵢ²/(2ξ) per joint.
impl<T: Real, const N: usize> AdaptationGuarantee<T, N> for DeadZoneAdaptiveLaw<T> {
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, gain_rate: &SVector<T, N>) -> T {
        let p = self.params();
        match p.sharing {
            // Every entry holds the one scalar K̂1; count it once.
            GainSharing::Shared if N > 0 => gain_error[0] * gain_rate[0] / p.xi,
            GainSharing::Shared => T::zero(),
            GainSharing::PerJoint => gain_error.dot(gain_rate) / p.xi,
        }
    }

    fn admissible_state(&self, sample: &SVector<T, N>) -> SVector<T, N> {
        match self.params().sharing {
            GainSharing::Shared if N > 0 => SVector::repeat(sample[0]),
            _ => *sample,
        }
    }
}

/// A fixed gain does not adapt: V_K = 0, and the gain is the fixed one whatever the sample.
impl<T: Real, const N: usize> AdaptationGuarantee<T, N> for FixedGain<T, N> {
    fn gain_lyapunov_rate(&self, _: &SVector<T, N>, _: &()) -> T {
        T::zero()
    }

    fn admissible_state(&self, _: &SVector<T, N>) {}
}

/// The gain Lyapunov term of whichever law the enum holds.
impl<T: Real, const N: usize> AdaptationGuarantee<T, N> for AnyAdaptation<T, N> {
    fn gain_lyapunov_rate(&self, gain_error: &SVector<T, N>, state_rate: &Self::State) -> T {
        match self {
            Self::Fixed(a) => a.gain_lyapunov_rate(gain_error, &unpacked(state_rate)),
            Self::DeadZone(a) => a.gain_lyapunov_rate(gain_error, &unpacked(state_rate)),
            Self::SigmaModification(a) => a.gain_lyapunov_rate(gain_error, &unpacked(state_rate)),
            Self::Plestan(a) => a.gain_lyapunov_rate(gain_error, &unpacked(state_rate)),
            Self::ProjectedDeadZone(a) => a.gain_lyapunov_rate(gain_error, &unpacked(state_rate)),
        }
    }

    fn admissible_state(&self, sample: &SVector<T, N>) -> Self::State {
        match self {
            Self::Fixed(a) => packed(&a.admissible_state(sample)),
            Self::DeadZone(a) => packed(&a.admissible_state(sample)),
            Self::SigmaModification(a) => packed(&a.admissible_state(sample)),
            Self::Plestan(a) => packed(&a.admissible_state(sample)),
            Self::ProjectedDeadZone(a) => packed(&a.admissible_state(sample)),
        }
    }
}

/// Where the sampled s lies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SlidingRegion {
    /// Any s with |sᵢ| in the configured range.
    Anywhere,
    /// Every |sᵢ| > b (e.g. b = σ0: every joint outside the dead zone of Eq. 17).
    OutsideBand(f64),
    /// Every sᵢ > level (where Eq. 17 read literally, s > σ0, adapts).
    Above(f64),
}

/// How the sampled gain estimate relates to the ideal gain K1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GainRegion {
    /// K̂ drawn from the configured range, independently of K1.
    Any,
    /// K̂ = K1 + (a draw from the configured range): K̃ ≥ 0, the step "for t > T, K̃1 ≥ 0"
    /// of the proof of Theorem 1.
    AtLeastIdeal,
}

/// What [`check_adaptive_lyapunov`] samples and what it claims.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// η of the claim V̇ ≤ −η‖s‖₁ (the paper: ∂1, Eq. 25); ≥ 0.
    pub eta: f64,
    /// Range of the ideal gain K1 of Assumption 1, log-uniform.
    pub ideal_gain: (f64, f64),
    /// Range of the gain estimate K̂ (of K̂ − K1 under [`GainRegion::AtLeastIdeal`]).
    pub gain: (f64, f64),
    /// |sᵢ| range, log-uniform (its lower end raised to the region's band).
    pub sliding: (f64, f64),
    /// Region of s.
    pub sliding_region: SlidingRegion,
    /// Region of K̂.
    pub gain_region: GainRegion,
    /// |e1ᵢ|, |e2ᵢ| ≤ this in the context.
    pub error: f64,
    /// (|qᵢ| max, |q̇ᵢ| max) in the context.
    pub state: (f64, f64),
}

impl Default for AdaptiveCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x7e0_1e41,
            eta: 0.0,
            ideal_gain: (0.1, 20.0),
            gain: (1e-6, 50.0),
            sliding: (1e-9, 1e3),
            sliding_region: SlidingRegion::Anywhere,
            gain_region: GainRegion::Any,
            error: 2.0,
            state: (core::f64::consts::PI, 5.0),
        }
    }
}

impl AdaptiveCheckConfig {
    /// Positive ranges with min ≤ max, η ≥ 0, a region band inside the |s| range.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("ideal_gain", self.ideal_gain)?;
        check::positive_range("gain", self.gain)?;
        check::positive_range("sliding", self.sliding)?;
        check::non_negative("η", self.eta)?;
        check::non_negative("error", self.error)?;
        check::non_negative("state.q", self.state.0)?;
        check::non_negative("state.qd", self.state.1)?;
        if let SlidingRegion::OutsideBand(b) | SlidingRegion::Above(b) = self.sliding_region {
            check::non_negative("region band", b)?;
            if b >= self.sliding.1 {
                return Err(ParamError {
                    name: "region band",
                    value: b,
                    requirement: "below the |s| range's max",
                });
            }
        }
        check::at_least_one("cases", self.cases)?;
        Ok(())
    }
}

/// One random case of [`check_adaptive_lyapunov`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveCase<const N: usize> {
    /// s.
    pub s: SVector<f64, N>,
    /// The gain sample (made admissible by the adaptation law).
    pub gain_sample: SVector<f64, N>,
    /// K1, the ideal gain of Assumption 1.
    pub ideal_gain: f64,
    /// aᵢ ∈ [−1, 1]: F̃ᵢ = aᵢ·K1·|Yᵢ(s)|·sgn(sᵢ), the extremes of Eq. (19).
    pub alignment: SVector<f64, N>,
    /// Tracking errors in the context.
    pub error: TrackingError<f64, N>,
    /// State in the context.
    pub state: JointState<f64, N>,
}

/// The strategy [`check_adaptive_lyapunov`] draws from. Assumes a validated config.
pub fn adaptive_case<const N: usize>(
    config: &AdaptiveCheckConfig,
) -> impl Strategy<Value = AdaptiveCase<N>> + use<N> {
    let (lo, hi) = config.sliding;
    let s = match config.sliding_region {
        SlidingRegion::Anywhere => strategies::sliding_vector::<N>(lo, hi).boxed(),
        SlidingRegion::OutsideBand(b) => {
            strategies::sliding_vector_outside::<N>(b.max(lo), hi).boxed()
        }
        SlidingRegion::Above(b) => strategies::sliding_vector_above::<N>(b.max(lo), hi).boxed(),
    };
    let at_least = config.gain_region == GainRegion::AtLeastIdeal;
    (
        s,
        proptest::array::uniform::<_, N>(strategies::gain(config.gain.0, config.gain.1)),
        strategies::gain(config.ideal_gain.0, config.ideal_gain.1),
        strategies::alignment_vector::<N>(),
        strategies::tracking_error::<N>(config.error),
        strategies::joint_state::<N>(config.state.0, config.state.1),
    )
        .prop_map(move |(s, g, ideal_gain, alignment, error, state)| {
            let mut gain_sample = SVector::from(g);
            if at_least {
                gain_sample.add_scalar_mut(ideal_gain);
            }
            AdaptiveCase {
                s,
                gain_sample,
                ideal_gain,
                alignment,
                error,
                state,
            }
        })
}

/// Evaluates Theorem 1's V̇ at one case and checks V̇ ≤ −η‖s‖₁.
///
/// With K̂ = `adaptation.admissible_gain(gain_sample)`, Y = the law's gain regressor,
/// F̃ᵢ = aᵢK1|Yᵢ|sgn(sᵢ) (Assumption 1, Eq. 19, generalised: |F̃ᵢ| ≤ K1|Yᵢ(s)|, which is
/// K1/N(sᵢ) for Eq. 14) and K̂̇ = the adaptation's rate, the closed loop's ṡ = r(s; K̂) + F̃
/// (see [`crate::controller`]) gives (Eq. 24)
///
/// V̇ = sᵀ(r(s; K̂) + F̃) + ∇V_K(K̂ − K1)·K̂̇.
///
/// Tolerance: 1e-10 × (Σ|sᵢ|(|rᵢ| + |F̃ᵢ|) + |V̇_K|), for the cancellation of the K̂ terms.
pub fn check_adaptive_case<L, A, const N: usize>(
    law: &L,
    adaptation: &A,
    eta: f64,
    case: &AdaptiveCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    L: ReachingLaw<f64, N, State = ()> + ?Sized,
    A: AdaptationGuarantee<f64, N> + ?Sized,
{
    let state = adaptation.admissible_state(&case.gain_sample);
    let gain = adaptation.gain(&state);
    let ctx = ReachingContext {
        gain: &gain,
        error: &case.error,
        state: &case.state,
        law_state: &(),
    };
    let s = case.s;
    let k1 = case.ideal_gain;
    let regressor = law.gain_regressor(&s, &ctx);
    let f_tilde =
        SVector::<f64, N>::from_fn(|i, _| case.alignment[i] * k1 * regressor[i].abs() * sign(s[i]));
    let r = law.rate(&s, &ctx);
    let state_rate = adaptation.state_rate(&state, &s, &regressor);
    let gain_error = gain.add_scalar(-k1);
    let per_joint = s.component_mul(&(r + f_tilde));
    let v_dot_gain = adaptation.gain_lyapunov_rate(&gain_error, &state_rate);
    let v_dot = per_joint.sum() + v_dot_gain;
    let bound = -eta * s.lp_norm(1);
    let scale: f64 = (0..N)
        .map(|i| s[i].abs() * (r[i].abs() + f_tilde[i].abs()))
        .sum::<f64>()
        + v_dot_gain.abs();
    let tol = 1e-10 * scale;
    report.record(Property::AdaptiveLyapunovDecrease, bound + tol - v_dot);
    if v_dot <= bound + tol {
        return Ok(());
    }
    Err(Counterexample::new(
        Property::AdaptiveLyapunovDecrease,
        ("V̇", v_dot),
        Relation::AtMost,
        bound,
        "−η·‖s‖₁",
    )
    .with("s", s)
    .with("K̂", gain)
    .with("K1 (ideal)", k1)
    .with("F̃", f_tilde)
    .with("Y (regressor)", regressor)
    .with(
        "ζ̇ (adaptation state rate)",
        state_rate.values().collect::<std::vec::Vec<_>>(),
    )
    .with("sᵢ(rᵢ + F̃ᵢ)", per_joint)
    .with("V̇_K", v_dot_gain)
    .with("η", eta))
}

/// Checks Theorem 1's decrease V̇ ≤ −η‖s‖₁ (Eq. 25) for `law` with `adaptation` on
/// random cases of `config` (see [`check_adaptive_case`]).
///
/// ```
/// use slidemode::adaptation::{DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, DeadZoneGate, GainSharing};
/// use slidemode::laws::{ModifiedReachingLaw, ModifiedReachingLawParams, Switching};
/// use slidemode::verify::{AdaptiveCheckConfig, SlidingRegion, check_adaptive_lyapunov};
///
/// let law = ModifiedReachingLaw::new(ModifiedReachingLawParams {
///     delta0: 0.5, delta1: 0.001, theta: 0.1, epsilon: 1.0, p: 1.0, phi: 5.0, lambda: 1.6,
///     switching: Switching::Sign,
/// })?;
/// let sigma0 = 0.05;
/// let adaptation = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
///     xi: 2.5, sigma0, initial: 0.0, gate: DeadZoneGate::Magnitude, sharing: GainSharing::Shared,
/// })?;
/// // Where the proof holds (every joint outside the dead zone), V̇ ≤ −∂1‖s‖₁:
/// let config = AdaptiveCheckConfig {
///     cases: 32, eta: 0.001, sliding_region: SlidingRegion::OutsideBand(sigma0), ..Default::default()
/// };
/// check_adaptive_lyapunov::<_, _, 2>(&law, &adaptation, &config)?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn check_adaptive_lyapunov<L, A, const N: usize>(
    law: &L,
    adaptation: &A,
    config: &AdaptiveCheckConfig,
) -> Result<Report, VerifyError>
where
    L: ReachingLaw<f64, N, State = ()> + ?Sized,
    A: AdaptationGuarantee<f64, N> + ?Sized,
{
    config.validate()?;
    let strategy = adaptive_case::<N>(config);
    run_cases(config.cases, config.seed, &strategy, |case, report| {
        check_adaptive_case(law, adaptation, config.eta, case, report)
    })
}
