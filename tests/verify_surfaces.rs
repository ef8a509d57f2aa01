//! The surfaces' claims under `verify::check_surface`: every surface of the crate passes,
//! its origin time agrees with the closed forms worked out by hand, and flawed variants
//! (an overclaimed time, a wrong sliding velocity, a wrong ψ) are rejected with the
//! counterexample naming the broken claim.

mod strategy_spans;

use approx::assert_relative_eq;
use slidemode::context::Context;
use slidemode::surfaces::*;
use slidemode::verify::{Property, SurfaceCheckConfig, SurfaceGuarantee, check_surface};
use strategy_spans::{joints, sample, spans};

fn config() -> SurfaceCheckConfig {
    SurfaceCheckConfig::default()
}

fn terminal() -> TerminalSurface<f64, 2> {
    TerminalSurface::new(TerminalSurfaceParams::uniform(2.0, 3, 5, 1.0 / 32.0)).unwrap()
}

fn surfaces() -> Vec<(&'static str, AnySurface<f64, 2>)> {
    let mut integral = IntegralSurfaceParams::uniform(3.0, 2.0, 0.5);
    integral.start = IntegralStart::Zero;
    vec![
        (
            "linear",
            AnySurface::Linear(LinearSurface::uniform(3.0).unwrap()),
        ),
        (
            "integral",
            AnySurface::Integral(IntegralSurface::new(integral).unwrap()),
        ),
        ("terminal", AnySurface::Terminal(terminal())),
        (
            "terminal, tiny ε",
            AnySurface::Terminal(
                TerminalSurface::new(TerminalSurfaceParams::uniform(5.0, 1, 3, 1e-9)).unwrap(),
            ),
        ),
        (
            "nonsingular terminal",
            AnySurface::NonsingularTerminal(
                NonsingularTerminalSurface::new(NonsingularTerminalParams::uniform(2.0, 5, 3))
                    .unwrap(),
            ),
        ),
        (
            "fast terminal",
            AnySurface::FastTerminal(
                FastTerminalSurface::new(FastTerminalParams::uniform(1.0, 2.0, 3, 5, 1e-4))
                    .unwrap(),
            ),
        ),
        (
            "nonsingular fast terminal",
            AnySurface::NonsingularFastTerminal(
                NonsingularFastTerminalSurface::new(NonsingularFastTerminalParams::uniform(
                    1.0, 2.0, 2.0, 1.5,
                ))
                .unwrap(),
            ),
        ),
    ]
}

#[test]
fn every_surface_meets_its_guarantee() {
    for (name, s) in surfaces() {
        let report = check_surface(&s, &config()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(report.cases, config().cases);
        let v = report.tally(Property::SurfaceSlidingVelocity).unwrap();
        assert_eq!(v.evaluations, 4 * u64::from(report.cases), "{name}");
        assert!(report.tally(Property::SurfaceRate).unwrap().evaluations > 0);
        let origin = report.tally(Property::SurfaceOriginTime).unwrap();
        match name {
            // No finite-time claim: declared, nothing evaluated.
            "linear" | "integral" => assert_eq!(origin.evaluations, 0, "{name}"),
            _ => assert_eq!(origin.evaluations, u64::from(report.cases), "{name}"),
        }
        // Only the linear surface claims an envelope.
        assert_eq!(
            report.tally(Property::SurfaceDecay).is_some(),
            name == "linear",
            "{name}"
        );
    }
}

#[test]
fn the_concrete_types_meet_their_guarantees_too() {
    check_surface(&terminal(), &config()).unwrap();
    let n =
        NonsingularTerminalSurface::<f64, 1>::new(NonsingularTerminalParams::uniform(32.0, 5, 3))
            .unwrap();
    check_surface(&n, &config()).unwrap();
}

#[test]
fn origin_times_match_the_closed_forms() {
    // Terminal, β = 2, q/p = 3/5, ε = 2⁻⁵, e1(0) = 1: (1 − ε^{0.4})/(β·0.4) = (1 − 1/4)/0.8.
    assert_relative_eq!(
        terminal().origin_time(0, 1.0).unwrap(),
        0.9375,
        epsilon = 1e-14
    );
    assert_relative_eq!(
        terminal().origin_time(1, -1.0).unwrap(),
        0.9375,
        epsilon = 1e-14
    );
    assert_eq!(terminal().origin_time(0, 1.0 / 64.0), Some(0.0));
    assert_eq!(terminal().arrival_band(0), 1.0 / 32.0);
    // Nonsingular terminal, β = 32, p/q = 5/3, e1(0) = 1: p/((p − q)β^{q/p}) = 5/(2·8).
    let n =
        NonsingularTerminalSurface::<f64, 1>::new(NonsingularTerminalParams::uniform(32.0, 5, 3))
            .unwrap();
    assert_relative_eq!(n.origin_time(0, 1.0).unwrap(), 0.3125, epsilon = 1e-14);
    // e1(0) = 2⁵: × 32^{0.4} = 4.
    assert_relative_eq!(n.origin_time(0, -32.0).unwrap(), 1.25, epsilon = 1e-13);
    // On the surface e2 = −(β|e1|)^{3/5} sgn(e1): e1 = 1 → −8.
    assert_relative_eq!(n.sliding_velocity(0, 1.0, 0.0), -8.0, epsilon = 1e-14);
    // Fast terminal α = 1, β = 2, ε = 2⁻¹⁰, e1(0) = 1: 2.5·ln(3/(2⁻⁴ + 2)) = 2.5·ln(48/33).
    let f = FastTerminalSurface::<f64, 1>::new(FastTerminalParams::uniform(
        1.0,
        2.0,
        3,
        5,
        1.0 / 1024.0,
    ))
    .unwrap();
    assert_relative_eq!(
        f.origin_time(0, 1.0).unwrap(),
        2.5 * (48.0f64 / 33.0).ln(),
        epsilon = 1e-14
    );
    // Nonsingular fast terminal: below the NTSM-type bound λ2/(λ2 − 1)·k2^{1/λ2}|e1(0)|^{(λ2−1)/λ2}
    // = 3·2^{2/3} (k1 = 1, k2 = 2, λ = (2, 1.5), e1(0) = 1), and equal to it as k1 → 0.
    let y = |k1: f64| {
        NonsingularFastTerminalSurface::<f64, 1>::new(NonsingularFastTerminalParams::uniform(
            k1, 2.0, 2.0, 1.5,
        ))
        .unwrap()
    };
    let bound = 3.0 * 2f64.powf(2.0 / 3.0);
    let t = y(1.0).origin_time(0, 1.0).unwrap();
    assert!(t < bound && t > 0.5 * bound, "t = {t}, bound = {bound}");
    assert_relative_eq!(
        y(1e-12).origin_time(0, 1.0).unwrap(),
        bound,
        max_relative = 1e-8
    );
    // k1 = 1, λ1 = 2: ∫₀¹ (2/(x + x²))^{2/3} dx; with x = u³: ∫₀¹ 3·2^{2/3}(1 + u³)^{−2/3} du,
    // = 3·2^{2/3}·∫₀¹(1 + u³)^{−2/3} du, and Simpson's rule on that smooth integrand (2·10⁵
    // panels, a few lines of Python) gives 0.8833193751427.
    assert_relative_eq!(t / bound, 0.8833193751427, max_relative = 1e-9);
    // Linear and integral: no finite time.
    assert_eq!(
        LinearSurface::<f64, 1>::uniform(3.0)
            .unwrap()
            .origin_time(0, 1.0),
        None
    );
}

/// A surface that delegates to `inner` and states a guarantee of its own.
struct Claim<S> {
    inner: S,
    time_factor: f64,
    velocity_factor: f64,
}

impl<S: SlidingSurface<f64, 2>> SlidingSurface<f64, 2> for Claim<S> {
    type State = S::State;
    fn evaluate(&self, state: &S::State, ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
        self.inner.evaluate(state, ctx)
    }
}

impl<S: SurfaceGuarantee<2>> SurfaceGuarantee<2> for Claim<S> {
    fn sliding_velocity(&self, joint: usize, e1: f64, zeta: f64) -> f64 {
        self.velocity_factor * self.inner.sliding_velocity(joint, e1, zeta)
    }
    fn arrival_band(&self, joint: usize) -> f64 {
        self.inner.arrival_band(joint)
    }
    fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
        self.inner
            .origin_time(joint, e1_0)
            .map(|t| t * self.time_factor)
    }
}

