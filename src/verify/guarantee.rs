//! What a reaching law promises: its reaching speed, the band outside which it reaches,
//! its decrease rate and a finite-time bound, as data a checker can test.

use super::quadrature::integrate;
use crate::scalar::{Real, lit};

/// A reaching law's own stability claim for one joint's channel ṡᵢ = rᵢ(s; K) + F̃ᵢ with a
/// matched disturbance |F̃ᵢ| ≤ δ (the observer's error; Eq. 12).
///
/// The one required number is the law's **reaching speed** g(x; K): a lower bound, over
/// every s with |sᵢ| = x > 0 and every context (errors, state, other joints), of
/// −sgn(sᵢ)·rᵢ(s; K). Everything else follows (Utkin, Sliding Modes in Control and
/// Optimization (1992), §2: the reaching condition sᵢṡᵢ < 0):
///
/// - sᵢṡᵢ ≤ −(g(|sᵢ|) − δ)|sᵢ|, so with V = ½sᵢ², **V̇ ≤ −η(|sᵢ|)·|sᵢ|**, η = g − δ
///   ([`decrease_rate`](Self::decrease_rate));
/// - the **band** b(K, δ) = inf{b ≥ 0 : g(x) > δ for every x > b}: outside it the reaching
///   condition holds ([`band`](Self::band)); b = 0 means s = 0 itself is reached;
/// - d|s|/dt ≤ −(g(|s|) − δ) outside the band, so the **time** from |s0| to |s| ≤ ε
///   (ε > b) is at most ∫_ε^{|s0|} dx / (g(x) − δ)
///   ([`reaching_time_bound`](Self::reaching_time_bound)), the comparison lemma applied
///   to the scalar ODE (Khalil, Nonlinear Systems (2002), Lemma 3.4).
///
/// A law implements [`reaching_speed`](Self::reaching_speed) and
/// [`is_continuous`](Self::is_continuous); it overrides the provided methods where its
/// article gives a closed form (e.g. |s0|/(K − δ) for the constant-rate law).
///
/// The checkers ([`check_reaching_law`](super::check_reaching_law)) test every one of
/// these claims against the law's [`ReachingLaw::rate`](crate::laws::ReachingLaw::rate),
/// so a guarantee that promises more than the law delivers is rejected on the cases
/// that expose it.
pub trait ReachingGuarantee<T: Real> {
    /// g(x; K) for x = |sᵢ| > 0 and gain K: the speed towards the surface the law
    /// guarantees without disturbance.
    fn reaching_speed(&self, gain: T, x: T) -> T;

    /// `true` if r(s) is continuous at s = 0 too (tanh, saturation, a proportional law);
    /// `false` for sgn-type switching, which jumps there. Every law claims continuity
    /// away from s = 0.
    fn is_continuous(&self) -> bool;

    /// The band b(K, δ) outside which sᵢṡᵢ < 0 for every |F̃ᵢ| ≤ δ; `None` when g never
    /// exceeds δ (no reaching claim at this gain and disturbance).
    ///
    /// The provided method assumes g(·; K) nondecreasing (true of every law in this
    /// crate) and finds the crossing g(b) = δ by bisection; override it otherwise.
    fn band(&self, gain: T, disturbance_bound: T) -> Option<T> {
        monotone_band(|x| self.reaching_speed(gain, x), disturbance_bound)
    }

    /// η(x) = g(x; K) − δ: V = ½sᵢ² decreases at least as V̇ ≤ −η(|sᵢ|)·|sᵢ|.
    fn decrease_rate(&self, gain: T, disturbance_bound: T, x: T) -> T {
        self.reaching_speed(gain, x) - disturbance_bound
    }

    /// An upper bound on the time |s| takes from |s0| to ε, or `None` when ε does not
    /// exceed the band (no claim). 0 when |s0| ≤ ε.
    ///
    /// The provided method integrates ∫_ε^{|s0|} dx/(g(x) − δ) by adaptive quadrature
    /// (relative tolerance 1e-10, the estimated error added so the result stays an upper
    /// bound), on panels of geometrically growing width from ε so that features of the
    /// integrand near ε (or near 0) are resolved at every scale. With sgn and ε = 0 it is the
    /// time to reach s = 0 itself.
    fn reaching_time_bound(&self, gain: T, s0: T, disturbance_bound: T, epsilon: T) -> Option<T> {
        integrated_reaching_time(
            |x| self.reaching_speed(gain, x),
            s0,
            disturbance_bound,
            epsilon,
        )
    }
}

