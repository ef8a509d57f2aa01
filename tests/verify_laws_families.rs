//! The new reaching laws and adaptations against their claims (issue 7): each checker
//! passes the crate's law and rejects a flawed variant with the right counterexample.

use nalgebra::SVector;
use slidemode::adaptation::{
    AdaptationLaw, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, PlestanAdaptiveGain,
    PlestanGainParams, Projection, ProjectionParams, SigmaModification, SigmaModificationParams,
};
use slidemode::laws::{
    AdaptiveSuperTwistingParams, AdaptiveSuperTwistingReachingLaw, BoundaryLayerParams,
    BoundaryLayerReachingLaw, ModifiedReachingLaw, ModifiedReachingLawParams, PowerRateParams,
    PowerRateReachingLaw, ReachingContext, ReachingLaw, SuperTwistingCertificate,
    SuperTwistingParams, SuperTwistingReachingLaw, Switching, sign,
};
use slidemode::verify::{
    AdaptiveCheckConfig, AdaptiveSuperTwistingCheckConfig, GainIntervalCheckConfig,
    GainIntervalGuarantee, GainRegion, PlestanCheckConfig, Property, ReachingCheckConfig,
    ReachingGuarantee, Relation, SlidingRegion, SuperTwistingCheckConfig, SuperTwistingGuarantee,
    check_adaptive_lyapunov, check_adaptive_super_twisting, check_adaptive_super_twisting_law,
    check_gain_interval, check_plestan_gain, check_reaching_law, check_super_twisting,
};

fn power(alpha: f64) -> PowerRateReachingLaw<f64> {
    PowerRateReachingLaw::new(PowerRateParams { alpha }).unwrap()
}

fn layer(phi: f64, k: f64) -> BoundaryLayerReachingLaw<f64> {
    BoundaryLayerReachingLaw::new(BoundaryLayerParams { phi, k }).unwrap()
}

fn st(k1: f64, k2: f64) -> SuperTwistingReachingLaw<f64> {
    SuperTwistingReachingLaw::new(SuperTwistingParams { k1, k2 }).unwrap()
}

#[test]
fn power_rate_meets_its_guarantee() {
    for alpha in [0.1, 0.5, 0.9] {
        let report = check_reaching_law::<_, _, 2>(
            &power(alpha),
            &power(alpha),
            &ReachingCheckConfig::default(),
        )
        .unwrap_or_else(|e| panic!("α = {alpha}:\n{e}"));
        assert!(
            report
                .tally(Property::ReachingTime)
                .is_some_and(|t| t.evaluations > 0)
        );
    }
}

#[test]
fn boundary_layer_meets_its_guarantee() {
    for (phi, k) in [(0.05, 0.0), (0.5, 2.0), (2.0, 0.1)] {
        let law = layer(phi, k);
        let report = check_reaching_law::<_, _, 2>(&law, &law, &ReachingCheckConfig::default())
            .unwrap_or_else(|e| panic!("Φ = {phi}, k = {k}:\n{e}"));
        assert!(
            report
                .tally(Property::ReachingTime)
                .is_some_and(|t| t.evaluations > 0)
        );
    }
}

/// Disturbances past the gain (K ≤ δ < K + kΦ: the default config keeps δ ≤ 0.9K), where
/// the band is still inside the layer: with K ∈ [1, 2], Φ = 0.5, k = 2 every δ = ρK with
/// ρ ∈ [1, 1.5] is in that range.
#[test]
fn boundary_layer_meets_its_guarantee_past_its_gain() {
    let law = layer(0.5, 2.0);
    let config = ReachingCheckConfig {
        gain: (1.0, 2.0),
        disturbance_ratio: (1.0, 1.5),
        ..ReachingCheckConfig::default()
    };
    let report =
        check_reaching_law::<_, _, 2>(&law, &law, &config).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report
            .tally(Property::ReachingTime)
            .is_some_and(|t| t.evaluations > 0)
    );
}

/// Claims the power-rate law rejects δ exactly (band 0) instead of (δ/K)^{1/α}.
struct NarrowBand(PowerRateReachingLaw<f64>);
impl ReachingLaw<f64, 2> for NarrowBand {
    type State = ();
    fn rate(&self, s: &SVector<f64, 2>, ctx: &ReachingContext<'_, f64, 2>) -> SVector<f64, 2> {
        self.0.rate(s, ctx)
    }
}
impl ReachingGuarantee<f64> for NarrowBand {
    fn reaching_speed(&self, gain: f64, x: f64) -> f64 {
        self.0.reaching_speed(gain, x)
    }
    fn is_continuous(&self) -> bool {
        true
    }
    fn band(&self, _: f64, _: f64) -> Option<f64> {
        Some(0.0)
    }
}

