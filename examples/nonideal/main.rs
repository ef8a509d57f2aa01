//! The article's controller (DO + Eq. 14 with tanh + Eq. 17 adaptation, §5 gains) on the
//! article's arm, under each real actuator and sensor effect alone and under a realistic
//! combination: what degrades and what holds, in numbers, with SVG plots.
//!
//! `cargo run --release --example nonideal [-- --out DIR]` (default `target/nonideal/`).
//!
//! Every run: the §5 arm (−20 % model error, d = [18 cos πt, 10 sin πt]), q(0) = (2, 3),
//! 20 s, recorded every 1 ms (the chattering index depends on the recording interval, so
//! it is the same for every row). Continuous-time rows: RK4 with h = 0.1 ms; sampled-data
//! rows: 1 kHz, zero-order hold, 4 RK4 steps of the arm per period.

mod plots;

use slidemode::adaptation::{
    AdaptationLaw, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, Projection, ProjectionParams,
};
use slidemode::controller::Instrumented;
use slidemode::metrics::{self, MetricsConfig};
use slidemode::plants::{
    Actuator, ActuatorDeadZone, TorqueRateLimit, TorqueSaturation, TwoLinkArm,
};
use slidemode::scenario::{PaperScenario, article_controller};
use slidemode::sensors::{MeasurementDelay, NoiseParams, Quantisation, Sensor, SensorNoise};
use slidemode::sim::{ClosedLoop, FailureKind, Integrator, SimConfig, Trajectory};
use std::error::Error;
use std::path::PathBuf;
use std::time::Instant;

/// The settling transient excluded from the error bound (the ideal run settles in ~1.5 s).
const TRANSIENT: f64 = 5.0;

/// The projection's interval: K̂1 ∈ [0, 10] (the unsaturated run ends at K̂1 ≈ 4.5).
const K_MAX: f64 = 10.0;

/// One row's outcome.
pub struct Row {
    /// What the row runs.
    pub label: String,
    /// `Some(text)` when the run stopped early (its recorded part is kept).
    pub failure: Option<String>,
    /// max |e1ᵢ| for t ≥ TRANSIENT (rad).
    pub max_error: [f64; 2],
    /// IAE per joint over the recorded run (rad·s).
    pub iae: [f64; 2],
    /// The crate's chattering index of the applied torque (N·m/s).
    pub chattering: [f64; 2],
    /// K̂1 at the end and its maximum.
    pub k_end: f64,
    /// max K̂1 over the run.
    pub k_max: f64,
    /// (t, e1₁, τ₁ applied, u₁ commanded, K̂1) per recorded sample.
    pub series: Vec<[f64; 5]>,
}

fn eq17() -> Result<DeadZoneAdaptiveLaw<f64>, Box<dyn Error>> {
    Ok(DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?)
}

fn projected() -> Result<Projection<f64, DeadZoneAdaptiveLaw<f64>>, Box<dyn Error>> {
    Ok(Projection::new(ProjectionParams {
        k_min: 0.0,
        k_max: K_MAX,
        inner: eq17()?,
    })?)
}

fn continuous() -> Result<SimConfig<f64>, Box<dyn Error>> {
    Ok(SimConfig::new(20.0, 1e-3, Integrator::Rk4 { step: 1e-4 })?)
}

fn sampled() -> Result<SimConfig<f64>, Box<dyn Error>> {
    Ok(SimConfig::new(
        20.0,
        1e-3,
        Integrator::SampledData {
            period: 1e-3,
            substeps: 4,
        },
    )?)
}

/// The band-limited noise of an encoder-and-differentiator: σ_q = 10⁻⁴ rad,
/// σ_q̇ = 10⁻² rad/s, in 20–200 Hz (below the 500 Hz Nyquist frequency of 1 kHz).
fn noise(seed: u64) -> Result<SensorNoise<f64, 2>, Box<dyn Error>> {
    Ok(SensorNoise::new(NoiseParams {
        seed,
        position_std: 1e-4,
        velocity_std: 1e-2,
        band_low: 20.0,
        band_high: 200.0,
    })?)
}

