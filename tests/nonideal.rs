//! Actuators and sensors as they are: each wrapper against hand-computed values, its
//! parameters refused when invalid (constructed and deserialised alike), and the article's
//! closed loop under each effect.

use approx::assert_relative_eq;
use nalgebra::{SVector, Vector2};
use slidemode::controller::Instrumented;
use slidemode::dynamics::{SerialChain, load_urdf_file};
use slidemode::plants::{
    Actuator, ActuatorDeadZone, TorqueRateLimit, TorqueSaturation, TwoLinkArm,
};
use slidemode::scenario::{PaperScenario, article_controller};
use slidemode::sensors::{
    MeasurementDelay, NoiseParams, Quantisation, QuantisationParams, Sensor, SensorNoise,
};
use slidemode::sim::{ClosedLoop, Integrator, SimConfig, Trajectory};
use slidemode::state::{JointState, OdeState};

type V2 = Vector2<f64>;

/// |a − b| ≤ eps entrywise.
fn assert_close<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>, eps: f64) {
    assert!((a - b).abs().max() <= eps, "{a:?} vs {b:?} (eps {eps})");
}

fn state(q: [f64; 2], qd: [f64; 2]) -> JointState<f64, 2> {
    JointState::new(V2::from(q), V2::from(qd))
}

#[test]
fn saturation_clamps_at_the_limit_per_joint() {
    let sat = TorqueSaturation::new(slidemode::plants::SaturationParams {
        limit: V2::new(10.0, f64::INFINITY),
    })
    .unwrap();
    // Joint 1 clamps at ±10; joint 2 has no limit.
    assert_eq!(sat.torque(&V2::new(15.0, -1e9), &()), V2::new(10.0, -1e9));
    assert_eq!(sat.torque(&V2::new(-12.0, 3.0), &()), V2::new(-10.0, 3.0));
    assert_eq!(sat.torque(&V2::new(9.5, 0.0), &()), V2::new(9.5, 0.0));
}

#[test]
fn saturation_from_the_panda_urdf_effort_limits() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda_arm7.urdf");
    let chain = SerialChain::<f64, 7>::from_description(&load_urdf_file(path).unwrap()).unwrap();
    let sat = TorqueSaturation::from_chain(&chain).unwrap();
    // robots/panda_arm7.urdf: <limit effort="87.0"> on joints 1–4, "12.0" on 5–7.
    let expected = SVector::<f64, 7>::from([87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0]);
    assert_eq!(sat.limit(), &expected);
    let u = SVector::<f64, 7>::repeat(-100.0);
    assert_eq!(sat.apply(&u), -expected);
}

#[test]
fn dead_zone_removes_the_threshold() {
    let dz = ActuatorDeadZone::uniform(2.0).unwrap();
    // u − δ sgn(u) outside |u| ≤ δ, 0 inside (the boundary included).
    assert_eq!(dz.apply(&V2::new(5.0, -5.0)), V2::new(3.0, -3.0));
    assert_eq!(dz.apply(&V2::new(1.5, -2.0)), V2::new(0.0, 0.0));
    assert_eq!(dz.apply(&V2::new(2.0, 2.5)), V2::new(0.0, 0.5));
}

