//! The observers' convergence claims (`ConvergenceGuarantee`): the crate's observers pass,
//! and observers that claim more than they do are rejected with the right counterexample.

mod strategy_spans;

use nalgebra::{SMatrix, SVector, Vector2};
use slidemode::context::{AppliedControl, Context};
use slidemode::observers::NonlinearDisturbanceObserverParams;
use slidemode::observers::{
    AnyObserver, DisturbanceObserver, ExtendedStateObserver, FiniteTimeDisturbanceObserver,
    HighGainObserver, HighGainObserverParams, HighGainStart, LevantDifferentiator,
    LevantDifferentiatorParams, NonlinearDisturbanceObserver, NullObserver, Observer,
};
use slidemode::plants::TwoLinkArm;
use slidemode::scenario::PaperScenario;
use slidemode::verify::{
    ChenCheckConfig, ChenGuarantee, ConvergenceCheckConfig, ConvergenceClaim, ConvergenceGuarantee,
    Property, Report, check_chen_convergence, check_observer_convergence,
};
use strategy_spans::{joints, sample, spans};

fn passes<O: ConvergenceGuarantee<f64, 2>>(o: &O, config: &ConvergenceCheckConfig) -> Report {
    let report = check_observer_convergence(o, config).unwrap_or_else(|e| panic!("{e}"));
    println!("{report}");
    report
}

fn evaluated(report: &Report, p: Property) {
    assert!(
        report.tally(p).is_some_and(|t| t.evaluations > 0),
        "{p} never evaluated"
    );
}

#[test]
fn lemma2_observer_and_chen_ndo_meet_their_linear_claims() {
    let cfg = ConvergenceCheckConfig::default();
    let r = passes(
        &DisturbanceObserver::<f64, 2>::new(Vector2::new(40.0, 5.0)).unwrap(),
        &cfg,
    );
    evaluated(&r, Property::ObserverLinearErrorDynamics);
    evaluated(&r, Property::ObserverExponentialEnvelope);
    let r = passes(
        &NonlinearDisturbanceObserver::<f64, 2>::uniform(40.0).unwrap(),
        &cfg,
    );
    evaluated(&r, Property::ObserverLinearErrorDynamics);
    passes(&NullObserver, &cfg);
}

#[test]
fn eso_error_is_the_triple_pole_response() {
    let cfg = ConvergenceCheckConfig::default();
    for w in [Vector2::new(50.0, 50.0), Vector2::new(5.0, 120.0)] {
        let eso = ExtendedStateObserver::new(slidemode::observers::ExtendedStateObserverParams {
            bandwidth: w,
        })
        .unwrap();
        let r = passes(&eso, &cfg);
        evaluated(&r, Property::ObserverLinearErrorDynamics);
        evaluated(&r, Property::ObserverExponentialEnvelope);
    }
}

#[test]
fn high_gain_observer_meets_its_claim_with_and_without_saturation() {
    let cfg = ConvergenceCheckConfig::default();
    let r = passes(&HighGainObserver::binomial(0.02).unwrap(), &cfg);
    evaluated(&r, Property::ObserverExponentialEnvelope);
    for saturation in [None, Some(15.0)] {
        let hgo = HighGainObserver::new(HighGainObserverParams {
            alpha: [6.0, 11.0, 6.0], // (s + 1)(s + 2)(s + 3)
            epsilon: 0.05,
            saturation,
            start: HighGainStart::Measured,
        })
        .unwrap();
        passes(&hgo, &cfg);
    }
}

#[test]
fn levant_differentiators_and_the_ftdo_converge_in_finite_time() {
    let cfg = ConvergenceCheckConfig::default();
    let l = Vector2::new(50.0, 20.0);
    for o in [
        AnyObserver::Levant(
            LevantDifferentiator::new(LevantDifferentiatorParams::first_order(l)).unwrap(),
        ),
        AnyObserver::Levant(
            LevantDifferentiator::new(LevantDifferentiatorParams::second_order(l)).unwrap(),
        ),
        AnyObserver::FiniteTime(FiniteTimeDisturbanceObserver::from_rate_bound(l).unwrap()),
    ] {
        let r = passes(&o, &cfg);
        evaluated(&r, Property::ObserverFiniteTimeExactness);
    }
}

/// An observer with another's claim: the claim under test is `claim`.
struct Claims<O>(O, ConvergenceClaim<2>);

impl<O: Observer<f64, 2>> Observer<f64, 2> for Claims<O> {
    type State = O::State;
    fn initial_state(&self, ctx: &Context<f64, 2>) -> O::State {
        self.0.initial_state(ctx)
    }
    fn estimate(&self, z: &O::State, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.estimate(z, ctx)
    }
    fn state_rate(
        &self,
        z: &O::State,
        ctx: &Context<f64, 2>,
        a: &AppliedControl<f64, 2>,
    ) -> O::State {
        self.0.state_rate(z, ctx, a)
    }
}

impl<O: Observer<f64, 2>> ConvergenceGuarantee<f64, 2> for Claims<O> {
    fn convergence(&self) -> ConvergenceClaim<2> {
        self.1
    }
}

#[test]
fn an_eso_claiming_twice_its_bandwidth_is_rejected() {
    let eso = ExtendedStateObserver::<f64, 2>::uniform(50.0).unwrap();
    let w = 100.0;
    let claim = ConvergenceClaim::Linear {
        order: 3,
        coefficients: SMatrix::from_fn(|_, k| [3.0 * w, 3.0 * w * w, w * w * w][k]),
        envelope: Some((SVector::repeat(w), 3)),
        saturation: None,
    };
    let err = check_observer_convergence(&Claims(eso, claim), &ConvergenceCheckConfig::default())
        .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::ObserverLinearErrorDynamics);
    assert!(c.measured.1 > c.bound);
    // The counterexample names the claimed coefficients (3ω, 3ω², ω³) with ω = 100.
    assert_eq!(
        c.input("c").map(|v| v.to_string()),
        Some("[300.000000, 3.000000e4, 1.000000e6]".into())
    );
}

