//! `slidemode sweep` and `merge`: 3 shards in separate processes give the same sample
//! lines and summary as one unsharded run; a killed shard resumed with `--resume` ends with
//! every sample exactly once.

mod cli_support;

use cli_support::{bin, ok, repo, scratch};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::{Duration, Instant};

const SAMPLES: &str = "12";

/// The lines of every samples-*.jsonl of `dir`, keyed by index (a repeated index fails).
fn lines(dir: &Path) -> BTreeMap<u64, String> {
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(dir).expect("read dir") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "jsonl") {
            for l in std::fs::read_to_string(&p).expect("read").lines() {
                let v: serde_json::Value = serde_json::from_str(l).expect("a JSON line");
                let i = v["index"].as_u64().expect("index");
                assert!(out.insert(i, l.to_string()).is_none(), "sample {i} twice");
            }
        }
    }
    out
}

fn sweep(out: &Path, extra: &[&str]) -> std::process::Command {
    let mut c = sweep_n(out, SAMPLES);
    c.args(extra);
    c
}

/// `slidemode sweep` of the small scenario, `samples` samples into `out`.
fn sweep_n(out: &Path, samples: &str) -> std::process::Command {
    let mut c = bin();
    c.arg("sweep")
        .arg(repo("scenarios/sweep_small.toml"))
        .args(["--samples", samples])
        .arg("--out")
        .arg(out);
    c
}

/// The number after `key` in `line` (up to the next space).
fn number_after(line: &str, key: &str) -> f64 {
    let rest = &line[line
        .find(key)
        .unwrap_or_else(|| panic!("{key:?} in {line}"))
        + key.len()..];
    rest.split(' ').next().unwrap().parse().expect(key)
}

/// The summary line's overhead is (setup + output) / simulation as a percentage, to the
/// rounding of the printed figures (4 decimals for setup and output, 3 for the rest).
fn check_overhead(stderr: &str) {
    let line = stderr
        .lines()
        .find(|l| l.contains("summed over threads"))
        .unwrap_or_else(|| panic!("no summary line in {stderr}"));
    let sim = number_after(line, "simulation ");
    let setup = number_after(line, "setup ");
    let output = number_after(line, "output ");
    let overhead = number_after(line, "(overhead ");
    assert!(sim > 0.0 && setup > 0.0, "{line}");
    let want = 100.0 * (setup + output) / sim;
    // ±5e-5 on each part, ±5e-4 on sim (relative 5e-4 / sim), ±5e-4 on the printed value.
    let slack = 100.0 * 1e-4 / sim + want * 5e-4 / sim + 5e-4;
    assert!(
        (overhead - want).abs() <= slack,
        "{overhead} vs {want} ± {slack}: {line}"
    );
}

/// One sample has no spread: its merged standard deviation is 0, not 0/0.
#[test]
fn a_single_sample_merges_with_zero_deviation() {
    let d = scratch("one-sample");
    ok(&mut sweep_n(&d.join("s"), "1"));
    ok(bin()
        .arg("merge")
        .arg(d.join("s"))
        .arg("--out")
        .arg(d.join("m")));
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join("m/summary.json")).expect("read"))
            .expect("json");
    let ise1 = &summary["metrics"]["ise1"];
    assert_eq!(ise1["count"], 1);
    assert_eq!(ise1["std"], 0.0, "{ise1}");
    assert_eq!(ise1["p50"], ise1["mean"], "{ise1}");
}