#[test]
fn rate_limit_ramps_at_its_slope_then_follows_with_its_lag() {
    let rl = TorqueRateLimit::uniform(50.0, 1e-3).unwrap();
    let u = V2::new(100.0, -10.0);
    // RK4 on τ̇ = clamp((u − τ)/T_a, ±R). Joint 1: (100 − τ)/1e-3 ≥ 50 while τ ≤ 99.95,
    // so τ1 = 50 t exactly (every stage's rate is the constant 50) until t = 1.999 s.
    // Joint 2: |−10 − τ|/1e-3 > 50 while |τ + 10| > 0.05, a ramp of −50 N·m/s reaching
    // −9.95 at t = 0.199 s, then the lag τ2 = −10 + 0.05 e^{−(t − 0.199)/1e-3} → −10.
    let h = 1e-4;
    let mut tau = rl.initial_state();
    assert_eq!(tau, V2::zeros());
    let f = |tau: &V2| rl.state_rate(&u, tau);
    for _ in 0..10_000 {
        let k1 = f(&tau);
        let k2 = f(&(tau + k1 * (h / 2.0)));
        let k3 = f(&(tau + k2 * (h / 2.0)));
        let k4 = f(&(tau + k3 * h));
        tau += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    // t = 1 s.
    assert_relative_eq!(tau[0], 50.0, max_relative = 1e-12);
    assert_relative_eq!(tau[1], -10.0, epsilon = 1e-12);
    assert_eq!(rl.torque(&u, &tau), tau);
    // Forward Euler with T_s = T_a (the sampled-data update): τ ← τ + clamp(u − τ, ±R T_s).
    let ts = 1e-3;
    let mut tau = V2::zeros();
    for k in 1..=3 {
        tau = tau.axpy(ts, &rl.state_rate(&u, &tau));
        assert_relative_eq!(tau[0], 0.05 * k as f64, epsilon = 1e-12);
    }
}

#[test]
fn quantisation_rounds_to_the_nearest_count() {
    let qz = Quantisation::new(QuantisationParams {
        position_step: 0.01,
        velocity_step: 0.0,
    })
    .unwrap();
    let m = qz.measure(0.0, &state([0.0149, -0.026], [0.123456, -7.0]), &());
    assert_close(&m.q, &V2::new(0.01, -0.03), 1e-15);
    assert_eq!(m.qd, V2::new(0.123456, -7.0), "Δq̇ = 0: not quantised");
    // The error is at most Δ/2 everywhere.
    for k in 0..1000 {
        let q = -1.0 + 0.002_317 * k as f64;
        let m = qz.apply(&state([q, 0.0], [0.0, 0.0]));
        assert!((m.q[0] - q).abs() <= 0.005 + 1e-15, "q = {q}");
    }
    // A 4096-count encoder read at 1 kHz: Δq = 2π/4096, Δq̇ = Δq/1e-3.
    let enc = Quantisation::<f64>::encoder(4096.0, 1e-3).unwrap();
    assert_relative_eq!(
        enc.params().position_step,
        1.533_980_787_885_64e-3,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        enc.params().velocity_step,
        1.533_980_787_885_64,
        max_relative = 1e-12
    );
}

fn noise(seed: u64) -> SensorNoise<f64, 2> {
    SensorNoise::new(NoiseParams {
        seed,
        position_std: 1e-3,
        velocity_std: 0.05,
        band_low: 20.0,
        band_high: 200.0,
    })
    .unwrap()
}

#[test]
fn noise_is_deterministic_per_seed_with_its_standard_deviation() {
    let (a, b, c) = (noise(7), noise(7), noise(8));
    let ts: Vec<f64> = (0..200_000).map(|k| k as f64 * 5e-5).collect(); // 10 s at 20 kHz
    assert!(
        ts.iter().all(|&t| a.sample(t) == b.sample(t)),
        "same seed, same noise"
    );
    assert!(
        ts.iter()
            .take(10)
            .skip(1)
            .all(|&t| a.sample(t) != c.sample(t))
    );
    // Time-averaged mean 0 and variance σ² (each of the 8 sinusoids carries σ²/8); over
    // 10 s the cross terms of sinusoids ≥ 20 Hz apart in frequency are O(1/(2π·Δf·10 s)).
    for (j, sigma) in [(0, 1e-3), (1, 0.05)] {
        for joint in 0..2 {
            let v: Vec<f64> = ts
                .iter()
                .map(|&t| {
                    let n = a.sample(t);
                    if j == 0 { n.q[joint] } else { n.qd[joint] }
                })
                .collect();
            let mean = v.iter().sum::<f64>() / v.len() as f64;
            let std = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
            assert!(mean.abs() < 0.02 * sigma, "mean {mean}");
            assert_relative_eq!(std, sigma, max_relative = 0.05);
            // Bounded by its amplitude sum σ √(2/8)·8 = 4σ.
            assert!(v.iter().all(|x| x.abs() <= 4.0 * sigma));
        }
    }
    // The measurement is x + n.
    let x = state([1.0, 2.0], [0.5, -0.5]);
    let m = a.measure(0.3, &x, &());
    let n = a.sample(0.3);
    assert_eq!(m, JointState::new(x.q + n.q, x.qd + n.qd));
}

/// The delay line of K = 4 stages of 5 ms on a ramp x = (2t, −t), q̇ = (2, −1).
fn ramp(t: f64) -> JointState<f64, 2> {
    state([2.0 * t, -t], [2.0, -1.0])
}

#[test]
fn delay_shifts_a_ramp_by_exactly_d() {
    let d = MeasurementDelay::<f64, 4>::of(0.02).unwrap();
    assert_eq!(d.stage_time(), 0.005);
    // Sampled data, T_s = d/K: the forward-Euler update is a shift register, so the
    // measurement at t_k is x(t_k − d) = x(t_{k−4}) (x(0) before t = 0).
    let ts = d.stage_time();
    let mut z = d.initial_state(0.0, &ramp(0.0));
    for k in 0..50 {
        let t = k as f64 * ts;
        let m = d.measure(t, &ramp(t), &z);
        let expected = ramp(((k as f64) - 4.0).max(0.0) * ts);
        assert_close(&m.q, &expected.q, 1e-14);
        z = z.axpy(ts, &d.state_rate(t, &ramp(t), &z));
    }
    // Continuous time (RK4, h = 0.1 ms): after the transient (e^{−t/τ}, τ = 5 ms) a lag
    // chain with mean delay d shifts a ramp by exactly d: at t = 1 s, q_m = x(1 − 0.02).
    let h = 1e-4;
    let mut z = d.initial_state(0.0, &ramp(0.0));
    let f = |t: f64, z: &_| d.state_rate(t, &ramp(t), z);
    for k in 0..10_000 {
        let t = k as f64 * h;
        let k1 = f(t, &z);
        let k2 = f(t + h / 2.0, &z.axpy(h / 2.0, &k1));
        let k3 = f(t + h / 2.0, &z.axpy(h / 2.0, &k2));
        let k4 = f(t + h, &z.axpy(h, &k3));
        z = z.axpy(h / 6.0, &k1.axpy(2.0, &k2).axpy(2.0, &k3).axpy(1.0, &k4));
    }
    let m = d.measure(1.0, &ramp(1.0), &z);
    assert_close(&m.q, &ramp(0.98).q, 1e-9);
    assert_close(&m.qd, &ramp(0.98).qd, 1e-9);
}

#[test]
fn composed_actuators_and_sensors_apply_in_order() {
    // (rate limit, dead zone, saturation) = sat ∘ dz ∘ rl; the rate limiter's state is τ.
    let chain = (
        TorqueRateLimit::uniform(1e3, 1e-3).unwrap(),
        ActuatorDeadZone::uniform(1.0).unwrap(),
        TorqueSaturation::uniform(5.0).unwrap(),
    );
    let z = (V2::new(8.0, 1.5), (), ());
    // rl gives τ = (8, 1.5); dz → (7, 0.5); sat → (5, 0.5).
    assert_eq!(chain.torque(&V2::zeros(), &z), V2::new(5.0, 0.5));
    // The rate limiter's rate is driven by the command, clamped at R = 1e3.
    assert_eq!(
        chain.state_rate(&V2::new(8.0, 2.0), &z).0,
        V2::new(0.0, 500.0)
    );
    // (noise, quantisation): quantise(x + n).
    let n = noise(1);
    let qz = Quantisation::new(QuantisationParams {
        position_step: 0.1,
        velocity_step: 0.0,
    })
    .unwrap();
    let x = state([1.0, 2.0], [0.0, 0.0]);
    let both = (n, qz);
    let m = both.measure(0.01, &x, &((), ()));
    assert_eq!(m, qz.apply(&n.measure(0.01, &x, &())));
}

#[test]
fn invalid_parameters_are_typed_errors_constructed_and_deserialised() {
    let name = |e: slidemode::ParamError| e.name;
    assert_eq!(
        name(TorqueSaturation::<f64, 2>::uniform(0.0).unwrap_err()),
        "τ_max"
    );
    assert_eq!(
        name(TorqueSaturation::<f64, 2>::uniform(f64::NAN).unwrap_err()),
        "τ_max"
    );
    assert!(name(ActuatorDeadZone::<f64, 2>::uniform(-1.0).unwrap_err()).starts_with("δ"));
    assert!(name(TorqueRateLimit::<f64, 2>::uniform(0.0, 1e-3).unwrap_err()).starts_with("R"));
    assert!(name(TorqueRateLimit::<f64, 2>::uniform(1.0, 0.0).unwrap_err()).starts_with("T_a"));
    assert!(name(MeasurementDelay::<f64, 2>::of(0.0).unwrap_err()).starts_with("d "));
    assert!(name(MeasurementDelay::<f64, 0>::of(1e-3).unwrap_err()).starts_with("K "));
    let q = |p, v| {
        Quantisation::new(QuantisationParams {
            position_step: p,
            velocity_step: v,
        })
    };
    assert!(name(q(0.0, 0.0).unwrap_err()).starts_with("Δq "));
    assert!(name(q(1e-3, -1.0).unwrap_err()).starts_with("Δq̇"));
    assert!(Quantisation::<f64>::encoder(0.0, 1e-3).is_err());
    let nz = |std: f64, lo: f64, hi: f64| {
        SensorNoise::<f64, 2>::new(NoiseParams {
            seed: 0,
            position_std: std,
            velocity_std: 0.0,
            band_low: lo,
            band_high: hi,
        })
    };
    assert!(name(nz(-1.0, 1.0, 2.0).unwrap_err()).starts_with("σ_q"));
    assert!(name(nz(1.0, 0.0, 2.0).unwrap_err()).starts_with("f_lo"));
    assert!(name(nz(1.0, 3.0, 2.0).unwrap_err()).starts_with("f_hi"));

    // Through serde: the same rules, and a round trip of good values.
    fn de<X: serde::de::DeserializeOwned>(json: &str) -> Result<X, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }
    let bad: [(Result<(), String>, &str); 8] = [
        (de::<TorqueSaturation<f64, 2>>(r#"{"limit": [10.0, -1.0]}"#).map(|_| ()), "τ_max"),
        (de::<ActuatorDeadZone<f64, 2>>(r#"{"width": [-0.1, 0.0]}"#).map(|_| ()), "δ"),
        (
            de::<TorqueRateLimit<f64, 2>>(r#"{"rate": [1.0, 1.0], "time_constant": 0.0}"#)
                .map(|_| ()),
            "T_a",
        ),
        (de::<MeasurementDelay<f64, 2>>(r#"{"delay": -0.001}"#).map(|_| ()), "d (measurement"),
        (
            de::<Quantisation<f64>>(r#"{"position_step": 0.0, "velocity_step": 0.0}"#).map(|_| ()),
            "Δq",
        ),
        (
            de::<SensorNoise<f64, 2>>(
                r#"{"seed": 1, "position_std": 1e-3, "velocity_std": 0.0, "band_low": 5.0, "band_high": 1.0}"#,
            )
            .map(|_| ()),
            "f_hi",
        ),
        (de::<TorqueSaturation<f64, 2>>(r#"{"limit": [1.0, 1.0], "x": 1}"#).map(|_| ()), "unknown field"),
        (de::<MeasurementDelay<f64, 2>>(r#"{"delay": 0.001, "stages": 3}"#).map(|_| ()), "unknown field"),
    ];
    for (result, what) in bad {
        let e = result.unwrap_err();
        assert!(e.contains(what), "{what}: {e}");
    }
    let n = noise(42);
    let back: SensorNoise<f64, 2> = de(&serde_json::to_string(&n).unwrap()).unwrap();
    assert_eq!(
        back, n,
        "the sinusoids are redrawn from the seed, bit for bit"
    );
    let rl = TorqueRateLimit::<f64, 2>::uniform(3.0, 1e-3).unwrap();
    assert_eq!(
        de::<TorqueRateLimit<f64, 2>>(&serde_json::to_string(&rl).unwrap()).unwrap(),
        rl
    );
}

/// The article's controller (§5) on the paper's arm, seen through `actuator` and `sensor`.
fn run<A, S>(actuator: A, sensor: S, cfg: &SimConfig<f64>) -> Trajectory<f64, 2>
where
    A: Actuator<f64, 2>,
    S: Sensor<f64, 2>,
{
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm).unwrap();
    let controller = Instrumented::new(article_controller(arm).unwrap(), actuator, sensor);
    ClosedLoop::new(sc.plant().unwrap(), controller, sc.reference())
        .simulate(sc.initial_state(), cfg)
        .unwrap()
}

fn max_error_after(traj: &Trajectory<f64, 2>, t: f64) -> f64 {
    traj.samples
        .iter()
        .filter(|s| s.t >= t)
        .map(|s| s.e1().abs().max())
        .fold(0.0, f64::max)
}

#[test]
fn the_closed_loop_runs_under_each_effect() {
    let rk4 = SimConfig::new(10.0, 1e-3, Integrator::Rk4 { step: 1e-4 }).unwrap();
    let ideal = run((), (), &rk4);
    let ideal_error = max_error_after(&ideal, 5.0);
    // The recorded u is the torque that reached the arm: under a 60 N·m limit, |u| ≤ 60
    // (the ideal run peaks above 100 N·m on joint 1).
    let peak = |t: &Trajectory<f64, 2>| {
        t.samples
            .iter()
            .map(|s| s.u.abs().max())
            .fold(0.0, f64::max)
    };
    assert!(peak(&ideal) > 100.0);
    let sat = run(TorqueSaturation::uniform(60.0).unwrap(), (), &rk4);
    assert_eq!(peak(&sat), 60.0);
    let cmd = sat
        .signal("u_cmd")
        .unwrap()
        .map(|u| u.abs().max())
        .fold(0.0, f64::max);
    assert!(cmd > 60.0, "the command itself is not limited: {cmd}");
    let runs = [
        ("saturation", sat),
        (
            "dead zone",
            run(ActuatorDeadZone::uniform(2.0).unwrap(), (), &rk4),
        ),
        (
            "rate limit",
            run(TorqueRateLimit::uniform(2000.0, 1e-3).unwrap(), (), &rk4),
        ),
        ("noise", run((), noise(3), &rk4)),
        (
            "quantisation",
            run((), Quantisation::encoder(65536.0, 1e-3).unwrap(), &rk4),
        ),
        (
            "delay",
            run((), MeasurementDelay::<f64, 4>::of(2e-3).unwrap(), &rk4),
        ),
    ];
    for (name, traj) in &runs {
        assert_eq!(traj.len(), 10_001, "{name}");
        let e = max_error_after(traj, 5.0);
        // Every effect alone keeps |e1| within 0.05 rad after 5 s (the ideal: ~5e-4).
        assert!(
            e < 0.05 && e.is_finite(),
            "{name}: max |e1| after 5 s = {e} (ideal {ideal_error})"
        );
    }
}

#[test]
fn sampled_data_delay_and_rate_limit_are_exact_in_the_loop() {
    // 1 kHz sampled data; a 2 ms delay of K = 2 stages (T_s = d/K) and a rate limit with
    // T_a = T_s: the measurement is the state two samples earlier, and the torque moves by
    // at most R·T_s per sample.
    let cfg = SimConfig::new(
        2.0,
        1e-3,
        Integrator::SampledData {
            period: 1e-3,
            substeps: 2,
        },
    )
    .unwrap();
    let r = 500.0;
    let traj = run(
        TorqueRateLimit::uniform(r, 1e-3).unwrap(),
        MeasurementDelay::<f64, 2>::of(2e-3).unwrap(),
        &cfg,
    );
    let measured: Vec<_> = traj.signal("q_measured").unwrap().copied().collect();
    assert_eq!(measured.len(), traj.len());
    for (m, earlier) in measured[2..].iter().zip(&traj.samples) {
        assert_close(m, &earlier.q, 1e-12);
    }
    assert_eq!(measured[0], traj.samples[0].q);
    assert_eq!(measured[1], traj.samples[0].q);
    let mut steepest = 0.0f64;
    for w in traj.samples.windows(2).take(traj.len() - 2) {
        steepest = steepest.max(((w[1].u - w[0].u) / 1e-3).abs().max());
    }
    assert!(steepest <= r * (1.0 + 1e-9), "{steepest}");
    assert!(
        steepest > 0.99 * r,
        "the limit is reached in this run: {steepest}"
    );
}
