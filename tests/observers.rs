//! Hand-computed values of the observers of the family, their parameter validation
//! (typed errors, also through serde) and their packing into `AnyObserver`.

use approx::assert_relative_eq;
use nalgebra::{Matrix2, SMatrix, Vector2};
use slidemode::context::{AppliedControl, Context, SignalSink};
use slidemode::observers::{
    AnyObserver, DifferentiatorOrder, DisturbanceObserver, ExtendedStateObserver,
    ExtendedStateObserverParams, FiniteTimeDisturbanceObserver,
    FiniteTimeDisturbanceObserverParams, HighGainObserver, HighGainObserverParams, HighGainStart,
    LevantDifferentiator, LevantDifferentiatorParams, NonlinearDisturbanceObserver,
    NonlinearDisturbanceObserverParams, Observer,
};
use slidemode::state::{DesiredState, JointState, pack};

/// Every entry of `a` within `tol` of `b`'s.
fn near<const R: usize, const C: usize>(a: SMatrix<f64, R, C>, b: SMatrix<f64, R, C>, tol: f64) {
    assert!((a - b).amax() <= tol, "{a} vs {b}");
}

fn ctx(
    q: Vector2<f64>,
    qd: Vector2<f64>,
    mass: Matrix2<f64>,
    bias: Vector2<f64>,
) -> Context<f64, 2> {
    let xd = DesiredState {
        q: Vector2::zeros(),
        qd: Vector2::zeros(),
        qdd: Vector2::zeros(),
    };
    Context::with_model_terms(0.0, &JointState::new(q, qd), &xd, mass, bias)
}

fn applied(u: Vector2<f64>, a: Vector2<f64>) -> AppliedControl<f64, 2> {
    AppliedControl {
        u,
        nominal_acceleration: a,
    }
}

#[derive(Default)]
struct Sink(Vec<(&'static str, Vector2<f64>)>);
impl SignalSink<f64, 2> for Sink {
    fn signal(&mut self, name: &'static str, value: &Vector2<f64>) {
        self.0.push((name, *value));
    }
}
impl Sink {
    fn get(&self, name: &str) -> Vector2<f64> {
        self.0.iter().find(|(n, _)| *n == name).unwrap().1
    }
}

// ---------------------------------------------------------------- the article's DO (Eq. 11)

#[test]
fn paper_do_starts_from_its_given_estimate_at_any_initial_velocity() {
    // K = (40, 10), F̂(0) = (1, 2), q̇(0) = (0.5, −1):
    // z(0) = F̂(0) − K∘q̇(0) = (1 − 20, 2 + 10) = (−19, 12), and F̂ = z + K∘q̇ gives F̂(0).
    let o = DisturbanceObserver::new(Vector2::new(40.0, 10.0))
        .unwrap()
        .with_initial_estimate(Vector2::new(1.0, 2.0))
        .unwrap();
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(0.5, -1.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let z0 = o.initial_state(&c);
    near(z0, Vector2::new(-19.0, 12.0), 0.0);
    near(o.estimate(&z0, &c), Vector2::new(1.0, 2.0), 0.0);
}

// ---------------------------------------------------------------- Chen et al. (2000)

fn ndo() -> NonlinearDisturbanceObserver<f64, 2> {
    NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
        c: Vector2::new(2.0, 3.0),
        initial_estimate: Vector2::zeros(),
    })
    .unwrap()
}

#[test]
fn ndo_hand_computed() {
    // c = (2, 3), M0 = diag(2, 4), b0 = (1, −1), q̇ = (0.5, −1), z = (1, 2), u = (3, 0).
    let o = ndo();
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(0.5, -1.0),
        Matrix2::new(2.0, 0.0, 0.0, 4.0),
        Vector2::new(1.0, -1.0),
    );
    let z = Vector2::new(1.0, 2.0);
    // p = c∘q̇ = (1, −3); d̂ = z + p = (2, −1); F̂ = M0⁻¹d̂ = (1, −0.25).
    near(o.p_of(&c.x.qd), Vector2::new(1.0, -3.0), 0.0);
    near(o.torque_estimate(&z, &c), Vector2::new(2.0, -1.0), 0.0);
    near(o.estimate(&z, &c), Vector2::new(1.0, -0.25), 1e-15);
    // ż = −c∘M0⁻¹(d̂ + u − b0) = −c∘M0⁻¹(4, 0) = −(2, 3)∘(2, 0) = (−4, 0).
    let rate = o.state_rate(&z, &c, &applied(Vector2::new(3.0, 0.0), Vector2::zeros()));
    near(rate, Vector2::new(-4.0, 0.0), 1e-15);
    // z(0) = d̂(0) − p = (−1, 3).
    near(o.initial_state(&c), Vector2::new(-1.0, 3.0), 0.0);
    let mut sink = Sink::default();
    o.signals(&z, &c, &mut sink);
    assert_eq!(sink.get("d_hat"), Vector2::new(2.0, -1.0));
    assert_eq!(sink.get("ndo_mass_spd"), Vector2::new(1.0, 1.0));
}