#[test]
fn an_overclaimed_origin_time_is_rejected() {
    // The terminal surface claiming 0.99× its time: e1 has not reached the band.
    let c = Claim {
        inner: terminal(),
        time_factor: 0.99,
        velocity_factor: 1.0,
    };
    let err = check_surface(&c, &config()).unwrap_err();
    let cx = err.counterexample().expect("a counterexample");
    println!("{cx}");
    assert_eq!(cx.property, Property::SurfaceOriginTime);
    assert!(cx.measured.1 > cx.bound);
    assert!(cx.input("T (claimed origin time)").is_some());
    // The NTSM's closed form without the β^{q/p}: too early for β < 1 (β = 2⁻⁵: the truth is
    // 2.5·(2⁻⁵)^{−0.6}|e1(0)|^{0.4} = 20|e1(0)|^{0.4}, the claim 2.5|e1(0)|^{0.4}).
    struct Wrong(NonsingularTerminalSurface<f64, 2>);
    impl SlidingSurface<f64, 2> for Wrong {
        type State = ();
        fn evaluate(&self, s: &(), ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
            self.0.evaluate(s, ctx)
        }
    }
    impl SurfaceGuarantee<2> for Wrong {
        fn sliding_velocity(&self, joint: usize, e1: f64, z: f64) -> f64 {
            self.0.sliding_velocity(joint, e1, z)
        }
        fn origin_time(&self, _: usize, e1_0: f64) -> Option<f64> {
            Some(2.5 * e1_0.abs().powf(0.4))
        }
    }
    let w = Wrong(
        NonsingularTerminalSurface::new(NonsingularTerminalParams::uniform(1.0 / 32.0, 5, 3))
            .unwrap(),
    );
    let cx = check_surface(&w, &config()).unwrap_err();
    assert_eq!(
        cx.counterexample().unwrap().property,
        Property::SurfaceOriginTime
    );
    // A slower claim (1.01×) is an upper bound, which is all the property asks.
    let slow = Claim {
        inner: terminal(),
        time_factor: 1.01,
        velocity_factor: 1.0,
    };
    check_surface(&slow, &config()).unwrap();
}

#[test]
fn a_sliding_velocity_off_the_surface_is_rejected() {
    let c = Claim {
        inner: terminal(),
        time_factor: 1.0,
        velocity_factor: 1.5,
    };
    let cx = check_surface(&c, &config()).unwrap_err();
    let cx = cx.counterexample().unwrap();
    println!("{cx}");
    assert_eq!(cx.property, Property::SurfaceSlidingVelocity);
}