#[test]
fn a_differentiator_claiming_a_larger_lipschitz_bound_is_rejected() {
    // Gains designed for L = 2, claimed for L = 50: |Ḟ| up to 50 breaks the sliding mode.
    let red = LevantDifferentiator::<f64, 2>::new(LevantDifferentiatorParams::first_order(
        Vector2::repeat(2.0),
    ))
    .unwrap();
    let claim = ConvergenceClaim::FiniteTime {
        order: 1,
        lipschitz: Vector2::repeat(50.0),
        settling: Vector2::repeat(slidemode::verify::LEVANT_SETTLING[0]),
    };
    let err = check_observer_convergence(&Claims(red, claim), &ConvergenceCheckConfig::default())
        .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::ObserverFiniteTimeExactness);
    assert!(c.measured.1 > c.bound);
    assert!(c.input("T").is_some() && c.input("L").is_some() && c.input("t").is_some());
}

#[test]
fn an_overclaimed_settling_time_is_rejected() {
    let ftdo =
        FiniteTimeDisturbanceObserver::<f64, 2>::from_rate_bound(Vector2::repeat(20.0)).unwrap();
    let claim = ConvergenceClaim::FiniteTime {
        order: 1,
        lipschitz: Vector2::repeat(20.0),
        settling: Vector2::repeat(0.01),
    };
    let err = check_observer_convergence(&Claims(ftdo, claim), &ConvergenceCheckConfig::default())
        .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::ObserverFiniteTimeExactness);
}

/// The smallest settling constant T̄ (to 5 %) with which `o`'s finite-time claim passes:
/// how `LEVANT_SETTLING` and `FTDO_SETTLING` were measured.
fn smallest_settling<O: Observer<f64, 2> + Copy>(o: O, order: usize, l: SVector<f64, 2>) -> f64 {
    let cfg = ConvergenceCheckConfig {
        cases: 128,
        ..Default::default()
    };
    let passes = |t_bar: f64| {
        let claim = ConvergenceClaim::FiniteTime {
            order,
            lipschitz: l,
            settling: SVector::repeat(t_bar),
        };
        check_observer_convergence(&Claims(o, claim), &cfg).is_ok()
    };
    let (mut lo, mut hi) = (0.0, 64.0);
    assert!(passes(hi));
    while hi - lo > 0.05 * hi {
        let mid = 0.5 * (lo + hi);
        if passes(mid) { hi = mid } else { lo = mid }
    }
    hi
}

#[test]
#[ignore = "calibration: cargo test --test verify_observers calibrate -- --ignored --nocapture"]
fn calibrate_settling_constants() {
    let l = Vector2::new(50.0, 20.0);
    let red1 = LevantDifferentiator::new(LevantDifferentiatorParams::first_order(l)).unwrap();
    let red2 = LevantDifferentiator::new(LevantDifferentiatorParams::second_order(l)).unwrap();
    let ftdo = FiniteTimeDisturbanceObserver::from_rate_bound(l).unwrap();
    println!(
        "L = {l:?}: T̄ Levant n=1 {:.3}, n=2 {:.3}, FTDO {:.3}",
        smallest_settling(red1, 1, l),
        smallest_settling(red2, 2, l),
        smallest_settling(ftdo, 1, l)
    );
}

/// Chen's NDO with a claimed design gain (its own or a wrong one).
struct ChenClaims(NonlinearDisturbanceObserver<f64, 2>, SVector<f64, 2>);

impl Observer<f64, 2> for ChenClaims {
    type State = SVector<f64, 2>;
    fn initial_state(&self, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.initial_state(ctx)
    }
    fn estimate(&self, z: &SVector<f64, 2>, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.estimate(z, ctx)
    }
    fn state_rate(
        &self,
        z: &SVector<f64, 2>,
        ctx: &Context<f64, 2>,
        a: &AppliedControl<f64, 2>,
    ) -> SVector<f64, 2> {
        self.0.state_rate(z, ctx, a)
    }
}

impl ChenGuarantee<2> for ChenClaims {
    fn design_gain(&self) -> SVector<f64, 2> {
        self.1
    }
}

fn paper_arm() -> TwoLinkArm<f64> {
    TwoLinkArm::new(PaperScenario::<f64>::paper().arm).unwrap()
}

#[test]
fn chen_lyapunov_identity_holds_along_the_papers_arm() {
    for c in [Vector2::new(20.0, 20.0), Vector2::new(5.0, 80.0)] {
        let ndo = NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
            c,
            initial_estimate: Vector2::zeros(),
        })
        .unwrap();
        let r = check_chen_convergence(&ndo, &paper_arm(), &ChenCheckConfig::default())
            .unwrap_or_else(|e| panic!("{e}"));
        println!("{r}");
        // Every step of h = 1 ms over the 2 s horizon, on every case.
        let tally = r.tally(Property::ChenLyapunovDecrease).unwrap();
        assert_eq!(tally.evaluations, u64::from(r.cases) * 2000, "{tally:?}");
    }
}