#[test]
fn a_power_rate_claiming_a_narrower_band_is_rejected() {
    let law = NarrowBand(power(0.5));
    let err = check_reaching_law::<_, _, 2>(&law, &law, &ReachingCheckConfig::default())
        .expect_err("below (δ/K)^{1/α} the disturbance wins");
    let c = err.counterexample().expect("a counterexample");
    assert!(
        matches!(
            c.property,
            Property::ReachingCondition | Property::ReachingTime
        ),
        "{c}"
    );
}

/// Claims the boundary layer reaches like sgn (g = K): false inside the layer.
struct LayerAsSign(BoundaryLayerReachingLaw<f64>);
impl ReachingLaw<f64, 2> for LayerAsSign {
    type State = ();
    fn rate(&self, s: &SVector<f64, 2>, ctx: &ReachingContext<'_, f64, 2>) -> SVector<f64, 2> {
        self.0.rate(s, ctx)
    }
}
impl ReachingGuarantee<f64> for LayerAsSign {
    fn reaching_speed(&self, gain: f64, _: f64) -> f64 {
        gain
    }
    fn is_continuous(&self) -> bool {
        true
    }
}

#[test]
fn a_boundary_layer_claiming_sign_speed_is_rejected() {
    let law = LayerAsSign(layer(0.5, 0.0));
    let err = check_reaching_law::<_, _, 2>(&law, &law, &ReachingCheckConfig::default())
        .expect_err("inside the layer the speed is K|s|/Φ < K");
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::LyapunovDecrease, "{c}");
}

#[test]
fn super_twisting_meets_moreno_osorio() {
    // k2 > L + 2L²/k1² for L ≤ 1: k1 = 1.5, k2 = 2.0 (threshold at L = 1: 1 + 2/2.25 = 1.89).
    for (k1, k2) in [(1.5, 2.0), (5.0, 1.2), (0.5, 9.0)] {
        let law = st(k1, k2);
        let report = check_super_twisting(&law, &law, &SuperTwistingCheckConfig::default())
            .unwrap_or_else(|e| panic!("k1 = {k1}, k2 = {k2}:\n{e}"));
        println!("k1 = {k1}, k2 = {k2}: {report}");
        for p in [
            Property::SuperTwistingLyapunovDecrease,
            Property::SuperTwistingReachingTime,
        ] {
            assert!(report.tally(p).is_some_and(|t| t.evaluations > 0), "{p}");
        }
    }
}

/// Claims the unperturbed certificate whatever L: wrong once k2 ≤ L.
struct IgnoresPerturbation(SuperTwistingReachingLaw<f64>);
impl SuperTwistingGuarantee for IgnoresPerturbation {
    fn certificate(&self, _: f64) -> Option<SuperTwistingCertificate<f64>> {
        self.0.certificate(0.0)
    }
}

#[test]
fn super_twisting_gains_violating_the_condition_are_rejected() {
    // k2 = 0.5 < L for L ∈ (0.5, 1]: the perturbation's derivative beats v̇ = −k2 sgn(s).
    let law = st(1.5, 0.5);
    let config = SuperTwistingCheckConfig {
        lipschitz: (0.6, 1.0),
        ..Default::default()
    };
    // The law's own certificate makes no claim there …
    assert!(law.certificate(0.6).is_none());
    check_super_twisting(&law, &law, &config).expect("no claim, nothing to refute");
    // … and one that claims the unperturbed γ is refuted.
    let err = check_super_twisting(&law, &IgnoresPerturbation(law), &config)
        .expect_err("k2 < L cannot be robust");
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert!(
        matches!(
            c.property,
            Property::SuperTwistingLyapunovDecrease | Property::SuperTwistingReachingTime
        ),
        "{c}"
    );
    assert!(c.input("L").is_some());
}

fn ast_params() -> AdaptiveSuperTwistingParams<f64> {
    AdaptiveSuperTwistingParams {
        omega1: 20.0,
        gamma1: 2.0,
        mu: 0.05,
        alpha_min: 0.05,
        epsilon: 1.0,
        eta: 0.5,
        alpha0: 0.1,
    }
}

#[test]
fn adaptive_super_twisting_keeps_its_gain_bounded_and_reaches_the_band() {
    let law = AdaptiveSuperTwistingReachingLaw::new(ast_params()).unwrap();
    let report =
        check_adaptive_super_twisting_law(&law, &AdaptiveSuperTwistingCheckConfig::default())
            .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report
            .tally(Property::GainBounded)
            .is_some_and(|t| t.evaluations > 0)
    );
}

/// The gain only grows (no sgn(|s| − μ)): it winds up.
struct OnlyGrows(AdaptiveSuperTwistingReachingLaw<f64>);
impl ReachingLaw<f64, 1> for OnlyGrows {
    type State = (SVector<f64, 1>, SVector<f64, 1>);
    fn initial_state(&self) -> Self::State {
        ReachingLaw::<f64, 1>::initial_state(&self.0)
    }
    fn rate(
        &self,
        s: &SVector<f64, 1>,
        ctx: &ReachingContext<'_, f64, 1, Self::State>,
    ) -> SVector<f64, 1> {
        self.0.rate(s, ctx)
    }
    fn state_rate(
        &self,
        s: &SVector<f64, 1>,
        ctx: &ReachingContext<'_, f64, 1, Self::State>,
    ) -> Self::State {
        let (vd, _) = self.0.state_rate(s, ctx);
        (vd, SVector::repeat(self.0.adaptation_speed()))
    }
}

