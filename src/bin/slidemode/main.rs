//! `slidemode`: run scenario files, sweep their parameters (sharded across processes or a
//! cluster's job array), merge the shards, and reproduce the article.
//!
//! Exit codes: 0 success; 2 a bad command line or scenario file (nothing written);
//! 1 a failure after the input was accepted (a simulation or a write), and any error
//! of `dynamics` past its command line (a bad robot or states file, a write).

// The article's reproduction, the same modules as `examples/paper`.
#[allow(dead_code)]
#[path = "../../../examples/paper/app.rs"]
mod app;
#[allow(dead_code)]
#[path = "../../../examples/paper/cli.rs"]
mod cli;
#[allow(dead_code)]
#[path = "../../../examples/paper/csv.rs"]
mod csv;
#[allow(dead_code)]
#[path = "../../../examples/paper/output.rs"]
mod output;
#[allow(dead_code)]
#[path = "../../../examples/paper/plots.rs"]
mod plots;
#[allow(dead_code)]
#[path = "../../../examples/paper/results.rs"]
mod results;
#[allow(dead_code)]
#[path = "../../../examples/paper/run.rs"]
mod run;
#[allow(dead_code)]
#[path = "../../../examples/paper/table.rs"]
mod table;

mod dynamics_cmd;
mod merge;
mod plot;
mod rng;
mod run_cmd;
mod scenario;
mod source;
mod states;
mod sweep;

use clap::{Parser, Subcommand};
use source::Source;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Sliding-mode control experiments from scenario files.
#[derive(Parser)]
#[command(name = "slidemode", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one scenario: print its metrics, write results.json, CSV and SVG plots.
    Run {
        /// The scenario file (TOML, or JSON with a .json extension).
        file: PathBuf,
        /// Output directory (complete or untouched).
        #[arg(long, default_value = "target/slidemode/run")]
        out: PathBuf,
    },
    /// Monte Carlo / grid sweep over the parameters of the file's [sweep] table.
    Sweep {
        /// The scenario file with a [sweep] table.
        file: PathBuf,
        /// Total samples of the sweep (all shards together).
        #[arg(long)]
        samples: u64,
        /// This process's part: I/N (0-based, samples i with i mod N = I), or `env`
        /// (Slurm array or Kubernetes Indexed Job variables).
        #[arg(long)]
        shard: Option<String>,
        /// Output directory of the JSON Lines file.
        #[arg(long, default_value = "target/slidemode/sweep")]
        out: PathBuf,
        /// Continue a killed shard: skip the samples already in its file.
        #[arg(long)]
        resume: bool,
        /// Worker threads (default: one per core).
        #[arg(long)]
        jobs: Option<usize>,
        /// Run sample I alone as `run` does (metrics, results.json, plots) into --out.
        #[arg(long, value_name = "I")]
        only: Option<u64>,
    },
    /// Merge shard outputs into one summary with histograms and box plots.
    Merge {
        /// Directories holding samples-*.jsonl and shard-*.json.
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output directory (default: DIR/merged of the first DIR).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Metric that ranks the worst samples (e.g. ise1, ec2, st1).
        #[arg(long, default_value = "ise1")]
        worst_by: String,
    },
    /// The article's reproduction: Tables 1–2 and Figures 3–12 (as `examples/paper`).
    Paper {
        /// Output directory.
        #[arg(long, default_value = "target/paper")]
        out: PathBuf,
        /// RK4 step (s), at least 1e-5.
        #[arg(long, default_value_t = 1e-4)]
        dt: f64,
    },
    /// Rigid-body dynamics of a URDF robot at a list of states: tau = RNEA(q, v, a),
    /// M = CRBA(q), nle, g, ddq = ABA(q, v, tau2), C, the last joint's placement and
    /// Jacobians, M^-1 and the RNEA/ABA derivatives, written as JSON (nothing on error).
    Dynamics {
        /// The robot file.
        #[arg(long)]
        urdf: PathBuf,
        /// A JSON object with lists of rows q, v, a, tau2 (optional gravity [x, y, z],
        /// armature [n]; a Pinocchio reference data file works as is).
        #[arg(long)]
        states: PathBuf,
        /// The output file.
        #[arg(long)]
        out: PathBuf,
    },
}

/// A failure and its exit code.
struct Failure {
    code: u8,
    message: String,
}

fn bad(message: impl ToString) -> Failure {
    Failure {
        code: 2,
        message: message.to_string(),
    }
}

fn failed(message: impl ToString) -> Failure {
    Failure {
        code: 1,
        message: message.to_string(),
    }
}

