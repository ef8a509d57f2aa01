//! `slidemode merge`: shard outputs into one summary (statistics per metric, failure rate,
//! worst samples with the command that reruns each), plus histograms and box plots.

use crate::output::{IoError, OutputError, check_replaceable, write_dir_atomically, write_file};
use crate::plot::{self, PlotError};
use crate::sweep::{Manifest, SweepError, read_lines};
use serde::Serialize;
use serde_json::Value;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The summary's marker file.
pub const MARKER: &str = "summary.json";

/// Worst samples listed.
pub const WORST: usize = 5;

/// A merge that cannot proceed.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// Reading a shard failed.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// No shard in the directories.
    #[error("no samples-*.jsonl in {0}")]
    Empty(String),
    /// Shards of different sweeps.
    #[error("{0}")]
    Mismatch(String),
    /// Writing failed.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The output directory was refused or could not be replaced.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A histogram failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Serialising failed.
    #[error("cannot serialise the summary: {0}")]
    Json(#[from] serde_json::Error),
}

/// Statistics of one metric over the successful samples.
#[derive(Debug, Serialize)]
pub struct Stats {
    /// Samples with a finite value.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1).
    pub std: f64,
    /// Minimum.
    pub min: f64,
    /// 5th percentile (nearest rank).
    pub p5: f64,
    /// Median (nearest rank).
    pub p50: f64,
    /// 95th percentile (nearest rank).
    pub p95: f64,
    /// Maximum.
    pub max: f64,
}

fn stats(mut v: Vec<f64>) -> Stats {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let mean = v.iter().sum::<f64>() / n as f64;
    let var = if n > 1 {
        v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1) as f64
    } else {
        0.0
    };
    let pct = |p: f64| v[((p * n as f64).ceil() as usize).clamp(1, n) - 1];
    Stats {
        count: n,
        mean,
        std: var.sqrt(),
        min: v[0],
        p5: pct(0.05),
        p50: pct(0.5),
        p95: pct(0.95),
        max: v[n - 1],
    }
}

/// One of the worst samples.
#[derive(Debug, Serialize)]
pub struct Worst {
    /// Sample index.
    pub index: u64,
    /// The ranking metric's value (null for a failed sample).
    pub value: Option<f64>,
    /// The parameters drawn.
    pub params: Value,
    /// The command that reruns this sample alone, with its plots.
    pub rerun: String,
}

/// The merged summary.
#[derive(Debug, Serialize)]
pub struct Summary {
    /// The scenario file.
    pub scenario: String,
    /// The sweep's seed.
    pub seed: u64,
    /// Samples of the sweep.
    pub samples: u64,
    /// Samples found in the shards.
    pub found: u64,
    /// Indices missing (first 20).
    pub missing: Vec<u64>,
    /// Failed or invalid samples.
    pub failures: u64,
    /// failures / found.
    pub failure_rate: f64,
    /// Per metric (`ise1` = ISE of joint 1, …).
    pub metrics: BTreeMap<String, Stats>,
    /// The metric the worst samples are ranked by.
    pub worst_by: String,
    /// Failed samples first, then the largest values.
    pub worst: Vec<Worst>,
}

fn flatten(m: &Value) -> Vec<(String, Option<f64>)> {
    let mut out = Vec::new();
    if let Value::Object(map) = m {
        for (k, v) in map {
            if let Value::Array(a) = v {
                for (j, x) in a.iter().enumerate() {
                    out.push((format!("{k}{}", j + 1), x.as_f64()));
                }
            }
        }
    }
    out
}

