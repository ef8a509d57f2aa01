//! The sliding surfaces' claims as executable properties: the sliding dynamics on s = 0
//! and the time e1 takes to reach 0 there (the surfaces' "reaching-to-origin" time), and
//! the rate terms (Γ, ψ, Γ⁻¹ψ) the composed controller's equivalent control relies on.

use super::counterexample::{Counterexample, Property, Relation, Report};
use super::guarantee::integrated_reaching_time;
use super::harness::rk4;
use super::runner::{VerifyError, cases, run_cases};
use super::strategies::sliding_value;
use crate::context::Context;
use crate::error::{ParamError, check};
use crate::state::{OdeState, TrackingError};
use crate::surfaces::{
    FastTerminalSurface, IntegralSurface, LinearSurface, NonsingularFastTerminalSurface,
    NonsingularTerminalSurface, SlidingSurface, TerminalSurface,
};
use nalgebra::{SVector, Vector2};
use proptest::prelude::*;

/// What a sliding surface promises once the motion is on s = 0, per joint, in the
/// reduced coordinates (e1ᵢ, ζᵢ) (ζ the surface's own state, 0 for a stateless surface):
///
/// - the **sliding velocity** e2ᵢ = v(e1ᵢ, ζᵢ) that solves sᵢ = 0
///   ([`sliding_velocity`](Self::sliding_velocity)), and ζ̇ᵢ on the surface
///   ([`sliding_state_rate`](Self::sliding_state_rate));
/// - the **origin time**: starting on the surface at e1ᵢ(0) with ζᵢ(0) = 0, e1ᵢ reaches
///   |e1ᵢ| ≤ b ([`arrival_band`](Self::arrival_band), 0 for a true terminal surface) no
///   later than [`origin_time`](Self::origin_time) (`None`: no finite-time claim);
/// - optionally an **envelope** |e1ᵢ(t)| ≤ E(e1ᵢ(0), t) ([`decay_envelope`](Self::decay_envelope)),
///   e.g. |e1(0)|e^{−ct} for the linear surface.
///
/// [`check_surface`] integrates ė1 = v(e1, ζ), ζ̇ = w(e1, ζ) with RK4 and tests the
/// claims, and tests v against the surface's own `evaluate` (sᵢ(e1, v(e1, ζ), ζ) = 0), so
/// a guarantee that does not describe its surface, or promises an earlier arrival than the
/// sliding dynamics deliver, is rejected with a counterexample.
pub trait SurfaceGuarantee<const N: usize>: SlidingSurface<f64, N> {
    /// e2ᵢ on sᵢ = 0 at e1ᵢ = `e1` and surface state ζᵢ = `zeta`.
    fn sliding_velocity(&self, joint: usize, e1: f64, zeta: f64) -> f64;

    /// ζ̇ᵢ on the surface (0 for a stateless surface).
    fn sliding_state_rate(&self, joint: usize, e1: f64, zeta: f64) -> f64 {
        let _ = (joint, e1, zeta);
        0.0
    }

    /// The band |e1ᵢ| ≤ b that [`origin_time`](Self::origin_time) promises to reach (0: the
    /// origin itself).
    fn arrival_band(&self, joint: usize) -> f64 {
        let _ = joint;
        0.0
    }

    /// The time e1ᵢ takes on s = 0 from `e1_0` (ζᵢ(0) = 0) to |e1ᵢ| ≤ the band, or
    /// `None` when the surface claims no finite time.
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64>;

    /// A bound on |e1ᵢ(t)| on s = 0 from `e1_0` (ζᵢ(0) = 0), if the surface claims one.
    fn decay_envelope(&self, joint: usize, e1_0: f64, t: f64) -> Option<f64> {
        let _ = (joint, e1_0, t);
        None
    }
}

/// Eq. (15): on s = 0, ė1 = −c e1, so |e1(t)| = |e1(0)| e^{−ct}: exponential, no finite
/// time (Utkin 1992, §2).
impl<const N: usize> SurfaceGuarantee<N> for LinearSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, _: f64) -> f64 {
        -self.slopes()[joint] * e1
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        None
    }
    fn decay_envelope(&self, joint: usize, e1_0: f64, t: f64) -> Option<f64> {
        Some(e1_0.abs() * (-self.slopes()[joint] * t).exp())
    }
}

