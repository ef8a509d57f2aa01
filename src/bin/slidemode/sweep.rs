//! `slidemode sweep`: Monte Carlo and grid sweeps over scenario parameters, sharded,
//! parallel, streamed as JSON Lines.
//!
//! Sample `i` is the scenario tree with each swept path set to a value drawn from
//! `SplitMix::for_sample(seed, i)` (random parameters, in file order) and the `i mod G`-th
//! point of the grid (grid parameters, mixed radix, first parameter fastest): a function of
//! (file, seed, i) alone, so any shard computes any sample and the lines do not depend on
//! the sharding or the thread count.

use crate::output::{OutputError, check_file_target, write_file_atomically};
use crate::rng::SplitMix;
use crate::scenario::{Built, build};
use crate::source::{KeyPath, Source, TreeError, from_tree, get, set};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value, json};
use std::collections::BTreeSet;
use std::fs::{File, OpenOptions};
use std::io::{IsTerminal, Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::time::Instant;

/// The `[sweep]` table.
#[derive(Debug, Clone, Deserialize)]
pub struct SweepSpec {
    /// The sweep's seed.
    pub seed: u64,
    /// The swept parameters.
    pub param: Vec<ParamSpec>,
}

/// One swept parameter: a key path of the scenario and its distribution.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "dist", rename_all = "snake_case", deny_unknown_fields)]
pub enum ParamSpec {
    /// Uniform on [low, high).
    Uniform {
        /// Key path, e.g. `plant.uncertainty` or `controller.law.Modified.theta`.
        path: String,
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal(mean, std²).
    Normal {
        /// Key path.
        path: String,
        /// Mean.
        mean: f64,
        /// Standard deviation.
        std: f64,
    },
    /// exp(Uniform[ln low, ln high)), low > 0.
    LogUniform {
        /// Key path.
        path: String,
        /// Lower bound (> 0).
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// One of `values`, equally likely.
    Choice {
        /// Key path.
        path: String,
        /// The values (any TOML/JSON values).
        values: Vec<Value>,
    },
    /// Every one of `values` (the sweep cycles through the grid's product).
    Grid {
        /// Key path.
        path: String,
        /// The values.
        values: Vec<Value>,
    },
    /// A fresh 32-bit seed per sample (e.g. for a noise disturbance's `seed`).
    Seed {
        /// Key path.
        path: String,
    },
}

impl ParamSpec {
    fn path(&self) -> &str {
        match self {
            Self::Uniform { path, .. }
            | Self::Normal { path, .. }
            | Self::LogUniform { path, .. }
            | Self::Choice { path, .. }
            | Self::Grid { path, .. }
            | Self::Seed { path } => path,
        }
    }
}

/// A validated sweep over a scenario file.
pub struct Plan {
    /// The file.
    pub source: Source,
    /// Seed.
    pub seed: u64,
    /// (path text, parsed path, distribution).
    params: Vec<(String, KeyPath, ParamSpec)>,
}

/// Which samples this process runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 0-based shard index.
    pub index: u64,
    /// Number of shards.
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/N` (0 ≤ I < N).
    pub fn parse(s: &str) -> Result<Self, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("--shard {s:?}: expected I/N (0-based I < N) or env"))?;
        let (i, n) = (i.trim().parse::<u64>(), n.trim().parse::<u64>());
        match (i, n) {
            (Ok(i), Ok(n)) if n >= 1 && i < n => Ok(Self { index: i, count: n }),
            _ => Err(format!("--shard {s:?}: expected I/N with 0 <= I < N")),
        }
    }

    /// From a Slurm job array (`SLURM_ARRAY_TASK_ID`, `SLURM_ARRAY_TASK_COUNT`,
    /// `SLURM_ARRAY_TASK_MIN`) or a Kubernetes Indexed Job (`JOB_COMPLETION_INDEX` with
    /// `SLIDEMODE_SHARD_COUNT`).
    pub fn from_env() -> Result<Self, String> {
        let var = |k: &str| std::env::var(k).ok();
        let num = |k: &str, v: String| {
            v.trim()
                .parse::<u64>()
                .map_err(|_| format!("--shard env: {k}={v:?} is not a number"))
        };
        let (index, count) = if let Some(id) = var("SLURM_ARRAY_TASK_ID") {
            let id = num("SLURM_ARRAY_TASK_ID", id)?;
            let min = var("SLURM_ARRAY_TASK_MIN")
                .map(|v| num("SLURM_ARRAY_TASK_MIN", v))
                .transpose()?
                .unwrap_or(0);
            let count = var("SLURM_ARRAY_TASK_COUNT")
                .ok_or("--shard env: SLURM_ARRAY_TASK_ID without SLURM_ARRAY_TASK_COUNT")?;
            (
                id.saturating_sub(min),
                num("SLURM_ARRAY_TASK_COUNT", count)?,
            )
        } else if let Some(id) = var("JOB_COMPLETION_INDEX") {
            let count = var("SLIDEMODE_SHARD_COUNT")
                .ok_or("--shard env: JOB_COMPLETION_INDEX without SLIDEMODE_SHARD_COUNT")?;
            (
                num("JOB_COMPLETION_INDEX", id)?,
                num("SLIDEMODE_SHARD_COUNT", count)?,
            )
        } else {
            return Err(
                "--shard env: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set".into(),
            );
        };
        if count == 0 || index >= count {
            return Err(format!(
                "--shard env: shard {index} of {count} is out of range"
            ));
        }
        Ok(Self { index, count })
    }

    /// This shard's JSON Lines file name.
    pub fn file_name(&self) -> String {
        format!("samples-{}-of-{}.jsonl", self.index, self.count)
    }
}

/// Reads and checks the `[sweep]` table of `source`, then sample 0 builds.
pub fn plan(source: Source) -> Result<Plan, TreeError> {
    let sweep_path = KeyPath::parse("sweep").unwrap_or_default();
    let tree = get(&source.tree, &sweep_path)
        .ok_or_else(|| TreeError::at(KeyPath::default(), "no [sweep] table"))?;
    let spec: SweepSpec = from_tree(tree, &sweep_path)?;
    let mut params = Vec::new();
    for (k, p) in spec.param.iter().enumerate() {
        let at = |key: &str| {
            sweep_path.join(&KeyPath::parse(&format!("param[{k}].{key}")).unwrap_or_default())
        };
        let path = KeyPath::parse(p.path())
            .ok_or_else(|| TreeError::at(at("path"), "not a key path (a.b[0].c)"))?;
        if get(&source.tree, &path).is_none() {
            return Err(TreeError::at(
                at("path"),
                format!("{} is not a key of this scenario", p.path()),
            ));
        }
        let bad = |key: &str, m: &str| Err(TreeError::at(at(key), m.to_string()));
        match p {
            // A span past f64::MAX would draw low + ∞·u = ∞ for every sample.
            ParamSpec::Uniform { low, high, .. } if !(low < high && (high - low).is_finite()) => {
                return bad("high", "need finite low < high (and high − low finite)");
            }
            ParamSpec::LogUniform { low, high, .. }
                if !(*low > 0.0 && high.is_finite() && low < high) =>
            {
                return bad("high", "need 0 < low < high");
            }
            ParamSpec::Normal { mean, std, .. }
                if !(mean.is_finite() && std.is_finite() && *std >= 0.0) =>
            {
                return bad("std", "need a finite mean and std >= 0");
            }
            ParamSpec::Choice { values, .. } | ParamSpec::Grid { values, .. }
                if values.is_empty() =>
            {
                return bad("values", "need at least one value");
            }
            _ => {}
        }
        params.push((p.path().to_string(), path, p.clone()));
    }
    Ok(Plan {
        source,
        seed: spec.seed,
        params,
    })
}

impl Plan {
    /// The number of grid points (1 without grid parameters).
    pub fn grid_size(&self) -> u64 {
        self.params
            .iter()
            .map(|(_, _, p)| match p {
                ParamSpec::Grid { values, .. } => values.len() as u64,
                _ => 1,
            })
            .product()
    }

    /// The scenario tree of sample `i` and the values set.
    pub fn sample(&self, i: u64) -> Result<(Value, Map<String, Value>), TreeError> {
        let mut rng = SplitMix::for_sample(self.seed, i);
        let mut grid = i;
        let mut tree = self.source.tree.clone();
        let mut set_values = Map::new();
        for (text, path, p) in &self.params {
            // The value tree holds no ±∞ or NaN (serde_json would store null): such a draw
            // (a normal of huge std) makes the sample invalid, named by its key.
            let drawn = |x: f64| {
                if x.is_finite() {
                    Ok(json!(x))
                } else {
                    Err(TreeError::at(
                        path.clone(),
                        format!("the sampled value {x} is not finite"),
                    ))
                }
            };
            let v = match p {
                ParamSpec::Uniform { low, high, .. } => drawn(low + (high - low) * rng.next_f64())?,
                ParamSpec::Normal { mean, std, .. } => drawn(mean + std * rng.next_normal())?,
                ParamSpec::LogUniform { low, high, .. } => {
                    drawn((low.ln() + (high.ln() - low.ln()) * rng.next_f64()).exp())?
                }
                ParamSpec::Choice { values, .. } => {
                    values[(rng.next_u64() % values.len() as u64) as usize].clone()
                }
                ParamSpec::Grid { values, .. } => {
                    let n = values.len() as u64;
                    let k = grid % n;
                    grid /= n;
                    values[k as usize].clone()
                }
                ParamSpec::Seed { .. } => json!(rng.next_u64() >> 32),
            };
            set(&mut tree, path, v.clone())?;
            set_values.insert(text.clone(), v);
        }
        Ok((tree, set_values))
    }

    /// Sample `i` built (for `--only`).
    pub fn build_sample(&self, i: u64) -> Result<Built, TreeError> {
        let (tree, _) = self.sample(i)?;
        build(&tree, &self.name(), &self.base())
    }

    /// The directory URDF paths are relative to.
    pub fn base(&self) -> PathBuf {
        self.source
            .path
            .parent()
            .map_or_else(PathBuf::new, Path::to_path_buf)
    }

    /// The scenario's default name (the file stem).
    pub fn name(&self) -> String {
        self.source
            .path
            .file_stem()
            .map_or_else(|| "scenario".into(), |s| s.to_string_lossy().into_owned())
    }
}

/// One sample's line (without the trailing newline) and whether it succeeded.
fn run_sample(plan: &Plan, i: u64, t: &Timers) -> (String, bool) {
    let t0 = Instant::now();
    let built = plan
        .sample(i)
        .and_then(|(tree, values)| build(&tree, &plan.name(), &plan.base()).map(|b| (b, values)));
    let t1 = Instant::now();
    let (line, ok) = match built {
        Err(e) => (
            json!({"index": i, "status": "invalid", "error": format!("{}: {}", e.path, e.message)}),
            false,
        ),
        Ok((b, values)) => {
            let sim = crate::run_cmd::simulate_any(&b);
            let t2 = Instant::now();
            t.setup
                .fetch_add((t1 - t0).as_nanos() as u64, Ordering::Relaxed);
            t.sim
                .fetch_add((t2 - t1).as_nanos() as u64, Ordering::Relaxed);
            match sim {
                Ok(m) => (
                    json!({"index": i, "params": values, "status": "ok", "metrics": m}),
                    true,
                ),
                Err(e) => (
                    json!({"index": i, "params": values, "status": "failed", "error": e}),
                    false,
                ),
            }
        }
    };
    (line.to_string(), ok)
}

#[derive(Default)]
struct Timers {
    setup: AtomicU64,
    sim: AtomicU64,
    output: AtomicU64,
}

/// A sweep's I/O problem.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The output file exists and `--resume` was not given.
    #[error("{0} exists: pass --resume to continue it, or remove it")]
    Exists(PathBuf),
    /// An I/O failure.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// An output file is refused (an input, a symbolic link, a device, read-only, …).
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A line of the file to resume is not one of this sweep's.
    #[error("{path}:{line}: not a sample line of this sweep ({message})")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// What.
        message: String,
    },
}

/// What a sweep did.
pub struct Report {
    /// Samples run now.
    pub ran: usize,
    /// Samples skipped because already in the file.
    pub skipped: usize,
    /// Failed samples among those run now.
    pub failed: usize,
    /// Total simulation time (s, summed over threads).
    pub sim_seconds: f64,
    /// Total setup time: sampling, parsing, validation (s).
    pub setup_seconds: f64,
    /// Total output time: serialising and writing lines (s).
    pub output_seconds: f64,
    /// Wall time (s).
    pub wall_seconds: f64,
    /// The JSON Lines file.
    pub file: PathBuf,
}

/// The manifest next to a shard's lines: what `merge` needs to check completeness and
/// print rerun commands.
#[derive(Debug, Serialize, Deserialize)]
pub struct Manifest {
    /// The scenario file as given.
    pub scenario: String,
    /// Total samples of the sweep.
    pub samples: u64,
    /// The sweep's seed.
    pub seed: u64,
    /// This shard.
    pub shard: u64,
    /// Number of shards.
    pub shards: u64,
}

/// Reads the complete lines of `path`, truncating a partial last line; returns the
/// indices present.
fn resume_file(path: &Path, samples: u64) -> Result<BTreeSet<u64>, SweepError> {
    let io = |source| SweepError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut text = String::new();
    let mut f = OpenOptions::new()
        .read(true)
        .write(true)
        .open(path)
        .map_err(io)?;
    f.read_to_string(&mut text).map_err(io)?;
    let complete = text.rfind('\n').map_or(0, |k| k + 1);
    let mut done = BTreeSet::new();
    for (n, line) in text[..complete].lines().enumerate() {
        let v: Value = serde_json::from_str(line).map_err(|e| SweepError::Corrupt {
            path: path.to_path_buf(),
            line: n + 1,
            message: e.to_string(),
        })?;
        match v.get("index").and_then(Value::as_u64) {
            Some(i) if i < samples && done.insert(i) => {}
            _ => {
                return Err(SweepError::Corrupt {
                    path: path.to_path_buf(),
                    line: n + 1,
                    message: "missing, out-of-range or repeated index".into(),
                });
            }
        }
    }
    if complete < text.len() {
        f.set_len(complete as u64).map_err(io)?;
    }
    f.seek(SeekFrom::End(0)).map_err(io)?;
    Ok(done)
}

/// Runs this shard's samples that are not yet in `out`'s file.
pub fn sweep(
    plan: &Plan,
    samples: u64,
    shard: Shard,
    out: &Path,
    resume: bool,
    jobs: Option<usize>,
) -> Result<Report, SweepError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| SweepError::Io { path, source }
    };
    std::fs::create_dir_all(out).map_err(io(out))?;
    let file = out.join(shard.file_name());
    let manifest = Manifest {
        scenario: plan.source.path.display().to_string(),
        samples,
        seed: plan.seed,
        shard: shard.index,
        shards: shard.count,
    };
    let manifest_path = out.join(format!("shard-{}-of-{}.json", shard.index, shard.count));
    let inputs = [plan.source.path.as_path()];
    check_file_target(&file, &inputs)?;
    check_file_target(&manifest_path, &inputs)?;
    let done = if file.exists() {
        if !resume {
            return Err(SweepError::Exists(file));
        }
        resume_file(&file, samples)?
    } else {
        BTreeSet::new()
    };
    let json = serde_json::to_string_pretty(&manifest).unwrap_or_default();
    write_file_atomically(&manifest_path, &inputs, |w| -> Result<(), SweepError> {
        w.write_all(json.as_bytes()).map_err(io(&manifest_path))
    })?;
    let writer = OpenOptions::new()
        .create(true)
        .append(true)
        .open(&file)
        .map_err(io(&file))?;
    let todo: Vec<u64> = (shard.index..samples)
        .step_by(shard.count as usize)
        .filter(|i| !done.contains(i))
        .collect();
    let total = todo.len();
    let timers = Timers::default();
    let failed = AtomicUsize::new(0);
    let finished = AtomicUsize::new(0);
    let progress = Progress::new(total as u64);
    let writer = Mutex::new(writer);
    let first_error: Mutex<Option<std::io::Error>> = Mutex::new(None);
    let start = Instant::now();
    let work = || {
        todo.par_iter().for_each(|&i| {
            let (mut line, ok) = run_sample(plan, i, &timers);
            let t0 = Instant::now();
            line.push('\n');
            if !ok {
                failed.fetch_add(1, Ordering::Relaxed);
            }
            {
                let mut w = writer.lock().unwrap_or_else(|p| p.into_inner());
                if let Err(e) = w.write_all(line.as_bytes()).and_then(|_| w.flush()) {
                    first_error
                        .lock()
                        .unwrap_or_else(|p| p.into_inner())
                        .get_or_insert(e);
                }
            }
            timers
                .output
                .fetch_add(t0.elapsed().as_nanos() as u64, Ordering::Relaxed);
            let n = finished.fetch_add(1, Ordering::Relaxed) + 1;
            progress.tick(n as u64, failed.load(Ordering::Relaxed) as u64);
        })
    };
    match jobs {
        Some(j) => match rayon::ThreadPoolBuilder::new().num_threads(j).build() {
            Ok(pool) => pool.install(work),
            Err(_) => work(),
        },
        None => work(),
    }
    progress.finish();
    if let Some(e) = first_error.into_inner().unwrap_or(None) {
        return Err(SweepError::Io {
            path: file,
            source: e,
        });
    }
    let s = |a: &AtomicU64| a.load(Ordering::Relaxed) as f64 * 1e-9;
    Ok(Report {
        ran: total,
        skipped: done.len(),
        failed: failed.into_inner(),
        sim_seconds: s(&timers.sim),
        setup_seconds: s(&timers.setup),
        output_seconds: s(&timers.output),
        wall_seconds: start.elapsed().as_secs_f64(),
        file,
    })
}

/// A progress bar on a terminal, plain lines otherwise.
struct Progress {
    bar: Option<indicatif::ProgressBar>,
    total: u64,
    start: Instant,
    last: Mutex<Instant>,
}

impl Progress {
    fn new(total: u64) -> Self {
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = indicatif::ProgressBar::new(total);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} samples  {elapsed} elapsed, ETA {eta}  {msg}",
            ) {
                b.set_style(style);
            }
            b
        });
        Self {
            bar,
            total,
            start: Instant::now(),
            last: Mutex::new(Instant::now()),
        }
    }

    fn tick(&self, done: u64, failed: u64) {
        if let Some(b) = &self.bar {
            b.set_position(done);
            if failed > 0 {
                b.set_message(format!("{failed} failed"));
            }
            return;
        }
        let mut last = self.last.lock().unwrap_or_else(|p| p.into_inner());
        if done == self.total || last.elapsed().as_secs_f64() >= 5.0 {
            *last = Instant::now();
            let el = self.start.elapsed().as_secs_f64();
            let eta = el / done as f64 * (self.total - done) as f64;
            eprintln!(
                "sweep: {done}/{} samples, {failed} failed, {el:.1} s elapsed, ETA {eta:.1} s",
                self.total
            );
        }
    }

    fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish();
        }
    }
}

/// Reads a merged or shard JSON Lines file as values.
pub fn read_lines(path: &Path) -> Result<Vec<Value>, SweepError> {
    let mut text = String::new();
    File::open(path)
        .and_then(|mut f| f.read_to_string(&mut text))
        .map_err(|source| SweepError::Io {
            path: path.to_path_buf(),
            source,
        })?;
    let complete = text.rfind('\n').map_or(0, |k| k + 1);
    text[..complete]
        .lines()
        .enumerate()
        .map(|(n, l)| {
            serde_json::from_str(l).map_err(|e| SweepError::Corrupt {
                path: path.to_path_buf(),
                line: n + 1,
                message: e.to_string(),
            })
        })
        .collect()
}
