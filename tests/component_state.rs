//! Components carry their own state: the state algebra (tuples, packing), the recorded
//! signals, the shared nominal-model evaluation and the failure record of a run.

use nalgebra::{SMatrix, SVector, Vector2};
use slidemode::context::{Context, SignalSink};
use slidemode::plants::TwoLinkArm;
use slidemode::scenario::{PaperMethod, PaperScenario, article_controller};
use slidemode::sim::{ClosedLoop, FailureKind, LoopState, SimConfig, TRUE_DISTURBANCE};
use slidemode::state::{JointState, OdeState, PackedState, pack, unpack};
use slidemode::surfaces::{LinearSurface, SlidingSurface, SurfaceValue};

#[test]
fn tuple_states_add_scale_and_round_trip_through_their_values() {
    type S = ((), SVector<f64, 2>, SMatrix<f64, 2, 2>, JointState<f64, 2>);
    let a: S = (
        (),
        Vector2::new(1.0, -2.0),
        SMatrix::<f64, 2, 2>::new(1.0, 2.0, 3.0, 4.0),
        JointState::new(Vector2::new(0.5, 0.25), Vector2::new(-1.0, 8.0)),
    );
    // a + 2·a = 3·a, entry by entry.
    let b = a.axpy(2.0, &a);
    let (va, vb): (Vec<f64>, Vec<f64>) = (a.values().collect(), b.values().collect());
    assert_eq!(va.len(), 2 + 4 + 4);
    assert_eq!(a.dimension(), 10);
    for (x, y) in va.iter().zip(&vb) {
        assert_eq!(*y, 3.0 * x);
    }
    // The order: the vector, then the matrix column-major, then q and q̇.
    assert_eq!(va, [1.0, -2.0, 1.0, 3.0, 2.0, 4.0, 0.5, 0.25, -1.0, 8.0]);
    assert_eq!(S::from_values(&mut va.iter().copied()), Some(a));
    assert_eq!(S::from_values(&mut va[..9].iter().copied()), None);
    assert_eq!(a.max_abs(), 8.0);
    assert!(S::zero().values().all(|v| v == 0.0));
    let mut nan = a;
    nan.1[0] = f64::NAN;
    assert!(nan.max_abs().is_nan() && !nan.is_finite() && a.is_finite());
}

#[test]
fn the_loop_state_is_the_plants_state_then_the_controllers() {
    let y = LoopState {
        x: JointState::new(Vector2::new(0.5, 0.25), Vector2::new(-1.0, 8.0)),
        c: (Vector2::new(3.0, -4.0), ()),
    };
    let v: Vec<f64> = y.values().collect();
    assert_eq!(v, [0.5, 0.25, -1.0, 8.0, 3.0, -4.0]);
    assert_eq!(y.dimension(), 6);
    type Y = LoopState<f64, 2, (Vector2<f64>, ())>;
    assert_eq!(Y::from_values(&mut v.iter().copied()), Some(y));
    assert_eq!(Y::from_values(&mut v[..5].iter().copied()), None);
    assert_eq!(y.max_abs(), 8.0);
}

#[test]
fn packing_keeps_a_state_and_refuses_one_too_large() {
    let v = (Vector2::new(1.0, 2.0), Vector2::new(3.0, 4.0));
    let packed: PackedState<f64, 2, 2> = pack(&v).unwrap();
    assert_eq!(packed, SMatrix::<f64, 2, 2>::new(1.0, 3.0, 2.0, 4.0));
    assert_eq!(
        unpack::<f64, (SVector<f64, 2>, SVector<f64, 2>), 2, 2>(&packed),
        Some(v)
    );
    assert_eq!(pack::<f64, _, 2, 1>(&v), None);
    // A smaller state leaves the rest zero.
    let small: PackedState<f64, 2, 2> = pack(&Vector2::new(5.0, 6.0)).unwrap();
    assert_eq!(small, SMatrix::<f64, 2, 2>::new(5.0, 0.0, 6.0, 0.0));
}