/// Man's ψ without the q/p factor, and an NTSM whose Γ⁻¹ψ uses |e2|^{p/q−1} inverted
/// the wrong way: both rejected by the rate check.
#[test]
fn wrong_rate_terms_are_rejected() {
    struct NoQOverP(TerminalSurface<f64, 2>);
    impl SlidingSurface<f64, 2> for NoQOverP {
        type State = ();
        fn evaluate(&self, s: &(), ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
            let mut v = self.0.evaluate(s, ctx);
            v.psi /= 0.6;
            v.psi_over_gamma = v.psi;
            v
        }
    }
    impl SurfaceGuarantee<2> for NoQOverP {
        fn sliding_velocity(&self, joint: usize, e1: f64, z: f64) -> f64 {
            self.0.sliding_velocity(joint, e1, z)
        }
        fn arrival_band(&self, joint: usize) -> f64 {
            self.0.arrival_band(joint)
        }
        fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
            self.0.origin_time(joint, e1_0)
        }
    }
    let cx = check_surface(&NoQOverP(terminal()), &config()).unwrap_err();
    let cx = cx.counterexample().unwrap();
    println!("{cx}");
    assert_eq!(cx.property, Property::SurfaceRate);

    struct BadRatio(NonsingularTerminalSurface<f64, 2>);
    impl SlidingSurface<f64, 2> for BadRatio {
        type State = ();
        fn evaluate(&self, s: &(), ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
            let mut v = self.0.evaluate(s, ctx);
            v.psi_over_gamma *= 2.0;
            v
        }
    }
    impl SurfaceGuarantee<2> for BadRatio {
        fn sliding_velocity(&self, joint: usize, e1: f64, z: f64) -> f64 {
            self.0.sliding_velocity(joint, e1, z)
        }
        fn origin_time(&self, joint: usize, e1_0: f64) -> Option<f64> {
            self.0.origin_time(joint, e1_0)
        }
    }
    let n = NonsingularTerminalSurface::new(NonsingularTerminalParams::uniform(2.0, 5, 3)).unwrap();
    let cx = check_surface(&BadRatio(n), &config()).unwrap_err();
    assert_eq!(cx.counterexample().unwrap().property, Property::SurfaceRate);
}

#[test]
fn a_wrong_decay_envelope_and_a_wrong_state_rate_are_rejected() {
    // The linear surface claiming e^{−2ct}.
    struct Fast(LinearSurface<f64, 2>);
    impl SlidingSurface<f64, 2> for Fast {
        type State = ();
        fn evaluate(&self, s: &(), ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
            self.0.evaluate(s, ctx)
        }
    }
    impl SurfaceGuarantee<2> for Fast {
        fn sliding_velocity(&self, joint: usize, e1: f64, z: f64) -> f64 {
            self.0.sliding_velocity(joint, e1, z)
        }
        fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
            None
        }
        fn decay_envelope(&self, joint: usize, e1_0: f64, t: f64) -> Option<f64> {
            self.0.decay_envelope(joint, e1_0, 2.0 * t)
        }
    }
    let cx = check_surface(&Fast(LinearSurface::uniform(3.0).unwrap()), &config()).unwrap_err();
    assert_eq!(
        cx.counterexample().unwrap().property,
        Property::SurfaceDecay
    );

    // The integral surface claiming ζ̇ = e1 without anti-windup: caught where ζ is clamped.
    struct NoClamp(IntegralSurface<f64, 2>);
    impl SlidingSurface<f64, 2> for NoClamp {
        type State = nalgebra::Vector2<f64>;
        fn evaluate(&self, s: &Self::State, ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
            self.0.evaluate(s, ctx)
        }
        fn state_rate(&self, s: &Self::State, ctx: &Context<f64, 2>) -> Self::State {
            self.0.state_rate(s, ctx)
        }
    }
    impl SurfaceGuarantee<2> for NoClamp {
        fn sliding_velocity(&self, joint: usize, e1: f64, z: f64) -> f64 {
            self.0.sliding_velocity(joint, e1, z)
        }
        fn sliding_state_rate(&self, _: usize, e1: f64, _: f64) -> f64 {
            e1
        }
        fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
            None
        }
    }
    // ζ_max = 0.2 < the sampled |ζ| ≤ 1.
    let i = IntegralSurface::new(IntegralSurfaceParams::uniform(3.0, 2.0, 0.2)).unwrap();
    let cx = check_surface(&NoClamp(i), &config()).unwrap_err();
    let cx = cx.counterexample().unwrap();
    println!("{cx}");
    assert_eq!(cx.property, Property::SurfaceSlidingVelocity);
}

#[test]
fn invalid_configurations_are_errors() {
    let s = LinearSurface::<f64, 2>::uniform(3.0).unwrap();
    for (f, name) in [
        (
            Box::new(|c: &mut SurfaceCheckConfig| c.e1 = (0.0, 1.0))
                as Box<dyn Fn(&mut SurfaceCheckConfig)>,
            "e1",
        ),
        (
            Box::new(|c: &mut SurfaceCheckConfig| c.e1 = (2.0, 1.0)),
            "e1",
        ),
        (
            Box::new(|c: &mut SurfaceCheckConfig| c.e2 = (1.0, f64::NAN)),
            "e2",
        ),
        (Box::new(|c: &mut SurfaceCheckConfig| c.zeta = -1.0), "zeta"),
        (
            Box::new(|c: &mut SurfaceCheckConfig| c.acceleration = f64::NAN),
            "acceleration",
        ),
        (
            Box::new(|c: &mut SurfaceCheckConfig| c.horizon = 0.0),
            "horizon",
        ),
        (Box::new(|c: &mut SurfaceCheckConfig| c.cases = 0), "cases"),
        (Box::new(|c: &mut SurfaceCheckConfig| c.steps = 0), "steps"),
    ] {
        let mut c = config();
        f(&mut c);
        match check_surface(&s, &c) {
            Err(slidemode::verify::VerifyError::Config(e)) => assert_eq!(e.name, name),
            other => panic!("{name}: {other:?}"),
        }
    }
}

// ---------------------------------------------------------------------------------
// check_surface_case by hand: the linear surface s = e2 + c·e1 (c = 2, Γ = 1, ψ = c·e2)
// at e1 = 0.5, e2 = 3, ë1 = 4, with a claimed sliding velocity off by `dv` and a ψ off
// by `dpsi` (Γ⁻¹ψ kept consistent).
// ---------------------------------------------------------------------------------