#[test]
fn ndo_with_identity_mass_is_the_papers_do() {
    // M0 = I, b0 = 0: ż = −c(d̂ + u) with u = a, and F̂ = d̂ = z + c q̇: Eq. (11) with K = c.
    let o = ndo();
    let dob = slidemode::observers::DisturbanceObserver::new(Vector2::new(2.0, 3.0)).unwrap();
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(0.5, -1.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let z = Vector2::new(0.3, -0.7);
    let a = applied(Vector2::new(1.5, 2.5), Vector2::new(1.5, 2.5));
    near(o.estimate(&z, &c), dob.estimate(&z, &c), 1e-15);
    near(o.state_rate(&z, &c, &a), dob.state_rate(&z, &c, &a), 1e-15);
}

#[test]
fn ndo_with_a_non_spd_mass_returns_zero_and_signals_it() {
    let o = ndo();
    // [[1, 2], [2, 1]] has eigenvalues 3 and −1: no Cholesky factor.
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(0.5, -1.0),
        Matrix2::new(1.0, 2.0, 2.0, 1.0),
        Vector2::zeros(),
    );
    let z = Vector2::new(1.0, 2.0);
    assert_eq!(o.estimate(&z, &c), Vector2::zeros());
    assert_eq!(
        o.state_rate(&z, &c, &applied(Vector2::new(3.0, 0.0), Vector2::zeros())),
        Vector2::zeros()
    );
    let mut sink = Sink::default();
    o.signals(&z, &c, &mut sink);
    assert_eq!(sink.get("ndo_mass_spd"), Vector2::zeros());
}

#[test]
fn chen_condition_margin_hand_computed() {
    // c = (2, 2): X = I/2, A = 2X − XṀX = I − Ṁ/4 = [[0.9, −0.05], [−0.05, 1]];
    // Gershgorin: min(0.9 − 0.05, 1 − 0.05) = 0.85.
    let o = NonlinearDisturbanceObserver::<f64, 2>::uniform(2.0).unwrap();
    let m_dot = Matrix2::new(0.4, 0.2, 0.2, 0.0);
    assert_relative_eq!(o.chen_condition_margin(&m_dot), 0.85, epsilon = 1e-15);
    // Ṁ = 10 I: A = I − 10/4 I = −1.5 I: the condition fails.
    assert_relative_eq!(
        o.chen_condition_margin(&(Matrix2::identity() * 10.0)),
        -1.5,
        epsilon = 1e-15
    );
    // No joints: nothing to prove; the empty minimum is +∞.
    let none = NonlinearDisturbanceObserver::<f64, 0>::new(NonlinearDisturbanceObserverParams {
        c: SMatrix::<f64, 0, 1>::zeros(),
        initial_estimate: SMatrix::<f64, 0, 1>::zeros(),
    })
    .unwrap();
    assert_eq!(
        none.chen_condition_margin(&SMatrix::<f64, 0, 0>::zeros()),
        f64::INFINITY
    );
}

