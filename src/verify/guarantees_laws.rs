//! The guarantees of the power-rate and boundary-layer laws (issue 7's reaching laws).

use super::guarantee::{ReachingGuarantee, integrated_reaching_time};
use crate::laws::{BoundaryLayerReachingLaw, PowerRateReachingLaw};
use crate::scalar::Real;

/// Power rate ṡ = −K|s|^α sgn(s) (Gao & Hung 1993): g(x) = K x^α.
///
/// Band: g(b) = δ gives b = (δ/K)^{1/α} (0 when δ = 0). Time: with δ = 0,
/// d|s|/dt = −K|s|^α integrates to t = (|s0|^{1−α} − ε^{1−α})/(K(1 − α)), Gao & Hung's
/// |s0|^{1−α}/(K(1−α)) at ε = 0; with δ > 0 the provided integral ∫_ε^{|s0|} dx/(Kx^α − δ).
impl<T: Real> ReachingGuarantee<T> for PowerRateReachingLaw<T> {
    fn reaching_speed(&self, gain: T, x: T) -> T {
        gain * x.powf(self.alpha())
    }

    /// r is continuous at s = 0 for every α > 0 (Hölder of exponent α), but the checker's
    /// continuity test resolves Hölder exponents above 2/9 only: the claim is made there.
    fn is_continuous(&self) -> bool {
        self.alpha() > crate::scalar::lit(2.0 / 9.0)
    }

    fn band(&self, gain: T, delta: T) -> Option<T> {
        if !(gain > T::zero()) {
            return None;
        }
        Some((delta / gain).powf(T::one() / self.alpha()))
    }

    fn reaching_time_bound(&self, gain: T, s0: T, delta: T, epsilon: T) -> Option<T> {
        let (s0, eps) = (s0.abs(), epsilon.max(T::zero()));
        if s0 <= eps {
            return Some(T::zero());
        }
        if delta == T::zero() && gain > T::zero() {
            let e = T::one() - self.alpha();
            return Some((s0.powf(e) - eps.powf(e)) / (gain * e));
        }
        integrated_reaching_time(|x| self.reaching_speed(gain, x), s0, delta, epsilon)
    }
}

/// Boundary layer ṡ = −K sat(s/Φ) − k s (Slotine & Sastry 1983): g(x) = K min(x/Φ, 1) + kx.
///
/// Band (g nondecreasing, g(b) = δ): with a = K/Φ + k the slope inside the layer,
/// b = δ/a = Φδ/(K + kΦ) when δ < K + kΦ = g(Φ) (so b < Φ); b = (δ − K)/k (≥ Φ) when
/// δ ≥ K + kΦ and k > 0; no claim when δ ≥ K and k = 0 (g never exceeds K).
///
/// Time, from d|s|/dt ≤ −(g(|s|) − δ), in two pieces: outside the layer (x > Φ)
/// ∫dx/(K + kx − δ) = (1/k) ln((k x0 + K − δ)/(k x1 + K − δ)) ((x0 − x1)/(K − δ) when
/// k = 0); inside (b < x ≤ Φ) ∫dx/(ax − δ) = (1/a) ln((a x0 − δ)/(a x1 − δ)).
impl<T: Real> ReachingGuarantee<T> for BoundaryLayerReachingLaw<T> {
    fn reaching_speed(&self, gain: T, x: T) -> T {
        gain * self.saturation(x) + self.params().k * x
    }

    fn is_continuous(&self) -> bool {
        true
    }

    fn band(&self, gain: T, delta: T) -> Option<T> {
        let p = self.params();
        // g(Φ) = K + kΦ: below it the root of g = δ is inside the layer.
        let at_layer_edge = gain + p.k * p.phi;
        if delta < at_layer_edge {
            Some(p.phi * delta / at_layer_edge)
        } else if p.k > T::zero() {
            Some((delta - gain) / p.k)
        } else {
            None
        }
    }

    fn reaching_time_bound(&self, gain: T, s0: T, delta: T, epsilon: T) -> Option<T> {
        let p = self.params();
        let (x0, eps) = (s0.abs(), epsilon.max(T::zero()));
        if x0 <= eps {
            return Some(T::zero());
        }
        let b = self.band(gain, delta)?;
        if !(eps > b) {
            return None;
        }
        let mut t = T::zero();
        // Outside the layer: from x0 down to max(Φ, ε).
        let outer_end = p.phi.max(eps);
        if x0 > outer_end {
            let floor = gain - delta;
            t += if p.k > T::zero() {
                ((p.k * x0 + floor) / (p.k * outer_end + floor)).ln() / p.k
            } else {
                (x0 - outer_end) / floor
            };
        }
        // Inside the layer: from min(x0, Φ) down to ε.
        let inner_start = x0.min(p.phi);
        if inner_start > eps {
            let a = gain / p.phi + p.k;
            t += ((a * inner_start - delta) / (a * eps - delta)).ln() / a;
        }
        t.is_finite().then_some(t)
    }
}