/// One joint at e1 = 0.5, e2 = 3, ë1 = 4 (ζ = 0).
fn hand_case() -> slidemode::verify::SurfaceCase<1> {
    slidemode::verify::SurfaceCase {
        joint: 0,
        e1: nalgebra::SVector::from([0.5]),
        e2: nalgebra::SVector::from([3.0]),
        zeta: nalgebra::SVector::zeros(),
        acceleration: nalgebra::SVector::from([4.0]),
    }
}

/// A case's verdict and the report it leaves.
type Checked = (
    Result<(), slidemode::verify::Counterexample>,
    slidemode::verify::Report,
);

/// `check_surface_case` of `surface` on `case`.
fn check_case<S: SurfaceGuarantee<1>>(
    surface: &S,
    config: &SurfaceCheckConfig,
    case: &slidemode::verify::SurfaceCase<1>,
) -> Checked {
    let mut report = slidemode::verify::Report::default();
    let result = slidemode::verify::check_surface_case(surface, config, case, &mut report);
    (result, report)
}

struct Off {
    inner: LinearSurface<f64, 1>,
    dv: f64,
    dpsi: f64,
}

impl SlidingSurface<f64, 1> for Off {
    type State = ();
    fn evaluate(&self, s: &(), ctx: &Context<f64, 1>) -> SurfaceValue<f64, 1> {
        let mut value = self.inner.evaluate(s, ctx);
        value.psi[0] += self.dpsi;
        value.psi_over_gamma[0] += self.dpsi;
        value
    }
}

impl SurfaceGuarantee<1> for Off {
    fn sliding_velocity(&self, joint: usize, e1: f64, zeta: f64) -> f64 {
        self.inner.sliding_velocity(joint, e1, zeta) + self.dv
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        None
    }
}

fn check_off(dv: f64, dpsi: f64) -> Checked {
    let surface = Off {
        inner: LinearSurface::uniform(2.0).unwrap(),
        dv,
        dpsi,
    };
    check_case(&surface, &config(), &hand_case())
}

/// On s = 0 the claimed e2 = v = −c·e1 + dv leaves s = dv; allowed 1e-9·(1 + |e1| + |v|).
#[test]
fn the_sliding_velocity_tolerance_by_hand() {
    let tol = |dv: f64| 1e-9 * (1.0 + 0.5 + (1.0 - dv).abs());
    let (result, report) = check_off(-1e-9, 0.0);
    result.unwrap();
    let slack = report
        .tally(Property::SurfaceSlidingVelocity)
        .unwrap()
        .min_slack;
    // (s = 1 + v carries the rounding of v = −1 − dv, ~1e-16.)
    assert!((slack - (tol(-1e-9) - 1e-9)).abs() < 1e-15, "{slack}");
    let c = check_off(-3e-9, 0.0).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceSlidingVelocity, "{c}");
    assert!((c.measured.1 - 3e-9).abs() < 1e-15, "{c}");
    assert!((c.bound - tol(-3e-9)).abs() < 1e-22, "{c}");
    assert_eq!(
        &*c.note,
        "the claimed sliding velocity does not solve s = 0"
    );
}

/// The rate identity by central difference: with a ψ off by dpsi the measured ṡ = c·e2 + ë1
/// = 10 misses Γë1 + ψ = 10 + dpsi by |dpsi|, allowed 1e-5·(1 + |Γë1| + |ψ|) +
/// 8ε(1 + |s|)/h with h = min(1e-4, 1e-4·|e1|/|e2|, 1e-4·|e2|/|ë1|) = 1e-4/6 and s = 4.
#[test]
fn the_rate_tolerance_by_hand() {
    let h = 1e-4 * 0.5 / 3.0;
    let tol = |dpsi: f64| 1e-5 * (1.0 + 4.0 + (6.0 + dpsi)) + 8.0 * f64::EPSILON * 5.0 / h;
    check_off(0.0, 1.0e-4).0.unwrap();
    let c = check_off(0.0, 1.2e-4).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceRate, "{c}");
    assert!((c.measured.1 - 1.2e-4).abs() < 1e-9, "{c}");
    assert!(
        (c.bound - tol(1.2e-4)).abs() < 1e-15,
        "{c}: bound vs {}",
        tol(1.2e-4)
    );
    assert_eq!(c.input("h"), Some(&h.into()));
    assert!(
        matches!(c.input("Γᵢë1ᵢ + ψᵢ"), Some(slidemode::verify::Value::Scalar(x)) if (x - (10.0 + 1.2e-4)).abs() < 1e-12)
    );
    // Just inside the tolerance the central difference's record is the smallest:
    // dpsi = tol(dpsi) − 5e-9 leaves the slack 5e-9 (to the rounding of the difference).
    let dpsi = (1e-5 * 11.0 + 8.0 * f64::EPSILON * 5.0 / h - 5e-9) / (1.0 - 1e-5);
    let (result, report) = check_off(0.0, dpsi);
    result.unwrap();
    let slack = report.tally(Property::SurfaceRate).unwrap().min_slack;
    assert!((slack - 5e-9).abs() < 1e-10, "{slack}");
    // The identity Γ·(Γ⁻¹ψ) = ψ itself holds here (Γ⁻¹ψ moved with ψ): its slack is
    // 1e-9·(1 + |ψ| + |Γ·Γ⁻¹ψ|) = 1.3e-8 for the consistent surface.
    let (result, report) = check_off(0.0, 0.0);
    result.unwrap();
    let slack = report.tally(Property::SurfaceRate).unwrap().min_slack;
    assert!((slack - 1.3e-8).abs() < 1e-20, "{slack}");
}

