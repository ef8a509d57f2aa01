//! The whole job: simulate, compare with the article, write the output directory.

use crate::cli::Args;
use crate::output::{IoError, OutputError, check_replaceable, write_dir_atomically, write_file};
use crate::plots::PlotError;
use crate::run::{RunError, run_all, sim_config};
use crate::{csv, plots, results, table};
use slidemode::ParamError;
use slidemode::scenario::{PaperMethod, PaperScenario, check_rankings};
use std::path::{Path, PathBuf};

/// Relative tolerance under which two of our values tie when the article prints a tie.
pub const TIE_TOLERANCE: f64 = 0.01;

/// The file that marks a directory as an earlier output of this program.
pub const MARKER: &str = "results.json";

/// Row spacing of the CSV files (s).
pub const CSV_INTERVAL: f64 = 1e-3;

/// Anything that stops the job.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// Invalid configuration or a failed simulation.
    #[error(transparent)]
    Run(#[from] RunError),
    /// Invalid parameter outside the simulation.
    #[error("invalid parameter: {0}")]
    Param(#[from] ParamError),
    /// A file could not be written.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The output directory was refused or could not be replaced.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// results.json could not be serialised.
    #[error("cannot serialise results.json: {0}")]
    Json(#[from] serde_json::Error),
}

/// What a successful job produced.
pub struct Summary {
    /// The printed report (also written as tables.txt).
    pub report: String,
    /// The output directory.
    pub out: PathBuf,
    /// The files written into it.
    pub files: Vec<String>,
}

/// Runs the job with `args`; the output directory is complete or untouched.
pub fn run(args: &Args) -> Result<Summary, AppError> {
    // Fail before the simulations if the output directory cannot be replaced.
    check_replaceable(&args.out, MARKER, &[])?;
    let sc = PaperScenario::<f64>::paper();
    let cfg = sim_config(&sc, args.dt)?;
    let runs = run_all(&sc, &cfg)?;
    let metrics: [_; 4] = std::array::from_fn(|i| runs.runs[i].metrics);
    let rankings = check_rankings(&metrics, TIE_TOLERANCE)?;
    let proposed = runs
        .runs
        .iter()
        .find(|r| r.method == PaperMethod::Proposed)
        .expect("every method is simulated");
    let k1_final = proposed
        .trajectory
        .last_signal("K")
        .map_or(f64::NAN, |k| k[0]);
    let setup = table::Setup {
        dt: args.dt,
        steps: proposed.trajectory.len().saturating_sub(1),
        reading: &sc.reading,
        tie_tolerance: TIE_TOLERANCE,
    };
    let report = table::render(&setup, &runs, &rankings, k1_final);
    let config = results::Config {
        integrator: "rk4",
        step: args.dt,
        t_final: cfg.t_final(),
        record_interval: cfg.output_interval(),
        horizon: sc.reading.horizon,
        settling_band: sc.reading.settling_band,
        tie_tolerance: TIE_TOLERANCE,
        csv_interval: args.dt * csv::stride(args.dt, CSV_INTERVAL) as f64,
        reading: &sc.reading,
    };
    let json = serde_json::to_string_pretty(&results::build(config, &runs, &rankings, k1_final))?;
    let mut files = Vec::new();
    write_dir_atomically(
        &args.out,
        MARKER,
        &[],
        |dir: &Path| -> Result<(), AppError> {
            let mut put = |name: String, bytes: &[u8]| -> Result<(), AppError> {
                write_file(dir, &name, bytes)?;
                files.push(name);
                Ok(())
            };
            put(MARKER.into(), json.as_bytes())?;
            put("tables.txt".into(), report.as_bytes())?;
            let stride = csv::stride(args.dt, CSV_INTERVAL);
            for run in &runs.runs {
                put(
                    format!("{}.csv", run.method.key()),
                    csv::render(&run.trajectory, stride).as_bytes(),
                )?;
            }
            files.extend(plots::write_all(dir, &runs)?);
            Ok(())
        },
    )?;
    Ok(Summary {
        report,
        out: args.out.clone(),
        files,
    })
}