#[test]
fn chen_ndo_converges_exponentially_for_a_constant_disturbance() {
    // At rest (q̇ = 0, so Ṁ0 = 0 and Chen's condition holds with Γ = 2X): V̇ = −(2/c)|d̃|²
    // ≤ −(2/c)·c²/λmax(M0)·V, so V(t) ≤ V(0)e^{−2ct/λmax(M0)}; the simulated d̃ obeys it.
    let c = 20.0;
    let ndo = NonlinearDisturbanceObserver::<f64, 2>::uniform(c).unwrap();
    let arm = paper_arm();
    let q = Vector2::new(0.3, -0.4);
    let xd = slidemode::state::DesiredState {
        q,
        qd: Vector2::zeros(),
        qdd: Vector2::zeros(),
    };
    let x = slidemode::state::JointState::new(q, Vector2::zeros());
    let ctx = Context::new(&arm, 0.0, &x, &xd);
    let d = Vector2::new(5.0, -3.0);
    let u = ctx.bias - d; // M0q̈ + b0 = u + d with q̈ = 0
    let applied = AppliedControl {
        u,
        nominal_acceleration: ctx.mass.cholesky().unwrap().solve(&(u - ctx.bias)),
    };
    let lambda_max = ctx.mass.symmetric_eigenvalues().max();
    let v_of = |z: &SVector<f64, 2>| {
        let dt = d - ctx.mass * ndo.estimate(z, &ctx);
        (dt.transpose() * ctx.mass * dt)[0] / (c * c)
    };
    let mut z = ndo.initial_state(&ctx);
    let v0 = v_of(&z);
    let h = 1e-4;
    for k in 1..=20_000 {
        let f = |z: &SVector<f64, 2>| ndo.state_rate(z, &ctx, &applied);
        let k1 = f(&z);
        let k2 = f(&(z + k1 * h / 2.0));
        let k3 = f(&(z + k2 * h / 2.0));
        let k4 = f(&(z + k3 * h));
        z += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * h / 6.0;
        let t = k as f64 * h;
        assert!(
            v_of(&z) <= v0 * (-2.0 * c * t / lambda_max).exp() * (1.0 + 1e-9) + 1e-18,
            "t = {t}"
        );
    }
    // λmax(M0) = 7.43 here: the bound at t = 2 s is e^{−80/7.43}·V(0) = 2.1e-5·V(0).
    assert!(lambda_max < 8.0, "λmax = {lambda_max}");
    assert!(v_of(&z) < 1e-4 * v0);
}

#[test]
fn a_wrong_chen_design_gain_is_rejected() {
    let ndo = NonlinearDisturbanceObserver::<f64, 2>::uniform(20.0).unwrap();
    let err = check_chen_convergence(
        &ChenClaims(ndo, Vector2::repeat(40.0)),
        &paper_arm(),
        &ChenCheckConfig::default(),
    )
    .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::ChenLyapunovDecrease);
    assert_eq!(
        c.input("c").map(|v| v.to_string()),
        Some("[40.000000, 40.000000]".into())
    );
}

#[test]
fn a_position_only_high_gain_observer_breaks_the_measured_start_claim() {
    // Started without q̇(0), e2(0) = q̇(0): the error is no longer (0, 0, F̃(0)) and σ̂
    // peaks; the claim (stated for the measured start) is rejected.
    let hgo = HighGainObserver::new(HighGainObserverParams {
        alpha: [3.0, 3.0, 1.0],
        epsilon: 0.02,
        saturation: None,
        start: HighGainStart::PositionOnly,
    })
    .unwrap();
    let err =
        check_observer_convergence::<_, 2>(&hgo, &ConvergenceCheckConfig::default()).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert!(matches!(
        c.property,
        Property::ObserverLinearErrorDynamics | Property::ObserverExponentialEnvelope
    ));
    assert!(c.measured.1 > c.bound);
}

/// The cases check_chen_convergence draws span the configured ranges, both signs:
/// d ∈ ±disturbance, q0 ∈ [−π, π], A ∈ ±amplitude, ω ∈ [0, omega], φ ∈ [0, 2π).
#[test]
fn the_chen_cases_span_their_ranges() {
    use std::f64::consts::{PI, TAU};
    let config = ChenCheckConfig::default();
    let cases = sample(&slidemode::verify::chen_case::<2>(&config), 300);
    let (d, a) = (config.disturbance, config.amplitude);
    spans("d", joints(&cases, |c| c.disturbance), -d, d);
    spans("q0", joints(&cases, |c| c.q0), -PI, PI);
    spans("A", joints(&cases, |c| c.amplitude), -a, a);
    spans("ω", joints(&cases, |c| c.omega), 0.0, config.omega);
    spans("φ", joints(&cases, |c| c.phase), 0.0, TAU);
}

/// Chen's NDO, recording each (t, x, q̈_d, u, a, M0, b0) its state rate is evaluated at.
type Seen = (
    f64,
    Vector2<f64>,
    Vector2<f64>,
    Vector2<f64>,
    Vector2<f64>,
    Vector2<f64>,
    SMatrix<f64, 2, 2>,
    Vector2<f64>,
);
struct Watched(ChenClaims, std::sync::Mutex<Vec<Seen>>);

impl Observer<f64, 2> for Watched {
    type State = SVector<f64, 2>;
    fn initial_state(&self, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.initial_state(ctx)
    }
    fn estimate(&self, z: &SVector<f64, 2>, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        self.0.estimate(z, ctx)
    }
    fn state_rate(
        &self,
        z: &SVector<f64, 2>,
        ctx: &Context<f64, 2>,
        a: &AppliedControl<f64, 2>,
    ) -> SVector<f64, 2> {
        let seen = (
            ctx.t,
            ctx.x.q,
            ctx.x.qd,
            ctx.xd.qdd,
            a.u,
            a.nominal_acceleration,
            ctx.mass,
            ctx.bias,
        );
        self.1.lock().unwrap().push(seen);
        self.0.state_rate(z, ctx, a)
    }
}