/// On s = 0, e2 = −c e1 − k_i ζ with ζ̇ = e1 (conditionally integrated): ë1 + cė1 + k_i e1 = 0
/// while the integrator runs, Hurwitz for c, k_i > 0; exponential, no finite time.
impl<const N: usize> SurfaceGuarantee<N> for IntegralSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, zeta: f64) -> f64 {
        let p = self.params();
        -p.c[joint] * e1 - p.ki[joint] * zeta
    }
    fn sliding_state_rate(&self, joint: usize, e1: f64, zeta: f64) -> f64 {
        let m = self.params().zeta_max[joint];
        if (zeta >= m && e1 > 0.0) || (zeta <= -m && e1 < 0.0) {
            0.0
        } else {
            e1
        }
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        None
    }
}

/// Man, Paplinski & Wu (1994): on s = 0, ė1 = −β sig(e1)^{q/p}, so e1 reaches 0 in
/// p/(β(p − q))|e1(0)|^{(p−q)/p}; with the C¹ continuation below ε (see
/// [`TerminalSurface`]) the claim is the time to |e1| = ε,
/// p/(β(p − q))(|e1(0)|^{(p−q)/p} − ε^{(p−q)/p}).
impl<const N: usize> SurfaceGuarantee<N> for TerminalSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, _: f64) -> f64 {
        -self.position_term(joint, e1)
    }
    fn arrival_band(&self, _: usize) -> f64 {
        self.params().epsilon
    }
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
        let p = self.params();
        let a = 1.0 - self.exponent(); // (p − q)/p
        let x = e1_0.abs();
        if x <= p.epsilon {
            return Some(0.0);
        }
        Some((x.powf(a) - p.epsilon.powf(a)) / (p.beta[joint] * a))
    }
}

/// Feng, Yu & Man (2002): on s = 0, e2 = −(β|e1|)^{q/p} sgn(e1), so e1 reaches 0 in
/// p/((p − q)β^{q/p})|e1(0)|^{(p−q)/p}.
impl<const N: usize> SurfaceGuarantee<N> for NonsingularTerminalSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, _: f64) -> f64 {
        let g = 1.0 / self.ratio(); // q/p
        -(self.params().beta[joint] * e1.abs()).powf(g) * e1.signum()
    }
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
        let g = 1.0 / self.ratio();
        let a = 1.0 - g;
        Some(e1_0.abs().powf(a) / (a * self.params().beta[joint].powf(g)))
    }
}

/// Yu & Man (2002): on s = 0, ė1 = −αe1 − β sig(e1)^{q/p}, so e1 reaches 0 in
/// p/(α(p − q)) ln((α|e1(0)|^{(p−q)/p} + β)/β); with the C¹ continuation below ε the
/// claim is the time to |e1| = ε, p/(α(p − q)) ln((α|e1(0)|^{(p−q)/p} + β)/(αε^{(p−q)/p} + β)).
impl<const N: usize> SurfaceGuarantee<N> for FastTerminalSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, _: f64) -> f64 {
        -self.position_term(joint, e1)
    }
    fn arrival_band(&self, _: usize) -> f64 {
        self.params().epsilon
    }
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
        let p = self.params();
        let a = 1.0 - self.exponent();
        let x = e1_0.abs();
        if x <= p.epsilon {
            return Some(0.0);
        }
        let (al, be) = (p.alpha[joint], p.beta[joint]);
        Some(((al * x.powf(a) + be) / (al * p.epsilon.powf(a) + be)).ln() / (al * a))
    }
}

/// Yang & Yang (2011): on s = 0, e2 = −((|e1| + k1|e1|^{λ1})/k2)^{1/λ2} sgn(e1); the time
/// to 0 is ∫₀^{|e1(0)|} dx/((x + k1x^{λ1})/k2)^{1/λ2}, evaluated by adaptive quadrature
/// with its error estimate added (an upper bound; `verify::quadrature`).
impl<const N: usize> SurfaceGuarantee<N> for NonsingularFastTerminalSurface<f64, N> {
    fn sliding_velocity(&self, joint: usize, e1: f64, _: f64) -> f64 {
        -nftsm_speed(self, joint, e1.abs()) * e1.signum()
    }
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
        integrated_reaching_time(|x| nftsm_speed(self, joint, x), e1_0, 0.0, 0.0)
    }
}

