//! `slidemode sweep`'s plan, by hand: each distribution's value as the documented function
//! of (seed, sample index), the grid's mixed radix, the `[sweep]` table's checks, `--shard`
//! and `--shard env` parsing, and the checks of a file to `--resume`. The runs are 50 ms
//! long: the simulation itself is `cli_sweep`'s business.

mod cli_support;
// The sweep's generator, compiled here whole to recompute each sample's draws.
#[allow(dead_code)]
#[path = "../src/bin/slidemode/rng.rs"]
mod rng;

use cli_support::{bin, ok, repo, scratch};
use rng::SplitMix;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The small sweep file, 50 ms long, with its `[sweep]` table replaced by `sweep`.
fn scenario(dir: &Path, sweep: &str) -> PathBuf {
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let text = text.replacen("t_final = 5.0", "t_final = 0.05", 1);
    let head = &text[..text.find("[sweep]").expect("a [sweep] table")];
    let f = dir.join("x.toml");
    std::fs::write(&f, format!("{head}{sweep}")).expect("write");
    f
}

/// `slidemode sweep FILE --samples N --out OUT`, with no shard variables inherited.
fn sweep_cmd(file: &Path, samples: u64, out: &Path) -> Command {
    let mut c = bin();
    c.arg("sweep")
        .arg(file)
        .args(["--samples", &samples.to_string()])
        .arg("--out")
        .arg(out);
    for v in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_COUNT",
        "JOB_COMPLETION_INDEX",
        "SLIDEMODE_SHARD_COUNT",
    ] {
        c.env_remove(v);
    }
    c
}

/// Runs `c`, expects the usage exit code 2 and returns stderr.
fn refused(c: &mut Command) -> String {
    let o: Output = c.output().expect("spawn");
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{err}");
    err
}

/// The sample lines of `file`, in file order.
fn lines(file: &Path) -> Vec<Value> {
    std::fs::read_to_string(file)
        .expect("read")
        .lines()
        .map(|l| serde_json::from_str(l).expect("a JSON line"))
        .collect()
}

const SWEEP: &str = r#"[sweep]
seed = 42

[[sweep.param]]
path = "plant.uncertainty.mass"
dist = "uniform"
low = -0.4
high = 0.2

[[sweep.param]]
path = "plant.uncertainty.coriolis"
dist = "normal"
mean = -0.1
std = 0.05

[[sweep.param]]
path = "controller.law.Modified.theta"
dist = "log_uniform"
low = 0.01
high = 0.9

[[sweep.param]]
path = "plant.disturbance[3].seed"
dist = "seed"

[[sweep.param]]
path = "controller.observer.Disturbance.gain[0]"
dist = "choice"
values = [20.0, 40.0, 80.0]

[[sweep.param]]
path = "controller.surface.Linear[1]"
dist = "grid"
values = [2.0, 3.0, 4.0]

[[sweep.param]]
path = "controller.surface.Linear[0]"
dist = "grid"
values = [2.5, 3.5]
"#;