#[test]
fn an_adaptive_super_twisting_that_only_grows_winds_up() {
    let law = OnlyGrows(AdaptiveSuperTwistingReachingLaw::new(ast_params()).unwrap());
    let err = check_adaptive_super_twisting(
        &law,
        &ast_params(),
        &AdaptiveSuperTwistingCheckConfig::default(),
    )
    .expect_err("α grows for ever");
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::GainBounded, "{c}");
}

fn sigma(k0: f64) -> SigmaModification<f64> {
    SigmaModification::new(SigmaModificationParams {
        xi: 2.5,
        sigma: 0.5,
        k0,
        initial: 1.0,
    })
    .unwrap()
}

#[test]
fn sigma_modification_stays_in_its_interval() {
    let report = check_gain_interval::<_, 2>(&sigma(3.0), &GainIntervalCheckConfig::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report
            .tally(Property::GainBounded)
            .is_some_and(|t| t.evaluations > 0)
    );
}

/// The leakage with the wrong sign: K̇ = ξ(sY + σ(K − K0)) diverges.
#[derive(Clone, Copy)]
struct AntiLeak(SigmaModification<f64>);
impl AdaptationLaw<f64, 2> for AntiLeak {
    type State = SVector<f64, 2>;
    fn initial_state(&self) -> SVector<f64, 2> {
        AdaptationLaw::<f64, 2>::initial_state(&self.0)
    }
    fn gain(&self, k: &SVector<f64, 2>) -> SVector<f64, 2> {
        *k
    }
    fn state_rate(
        &self,
        k: &SVector<f64, 2>,
        s: &SVector<f64, 2>,
        y: &SVector<f64, 2>,
    ) -> SVector<f64, 2> {
        let p = self.0.params();
        SVector::from_fn(|i, _| p.xi * (s[i] * y[i] + p.sigma * (k[i] - p.k0)))
    }
}
impl GainIntervalGuarantee<2> for AntiLeak {
    fn gain_interval(&self, initial: f64, m: f64) -> (f64, f64) {
        self.0.gain_interval(initial, m)
    }
}

#[test]
fn a_sigma_modification_with_the_wrong_sign_is_rejected() {
    let err =
        check_gain_interval::<_, 2>(&AntiLeak(sigma(3.0)), &GainIntervalCheckConfig::default())
            .expect_err("anti-leakage is unbounded");
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::GainBounded, "{c}");
    assert!(
        c.note.contains("upper end") || c.note.contains("lower end"),
        "{c}"
    );
}

fn projected(inner: SigmaModification<f64>) -> Projection<f64, SigmaModification<f64>> {
    Projection::new(ProjectionParams {
        k_min: 2.0,
        k_max: 6.0,
        inner,
    })
    .unwrap()
}

#[test]
fn projection_keeps_the_gain_in_its_interval() {
    // The σ-modification alone would leave [2, 6] (K0 = 0, M/σ = 10).
    let report =
        check_gain_interval::<_, 2>(&projected(sigma(0.0)), &GainIntervalCheckConfig::default())
            .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report
            .tally(Property::GainBounded)
            .is_some_and(|t| t.evaluations > 0)
    );
}

/// A projection that forgets the lower end.
#[derive(Clone, Copy)]
struct UpperOnly(Projection<f64, SigmaModification<f64>>);
impl AdaptationLaw<f64, 2> for UpperOnly {
    type State = SVector<f64, 2>;
    fn initial_state(&self) -> SVector<f64, 2> {
        AdaptationLaw::<f64, 2>::initial_state(&self.0)
    }
    fn gain(&self, k: &SVector<f64, 2>) -> SVector<f64, 2> {
        k.map(|x| x.min(self.0.params().k_max))
    }
    fn state_rate(
        &self,
        k: &SVector<f64, 2>,
        s: &SVector<f64, 2>,
        y: &SVector<f64, 2>,
    ) -> SVector<f64, 2> {
        let rho = self.0.inner().state_rate(k, s, y);
        SVector::from_fn(|i, _| {
            if k[i] >= self.0.params().k_max && rho[i] > 0.0 {
                0.0
            } else {
                rho[i]
            }
        })
    }
}
impl GainIntervalGuarantee<2> for UpperOnly {
    fn gain_interval(&self, _: f64, _: f64) -> (f64, f64) {
        (self.0.params().k_min, self.0.params().k_max)
    }
}