fn nftsm_speed<const N: usize>(
    s: &NonsingularFastTerminalSurface<f64, N>,
    i: usize,
    x: f64,
) -> f64 {
    let p = s.params();
    ((x + p.k1[i] * x.powf(p.lambda1)) / p.k2[i]).powf(1.0 / p.lambda2)
}

/// What [`check_surface`] samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceCheckConfig {
    /// Random cases (default: `PROPTEST_CASES` or 64).
    pub cases: u32,
    /// RNG seed.
    pub seed: u64,
    /// |e1ᵢ| log-uniform in [min, max] (default [1e-3, 2]).
    pub e1: (f64, f64),
    /// |e2ᵢ| log-uniform in [min, max] off the surface, 0 one time in four (default
    /// [1e-3, 5]).
    pub e2: (f64, f64),
    /// |ζᵢ| ≤ this for the rate checks (default 1).
    pub zeta: f64,
    /// |ë1ᵢ| ≤ this for the rate check (default 50).
    pub acceleration: f64,
    /// RK4 steps over the claimed origin time (default 20 000).
    pub steps: u32,
    /// Horizon (s) of the envelope check when no finite time is claimed (default 5).
    pub horizon: f64,
}

impl Default for SurfaceCheckConfig {
    fn default() -> Self {
        Self {
            cases: cases(64),
            seed: 0x5u64 << 56 | 0x00f_ace5,
            e1: (1e-3, 2.0),
            e2: (1e-3, 5.0),
            zeta: 1.0,
            acceleration: 50.0,
            steps: 20_000,
            horizon: 5.0,
        }
    }
}

impl SurfaceCheckConfig {
    /// Positive ranges (min ≤ max), non-negative ζ and ë1 bounds, a positive horizon,
    /// cases and steps ≥ 1.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive_range("e1", self.e1)?;
        check::positive_range("e2", self.e2)?;
        check::non_negative("zeta", self.zeta)?;
        check::non_negative("acceleration", self.acceleration)?;
        check::positive("horizon", self.horizon)?;
        check::at_least_one("cases", self.cases)?;
        check::at_least_one("steps", self.steps)?;
        Ok(())
    }
}

/// One random case: the joint whose sliding motion is simulated, the errors and surface
/// state of the rate checks, and ë1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceCase<const N: usize> {
    /// The joint of the origin-time check; its e1 is the start e1ᵢ(0).
    pub joint: usize,
    /// e1.
    pub e1: SVector<f64, N>,
    /// e2 (off the surface; entries 0 one time in four: Γ = 0 for a nonsingular surface).
    pub e2: SVector<f64, N>,
    /// ζ (used by surfaces with a state of one value per joint).
    pub zeta: SVector<f64, N>,
    /// ë1.
    pub acceleration: SVector<f64, N>,
}

fn vector<const N: usize>(s: impl Strategy<Value = f64>) -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(s).prop_map(SVector::from)
}

/// The strategy [`check_surface`] draws from. Assumes a validated config and N ≥ 1.
pub fn surface_case<const N: usize>(
    config: &SurfaceCheckConfig,
) -> impl Strategy<Value = SurfaceCase<N>> + use<N> {
    let c = *config;
    let e2 = prop_oneof![3 => sliding_value(c.e2.0, c.e2.1), 1 => Just(0.0)];
    (
        0..N.max(1),
        vector::<N>(sliding_value(c.e1.0, c.e1.1)),
        vector::<N>(e2),
        vector::<N>(-c.zeta..=c.zeta),
        vector::<N>(-c.acceleration..=c.acceleration),
    )
        .prop_map(|(joint, e1, e2, zeta, acceleration)| SurfaceCase {
            joint,
            e1,
            e2,
            zeta,
            acceleration,
        })
}

/// The surface's state from ζ (one value per joint; `()` for a stateless surface).
fn state_of<S: SlidingSurface<f64, N> + ?Sized, const N: usize>(
    zeta: &SVector<f64, N>,
) -> Result<S::State, Counterexample> {
    S::State::from_values(&mut zeta.iter().copied()).ok_or_else(|| {
        Counterexample::new(
            Property::Harness,
            ("state values", 0.0),
            Relation::AtLeast,
            1.0,
            "1",
        )
        .note("the surface's state needs more than one value per joint")
    })
}