/// s = e2 + sgn(e1): on s = 0, ė1 = −sgn(e1), so e1 reaches the origin (the provided band,
/// 0) at exactly |e1(0)|. Claimed so, it passes; claimed at half that, it is rejected.
struct UnitSpeed {
    claim: f64,
}

impl SlidingSurface<f64, 1> for UnitSpeed {
    type State = ();
    fn evaluate(&self, _: &(), ctx: &Context<f64, 1>) -> SurfaceValue<f64, 1> {
        let e1 = ctx.error.e1[0];
        SurfaceValue {
            s: nalgebra::SVector::from([ctx.error.e2[0] + e1.signum()]),
            gamma: nalgebra::SVector::from([1.0]),
            psi: nalgebra::SVector::zeros(),
            psi_over_gamma: nalgebra::SVector::zeros(),
        }
    }
}

impl SurfaceGuarantee<1> for UnitSpeed {
    fn sliding_velocity(&self, _: usize, e1: f64, _: f64) -> f64 {
        -e1.signum()
    }
    fn origin_time(&self, _: usize, e1_0: f64) -> Option<f64> {
        Some(self.claim * e1_0.abs())
    }
}

#[test]
fn an_early_arrival_at_the_origin_is_rejected() {
    let check = |claim: f64| check_case(&UnitSpeed { claim }, &config(), &hand_case()).0;
    check(1.0).unwrap();
    let c = check(0.5).unwrap_err();
    assert_eq!(c.property, Property::SurfaceOriginTime, "{c}");
    // At t_end ≈ 0.25·(1 + 1e-3), e1 ≈ 0.25 of the way: well outside the band 0.
    assert!((c.measured.1 - 0.25).abs() < 1e-3, "{c}");
    assert_eq!(c.input("band"), Some(&0.0.into()));
}

/// The cases check_surface draws span their documented ranges: each joint picked, |e1| in
/// `e1` and |e2| in `e2` with both signs (e2 = 0 about one time in four), ζ in ±`zeta`,
/// ë1 in ±`acceleration`.
#[test]
fn the_surface_cases_span_their_ranges() {
    let config = slidemode::verify::SurfaceCheckConfig::default();
    let cases = sample(&slidemode::verify::surface_case::<2>(&config), 600);
    assert!(cases.iter().any(|c| c.joint == 0) && cases.iter().any(|c| c.joint == 1));
    assert!(cases.iter().all(|c| c.joint < 2));
    let e1 = joints(&cases, |c| c.e1);
    spans(
        "e1 > 0",
        e1.iter().copied().filter(|&x| x > 0.0),
        config.e1.0,
        config.e1.1,
    );
    spans(
        "−e1 > 0",
        e1.iter().map(|x| -x).filter(|&x| x > 0.0),
        config.e1.0,
        config.e1.1,
    );
    let e2 = joints(&cases, |c| c.e2);
    let zero = e2.iter().filter(|&&x| x == 0.0).count();
    assert!((200..400).contains(&zero), "{zero} of 1200 e2 = 0");
    spans(
        "e2 > 0",
        e2.iter().copied().filter(|&x| x > 0.0),
        config.e2.0,
        config.e2.1,
    );
    spans(
        "−e2 > 0",
        e2.iter().map(|x| -x).filter(|&x| x > 0.0),
        config.e2.0,
        config.e2.1,
    );
    spans("ζ", joints(&cases, |c| c.zeta), -config.zeta, config.zeta);
    let a = config.acceleration;
    spans("ë1", joints(&cases, |c| c.acceleration), -a, a);
}

/// Every surface with a finite-time claim, claiming 0.99× its origin time, is rejected:
/// e1 has not reached the surface's own band by then (the band is part of the claim).
#[test]
fn every_finite_time_claim_made_early_is_rejected() {
    for (name, inner) in surfaces() {
        if matches!(name, "linear" | "integral") {
            continue;
        }
        let early = Claim {
            inner,
            time_factor: 0.99,
            velocity_factor: 1.0,
        };
        let err = check_surface(&early, &config()).unwrap_err();
        let cx = err.counterexample().expect("a counterexample");
        assert_eq!(cx.property, Property::SurfaceOriginTime, "{name}: {cx}");
    }
}

// ---------------------------------------------------------------------------------
// The origin-time check by hand: s = e2 + V·sgn(e1), so on s = 0 e1 moves at the constant
// speed V towards 0 (RK4 is exact: e1(nh) = e1(0) − V·n·h), with a band b and a claimed
// time T; `steps` RK4 steps of h = T/steps up to T(1 + 1e-3) + h.
// ---------------------------------------------------------------------------------

struct ConstantSpeed {
    speed: f64,
    band: f64,
    claim: f64,
}

impl SlidingSurface<f64, 1> for ConstantSpeed {
    type State = ();
    fn evaluate(&self, _: &(), ctx: &Context<f64, 1>) -> SurfaceValue<f64, 1> {
        let e1 = ctx.error.e1[0];
        SurfaceValue {
            s: nalgebra::SVector::from([ctx.error.e2[0] + self.speed * e1.signum()]),
            gamma: nalgebra::SVector::from([1.0]),
            psi: nalgebra::SVector::zeros(),
            psi_over_gamma: nalgebra::SVector::zeros(),
        }
    }
}

impl SurfaceGuarantee<1> for ConstantSpeed {
    fn sliding_velocity(&self, _: usize, e1: f64, _: f64) -> f64 {
        -self.speed * e1.signum()
    }
    fn arrival_band(&self, _: usize) -> f64 {
        self.band
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        Some(self.claim)
    }
}