#[test]
fn a_sample_count_off_the_grid_is_noted() {
    let d = scratch("off-grid");
    let o = ok(&mut sweep_n(&d.join("out"), "4"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("note: 4 samples do not cover the 3-point grid a whole number of times"),
        "{err}"
    );
}

/// Without a terminal the sweep reports progress on stderr: every 5 s, and once when the
/// last sample is done, with the samples done and failed (ETA 0 by then).
#[test]
fn the_progress_report_ends_with_every_sample_done() {
    let d = scratch("progress");
    let o = ok(&mut sweep_n(&d.join("out"), "2"));
    let err = String::from_utf8_lossy(&o.stderr);
    let last = err
        .lines()
        .rfind(|l| l.starts_with("sweep: ") && l.contains(" ETA "))
        .unwrap_or_else(|| panic!("no progress line in {err}"));
    assert!(last.starts_with("sweep: 2/2 samples, 0 failed, "), "{last}");
    assert!(last.ends_with(" s elapsed, ETA 0.0 s"), "{last}");
}

#[test]
fn three_shards_in_separate_processes_equal_the_unsharded_sweep() {
    let d = scratch("shards");
    let whole_run = ok(&mut sweep(&d.join("whole"), &[]));
    // 12 samples cover the 3-point grid 4 times: no note.
    let err = String::from_utf8_lossy(&whole_run.stderr);
    assert!(!err.contains("note:"), "{err}");
    check_overhead(&err);
    let children: Vec<_> = (0..3)
        .map(|i| {
            sweep(&d.join(format!("s{i}")), &["--shard", &format!("{i}/3")])
                .spawn()
                .expect("spawn shard")
        })
        .collect();
    for mut c in children {
        assert!(c.wait().expect("wait").success());
    }
    let whole = lines(&d.join("whole"));
    let mut sharded = BTreeMap::new();
    for i in 0..3 {
        for (k, v) in lines(&d.join(format!("s{i}"))) {
            assert_eq!(k % 3, i, "sample {k} in shard {i}");
            assert!(sharded.insert(k, v).is_none());
        }
    }
    assert_eq!(whole.len(), 12);
    assert_eq!(
        whole, sharded,
        "byte-identical lines after sorting by index"
    );

    let m1 = d.join("merged-whole");
    let m3 = d.join("merged-shards");
    ok(bin()
        .arg("merge")
        .arg(d.join("whole"))
        .arg("--out")
        .arg(&m1));
    ok(bin()
        .arg("merge")
        .args((0..3).map(|i| d.join(format!("s{i}"))))
        .arg("--out")
        .arg(&m3));
    let read = |p: &Path| std::fs::read(p).expect("read");
    assert_eq!(
        read(&m1.join("summary.json")),
        read(&m3.join("summary.json"))
    );
    assert_eq!(
        read(&m1.join("samples.jsonl")),
        read(&m3.join("samples.jsonl"))
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&read(&m1.join("summary.json"))).expect("json");
    assert_eq!(summary["found"], 12);
    assert_eq!(summary["failures"], 0);
    assert!(summary["metrics"]["ise1"]["p95"].as_f64().expect("p95") > 0.0);
    // The statistics of ISE₁ over the 12 samples, by hand: the sample standard deviation
    // (n − 1) and nearest-rank percentiles (rank ⌈p n⌉: 1, 6 and 12 of 12).
    let mut v: Vec<f64> = whole
        .values()
        .map(|l| {
            let j: serde_json::Value = serde_json::from_str(l).unwrap();
            j["metrics"]["ise"][0].as_f64().unwrap()
        })
        .collect();
    v.sort_by(f64::total_cmp);
    let mean = v.iter().sum::<f64>() / 12.0;
    let std = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 11.0).sqrt();
    let ise1 = &summary["metrics"]["ise1"];
    let got = |k: &str| ise1[k].as_f64().unwrap_or_else(|| panic!("{k} in {ise1}"));
    assert_eq!(ise1["count"], 12);
    assert!((got("mean") - mean).abs() <= 1e-12 * mean.abs(), "{ise1}");
    assert!((got("std") - std).abs() <= 1e-12 * std, "{ise1} vs {std}");
    assert_eq!(
        [got("min"), got("p5"), got("p50"), got("p95"), got("max")],
        [v[0], v[0], v[5], v[11], v[11]],
        "{ise1}"
    );
    assert!(m1.join("hist-ise1.svg").exists());
    // Box plots beside the histograms: one figure per metric, a box per joint; each
    // axis in the metric's unit.
    for (family, unit) in [
        ("ec", "N²·m²·s"),
        ("ise", "rad²·s"),
        ("iae", "rad·s"),
        ("itae", "rad·s²"),
        ("st", "s"),
        ("chattering", "N·m/s"),
    ] {
        let hist = std::fs::read_to_string(m1.join(format!("hist-{family}2.svg"))).expect(family);
        assert!(hist.contains(&format!("{family}2 ({unit})")), "{family}");
        let svg = std::fs::read_to_string(m1.join(format!("box-{family}.svg"))).expect(family);
        assert!(svg.contains(&format!("{family} ({unit})")), "{family}");
        assert!(
            svg.contains(&format!("{family}1")) && svg.contains(&format!("{family}2")),
            "{family}: a box per joint"
        );
        assert!(svg.contains("p25 to p75") && svg.contains("12 samples"));
    }
}