fn ctx_of<const N: usize>(e1: SVector<f64, N>, e2: SVector<f64, N>) -> Context<f64, N> {
    Context::from_error(0.0, &TrackingError { e1, e2 })
}

/// Checks the three claims on one case (see [`check_surface`]).
pub fn check_surface_case<S, const N: usize>(
    surface: &S,
    config: &SurfaceCheckConfig,
    case: &SurfaceCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    check_sliding_velocity(surface, case, report)?;
    check_rate(surface, case, report)?;
    check_origin(surface, config, case, report)
}

fn check_sliding_velocity<S, const N: usize>(
    surface: &S,
    case: &SurfaceCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    let state = state_of::<S, N>(&case.zeta)?;
    // ζ as the surface sees it (zeros for a stateless surface).
    let zeta = SVector::<f64, N>::from_fn(|i, _| state.values().nth(i).unwrap_or(0.0));
    let v = SVector::<f64, N>::from_fn(|i, _| surface.sliding_velocity(i, case.e1[i], zeta[i]));
    let ctx = ctx_of(case.e1, v);
    let s = surface.evaluate(&state, &ctx).s;
    let rate = surface.state_rate(&state, &ctx);
    let rate = SVector::<f64, N>::from_fn(|i, _| rate.values().nth(i).unwrap_or(0.0));
    for i in 0..N {
        let tol = 1e-9 * (1.0 + case.e1[i].abs() + v[i].abs() + zeta[i].abs());
        report.record(Property::SurfaceSlidingVelocity, tol - s[i].abs());
        let cx = |c: Counterexample| {
            c.with("joint", i as f64)
                .with("e1", case.e1)
                .with("ζ", zeta)
                .with("v(e1, ζ) (claimed e2)", v)
        };
        if !(s[i].abs() <= tol) {
            return Err(cx(Counterexample::new(
                Property::SurfaceSlidingVelocity,
                ("|sᵢ(e1, v, ζ)|", s[i].abs()),
                Relation::AtMost,
                tol,
                "1e-9·(1 + |e1ᵢ| + |vᵢ| + |ζᵢ|)",
            ))
            .note("the claimed sliding velocity does not solve s = 0"));
        }
        let w = surface.sliding_state_rate(i, case.e1[i], zeta[i]);
        let gap = (w - rate[i]).abs();
        report.record(Property::SurfaceSlidingVelocity, tol - gap);
        if !(gap <= tol) {
            return Err(cx(Counterexample::new(
                Property::SurfaceSlidingVelocity,
                ("|w − ζ̇ᵢ|", gap),
                Relation::AtMost,
                tol,
                "1e-9·(1 + |e1ᵢ| + |vᵢ| + |ζᵢ|)",
            ))
            .with("claimed ζ̇ᵢ", w)
            .with("state_rate ζ̇ᵢ", rate[i])
            .note("the claimed ζ̇ on the surface is not the surface's state rate"));
        }
    }
    Ok(())
}