impl<T: Real, G: ReachingGuarantee<T> + ?Sized> ReachingGuarantee<T> for &G {
    fn reaching_speed(&self, gain: T, x: T) -> T {
        (**self).reaching_speed(gain, x)
    }
    fn is_continuous(&self) -> bool {
        (**self).is_continuous()
    }
    fn band(&self, gain: T, disturbance_bound: T) -> Option<T> {
        (**self).band(gain, disturbance_bound)
    }
    fn decrease_rate(&self, gain: T, disturbance_bound: T, x: T) -> T {
        (**self).decrease_rate(gain, disturbance_bound, x)
    }
    fn reaching_time_bound(&self, gain: T, s0: T, disturbance_bound: T, epsilon: T) -> Option<T> {
        (**self).reaching_time_bound(gain, s0, disturbance_bound, epsilon)
    }
}

/// inf{b ≥ 0 : g(x) > δ ∀ x > b} for a nondecreasing g on (0, ∞), by bracketing and
/// bisection; `None` when g(x) ≤ δ up to x = 2²⁰⁰.
pub fn monotone_band<T: Real>(g: impl Fn(T) -> T, delta: T) -> Option<T> {
    let two = lit::<T>(2.0);
    // The first of 1, 2, 4, …, 2²⁰⁰ where g exceeds δ.
    let top = (0..=200).map(|n| two.powi(n)).find(|&x| g(x) > delta)?;
    // Down from there by halving to the first x with g ≤ δ; if g > δ all the way down to
    // top·2⁻¹⁰⁴ (= top·ε² in f64), the band is 0.
    let Some(mut lo) = (1..=104)
        .map(|j| top * two.powi(-j))
        .find(|&x| !(g(x) > delta))
    else {
        return Some(T::zero());
    };
    let mut hi = lo * two;
    // Invariant: g(lo) ≤ δ < g(hi).
    for _ in 0..200 {
        let mid = (lo + hi) * lit(0.5);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid) > delta { hi = mid } else { lo = mid }
    }
    Some(hi)
}

/// Geometric panels of [`integrated_reaching_time`] (the first spans 2⁻⁶⁰ of the interval).
const PANELS: u32 = 60;

/// ∫_ε^{|s0|} dx/(g(x) − δ) plus its quadrature error estimate: the time bound of
/// [`ReachingGuarantee::reaching_time_bound`]. `None` when g(x) ≤ δ somewhere on
/// (ε, |s0|) (detected at the quadrature's nodes) or the integral is not finite.
pub fn integrated_reaching_time<T: Real>(
    g: impl Fn(T) -> T,
    s0: T,
    delta: T,
    epsilon: T,
) -> Option<T> {
    let s0 = s0.abs();
    if s0 <= epsilon {
        return Some(T::zero());
    }
    let feasible = core::cell::Cell::new(true);
    let integrand = |x: T| {
        let net = g(x) - delta;
        if net > T::zero() {
            T::one() / net
        } else {
            feasible.set(false);
            T::zero()
        }
    };
    // The integrand is largest at the left end (g nondecreasing), where its features can
    // be far narrower than the interval (a near-band 1/(x − b) peak, the x^θ of 1/N(x)
    // at 0): panels of geometrically growing width from the left end, [a, a + L/2⁶⁰],
    // [a + L/2⁶⁰, a + L/2⁵⁹], …, let the adaptive rule see every scale.
    let a = epsilon.max(T::zero());
    let length = s0 - a;
    let two = lit::<T>(2.0);
    let mut right = a + length * two.powi(-(PANELS as i32));
    let first = integrate(integrand, a, right, lit(1e-10));
    let (mut value, mut error) = (first.value, first.error);
    for k in (0..PANELS).rev() {
        let left = right;
        right = if k == 0 {
            s0
        } else {
            a + length * two.powi(-(k as i32))
        };
        let q = integrate(integrand, left, right, lit(1e-10));
        value += q.value;
        error += q.error;
    }
    let bound = value + error;
    (feasible.get() && bound.is_finite()).then_some(bound)
}