impl ChenGuarantee<2> for Watched {
    fn design_gain(&self) -> SVector<f64, 2> {
        self.0.design_gain()
    }
}

/// A case's prescribed motion is q = q0 + A sin(ωt + φ) with its exact q̇ and q̈, and the
/// observer sees the torque u = M0q̈ + b0 − d and the nominal acceleration
/// M0⁻¹(u − b0) = q̈ − M0⁻¹d, at every time its state rate is evaluated.
#[test]
fn the_chen_case_motion_and_torque_by_hand() {
    let c = Vector2::new(20.0, 20.0);
    let ndo = NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
        c,
        initial_estimate: Vector2::zeros(),
    })
    .unwrap();
    let observer = Watched(ChenClaims(ndo, c), Default::default());
    let case = slidemode::verify::ChenCase {
        disturbance: Vector2::new(3.0, -1.5),
        q0: Vector2::new(0.4, -0.9),
        amplitude: Vector2::new(0.6, -0.3),
        omega: Vector2::new(2.0, 5.0),
        phase: Vector2::new(0.7, 2.1),
    };
    let config = ChenCheckConfig {
        horizon: 0.5,
        ..Default::default()
    };
    slidemode::verify::check_chen_case(
        &observer,
        &paper_arm(),
        &config,
        &case,
        &mut Report::default(),
    )
    .unwrap_or_else(|c| panic!("{c}"));
    let seen = observer.1.into_inner().unwrap();
    assert!(seen.len() >= 4, "{} evaluations", seen.len());
    for (t, q, qd, qdd, u, a, m, b) in seen {
        let arg = case.omega * t + case.phase;
        let sin = arg.map(f64::sin);
        let want_q = case.q0 + case.amplitude.component_mul(&sin);
        let want_qd = case
            .amplitude
            .component_mul(&case.omega)
            .component_mul(&arg.map(f64::cos));
        let want_qdd = -case
            .amplitude
            .component_mul(&case.omega)
            .component_mul(&case.omega)
            .component_mul(&sin);
        assert!(
            (q - want_q).amax() < 1e-14,
            "t = {t}: q = {q}, want {want_q}"
        );
        assert!(
            (qd - want_qd).amax() < 1e-13,
            "t = {t}: q̇ = {qd}, want {want_qd}"
        );
        assert!(
            (qdd - want_qdd).amax() < 1e-12,
            "t = {t}: q̈ = {qdd}, want {want_qdd}"
        );
        assert!(
            (u - (m * qdd + b - case.disturbance)).amax() < 1e-12,
            "t = {t}: u = {u}"
        );
        let want_a = qdd - m.try_inverse().unwrap() * case.disturbance;
        assert!(
            (a - want_a).amax() < 1e-12,
            "t = {t}: a = {a}, want {want_a}"
        );
    }
}

/// Estimates d̂ = 0 whatever it sees, claiming Chen's design gain c.
struct Blind(Vector2<f64>);

impl Observer<f64, 2> for Blind {
    type State = SVector<f64, 2>;
    fn initial_state(&self, _: &Context<f64, 2>) -> SVector<f64, 2> {
        SVector::zeros()
    }
    fn estimate(&self, _: &SVector<f64, 2>, _: &Context<f64, 2>) -> SVector<f64, 2> {
        SVector::zeros()
    }
    fn state_rate(
        &self,
        _: &SVector<f64, 2>,
        _: &Context<f64, 2>,
        _: &AppliedControl<f64, 2>,
    ) -> SVector<f64, 2> {
        SVector::zeros()
    }
}

impl ChenGuarantee<2> for Blind {
    fn design_gain(&self) -> SVector<f64, 2> {
        self.0
    }
}

/// At rest (A = 0: M0 constant, Ṁ0 = 0) an observer that never moves keeps d̃ = d, so V
/// does not change while Chen's identity claims ΔV = −h·w, w = d̃ᵀ(2X)d̃ = 2Σdᵢ²/cᵢ: the
/// first step is refuted with |ΔV − claim| = h·w against 1e-5·(V + 2h·w) + 1e-12, and
/// that step's slack recorded.
#[test]
fn chen_identity_tolerance_and_slack_by_hand() {
    use slidemode::model::RobotModel;
    let c = Vector2::new(20.0, 5.0);
    let d = Vector2::new(3.0, -1.5);
    let case = slidemode::verify::ChenCase {
        disturbance: d,
        q0: Vector2::new(0.4, -0.9),
        amplitude: Vector2::zeros(),
        omega: Vector2::new(2.0, 5.0),
        phase: Vector2::new(0.7, 2.1),
    };
    let config = ChenCheckConfig::default();
    let mut report = Report::default();
    let arm = paper_arm();
    let err = slidemode::verify::check_chen_case(&Blind(c), &arm, &config, &case, &mut report)
        .unwrap_err();
    assert_eq!(err.property, Property::ChenLyapunovDecrease, "{err}");
    let h = config.step;
    let m = arm.mass_matrix(&case.q0);
    let x = SMatrix::<f64, 2, 2>::from_diagonal(&c.map(|ci| 1.0 / ci));
    let v = (d.transpose() * x * m * x * d)[0];
    let w = 2.0 * (d[0] * d[0] / c[0] + d[1] * d[1] / c[1]);
    let tol = 1e-5 * (v + 2.0 * h * w) + 1e-12;
    assert!(
        (err.measured.1 - h * w).abs() < 1e-15,
        "{err}: h·w = {}",
        h * w
    );
    assert!((err.bound - tol).abs() < 1e-15, "{err}: tol = {tol}");
    let scalar = |name: &str| match err.input(name) {
        Some(slidemode::verify::Value::Scalar(x)) => *x,
        other => panic!("{name}: {other:?}"),
    };
    assert_eq!(scalar("t"), h);
    assert!((scalar("V(t)") - v).abs() < 1e-14, "{err}");
    assert!((scalar("claimed ΔV") + h * w).abs() < 1e-15, "{err}");
    let tally = report.tally(Property::ChenLyapunovDecrease).unwrap();
    assert_eq!(tally.evaluations, 1);
    assert!((tally.min_slack - (tol - h * w)).abs() < 1e-15, "{tally:?}");
}

