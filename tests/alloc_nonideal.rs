//! Real actuators and sensors keep the simulation's inner loop allocation-free: the
//! stateful ones (rate limiter, delay line) carry their state in the controller's state
//! tuple, on the stack, and a run allocates only its recording's three buffers
//! (`tests/alloc_counter`).

use slidemode::controller::Instrumented;
use slidemode::plants::{ActuatorDeadZone, TorqueRateLimit, TorqueSaturation, TwoLinkArm};
use slidemode::scenario::{PaperScenario, article_controller};
use slidemode::sensors::{MeasurementDelay, NoiseParams, Quantisation, SensorNoise};
use slidemode::sim::{ClosedLoop, Integrator, SimConfig};
mod alloc_counter;

#[test]
fn stateful_wrappers_do_not_allocate_per_step() {
    assert_eq!(
        alloc_counter::allocations(|| {
            std::hint::black_box(vec![0.0f64; 4]);
        }),
        1
    );
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm).unwrap();
    let actuator = (
        TorqueRateLimit::uniform(2000.0, 1e-3).unwrap(),
        ActuatorDeadZone::uniform(0.5).unwrap(),
        TorqueSaturation::uniform(80.0).unwrap(),
    );
    let noise = SensorNoise::new(NoiseParams {
        seed: 5,
        position_std: 1e-4,
        velocity_std: 1e-2,
        band_low: 20.0,
        band_high: 200.0,
    })
    .unwrap();
    let sensor = (
        noise,
        Quantisation::encoder(65536.0, 1e-3).unwrap(),
        MeasurementDelay::<f64, 2>::of(2e-3).unwrap(),
    );
    let controller = Instrumented::new(article_controller(arm).unwrap(), actuator, sensor);
    let cl = ClosedLoop::new(sc.plant().unwrap(), controller, sc.reference());
    let y0 = cl.initial_state(sc.initial_state());
    let (n, y) = {
        let mut y = y0;
        let n = alloc_counter::allocations(|| {
            for i in 0..1000 {
                y = cl.rk4_step(i as f64 * 1e-4, &y, 1e-4).unwrap();
            }
        });
        (n, y)
    };
    assert_eq!(n, 0, "{n} allocations in 1000 RK4 steps");
    assert_ne!(y.c.1.0, y0.c.1.0, "the rate limiter's state moved");
    // Whole runs: three allocations (the recording) for 1 s and for 4 s alike.
    for t_final in [1.0, 4.0] {
        for integrator in [
            Integrator::Rk4 { step: 1e-4 },
            Integrator::SampledData {
                period: 1e-3,
                substeps: 2,
            },
        ] {
            let cfg = SimConfig::new(t_final, 0.01, integrator).unwrap();
            let mut len = 0;
            let n = alloc_counter::allocations(|| {
                len = cl.simulate(sc.initial_state(), &cfg).unwrap().len();
            });
            assert_eq!(len, (t_final * 100.0) as usize + 1);
            assert_eq!(n, 3, "{integrator:?}, t_f = {t_final}: {n} allocations");
        }
    }
}