/// Sample i's values as documented: the random parameters draw from
/// SplitMix::for_sample(seed, i) in file order — uniform low + (high − low)u, normal
/// mean + std·N(0, 1), log-uniform exp(ln low + (ln high − ln low)u), seed the high 32 of
/// 64 bits, choice values[u64 mod n] — and the grid parameters take point i mod 6 of the
/// 3 × 2 grid, the first fastest.
#[test]
fn each_sample_draws_the_documented_values() {
    let d = scratch("plan-values");
    let f = scenario(&d, SWEEP);
    ok(&mut sweep_cmd(&f, 12, &d.join("out")));
    let mut got = lines(&d.join("out/samples-0-of-1.jsonl"));
    got.sort_by_key(|l| l["index"].as_u64().expect("index"));
    assert_eq!(got.len(), 12);
    for (i, line) in got.iter().enumerate() {
        assert_eq!(line["status"], "ok", "{line}");
        let p = &line["params"];
        let mut g = SplitMix::for_sample(42, i as u64);
        let uniform = -0.4 + (0.2 - -0.4) * g.next_f64();
        let normal = -0.1 + 0.05 * g.next_normal();
        let (lo, hi) = (0.01f64.ln(), 0.9f64.ln());
        let log_uniform = (lo + (hi - lo) * g.next_f64()).exp();
        let seed = g.next_u64() >> 32;
        let choice = [20.0, 40.0, 80.0][(g.next_u64() % 3) as usize];
        let (grid1, grid0) = ([2.0, 3.0, 4.0][i % 3], [2.5, 3.5][(i / 3) % 2]);
        let want = serde_json::json!({
            "plant.uncertainty.mass": uniform,
            "plant.uncertainty.coriolis": normal,
            "controller.law.Modified.theta": log_uniform,
            "plant.disturbance[3].seed": seed,
            "controller.observer.Disturbance.gain[0]": choice,
            "controller.surface.Linear[1]": grid1,
            "controller.surface.Linear[0]": grid0,
        });
        assert_eq!(p, &want, "sample {i}");
        assert!((-0.4..0.2).contains(&uniform) && (0.01..0.9).contains(&log_uniform));
        assert!(seed < 1 << 32);
    }
    // The samples differ: the values reach the scenario.
    assert_ne!(got[0]["metrics"], got[1]["metrics"]);
}

/// A normal parameter of zero spread is its mean, in every sample.
#[test]
fn a_normal_of_zero_std_is_its_mean() {
    let d = scratch("plan-normal-zero");
    let table = "[sweep]\nseed = 3\n\n[[sweep.param]]\npath = \"plant.uncertainty.mass\"\n\
                 dist = \"normal\"\nmean = -0.25\nstd = 0.0\n";
    let f = scenario(&d, table);
    ok(&mut sweep_cmd(&f, 3, &d.join("out")));
    for line in lines(&d.join("out/samples-0-of-1.jsonl")) {
        assert_eq!(line["params"]["plant.uncertainty.mass"], -0.25, "{line}");
    }
}

/// `[sweep]`'s checks, each naming its key: a file without the table, a path that is no
/// key path or no key of the scenario, and each distribution's bounds (equal bounds, a
/// uniform span past f64::MAX and a zero log-uniform low are refused).
#[test]
fn bad_sweep_tables_are_refused_with_their_key() {
    let param = |body: &str| format!("[sweep]\nseed = 1\n\n[[sweep.param]]\n{body}\n");
    let cases = [
        ("", "(top level): no [sweep] table".to_string()),
        (
            "path = \"plant..mass\"\ndist = \"seed\"",
            "sweep.param[0].path: not a key path (a.b[0].c)".to_string(),
        ),
        (
            "path = \"plant.nothing\"\ndist = \"seed\"",
            "sweep.param[0].path: plant.nothing is not a key of this scenario".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"uniform\"\nlow = 0.2\nhigh = 0.2",
            "sweep.param[0].high: need finite low < high (and high − low finite)".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"uniform\"\nlow = 0.3\nhigh = 0.2",
            "sweep.param[0].high: need finite low < high (and high − low finite)".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"uniform\"\nlow = -1.5e308\nhigh = 1.5e308",
            "sweep.param[0].high: need finite low < high (and high − low finite)".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"log_uniform\"\nlow = 0.0\nhigh = 0.2",
            "sweep.param[0].high: need 0 < low < high".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"log_uniform\"\nlow = 0.2\nhigh = 0.2",
            "sweep.param[0].high: need 0 < low < high".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"normal\"\nmean = 0.0\nstd = -0.1",
            "sweep.param[0].std: need a finite mean and std >= 0".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"choice\"\nvalues = []",
            "sweep.param[0].values: need at least one value".to_string(),
        ),
        (
            "path = \"plant.uncertainty.mass\"\ndist = \"grid\"\nvalues = []",
            "sweep.param[0].values: need at least one value".to_string(),
        ),
    ];
    for (k, (body, want)) in cases.iter().enumerate() {
        let d = scratch(&format!("plan-bad-{k}"));
        let table = if body.is_empty() {
            String::new()
        } else {
            param(body)
        };
        let f = scenario(&d, &table);
        let err = refused(&mut sweep_cmd(&f, 2, &d.join("out")));
        assert!(err.contains(want.as_str()), "case {k}: {want:?} in {err}");
        assert!(!d.join("out").exists(), "case {k}: wrote output");
    }
}