/// `check_surface_case` of `surface` from e1(0) = `e1` with `steps` steps.
fn check_origin_from(surface: &ConstantSpeed, e1: f64, steps: u32) -> Checked {
    let mut case = hand_case();
    case.e1[0] = e1;
    check_case(surface, &SurfaceCheckConfig { steps, ..config() }, &case)
}

/// A surface that does not move (V = 0) has arrived only if it starts within
/// b + 1e-8·|e1(0)| + 1e-14: 5e-15 inside that passes (by the 1e-14 alone: 1e-8·|e1(0)|
/// would not do), 1e-14 outside fails with that bound.
#[test]
fn the_band_and_its_tolerance_by_hand() {
    let band = 0.5;
    let still = ConstantSpeed {
        speed: 0.0,
        band,
        claim: 1.0,
    };
    let tol = |e0: f64| 1e-8 * e0 + 1e-14;
    let inside = band + 5.000005e-9;
    assert!(inside - band > 1e-8 * inside - 1e-14 && inside - band < tol(inside));
    let (result, report) = check_origin_from(&still, inside, 100);
    result.unwrap();
    // Arrived at t = 0: the slack is T(1 + 1e-3) − 0.
    let slack = report.tally(Property::SurfaceOriginTime).unwrap().min_slack;
    assert_eq!(slack, 1.0 + 1e-3);
    let outside = band + tol(band) + 1e-14;
    let (result, report) = check_origin_from(&still, outside, 100);
    let c = result.unwrap_err();
    assert_eq!(c.property, Property::SurfaceOriginTime, "{c}");
    assert_eq!(c.measured.1, outside);
    assert_eq!(c.bound, band + tol(outside));
    assert_eq!(c.input("band"), Some(&band.into()));
    // A failed claim records slack −1.
    let slack = report.tally(Property::SurfaceOriginTime).unwrap().min_slack;
    assert_eq!(slack, -1.0);
}

/// The two-step rule: e1 counts as arrived once |e1| − b ≤ 2h|v|. From e1(0) = 0.5 at
/// V = 2 towards b = 0.2 (the band at t = 0.15), T = 0.1475 and 100 steps of h = 0.001475:
/// after step 100 (t = 0.1475), |e1| − b = 0.3 − 200h = 0.005 ≤ 4h = 0.0059, after step 99
/// 0.00795 is not; so it passes with slack T(1 + 1e-3) − 100h. Neither the band itself
/// (|e1| ≤ b is first reached at step 102, after T(1 + 1e-3) + h) nor a rule of 2h/|v| or
/// |e1| + b would pass it. T = 0.14 fails at t_end = 101h, the first step end past
/// 0.14·1.001, with |e1| − b = 0.0172 > 4h.
#[test]
fn the_two_step_arrival_rule_by_hand() {
    let surface = |claim: f64| ConstantSpeed {
        speed: 2.0,
        band: 0.2,
        claim,
    };
    let (result, report) = check_origin_from(&surface(0.1475), 0.5, 100);
    result.unwrap();
    let h = 0.1475 / 100.0;
    let t = (0..100).fold(0.0, |t: f64, _| t + h);
    let slack = report.tally(Property::SurfaceOriginTime).unwrap().min_slack;
    assert!(
        (slack - (0.1475 * (1.0 + 1e-3) - t)).abs() < 1e-15,
        "{slack}"
    );
    let (result, _) = check_origin_from(&surface(0.14), 0.5, 100);
    let c = result.unwrap_err();
    assert_eq!(c.property, Property::SurfaceOriginTime, "{c}");
    let t_end = (0..101).fold(0.0, |t: f64, _| t + 0.14 / 100.0);
    assert_eq!(c.input("t_end = T(1 + 1e-3) + h"), Some(&t_end.into()));
    assert!((c.measured.1 - (0.5 - 2.0 * t_end)).abs() < 1e-12, "{c}");
}

/// The claim is checked for either sign of e1(0): from −0.5 at unit speed, T = 0.5 passes
/// and T = 0.25 fails. An infinite claimed time is no claim of a finite time: from outside
/// the band it fails at once (no step is taken).
#[test]
fn origin_claims_from_below_and_infinite_claims() {
    let unit = |claim: f64| ConstantSpeed {
        speed: 1.0,
        band: 0.0,
        claim,
    };
    check_origin_from(&unit(0.5), -0.5, 1000).0.unwrap();
    let c = check_origin_from(&unit(0.25), -0.5, 1000).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceOriginTime, "{c}");
    assert!((c.measured.1 - 0.25).abs() < 1e-3, "{c}");
    let c = check_origin_from(&unit(f64::INFINITY), 0.5, 1000)
        .0
        .unwrap_err();
    assert_eq!(c.property, Property::SurfaceOriginTime, "{c}");
    assert_eq!(c.measured.1, 0.5);
    assert_eq!(c.input("t_end = T(1 + 1e-3) + h"), Some(&0.0.into()));
}

/// The decay envelope's slack, by hand: s = e2 + e1 slides as e1(0)e^{−t}; claimed as
/// twice that, the smallest slack 2E(1 + 1e-8) + 1e-14 − |e1| is at the horizon (5 s):
/// e1(0)e^{−5}(1 + 2e-8) + 1e-14 (RK4 at h = 2.5e-4 is exact to 1e-16 here).
#[test]
fn the_decay_envelope_slack_by_hand() {
    struct Loose(LinearSurface<f64, 1>);
    impl SlidingSurface<f64, 1> for Loose {
        type State = ();
        fn evaluate(&self, s: &(), ctx: &Context<f64, 1>) -> SurfaceValue<f64, 1> {
            self.0.evaluate(s, ctx)
        }
    }
    impl SurfaceGuarantee<1> for Loose {
        fn sliding_velocity(&self, _: usize, e1: f64, _: f64) -> f64 {
            -e1
        }
        fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
            None
        }
        fn decay_envelope(&self, _: usize, e1_0: f64, t: f64) -> Option<f64> {
            Some(2.0 * e1_0.abs() * (-t).exp())
        }
    }
    let surface = Loose(LinearSurface::uniform(1.0).unwrap());
    let (result, report) = check_case(&surface, &config(), &hand_case());
    result.unwrap();
    let decay = report.tally(Property::SurfaceDecay).unwrap();
    assert_eq!(decay.evaluations, u64::from(config().steps));
    let expected = 0.5 * (-5.0f64).exp() * (1.0 + 2e-8) + 1e-14;
    assert!(
        (decay.min_slack - expected).abs() < 1e-15,
        "{} vs {expected}",
        decay.min_slack
    );
}