/// Each observer's stated claim by hand: its order m, c_1 … c_m in the first m columns
/// and 0 in the others, its envelope and its saturation.
#[test]
fn each_observer_states_its_claim_by_hand() {
    type Claim = ConvergenceClaim<2>;
    let linear = |order, rows: [[f64; 3]; 2], envelope, saturation| Claim::Linear {
        order,
        coefficients: SMatrix::from_fn(|i, k| rows[i][k]),
        envelope,
        saturation,
    };
    let claim = |o: &dyn ConvergenceGuarantee<f64, 2, State = SVector<f64, 2>>| o.convergence();
    assert_eq!(
        ConvergenceGuarantee::<f64, 2>::convergence(&NullObserver),
        linear(0, [[0.0; 3]; 2], None, None)
    );
    let k = Vector2::new(5.0, 40.0);
    assert_eq!(
        claim(&DisturbanceObserver::new(k).unwrap()),
        linear(1, [[5.0, 0.0, 0.0], [40.0, 0.0, 0.0]], Some((k, 1)), None)
    );
    let c = Vector2::new(20.0, 5.0);
    let ndo = NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
        c,
        initial_estimate: Vector2::zeros(),
    })
    .unwrap();
    assert_eq!(
        claim(&ndo),
        linear(1, [[20.0, 0.0, 0.0], [5.0, 0.0, 0.0]], Some((c, 1)), None)
    );
    // Gao's c = (3ω0, 3ω0², ω0³) at ω0 = (2, 3).
    let w = Vector2::new(2.0, 3.0);
    let eso = ExtendedStateObserver::new(slidemode::observers::ExtendedStateObserverParams {
        bandwidth: w,
    })
    .unwrap();
    assert_eq!(
        ConvergenceGuarantee::<f64, 2>::convergence(&eso),
        linear(3, [[6.0, 12.0, 8.0], [9.0, 27.0, 27.0]], Some((w, 3)), None)
    );
    // Freidovich & Khalil's αₖ/εᵏ at ε = 1/2; the triple-pole envelope only for α = (3, 3, 1).
    for (alpha, envelope) in [
        ([3.0, 3.0, 1.0], Some((Vector2::repeat(2.0), 3))),
        ([6.0, 11.0, 6.0], None),
    ] {
        let hgo = HighGainObserver::new(HighGainObserverParams {
            alpha,
            epsilon: 0.5,
            saturation: Some(7.0),
            start: HighGainStart::Measured,
        })
        .unwrap();
        let row = [alpha[0] * 2.0, alpha[1] * 4.0, alpha[2] * 8.0];
        assert_eq!(
            ConvergenceGuarantee::<f64, 2>::convergence(&hgo),
            linear(3, [row, row], envelope, Some(7.0))
        );
    }
}

/// The cases follow the configuration: with F ≡ 0 (offset = amplitude = 0) an observer
/// that never estimates (F̂ = 0) meets Lemma 2's claim for any rate, and with the default
/// offsets it does not.
#[test]
fn the_sampled_disturbance_follows_the_configuration() {
    let k = Vector2::repeat(40.0);
    let claim = ConvergenceClaim::Linear {
        order: 1,
        coefficients: SMatrix::from_fn(|_, col| if col == 0 { 40.0 } else { 0.0 }),
        envelope: Some((k, 1)),
        saturation: None,
    };
    let quiet = ConvergenceCheckConfig {
        cases: 8,
        offset: 0.0,
        amplitude: 0.0,
        ..ConvergenceCheckConfig::default()
    };
    passes(&Claims(NullObserver, claim), &quiet);
    let loud = ConvergenceCheckConfig {
        cases: 8,
        ..ConvergenceCheckConfig::default()
    };
    check_observer_convergence(&Claims(NullObserver, claim), &loud).expect_err("F̂ = 0 ≠ F");
}

/// A claimed pole at 0 (c_1 = 0: an infinite horizon) or near it (c_1 = 1e-12: 5·10¹² s)
/// is refused before the run with its step count, T/h at h = 0.01/max(1, c^{1/k}, ω, ν),
/// rather than simulated for ever — as it was for a DO of gain 1e-12, whose claim is
/// true and so never refuted along the way.
#[test]
fn a_claimed_pole_near_zero_is_refused_not_simulated() {
    let case = slidemode::verify::ObserverCase {
        offset: Vector2::new(1.0, -2.0),
        amplitude: Vector2::zeros(),
        omega: Vector2::new(2.0, 3.0),
        phase: Vector2::zeros(),
        initial: slidemode::state::JointState::new(Vector2::zeros(), Vector2::zeros()),
        nominal_amplitude: Vector2::zeros(),
        nominal_omega: Vector2::new(0.5, 0.25),
    };
    let config = ConvergenceCheckConfig::default();
    // First a claim just over the budget (c_1 = 7.5e-5: 1500/c_1 = 2·10⁷ steps), whose run
    // would end in seconds: a budget that failed to refuse fails there, before the cases
    // after it, which without a budget would run for ever.
    let steps_at = |c1: f64| (5.0 / c1 / (0.01 / 3.0)).ceil();
    for (c1, steps) in [
        (7.5e-5, steps_at(7.5e-5)),
        (0.0, f64::INFINITY),
        (1e-12, steps_at(1e-12)),
    ] {
        let claim = ConvergenceClaim::Linear {
            order: 1,
            coefficients: SMatrix::from_fn(|_, k| if k == 0 { c1 } else { 0.0 }),
            envelope: None,
            saturation: None,
        };
        let observer = Claims(DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap(), claim);
        let c = slidemode::verify::check_convergence_case(
            &observer,
            &config,
            &case,
            &mut Report::default(),
        )
        .unwrap_err();
        assert_eq!(c.property, Property::Harness, "{c}");
        assert_eq!(c.measured.1, steps, "c1 = {c1}: {c}");
        assert_eq!(c.bound, slidemode::verify::MAX_OBSERVER_STEPS);
    }
    assert!((steps_at(7.5e-5) - 2e7).abs() <= 1.0);
    let slow = DisturbanceObserver::<f64, 2>::uniform(1e-12).unwrap();
    let c =
        slidemode::verify::check_convergence_case(&slow, &config, &case, &mut Report::default())
            .unwrap_err();
    assert_eq!(c.property, Property::Harness, "{c}");
}