fn check_rate<S, const N: usize>(
    surface: &S,
    case: &SurfaceCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    let (e1, e2, a) = (case.e1, case.e2, case.acceleration);
    let state = state_of::<S, N>(&case.zeta)?;
    let ctx = ctx_of(e1, e2);
    let value = surface.evaluate(&state, &ctx);
    let zeta_rate = surface.state_rate(&state, &ctx);
    // Step: 1e-4 of the smallest time scale of the motion (e1 and e2 change by at most
    // 1e-4 of themselves), floored at 1e-9 s.
    let mut h: f64 = 1e-4;
    for i in 0..N {
        if e2[i] != 0.0 {
            h = h.min(1e-4 * e1[i].abs() / e2[i].abs());
            if a[i] != 0.0 {
                h = h.min(1e-4 * e2[i].abs() / a[i].abs());
            }
        }
    }
    let h = h.max(1e-9);
    let at = |sign: f64| {
        let d = sign * h;
        let ctx = ctx_of(e1 + e2 * d + a * (0.5 * d * d), e2 + a * d);
        surface.evaluate(&state.axpy(d, &zeta_rate), &ctx).s
    };
    let (plus, minus) = (at(1.0), at(-1.0));
    for i in 0..N {
        let (g, psi, pog) = (value.gamma[i], value.psi[i], value.psi_over_gamma[i]);
        let cx = |c: Counterexample| {
            c.with("joint", i as f64)
                .with("e1", e1)
                .with("e2", e2)
                .with("ζ", case.zeta)
                .with("ë1", a)
                .with("Γ", value.gamma)
                .with("ψ", value.psi)
                .with("Γ⁻¹ψ", value.psi_over_gamma)
        };
        if !(g >= 0.0 && g.is_finite() && psi.is_finite() && pog.is_finite()) {
            return Err(cx(Counterexample::new(
                Property::SurfaceRate,
                ("Γᵢ", g),
                Relation::AtLeast,
                0.0,
                "0, with Γ, ψ, Γ⁻¹ψ finite",
            )));
        }
        let tol = 1e-9 * (1.0 + psi.abs() + (g * pog).abs());
        let gap = (g * pog - psi).abs();
        report.record(Property::SurfaceRate, tol - gap);
        if !(gap <= tol) {
            return Err(cx(Counterexample::new(
                Property::SurfaceRate,
                ("|Γᵢ·(Γ⁻¹ψ)ᵢ − ψᵢ|", gap),
                Relation::AtMost,
                tol,
                "1e-9·(1 + |ψᵢ| + |Γᵢ(Γ⁻¹ψ)ᵢ|)",
            )));
        }
        // At e2ᵢ = 0 a nonsingular surface's Γ(t) ~ |ë1 t|^{p/q−1} makes the central
        // difference converge like h^{p/q−1} only: the rate identity is checked off e2 = 0
        // (down to |e2| = 1e-3), the finite terms above at it.
        if e2[i] == 0.0 {
            continue;
        }
        let expected = g * a[i] + psi;
        let measured = (plus[i] - minus[i]) / (2.0 * h);
        let scale = 1.0 + (g * a[i]).abs() + psi.abs();
        let tol = 1e-5 * scale + 8.0 * f64::EPSILON * (1.0 + value.s[i].abs()) / h;
        let gap = (measured - expected).abs();
        report.record(Property::SurfaceRate, tol - gap);
        if !(gap <= tol) {
            return Err(cx(Counterexample::new(
                Property::SurfaceRate,
                ("|Δs/Δt − (Γë1 + ψ)ᵢ|", gap),
                Relation::AtMost,
                tol,
                "1e-5·(1 + |Γᵢë1ᵢ| + |ψᵢ|) + rounding",
            ))
            .with("Δs/Δt (central difference)", measured)
            .with("Γᵢë1ᵢ + ψᵢ", expected)
            .with("h", h));
        }
    }
    Ok(())
}

/// One classical RK4 step of the reduced dynamics (e1, ζ)' = (v, w).
fn reduced_step<S, const N: usize>(surface: &S, i: usize, y: (f64, f64), h: f64) -> (f64, f64)
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    let f = |_: f64, y: &Vector2<f64>| {
        Vector2::new(
            surface.sliding_velocity(i, y[0], y[1]),
            surface.sliding_state_rate(i, y[0], y[1]),
        )
    };
    let y = Vector2::new(y.0, y.1);
    let next = rk4(f, 0.0, &y, h, &f(0.0, &y));
    (next[0], next[1])
}

/// The relative grace on the claimed origin time (see [`check_origin`]).
const ARRIVAL_GRACE: f64 = 1e-3;

