//! `slidemode run`: one scenario, its metrics table, results.json, CSV and SVG plots.

use crate::output::{IoError, OutputError, check_replaceable, write_dir_atomically, write_file};
use crate::plot::{self, PlotError, Series};
use crate::scenario::{BUILTIN_SIGNALS, Built, BuiltN};
use serde::Serialize;
use slidemode::RobotModel;
use slidemode::metrics::{self, Metrics};
use slidemode::sim::{SampleRef, SimError, Trajectory};
use std::fmt::Write;
use std::path::Path;

/// The file that marks a directory as an earlier output of `run`.
pub const MARKER: &str = "results.json";

/// The schema of `run`'s results.json.
pub const SCHEMA: &str = "slidemode/run-results/1";

/// A failed `run` after the scenario was read.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The simulation failed.
    #[error("simulation failed: {0}")]
    Sim(String),
    /// A requested CSV column is not recorded.
    #[error("output.csv: unknown signal {0:?} (recorded: {1})")]
    Signal(String, String),
    /// A file could not be written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The output directory was refused or could not be replaced.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A figure failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// results.json could not be serialised.
    #[error("cannot serialise results.json: {0}")]
    Json(#[from] serde_json::Error),
}

/// Simulates `b` and computes its indices.
pub fn simulate<M: RobotModel<f64, N>, const N: usize>(
    b: &BuiltN<M, N>,
) -> Result<(Trajectory<f64, N>, Metrics<f64, N>), SimError<f64, N>> {
    let traj = b.closed_loop.simulate(b.x0, &b.sim)?;
    let m = metrics::compute(&traj, &b.metrics);
    Ok((traj, m))
}

/// A built scenario of any robot and DOF, behind one object-safe interface (the const-N
/// code is chosen once, when the file is read).
pub trait Scenario {
    /// Simulates, prints nothing, writes `out` (complete or untouched); returns the
    /// metrics table.
    fn run(&self, file: &Path, out: &Path) -> Result<String, RunError>;
    /// Simulates; the metrics as JSON, or the failure's message.
    fn simulate_metrics(&self) -> Result<serde_json::Value, String>;
}

impl<M: RobotModel<f64, N>, const N: usize> Scenario for BuiltN<M, N> {
    fn run(&self, file: &Path, out: &Path) -> Result<String, RunError> {
        run_n(self, file, out)
    }

    fn simulate_metrics(&self) -> Result<serde_json::Value, String> {
        simulate(self)
            .map_err(|e| e.to_string())
            .and_then(|(_, m)| serde_json::to_value(m).map_err(|e| e.to_string()))
    }
}

/// Simulates any built scenario; its metrics as JSON, or the failure's message.
pub fn simulate_any(b: &Built) -> Result<serde_json::Value, String> {
    b.simulate_metrics()
}

/// The metrics table as printed.
pub fn table<const N: usize>(name: &str, m: &Metrics<f64, N>) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{name}");
    let _ = writeln!(
        s,
        "{:<6} {:>16} {:>16} {:>16} {:>16} {:>12} {:>16}",
        "joint", "EC", "ISE", "IAE", "ITAE", "ST (s)", "chattering"
    );
    for j in 0..N {
        let st = m
            .settling_time(j)
            .map_or_else(|| "not settled".to_string(), |t| format!("{t:.4}"));
        let _ = writeln!(
            s,
            "{:<6} {:>16.10e} {:>16.10e} {:>16.10e} {:>16.10e} {:>12} {:>16.10e}",
            j + 1,
            m.ec[j],
            m.ise[j],
            m.iae[j],
            m.itae[j],
            st,
            m.chattering[j]
        );
    }
    s
}

#[derive(Serialize)]
struct Results<'a> {
    schema: &'static str,
    crate_version: &'static str,
    name: &'a str,
    scenario_file: String,
    integrator: &'static str,
    t_final: f64,
    record_interval: f64,
    horizon: f64,
    settling_band: f64,
    csv: &'a str,
    metrics: serde_json::Value,
    final_gain: Option<Vec<f64>>,
    reading: Option<&'a slidemode::scenario::PaperReading<f64>>,
    files: Vec<String>,
}

fn column<const N: usize>(s: &SampleRef<'_, f64, N>, name: &str, j: usize) -> Option<f64> {
    Some(match name {
        "q" => s.q[j],
        "qd" => s.qd[j],
        "q_d" => s.q_d[j],
        "e" => s.q[j] - s.q_d[j],
        "u" => s.u[j],
        other => s.signal(other)?[j],
    })
}