#[test]
fn a_killed_shard_resumes_without_duplicates_or_losses() {
    let d = scratch("resume");
    let whole = d.join("whole");
    ok(&mut sweep(&whole, &["--jobs", "1"]));
    let part = d.join("part");
    let file = part.join("samples-0-of-1.jsonl");
    let mut child = sweep(&part, &["--jobs", "1"]).spawn().expect("spawn");
    let start = Instant::now();
    loop {
        let n = std::fs::read_to_string(&file).map_or(0, |t| t.lines().count());
        if n >= 3 || start.elapsed() > Duration::from_secs(120) {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().expect("kill");
    child.wait().expect("reap");
    let before = lines(&part).len();
    assert!((3..12).contains(&before), "killed mid-run ({before} lines)");
    // A line cut in the middle by the kill is dropped and redone.
    let mut text = std::fs::read_to_string(&file).expect("read");
    text.push_str("{\"index\":11,\"metr");
    std::fs::write(&file, text).expect("write");
    // Without --resume the file is not touched.
    let o = sweep(&part, &["--jobs", "1"]).output().expect("run");
    assert_eq!(o.status.code(), Some(2));
    ok(&mut sweep(&part, &["--jobs", "1", "--resume"]));
    assert_eq!(lines(&part), lines(&whole));
}

#[test]
fn shard_env_reads_slurm_and_indexed_job_variables() {
    let d = scratch("env");
    let mut c = sweep(&d.join("slurm"), &["--shard", "env"]);
    c.env("SLURM_ARRAY_TASK_ID", "5")
        .env("SLURM_ARRAY_TASK_MIN", "4")
        .env("SLURM_ARRAY_TASK_COUNT", "4");
    ok(&mut c);
    assert!(d.join("slurm/samples-1-of-4.jsonl").exists());
    let mut c = sweep(&d.join("k8s"), &["--shard", "env"]);
    c.env("JOB_COMPLETION_INDEX", "2")
        .env("SLIDEMODE_SHARD_COUNT", "3");
    ok(&mut c);
    let got = lines(&d.join("k8s"));
    assert_eq!(got.keys().copied().collect::<Vec<_>>(), vec![2, 5, 8, 11]);
    let o = sweep(&d.join("none"), &["--shard", "env"])
        .output()
        .expect("run");
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn only_reruns_one_sample_with_the_sweeps_values() {
    let d = scratch("only");
    ok(&mut sweep(&d.join("all"), &[]));
    let all = lines(&d.join("all"));
    let line: serde_json::Value = serde_json::from_str(&all[&7]).expect("json");
    let one = d.join("one");
    ok(&mut sweep(&one, &["--only", "7"]));
    let r: serde_json::Value =
        serde_json::from_slice(&std::fs::read(one.join("results.json")).expect("read"))
            .expect("json");
    assert_eq!(r["metrics"], line["metrics"]);
}

/// Writes a hand-made shard into `dir`: its manifest (a sweep of `samples` samples of
/// "x.toml", seed 1) and its samples file of `lines`, beside stray files merge must not
/// read (a JSON file that is no manifest, JSON lines that are no samples file).
fn hand_shard(dir: &Path, shard: u64, samples: u64, lines: &[&str]) {
    std::fs::create_dir_all(dir).expect("mkdir");
    let manifest = format!(
        r#"{{"scenario": "x.toml", "samples": {samples}, "seed": 1, "shard": {shard}, "shards": 2}}"#
    );
    std::fs::write(dir.join(format!("shard-{shard}-of-2.json")), manifest).expect("write");
    let text: String = lines.iter().map(|l| format!("{l}\n")).collect();
    std::fs::write(dir.join(format!("samples-{shard}-of-2.jsonl")), text).expect("write");
    for stray in [
        "notes.json",
        "shard-notes.txt",
        "other.jsonl",
        "samples-notes.txt",
    ] {
        std::fs::write(dir.join(stray), "not a manifest, not a sample\n").expect("write");
    }
}

fn merge_summary(dirs: &[&Path], out: &Path, worst_by: &str) -> serde_json::Value {
    ok(bin()
        .arg("merge")
        .args(dirs)
        .args(["--worst-by", worst_by])
        .arg("--out")
        .arg(out));
    serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("read")).expect("json")
}

/// Six samples over two hand-made shards: 3 and 5 missing, 2 failed, 0 in both shards
/// (the same line: merged once), 1 not settled (st null). Counted and ranked by hand.
#[test]
fn merge_counts_missing_and_failed_samples_and_ranks_the_worst() {
    let d = scratch("hand-merge");
    let s0 = r#"{"index": 0, "status": "ok", "params": {"k": 0}, "metrics": {"ise": [1.0, 5.0], "st": [0.5, 0.25]}}"#;
    hand_shard(
        &d.join("a"),
        0,
        6,
        &[
            s0,
            r#"{"index": 2, "status": "failed", "params": {"k": 2}, "error": "diverged"}"#,
            r#"{"index": 4, "status": "ok", "params": {"k": 4}, "metrics": {"ise": [2.0, 0.5], "st": [0.75, 0.5]}}"#,
        ],
    );
    hand_shard(
        &d.join("b"),
        1,
        6,
        &[
            r#"{"index": 1, "status": "ok", "params": {"k": 1}, "metrics": {"ise": [6.0, 2.0], "st": [null, null]}}"#,
            s0,
        ],
    );
    let (a, b) = (d.join("a"), d.join("b"));
    let s = merge_summary(&[&a, &b], &d.join("m"), "ise2");
    assert_eq!(s["samples"], 6);
    assert_eq!(s["found"], 4);
    assert_eq!(s["missing"], serde_json::json!([3, 5]));
    assert_eq!(s["failures"], 1);
    assert_eq!(s["failure_rate"], 0.25);
    // ise₁ over the ok samples 0, 1, 4: 1, 6, 2; st₁ over the settled ones: 0.5, 0.75.
    let ise1 = &s["metrics"]["ise1"];
    let got: Vec<f64> = ["count", "mean", "min", "p50", "max"]
        .map(|k| ise1[k].as_f64().unwrap())
        .into();
    assert_eq!(got, [3.0, 3.0, 1.0, 2.0, 6.0], "{ise1}");
    assert_eq!(s["metrics"]["st1"]["count"], 2);
    assert_eq!(s["metrics"]["st1"]["mean"], 0.625);
    // The failed sample first, then ise₂ descending: 5 (#0), 2 (#1), 0.5 (#4).
    use serde_json::json;
    let worst = |s: &serde_json::Value| -> Vec<(u64, serde_json::Value)> {
        s["worst"]
            .as_array()
            .expect("worst")
            .iter()
            .map(|w| (w["index"].as_u64().unwrap(), w["value"].clone()))
            .collect()
    };
    assert_eq!(
        worst(&s),
        [
            (2, json!(null)),
            (0, json!(5.0)),
            (1, json!(2.0)),
            (4, json!(0.5))
        ]
    );
    assert_eq!(s["worst"][1]["params"], json!({"k": 0}));
    assert!(
        s["worst"][1]["rerun"]
            .as_str()
            .unwrap()
            .contains("x.toml --samples 6 --only 0")
    );
    // By st₁: the unsettled sample (null) ranks above every settled one.
    let s = merge_summary(&[&a, &b], &d.join("m-st"), "st1");
    assert_eq!(
        worst(&s),
        [
            (2, json!(null)),
            (1, json!(null)),
            (4, json!(0.75)),
            (0, json!(0.5))
        ]
    );
    // Figures: each histogram's axis names its metric and unit; each family's box plot
    // counts the samples of its own metrics (ise: 3, st: 2 settled).
    let svg = |name: &str| std::fs::read_to_string(d.join("m").join(name)).expect(name);
    assert!(svg("hist-ise1.svg").contains("ise1 (rad²·s)"));
    assert!(svg("hist-st2.svg").contains("st2 (s)"));
    assert!(svg("box-ise.svg").contains("ise per joint over 3 samples"));
    assert!(svg("box-st.svg").contains("st per joint over 2 samples"));
    assert!(svg("box-st.svg").contains("st (s)"));
    let merged = std::fs::read_to_string(d.join("m/samples.jsonl")).expect("read");
    assert_eq!(merged.lines().count(), 4, "sample 0 once");
    let text = std::fs::read_to_string(d.join("m/summary.txt")).expect("read");
    assert!(
        text.starts_with(
            "x.toml: 4 of 6 samples, 1 failed (25.00 %)\nmissing samples (first 20): [3, 5]\n"
        ),
        "{text}"
    );
}

/// Shards of different sweeps, or one sample with two different lines, are not merged.
#[test]
fn merge_refuses_shards_that_disagree() {
    let d = scratch("hand-merge-refused");
    let line =
        |ise: f64| format!(r#"{{"index": 0, "status": "ok", "metrics": {{"ise": [{ise}, 1.0]}}}}"#);
    hand_shard(&d.join("a"), 0, 6, &[&line(1.0)]);
    hand_shard(&d.join("b"), 1, 6, &[&line(2.0)]);
    hand_shard(&d.join("c"), 1, 7, &[]);
    let refused = |dirs: [&str; 2], what: &str| {
        let o = bin()
            .arg("merge")
            .args(dirs.map(|n| d.join(n)))
            .arg("--out")
            .arg(d.join("m"))
            .output()
            .expect("spawn");
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(what), "{err}");
        assert!(!d.join("m").exists(), "no partial output");
    };
    refused(["a", "b"], "sample 0 differs between shards");
    // A shard with no samples yet merges: nothing found, no failure rate of 0/0.
    let s = merge_summary(&[&d.join("c")], &d.join("m-empty"), "ise1");
    assert_eq!((&s["found"], &s["failure_rate"]), (&0.into(), &0.0.into()));
    assert_eq!(s["missing"], serde_json::json!([0, 1, 2, 3, 4, 5, 6]));
    refused(
        ["a", "c"],
        "another sweep (x.toml / 7 samples / seed 1) than x.toml / 6 / 1",
    );
}