fn check_origin<S, const N: usize>(
    surface: &S,
    config: &SurfaceCheckConfig,
    case: &SurfaceCase<N>,
    report: &mut Report,
) -> Result<(), Counterexample>
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    let i = case.joint;
    let e0 = case.e1[i];
    let band = surface.arrival_band(i);
    let steps = config.steps;
    let cx = |c: Counterexample| {
        c.with("joint", i as f64)
            .with("e1(0)", e0)
            .with("band", band)
    };
    match surface.origin_time(i, e0) {
        Some(t_claim) => {
            // Arrival: the first RK4 step end with |e1| ≤ b + 1e-8|e1(0)|, a sign change of
            // e1 (it crossed 0), or |e1| − b ≤ 2h|v(e1)|: at its current speed e1 reaches
            // the band within two steps, the resolution of the grid on the
            // non-Lipschitz tail (T − t)^{p/(p−q)} of a terminal motion. Integrated with
            // h = T/steps up to T(1 + 1e-3) + h: a claim 1 % early is caught.
            let tol = 1e-8 * e0.abs() + 1e-14;
            let h = if t_claim.is_finite() && t_claim > 0.0 {
                t_claim / f64::from(steps)
            } else {
                0.0
            };
            let arrived = |y: (f64, f64)| {
                let e = y.0;
                e.abs() <= band + tol
                    || e * e0 < 0.0
                    || e.abs() - band <= 2.0 * h * surface.sliding_velocity(i, e, y.1).abs()
            };
            let t_max = t_claim * (1.0 + ARRIVAL_GRACE);
            let mut y = (e0, 0.0);
            let mut t = 0.0;
            if h > 0.0 {
                while !arrived(y) && t <= t_max {
                    y = reduced_step(surface, i, y, h);
                    t += h;
                }
            }
            let ok = t_claim >= 0.0 && arrived(y);
            report.record(
                Property::SurfaceOriginTime,
                if ok { t_max - t } else { -1.0 },
            );
            if !ok {
                return Err(cx(Counterexample::new(
                    Property::SurfaceOriginTime,
                    ("|e1(t_end)|", y.0.abs()),
                    Relation::AtMost,
                    band + tol,
                    "band + 1e-8·|e1(0)| by the claimed time",
                ))
                .with("T (claimed origin time)", t_claim)
                .with("t_end = T(1 + 1e-3) + h", t)
                .with("RK4 steps over T", f64::from(steps))
                .note("on s = 0, e1 has not reached the band by the claimed time"));
            }
        }
        None => report.declare(Property::SurfaceOriginTime),
    }
    if surface.decay_envelope(i, e0, 0.0).is_some() {
        let h = config.horizon / f64::from(steps);
        let mut y = (e0, 0.0);
        for k in 1..=steps {
            y = reduced_step(surface, i, y, h);
            let t = f64::from(k) * h;
            let Some(env) = surface.decay_envelope(i, e0, t) else {
                continue;
            };
            let bound = env * (1.0 + 1e-8) + 1e-14;
            report.record(Property::SurfaceDecay, bound - y.0.abs());
            if !(y.0.abs() <= bound) {
                return Err(cx(Counterexample::new(
                    Property::SurfaceDecay,
                    ("|e1(t)|", y.0.abs()),
                    Relation::AtMost,
                    bound,
                    "the claimed envelope E(e1(0), t)",
                ))
                .with("t", t));
            }
        }
    }
    Ok(())
}

/// Checks a surface's [`SurfaceGuarantee`] on `config.cases` random cases:
///
/// 1. **sliding velocity**: sᵢ(e1, v(e1, ζ), ζ) = 0 through the surface's own `evaluate`
///    (|sᵢ| ≤ 1e-9·(1 + |e1ᵢ| + |vᵢ| + |ζᵢ|)), and the claimed ζ̇ is its `state_rate`;
/// 2. **rate terms**: Γᵢ ≥ 0 and finite, Γᵢ(Γ⁻¹ψ)ᵢ = ψᵢ, and ṡ = Γë1 + ψ against a central
///    difference of s along e1(t) = e1 + e2 t + ½ë1 t², e2(t) = e2 + ë1 t, ζ(t) = ζ + ζ̇ t
///    (tolerance 1e-5 relative plus rounding), at random e2 off the surface (0 one time
///    in four, where a nonsingular surface has Γ = 0);
/// 3. **origin time**: from e1ᵢ(0) on s = 0 (ζ(0) = 0), RK4 of ė1 = v(e1, ζ), ζ̇ = w with
///    `steps` steps of T/`steps`: |e1ᵢ| ≤ band + 1e-8|e1ᵢ(0)| (or a sign change) no later
///    than T(1 + 1e-3) + one step; and the decay envelope at every step over `horizon` if
///    one is claimed.
pub fn check_surface<S, const N: usize>(
    surface: &S,
    config: &SurfaceCheckConfig,
) -> Result<Report, VerifyError>
where
    S: SurfaceGuarantee<N> + ?Sized,
{
    config.validate()?;
    run_cases(
        config.cases,
        config.seed,
        &surface_case::<N>(config),
        |case, report| check_surface_case(surface, config, case, report),
    )
}