#[test]
fn ndo_rejects_invalid_parameters() {
    for (c, d0, name) in [
        (
            Vector2::new(0.0, 1.0),
            Vector2::zeros(),
            "c (NDO gain, X = diag(1/c))",
        ),
        (
            Vector2::new(1.0, -1.0),
            Vector2::zeros(),
            "c (NDO gain, X = diag(1/c))",
        ),
        (
            Vector2::new(1.0, f64::NAN),
            Vector2::zeros(),
            "c (NDO gain, X = diag(1/c))",
        ),
        (
            Vector2::new(1.0, 1.0),
            Vector2::new(f64::INFINITY, 0.0),
            "d̂(0)",
        ),
    ] {
        let e = NonlinearDisturbanceObserver::new(NonlinearDisturbanceObserverParams {
            c,
            initial_estimate: d0,
        })
        .unwrap_err();
        assert_eq!(e.name, name);
    }
    let json = r#"{"c":[0.0,1.0],"initial_estimate":[0.0,0.0]}"#;
    assert!(serde_json::from_str::<NonlinearDisturbanceObserver<f64, 2>>(json).is_err());
    let ok: NonlinearDisturbanceObserver<f64, 2> =
        serde_json::from_str(r#"{"c":[2.0,3.0],"initial_estimate":[0.0,0.0]}"#).unwrap();
    assert_eq!(ok, ndo());
}

// ---------------------------------------------------------------- Gao (2003)

#[test]
fn eso_hand_computed() {
    // ω0 = 10: β = (30, 300, 1000). Joint 0: x̂ = (1, 2, 3), q = 1.5, a = 4, e = 0.5:
    // rates (2 + 15, 3 + 4 + 150, 500) = (17, 157, 500). Joint 1: x̂ = (0, 0, −1), q = 0,
    // a = 0: rates (0, −1, 0).
    let o = ExtendedStateObserver::<f64, 2>::uniform(10.0).unwrap();
    assert_eq!(o.gains(0), [30.0, 300.0, 1000.0]);
    let x = SMatrix::<f64, 2, 3>::new(1.0, 2.0, 3.0, 0.0, 0.0, -1.0);
    let c = ctx(
        Vector2::new(1.5, 0.0),
        Vector2::new(9.0, 9.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let rate = o.state_rate(&x, &c, &applied(Vector2::zeros(), Vector2::new(4.0, 0.0)));
    assert_eq!(
        rate,
        SMatrix::<f64, 2, 3>::new(17.0, 157.0, 500.0, 0.0, -1.0, 0.0)
    );
    assert_eq!(o.estimate(&x, &c), Vector2::new(3.0, -1.0));
    // Starts on the measurement: (q, q̇, 0).
    assert_eq!(
        o.initial_state(&c),
        SMatrix::<f64, 2, 3>::new(1.5, 9.0, 0.0, 0.0, 9.0, 0.0)
    );
    let mut sink = Sink::default();
    o.signals(&x, &c, &mut sink);
    assert_eq!(sink.get("eso_q_hat"), Vector2::new(1.0, 0.0));
    assert_eq!(sink.get("eso_qd_hat"), Vector2::new(2.0, 0.0));
}

#[test]
fn eso_constant_disturbance_follows_the_triple_pole_closed_form() {
    // q̈ = F = 2 (a = 0), ω0 = 5, started on the measurement: F̃(t) = 2e^{−5t}(1 + 5t + 12.5t²).
    let w = 5.0;
    let o = ExtendedStateObserver::<f64, 1>::uniform(w).unwrap();
    let xd = DesiredState {
        q: [0.0].into(),
        qd: [0.0].into(),
        qdd: [0.0].into(),
    };
    let mut x = JointState::new([0.0].into(), [0.0].into());
    let mut z = o.initial_state(&Context::without_model(0.0, &x, &xd));
    let a = AppliedControl {
        u: [0.0].into(),
        nominal_acceleration: [0.0].into(),
    };
    let h = 1e-3;
    let f = |x: &JointState<f64, 1>, z: &SMatrix<f64, 1, 3>| {
        (
            JointState::new(x.qd, [2.0].into()),
            o.state_rate(z, &Context::without_model(0.0, x, &xd), &a),
        )
    };
    for k in 1..=1000 {
        // RK4 of (x, z).
        let (k1x, k1z) = f(&x, &z);
        let (k2x, k2z) = f(
            &JointState::new(x.q + k1x.q * h / 2.0, x.qd + k1x.qd * h / 2.0),
            &(z + k1z * h / 2.0),
        );
        let (k3x, k3z) = f(
            &JointState::new(x.q + k2x.q * h / 2.0, x.qd + k2x.qd * h / 2.0),
            &(z + k2z * h / 2.0),
        );
        let (k4x, k4z) = f(
            &JointState::new(x.q + k3x.q * h, x.qd + k3x.qd * h),
            &(z + k3z * h),
        );
        x = JointState::new(
            x.q + (k1x.q + k2x.q * 2.0 + k3x.q * 2.0 + k4x.q) * h / 6.0,
            x.qd + (k1x.qd + k2x.qd * 2.0 + k3x.qd * 2.0 + k4x.qd) * h / 6.0,
        );
        z += (k1z + k2z * 2.0 + k3z * 2.0 + k4z) * h / 6.0;
        let t = k as f64 * h;
        let expected = 2.0 * (-w * t).exp() * (1.0 + w * t + 0.5 * (w * t).powi(2));
        assert!((2.0 - z[(0, 2)] - expected).abs() < 1e-9, "t = {t}");
    }
}

#[test]
fn eso_rejects_invalid_parameters() {
    for w in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = ExtendedStateObserver::new(ExtendedStateObserverParams {
            bandwidth: Vector2::new(1.0, w),
        })
        .unwrap_err();
        assert_eq!(e.name, "ω0 (ESO bandwidth)");
    }
    assert!(
        serde_json::from_str::<ExtendedStateObserver<f64, 2>>(r#"{"bandwidth":[1.0,-2.0]}"#)
            .is_err()
    );
    let ok: ExtendedStateObserver<f64, 2> =
        serde_json::from_str(r#"{"bandwidth":[10.0,10.0]}"#).unwrap();
    assert_eq!(ok, ExtendedStateObserver::uniform(10.0).unwrap());
}

// ---------------------------------------------------------------- high-gain observer

fn hgo_params() -> HighGainObserverParams<f64> {
    HighGainObserverParams {
        alpha: [6.0, 11.0, 6.0],
        epsilon: 0.1,
        saturation: Some(2.0),
        start: HighGainStart::Measured,
    }
}

#[test]
fn hgo_hand_computed() {
    // α = (6, 11, 6), ε = 0.1: gains (60, 1100, 6000). x̂ = (1, 2, 3), q = 1.5, a = 4,
    // e = 0.5: rates (2 + 30, 3 + 4 + 550, 3000) = (32, 557, 3000).
    let o = HighGainObserver::new(hgo_params()).unwrap();
    let g = o.gains();
    assert_relative_eq!(g[0], 60.0, epsilon = 1e-12);
    assert_relative_eq!(g[1], 1100.0, epsilon = 1e-9);
    assert_relative_eq!(g[2], 6000.0, epsilon = 1e-8);
    let x = SMatrix::<f64, 2, 3>::new(1.0, 2.0, 3.0, 0.0, 0.0, -5.0);
    let c = ctx(
        Vector2::new(1.5, 0.0),
        Vector2::new(7.0, 8.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let rate = o.state_rate(&x, &c, &applied(Vector2::zeros(), Vector2::new(4.0, 0.0)));
    near(
        rate,
        SMatrix::<f64, 2, 3>::new(32.0, 557.0, 3000.0, 0.0, -5.0, 0.0),
        1e-8,
    );
    // F̂ = sat(σ̂, 2): (3 → 2, −5 → −2).
    assert_eq!(o.estimate(&x, &c), Vector2::new(2.0, -2.0));
    assert_eq!(o.saturate(1.5), 1.5);
    let mut sink = Sink::default();
    o.signals(&x, &c, &mut sink);
    assert_eq!(sink.get("hgo_sigma_hat"), Vector2::new(3.0, -5.0));
    // Starts: measured (q, q̇, 0) or position only (q, 0, 0).
    assert_eq!(
        Observer::<f64, 2>::initial_state(&o, &c),
        SMatrix::<f64, 2, 3>::new(1.5, 7.0, 0.0, 0.0, 8.0, 0.0)
    );
    let p = HighGainObserver::new(HighGainObserverParams {
        start: HighGainStart::PositionOnly,
        ..hgo_params()
    })
    .unwrap();
    assert_eq!(
        Observer::<f64, 2>::initial_state(&p, &c),
        SMatrix::<f64, 2, 3>::new(1.5, 0.0, 0.0, 0.0, 0.0, 0.0)
    );
    let unsat = HighGainObserver::new(HighGainObserverParams {
        saturation: None,
        ..hgo_params()
    })
    .unwrap();
    assert_eq!(unsat.estimate(&x, &c), Vector2::new(3.0, -5.0));
}

#[test]
fn hgo_peaks_from_a_velocity_error_and_the_saturation_confines_it() {
    // Only q known at t = 0 with q̇(0) = 1: e2(0) = 1, so σ̂ peaks as O(1/ε).
    let peak = |epsilon: f64| {
        let o = HighGainObserver::new(HighGainObserverParams {
            alpha: [3.0, 3.0, 1.0],
            epsilon,
            saturation: Some(5.0),
            start: HighGainStart::PositionOnly,
        })
        .unwrap();
        let xd = DesiredState {
            q: [0.0].into(),
            qd: [0.0].into(),
            qdd: [0.0].into(),
        };
        // q(t) = t (q̇ = 1, F = 0, a = 0): Euler with a small step.
        let h = epsilon * 1e-3;
        let mut z: SMatrix<f64, 1, 3> = Observer::<f64, 1>::initial_state(
            &o,
            &Context::without_model(0.0, &JointState::new([0.0].into(), [1.0].into()), &xd),
        );
        let a = AppliedControl {
            u: [0.0].into(),
            nominal_acceleration: [0.0].into(),
        };
        let (mut sigma_peak, mut f_hat_peak) = (0.0f64, 0.0f64);
        for k in 0..20_000 {
            let t = k as f64 * h;
            let x = JointState::new([t].into(), [1.0].into());
            let c = Context::without_model(t, &x, &xd);
            sigma_peak = sigma_peak.max(z[(0, 2)].abs());
            f_hat_peak = f_hat_peak.max(o.estimate(&z, &c)[0].abs());
            z += o.state_rate(&z, &c, &a) * h;
        }
        (sigma_peak, f_hat_peak)
    };
    let (p1, s1) = peak(0.1);
    let (p2, s2) = peak(0.01);
    println!("peaks: ε = 0.1: {p1}, ε = 0.01: {p2}");
    // σ̂ = ε⁻¹·(the same scaled response): the peak grows ten-fold for a ten-fold smaller ε.
    assert_relative_eq!(p2 / p1, 10.0, max_relative = 1e-2);
    assert!(p2 > 5.0);
    assert!(s1 <= 5.0 && s2 <= 5.0);
}

#[test]
fn hgo_rejects_invalid_parameters() {
    let cases: [(HighGainObserverParams<f64>, &str); 8] = [
        (
            HighGainObserverParams {
                alpha: [0.0, 1.0, 1.0],
                ..hgo_params()
            },
            "α1",
        ),
        (
            HighGainObserverParams {
                alpha: [1.0, -1.0, 1.0],
                ..hgo_params()
            },
            "α2",
        ),
        (
            HighGainObserverParams {
                alpha: [1.0, 1.0, f64::NAN],
                ..hgo_params()
            },
            "α3",
        ),
        // α1α2 = 1 ≤ α3 = 2: s³ + s² + s + 2 is not Hurwitz.
        (
            HighGainObserverParams {
                alpha: [1.0, 1.0, 2.0],
                ..hgo_params()
            },
            "α3",
        ),
        (
            HighGainObserverParams {
                epsilon: 0.0,
                ..hgo_params()
            },
            "ε",
        ),
        (
            HighGainObserverParams {
                epsilon: 1.5,
                ..hgo_params()
            },
            "ε",
        ),
        (
            HighGainObserverParams {
                saturation: Some(0.0),
                ..hgo_params()
            },
            "M (F̂ saturation)",
        ),
        (
            HighGainObserverParams {
                saturation: Some(-1.0),
                ..hgo_params()
            },
            "M (F̂ saturation)",
        ),
    ];
    for (p, name) in cases {
        assert_eq!(HighGainObserver::new(p).unwrap_err().name, name, "{p:?}");
    }
    // α1α2 = α3 exactly (a pole pair on the imaginary axis) is rejected too.
    assert!(
        HighGainObserver::new(HighGainObserverParams {
            alpha: [1.0, 2.0, 2.0],
            ..hgo_params()
        })
        .is_err()
    );
    assert!(
        HighGainObserver::new(HighGainObserverParams {
            epsilon: 1.0,
            ..hgo_params()
        })
        .is_ok()
    );
    let bad = r#"{"alpha":[1.0,1.0,2.0],"epsilon":0.1,"saturation":null,"start":"Measured"}"#;
    assert!(serde_json::from_str::<HighGainObserver<f64>>(bad).is_err());
    let good = r#"{"alpha":[6.0,11.0,6.0],"epsilon":0.1,"saturation":2.0,"start":"Measured"}"#;
    assert_eq!(
        serde_json::from_str::<HighGainObserver<f64>>(good).unwrap(),
        HighGainObserver::new(hgo_params()).unwrap()
    );
}

// ---------------------------------------------------------------- Levant (1998, 2003)

#[test]
fn levant_first_order_hand_computed() {
    // L = 4, λ1 = 1.5, λ0 = 1.1; z0 = 1.25, q̇ = 1 (σ0 = 0.25), z1 = 2, a = 3:
    // v0 = −1.5·√4·√0.25 + 2 = 0.5; ż0 = 3.5; ż1 = −1.1·4 = −4.4.
    let o = LevantDifferentiator::new(LevantDifferentiatorParams::first_order(Vector2::repeat(
        4.0,
    )))
    .unwrap();
    let z = SMatrix::<f64, 2, 3>::new(1.25, 2.0, 0.0, 1.0, -3.0, 0.0);
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(1.0, 1.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let rate = o.state_rate(&z, &c, &applied(Vector2::zeros(), Vector2::new(3.0, 0.0)));
    // Joint 1: σ0 = 0 (sgn 0 = 0): ż0 = a + z1 = −3, ż1 = 0.
    near(
        rate,
        SMatrix::<f64, 2, 3>::new(3.5, -4.4, 0.0, -3.0, 0.0, 0.0),
        1e-14,
    );
    assert_eq!(o.estimate(&z, &c), Vector2::new(2.0, -3.0));
    assert_eq!(
        o.initial_state(&c),
        SMatrix::<f64, 2, 3>::new(1.0, 0.0, 0.0, 1.0, 0.0, 0.0)
    );
    let mut sink = Sink::default();
    o.signals(&z, &c, &mut sink);
    assert_eq!(sink.get("red_qd_hat"), Vector2::new(1.25, 1.0));
    assert!(sink.0.iter().all(|(n, _)| *n != "red_f_dot_hat"));
}

#[test]
fn levant_second_order_hand_computed() {
    // L = 8, λ = (1.1, 1.5, 3); σ0 = 0.125, z1 = 2, z2 = 1, a = 3:
    // v0 = −3·8^{1/3}·0.125^{2/3} + 2 = −3·2·0.25 + 2 = 0.5, ż0 = 3.5;
    // v1 = −1.5·√8·√(z1 − v0 = 1.5) + z2 = 1 − 1.5·√12; ż2 = −1.1·8·sgn(z2 − v1) = −8.8.
    let o = LevantDifferentiator::new(LevantDifferentiatorParams::second_order(Vector2::repeat(
        8.0,
    )))
    .unwrap();
    assert_eq!(o.params().order, DifferentiatorOrder::Second);
    let z = SMatrix::<f64, 2, 3>::new(1.125, 2.0, 1.0, 0.0, 0.0, 0.0);
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(1.0, 0.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let rate = o.state_rate(&z, &c, &applied(Vector2::zeros(), Vector2::new(3.0, 0.0)));
    let v1 = 1.0 - 1.5 * 12f64.sqrt();
    // Joint 1 at the origin: every correction is 0.
    near(
        rate,
        SMatrix::<f64, 2, 3>::new(3.5, v1, -8.8, 0.0, 0.0, 0.0),
        1e-14,
    );
    let mut sink = Sink::default();
    o.signals(&z, &c, &mut sink);
    assert_eq!(sink.get("red_f_dot_hat"), Vector2::new(1.0, 0.0));
    assert_eq!(DifferentiatorOrder::First.n(), 1);
    assert_eq!(DifferentiatorOrder::Second.n(), 2);
}

#[test]
fn levant_rejects_invalid_parameters() {
    let base = LevantDifferentiatorParams::<f64, 2>::second_order(Vector2::repeat(1.0));
    let cases = [
        (
            LevantDifferentiatorParams {
                lipschitz: Vector2::new(1.0, 0.0),
                ..base
            },
            "L (Lipschitz bound of F^(n-1))",
        ),
        (
            LevantDifferentiatorParams {
                lambda: [0.0, 1.5, 3.0],
                ..base
            },
            "λ0",
        ),
        (
            LevantDifferentiatorParams {
                lambda: [1.1, -1.5, 3.0],
                ..base
            },
            "λ1",
        ),
        (
            LevantDifferentiatorParams {
                lambda: [1.1, 1.5, f64::NAN],
                ..base
            },
            "λ2",
        ),
    ];
    for (p, name) in cases {
        assert_eq!(LevantDifferentiator::new(p).unwrap_err().name, name);
    }
    // λ2 is unused (and not checked) for n = 1.
    let first = LevantDifferentiatorParams {
        order: DifferentiatorOrder::First,
        lambda: [1.1, 1.5, 0.0],
        ..base
    };
    assert!(LevantDifferentiator::new(first).is_ok());
    let bad = r#"{"order":"First","lipschitz":[1.0,-1.0],"lambda":[1.1,1.5,3.0]}"#;
    assert!(serde_json::from_str::<LevantDifferentiator<f64, 2>>(bad).is_err());
    let good = r#"{"order":"Second","lipschitz":[1.0,1.0],"lambda":[1.1,1.5,3.0]}"#;
    assert_eq!(
        serde_json::from_str::<LevantDifferentiator<f64, 2>>(good).unwrap(),
        LevantDifferentiator::new(base).unwrap()
    );
}

// ---------------------------------------------------------------- FTDO

#[test]
fn ftdo_hand_computed() {
    // C = 3: α = 6, λ = √36 = 6. σ0 = 0.25, z1 = 2, a = 3: ż0 = 3 − 6·0.5 + 2 = 2, ż1 = −6.
    let o = FiniteTimeDisturbanceObserver::from_rate_bound(Vector2::repeat(3.0)).unwrap();
    near(o.params().alpha, Vector2::repeat(6.0), 0.0);
    near(o.params().lambda, Vector2::repeat(6.0), 1e-11);
    let z = SMatrix::<f64, 2, 2>::new(1.25, 2.0, 0.0, -1.0);
    let c = ctx(
        Vector2::zeros(),
        Vector2::new(1.0, 0.0),
        Matrix2::identity(),
        Vector2::zeros(),
    );
    let rate = o.state_rate(&z, &c, &applied(Vector2::zeros(), Vector2::new(3.0, 0.5)));
    // Joint 1: σ0 = 0: ż0 = a + z1 = −0.5, ż1 = 0.
    near(rate, SMatrix::<f64, 2, 2>::new(2.0, -6.0, -0.5, 0.0), 1e-10);
    assert_eq!(o.estimate(&z, &c), Vector2::new(2.0, -1.0));
    assert_eq!(
        o.initial_state(&c),
        SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, 0.0)
    );
    let mut sink = Sink::default();
    o.signals(&z, &c, &mut sink);
    assert_eq!(sink.get("ftdo_qd_hat"), Vector2::new(1.25, 0.0));
}

#[test]
fn ftdo_rejects_gains_that_break_levants_condition() {
    let p = |c: f64, alpha: f64, lambda: f64| FiniteTimeDisturbanceObserverParams {
        rate_bound: Vector2::new(1.0, c),
        alpha: Vector2::new(2.0, alpha),
        lambda: Vector2::new(4.0, lambda),
    };
    // C = 1, α = 2: λ² ≥ 4·1·3/1 = 12: λ = 3.5 passes (12.25), λ = 3.4 (11.56) fails.
    assert!(FiniteTimeDisturbanceObserver::new(p(1.0, 2.0, 3.5)).is_ok());
    for (params, name) in [
        (p(1.0, 2.0, 3.4), "λ"),
        (p(1.0, 1.0, 10.0), "α"), // α = C
        (p(1.0, 0.5, 10.0), "α"),
        (p(0.0, 2.0, 3.5), "C (bound on |Ḟ|)"),
        (p(1.0, -2.0, 3.5), "α"),
        (p(1.0, 2.0, -3.5), "λ"),
    ] {
        assert_eq!(
            FiniteTimeDisturbanceObserver::new(params).unwrap_err().name,
            name,
            "{params:?}"
        );
    }
    assert_eq!(
        FiniteTimeDisturbanceObserver::<f64, 2>::from_rate_bound(Vector2::new(1.0, -1.0))
            .unwrap_err()
            .name,
        "C (bound on |Ḟ|)"
    );
    let bad = r#"{"rate_bound":[1.0,1.0],"alpha":[2.0,2.0],"lambda":[3.4,3.5]}"#;
    assert!(serde_json::from_str::<FiniteTimeDisturbanceObserver<f64, 2>>(bad).is_err());
    let good = r#"{"rate_bound":[1.0,1.0],"alpha":[2.0,2.0],"lambda":[3.5,3.5]}"#;
    assert!(serde_json::from_str::<FiniteTimeDisturbanceObserver<f64, 2>>(good).is_ok());
}

// ---------------------------------------------------------------- AnyObserver

#[test]
fn every_new_variant_fits_and_forwards() {
    let c = ctx(
        Vector2::new(0.1, 0.2),
        Vector2::new(0.5, -1.0),
        Matrix2::new(2.0, 0.1, 0.1, 1.0),
        Vector2::new(0.3, -0.2),
    );
    let a = applied(Vector2::new(1.0, 2.0), Vector2::new(0.5, 1.5));
    let l = Vector2::repeat(5.0);
    let variants = [
        AnyObserver::Nonlinear(ndo()),
        AnyObserver::ExtendedState(ExtendedStateObserver::uniform(10.0).unwrap()),
        AnyObserver::HighGain(HighGainObserver::new(hgo_params()).unwrap()),
        AnyObserver::Levant(
            LevantDifferentiator::new(LevantDifferentiatorParams::second_order(l)).unwrap(),
        ),
        AnyObserver::FiniteTime(FiniteTimeDisturbanceObserver::from_rate_bound(l).unwrap()),
    ];
    for o in variants {
        let s = o.initial_state(&c);
        // A nonzero state away from the initial one, to see the rate and estimate forwarded.
        let s = s + o.state_rate(&s, &c, &a) * 0.01;
        let (f_hat, rate) = (o.estimate(&s, &c), o.state_rate(&s, &c, &a));
        let mut sink = Sink::default();
        o.signals(&s, &c, &mut sink);
        macro_rules! same {
            ($inner:expr) => {{
                let inner = $inner;
                let u = slidemode::state::unpack(&s).unwrap();
                assert_eq!(f_hat, inner.estimate(&u, &c));
                assert_eq!(
                    rate,
                    pack::<f64, _, 2, 3>(&inner.state_rate(&u, &c, &a)).unwrap()
                );
                let mut own = Sink::default();
                inner.signals(&u, &c, &mut own);
                assert_eq!(own.0, sink.0);
                assert!(!own.0.is_empty());
            }};
        }
        match o {
            AnyObserver::Nonlinear(i) => same!(i),
            AnyObserver::ExtendedState(i) => same!(i),
            AnyObserver::HighGain(i) => same!(i),
            AnyObserver::Levant(i) => same!(i),
            AnyObserver::FiniteTime(i) => same!(i),
            _ => unreachable!(),
        }
    }
}