#[test]
fn a_projection_without_its_lower_end_is_rejected() {
    let err = check_gain_interval::<_, 2>(
        &UpperOnly(projected(sigma(0.0))),
        &GainIntervalCheckConfig::default(),
    )
    .expect_err("K leaves [K_min, K_max] downwards");
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::GainBounded, "{c}");
    assert!(
        c.note.contains("lower end") || c.relation == slidemode::verify::Relation::AtLeast,
        "{c}"
    );
}

fn plestan() -> PlestanAdaptiveGain<f64> {
    PlestanAdaptiveGain::new(PlestanGainParams {
        k_bar: 10.0,
        epsilon: 0.05,
        mu: 0.2,
        initial: 1.0,
    })
    .unwrap()
}

#[test]
fn plestan_gain_stays_bounded() {
    let report = check_plestan_gain(&plestan(), &plestan(), &PlestanCheckConfig::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        report
            .tally(Property::GainBounded)
            .is_some_and(|t| t.evaluations > 0)
    );
}

/// Below μ the gain keeps decreasing (K̇ = −μ): it leaves its floor.
struct NoFloor(PlestanAdaptiveGain<f64>);
impl AdaptationLaw<f64, 1> for NoFloor {
    type State = SVector<f64, 1>;
    fn initial_state(&self) -> SVector<f64, 1> {
        AdaptationLaw::<f64, 1>::initial_state(&self.0)
    }
    fn gain(&self, k: &SVector<f64, 1>) -> SVector<f64, 1> {
        *k
    }
    fn state_rate(
        &self,
        k: &SVector<f64, 1>,
        s: &SVector<f64, 1>,
        _: &SVector<f64, 1>,
    ) -> SVector<f64, 1> {
        let p = self.0.params();
        SVector::from_fn(|i, _| p.k_bar * s[i].abs() * sign(s[i].abs() - p.epsilon) + 0.0 * k[i])
    }
}

#[test]
fn a_plestan_gain_without_its_floor_is_rejected() {
    let err = check_plestan_gain(
        &NoFloor(plestan()),
        &plestan(),
        &PlestanCheckConfig::default(),
    )
    .expect_err("the gain falls below min(K(0), μ)");
    let c = err.counterexample().expect("a counterexample");
    assert_eq!(c.property, Property::GainBounded, "{c}");
    assert_eq!(c.relation, slidemode::verify::Relation::AtLeast, "{c}");
}

fn paper_law() -> ModifiedReachingLaw<f64> {
    ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::Sign)).unwrap()
}