#[test]
fn the_paper_loop_shares_its_nominal_model_and_gives_the_same_bits() {
    let sc = PaperScenario::<f64>::paper();
    let shared = sc.closed_loop(PaperMethod::Proposed).unwrap();
    assert!(shared.shares_nominal_model());
    let plain = ClosedLoop::new(shared.plant, shared.controller, shared.reference);
    assert!(!plain.shares_nominal_model());
    let cfg = SimConfig::rk4(2.0, 1e-3).unwrap();
    let (a, b) = (
        shared.simulate(sc.initial_state(), &cfg).unwrap(),
        plain.simulate(sc.initial_state(), &cfg).unwrap(),
    );
    assert_eq!(a, b);
    // A controller whose model differs from the plant's nominal one does not share it.
    let mut other = sc.arm;
    other.m1 *= 1.1;
    let controller = article_controller::<_, f64, 2>(TwoLinkArm::new(other).unwrap()).unwrap();
    let differs =
        ClosedLoop::new(sc.plant().unwrap(), controller, sc.reference()).sharing_nominal_model();
    assert!(!differs.shares_nominal_model());
}

#[test]
fn a_run_records_the_controllers_signals_and_the_true_disturbance() {
    let sc = PaperScenario::<f64>::paper();
    let cl = sc.closed_loop(PaperMethod::Proposed).unwrap();
    let traj = cl
        .simulate(sc.initial_state(), &SimConfig::rk4(0.5, 1e-3).unwrap())
        .unwrap();
    let names: Vec<_> = traj.signal_names().collect();
    assert_eq!(names, ["s", "u_eq", "u_sw", "F_hat", "K", TRUE_DISTURBANCE]);
    assert_eq!(traj.signal("s").unwrap().count(), traj.len());
    assert!(traj.signal("v").is_none());
    // At t = 0: s = e2 + c e1 (c = 3) and u = u_eq + u_sw, F̂(0) = 0, K̂1(0) = 0.
    let first = traj.get(0).unwrap();
    let s0 = first.e2() + first.e1() * 3.0;
    assert!((first.signal("s").unwrap() - s0).amax() < 1e-12);
    let u = first.signal("u_eq").unwrap() + first.signal("u_sw").unwrap();
    assert!((u - first.u).amax() < 1e-9 * first.u.amax());
    assert_eq!(*first.signal("F_hat").unwrap(), Vector2::zeros());
    assert_eq!(*first.signal("K").unwrap(), Vector2::zeros());
    // The adaptive gain grows (Eq. 17 with σ0 = 0 never decreases it).
    let k = traj.last_signal("K").unwrap();
    assert!(k[0] > 0.0 && k[0] == k[1]);
}

/// A surface that changes the signals it exposes after t = 0.1 s.
struct Fickle;

impl SlidingSurface<f64, 2> for Fickle {
    type State = SVector<f64, 2>;
    fn evaluate(&self, _: &SVector<f64, 2>, ctx: &Context<f64, 2>) -> SurfaceValue<f64, 2> {
        LinearSurface::uniform(3.0).unwrap().evaluate(&(), ctx)
    }
    fn state_rate(&self, _: &SVector<f64, 2>, ctx: &Context<f64, 2>) -> SVector<f64, 2> {
        SVector::repeat(ctx.t)
    }
    fn signals(&self, clock: &SVector<f64, 2>, sink: &mut dyn SignalSink<f64, 2>) {
        if clock[0] < 0.005 {
            sink.signal("early", clock);
        }
    }
}

#[test]
fn a_failed_run_names_its_time_and_keeps_the_controller_state_and_the_samples() {
    let sc = PaperScenario::<f64>::paper();
    let controller = article_controller::<_, f64, 2>(TwoLinkArm::new(sc.arm).unwrap())
        .unwrap()
        .with_surface(Fickle);
    let cl = ClosedLoop::new(sc.plant().unwrap(), controller, sc.reference());
    // ζ = t²/2 reaches 0.005 at t = 0.1 s: the signal disappears there.
    let err = cl
        .simulate(sc.initial_state(), &SimConfig::rk4(1.0, 1e-3).unwrap())
        .unwrap_err();
    assert_eq!(err.kind(), FailureKind::InconsistentSignals);
    assert!((err.time() - 0.1).abs() <= 2e-3, "t = {}", err.time());
    assert_eq!(err.trajectory().len(), (err.time() / 1e-3).round() as usize);
    // The controller state: ζ (2), the adaptive gain (2), the DO's z (2).
    assert_eq!(err.0.controller.len(), 6);
    assert!(format!("{err}").contains("signals changed"));
}