fn csv<const N: usize>(traj: &Trajectory<f64, N>, cols: &[String], stride: usize) -> String {
    let mut out = String::from("t");
    for c in cols {
        for j in 1..=N {
            let _ = write!(out, ",{c}{j}");
        }
    }
    out.push('\n');
    for s in traj.iter().step_by(stride.max(1)) {
        let _ = write!(out, "{}", s.t);
        for c in cols {
            for j in 0..N {
                let _ = write!(out, ",{}", column(&s, c, j).unwrap_or(f64::NAN));
            }
        }
        out.push('\n');
    }
    out
}

/// Runs `b` and writes `out` (complete or untouched); returns the printed report.
pub fn run(b: &Built, file: &Path, out: &Path) -> Result<String, RunError> {
    b.run(file, out)
}

fn run_n<M: RobotModel<f64, N>, const N: usize>(
    b: &BuiltN<M, N>,
    file: &Path,
    out: &Path,
) -> Result<String, RunError> {
    let mut inputs = vec![file];
    inputs.extend(b.robot_file.as_deref());
    check_replaceable(out, MARKER, &inputs)?;
    let (traj, m) = simulate(b).map_err(|e| RunError::Sim(e.to_string()))?;
    let names: Vec<String> = traj.signal_names().map(String::from).collect();
    for c in &b.output.csv {
        if !BUILTIN_SIGNALS.contains(&c.as_str()) && !names.contains(c) {
            let mut all: Vec<String> = BUILTIN_SIGNALS.iter().map(|s| s.to_string()).collect();
            all.extend(names.iter().cloned());
            return Err(RunError::Signal(c.clone(), all.join(", ")));
        }
    }
    let report = table(&b.name, &m);
    let stride = (b.output.csv_interval / b.sim.output_interval()).round() as usize;
    let csv_name = "timeseries.csv";
    let csv_text = csv(&traj, &b.output.csv, stride);
    let figs: Vec<(String, String)> = b
        .output
        .plots
        .iter()
        .map(|p| figure(&traj, p).map(|svg| (format!("{p}.svg"), svg)))
        .collect::<Result<_, _>>()?;
    let mut files = vec![MARKER.to_string(), "metrics.txt".into(), csv_name.into()];
    files.extend(figs.iter().map(|(n, _)| n.clone()));
    let results = Results {
        schema: SCHEMA,
        crate_version: env!("CARGO_PKG_VERSION"),
        name: &b.name,
        scenario_file: file.display().to_string(),
        integrator: b.integrator,
        t_final: b.sim.t_final(),
        record_interval: b.sim.output_interval(),
        horizon: b.metrics.horizon(),
        settling_band: b.metrics.settling_band(),
        csv: csv_name,
        metrics: serde_json::to_value(m)?,
        final_gain: traj.last_signal("K").map(|k| k.iter().copied().collect()),
        reading: b.reading.as_ref(),
        files: files.clone(),
    };
    let json = serde_json::to_string_pretty(&results)?;
    write_dir_atomically(out, MARKER, &inputs, |dir: &Path| -> Result<(), RunError> {
        write_file(dir, MARKER, json.as_bytes())?;
        write_file(dir, "metrics.txt", report.as_bytes())?;
        write_file(dir, csv_name, csv_text.as_bytes())?;
        for (n, svg) in &figs {
            write_file(dir, n, svg.as_bytes())?;
        }
        Ok(())
    })?;
    Ok(report)
}

/// One figure of a run as SVG text.
fn figure<const N: usize>(traj: &Trajectory<f64, N>, which: &str) -> Result<String, PlotError> {
    let get = |name: &'static str, j: usize| -> Vec<(f64, f64)> {
        traj.iter()
            .filter_map(|s| column(&s, name, j).map(|v| (s.t, v)))
            .collect()
    };
    let joints = |name: &'static str, label: &str| -> Vec<Series> {
        (0..N)
            .map(|j| Series::new(format!("{label}{}", j + 1), get(name, j)))
            .collect()
    };
    let (title, y, series) = match which {
        "q" => {
            let mut v = joints("q", "q");
            v.extend(joints("q_d", "q_d,"));
            ("Joint positions q and desired q_d", "angle (rad)", v)
        }
        "e" => (
            "Tracking error e = q − q_d",
            "error (rad)",
            joints("e", "e"),
        ),
        "u" => ("Control torque u", "torque (N·m)", joints("u", "u")),
        "s" => ("Sliding variable s", "s (rad/s)", joints("s", "s")),
        "F_hat" => {
            let mut v = joints("F_hat", "F̂");
            v.extend(joints("F", "F"));
            (
                "Disturbance estimate F̂ and true lumped disturbance F",
                "torque (N·m)",
                v,
            )
        }
        _ => ("Switching gain K", "gain", joints("K", "K")),
    };
    plot::lines(title, "time (s)", y, &series)
}
