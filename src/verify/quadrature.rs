//! Adaptive Gauss–Legendre quadrature, allocation-free, for the reaching-time integrals.

use crate::scalar::{Real, lit};

/// An integral's value and an estimate of its absolute error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature<T> {
    /// The estimate of ∫ f.
    pub value: T,
    /// The summed |whole − (left + right)| of the accepted panels: an error estimate.
    pub error: T,
}

/// Nodes and weights of the 5-point Gauss–Legendre rule on [−1, 1]
/// (Abramowitz & Stegun, Handbook of Mathematical Functions (1964), Table 25.4).
const NODES: [f64; 5] = [
    0.0,
    -0.538_469_310_105_683_1,
    0.538_469_310_105_683_1,
    -0.906_179_845_938_664,
    0.906_179_845_938_664,
];
const WEIGHTS: [f64; 5] = [
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
    0.236_926_885_056_189_1,
];

/// The deepest bisection (a panel of width (b − a)/2⁶⁰ is below f64 resolution).
const MAX_DEPTH: u32 = 60;

/// Panels one call may evaluate (5 points each). An integrand whose rounding noise
/// exceeds the tolerance (e.g. 1/(g(x) − δ) with g ≈ δ: cancellation) would otherwise be
/// bisected to the maximum depth everywhere; past the budget, panels are accepted as they
/// are, their disagreement counted in the error estimate.
const MAX_PANELS: u32 = 4000;

fn panel<T: Real>(f: &impl Fn(T) -> T, a: T, b: T) -> T {
    let half = (b - a) * lit(0.5);
    let mid = (a + b) * lit(0.5);
    let mut sum = T::zero();
    for (x, w) in NODES.iter().zip(WEIGHTS.iter()) {
        sum += lit::<T>(*w) * f(mid + half * lit(*x));
    }
    sum * half
}

struct Panel<T> {
    a: T,
    b: T,
    whole: T,
    tol: T,
    depth: u32,
}

fn adapt<T: Real>(f: &impl Fn(T) -> T, p: Panel<T>, budget: &mut u32) -> Quadrature<T> {
    let mid = (p.a + p.b) * lit(0.5);
    let left = panel(f, p.a, mid);
    let right = panel(f, mid, p.b);
    *budget = budget.saturating_sub(2);
    let diff = (left + right - p.whole).abs();
    // Accept when the halves agree with the whole, or when the panel cannot shrink.
    if diff <= p.tol || p.depth >= MAX_DEPTH || *budget == 0 || !(diff.is_finite()) {
        return Quadrature {
            value: left + right,
            error: diff,
        };
    }
    let (tol, depth) = (p.tol * lit(0.5), p.depth + 1);
    let l = adapt(
        f,
        Panel {
            a: p.a,
            b: mid,
            whole: left,
            tol,
            depth,
        },
        budget,
    );
    let r = adapt(
        f,
        Panel {
            a: mid,
            b: p.b,
            whole: right,
            tol,
            depth,
        },
        budget,
    );
    Quadrature {
        value: l.value + r.value,
        error: l.error + r.error,
    }
}

/// ∫_a^b f(x) dx by adaptive 5-point Gauss–Legendre: a panel is halved until its two
/// halves agree with it to the panel's share of `rel_tol · |∫|` (depth ≤ 60; a budget of
/// 4000 panels per call, after which each pending half is evaluated once and accepted).
///
/// The rule never evaluates f at a or b, so an integrand with an integrable endpoint
/// singularity, or one only defined on the open interval (e.g. 1/(g(x) − δ) with a
/// switching function sgn(x) that vanishes at x = 0), is fine.
///
/// Assumes a ≤ b and f finite on (a, b). Uses the call stack only (no allocation).
pub fn integrate<T: Real, F: Fn(T) -> T>(f: F, a: T, b: T, rel_tol: T) -> Quadrature<T> {
    if b <= a {
        return Quadrature {
            value: T::zero(),
            error: T::zero(),
        };
    }
    let whole = panel(&f, a, b);
    // A floor on the tolerance keeps a zero integral from demanding infinite depth.
    let tol = rel_tol * whole.abs() + T::default_epsilon() * (b - a);
    let mut budget = MAX_PANELS;
    adapt(
        &f,
        Panel {
            a,
            b,
            whole,
            tol,
            depth: 0,
        },
        &mut budget,
    )
}

#[cfg(test)]
mod tests {
    use super::integrate;

    /// Five Gauss–Legendre points integrate a polynomial of degree ≤ 9 exactly: one panel
    /// suffices, off the origin and with a < 0.
    #[test]
    fn polynomials_up_to_degree_nine_are_exact() {
        // ∫₁³ x⁴ dx = (3⁵ − 1)/5; ∫₋₁² x⁹ dx = (2¹⁰ − 1)/10.
        for (power, a, b, want) in [(4, 1.0, 3.0, 48.4), (9, -1.0, 2.0, 102.3)] {
            let q = integrate(|x: f64| x.powi(power), a, b, 1e-12);
            assert!(
                (q.value - want).abs() < 1e-12 * want,
                "{} vs {want}",
                q.value
            );
            assert!(q.error.abs() < 1e-11 * want, "error estimate {}", q.error);
        }
    }