// ---------------------------------------------------------------------------------
// A surface with a state, by hand: s = e2 + c·e1 + ζ with ζ̇ = e1 (c = 2), so on s = 0
// e2 = v = −c·e1 − ζ, and Γ = 1, ψ = c·e2 + e1. Its claimed ζ̇ on the surface is off by
// `dw`, its Γ replaced by `gamma`, its ψ shifted by `dpsi` (NaN: ψ = NaN) and its Γ⁻¹ψ
// by `dpog` more.
// ---------------------------------------------------------------------------------

#[derive(Clone, Copy)]
struct WithState {
    dw: f64,
    gamma: f64,
    dpsi: f64,
    dpog: f64,
}

const WITH_STATE: WithState = WithState {
    dw: 0.0,
    gamma: 1.0,
    dpsi: 0.0,
    dpog: 0.0,
};

impl SlidingSurface<f64, 1> for WithState {
    type State = nalgebra::SVector<f64, 1>;
    fn evaluate(
        &self,
        zeta: &nalgebra::SVector<f64, 1>,
        ctx: &Context<f64, 1>,
    ) -> SurfaceValue<f64, 1> {
        let (e1, e2) = (ctx.error.e1[0], ctx.error.e2[0]);
        let psi = 2.0 * e2 + e1 + self.dpsi;
        SurfaceValue {
            s: nalgebra::SVector::from([e2 + 2.0 * e1 + zeta[0]]),
            gamma: nalgebra::SVector::from([self.gamma]),
            psi: nalgebra::SVector::from([psi]),
            psi_over_gamma: nalgebra::SVector::from([psi + self.dpog]),
        }
    }
    fn state_rate(
        &self,
        _: &nalgebra::SVector<f64, 1>,
        ctx: &Context<f64, 1>,
    ) -> nalgebra::SVector<f64, 1> {
        ctx.error.e1
    }
}

impl SurfaceGuarantee<1> for WithState {
    fn sliding_velocity(&self, _: usize, e1: f64, zeta: f64) -> f64 {
        -2.0 * e1 - zeta
    }
    fn sliding_state_rate(&self, _: usize, e1: f64, _: f64) -> f64 {
        e1 + self.dw
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        None
    }
}

/// At e1 = 0.5, ζ = 2: v = −3 solves s = 0 exactly, and the claimed ζ̇ may miss the state
/// rate by 1e-9·(1 + |e1| + |v| + |ζ|) = 6.5e-9: off by 4e-9 it passes with that slack
/// less 4e-9 (the smallest of the two records), off by 7e-9 it is refuted.
#[test]
fn the_sliding_state_rate_tolerance_by_hand() {
    let mut case = hand_case();
    case.zeta[0] = 2.0;
    let check = |dw: f64| check_case(&WithState { dw, ..WITH_STATE }, &config(), &case);
    let tol = 1e-9 * (1.0 + 0.5 + 3.0 + 2.0);
    let (result, report) = check(4e-9);
    result.unwrap();
    let slack = report
        .tally(Property::SurfaceSlidingVelocity)
        .unwrap()
        .min_slack;
    // (The gap carries the rounding of e1 + 4e-9 at 0.5, ~1e-16.)
    assert!((slack - (tol - 4e-9)).abs() < 1e-16, "{slack}");
    let c = check(7e-9).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceSlidingVelocity, "{c}");
    assert!((c.measured.1 - 7e-9).abs() < 1e-16, "{c}");
    assert!((c.bound - tol).abs() < 1e-24, "{c}");
    assert_eq!(
        &*c.note,
        "the claimed ζ̇ on the surface is not the surface's state rate"
    );
}

/// The rate terms must be Γ ≥ 0 with Γ, ψ and Γ⁻¹ψ finite: Γ = −1, Γ = ∞ and a NaN ψ are
/// each refuted with Γ as the measured value. Γ·(Γ⁻¹ψ) = ψ is allowed 1e-9·(1 + |ψ| +
/// |ΓΓ⁻¹ψ|): at e1 = 0.5, e2 = 3 (ψ = 6.5) a Γ⁻¹ψ off by 1e-9 leaves the slack
/// 1e-9·(1 + 6.5 + 6.500000001) − 1e-9, the smallest of the rate records.
#[test]
fn the_rate_terms_finiteness_and_identity_by_hand() {
    let check = |surface: WithState| check_case(&surface, &config(), &hand_case());
    for (gamma, dpsi) in [(-1.0, 0.0), (f64::INFINITY, 0.0), (1.0, f64::NAN)] {
        let c = check(WithState {
            gamma,
            dpsi,
            ..WITH_STATE
        })
        .0
        .unwrap_err();
        assert_eq!(c.property, Property::SurfaceRate, "{c}");
        assert_eq!(c.measured.1, gamma, "{c}");
    }
    let (result, report) = check(WithState {
        dpog: 1e-9,
        ..WITH_STATE
    });
    result.unwrap();
    let slack = report.tally(Property::SurfaceRate).unwrap().min_slack;
    let expected = 1e-9 * (1.0 + 6.5 + (6.5 + 1e-9)) - 1e-9;
    // (Γ⁻¹ψ = 6.5 + 1e-9 carries the rounding of 6.5, ~1e-15.)
    assert!((slack - expected).abs() < 2e-15, "{slack} vs {expected}");
}