/// Merges the shard files of `dirs` into `out`; returns the printed summary.
pub fn merge(dirs: &[PathBuf], out: &Path, worst_by: &str) -> Result<String, MergeError> {
    let inputs: Vec<&Path> = dirs.iter().map(PathBuf::as_path).collect();
    check_replaceable(out, MARKER, &inputs)?;
    let mut manifest: Option<Manifest> = None;
    let mut lines: BTreeMap<u64, (Value, String)> = BTreeMap::new();
    for dir in dirs {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| IoError::new("read", dir, e))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .collect();
        entries.sort();
        for p in entries {
            let name = p
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            if name.starts_with("shard-") && name.ends_with(".json") {
                let text = std::fs::read_to_string(&p).map_err(|e| IoError::new("read", &p, e))?;
                let m: Manifest = serde_json::from_str(&text)
                    .map_err(|e| MergeError::Mismatch(format!("{}: {e}", p.display())))?;
                if let Some(prev) = &manifest {
                    if (prev.samples, prev.seed, &prev.scenario) != (m.samples, m.seed, &m.scenario)
                    {
                        return Err(MergeError::Mismatch(format!(
                            "{}: another sweep ({} / {} samples / seed {}) than {} / {} / {}",
                            p.display(),
                            m.scenario,
                            m.samples,
                            m.seed,
                            prev.scenario,
                            prev.samples,
                            prev.seed
                        )));
                    }
                } else {
                    manifest = Some(m);
                }
            } else if name.starts_with("samples-") && name.ends_with(".jsonl") {
                for v in read_lines(&p)? {
                    let i = v.get("index").and_then(Value::as_u64).ok_or_else(|| {
                        MergeError::Mismatch(format!("{}: a line without an index", p.display()))
                    })?;
                    let text = v.to_string();
                    if lines.get(&i).is_some_and(|(_, prev)| *prev != text) {
                        return Err(MergeError::Mismatch(format!(
                            "sample {i} differs between shards ({})",
                            p.display()
                        )));
                    }
                    lines.insert(i, (v, text));
                }
            }
        }
    }
    let dirs_text = dirs
        .iter()
        .map(|d| d.display().to_string())
        .collect::<Vec<_>>()
        .join(" ");
    let manifest = manifest.ok_or(MergeError::Empty(dirs_text))?;
    let missing: Vec<u64> = (0..manifest.samples)
        .filter(|i| !lines.contains_key(i))
        .take(20)
        .collect();
    let mut values: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    let mut failures = 0u64;
    let mut ranking: Vec<(u64, Option<f64>)> = Vec::new();
    for (&i, (v, _)) in &lines {
        if v.get("status").and_then(Value::as_str) != Some("ok") {
            failures += 1;
            ranking.push((i, None));
            continue;
        }
        let flat = flatten(v.get("metrics").unwrap_or(&Value::Null));
        let mut rank = None;
        for (k, x) in flat {
            if k == worst_by {
                rank = x;
            }
            let e = values.entry(k).or_default();
            if let Some(x) = x.filter(|x| x.is_finite()) {
                e.push(x);
            }
        }
        ranking.push((i, Some(rank.unwrap_or(f64::NAN))));
    }
    // Failures first, then descending values (NaN = not settled counts as worst).
    ranking.sort_by(|a, b| match (a.1, b.1) {
        (None, None) => a.0.cmp(&b.0),
        (None, _) => std::cmp::Ordering::Less,
        (_, None) => std::cmp::Ordering::Greater,
        (Some(x), Some(y)) => {
            let key = |v: f64| if v.is_nan() { f64::INFINITY } else { v };
            key(y).total_cmp(&key(x)).then(a.0.cmp(&b.0))
        }
    });
    let worst = ranking
        .iter()
        .take(WORST)
        .map(|&(i, value)| Worst {
            index: i,
            value: value.filter(|v| v.is_finite()),
            params: lines[&i].0.get("params").cloned().unwrap_or(Value::Null),
            rerun: format!(
                "slidemode sweep {} --samples {} --only {i} --out target/sample-{i}",
                manifest.scenario, manifest.samples
            ),
        })
        .collect();
    let found = lines.len() as u64;
    let metrics: BTreeMap<String, Stats> = values
        .iter()
        .filter(|(_, v)| !v.is_empty())
        .map(|(k, v)| (k.clone(), stats(v.clone())))
        .collect();
    let summary = Summary {
        scenario: manifest.scenario.clone(),
        seed: manifest.seed,
        samples: manifest.samples,
        found,
        missing,
        failures,
        failure_rate: if found > 0 {
            failures as f64 / found as f64
        } else {
            0.0
        },
        metrics,
        worst_by: worst_by.to_string(),
        worst,
    };
    let text = render(&summary);
    let json = serde_json::to_string_pretty(&summary)?;
    let mut all = String::new();
    for (_, t) in lines.values() {
        all.push_str(t);
        all.push('\n');
    }
    let figs: Vec<(String, String)> = values
        .iter()
        .filter(|(_, v)| !v.is_empty())
        .map(|(k, v)| {
            plot::histogram(
                &format!("{k} over {} samples", v.len()),
                &metric_axis(k),
                v,
                30,
            )
            .map(|svg| (format!("hist-{k}.svg"), svg))
        })
        .collect::<Result<_, _>>()?;
    let figs = [figs, box_plots(&values)?].concat();
    write_dir_atomically(
        out,
        MARKER,
        &inputs,
        |dir: &Path| -> Result<(), MergeError> {
            write_file(dir, MARKER, json.as_bytes())?;
            write_file(dir, "summary.txt", text.as_bytes())?;
            write_file(dir, "samples.jsonl", all.as_bytes())?;
            for (n, svg) in &figs {
                write_file(dir, n, svg.as_bytes())?;
            }
            Ok(())
        },
    )?;
    Ok(text)
}

