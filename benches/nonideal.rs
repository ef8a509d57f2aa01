//! The cost of real actuators and sensors: one RK4 step of the article's closed loop,
//! ideal and through each wrapper and the realistic combination.
//!
//! `cargo bench --bench nonideal`

use criterion::{Criterion, criterion_group, criterion_main};
use slidemode::controller::Instrumented;
use slidemode::plants::{
    Actuator, ActuatorDeadZone, TorqueRateLimit, TorqueSaturation, TwoLinkArm,
};
use slidemode::scenario::{PaperScenario, article_controller};
use slidemode::sensors::{MeasurementDelay, NoiseParams, Quantisation, Sensor, SensorNoise};
use slidemode::sim::ClosedLoop;
use std::hint::black_box;

/// Benchmarks one RK4 step of the loop with `actuator` and `sensor`, from a state 0.5 s
/// into the transient.
fn step<A: Actuator<f64, 2>, S: Sensor<f64, 2>>(
    c: &mut Criterion,
    name: &str,
    actuator: A,
    sensor: S,
) {
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm).expect("valid arm");
    let controller = Instrumented::new(article_controller(arm).expect("valid"), actuator, sensor);
    let cl = ClosedLoop::new(sc.plant().expect("valid"), controller, sc.reference());
    let mut y = cl.initial_state(sc.initial_state());
    for i in 0..5000 {
        y = cl.rk4_step(i as f64 * 1e-4, &y, 1e-4).expect("finite");
    }
    c.bench_function(&format!("nonideal/rk4_step/{name}"), |b| {
        b.iter(|| cl.rk4_step(black_box(0.5), black_box(&y), 1e-4))
    });
}

fn bench(c: &mut Criterion) {
    let noise = || {
        SensorNoise::new(NoiseParams {
            seed: 11,
            position_std: 1e-4,
            velocity_std: 1e-2,
            band_low: 20.0,
            band_high: 200.0,
        })
        .expect("valid")
    };
    let sat = || TorqueSaturation::uniform(60.0).expect("valid");
    let rate = || TorqueRateLimit::uniform(2000.0, 1e-3).expect("valid");
    let dead = || ActuatorDeadZone::uniform(1.0).expect("valid");
    let encoder = || Quantisation::encoder(65536.0, 1e-3).expect("valid");
    let delay = || MeasurementDelay::<f64, 2>::of(2e-3).expect("valid");
    step(c, "ideal", (), ());
    step(c, "saturation", sat(), ());
    step(c, "rate limit", rate(), ());
    step(c, "dead zone", dead(), ());
    step(c, "noise", (), noise());
    step(c, "quantisation", (), encoder());
    step(c, "delay (2 stages)", (), delay());
    step(
        c,
        "combination",
        (sat(), rate(), dead()),
        (noise(), encoder(), delay()),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