/// The rate check's step is the smallest of 1e-4, 1e-4·|e1|/|e2| and 1e-4·|e2|/|ë1|: at
/// e1 = 0.5, e2 = 3, ë1 = 40 the last, 7.5e-6 (a ψ off by 1e-3 is refuted with it).
#[test]
fn the_rate_step_follows_the_acceleration() {
    let mut case = hand_case();
    case.acceleration[0] = 40.0;
    let surface = Off {
        inner: LinearSurface::uniform(2.0).unwrap(),
        dv: 0.0,
        dpsi: 1e-3,
    };
    let c = check_case(&surface, &config(), &case).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceRate, "{c}");
    assert_eq!(c.input("h"), Some(&(1e-4 * 3.0 / 40.0).into()), "{c}");
}

/// s = e2 + φ(ζ), ζ̇ = 3, with φ(ζ) = ζ below ζ = 2 and 0 from there: on s = 0,
/// ė1 = −φ(ζ). One RK4 step of h = 1 from (e1, ζ) = (0.5, 0) meets φ at ζ = 0, 1.5, 1.5 and
/// 3, so e1(1) = 0.5 − (1.5 + 1.5)·2/6 = −0.5: e1 jumped over the origin and then stands
/// still (φ = 0), so only the sign change shows that it got there.
struct JumpsOver;

fn jump_phi(zeta: f64) -> f64 {
    if zeta < 2.0 { zeta } else { 0.0 }
}

impl SlidingSurface<f64, 1> for JumpsOver {
    type State = nalgebra::SVector<f64, 1>;
    fn evaluate(
        &self,
        zeta: &nalgebra::SVector<f64, 1>,
        ctx: &Context<f64, 1>,
    ) -> SurfaceValue<f64, 1> {
        let slope = if zeta[0] < 2.0 { 1.0 } else { 0.0 };
        SurfaceValue {
            s: nalgebra::SVector::from([ctx.error.e2[0] + jump_phi(zeta[0])]),
            gamma: nalgebra::SVector::from([1.0]),
            psi: nalgebra::SVector::from([3.0 * slope]),
            psi_over_gamma: nalgebra::SVector::from([3.0 * slope]),
        }
    }
    fn state_rate(
        &self,
        _: &nalgebra::SVector<f64, 1>,
        _: &Context<f64, 1>,
    ) -> nalgebra::SVector<f64, 1> {
        nalgebra::SVector::from([3.0])
    }
}

impl SurfaceGuarantee<1> for JumpsOver {
    fn sliding_velocity(&self, _: usize, _: f64, zeta: f64) -> f64 {
        -jump_phi(zeta)
    }
    fn sliding_state_rate(&self, _: usize, _: f64, _: f64) -> f64 {
        3.0
    }
    fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
        Some(1.0)
    }
}

#[test]
fn a_jump_over_the_origin_is_an_arrival() {
    let config = SurfaceCheckConfig {
        steps: 1,
        ..config()
    };
    let (result, report) = check_case(&JumpsOver, &config, &hand_case());
    result.unwrap();
    // Arrived at t = 1 = T: the slack is T(1 + 1e-3) − 1.
    let slack = report.tally(Property::SurfaceOriginTime).unwrap().min_slack;
    assert!((slack - 1e-3).abs() < 1e-15, "{slack}");
}

/// s = e2 + k·e1² (k = 1000): Γ = 1, ψ = 2k·e1·e2 (claimed 0.1 too large, so the rate check
/// reports its central difference). Along e1(t) = e1 + e2t + ½ë1t², e2(t) = e2 + ë1t the
/// difference (s(h) − s(−h))/2h is exactly ë1 + 2k·e2·(e1 + ½ë1h²): at e1 = 0.5, e2 = 3,
/// ë1 = 4 and h = 1e-4/6 it exceeds ṡ = ë1 + 2k·e1·e2 = 3004 by k·e2·ë1·h² ≈ 3.3e-6, which
/// the reported value shows to 1e-7.
#[test]
fn the_central_difference_follows_the_second_order_motion() {
    struct Curved;
    impl SlidingSurface<f64, 1> for Curved {
        type State = ();
        fn evaluate(&self, _: &(), ctx: &Context<f64, 1>) -> SurfaceValue<f64, 1> {
            let (e1, e2) = (ctx.error.e1[0], ctx.error.e2[0]);
            let psi = 2000.0 * e1 * e2 + 0.1;
            SurfaceValue {
                s: nalgebra::SVector::from([e2 + 1000.0 * e1 * e1]),
                gamma: nalgebra::SVector::from([1.0]),
                psi: nalgebra::SVector::from([psi]),
                psi_over_gamma: nalgebra::SVector::from([psi]),
            }
        }
    }
    impl SurfaceGuarantee<1> for Curved {
        fn sliding_velocity(&self, _: usize, e1: f64, _: f64) -> f64 {
            -1000.0 * e1 * e1
        }
        fn origin_time(&self, _: usize, _: f64) -> Option<f64> {
            None
        }
    }
    let c = check_case(&Curved, &config(), &hand_case()).0.unwrap_err();
    assert_eq!(c.property, Property::SurfaceRate, "{c}");
    let h = 1e-4 * 0.5 / 3.0;
    let exact = 4.0 + 2000.0 * 3.0 * (0.5 + 0.5 * 4.0 * h * h);
    let Some(&slidemode::verify::Value::Scalar(measured)) = c.input("Δs/Δt (central difference)")
    else {
        panic!("no central difference: {c}");
    };
    assert!((measured - exact).abs() < 1e-7, "{measured} vs {exact}");
}