/// One box-plot figure per metric family (`box-ise.svg`: a box per joint, ise1, ise2, …),
/// the joints of one family sharing its unit.
fn box_plots(values: &BTreeMap<String, Vec<f64>>) -> Result<Vec<(String, String)>, PlotError> {
    let mut families: BTreeMap<&str, Vec<plot::BoxStats>> = BTreeMap::new();
    for (k, v) in values {
        let base = k.trim_end_matches(|c: char| c.is_ascii_digit());
        if let Some(b) = plot::BoxStats::of(k.clone(), v) {
            families.entry(base).or_default().push(b);
        }
    }
    families
        .into_iter()
        .map(|(base, boxes)| {
            let samples = values
                .iter()
                .filter(|(k, _)| k.trim_end_matches(|c: char| c.is_ascii_digit()) == base)
                .map(|(_, v)| v.len())
                .max()
                .unwrap_or(0);
            plot::boxes(
                &format!("{base} per joint over {samples} samples"),
                &metric_axis(base),
                &boxes,
            )
            .map(|svg| (format!("box-{base}.svg"), svg))
        })
        .collect()
}

/// The x-axis label of a metric's histogram, with its unit.
fn metric_axis(k: &str) -> String {
    let base = k.trim_end_matches(|c: char| c.is_ascii_digit());
    let unit = match base {
        "ec" => "N²·m²·s",
        "ise" => "rad²·s",
        "iae" => "rad·s",
        "itae" => "rad·s²",
        "st" => "s",
        "chattering" => "N·m/s",
        _ => "",
    };
    format!("{k} ({unit})")
}

fn render(s: &Summary) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "{}: {} of {} samples, {} failed ({:.2} %)",
        s.scenario,
        s.found,
        s.samples,
        s.failures,
        100.0 * s.failure_rate
    );
    if !s.missing.is_empty() {
        let _ = writeln!(t, "missing samples (first 20): {:?}", s.missing);
    }
    let _ = writeln!(
        t,
        "{:<14} {:>7} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}",
        "metric", "n", "mean", "std", "min", "p5", "p50", "p95", "max"
    );
    for (k, m) in &s.metrics {
        let _ = writeln!(
            t,
            "{k:<14} {:>7} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e}",
            m.count, m.mean, m.std, m.min, m.p5, m.p50, m.p95, m.max
        );
    }
    let _ = writeln!(t, "worst by {}:", s.worst_by);
    for w in &s.worst {
        let v = w
            .value
            .map_or_else(|| "failed/not settled".into(), |v| format!("{v:.5e}"));
        let _ = writeln!(t, "  #{} {v} {}\n    {}", w.index, w.params, w.rerun);
    }
    t
}