/// Lemma 1 (the paper's, after Bhat & Bernstein, SIAM J. Control Optim. 38(3), 2000):
/// if V̇ + μV^η ≤ 0 with μ > 0, η ∈ (0, 1), then V reaches 0 within
/// t_r ≤ V^{1−η}(t0) / (μ(1 − η)).
///
/// Returns `None` unless μ > 0, η ∈ (0, 1) and V(t0) ≥ 0.
pub fn lemma1_settling_time<T: Real>(v0: T, mu: T, eta: T) -> Option<T> {
    let one = T::one();
    if !(mu > T::zero() && eta > T::zero() && eta < one && v0 >= T::zero()) {
        return None;
    }
    Some(v0.powf(one - eta) / (mu * (one - eta)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

    #[test]
    fn the_band_of_a_monotone_speed_by_hand() {
        // g(x) = x crosses δ at δ, above and below 1 (the bracketing walks up or down; it
        // walks down to 1e-20 and below: only under hi·ε² is the band 0).
        // Powers of two (0.5, 2) are hit exactly by the bracket: the band is then the
        // next float above δ, where g first exceeds it.
        for delta in [3.0, 0.3, 1e-7, 1e-20, 0.5, 2.0] {
            let b = monotone_band(|x: f64| x, delta).unwrap();
            assert!(close(b, delta, 1e-15) && b > delta, "{delta}: {b}");
        }
        let b = monotone_band(|x: f64| x * x, 2.0).unwrap();
        assert!(close(b, 2.0_f64.sqrt(), 1e-15), "{b}");
        // Above δ everywhere (a constant rate, or δ = 0 for g = x): no band.
        assert_eq!(monotone_band(|_: f64| 1.0, 0.5), Some(0.0));
        assert_eq!(monotone_band(|x: f64| x, 0.0), Some(0.0));
        // The walk down stops at 2⁻¹⁰⁴ (from 1): a band of 1.5·2⁻¹⁰⁴ is still found, one
        // of 0.5·2⁻¹⁰⁴ is 0.
        let tiny = 2.0_f64.powi(-104);
        let b = monotone_band(|x: f64| x, 1.5 * tiny).unwrap();
        assert!(close(b, 1.5 * tiny, 1e-15), "{b}");
        assert_eq!(monotone_band(|x: f64| x, 0.5 * tiny), Some(0.0));
        // Never above δ: no claim. The search looks up to x = 2²⁰⁰.
        assert_eq!(monotone_band(|x: f64| x.min(5.0), 5.0), None);
        assert_eq!(monotone_band(|x: f64| x, 2.0_f64.powi(200)), None);
        // There the bracket [2¹⁹⁹, 2²⁰⁰] is wide in absolute terms: the band is still the
        // next float above δ, where g exceeds it.
        let b = monotone_band(|x: f64| x, 2.0_f64.powi(199)).unwrap();
        assert!(
            close(b, 2.0_f64.powi(199), 1e-15) && b > 2.0_f64.powi(199),
            "{b}"
        );
    }

    #[test]
    fn the_integrated_reaching_time_by_hand() {
        // Constant rate: (|s0| − ε)/(K − δ) = (3 − 1.5)/(2 − 0.5) = 1, from either side.
        for s0 in [3.0, -3.0] {
            let t = integrated_reaching_time(|_: f64| 2.0, s0, 0.5, 1.5).unwrap();
            assert!(t >= 1.0 && close(t, 1.0, 1e-9), "{t}");
        }
        // g = x, δ = 1: ∫₂⁴ dx/(x − 1) = ln 3.
        let t = integrated_reaching_time(|x: f64| x, 4.0, 1.0, 2.0).unwrap();
        let ln3 = 3.0_f64.ln();
        assert!(t >= ln3 && close(t, ln3, 1e-9), "{t}");
        // A negative ε counts from 0: g = 1 + x, ∫₀¹ dx/(1 + x) = ln 2.
        let t = integrated_reaching_time(|x: f64| 1.0 + x, 1.0, 0.0, -1.0).unwrap();
        let ln2 = 2.0_f64.ln();
        assert!(t >= ln2 && close(t, ln2, 1e-9), "{t}");
        // Already within ε; or g ≤ δ on (ε, |s0|) (here below x = 1): no claim.
        assert_eq!(
            integrated_reaching_time(|_: f64| 2.0, 1.0, 0.5, 1.5),
            Some(0.0)
        );
        assert_eq!(
            integrated_reaching_time(|_: f64| 2.0, 1.5, 0.5, 1.5),
            Some(0.0)
        );
        assert_eq!(integrated_reaching_time(|x: f64| x, 4.0, 1.0, 0.5), None);
        assert_eq!(integrated_reaching_time(|_: f64| 0.5, 4.0, 0.5, 1.0), None);
    }

    #[test]
    fn lemma1_settling_time_by_hand() {
        // V0^{1−η}/(μ(1 − η)) = 4^{1/2}/(2·1/2) = 2; 8^{2/3}/(3·2/3) = 2.
        assert_eq!(lemma1_settling_time(4.0, 2.0, 0.5), Some(2.0));
        let t = lemma1_settling_time(8.0, 3.0, 1.0 / 3.0).unwrap();
        assert!(close(t, 2.0, 1e-14), "{t}");
        assert_eq!(lemma1_settling_time(0.0, 2.0, 0.5), Some(0.0));
        for (v0, mu, eta) in [
            (-1.0, 2.0, 0.5),
            (4.0, 0.0, 0.5),
            (4.0, 2.0, 0.0),
            (4.0, 2.0, 1.0),
        ] {
            assert_eq!(lemma1_settling_time(v0, mu, eta), None, "{v0} {mu} {eta}");
        }
    }

    /// g(x; K) = K·x and nothing else: the provided methods derive the rest.
    struct Proportional;
    impl ReachingGuarantee<f64> for Proportional {
        fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
            gain * x
        }
        fn is_continuous(&self) -> bool {
            true
        }
    }

    /// Every method overridden with a number of its own.
    struct Overridden;
    impl ReachingGuarantee<f64> for Overridden {
        fn reaching_speed(&self, _: f64, _: f64) -> f64 {
            1.0
        }
        fn is_continuous(&self) -> bool {
            false
        }
        fn band(&self, _: f64, _: f64) -> Option<f64> {
            Some(42.0)
        }
        fn decrease_rate(&self, _: f64, _: f64, _: f64) -> f64 {
            7.0
        }
        fn reaching_time_bound(&self, _: f64, _: f64, _: f64, _: f64) -> Option<f64> {
            Some(9.0)
        }
    }

    #[test]
    fn the_provided_claims_by_hand_and_through_a_reference() {
        // g = 2x, δ = 1: b = 1/2, η(3) = 6 − 1, T(4 → 1) = ∫₁⁴ dx/(2x − 1) = ln(7)/2.
        let by_ref = &Proportional;
        for g in [&Proportional as &dyn ReachingGuarantee<f64>, &by_ref] {
            assert!(close(g.band(2.0, 1.0).unwrap(), 0.5, 1e-15));
            assert_eq!(g.decrease_rate(2.0, 1.0, 3.0), 5.0);
            let t = g.reaching_time_bound(2.0, 4.0, 1.0, 1.0).unwrap();
            assert!(close(t, 0.5 * 7.0_f64.ln(), 1e-9), "{t}");
            assert_eq!(g.reaching_speed(2.0, 3.0), 6.0);
            assert!(g.is_continuous());
        }
        // A reference forwards the overrides, not the provided derivations.
        let g = &Overridden;
        assert_eq!(ReachingGuarantee::band(&g, 1.0, 1.0), Some(42.0));
        assert_eq!(ReachingGuarantee::decrease_rate(&g, 1.0, 1.0, 1.0), 7.0);
        assert_eq!(
            ReachingGuarantee::reaching_time_bound(&g, 1.0, 1.0, 1.0, 1.0),
            Some(9.0)
        );
        assert_eq!(ReachingGuarantee::reaching_speed(&g, 1.0, 1.0), 1.0);
        assert!(!ReachingGuarantee::is_continuous(&g));
    }
}