/// A linear claim runs over T = `horizon`/min c_m^{1/m} at h = min(0.01/max(1, c_k^{1/k},
/// ω, ν), T/100), checking each joint at every step: Lemma 2's DO of gain 40 over
/// 5/40 s at h = 0.01/40, 500 steps.
#[test]
fn the_linear_claims_horizon_and_step_by_hand() {
    let case = slidemode::verify::ObserverCase {
        offset: Vector2::new(1.0, -2.0),
        amplitude: Vector2::new(0.5, 0.0),
        omega: Vector2::new(2.0, 3.0),
        phase: Vector2::zeros(),
        initial: slidemode::state::JointState::new(Vector2::zeros(), Vector2::zeros()),
        nominal_amplitude: Vector2::new(1.0, 2.0),
        nominal_omega: Vector2::new(0.5, 0.25),
    };
    let mut report = Report::default();
    let config = ConvergenceCheckConfig::default();
    let dobs = DisturbanceObserver::<f64, 2>::uniform(40.0).unwrap();
    slidemode::verify::check_convergence_case(&dobs, &config, &case, &mut report)
        .unwrap_or_else(|c| panic!("{c}"));
    let steps = (5.0f64 / 40.0 / (0.01 / 40.0)).ceil() as u64;
    assert_eq!(steps, 500);
    let tally = report.tally(Property::ObserverLinearErrorDynamics).unwrap();
    assert_eq!(tally.evaluations, 2 * steps);
    // A horizon of 0.01 time constants: T/100 = 2.5e-6 s is the smaller step, 100 steps.
    let short = ConvergenceCheckConfig {
        horizon: 0.01,
        ..config
    };
    let mut report = Report::default();
    slidemode::verify::check_convergence_case(&dobs, &short, &case, &mut report)
        .unwrap_or_else(|c| panic!("{c}"));
    let tally = report.tally(Property::ObserverLinearErrorDynamics).unwrap();
    assert_eq!(tally.evaluations, 2 * 100);
}

/// The claimed error starts from F̃(0) = F(0) − F̂(0): Chen's NDO started from an estimate
/// d̂(0) ≠ 0 meets its claim (m = 1, c_1 = c) only from that difference.
#[test]
fn the_claimed_error_starts_from_the_initial_estimate() {
    let case = slidemode::verify::ObserverCase {
        offset: Vector2::new(1.0, -2.0),
        amplitude: Vector2::new(0.5, 0.0),
        omega: Vector2::new(2.0, 3.0),
        phase: Vector2::zeros(),
        initial: slidemode::state::JointState::new(Vector2::zeros(), Vector2::zeros()),
        nominal_amplitude: Vector2::new(1.0, 2.0),
        nominal_omega: Vector2::new(0.5, 0.25),
    };
    let ndo = NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
        c: Vector2::new(20.0, 5.0),
        initial_estimate: Vector2::new(4.0, 3.0),
    })
    .unwrap();
    let mut report = Report::default();
    slidemode::verify::check_convergence_case(
        &ndo,
        &ConvergenceCheckConfig::default(),
        &case,
        &mut report,
    )
    .unwrap_or_else(|c| panic!("{c}"));
    assert!(
        report
            .tally(Property::ObserverLinearErrorDynamics)
            .unwrap()
            .evaluations
            > 0
    );
}

// ---------------------------------------------------------------------------------
// The convergence checks' tolerances, envelopes and settling times by hand, on an
// observer whose estimate is a script F̂(t) (its state, constant, only sets ‖z‖∞).
// ---------------------------------------------------------------------------------

#[derive(Clone, Copy)]
struct Scripted {
    z: f64,
    script: fn(f64) -> Vector2<f64>,
}

impl Observer<f64, 2> for Scripted {
    type State = Vector2<f64>;
    fn initial_state(&self, _: &Context<f64, 2>) -> Vector2<f64> {
        Vector2::repeat(self.z)
    }
    fn estimate(&self, _: &Vector2<f64>, ctx: &Context<f64, 2>) -> Vector2<f64> {
        (self.script)(ctx.t)
    }
    fn state_rate(
        &self,
        _: &Vector2<f64>,
        _: &Context<f64, 2>,
        _: &AppliedControl<f64, 2>,
    ) -> Vector2<f64> {
        Vector2::zeros()
    }
}