    /// Smooth and endpoint-singular integrands to their tolerance: ∫_{1/2}^2 dx/x = ln 4,
    /// ∫₋₁² eˣ dx = e² − e⁻¹, ∫₀¹ dx/√x = 2 (never evaluated at 0).
    #[test]
    fn integrals_with_known_values_meet_their_tolerance() {
        let q = integrate(|x: f64| 1.0 / x, 0.5, 2.0, 1e-12);
        assert!((q.value - 4f64.ln()).abs() < 1e-11, "{}", q.value);
        let q = integrate(f64::exp, -1.0, 2.0, 1e-12);
        let want = 2f64.exp() - (-1f64).exp();
        assert!((q.value - want).abs() < 1e-11 * want, "{}", q.value);
        let q = integrate(|x: f64| 1.0 / x.sqrt(), 0.0, 1.0, 1e-10);
        assert!((q.value - 2.0).abs() < 1e-6, "{} ± {}", q.value, q.error);
        // The error estimate (the panels' summed disagreement) is the size of the error
        // made: measured 7.0e-11 for an error of 1.04e-10.
        let made = (q.value - 2.0).abs();
        assert!(
            q.error > 0.1 * made && q.error < 10.0 * made,
            "{} for {made}",
            q.error
        );
    }

    /// A zero integral stops at the tolerance's floor ε·(b − a): ∫₋₂² sin x dx = 0 in one
    /// bisection (15 evaluations), not after the whole panel budget.
    #[test]
    fn a_zero_integral_stops_at_the_floor() {
        let calls = core::cell::Cell::new(0);
        let q = integrate(
            |x: f64| {
                calls.set(calls.get() + 1);
                x.sin()
            },
            -2.0,
            2.0,
            1e-10,
        );
        assert!(q.value.abs() < 1e-15, "{}", q.value);
        assert_eq!(calls.get(), 15);
    }

    /// An integrand that 4000 panels cannot resolve (sin 10⁵x on [0, 1], 16 000 periods):
    /// the panel budget stops the bisection after 4000 panels (5 evaluations each, and the
    /// first whole panel's), the unresolved disagreement in the error estimate. The
    /// integrand counts its calls and panics past the budget, so a broken stop rule fails
    /// here instead of hanging.
    #[test]
    fn the_panel_budget_stops_an_unresolvable_integrand() {
        // The budget's 4000 panels, the first whole panel, and one pair of halves for each
        // pending level (≤ 60) once it is spent.
        let (budget, limit) = (
            5 * (super::MAX_PANELS + 1),
            5 * (super::MAX_PANELS + 1 + 2 * 60),
        );
        let calls = core::cell::Cell::new(0);
        let q = integrate(
            |x: f64| {
                calls.set(calls.get() + 1);
                assert!(calls.get() <= limit, "more than {limit} evaluations");
                (1e5 * x).sin()
            },
            0.0,
            1.0,
            1e-9,
        );
        assert!(
            (budget..=limit).contains(&calls.get()),
            "{} evaluations",
            calls.get()
        );
        assert!(
            q.value.abs() <= 1.0 && q.error > 1e-9,
            "{} ± {}",
            q.value,
            q.error
        );
    }

    /// A jump at x = 1/3 never satisfies the halving tolerance in the panel that holds
    /// it (the disagreement halves as the tolerance does), so that panel is bisected to
    /// the depth limit of 60 while every other panel converges: two halves a level, far
    /// fewer evaluations than the 4000-panel budget, and the value still ≈ 2/3.
    #[test]
    fn the_depth_limit_stops_a_jump_before_the_budget() {
        let calls = core::cell::Cell::new(0);
        let q = integrate(
            |x: f64| {
                calls.set(calls.get() + 1);
                if x < 1.0 / 3.0 { 0.0 } else { 1.0 }
            },
            0.0,
            1.0,
            1e-12,
        );
        assert!((q.value - 2.0 / 3.0).abs() < 1e-12, "{}", q.value);
        // The first panel, then per level the pair of halves and their converged siblings.
        assert!(
            calls.get() <= 5 * (1 + 4 * 61),
            "{} evaluations: the depth limit did not stop the bisection",
            calls.get()
        );
    }

    /// An empty or reversed interval integrates to 0.
    #[test]
    fn an_empty_interval_is_zero() {
        for (a, b) in [(1.0, 1.0), (2.0, 1.0)] {
            let q = integrate(|x: f64| x, a, b, 1e-9);
            assert_eq!((q.value, q.error), (0.0, 0.0));
        }
    }
}