#[test]
fn theorem1_holds_for_sigma_modification_with_k0_below_the_ideal_gain() {
    // −σK̃(K̂ − K0) ≤ 0 when K0 ≤ K1 ≤ K̂.
    let config = AdaptiveCheckConfig {
        eta: 0.001,
        ideal_gain: (0.5, 20.0),
        gain_region: GainRegion::AtLeastIdeal,
        ..Default::default()
    };
    check_adaptive_lyapunov::<_, _, 2>(&paper_law(), &sigma(0.4), &config)
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn theorem1_fails_for_sigma_modification_with_k0_above_the_ideal_gain() {
    // K0 = 30 > K1: for K1 < K̂ < K0 the leakage raises V.
    let config = AdaptiveCheckConfig {
        eta: 0.001,
        ideal_gain: (0.5, 20.0),
        gain_region: GainRegion::Any,
        sliding: (1e-6, 1e-3),
        ..Default::default()
    };
    let err = check_adaptive_lyapunov::<_, _, 2>(&paper_law(), &sigma(30.0), &config)
        .expect_err("the leakage term is positive between K1 and K0");
    assert_eq!(
        err.counterexample().expect("a counterexample").property,
        Property::AdaptiveLyapunovDecrease
    );
}

#[test]
fn theorem1_holds_for_projected_eq17_with_the_ideal_gain_inside() {
    let law = Projection::new(ProjectionParams {
        k_min: 0.0,
        k_max: 60.0,
        inner: DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap(),
    })
    .unwrap();
    let config = AdaptiveCheckConfig {
        eta: 0.001,
        ideal_gain: (0.1, 20.0),
        gain: (1e-6, 80.0),
        gain_region: GainRegion::AtLeastIdeal,
        sliding_region: SlidingRegion::Anywhere,
        ..Default::default()
    };
    check_adaptive_lyapunov::<_, _, 2>(&paper_law(), &law, &config)
        .unwrap_or_else(|e| panic!("{e}"));
}

/// The gain Lyapunov terms V̇_K = K̃·K̇/ξ (σ-modification, ξ = 2.5) and K̃·K̇/K̄
/// (Plestan, K̄ = 10) by hand, a projection keeping its inner law's term and clamping
/// the sampled states into [K_min, K_max].
#[test]
fn the_gain_lyapunov_terms_by_hand() {
    use slidemode::verify::AdaptationGuarantee;
    let (error, rate) = (SVector::from([1.0, 2.0]), SVector::from([3.0, -0.5]));
    // K̃·K̇ = 3 − 1 = 2.
    assert_eq!(sigma(0.0).gain_lyapunov_rate(&error, &rate), 0.8);
    assert_eq!(plestan().gain_lyapunov_rate(&error, &rate), 0.2);
    let projected = Projection::new(ProjectionParams {
        k_min: 0.5,
        k_max: 4.0,
        inner: sigma(0.0),
    })
    .unwrap();
    assert_eq!(projected.gain_lyapunov_rate(&error, &rate), 0.8);
    let sample = SVector::from([0.1, 9.0]);
    assert_eq!(sigma(0.0).admissible_state(&sample), sample);
    assert_eq!(plestan().admissible_state(&sample), sample);
    assert_eq!(
        projected.admissible_state(&sample),
        SVector::from([0.5, 4.0])
    );
}

// ---------------------------------------------------------------------------------
// check_gain_interval_case by hand: one joint, the interval [0, 10] claimed, M = 5,
// h = 10 s / 2000 = 0.005 s (GainIntervalCheckConfig::default()).
// ---------------------------------------------------------------------------------

/// A hand-written adaptation of one joint: K̇ = rate(K, sY), gain(K) = handed_out(K), and
/// the claim K ∈ [0, 10] (the Plestan tests below use it too, against plestan()'s claim;
/// there Y = sgn s, so sY = |s|).
#[derive(Clone, Copy)]
struct HandGain {
    rate: fn(f64, f64) -> f64,
    handed_out: fn(f64) -> f64,
}

impl AdaptationLaw<f64, 1> for HandGain {
    type State = SVector<f64, 1>;
    fn initial_state(&self) -> SVector<f64, 1> {
        SVector::from([1.0])
    }
    fn gain(&self, k: &SVector<f64, 1>) -> SVector<f64, 1> {
        k.map(self.handed_out)
    }
    fn state_rate(
        &self,
        k: &SVector<f64, 1>,
        s: &SVector<f64, 1>,
        y: &SVector<f64, 1>,
    ) -> SVector<f64, 1> {
        SVector::from([(self.rate)(k[0], s[0] * y[0])])
    }
}

impl GainIntervalGuarantee<1> for HandGain {
    fn gain_interval(&self, _: f64, _: f64) -> (f64, f64) {
        (0.0, 10.0)
    }
}

/// K(0), the drive's a (sY = a·M when ω = 0, a·M·sin(ωt + φ) otherwise), ω and φ.
fn gain_case(k0: f64, a: f64, omega: f64, phase: f64) -> slidemode::verify::GainIntervalCase<1> {
    slidemode::verify::GainIntervalCase {
        initial: SVector::from([k0]),
        amplitude: SVector::from([a]),
        omega: SVector::from([omega]),
        phase: SVector::from([phase]),
    }
}

fn check_hand_gain(
    law: HandGain,
    case: &slidemode::verify::GainIntervalCase<1>,
) -> (
    Result<(), slidemode::verify::Counterexample>,
    slidemode::verify::Report,
) {
    let mut report = slidemode::verify::Report::default();
    let config = GainIntervalCheckConfig::default();
    let result = slidemode::verify::check_gain_interval_case(&law, &config, case, &mut report);
    (result, report)
}

/// K̇ = 5 − K points inwards at both ends (slack |K̇| = 5 there); from K(0) = 4 the run's
/// tightest point is its start, min(4 − 0, 10 − 4) + tol with tol = 1e-9·(1 + 10).
#[test]
fn the_gain_interval_slack_by_hand() {
    let law = HandGain {
        rate: |k, _| 5.0 - k,
        handed_out: |k| k,
    };
    let (result, report) = check_hand_gain(law, &gain_case(4.0, 1.0, 0.0, 0.0));
    result.unwrap();
    let slack = report.tally(Property::GainBounded).unwrap().min_slack;
    assert!((slack - (4.0 + 1.1e-8)).abs() < 1e-12, "{slack}");
}

/// The state K stays put but the gain handed out is 2K − 5: outside [0, 10] at once for
/// K(0) = 1 (−3, below) and K(0) = 8 (11, above).
#[test]
fn a_gain_handed_out_beyond_the_interval_is_rejected_at_the_start() {
    let law = HandGain {
        rate: |_, _| 0.0,
        handed_out: |k| 2.0 * k - 5.0,
    };
    for (k0, value, relation, bound) in [
        (1.0, -3.0, Relation::AtLeast, 0.0),
        (8.0, 11.0, Relation::AtMost, 10.0),
    ] {
        let (result, _) = check_hand_gain(law, &gain_case(k0, 0.5, 0.0, 0.0));
        let c = result.unwrap_err();
        assert_eq!(c.property, Property::GainBounded, "{c}");
        assert_eq!(c.measured, ("gain(K)ᵢ", value), "{c}");
        assert_eq!((c.relation, c.bound), (relation, bound), "{c}");
        assert_eq!(c.input("t"), Some(&0.0.into()));
        assert_eq!(c.input("K(0)"), Some(&vec![k0].into()));
        assert_eq!(c.input("drive amplitude a·M"), Some(&vec![2.5].into()));
    }
}

/// K̇ = 0.04·|sY|·(M − |sY|) vanishes at the sampled drives ±M and 0, so the pointwise check
/// passes, but a constant drive sY = 0.5·M = 2.5 raises K at 0.25 /s: from K(0) = 9 the
/// increments Δ = 0.25·h = 0.00125 are exact (a constant rate), and the state may pass
/// 10 by one increment (+ tol) before it is a counterexample: K₈₀₁ = 10.00125 is allowed,
/// K₈₀₂ = 10.0025 at t = 802·h = 4.01 s is not. With φ = 0, ω = 0 means a constant drive
/// (sin φ = 0 would be no drive at all).
#[test]
fn a_gain_pushed_out_between_the_sampled_drives_is_caught_by_the_run() {
    let law = HandGain {
        rate: |_, d| 0.04 * d.abs() * (5.0 - d.abs()),
        handed_out: |k| k.clamp(0.0, 10.0),
    };
    let (result, _) = check_hand_gain(law, &gain_case(9.0, 0.5, 0.0, 0.0));
    let c = result.unwrap_err();
    assert_eq!(c.measured.0, "Kᵢ(t)", "{c}");
    assert!((c.measured.1 - 10.0025).abs() < 1e-9, "{c}");
    assert_eq!((c.relation, c.bound), (Relation::AtMost, 10.0), "{c}");
    let Some(slidemode::verify::Value::Scalar(t)) = c.input("t") else {
        panic!("{c}")
    };
    assert!((t - 4.01).abs() < 1e-9, "{c}");
    // A drive that stays at ±M (a = 1) or 0 (a = 0) never pushes it.
    for a in [1.0, -1.0, 0.0] {
        check_hand_gain(law, &gain_case(9.0, a, 0.0, 0.0))
            .0
            .unwrap();
    }
}

/// K̇ = sY (the signed drive, not |sY|) leaves [0, 10] at its lower end under sY = −M: the
/// pointwise check finds it there first (it checks K = lo with sY = M, −M, 0, then K = hi).
#[test]
fn a_gain_that_falls_under_a_negative_drive_is_rejected_at_the_lower_end() {
    let law = HandGain {
        rate: |_, d| d,
        handed_out: |k| k,
    };
    let (result, _) = check_hand_gain(law, &gain_case(5.0, 1.0, 0.0, 0.0));
    let c = result.unwrap_err();
    assert_eq!(c.measured, ("K̇ᵢ", -5.0), "{c}");
    assert_eq!((c.relation, c.bound), (Relation::AtLeast, 0.0), "{c}");
    assert_eq!(c.input("Kᵢ"), Some(&0.0.into()));
    assert_eq!(c.input("sᵢYᵢ"), Some(&(-5.0).into()));
    assert_eq!(&*c.note, "at the lower end the gain still decreases");
}

/// The same push through the sinusoid's branch: sY = a·M·sin(ωt + φ) with ω = 1e-9 and
/// φ = π/2 stays 2.5 (to 1e-17) over the run, and K̇ = c·sY·(M² − sY²) with
/// c = 1/187.5 is 0.25 /s there (and 0 at ±M, 0): the same counterexample at t = 4.01 s.
/// A phase taken with the wrong sign would drive K down instead, and pass.
#[test]
fn a_sinusoidal_drive_is_applied_with_its_frequency_and_phase() {
    let law = HandGain {
        rate: |_, d| d * (25.0 - d * d) / 187.5,
        handed_out: |k| k.clamp(0.0, 10.0),
    };
    let case = gain_case(9.0, 0.5, 1e-9, core::f64::consts::FRAC_PI_2);
    let c = check_hand_gain(law, &case).0.unwrap_err();
    assert_eq!(c.measured.0, "Kᵢ(t)", "{c}");
    let Some(slidemode::verify::Value::Scalar(t)) = c.input("t") else {
        panic!("{c}")
    };
    assert!((t - 4.01).abs() < 1e-9, "{c}");
    assert_eq!(c.input("ω"), Some(&vec![1e-9].into()));
}

// ---------------------------------------------------------------------------------
// check_plestan_case by hand: the claim is plestan() (K̄ = 10, ε = 0.05, μ = 0.2), h =
// 2e-4 s (PlestanCheckConfig::default()), δ = 1, K(0) = k0_ratio·δ.
// ---------------------------------------------------------------------------------

fn plestan_case(
    s0: f64,
    k0_ratio: f64,
    amplitude: f64,
    omega: f64,
    phase: f64,
) -> slidemode::verify::PlestanCase {
    slidemode::verify::PlestanCase {
        s0,
        k0_ratio,
        delta: 1.0,
        amplitude,
        omega,
        phase,
    }
}

fn check_hand_plestan(
    law: HandGain,
    case: &slidemode::verify::PlestanCase,
) -> (
    Result<(), slidemode::verify::Counterexample>,
    slidemode::verify::Report,
) {
    let mut report = slidemode::verify::Report::default();
    let config = PlestanCheckConfig::default();
    let result =
        slidemode::verify::check_plestan_case(&law, &plestan(), &config, case, &mut report);
    (result, report)
}

/// hi = max(k0, δ + (K̄s0² + (k0 − δ)²)^{1/2}, δ + (K̄ε² + (δ − min(k0, μ))²)^{1/2}) and the
/// upper tolerance 1e-6·hi + K̄·max(|s0|, ε)·h; from s0 = 0.01, k0 = 2: hi = 1 + √1.001.
fn plestan_hi(s0: f64, k0: f64) -> (f64, f64) {
    let hi = k0
        .max(1.0 + (10.0 * s0 * s0 + (k0 - 1.0) * (k0 - 1.0)).sqrt())
        .max(1.0 + (10.0 * 0.05 * 0.05 + (1.0 - k0.min(0.2)).powi(2)).sqrt());
    (hi, 1e-6 * hi + 10.0 * s0.abs().max(0.05) * 2e-4)
}

/// A frozen gain K = 2 stays inside: the tightest point is the upper end, hi + tol − 2.
#[test]
fn the_plestan_slack_by_hand() {
    let frozen = HandGain {
        rate: |_, _| 0.0,
        handed_out: |k| k,
    };
    let (result, report) = check_hand_plestan(frozen, &plestan_case(0.01, 2.0, 0.0, 0.0, 0.0));
    result.unwrap();
    let (hi, tol) = plestan_hi(0.01, 2.0);
    assert!((hi - (1.0 + 1.001_f64.sqrt())).abs() < 1e-15);
    let slack = report.tally(Property::GainBounded).unwrap().min_slack;
    assert!((slack - (hi + tol - 2.0)).abs() < 1e-15, "{slack}");
}

/// K̇ = +1 from 2 passes hi + tol ≈ 2.000602 at the 4th step (2.0008, t = 8e-4 s); K̇ = −1
/// from 0.3 passes min(K(0), μ) − 1e-9 = 0.2 − 1e-9 at the 501st (0.1998, t = 0.1002 s).
#[test]
fn a_plestan_gain_leaving_either_end_is_rejected_where_and_when_it_leaves() {
    let rising = HandGain {
        rate: |_, _| 1.0,
        handed_out: |k| k,
    };
    let c = check_hand_plestan(rising, &plestan_case(0.01, 2.0, 0.5, 0.0, 0.0))
        .0
        .unwrap_err();
    assert_eq!(c.property, Property::GainBounded, "{c}");
    assert!((c.measured.1 - 2.0008).abs() < 1e-12, "{c}");
    assert_eq!(
        (c.relation, c.bound),
        (Relation::AtMost, plestan_hi(0.01, 2.0).0),
        "{c}"
    );
    assert!(
        matches!(c.input("t"), Some(slidemode::verify::Value::Scalar(t)) if (t - 8e-4).abs() < 1e-15),
        "{c}"
    );
    assert_eq!(c.input("K(0)"), Some(&2.0.into()));
    assert_eq!(c.input("F̃ amplitude"), Some(&0.5.into()));
    let falling = HandGain {
        rate: |_, _| -1.0,
        handed_out: |k| k,
    };
    let c = check_hand_plestan(falling, &plestan_case(0.01, 0.3, 0.0, 0.0, 0.0))
        .0
        .unwrap_err();
    assert!((c.measured.1 - 0.1998).abs() < 1e-12, "{c}");
    assert_eq!((c.relation, c.bound), (Relation::AtLeast, 0.2), "{c}");
    assert!(
        matches!(c.input("t"), Some(slidemode::verify::Value::Scalar(t)) if (t - 0.1002).abs() < 1e-12),
        "{c}"
    );
}

/// The gain handed out is 0, so ṡ = F̃(t) = a·δ (constant, or sin(ωt + φ) with ω = 1e-9,
/// φ = π/2: the same to 1e-17), and K̇ = sY = |s| = s (Y = sgn s, s > 0 here): K(t) = k0 + s0·t + aδt²/2, a polynomial RK4
/// integrates exactly. From s0 = 0.01, k0 = 2, a = 1 it passes hi + tol at the first step
/// n with 0.01·t + t²/2 > hi + tol − 2, t = n·h.
#[test]
fn the_plestan_disturbance_drives_s_as_configured() {
    let integrating = HandGain {
        rate: |_, drive| drive,
        handed_out: |_| 0.0,
    };
    let (hi, tol) = plestan_hi(0.01, 2.0);
    let k = |t: f64| 2.0 + 0.01 * t + 0.5 * t * t;
    let n = (0..).find(|&n| k(f64::from(n) * 2e-4) > hi + tol).unwrap();
    for case in [
        plestan_case(0.01, 2.0, 1.0, 0.0, 0.0),
        plestan_case(0.01, 2.0, 1.0, 1e-9, core::f64::consts::FRAC_PI_2),
    ] {
        let c = check_hand_plestan(integrating, &case).0.unwrap_err();
        assert_eq!(c.relation, Relation::AtMost, "{c}");
        let Some(slidemode::verify::Value::Scalar(t)) = c.input("t") else {
            panic!("{c}")
        };
        assert!(
            (t - f64::from(n) * 2e-4).abs() < 1e-12,
            "{c}\nexpected step {n}"
        );
        assert!((c.measured.1 - k(*t)).abs() < 1e-9, "{c}");
    }
}

/// The state may cross an end by the largest step taken *from inside*, not by a step
/// taken outside. K̇ = 0.25 below 10, 0 at 10 (the pointwise check sees an inward rate),
/// 0.25 again just outside and −15000 from 10.0015: from K(0) = 9.9995 the first step
/// (from inside, 0.00125) crosses to 10.00075, allowed; the second, from outside, has
/// RK4 stages 0.25, 0.25, 0.25, −15000 and lands at 10.00075 + h/6·(1.25 − 15000) ≈ −2.498:
/// 2.5 below the lower end, far more than 0.00125 — a counterexample at t = 2h = 0.01 s.
#[test]
fn a_step_taken_outside_does_not_widen_the_allowed_overshoot() {
    let law = HandGain {
        rate: |k, _| {
            if k == 10.0 {
                0.0
            } else if k >= 10.0015 {
                -15000.0
            } else {
                0.25
            }
        },
        handed_out: |k| k.clamp(0.0, 10.0),
    };
    let c = check_hand_gain(law, &gain_case(9.9995, 1.0, 0.0, 0.0))
        .0
        .unwrap_err();
    assert_eq!(c.measured.0, "Kᵢ(t)", "{c}");
    let expected = 9.9995 + 0.00125 + 0.005 / 6.0 * (1.25 - 15000.0);
    assert!((c.measured.1 - expected).abs() < 1e-9, "{c}");
    assert_eq!((c.relation, c.bound), (Relation::AtLeast, 0.0), "{c}");
    let Some(slidemode::verify::Value::Scalar(t)) = c.input("t") else {
        panic!("{c}")
    };
    assert!((t - 0.01).abs() < 1e-12, "{c}");
}

/// A case that starts on the surface without disturbance stays there (sgn 0 = 0: ṡ = 0,
/// K̇ = K̄·0 = 0): Plestan's own law passes with K = K(0) = 2 throughout, the slack that of
/// the upper end, hi + tol − 2 with hi = max(2, 1 + √(0 + 1), ·) = 2.
#[test]
fn a_plestan_case_on_the_surface_stays_there() {
    let mut report = slidemode::verify::Report::default();
    let config = PlestanCheckConfig::default();
    let case = plestan_case(0.0, 2.0, 0.0, 0.0, 0.0);
    slidemode::verify::check_plestan_case(&plestan(), &plestan(), &config, &case, &mut report)
        .unwrap();
    let (hi, tol) = plestan_hi(0.0, 2.0);
    assert_eq!(hi, 2.0);
    let slack = report.tally(Property::GainBounded).unwrap().min_slack;
    assert!((slack - tol).abs() < 1e-15, "{slack} vs {tol}");
}

/// A frozen gain K = 0.3 near the floor min(K(0), μ) = 0.2: the lower end is the tightest,
/// slack K − 0.2 + 1e-9. With δ = 2 and a = 0.5 a rising gain's counterexample names
/// δ and the amplitude a·δ = 1.
#[test]
fn the_plestan_floor_slack_and_the_counterexample_inputs() {
    let frozen = HandGain {
        rate: |_, _| 0.0,
        handed_out: |k| k,
    };
    let (result, report) = check_hand_plestan(frozen, &plestan_case(0.01, 0.3, 0.0, 0.0, 0.0));
    result.unwrap();
    let slack = report.tally(Property::GainBounded).unwrap().min_slack;
    assert!((slack - (0.1 + 1e-9)).abs() < 1e-13, "{slack}");
    let rising = HandGain {
        rate: |_, _| 1.0,
        handed_out: |k| k,
    };
    let case = slidemode::verify::PlestanCase {
        delta: 2.0,
        ..plestan_case(0.01, 1.0, 0.5, 0.0, 0.0)
    };
    let c = check_hand_plestan(rising, &case).0.unwrap_err();
    assert_eq!(c.relation, Relation::AtMost, "{c}");
    assert_eq!(c.input("δ"), Some(&2.0.into()));
    assert_eq!(c.input("K(0)"), Some(&2.0.into()));
    assert_eq!(c.input("F̃ amplitude"), Some(&1.0.into()));
}