/// F = (1, −0.5 + A sin 2t) with A = (0, `a1`), from rest, told a = (sin 0.5t, 2 sin 0.25t).
fn scripted_case(a1: f64) -> slidemode::verify::ObserverCase<2> {
    slidemode::verify::ObserverCase {
        offset: Vector2::new(1.0, -0.5),
        amplitude: Vector2::new(0.0, a1),
        omega: Vector2::new(2.0, 2.0),
        phase: Vector2::zeros(),
        initial: slidemode::state::JointState::new(Vector2::zeros(), Vector2::zeros()),
        nominal_amplitude: Vector2::new(1.0, 2.0),
        nominal_omega: Vector2::new(0.5, 0.25),
    }
}

fn check_scripted(
    observer: Scripted,
    claim: ConvergenceClaim<2>,
    case: &slidemode::verify::ObserverCase<2>,
) -> (Result<(), slidemode::verify::Counterexample>, Report) {
    let mut report = Report::default();
    let result = slidemode::verify::check_convergence_case(
        &Claims(observer, claim),
        &ConvergenceCheckConfig::default(),
        case,
        &mut report,
    );
    (result, report)
}

/// m = 0 claims F̂ = 0. A script F̂ = (d·t, 0) misses it by d·t, allowed
/// 1e-7·(1 + ‖z‖∞ + |Fᵢ| + |F̃ᵢ(0)|) = 1e-7·(1 + 4 + 1 + 1) = 7e-7 on joint 0 at every
/// step of h = 0.01/max(1, ω, ν) = 0.005 s over T = 5 s: d = 3.5e-7/5 leaves the slack
/// 3.5e-7 at the last step; d = 2.8e-7 is refuted once d·t > 7e-7, at t ≈ 2.5 s.
#[test]
fn the_linear_claims_tolerance_and_slack_by_hand() {
    let claim = ConvergenceClaim::Linear {
        order: 0,
        coefficients: SMatrix::zeros(),
        envelope: None,
        saturation: None,
    };
    let case = scripted_case(0.0);
    let drifting = |script| Scripted { z: 4.0, script };
    let (result, report) = check_scripted(
        drifting(|t| Vector2::new(3.5e-7 / 5.0 * t, 0.0)),
        claim,
        &case,
    );
    result.unwrap();
    let tally = report.tally(Property::ObserverLinearErrorDynamics).unwrap();
    assert_eq!(tally.evaluations, 2 * 1000);
    let t_last = 1000.0 * 0.005;
    let expected = 7e-7 - 3.5e-7 / 5.0 * t_last;
    assert!((tally.min_slack - expected).abs() < 1e-18, "{tally:?}");
    let (result, _) = check_scripted(drifting(|t| Vector2::new(2.8e-7 * t, 0.0)), claim, &case);
    let c = result.unwrap_err();
    assert_eq!(c.property, Property::ObserverLinearErrorDynamics, "{c}");
    assert!((c.bound - 7e-7).abs() < 1e-21, "{c}");
    let Some(&slidemode::verify::Value::Scalar(t)) = c.input("t") else {
        panic!("no t: {c}");
    };
    assert!((2.5..2.5 + 0.005 + 1e-12).contains(&t), "{c}");
    assert!((c.measured.1 - 2.8e-7 * t).abs() < 1e-21, "{c}");
}

/// A constant F and a script F̂ = F − F̃(0)e^{−10t} with F̃(0) = (0.5, −1): the m = 1 claim
/// c = 10 holds, and its envelope |F̃(0)|e^{−λt}Σ_{k<μ}(λt)^k/k! with λ = 10: μ = 2 leaves
/// the slack |F̃ᵢ(0)|·λt·e^{−λt} + tol, smallest on joint 0 at the first step
/// (h = 0.01/10): 0.5·0.01·e^{−0.01} + 2.5e-7 (tol = 1e-7·(1 + |F| + |F̃(0)|)); μ = 1 is met
/// with the slack tol alone; λ = 10.1 is refuted at the first step.
#[test]
fn the_exponential_envelope_and_its_slack_by_hand() {
    let case = scripted_case(0.0);
    let script = |t: f64| Vector2::new(1.0, -0.5) - Vector2::new(0.5, -1.0) * (-10.0 * t).exp();
    let observer = Scripted { z: 0.0, script };
    let claim = |lambda: f64, mu: usize| ConvergenceClaim::Linear {
        order: 1,
        coefficients: SMatrix::from_fn(|_, k| if k == 0 { 10.0 } else { 0.0 }),
        envelope: Some((Vector2::repeat(lambda), mu)),
        saturation: None,
    };
    let (result, report) = check_scripted(observer, claim(10.0, 2), &case);
    result.unwrap();
    let tally = report.tally(Property::ObserverExponentialEnvelope).unwrap();
    let expected = 0.5 * 0.01 * (-0.01f64).exp() + 2.5e-7;
    assert!((tally.min_slack - expected).abs() < 1e-12, "{tally:?}");
    let (result, report) = check_scripted(observer, claim(10.0, 1), &case);
    result.unwrap();
    let tally = report.tally(Property::ObserverExponentialEnvelope).unwrap();
    assert!((tally.min_slack - 2.5e-7).abs() < 1e-15, "{tally:?}");
    let (result, _) = check_scripted(observer, claim(10.1, 1), &case);
    let c = result.unwrap_err();
    assert_eq!(c.property, Property::ObserverExponentialEnvelope, "{c}");
    assert_eq!(c.input("t"), Some(&0.001.into()), "{c}");
    assert!(
        (c.bound - 0.5 * (-10.1f64 * 0.001).exp()).abs() < 1e-15,
        "{c}"
    );
    assert!((c.measured.1 - 0.5 * (-0.01f64).exp()).abs() < 1e-15, "{c}");
}

