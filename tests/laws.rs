//! Each reaching law against values computed by hand (Python, double precision) from
//! the printed formulas.

use approx::assert_relative_eq;
use nalgebra::{Vector1, Vector2};
use slidemode::laws::*;
use slidemode::state::{JointState, TrackingError};

fn ctx_eval<const N: usize>(
    law: &impl ReachingLaw<f64, N, State = ()>,
    s: nalgebra::SVector<f64, N>,
    gain: nalgebra::SVector<f64, N>,
    e1: nalgebra::SVector<f64, N>,
) -> nalgebra::SVector<f64, N> {
    let error = TrackingError {
        e1,
        e2: nalgebra::SVector::zeros(),
    };
    let state = JointState::new(nalgebra::SVector::zeros(), nalgebra::SVector::zeros());
    law.rate(
        &s,
        &ReachingContext {
            gain: &gain,
            error: &error,
            state: &state,
            law_state: &(),
        },
    )
}

fn paper_modified(switching: Switching<f64>) -> ModifiedReachingLaw<f64> {
    ModifiedReachingLaw::new(ModifiedReachingLawParams {
        delta0: 0.5,
        delta1: 0.001,
        theta: 0.1,
        epsilon: 1.0,
        p: 1.0,
        phi: 5.0,
        lambda: 1.6,
        switching,
    })
    .unwrap()
}

#[test]
fn modified_law_eq14_by_hand() {
    // N(0.5) = 0.5 + (1 + 0.5^-0.1 − 0.5) e^-0.5 = 1.4533287951509481
    let law = paper_modified(Switching::Sign);
    assert_relative_eq!(law.n(0.5), 1.4533287951509481, max_relative = 1e-14);
    // ṡ = −(2/N + 0.001) − 5 (1 − e^−0.8) 0.5
    let r = ctx_eval(&law, Vector1::new(0.5), Vector1::new(2.0), Vector1::zeros());
    assert_relative_eq!(r[0], -2.7538286758706745, max_relative = 1e-14);
    // With tanh(70 s) at s = −0.2: N = 1.8710620283931076.
    let law = paper_modified(Switching::tanh(70.0).unwrap());
    let r = ctx_eval(
        &law,
        Vector1::new(-0.2),
        Vector1::new(2.0),
        Vector1::zeros(),
    );
    assert_relative_eq!(r[0], 1.343762612913059, max_relative = 1e-14);
}

#[test]
fn modified_law_limits_of_remark2() {
    let law = paper_modified(Switching::Sign);
    // 1/N → 0 as s → 0 (finite at 0), N → ∂0 as |s| → ∞.
    assert_eq!(law.inverse_n(0.0), 0.0);
    assert!(law.inverse_n(1e-12) < 0.1);
    assert_relative_eq!(law.n(50.0), 0.5, max_relative = 1e-12);
    // The switching gain stays below K1/∂0 + ∂1.
    for s in [1e-9, 1e-3, 0.1, 1.0, 10.0, 1e3] {
        assert!(law.switching_gain(4.5, s) <= law.switching_gain_bound(4.5));
    }
    // Eq. 17's regressor: s·Y = |s|/N(s).
    let s = Vector2::new(0.5, -0.5);
    let e = TrackingError {
        e1: Vector2::zeros(),
        e2: Vector2::zeros(),
    };
    let x = JointState::new(Vector2::zeros(), Vector2::zeros());
    let y = law.gain_regressor(
        &s,
        &ReachingContext {
            gain: &Vector2::zeros(),
            error: &e,
            state: &x,
            law_state: &(),
        },
    );
    assert_relative_eq!(s[0] * y[0], 0.5 / 1.4533287951509481, max_relative = 1e-14);
    assert_relative_eq!(s[1] * y[1], 0.5 / 1.4533287951509481, max_relative = 1e-14);
}

#[test]
fn nerl_eq30_both_variants() {
    let make = |variant| {
        NewExponentialReachingLaw::new(NerlParams {
            delta: 0.5,
            epsilon: 1.0,
            p: 1.0,
            variant,
            switching: Switching::Sign,
        })
        .unwrap()
    };
    // −4.5 / (0.5 + 0.5 e^−0.3)
    let r = ctx_eval(
        &make(NerlVariant::Original),
        Vector1::new(0.3),
        Vector1::new(4.5),
        Vector1::zeros(),
    );
    assert_relative_eq!(r[0], -5.169982651304931, max_relative = 1e-14);
    // −4.5 / (0.5 + 1.5 e^−0.3)
    let r = ctx_eval(
        &make(NerlVariant::Printed),
        Vector1::new(0.3),
        Vector1::new(4.5),
        Vector1::zeros(),
    );
    assert_relative_eq!(r[0], -2.792901978111334, max_relative = 1e-14);
}

#[test]
fn nrl_eq31_position_error_norm() {
    let law = NovelReachingLaw::new(NrlParams {
        k3: 5.0,
        power: 2.0,
        measure: NrlMeasure::PositionErrorNorm,
        switching: Switching::Sign,
    })
    .unwrap();
    // ‖e1‖ = ‖(0.3, −0.4)‖ = 0.5 → |X|² = 0.25; ṡ = −0.25 sgn(s) − 5 s.
    let r = ctx_eval(
        &law,
        Vector2::new(0.2, -0.1),
        Vector2::new(1.0, 1.0),
        Vector2::new(0.3, -0.4),
    );
    assert_relative_eq!(r[0], -1.25, max_relative = 1e-14);
    assert_relative_eq!(r[1], 0.75, max_relative = 1e-14);
}

