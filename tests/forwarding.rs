//! A part used through a reference (`&law`, `&surface`, …) behaves as the part itself:
//! the same control, the same state, and its own signals reach the recording.

use nalgebra::SVector;
use slidemode::adaptation::{
    AdaptationLaw, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, Projection, ProjectionParams,
};
use slidemode::context::AppliedControl;
use slidemode::context::{Context, SignalSink};
use slidemode::controller::SlidingModeController;
use slidemode::laws::{
    ModifiedReachingLaw, ModifiedReachingLawParams, ReachingContext, ReachingLaw, Switching,
};
use slidemode::observers::{DisturbanceObserver, Observer};
use slidemode::plants::TwoLinkArm;
use slidemode::scenario::PaperScenario;
use slidemode::sim::{ClosedLoop, SimConfig};
use slidemode::surfaces::{LinearSurface, SlidingSurface, SurfaceValue};

type V = SVector<f64, 2>;

/// Each wrapper delegates to the paper's part and exposes one signal of its own.
#[derive(Clone, Copy)]
struct Tagged<P>(P);

impl SlidingSurface<f64, 2> for Tagged<LinearSurface<f64, 2>> {
    type State = ();
    fn evaluate(&self, st: &(), ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
        self.0.evaluate(st, ctx)
    }
    fn signals(&self, _: &(), sink: &mut dyn SignalSink<f64, 2>) {
        sink.signal("surface_tag", &V::repeat(1.0));
    }
}

impl ReachingLaw<f64, 2> for Tagged<ModifiedReachingLaw<f64>> {
    type State = ();
    fn rate(&self, s: &V, ctx: &ReachingContext<'_, f64, 2>) -> V {
        self.0.rate(s, ctx)
    }
    fn gain_regressor(&self, s: &V, ctx: &ReachingContext<'_, f64, 2>) -> V {
        ReachingLaw::<f64, 2>::gain_regressor(&self.0, s, ctx)
    }
    fn signals(&self, _: &(), sink: &mut dyn SignalSink<f64, 2>) {
        sink.signal("law_tag", &V::repeat(2.0));
    }
}

impl AdaptationLaw<f64, 2> for Tagged<DeadZoneAdaptiveLaw<f64>> {
    type State = V;
    fn initial_state(&self) -> V {
        AdaptationLaw::<f64, 2>::initial_state(&self.0)
    }
    fn gain(&self, k: &V) -> V {
        *k
    }
    fn state_rate(&self, k: &V, s: &V, y: &V) -> V {
        self.0.state_rate(k, s, y)
    }
    fn signals(&self, _: &V, sink: &mut dyn SignalSink<f64, 2>) {
        sink.signal("adaptation_tag", &V::repeat(3.0));
    }
}

impl Observer<f64, 2> for Tagged<DisturbanceObserver<f64, 2>> {
    type State = V;
    fn initial_state(&self, ctx: &Context<f64, 2>) -> V {
        self.0.initial_state(ctx)
    }
    fn estimate(&self, z: &V, ctx: &Context<f64, 2>) -> V {
        self.0.estimate(z, ctx)
    }
    fn state_rate(&self, z: &V, ctx: &Context<f64, 2>, applied: &AppliedControl<f64, 2>) -> V {
        self.0.state_rate(z, ctx, applied)
    }
    fn signals(&self, _: &V, _: &Context<f64, 2>, sink: &mut dyn SignalSink<f64, 2>) {
        sink.signal("observer_tag", &V::repeat(4.0));
    }
}

#[test]
fn parts_behind_references_keep_their_behaviour_and_signals() {
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm).unwrap();
    let surface = Tagged(LinearSurface::uniform(3.0).unwrap());
    let law = Tagged(
        ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(
            Switching::tanh(70.0).unwrap(),
        ))
        .unwrap(),
    );
    let adaptation = Tagged(DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap());
    let observer = Tagged(DisturbanceObserver::uniform(40.0).unwrap());
    let cfg = SimConfig::rk4(1.0, 1e-3).unwrap();
    let owned = SlidingModeController::new(arm, &surface, &law, &adaptation, &observer);
    let by_ref = ClosedLoop::new(sc.plant().unwrap(), owned, sc.reference())
        .simulate(sc.initial_state(), &cfg)
        .unwrap();
    let direct = ClosedLoop::new(
        sc.plant().unwrap(),
        SlidingModeController::new(arm, surface, law, adaptation, observer),
        sc.reference(),
    )
    .simulate(sc.initial_state(), &cfg)
    .unwrap();
    assert_eq!(by_ref, direct);
    for (name, v) in [
        ("surface_tag", 1.0),
        ("law_tag", 2.0),
        ("adaptation_tag", 3.0),
        ("observer_tag", 4.0),
    ] {
        assert_eq!(by_ref.last_signal(name), Some(&V::repeat(v)), "{name}");
    }
    // The article's parts behind references give the article's run.
    let article = slidemode::scenario::article_controller::<_, f64, 2>(arm).unwrap();
    let refs = SlidingModeController::new(
        arm,
        &article.surface,
        &article.law,
        &article.adaptation,
        &article.observer,
    );
    let a = ClosedLoop::new(sc.plant().unwrap(), refs, sc.reference())
        .simulate(sc.initial_state(), &cfg)
        .unwrap();
    let b = ClosedLoop::new(sc.plant().unwrap(), article, sc.reference())
        .simulate(sc.initial_state(), &cfg)
        .unwrap();
    assert_eq!(a, b);
}

/// Collects the signals a part sends.
struct Collect(Vec<(&'static str, V)>);

impl SignalSink<f64, 2> for Collect {
    fn signal(&mut self, name: &'static str, value: &V) {
        self.0.push((name, *value));
    }
}

#[test]
fn projection_passes_on_the_wrapped_adaptations_signals() {
    let inner = Tagged(DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper()).unwrap());
    let projected = Projection::new(ProjectionParams {
        k_min: 1.0,
        k_max: 5.0,
        inner,
    })
    .unwrap();
    let mut sink = Collect(Vec::new());
    AdaptationLaw::<f64, 2>::signals(&projected, &V::repeat(2.0), &mut sink);
    assert_eq!(sink.0, vec![("adaptation_tag", V::repeat(3.0))]);
}