fn load_and_build(file: &Path) -> Result<(Source, scenario::Built), Failure> {
    let src = Source::load(file).map_err(bad)?;
    let name = file
        .file_stem()
        .map_or_else(|| "scenario".into(), |s| s.to_string_lossy().into_owned());
    let base = file.parent().map_or_else(PathBuf::new, Path::to_path_buf);
    let built = scenario::build(&src.tree, &name, &base).map_err(|e| bad(src.locate(&e)))?;
    Ok((src, built))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match dispatch(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

fn dispatch(command: Command) -> Result<(), Failure> {
    match command {
        Command::Run { file, out } => {
            let (_, built) = load_and_build(&file)?;
            let report = run_cmd::run(&built, &file, &out).map_err(run_failure)?;
            say(&format!("{report}wrote {}\n", out.display()));
        }
        Command::Sweep {
            file,
            samples,
            shard,
            out,
            resume,
            jobs,
            only,
        } => {
            // The file itself (sample-free) must be a valid scenario.
            let (src, _) = load_and_build(&file)?;
            let plan = sweep::plan(src.clone()).map_err(|e| bad(src.locate(&e)))?;
            if samples == 0 {
                return Err(bad("--samples must be at least 1"));
            }
            if let Some(i) = only {
                if i >= samples {
                    return Err(bad(format!("--only {i}: the sweep has {samples} samples")));
                }
                let built = plan
                    .build_sample(i)
                    .map_err(|e| bad(format!("sample {i}: {}: {}", e.path, e.message)))?;
                let report = run_cmd::run(&built, &file, &out).map_err(run_failure)?;
                say(&format!("sample {i}\n{report}wrote {}\n", out.display()));
                return Ok(());
            }
            let shard = match shard.as_deref() {
                None => sweep::Shard::ALL,
                Some("env") => sweep::Shard::from_env().map_err(bad)?,
                Some(s) => sweep::Shard::parse(s).map_err(bad)?,
            };
            let grid = plan.grid_size();
            if samples % grid != 0 {
                eprintln!(
                    "note: {samples} samples do not cover the {grid}-point grid a whole number of times"
                );
            }
            let r =
                sweep::sweep(&plan, samples, shard, &out, resume, jobs).map_err(|e| match e {
                    sweep::SweepError::Exists(_) => bad(e),
                    _ => failed(e),
                })?;
            let overhead = r.setup_seconds + r.output_seconds;
            eprintln!(
                "sweep: shard {}/{}: {} samples run ({} failed), {} already done; wall {:.3} s; \
                 simulation {:.3} s, setup {:.4} s, output {:.4} s summed over threads \
                 (overhead {:.3} % of simulation); lines in {}",
                shard.index,
                shard.count,
                r.ran,
                r.failed,
                r.skipped,
                r.wall_seconds,
                r.sim_seconds,
                r.setup_seconds,
                r.output_seconds,
                if r.sim_seconds > 0.0 {
                    100.0 * overhead / r.sim_seconds
                } else {
                    0.0
                },
                r.file.display()
            );
        }
        Command::Merge {
            dirs,
            out,
            worst_by,
        } => {
            let out = out.unwrap_or_else(|| dirs[0].join("merged"));
            let text = merge::merge(&dirs, &out, &worst_by).map_err(|e| match e {
                merge::MergeError::Empty(_) | merge::MergeError::Mismatch(_) => bad(e),
                _ => failed(e),
            })?;
            say(&format!("{text}wrote {}\n", out.display()));
        }
        Command::Paper { out, dt } => {
            if !(dt.is_finite() && dt >= cli::MIN_DT) {
                return Err(bad(format!(
                    "--dt {dt}: must be a number of seconds >= 1e-5"
                )));
            }
            let summary = app::run(&cli::Args { out, dt }).map_err(failed)?;
            say(&format!(
                "{}\nWrote {} files to {}: {}\n",
                summary.report,
                summary.files.len(),
                summary.out.display(),
                summary.files.join(", ")
            ));
        }
        Command::Dynamics { urdf, states, out } => {
            let summary = dynamics_cmd::run(&urdf, &states, &out).map_err(failed)?;
            say(&format!("{summary}\n"));
        }
    }
    Ok(())
}

/// Writes to stdout; a closed pipe (`| head`) is not an error.
fn say(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|_| out.flush());
}

fn run_failure(e: run_cmd::RunError) -> Failure {
    match e {
        run_cmd::RunError::Signal(..) => bad(e),
        _ => failed(e),
    }
}
