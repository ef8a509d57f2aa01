use super::{ReachingContext, ReachingLaw, Switching, sign};
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// Parameters of the modified reaching law, Eq. (14).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct ModifiedReachingLawParams<T> {
    /// ∂0 ∈ (0, 1) (§5: 0.5): N(s) → ∂0 as |s| → ∞.
    pub delta0: T,
    /// ∂1 > 0 (§5: 0.001): the small constant rate that makes reaching finite-time (Eq. 27).
    pub delta1: T,
    /// θ ∈ (0, 1) (§5: 0.1): the power of 1/|s| in N(s).
    pub theta: T,
    /// ε > 0 (§5: 1).
    pub epsilon: T,
    /// p > 0 (§5: 1) (the article says a positive integer; any p > 0 keeps N(s) well defined).
    pub p: T,
    /// φ > 0 (§5: 5): the gain of the proportional term φ(1 − e^{−λ|s|}) s.
    pub phi: T,
    /// λ > 0 (§5: 1.6).
    pub lambda: T,
    /// sgn as in Eq. (14), or tanh(Λs) with Λ = 70 (Remark 4, paper-notes #10).
    pub switching: Switching<T>,
}

impl<T: Real> ModifiedReachingLawParams<T> {
    /// The article's §5 values — ∂0 = 0.5, ∂1 = 0.001, θ = 0.1, ε = 1, p = 1, φ = 5,
    /// λ = 1.6 — with the given switching function (tanh(70 s) in §5, Remark 4).
    pub fn paper(switching: Switching<T>) -> Self {
        let l = crate::scalar::lit::<T>;
        Self {
            delta0: l(0.5),
            delta1: l(0.001),
            theta: l(0.1),
            epsilon: l(1.0),
            p: l(1.0),
            phi: l(5.0),
            lambda: l(1.6),
            switching,
        }
    }
}

/// The paper's modified reaching law, Eq. (14):
///
/// ṡ = −(K1/N(s) + ∂1) sgn(s) − φ(1 − e^{−λ|s|}) s,
/// N(s) = ∂0 + (1 + 1/|s|^θ − ∂0) e^{−ε|s|^p}.
///
/// K1 is the switching gain (K̂1 of Eq. 21 under adaptation). The upper bound of the
/// switching gain is K1/∂0 + ∂1 (Remark 2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "ModifiedReachingLawParams<T>",
        into = "ModifiedReachingLawParams<T>"
    )
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct ModifiedReachingLaw<T> {
    p: ModifiedReachingLawParams<T>,
}

impl<T: Real> ModifiedReachingLaw<T> {
    /// Validates ∂0, θ ∈ (0, 1); ∂1, ε, p, φ, λ > 0; the switching function.
    pub fn new(p: ModifiedReachingLawParams<T>) -> Result<Self, ParamError> {
        check::unit_open("∂0", p.delta0)?;
        check::positive("∂1", p.delta1)?;
        check::unit_open("θ", p.theta)?;
        check::positive("ε", p.epsilon)?;
        check::positive("p", p.p)?;
        check::positive("φ", p.phi)?;
        check::positive("λ", p.lambda)?;
        p.switching.validate()?;
        Ok(Self { p })
    }

    /// The parameters.
    pub fn params(&self) -> &ModifiedReachingLawParams<T> {
        &self.p
    }

    /// 1/N(s) of Eq. (14), evaluated in a form that stays finite at s = 0:
    /// with E = e^{−ε|s|^p} and a = |s|^θ, 1/N = a / (∂0 a + (1 − ∂0) E a + E),
    /// so 1/N(0) = 0 while N(s) itself is unbounded there.
    pub fn inverse_n(&self, s: T) -> T {
        let p = &self.p;
        let abs = s.abs();
        // Powers as e^{x ln|s|} sharing one ln|s|: cheaper than two pow calls (callgrind),
        // equal to round-off, and |s| = 0 still gives e^{−∞} = 0. (With `powf` here,
        // LLVM folds the p = 1 shortcut into an unconditional pow call.)
        let ln_abs = abs.ln();
        // p = 1 in the article: |s|^p is |s| exactly.
        let abs_p = if p.p == T::one() {
            abs
        } else {
            (p.p * ln_abs).exp()
        };
        let e = (-p.epsilon * abs_p).exp();
        let a = (p.theta * ln_abs).exp();
        a / (p.delta0 * a + (T::one() - p.delta0) * e * a + e)
    }

    /// N(s) of Eq. (14) (+∞ at s = 0).
    pub fn n(&self, s: T) -> T {
        T::one() / self.inverse_n(s)
    }

    /// The proportional coefficient φ(1 − e^{−λ|s|}) of Eq. (14).
    pub fn proportional_gain(&self, s: T) -> T {
        self.p.phi * (T::one() - (-self.p.lambda * s.abs()).exp())
    }

    /// The switching gain K1/N(s) + ∂1 of Eq. (14) at s.
    pub fn switching_gain(&self, k1: T, s: T) -> T {
        k1 * self.inverse_n(s) + self.p.delta1
    }

    /// Eq. (14) for one joint, given 1/N(s).
    fn joint_rate(&self, k1: T, s: T, inv_n: T) -> T {
        -(k1 * inv_n + self.p.delta1) * self.p.switching.apply(s) - self.proportional_gain(s) * s
    }

    /// Remark 2's upper bound of the switching gain, K1/∂0 + ∂1.
    pub fn switching_gain_bound(&self, k1: T) -> T {
        k1 / self.p.delta0 + self.p.delta1
    }
}

validated_params!(impl[T: Real] ModifiedReachingLaw<T> => ModifiedReachingLawParams<T>, p);

impl<T: Real, const N: usize> ReachingLaw<T, N> for ModifiedReachingLaw<T> {
    type State = ();

    /// Eq. (14) per joint: ṡᵢ = −(Kᵢ/N(sᵢ) + ∂1) sw(sᵢ) − φ(1 − e^{−λ|sᵢ|}) sᵢ.
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| self.joint_rate(ctx.gain[i], s[i], self.inverse_n(s[i])))
    }

    /// Eq. (17)'s regressor sgn(sᵢ)/N(sᵢ), so that sᵢ Yᵢ = |sᵢ|/N(sᵢ) whatever the
    /// switching function (with sgn it equals −∂ṡᵢ/∂Kᵢ).
    fn gain_regressor(&self, s: &SVector<T, N>, _ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        s.map(|si| sign(si) * self.inverse_n(si))
    }

    /// Rate and regressor sharing 1/N(sᵢ).
    fn rate_and_regressor(
        &self,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N>,
    ) -> (SVector<T, N>, SVector<T, N>) {
        let mut rate = SVector::zeros();
        let mut regressor = SVector::zeros();
        for i in 0..N {
            let inv_n = self.inverse_n(s[i]);
            rate[i] = self.joint_rate(ctx.gain[i], s[i], inv_n);
            regressor[i] = sign(s[i]) * inv_n;
        }
        (rate, regressor)
    }
}
