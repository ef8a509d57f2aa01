//! The new reaching laws and adaptations against values worked out by hand from their
//! formulas (the arithmetic in the comments), their typed parameter errors, and serde.

use approx::assert_relative_eq;
use nalgebra::{SVector, Vector1, Vector2};
use slidemode::adaptation::*;
use slidemode::laws::*;
use slidemode::state::{JointState, TrackingError};
use slidemode::verify::ReachingGuarantee;

fn with_ctx<S, R>(
    gain: f64,
    law_state: &S,
    f: impl FnOnce(&ReachingContext<'_, f64, 1, S>) -> R,
) -> R {
    let g = Vector1::new(gain);
    let error = TrackingError {
        e1: Vector1::zeros(),
        e2: Vector1::zeros(),
    };
    let state = JointState::new(Vector1::zeros(), Vector1::zeros());
    f(&ReachingContext {
        gain: &g,
        error: &error,
        state: &state,
        law_state,
    })
}

fn power(alpha: f64) -> PowerRateReachingLaw<f64> {
    PowerRateReachingLaw::new(PowerRateParams { alpha }).unwrap()
}

#[test]
fn power_rate_by_hand() {
    let law = power(0.5);
    // −2·0.25^{1/2} = −1; −2·4^{1/2}·sgn(−4) = 4; 0 at 0.
    for (s, r) in [(0.25, -1.0), (-4.0, 4.0), (0.0, 0.0)] {
        let out = with_ctx(2.0, &(), |c| {
            ReachingLaw::<f64, 1>::rate_and_regressor(&law, &Vector1::new(s), c)
        });
        assert_relative_eq!(out.0[0], r, max_relative = 1e-15);
        // Y = |s|^{1/2} sgn(s) = −r/K.
        assert_relative_eq!(out.1[0], -r / 2.0, max_relative = 1e-15);
        let y = with_ctx(2.0, &(), |c| {
            ReachingLaw::<f64, 1>::gain_regressor(&law, &Vector1::new(s), c)
        });
        assert_relative_eq!(y[0], -r / 2.0, max_relative = 1e-15);
    }
    // Band (δ/K)^{1/α} = (0.5/2)² = 0.0625; Gao & Hung's time |s0|^{1−α}/(K(1−α)) =
    // 4^{0.5}/(2·0.5) = 2, and to ε = 1: (2 − 1)/1 = 1.
    assert_relative_eq!(law.band(2.0, 0.5).unwrap(), 0.0625, max_relative = 1e-15);
    assert_relative_eq!(
        law.reaching_time_bound(2.0, 4.0, 0.0, 0.0).unwrap(),
        2.0,
        max_relative = 1e-15
    );
    assert_relative_eq!(
        law.reaching_time_bound(2.0, -4.0, 0.0, 1.0).unwrap(),
        1.0,
        max_relative = 1e-15
    );
    assert_eq!(law.reaching_time_bound(2.0, 0.5, 0.0, 1.0), Some(0.0));
    assert_eq!(law.band(0.0, 0.5), None);
    // With δ > 0 the integral ∫_ε^{s0} dx/(Kx^{1/2} − δ); substituting x = u²:
    // ∫ 2u du/(Ku − δ) = (2/K)[u + (δ/K) ln(Ku − δ)] from u = 1 to 2, K = 2, δ = 0.5:
    // (2 − 1) + 0.25·ln(3.5/1.5) = 1.211824465…
    let t = law.reaching_time_bound(2.0, 4.0, 0.5, 1.0).unwrap();
    assert_relative_eq!(t, 1.0 + 0.25 * (3.5f64 / 1.5).ln(), max_relative = 1e-8);
    assert!(law.is_continuous());
    assert!(!power(0.2).is_continuous());
    // The claim starts above α = 2/9 (what the continuity test resolves), not at it.
    assert!(!power(2.0 / 9.0).is_continuous());
    // With no gain nothing reaches: no bound (not |s0|^{1−α}/0 = ∞).
    assert_eq!(law.reaching_time_bound(0.0, 4.0, 0.0, 0.0), None);
}

fn layer(phi: f64, k: f64) -> BoundaryLayerReachingLaw<f64> {
    BoundaryLayerReachingLaw::new(BoundaryLayerParams { phi, k }).unwrap()
}

#[test]
fn boundary_layer_by_hand() {
    let law = layer(0.5, 1.0);
    // K = 2: s = 0.25: −2·0.5 − 0.25 = −1.25; s = 1: −2·1 − 1 = −3; s = −1: 3.
    for (s, r, y) in [(0.25, -1.25, 0.5), (1.0, -3.0, 1.0), (-1.0, 3.0, -1.0)] {
        let out = with_ctx(2.0, &(), |c| {
            ReachingLaw::<f64, 1>::rate(&law, &Vector1::new(s), c)
        });
        assert_relative_eq!(out[0], r, max_relative = 1e-15);
        let reg = with_ctx(2.0, &(), |c| {
            ReachingLaw::<f64, 1>::gain_regressor(&law, &Vector1::new(s), c)
        });
        assert_relative_eq!(reg[0], y, max_relative = 1e-15);
    }
    // Bands: δ = 1 < K + kΦ = 2.5: Φδ/(K + kΦ) = 0.5/2.5 = 0.2; δ = 3 ≥ 2.5: (3 − 2)/1 = 1;
    // k = 0: none.
    assert_relative_eq!(law.band(2.0, 1.0).unwrap(), 0.2, max_relative = 1e-15);
    assert_relative_eq!(law.band(2.0, 3.0).unwrap(), 1.0, max_relative = 1e-15);
    // K ≤ δ < K + kΦ: the root is still inside the layer, g(0.45) = 2·0.9 + 0.45 = 2.25
    // (not (δ − K)/k = 0.25, where g = 1.25 < δ); at δ = K + kΦ both forms give Φ.
    assert_relative_eq!(law.band(2.0, 2.25).unwrap(), 0.45, max_relative = 1e-15);
    assert_relative_eq!(law.band(2.0, 2.0).unwrap(), 0.4, max_relative = 1e-15);
    assert_relative_eq!(law.band(2.0, 2.5).unwrap(), 0.5, max_relative = 1e-15);
    // Past the layer with k = 2: (δ − K)/k = (5 − 2)/2.
    assert_relative_eq!(
        layer(0.5, 2.0).band(2.0, 5.0).unwrap(),
        1.5,
        max_relative = 1e-15
    );
    assert!(law.is_continuous() && layer(0.5, 0.0).is_continuous());
    assert_eq!(layer(0.5, 0.0).band(2.0, 3.0), None);
    assert_relative_eq!(
        layer(0.5, 0.0).band(2.0, 1.0).unwrap(),
        0.25,
        max_relative = 1e-15
    );
    // Time from 2 to 0.3 (K = 2, δ = 1): outside ln((2 + 1)/(0.5 + 1)) = ln 2, inside
    // a = 5: (1/5) ln((2.5 − 1)/(1.5 − 1)) = 0.2 ln 3; total 0.912869638…
    let t = law.reaching_time_bound(2.0, 2.0, 1.0, 0.3).unwrap();
    assert_relative_eq!(t, 0.9128696382935673, max_relative = 1e-14);
    // k = 0: (2 − 0.5)/(2 − 1) = 1.5, then a = 4: 0.25 ln((2 − 1)/(1.2 − 1)) = 0.25 ln 5.
    let t0 = layer(0.5, 0.0)
        .reaching_time_bound(2.0, 2.0, 1.0, 0.3)
        .unwrap();
    assert_relative_eq!(t0, 1.9023594781085251, max_relative = 1e-14);
    // Both equal the provided integral ∫ dx/(g − δ).
    let integral =
        slidemode::verify::integrated_reaching_time(|x| law.reaching_speed(2.0, x), 2.0, 1.0, 0.3)
            .unwrap();
    assert_relative_eq!(t, integral, max_relative = 1e-8);
    // Start inside the layer: only the inner piece, 0.2 ln((5·0.4 − 1)/(1.5 − 1)) = 0.2 ln 2.
    let t_in = law.reaching_time_bound(2.0, 0.4, 1.0, 0.3).unwrap();
    assert_relative_eq!(t_in, 0.2 * 2f64.ln(), max_relative = 1e-14);
    // δ = 2.25 (band 0.45), from 2 to 0.48: outside ln((2 − 0.25)/(0.5 − 0.25)) = ln 7,
    // inside 0.2 ln((2.5 − 2.25)/(2.4 − 2.25)) = 0.2 ln(5/3). To 0.3, inside the band: no
    // claim (not a negative time from the inside piece's ln of two negative numbers).
    let t_wide = law.reaching_time_bound(2.0, 2.0, 2.25, 0.48).unwrap();
    assert_relative_eq!(
        t_wide,
        7f64.ln() + 0.2 * (5f64 / 3.0).ln(),
        max_relative = 1e-14
    );
    assert_eq!(law.reaching_time_bound(2.0, 0.35, 2.25, 0.3), None);
    // ε at or inside the band: no claim; |s0| ≤ ε: 0. At ε = b the in-layer integral
    // diverges (a·b = δ); with K = 1, Φ = 0.3, k = 1, δ = 0.7, a·b − δ rounds to 1.1e-16,
    // so it is the comparison with the band, not an infinity, that refuses.
    assert_eq!(law.reaching_time_bound(2.0, 2.0, 1.0, 0.2), None);
    let narrow = layer(0.3, 1.0);
    let b = narrow.band(1.0, 0.7).unwrap();
    assert_eq!(narrow.reaching_time_bound(1.0, 2.0, 0.7, b), None);
    assert_eq!(law.reaching_time_bound(2.0, 0.1, 1.0, 0.3), Some(0.0));
}

fn st(k1: f64, k2: f64) -> SuperTwistingReachingLaw<f64> {
    SuperTwistingReachingLaw::new(SuperTwistingParams { k1, k2 }).unwrap()
}

#[test]
fn super_twisting_by_hand() {
    let law = st(2.0, 3.0);
    // s = 4, v = 1: ṡ = −2·2 + 1 = −3, v̇ = −3; s = −0.25, v = 0: ṡ = 1, v̇ = 3.
    for (s, v, sd, vd) in [
        (4.0, 1.0, -3.0, -3.0),
        (-0.25, 0.0, 1.0, 3.0),
        (0.0, 0.5, 0.5, 0.0),
    ] {
        let (r, y, rate) = with_ctx(7.0, &Vector1::new(v), |c| {
            let sv = Vector1::new(s);
            (
                law.rate(&sv, c),
                law.gain_regressor(&sv, c),
                law.state_rate(&sv, c),
            )
        });
        assert_relative_eq!(r[0], sd, max_relative = 1e-15);
        assert_eq!(y[0], 0.0);
        assert_relative_eq!(rate[0], vd, max_relative = 1e-15);
    }
    assert_eq!(
        ReachingLaw::<f64, 2>::initial_state(&law),
        SVector::<f64, 2>::zeros()
    );
    // L = 0: P = [[2·3 + 4/2, −1], [−1, 1]] = [[8, −1], [−1, 1]], Q = (2/2)[[6 + 4, −2], [−2, 1]].
    let c = law.certificate(0.0).unwrap();
    assert_eq!(c.p, nalgebra::Matrix2::new(8.0, -1.0, -1.0, 1.0));
    assert_eq!(c.q, nalgebra::Matrix2::new(10.0, -2.0, -2.0, 1.0));
    // λmin(Q) = 5.5 − √24.25, λ(P) = 4.5 ∓ √13.25: γ = 0.0655702733648671.
    assert_relative_eq!(c.gamma, 0.0655702733648671, max_relative = 1e-13);
    // V(s = 4, x2 = 1): ζ = (2, 1), V = 8·4 − 2·2 + 1 = 29; T = 2√29/γ.
    assert_relative_eq!(c.lyapunov(4.0, 1.0), 29.0, max_relative = 1e-15);
    assert_relative_eq!(
        c.reaching_time(4.0, 1.0, 0.0),
        2.0 * 29f64.sqrt() / c.gamma,
        max_relative = 1e-15
    );
    // To the level set V^{1/2} = 2: 2(√29 − 2)/γ; from inside it (V^{1/2} = 1 < 2): 0.
    assert_relative_eq!(
        c.reaching_time(4.0, 1.0, 2.0),
        2.0 * (29f64.sqrt() - 2.0) / c.gamma,
        max_relative = 1e-15
    );
    assert_eq!(c.reaching_time(0.0, 1.0, 2.0), 0.0);
    // V̇ at s = 4, x2 = 1 with ṡ = −3, ẋ2 = −3: ζ̇ = (−3/4, −3), Pζ = (15, −1):
    // 2(15·(−3/4) + (−1)(−3)) = 2(−11.25 + 3) = −16.5.
    assert_relative_eq!(
        c.lyapunov_rate(4.0, 1.0, -3.0, -3.0),
        -16.5,
        max_relative = 1e-15
    );
    // L = 1: c = 2 + 4/2 = 4, τ = 2: Q = [[6 + 4 − 2 − 4/8, −(2 − 0.5)], [·, 1 − 0.5]].
    let c1 = law.certificate(1.0).unwrap();
    assert!(
        (c1.q - nalgebra::Matrix2::new(7.5, -1.5, -1.5, 0.5)).amax() < 1e-14,
        "{}",
        c1.q
    );
    assert_relative_eq!(c1.gamma, 0.02188596901577132, max_relative = 1e-12);
    // The condition k2 > L + 2L²/k1² = 1 + 2/4 = 1.5.
    assert_relative_eq!(SuperTwistingCertificate::gain_threshold(2.0, 1.0), 1.5);
    // k1 = 3, L = 2: 2 + 2·4/9 = 26/9 (L ≠ 1 and k1² ≠ 2k1, so every product counts).
    assert_relative_eq!(
        SuperTwistingCertificate::gain_threshold(3.0, 2.0),
        26.0 / 9.0,
        max_relative = 1e-15
    );
    assert!(st(2.0, 1.5).certificate(1.0).is_none());
    assert!(st(2.0, 1.51).certificate(1.0).is_some());
    assert!(law.certificate(-1.0).is_none());
    assert!(SuperTwistingCertificate::new(0.0, 3.0, 0.0).is_none());
}

fn ast() -> AdaptiveSuperTwistingReachingLaw<f64> {
    AdaptiveSuperTwistingReachingLaw::new(AdaptiveSuperTwistingParams {
        omega1: 2.0,
        gamma1: 8.0,
        mu: 0.1,
        alpha_min: 0.5,
        epsilon: 1.5,
        eta: 0.3,
        alpha0: 1.0,
    })
    .unwrap()
}

#[test]
fn adaptive_super_twisting_by_hand() {
    let law = ast();
    // ω1(γ1/2)^{1/2} = 2·2 = 4; β = 2·1.5·α.
    assert_relative_eq!(law.adaptation_speed(), 4.0);
    assert_relative_eq!(law.beta(2.0), 6.0);
    assert_eq!(law.alpha_rate(0.5, 1.0), 4.0);
    assert_eq!(law.alpha_rate(-0.05, 1.0), -4.0);
    assert_eq!(law.alpha_rate(0.1, 1.0), 0.0);
    assert_eq!(law.alpha_rate(5.0, 0.4), 0.3);
    assert_eq!(law.alpha_rate(5.0, 0.5), 0.3);
    // ω1 = 3 (where ω1·(γ1/2)^{1/2} = 6 and ω1 + (γ1/2)^{1/2} = 5 differ).
    let faster = AdaptiveSuperTwistingReachingLaw::new(AdaptiveSuperTwistingParams {
        omega1: 3.0,
        ..*law.params()
    })
    .unwrap();
    assert_relative_eq!(faster.adaptation_speed(), 6.0);
    assert_eq!(faster.alpha_rate(0.5, 1.0), 6.0);
    // On the surface sgn(0) = 0: v̇ = −β sgn(s) = 0, however large β.
    let on = with_ctx(9.0, &(Vector1::new(0.5), Vector1::new(2.0)), |c| {
        ReachingLaw::<f64, 1>::state_rate(&law, &Vector1::new(0.0), c)
    });
    assert_eq!(on.0, Vector1::new(0.0));
    // s = 0.25, v = 0.5, α = 2: ṡ = −2·0.5 + 0.5 = −0.5, v̇ = −6, α̇ = 4.
    let state = (Vector1::new(0.5), Vector1::new(2.0));
    let (r, y, (vd, ad)) = with_ctx(9.0, &state, |c| {
        let sv = Vector1::new(0.25);
        (
            law.rate(&sv, c),
            law.gain_regressor(&sv, c),
            law.state_rate(&sv, c),
        )
    });
    assert_relative_eq!(r[0], -0.5);
    assert_eq!(y[0], 0.0);
    assert_relative_eq!(vd[0], -6.0);
    assert_relative_eq!(ad[0], 4.0);
    let init: (Vector2<f64>, Vector2<f64>) = ReachingLaw::<f64, 2>::initial_state(&law);
    assert_eq!(init, (Vector2::zeros(), Vector2::repeat(1.0)));
}

#[test]
fn sigma_modification_by_hand() {
    let a = SigmaModification::new(SigmaModificationParams {
        xi: 2.0,
        sigma: 0.5,
        k0: 1.0,
        initial: 0.5,
    })
    .unwrap();
    // K = 3, sY = 2·0.5 = 1: 2(1 − 0.5·2) = 0; K = 1, sY = 1: 2.
    let rate = a.state_rate(
        &Vector2::new(3.0, 1.0),
        &Vector2::new(2.0, 1.0),
        &Vector2::new(0.5, 1.0),
    );
    assert_eq!(rate, Vector2::new(0.0, 2.0));
    assert_eq!(
        AdaptationLaw::<f64, 2>::initial_state(&a),
        Vector2::repeat(0.5)
    );
    assert_eq!(a.gain(&Vector2::new(3.0, 4.0)), Vector2::new(3.0, 4.0));
    // [min(0, 1 − 2/0.5), max(0, 1 + 2/0.5)] = [−3, 5].
    assert_eq!(a.gain_interval(0.0, 2.0), (-3.0, 5.0));
    assert_eq!(a.gain_interval(9.0, 2.0), (-3.0, 9.0));
}

#[test]
fn plestan_by_hand() {
    let a = PlestanAdaptiveGain::new(PlestanGainParams {
        k_bar: 4.0,
        epsilon: 0.1,
        mu: 0.2,
        initial: 1.0,
    })
    .unwrap();
    // K = 1 > μ: 4·0.5·sgn(0.4) = 2; 4·0.05·sgn(−0.05) = −0.2; K = 0.1 ≤ μ: μ = 0.2.
    assert_eq!(a.joint_rate(1.0, 0.5), 2.0);
    assert_relative_eq!(a.joint_rate(1.0, -0.05), -0.2, max_relative = 1e-15);
    assert_eq!(a.joint_rate(0.1, 3.0), 0.2);
    assert_eq!(a.joint_rate(0.2, 3.0), 0.2);
    assert_eq!(a.joint_rate(1.0, 0.1), 0.0);
    let rate = a.state_rate(
        &Vector2::new(1.0, 0.1),
        &Vector2::new(0.5, 3.0),
        &Vector2::zeros(),
    );
    assert_eq!(rate, Vector2::new(2.0, 0.2));
    // K0 = 1, s0 = 2, δ = 3: 3 + √(4·4 + 4) = 3 + √20; later 3 + √(0.04 + 2.8²) = 3 + √7.88.
    assert_relative_eq!(
        a.gain_bound(1.0, 2.0, 3.0).unwrap(),
        7.47213595499958,
        max_relative = 1e-14
    );
    assert_relative_eq!(
        a.gain_bound(1.0, 0.0, 3.0).unwrap(),
        5.80713376952364,
        max_relative = 1e-14
    );
    // ε K̄ = 0.4 < μ = 0.5: no claim.
    let b = PlestanAdaptiveGain::new(PlestanGainParams {
        k_bar: 4.0,
        epsilon: 0.1,
        mu: 0.5,
        initial: 1.0,
    })
    .unwrap();
    assert_eq!(b.gain_bound(1.0, 2.0, 3.0), None);
    // ε K̄ = 0.25·2 = 0.5 = μ exactly: the condition ε ≥ μ/K̄ holds at equality;
    // 3 + √(2·4 + 4) = 3 + √12.
    let c = PlestanAdaptiveGain::new(PlestanGainParams {
        k_bar: 2.0,
        epsilon: 0.25,
        mu: 0.5,
        initial: 1.0,
    })
    .unwrap();
    assert_relative_eq!(
        c.gain_bound(1.0, 2.0, 3.0).unwrap(),
        3.0 + 12f64.sqrt(),
        max_relative = 1e-14
    );
}

#[test]
fn projection_by_hand() {
    let inner = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap();
    let p = Projection::new(ProjectionParams {
        k_min: 1.0,
        k_max: 5.0,
        inner,
    })
    .unwrap();
    // Shared Eq. (17): 2.5·(1·1 + 1·1) = 5 for both; at K = 5 it is cut to 0.
    let rate = p.state_rate(
        &Vector2::new(5.0, 3.0),
        &Vector2::new(1.0, 1.0),
        &Vector2::new(1.0, 1.0),
    );
    assert_eq!(rate, Vector2::new(0.0, 5.0));
    // Decreasing rates are cut at K_min only.
    assert_eq!(p.project(1.0, -2.0), 0.0);
    assert_eq!(p.project(1.0, 2.0), 2.0);
    assert_eq!(p.project(5.0, -2.0), -2.0);
    assert_eq!(p.project(3.0, -2.0), -2.0);
    assert_eq!(p.gain(&Vector2::new(7.0, 0.5)), Vector2::new(5.0, 1.0));
    // K̂1(0) = 0 is clamped to K_min.
    assert_eq!(
        AdaptationLaw::<f64, 2>::initial_state(&p),
        Vector2::repeat(1.0)
    );
    assert_eq!(p.inner(), &inner);
}

#[test]
fn every_invalid_parameter_is_a_typed_error() {
    let name = |e: slidemode::ParamError| e.name;
    assert_eq!(
        PowerRateReachingLaw::new(PowerRateParams { alpha: 1.0 }).map_err(name),
        Err("α")
    );
    assert_eq!(
        PowerRateReachingLaw::new(PowerRateParams { alpha: 0.0 }).map_err(name),
        Err("α")
    );
    assert_eq!(
        BoundaryLayerReachingLaw::new(BoundaryLayerParams { phi: 0.0, k: 1.0 }).map_err(name),
        Err("Φ")
    );
    assert_eq!(
        BoundaryLayerReachingLaw::new(BoundaryLayerParams { phi: 1.0, k: -1.0 }).map_err(name),
        Err("k")
    );
    assert!(BoundaryLayerReachingLaw::new(BoundaryLayerParams { phi: 1.0, k: 0.0 }).is_ok());
    assert_eq!(
        SuperTwistingReachingLaw::new(SuperTwistingParams { k1: 0.0, k2: 1.0 }).map_err(name),
        Err("k1")
    );
    assert_eq!(
        SuperTwistingReachingLaw::new(SuperTwistingParams {
            k1: 1.0,
            k2: f64::NAN
        })
        .map_err(name),
        Err("k2")
    );
    let good = AdaptiveSuperTwistingParams {
        omega1: 1.0,
        gamma1: 1.0,
        mu: 1.0,
        alpha_min: 1.0,
        epsilon: 1.0,
        eta: 1.0,
        alpha0: 1.0,
    };
    assert!(AdaptiveSuperTwistingReachingLaw::new(good).is_ok());
    for (field, p) in [
        (
            "ω1",
            AdaptiveSuperTwistingParams {
                omega1: 0.0,
                ..good
            },
        ),
        (
            "γ1",
            AdaptiveSuperTwistingParams {
                gamma1: -1.0,
                ..good
            },
        ),
        ("μ", AdaptiveSuperTwistingParams { mu: 0.0, ..good }),
        (
            "α_m",
            AdaptiveSuperTwistingParams {
                alpha_min: 0.0,
                ..good
            },
        ),
        (
            "ε",
            AdaptiveSuperTwistingParams {
                epsilon: f64::INFINITY,
                ..good
            },
        ),
        ("η", AdaptiveSuperTwistingParams { eta: 0.0, ..good }),
        (
            "α(0)",
            AdaptiveSuperTwistingParams {
                alpha0: 0.0,
                ..good
            },
        ),
    ] {
        assert_eq!(
            AdaptiveSuperTwistingReachingLaw::new(p).map_err(name),
            Err(field)
        );
    }
    let s = SigmaModificationParams {
        xi: 1.0,
        sigma: 1.0,
        k0: 0.0,
        initial: 0.0,
    };
    assert!(SigmaModification::new(s).is_ok());
    for (field, p) in [
        ("ξ", SigmaModificationParams { xi: 0.0, ..s }),
        ("σ", SigmaModificationParams { sigma: 0.0, ..s }),
        ("K0", SigmaModificationParams { k0: -1.0, ..s }),
        ("K(0)", SigmaModificationParams { initial: -1.0, ..s }),
    ] {
        assert_eq!(SigmaModification::new(p).map_err(name), Err(field));
    }
    let g = PlestanGainParams {
        k_bar: 1.0,
        epsilon: 1.0,
        mu: 1.0,
        initial: 1.0,
    };
    assert!(PlestanAdaptiveGain::new(g).is_ok());
    for (field, p) in [
        ("K̄", PlestanGainParams { k_bar: 0.0, ..g }),
        ("ε", PlestanGainParams { epsilon: 0.0, ..g }),
        ("μ", PlestanGainParams { mu: 0.0, ..g }),
        ("K(0)", PlestanGainParams { initial: 0.0, ..g }),
    ] {
        assert_eq!(PlestanAdaptiveGain::new(p).map_err(name), Err(field));
    }
    let inner = FixedGain::<f64, 2>::uniform(1.0).unwrap();
    let pp = ProjectionParams {
        k_min: 1.0,
        k_max: 2.0,
        inner,
    };
    assert!(Projection::new(pp).is_ok());
    assert!(Projection::new(ProjectionParams { k_max: 1.0, ..pp }).is_ok());
    assert_eq!(
        Projection::new(ProjectionParams { k_min: -1.0, ..pp }).map_err(name),
        Err("K_min")
    );
    assert_eq!(
        Projection::new(ProjectionParams {
            k_max: f64::NAN,
            ..pp
        })
        .map_err(name),
        Err("K_max")
    );
    let e = Projection::new(ProjectionParams { k_max: 0.5, ..pp }).unwrap_err();
    assert_eq!((e.name, e.requirement), ("K_max", ">= K_min"));
}

#[test]
fn serde_validates_and_round_trips() {
    let bad = [
        serde_json::from_str::<PowerRateReachingLaw<f64>>(r#"{"alpha": 1.5}"#).is_err(),
        serde_json::from_str::<BoundaryLayerReachingLaw<f64>>(r#"{"phi": 0.0, "k": 1.0}"#).is_err(),
        serde_json::from_str::<SuperTwistingReachingLaw<f64>>(r#"{"k1": -1.0, "k2": 1.0}"#).is_err(),
        serde_json::from_str::<SigmaModification<f64>>(r#"{"xi": 1.0, "sigma": 0.0, "k0": 0.0, "initial": 0.0}"#).is_err(),
        serde_json::from_str::<PlestanAdaptiveGain<f64>>(r#"{"k_bar": 1.0, "epsilon": 1.0, "mu": 0.0, "initial": 1.0}"#).is_err(),
        serde_json::from_str::<Projection<f64, SigmaModification<f64>>>(
            r#"{"k_min": 2.0, "k_max": 1.0, "inner": {"xi": 1.0, "sigma": 1.0, "k0": 0.0, "initial": 0.0}}"#,
        )
        .is_err(),
        serde_json::from_str::<AdaptiveSuperTwistingReachingLaw<f64>>(
            r#"{"omega1": 1.0, "gamma1": 1.0, "mu": 1.0, "alpha_min": 1.0, "epsilon": 1.0, "eta": 1.0, "alpha0": -1.0}"#,
        )
        .is_err(),
    ];
    assert_eq!(bad, [true; 7]);
    let laws = [
        AnyReachingLaw::PowerRate(power(0.5)),
        AnyReachingLaw::BoundaryLayer(layer(0.5, 1.0)),
        AnyReachingLaw::SuperTwisting(st(2.0, 3.0)),
        AnyReachingLaw::AdaptiveSuperTwisting(ast()),
    ];
    for law in laws {
        let json = serde_json::to_string(&law).unwrap();
        assert_eq!(
            serde_json::from_str::<AnyReachingLaw<f64>>(&json).unwrap(),
            law
        );
    }
    let inner = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap();
    let adaptations: [AnyAdaptation<f64, 2>; 3] = [
        AnyAdaptation::SigmaModification(
            SigmaModification::new(SigmaModificationParams {
                xi: 2.0,
                sigma: 0.5,
                k0: 1.0,
                initial: 0.5,
            })
            .unwrap(),
        ),
        AnyAdaptation::Plestan(
            PlestanAdaptiveGain::new(PlestanGainParams {
                k_bar: 4.0,
                epsilon: 0.1,
                mu: 0.2,
                initial: 1.0,
            })
            .unwrap(),
        ),
        AnyAdaptation::ProjectedDeadZone(
            Projection::new(ProjectionParams {
                k_min: 1.0,
                k_max: 5.0,
                inner,
            })
            .unwrap(),
        ),
    ];
    for a in adaptations {
        let json = serde_json::to_string(&a).unwrap();
        assert_eq!(
            serde_json::from_str::<AnyAdaptation<f64, 2>>(&json).unwrap(),
            a
        );
    }
}

#[test]
fn the_enums_pack_the_new_states() {
    // Adaptive super-twisting's (v, α) is 2 values a joint: the laws' capacity.
    assert_eq!(AnyReachingLaw::<f64>::CAPACITY, 2);
    let law = AnyReachingLaw::AdaptiveSuperTwisting(ast());
    let packed = ReachingLaw::<f64, 2>::initial_state(&law);
    assert_eq!(packed.column(0), Vector2::zeros());
    assert_eq!(packed.column(1), Vector2::repeat(1.0));
    // Its rate through the enum equals the law's own (v = 0.5, α = 2 at s = 0.25).
    let mut state = packed;
    state[(0, 0)] = 0.5;
    state[(0, 1)] = 2.0;
    let g = Vector2::zeros();
    let error = TrackingError {
        e1: Vector2::zeros(),
        e2: Vector2::zeros(),
    };
    let x = JointState::new(Vector2::zeros(), Vector2::zeros());
    let ctx = ReachingContext {
        gain: &g,
        error: &error,
        state: &x,
        law_state: &state,
    };
    let s = Vector2::new(0.25, 0.0);
    assert_relative_eq!(law.rate(&s, &ctx)[0], -0.5);
    let rate = law.state_rate(&s, &ctx);
    assert_relative_eq!(rate[(0, 0)], -6.0);
    assert_relative_eq!(rate[(0, 1)], -law_speed());
    let st_law = AnyReachingLaw::SuperTwisting(st(2.0, 3.0));
    assert_eq!(
        ReachingLaw::<f64, 2>::initial_state(&st_law),
        nalgebra::Matrix2::zeros()
    );
    // The stateful laws make no stateless reaching claim.
    assert_eq!(st_law.band(1.0, 0.0), None);
    assert!(st_law.is_continuous());
}

/// (The enum's law has ω1 = 2, γ1 = 8: speed 4; α = 2 > α_m and |s| = 0.25 > μ = 0.1.)
fn law_speed() -> f64 {
    -4.0
}