#[test]
fn nrl_eq31_every_measure() {
    // k3 = 1, power 1, K = 1, sgn: ṡᵢ = −|Xᵢ| sgn(sᵢ) − sᵢ at s = (0.5, −0.5), with
    // e1 = (0.3, −0.4), e2 = (1.2, 0), q = (0.6, 0), q̇ = (0, 0.8):
    // ‖e1‖ = 0.5, ‖(e1, e2)‖ = √(0.25 + 1.44) = 1.3, ‖(q, q̇)‖ = √(0.36 + 0.64) = 1.
    let error = TrackingError {
        e1: Vector2::new(0.3, -0.4),
        e2: Vector2::new(1.2, 0.0),
    };
    let state = JointState::new(Vector2::new(0.6, 0.0), Vector2::new(0.0, 0.8));
    let s = Vector2::new(0.5, -0.5);
    for (measure, x) in [
        (NrlMeasure::PositionErrorNorm, [0.5, 0.5]),
        (NrlMeasure::JointPositionError, [0.3, 0.4]),
        (NrlMeasure::SlidingVariable, [0.5, 0.5]),
        (NrlMeasure::ErrorNorm, [1.3, 1.3]),
        (NrlMeasure::StateNorm, [1.0, 1.0]),
    ] {
        let law = NovelReachingLaw::new(NrlParams {
            k3: 1.0,
            power: 1.0,
            measure,
            switching: Switching::Sign,
        })
        .unwrap();
        let r = law.rate(
            &s,
            &ReachingContext {
                gain: &Vector2::repeat(1.0),
                error: &error,
                state: &state,
                law_state: &(),
            },
        );
        assert_relative_eq!(r[0], -x[0] - 0.5, max_relative = 1e-14);
        assert_relative_eq!(r[1], x[1] + 0.5, max_relative = 1e-14);
    }
}

#[test]
fn constant_rate_and_exponential() {
    let cr = ConstantRateReachingLaw::new(Switching::Sign).unwrap();
    let r = ctx_eval(
        &cr,
        Vector2::new(0.7, -1e-9),
        Vector2::new(3.0, 2.0),
        Vector2::zeros(),
    );
    assert_eq!((r[0], r[1]), (-3.0, 2.0));
    let sat = ConstantRateReachingLaw::new(Switching::saturation(0.1).unwrap()).unwrap();
    let r = ctx_eval(
        &sat,
        Vector1::new(0.05),
        Vector1::new(3.0),
        Vector1::zeros(),
    );
    assert_relative_eq!(r[0], -1.5, max_relative = 1e-14);
    let gao = ExponentialReachingLaw::new(3.0, Switching::Sign).unwrap();
    // −2 sgn(−0.4) − 3 (−0.4) = 3.2
    let r = ctx_eval(
        &gao,
        Vector1::new(-0.4),
        Vector1::new(2.0),
        Vector1::zeros(),
    );
    assert_relative_eq!(r[0], 3.2, max_relative = 1e-14);
    // sgn(0) = 0: no switching action exactly on the surface.
    let r = ctx_eval(&cr, Vector1::new(0.0), Vector1::new(3.0), Vector1::zeros());
    assert_eq!(r[0], 0.0);
}

#[test]
fn default_regressor_is_minus_gain_derivative() {
    let gao = ExponentialReachingLaw::new(3.0, Switching::Sign).unwrap();
    let s = Vector2::new(0.4, -0.1);
    let e = TrackingError {
        e1: Vector2::zeros(),
        e2: Vector2::zeros(),
    };
    let x = JointState::new(Vector2::zeros(), Vector2::zeros());
    let y = gao.gain_regressor(
        &s,
        &ReachingContext {
            gain: &Vector2::new(7.0, 7.0),
            error: &e,
            state: &x,
            law_state: &(),
        },
    );
    assert_eq!((y[0], y[1]), (1.0, -1.0));
}

#[test]
fn combined_rate_and_regressor_equal_the_separate_calls() {
    let laws = [
        AnyReachingLaw::Modified(paper_modified(Switching::tanh(70.0).unwrap())),
        AnyReachingLaw::Modified(paper_modified(Switching::Sign)),
        AnyReachingLaw::Exponential(ExponentialReachingLaw::new(3.0, Switching::Sign).unwrap()),
    ];
    let e = TrackingError {
        e1: Vector2::new(0.1, -0.2),
        e2: Vector2::zeros(),
    };
    let x = JointState::new(Vector2::zeros(), Vector2::zeros());
    for law in laws {
        for s in [
            Vector2::new(0.3, -1e-7),
            Vector2::new(-2.0, 0.0),
            Vector2::new(1e3, -0.05),
        ] {
            let ctx = ReachingContext {
                gain: &Vector2::new(4.5, 4.5),
                error: &e,
                state: &x,
                law_state: &ReachingLaw::<f64, 2>::initial_state(&law),
            };
            let (r, y) = law.rate_and_regressor(&s, &ctx);
            assert_eq!(r, law.rate(&s, &ctx));
            assert_eq!(y, law.gain_regressor(&s, &ctx));
        }
    }
}