/// Runs the article's controller with `adaptation` through `actuator` and `sensor`.
fn run<Ad, A, S>(
    label: &str,
    adaptation: Ad,
    actuator: A,
    sensor: S,
    cfg: &SimConfig<f64>,
) -> Result<Row, Box<dyn Error>>
where
    Ad: AdaptationLaw<f64, 2> + Copy,
    A: Actuator<f64, 2>,
    S: Sensor<f64, 2>,
{
    let sc = PaperScenario::<f64>::paper();
    let arm = TwoLinkArm::new(sc.arm)?;
    let controller = Instrumented::new(
        article_controller(arm)?.with_adaptation(adaptation),
        actuator,
        sensor,
    );
    let cl = ClosedLoop::new(sc.plant()?, controller, sc.reference());
    let (traj, failure) = match cl.simulate(sc.initial_state(), cfg) {
        Ok(t) => (t, None),
        Err(e) => {
            let what = match e.0.kind {
                FailureKind::Diverged => "diverged (a state above 10⁶)".to_string(),
                ref kind => format!("{kind:?}"),
            };
            let text = format!("{what} at t = {:.2} s", e.0.t);
            (e.0.trajectory, Some(text))
        }
    };
    Ok(summarise(label, &traj, failure))
}

fn summarise(label: &str, traj: &Trajectory<f64, 2>, failure: Option<String>) -> Row {
    let t_end = traj.last().map_or(0.0, |s| s.t);
    let m = MetricsConfig::new(t_end.max(1e-3), 0.05)
        .map(|c| metrics::compute(traj, &c))
        .ok();
    let mut max_error = [0.0f64; 2];
    for s in traj.samples.iter().filter(|s| s.t >= TRANSIENT) {
        for (i, e) in max_error.iter_mut().enumerate() {
            *e = e.max(s.e1()[i].abs());
        }
    }
    if t_end < TRANSIENT {
        max_error = [f64::NAN; 2];
    }
    let gains: Vec<f64> = traj
        .signal("K")
        .map_or(vec![], |k| k.map(|k| k[0]).collect());
    let commands: Vec<f64> = traj
        .signal("u_cmd")
        .map_or(vec![], |u| u.map(|u| u[0]).collect());
    let series = traj
        .samples
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let gain = gains.get(k).copied().unwrap_or(f64::NAN);
            let cmd = commands.get(k).copied().unwrap_or(f64::NAN);
            [s.t, s.e1()[0], s.u[0], cmd, gain]
        })
        .collect();
    let pick = |f: fn(&metrics::Metrics<f64, 2>) -> nalgebra::Vector2<f64>| {
        m.as_ref().map_or([f64::NAN; 2], |m| f(m).into())
    };
    Row {
        label: label.to_string(),
        failure,
        max_error,
        iae: pick(|m| m.iae),
        chattering: pick(|m| m.chattering),
        k_end: gains.last().copied().unwrap_or(f64::NAN),
        k_max: gains.iter().copied().fold(f64::NAN, f64::max),
        series,
    }
}