/// A script exact from t = tsᵢ (F̂ = (0.25, 0) before): the finite-time claim holds iff
/// every claimed Tᵢ ≥ tsᵢ. n = 1, L = (2, 1.9): joint 1's amplitude is clipped to
/// 1.9·L/(1.9·2) = 0.95 (|Ḟ| ≤ L), and Tᵢ = T̄ᵢ|F̃ᵢ(0)|/Lᵢ = (0.75/2, 0.5/1.9) with
/// F̃(0) = F(0) − F̂(0) = (1 − 0.25, −0.5); after it, the band 4·Lᵢ·h + 1e-9(1 + |Fᵢ|)
/// (h = 1e-4), smallest on joint 1 where F crosses 0: 7.6e-4 + 1e-9. n = 2, L = (2, 8)
/// (no clip: 1.9·2² ≤ 8): Tᵢ = T̄ᵢ·max(√(|F̃ᵢ(0)|/Lᵢ), |Ḟᵢ(0)|/Lᵢ) = (√0.375,
/// max(0.25, 3.8/8)), band 4·Lᵢ·h² + …, smallest on joint 0: 8.2e-8. An overclaim (T̄
/// below tsᵢ/‖σ(0)‖) is refuted on that joint with the claimed T.
#[test]
fn the_finite_time_settling_and_band_by_hand() {
    let case = scripted_case(1.9);
    let claim = |order: usize, l: [f64; 2], settling: [f64; 2]| ConvergenceClaim::FiniteTime {
        order,
        lipschitz: Vector2::from(l),
        settling: Vector2::from(settling),
    };
    // F with joint 1's amplitude `a1`, and the script exact from `ts`.
    fn exact_from(t: f64, a1: f64, ts: [f64; 2]) -> Vector2<f64> {
        let f = Vector2::new(1.0, -0.5 + a1 * (2.0 * t).sin());
        let early = Vector2::new(0.25, 0.0);
        Vector2::from_fn(|i, _| if t >= ts[i] { f[i] } else { early[i] })
    }
    // n = 1: joint 0 settles 1e-4 off F, inside its band.
    fn first(t: f64) -> Vector2<f64> {
        exact_from(t, 0.95, [0.37, 0.26]) + Vector2::new(if t >= 0.37 { 1e-4 } else { 0.0 }, 0.0)
    }
    fn second(t: f64) -> Vector2<f64> {
        exact_from(t, 1.9, [0.61, 0.47])
    }
    let n1 = Scripted {
        z: 0.0,
        script: first,
    };
    let (result, report) = check_scripted(n1, claim(1, [2.0, 1.9], [1.0, 1.0]), &case);
    result.unwrap();
    let tally = report.tally(Property::ObserverFiniteTimeExactness).unwrap();
    // Joint 0's band less its 1e-4 offset is the smallest slack (joint 1's is 7.6e-4 + 1e-9).
    let slack0 = 4.0 * 2.0 * 1e-4 + 2e-9 - 1e-4;
    assert!((tally.min_slack - slack0).abs() < 1e-15, "{tally:?}");
    // Every step of h up to T = max Tᵢ + horizon = 5.375 s, each joint from its Tᵢ on.
    let h = 1e-4;
    let steps = (5.375f64 / h).ceil();
    let evaluations: f64 = [0.375, 0.5 / 1.9]
        .iter()
        .map(|t| steps - (t / h).ceil() + 1.0)
        .sum();
    assert!(
        (tally.evaluations as f64 - evaluations).abs() <= 2.0,
        "{tally:?} vs {evaluations}"
    );
    let (result, _) = check_scripted(n1, claim(1, [2.0, 1.9], [0.9, 1.0]), &case);
    let c = result.unwrap_err();
    assert_eq!(c.property, Property::ObserverFiniteTimeExactness, "{c}");
    assert_eq!(c.input("joint"), Some(&0.0.into()), "{c}");
    let t_claim = Vector2::new(0.9 * (0.75 / 2.0), 0.5 / 1.9);
    assert_eq!(c.input("T"), Some(&t_claim.into()), "{c}");
    assert_eq!(c.measured.1, 0.75);
    assert!((c.bound - (4.0 * 2.0 * 1e-4 + 2e-9)).abs() < 1e-18, "{c}");
    // The band applies from T itself: a script whose joint 0 is still 0.5 off at
    // t = T = 0.5/1 (step 5000 of h, exactly 0.5; joint 1 exact throughout) is refuted there.
    fn late(t: f64) -> Vector2<f64> {
        Vector2::new(
            if t > 0.5 { 1.0 } else { 0.5 },
            -0.5 + 0.95 * (2.0 * t).sin(),
        )
    }
    let c = check_scripted(
        Scripted {
            z: 0.0,
            script: late,
        },
        claim(1, [1.0, 1.9], [1.0, 1.0]),
        &case,
    )
    .0
    .unwrap_err();
    assert_eq!(c.input("t"), Some(&0.5.into()), "{c}");
    assert_eq!(c.measured.1, 0.5, "{c}");

    let n2 = Scripted {
        z: 0.0,
        script: second,
    };
    let (result, report) = check_scripted(n2, claim(2, [2.0, 8.0], [1.0, 1.0]), &case);
    result.unwrap();
    let tally = report.tally(Property::ObserverFiniteTimeExactness).unwrap();
    assert!(
        (tally.min_slack - (4.0 * 2.0 * 1e-8 + 2e-9)).abs() < 1e-18,
        "{tally:?}"
    );
    let (result, _) = check_scripted(n2, claim(2, [2.0, 8.0], [1.0, 0.98]), &case);
    let c = result.unwrap_err();
    assert_eq!(c.input("joint"), Some(&1.0.into()), "{c}");
    let t_claim = Vector2::new(0.375f64.sqrt(), 0.98 * (1.9 * 2.0 / 8.0));
    assert_eq!(c.input("T"), Some(&t_claim.into()), "{c}");
}
