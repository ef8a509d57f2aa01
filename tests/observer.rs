//! The DO of Eq. (11) recovers a known constant disturbance (Lemma 2).

use nalgebra::{SMatrix, SVector, Vector2};
use slidemode::RobotModel;
use slidemode::adaptation::FixedGain;
use slidemode::controller::SlidingModeController;
use slidemode::laws::{ExponentialReachingLaw, Switching};
use slidemode::observers::DisturbanceObserver;
use slidemode::plants::{ConstantDisturbance, ModelUncertainty, PerturbedPlant};
use slidemode::reference::SinusoidalTrajectory;
use slidemode::sim::{ClosedLoop, SimConfig};
use slidemode::state::JointState;
use slidemode::surfaces::LinearSurface;

/// Unit point masses: M = I, C = 0, G = 0, so F = M0⁻¹ d = d exactly.
struct UnitMasses;

impl RobotModel<f64, 2> for UnitMasses {
    fn mass_matrix(&self, _: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::identity()
    }
    fn coriolis_matrix(&self, _: &SVector<f64, 2>, _: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn gravity(&self, _: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::zeros()
    }
}

#[test]
fn do_error_decays_as_exp_minus_kt_for_a_constant_disturbance() {
    let d = Vector2::new(3.0, -7.0);
    let k = 40.0;
    let plant = PerturbedPlant::new(UnitMasses, ModelUncertainty::none(), ConstantDisturbance(d));
    let controller = SlidingModeController::new(
        UnitMasses,
        LinearSurface::uniform(3.0).unwrap(),
        ExponentialReachingLaw::new(2.0, Switching::tanh(50.0).unwrap()).unwrap(),
        FixedGain::uniform(1.0).unwrap(),
        DisturbanceObserver::uniform(k).unwrap(),
    );
    let reference = SinusoidalTrajectory {
        center: Vector2::zeros(),
        amplitude: Vector2::new(0.5, 0.3),
        omega: Vector2::new(1.0, 2.0),
        phase: Vector2::zeros(),
    };
    let cl = ClosedLoop::new(plant, controller, reference);
    let cfg = SimConfig::new(1.0, 0.01, slidemode::sim::Integrator::Rk4 { step: 1e-4 }).unwrap();
    let traj = cl
        .simulate(
            JointState::new(Vector2::new(0.2, -0.1), Vector2::zeros()),
            &cfg,
        )
        .unwrap();
    for s in traj.iter() {
        let (f_true, f_hat) = (s.signal("F").unwrap(), s.signal("F_hat").unwrap());
        // The recorded true F equals d, and F̃(t) = F̃(0) e^{−Kt} = d e^{−Kt} (F̂(0) = 0).
        assert!((f_true - d).amax() < 1e-9, "F = {f_true} at t = {}", s.t);
        let expected = d * (-k * s.t).exp();
        assert!((f_true - f_hat - expected).amax() < 1e-6, "t = {}", s.t);
    }
    assert!((traj.last_signal("F_hat").unwrap() - d).amax() < 1e-9);
    // Under sampled data the recorded F comes from the plant's acceleration under the held
    // torque minus the nominal one: q̈ − M0⁻¹(u − C0q̇ − G0) = (u + d) − u = d as well.
    let sampled = SimConfig::new(
        1.0,
        0.01,
        slidemode::sim::Integrator::SampledData {
            period: 1e-3,
            substeps: 2,
        },
    )
    .unwrap();
    let traj = cl
        .simulate(
            JointState::new(Vector2::new(0.2, -0.1), Vector2::zeros()),
            &sampled,
        )
        .unwrap();
    assert_eq!(traj.len(), 101);
    for s in traj.iter() {
        let f_true = s.signal("F").unwrap();
        assert!((f_true - d).amax() < 1e-9, "F = {f_true} at t = {}", s.t);
    }
}