fn rows() -> Result<Vec<Row>, Box<dyn Error>> {
    let (rk4, zoh) = (continuous()?, sampled()?);
    let sat = |tau| TorqueSaturation::uniform(tau);
    // A drive: a 60 N·m limit on the torque reference, a current loop slewing at most
    // 2000 N·m/s with a 1 ms time constant, 1 N·m of stiction at the output.
    let drive = || -> Result<_, Box<dyn Error>> {
        Ok((
            sat(60.0)?,
            TorqueRateLimit::uniform(2000.0, 1e-3)?,
            ActuatorDeadZone::uniform(1.0)?,
        ))
    };
    // The same parts with the rate limiter before the limit (its state winds up past it).
    let misordered = || -> Result<_, Box<dyn Error>> {
        Ok((
            TorqueRateLimit::uniform(2000.0, 1e-3)?,
            ActuatorDeadZone::uniform(1.0)?,
            sat(60.0)?,
        ))
    };
    // A 2¹⁶-count encoder read at 1 kHz over a bus with 2 cycles of latency, plus noise.
    let sensing = || -> Result<_, Box<dyn Error>> {
        Ok((
            noise(11)?,
            Quantisation::encoder(65536.0, 1e-3)?,
            MeasurementDelay::<f64, 2>::of(2e-3)?,
        ))
    };
    Ok(vec![
        run("ideal (the article's setting)", eq17()?, (), (), &rk4)?,
        run("saturation 60 N·m", eq17()?, sat(60.0)?, (), &rk4)?,
        run(
            "saturation 60 N·m, projected K̂",
            projected()?,
            sat(60.0)?,
            (),
            &rk4,
        )?,
        run("saturation 45 N·m", eq17()?, sat(45.0)?, (), &rk4)?,
        run(
            "saturation 45 N·m, projected K̂",
            projected()?,
            sat(45.0)?,
            (),
            &rk4,
        )?,
        run("saturation 40 N·m", eq17()?, sat(40.0)?, (), &rk4)?,
        run(
            "saturation 40 N·m, projected K̂",
            projected()?,
            sat(40.0)?,
            (),
            &rk4,
        )?,
        run(
            "dead zone 2 N·m",
            eq17()?,
            ActuatorDeadZone::uniform(2.0)?,
            (),
            &rk4,
        )?,
        run(
            "rate limit 2000 N·m/s, T_a 1 ms",
            eq17()?,
            TorqueRateLimit::uniform(2000.0, 1e-3)?,
            (),
            &rk4,
        )?,
        run(
            "noise σ 1e-4 rad, 1e-2 rad/s",
            eq17()?,
            (),
            noise(11)?,
            &rk4,
        )?,
        run(
            "encoder 2^16 counts, q̇ at 1 kHz",
            eq17()?,
            (),
            Quantisation::encoder(65536.0, 1e-3)?,
            &rk4,
        )?,
        run(
            "encoder 2^12 counts, q̇ at 1 kHz",
            eq17()?,
            (),
            Quantisation::encoder(4096.0, 1e-3)?,
            &rk4,
        )?,
        run(
            "delay 2 ms (4-stage lag chain)",
            eq17()?,
            (),
            MeasurementDelay::<f64, 4>::of(2e-3)?,
            &rk4,
        )?,
        run(
            "delay 10 ms (4-stage lag chain)",
            eq17()?,
            (),
            MeasurementDelay::<f64, 4>::of(10e-3)?,
            &rk4,
        )?,
        run("sample-and-hold 1 kHz", eq17()?, (), (), &zoh)?,
        run("combination, 1 kHz", eq17()?, drive()?, sensing()?, &zoh)?,
        run(
            "combination, 1 kHz, projected K̂",
            projected()?,
            drive()?,
            sensing()?,
            &zoh,
        )?,
        run(
            "drive with rate limit before limit",
            projected()?,
            misordered()?,
            (),
            &zoh,
        )?,
    ])
}

fn print_table(rows: &[Row]) {
    println!(
        "{:<36} {:>19} {:>17} {:>17} {:>8} {:>8}",
        "effect", "max|e1|, t≥5 s", "IAE (rad·s)", "chattering", "K̂1(t_f)", "max K̂1"
    );
    println!(
        "{:<36} {:>19} {:>17} {:>17} {:>8} {:>8}",
        "", "joint 1 / 2 (rad)", "joint 1 / 2", "(N·m/s) 1 / 2", "", ""
    );
    for r in rows {
        println!(
            "{:<36} {:>9.2e}/{:<9.2e} {:>8.3}/{:<8.3} {:>8.0}/{:<8.0} {:>8.3} {:>8.3}",
            r.label,
            r.max_error[0],
            r.max_error[1],
            r.iae[0],
            r.iae[1],
            r.chattering[0],
            r.chattering[1],
            r.k_end,
            r.k_max
        );
        if let Some(f) = &r.failure {
            println!("{:<36}   ↳ stopped: {f}", "");
        }
    }
}

fn main() -> Result<(), Box<dyn Error>> {
    let mut out = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/target/nonideal"));
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            other => return Err(format!("unknown argument {other:?} (expected --out DIR)").into()),
        }
    }
    let started = Instant::now();
    let rows = rows()?;
    let elapsed = started.elapsed();
    println!(
        "The article's controller (§5) under real actuators and sensors: 20 s, recorded every \
         1 ms; continuous rows RK4 h = 0.1 ms, 1 kHz rows sampled data (ZOH); projection \
         K̂1 ∈ [0, {K_MAX}]\n"
    );
    print_table(&rows);
    println!(
        "\ncombination = actuator: saturation 60 N·m → rate limit 2000 N·m/s (T_a 1 ms) → \
         dead zone 1 N·m; sensor: noise → 2^16-count encoder → 2 ms delay (2 samples)"
    );
    println!("chattering = the crate's index, total variation of the applied torque per second");
    std::fs::create_dir_all(&out)?;
    for (name, svg) in plots::all(&rows)? {
        let path = out.join(name);
        std::fs::write(&path, svg)?;
        println!("wrote {}", path.display());
    }
    println!("{} runs in {:.1} s", rows.len(), elapsed.as_secs_f64());
    Ok(())
}