/// `--shard I/N` needs 0 ≤ I < N; `--shard 0/1` is the whole sweep.
#[test]
fn shard_arguments() {
    let d = scratch("plan-shard-args");
    let f = scenario(&d, SWEEP);
    for (arg, want) in [
        ("3/3", "expected I/N with 0 <= I < N"),
        ("0/0", "expected I/N with 0 <= I < N"),
        ("x/3", "expected I/N with 0 <= I < N"),
        ("1-3", "expected I/N (0-based I < N) or env"),
    ] {
        let err = refused(sweep_cmd(&f, 2, &d.join("out")).args(["--shard", arg]));
        assert!(
            err.contains(&format!("--shard \"{arg}\": {want}")),
            "{arg}: {err}"
        );
    }
    ok(sweep_cmd(&f, 2, &d.join("whole")).args(["--shard", " 0 / 1 "]));
    assert_eq!(lines(&d.join("whole/samples-0-of-1.jsonl")).len(), 2);
}

/// `--shard env`'s refusals: a missing count, a value that is no number, an index out of
/// range (Slurm's task ids start at SLURM_ARRAY_TASK_MIN, which defaults to 0).
#[test]
fn shard_env_refusals() {
    let d = scratch("plan-shard-env");
    let f = scenario(&d, SWEEP);
    let cases: [(&[(&str, &str)], &str); 7] = [
        (
            &[("SLURM_ARRAY_TASK_ID", "1")],
            "SLURM_ARRAY_TASK_ID without SLURM_ARRAY_TASK_COUNT",
        ),
        (
            &[
                ("SLURM_ARRAY_TASK_ID", "x"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
            ],
            "SLURM_ARRAY_TASK_ID=\"x\" is not a number",
        ),
        (
            &[
                ("SLURM_ARRAY_TASK_ID", "1"),
                ("SLURM_ARRAY_TASK_MIN", "one"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
            ],
            "SLURM_ARRAY_TASK_MIN=\"one\" is not a number",
        ),
        (
            &[
                ("SLURM_ARRAY_TASK_ID", "4"),
                ("SLURM_ARRAY_TASK_COUNT", "4"),
            ],
            "shard 4 of 4 is out of range",
        ),
        (
            &[("JOB_COMPLETION_INDEX", "0")],
            "JOB_COMPLETION_INDEX without SLIDEMODE_SHARD_COUNT",
        ),
        (
            &[
                ("JOB_COMPLETION_INDEX", "0"),
                ("SLIDEMODE_SHARD_COUNT", "0"),
            ],
            "shard 0 of 0 is out of range",
        ),
        (
            &[
                ("JOB_COMPLETION_INDEX", "0"),
                ("SLIDEMODE_SHARD_COUNT", "-3"),
            ],
            "SLIDEMODE_SHARD_COUNT=\"-3\" is not a number",
        ),
    ];
    for (vars, want) in cases {
        let mut c = sweep_cmd(&f, 2, &d.join("out"));
        c.args(["--shard", "env"]).envs(vars.iter().copied());
        let err = refused(&mut c);
        assert!(
            err.contains(&format!("--shard env: {want}")),
            "{vars:?}: {err}"
        );
    }
    // The last task of a Slurm array 3-5 is shard 2 of 3.
    let mut c = sweep_cmd(&f, 6, &d.join("slurm"));
    c.args(["--shard", "env"]).envs([
        ("SLURM_ARRAY_TASK_ID", "5"),
        ("SLURM_ARRAY_TASK_MIN", "3"),
        ("SLURM_ARRAY_TASK_COUNT", "3"),
    ]);
    ok(&mut c);
    let mut got: Vec<_> = lines(&d.join("slurm/samples-2-of-3.jsonl"))
        .iter()
        .map(|l| l["index"].as_u64().unwrap())
        .collect();
    got.sort();
    assert_eq!(got, [2, 5]);
}

/// A file to resume must hold this sweep's lines: each a JSON object with an index below
/// the sample count, no index twice. The refusal names the line and leaves the file as it
/// was.
#[test]
fn a_file_to_resume_is_checked_line_by_line() {
    let d = scratch("plan-resume-bad");
    let f = scenario(&d, SWEEP);
    for (k, (text, line, why)) in [
        ("{\"index\":0}\nnot json\n", 2, "expected ident"),
        (
            "{\"index\":0}\n{\"index\":0}\n",
            2,
            "missing, out-of-range or repeated index",
        ),
        (
            "{\"index\":3}\n",
            1,
            "missing, out-of-range or repeated index",
        ),
        (
            "{\"index\":1}\n{\"x\":1}\n",
            2,
            "missing, out-of-range or repeated index",
        ),
        (
            "{\"index\":-1}\n",
            1,
            "missing, out-of-range or repeated index",
        ),
    ]
    .into_iter()
    .enumerate()
    {
        let out = d.join(format!("out{k}"));
        std::fs::create_dir_all(&out).expect("mkdir");
        let file = out.join("samples-0-of-1.jsonl");
        std::fs::write(&file, text).expect("write");
        let o = sweep_cmd(&f, 3, &out)
            .arg("--resume")
            .output()
            .expect("spawn");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "case {k}: {err}");
        let want = format!(
            "{}:{line}: not a sample line of this sweep (",
            file.display()
        );
        assert!(
            err.contains(&want) && err.contains(why),
            "case {k}: {want}…{why} in {err}"
        );
        assert_eq!(
            std::fs::read_to_string(&file).expect("read"),
            text,
            "case {k}"
        );
    }
}

/// Resuming runs only the samples the file lacks, after dropping a line cut short; the
/// lines already there are kept as they are.
#[test]
fn resume_runs_only_the_missing_samples() {
    let d = scratch("plan-resume");
    let f = scenario(&d, SWEEP);
    let out = d.join("out");
    std::fs::create_dir_all(&out).expect("mkdir");
    let file = out.join("samples-0-of-1.jsonl");
    let kept = "{\"index\":0,\"status\":\"kept\"}\n{\"index\":2,\"status\":\"kept\"}\n";
    std::fs::write(&file, format!("{kept}{{\"index\":1,\"met")).expect("write");
    let o = ok(sweep_cmd(&f, 3, &out).arg("--resume"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("1 samples run (0 failed), 2 already done"),
        "{err}"
    );
    let text = std::fs::read_to_string(&file).expect("read");
    assert!(text.starts_with(kept), "{text}");
    let got = lines(&file);
    assert_eq!(got.len(), 3);
    assert_eq!(
        (got[2]["index"].as_u64(), got[2]["status"].as_str()),
        (Some(1), Some("ok"))
    );
    // Once complete, a resume runs nothing.
    let o = ok(sweep_cmd(&f, 3, &out).arg("--resume"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("0 samples run (0 failed), 3 already done"),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&file).expect("read"), text);
}

/// A draw that is not finite — a normal of std 1e308 past |N| ≈ 1.8 — makes that sample
/// invalid, its line naming the key and the value; the finite draws are set as drawn.
#[test]
fn a_draw_that_is_not_finite_is_an_invalid_sample_named_by_its_key() {
    let d = scratch("plan-infinite");
    let path = "reference.points[3][0]";
    let table = format!(
        "[sweep]\nseed = 5\n\n[[sweep.param]]\npath = \"{path}\"\ndist = \"normal\"\n\
         mean = 0.0\nstd = 1e308\n"
    );
    let f = scenario(&d, &table);
    sweep_cmd(&f, 40, &d.join("out")).output().expect("spawn");
    let mut got = lines(&d.join("out/samples-0-of-1.jsonl"));
    got.sort_by_key(|l| l["index"].as_u64().expect("index"));
    assert_eq!(got.len(), 40);
    let mut infinite = 0;
    for (i, line) in got.iter().enumerate() {
        let x = 1e308 * SplitMix::for_sample(5, i as u64).next_normal();
        if x.is_finite() {
            assert_eq!(line["params"][path], x, "{line}");
        } else {
            infinite += 1;
            let error = format!("{path}: the sampled value {x} is not finite");
            assert_eq!(
                (line["status"].as_str(), line["error"].as_str()),
                (Some("invalid"), Some(error.as_str())),
                "{line}"
            );
        }
    }
    assert!((1..40).contains(&infinite), "{infinite} of 40 infinite");
}

/// A sample resolves the scenario's URDF path against the file's directory (not the
/// working directory), and `--only` names a file without `name` after its stem.
#[test]
fn samples_resolve_paths_and_names_from_the_file() {
    let d = scratch("plan-panda");
    let text = std::fs::read_to_string(repo("scenarios/panda.toml")).expect("read");
    assert!(text.contains("file = \"../robots/panda_arm7.urdf\""));
    let text = text
        .replacen("../robots/panda_arm7.urdf", "arm.urdf", 1)
        .replacen("name = \"Panda, article controller\"\n", "", 1)
        .replacen("t_final = 10.0", "t_final = 0.02", 1);
    let urdf = std::fs::read(repo("robots/panda_arm7.urdf")).expect("urdf");
    std::fs::write(d.join("arm.urdf"), urdf).expect("write");
    let f = d.join("pandas.toml");
    let sweep = "\n[sweep]\nseed = 1\n\n[[sweep.param]]\npath = \"plant.uncertainty\"\n\
                 dist = \"uniform\"\nlow = -0.3\nhigh = -0.1\n";
    std::fs::write(&f, format!("{text}{sweep}")).expect("write");
    ok(&mut sweep_cmd(&f, 2, &d.join("out")));
    for line in lines(&d.join("out/samples-0-of-1.jsonl")) {
        assert_eq!(line["status"], "ok", "{line}");
    }
    let one = d.join("one");
    ok(sweep_cmd(&f, 2, &one).args(["--only", "1"]));
    let r: Value = serde_json::from_slice(&std::fs::read(one.join("results.json")).expect("read"))
        .expect("json");
    assert_eq!(r["name"], "pandas", "{r}");
}

/// The summary line's times are seconds: on one thread the summed simulation time lies
/// within the wall time.
#[test]
fn the_summed_times_are_seconds_within_the_wall_time() {
    let d = scratch("plan-times");
    let f = scenario(&d, SWEEP);
    let o = ok(sweep_cmd(&f, 6, &d.join("out")).args(["--jobs", "1"]));
    let err = String::from_utf8_lossy(&o.stderr);
    let line = err
        .lines()
        .find(|l| l.contains("; wall "))
        .expect("a summary line");
    let after = |key: &str| -> f64 {
        let rest = &line[line.find(key).expect(key) + key.len()..];
        rest.split(' ').next().unwrap().parse().expect(key)
    };
    let (wall, sim) = (after("; wall "), after("simulation "));
    assert!(sim > 0.0 && sim <= wall + 1e-3, "{line}");
}
