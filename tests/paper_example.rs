//! The `paper` example's pieces: the command line, the all-or-nothing output directory,
//! the CSV decimation, and end-to-end runs at a coarse step (a good one and a diverging
//! one).

// The example's modules are compiled here whole; not every item is used by the tests.
#![allow(dead_code)]

#[path = "../examples/paper/app.rs"]
mod app;
#[path = "../examples/paper/cli.rs"]
mod cli;
#[path = "../examples/paper/csv.rs"]
mod csv;
#[path = "../examples/paper/output.rs"]
mod output;
#[path = "../examples/paper/plots.rs"]
mod plots;
#[path = "../examples/paper/results.rs"]
mod results;
#[path = "../examples/paper/run.rs"]
mod run;
#[path = "../examples/paper/table.rs"]
mod table;

use std::fs;
use std::path::{Path, PathBuf};

/// A fresh, empty scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("paper_example-{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// The names in `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn args(v: &[&str]) -> Result<cli::Command, cli::CliError> {
    cli::parse(v.iter().map(|s| s.to_string()))
}

#[test]
fn command_line() {
    assert_eq!(args(&[]).unwrap(), cli::Command::Run(cli::Args::default()));
    assert_eq!(
        args(&["--out", "x/y", "--dt", "2e-4"]).unwrap(),
        cli::Command::Run(cli::Args {
            out: PathBuf::from("x/y"),
            dt: 2e-4
        })
    );
    assert_eq!(
        args(&["--dt", "1e-3", "--help"]).unwrap(),
        cli::Command::Help
    );
    assert_eq!(
        args(&["--dt"]).unwrap_err(),
        cli::CliError::MissingValue("--dt")
    );
    for bad in ["abc", "0", "-1e-4", "nan", "inf", "1e-6"] {
        assert!(
            matches!(
                args(&["--dt", bad]),
                Err(cli::CliError::BadValue { flag: "--dt", .. })
            ),
            "--dt {bad} accepted"
        );
    }
    assert!(matches!(
        args(&["--out", ""]),
        Err(cli::CliError::BadValue { flag: "--out", .. })
    ));
    assert_eq!(
        args(&["--frobnicate"]).unwrap_err(),
        cli::CliError::Unknown("--frobnicate".into())
    );
}

#[derive(Debug, thiserror::Error)]
enum TestError {
    #[error(transparent)]
    Io(#[from] output::IoError),
    #[error(transparent)]
    Output(#[from] output::OutputError),
    #[error("fill failed on purpose")]
    Planned,
}

fn fill_ok(files: &'static [&'static str]) -> impl FnOnce(&Path) -> Result<(), TestError> {
    move |dir| {
        for f in files {
            output::write_file(dir, f, f.as_bytes())?;
        }
        Ok(())
    }
}

/// Writes `files` into the output directory `target` (marker `results.json`); it succeeds.
fn write_ok(target: &Path, files: &'static [&'static str]) {
    output::write_dir_atomically(target, "results.json", &[], fill_ok(files)).unwrap();
}

#[test]
fn output_directory_is_complete_or_absent() {
    let root = scratch("atomic");
    let target = root.join("out");

    // Fresh target: created with the files, nothing else left beside it.
    write_ok(&target, &["results.json", "a.csv"]);
    assert_eq!(entries(&target), ["a.csv", "results.json"]);
    assert_eq!(entries(&root), ["out"]);

    // An earlier output is replaced whole: its extra file disappears.
    write_ok(&target, &["results.json", "b.csv"]);
    assert_eq!(entries(&target), ["b.csv", "results.json"]);
    assert_eq!(entries(&root), ["out"]);

    // A copy moved aside by a run killed after its rename completed: the target is there,
    // so the copy is stale and removed, not put back over it.
    let old = output::temp_path(&target, "old").unwrap();
    fs::create_dir(&old).unwrap();
    fs::write(old.join("results.json"), b"older").unwrap();
    write_ok(&target, &["results.json", "b.csv"]);
    assert_eq!(entries(&target), ["b.csv", "results.json"]);
    assert_eq!(entries(&root), ["out"]);
    // A stray file of that name, with no target, is removed too (only a directory is an
    // output to restore).
    let fresh = root.join("fresh");
    let stray = output::temp_path(&fresh, "old").unwrap();
    fs::write(&stray, b"stray").unwrap();
    output::write_dir_atomically(&fresh, "results.json", &[], fill_ok(&["results.json"])).unwrap();
    assert_eq!(entries(&fresh), ["results.json"]);
    fs::remove_dir_all(&fresh).unwrap();
    assert_eq!(entries(&root), ["out"]);

    // A failing fill leaves the earlier output as it was and no temporary directory.
    let fail = |dir: &Path| -> Result<(), TestError> {
        output::write_file(dir, "results.json", b"partial")?;
        Err(TestError::Planned)
    };
    let e = output::write_dir_atomically(&target, "results.json", &[], fail).unwrap_err();
    assert!(matches!(e, TestError::Planned));
    assert_eq!(entries(&target), ["b.csv", "results.json"]);
    assert_eq!(
        fs::read(target.join("results.json")).unwrap(),
        b"results.json"
    );
    assert_eq!(entries(&root), ["out"]);

    // A failing fill with no earlier output creates nothing.
    let fresh = root.join("fresh");
    let e = output::write_dir_atomically(&fresh, "results.json", &[], fail).unwrap_err();
    assert!(matches!(e, TestError::Planned));
    assert_eq!(entries(&root), ["out"]);

    // A non-empty directory that is not an earlier output is refused, untouched.
    let foreign = root.join("foreign");
    fs::create_dir(&foreign).unwrap();
    fs::write(foreign.join("thesis.tex"), b"precious").unwrap();
    let e = output::write_dir_atomically(&foreign, "results.json", &[], fill_ok(&["results.json"]))
        .unwrap_err();
    assert!(e.to_string().contains("not an earlier output"), "{e}");
    assert_eq!(entries(&foreign), ["thesis.tex"]);

    // A regular file in the way is refused, untouched.
    let file = root.join("file");
    fs::write(&file, b"data").unwrap();
    let e = output::write_dir_atomically(&file, "results.json", &[], fill_ok(&["results.json"]))
        .unwrap_err();
    assert!(e.to_string().contains("not a directory"), "{e}");
    assert_eq!(fs::read(&file).unwrap(), b"data");
    assert_eq!(entries(&root), ["file", "foreign", "out"]);

    // An empty directory counts as replaceable.
    let empty = root.join("empty");
    fs::create_dir(&empty).unwrap();
    write_ok(&empty, &["results.json"]);
    assert_eq!(entries(&empty), ["results.json"]);
}

#[test]
fn csv_stride_lands_on_the_interval() {
    assert_eq!(csv::stride(1e-4, 1e-3), 10);
    assert_eq!(csv::stride(1e-3, 1e-3), 1);
    assert_eq!(csv::stride(2e-4, 1e-3), 5);
    // Not a multiple: the largest stride not longer than the interval.
    assert_eq!(csv::stride(3e-4, 1e-3), 3);
    // A step longer than the interval keeps every sample.
    assert_eq!(csv::stride(5e-3, 1e-3), 1);
    // Halfway between strides: round() would give 3, but 3 steps overshoot the interval.
    assert_eq!(csv::stride(4e-4, 1e-3), 2);
    // 0.3 / 0.1 = 2.9999999999999996 in floating point: a multiple up to rounding.
    assert_eq!(csv::stride(0.1, 0.3), 3);
    // "Up to rounding" is a relative 1e-6 of the stride: 5e-7 of 1000 steps is a multiple,
    // 5e-6 is not.
    assert_eq!(csv::stride(1.0, 1000.0 * (1.0 - 5e-7)), 1000);
    assert_eq!(csv::stride(1.0, 1000.0 * (1.0 - 5e-6)), 999);
}

/// Tables 1–2 of the report carry results.json's numbers: per index, a row per method
/// (the index named on its first row only) with, per joint, ours (4 decimals, ST 3),
/// the article's (a † after a misprinted one) and (ours − article)/|article| in percent.
fn check_tables(report: &str, json: &serde_json::Value) {
    let labels = ["Proposed", "[23]", "[24]", "[24]-tanh"];
    let mut lines = report.lines();
    for (index, key) in [
        ("EC", "ec"),
        ("ISE", "ise"),
        ("IAE", "iae"),
        ("ITAE", "itae"),
        ("ST", "st"),
    ] {
        let first = lines
            .by_ref()
            .find(|l| l.starts_with(&format!("{index:<6}")))
            .unwrap_or_else(|| panic!("no {index} row"));
        let rows = std::iter::once(first).chain(lines.by_ref().take(3));
        for (k, row) in rows.enumerate() {
            let mut cells: Vec<&str> = row.split_whitespace().collect();
            if k == 0 {
                assert_eq!(cells.remove(0), index, "{row}");
            } else {
                assert!(
                    row.starts_with("      "),
                    "{index}: only the first row is named: {row}"
                );
            }
            assert_eq!(cells[0], labels[k], "{row}");
            assert_eq!(cells.len(), 7, "{row}");
            for j in 0..2 {
                let joint = &json["methods"][k]["joints"][j];
                let (ours, article) = (
                    joint[key].as_f64().unwrap(),
                    joint["article"][key].as_f64().unwrap(),
                );
                let fmt = |x: f64| {
                    if key == "st" {
                        format!("{x:.3}")
                    } else {
                        format!("{x:.4}")
                    }
                };
                let misprinted = joint["article"]["misprinted"]
                    .as_array()
                    .is_some_and(|m| m.iter().any(|v| v == key));
                let mark = if misprinted { "†" } else { "" };
                let diff = format!("{:+.1}%", 100.0 * (ours - article) / article.abs());
                assert_eq!(
                    cells[1 + 3 * j..4 + 3 * j],
                    [fmt(ours), format!("{}{mark}", fmt(article)), diff],
                    "{index} {} joint {}: {row}",
                    labels[k],
                    j + 1
                );
            }
            // Fixed columns: name 6, method 11, then per joint ours 12, article 11 + mark,
            // diff 9, with a three-space gap before joint 2.
            let chars: Vec<char> = row.chars().collect();
            assert_eq!(chars.len(), 86, "{row}");
            let field = |a: usize, b: usize| chars[a..b].iter().collect::<String>();
            assert_eq!(field(17, 29).trim(), cells[1], "{row}");
            assert_eq!(field(50, 53), "   ", "{row}");
            assert_eq!(field(53, 65).trim(), cells[4], "{row}");
        }
    }
}

/// The points of every `<polyline>` in `svg` stroked in `colour` (`#RRGGBB`).
fn polylines(svg: &str, colour: &str) -> Vec<Vec<(f64, f64)>> {
    svg.split("<polyline")
        .skip(1)
        .filter(|l| l.contains(&format!("stroke=\"{colour}\"")))
        .map(|l| {
            let pts = l
                .split("points=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            pts.split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// A trajectory of `n` samples at t = 0, 1, …, n − 1.
fn counting_trajectory(n: usize) -> slidemode::sim::Trajectory<f64, 2> {
    let mut traj = slidemode::sim::Trajectory::with_capacity(n, 0);
    for i in 0..n {
        let z = nalgebra::Vector2::zeros();
        let sample = slidemode::sim::Sample {
            t: i as f64,
            q: z,
            qd: z,
            q_d: z,
            qd_d: z,
            u: z,
        };
        assert!(traj.push(sample, |_| {}));
    }
    traj
}

/// The times of a CSV's rows.
fn csv_times(text: &str) -> Vec<f64> {
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(csv::HEADER));
    lines
        .map(|r| r.split(',').next().unwrap().parse().unwrap())
        .collect()
}

#[test]
fn csv_keeps_every_stride_th_sample_and_the_last() {
    let traj = counting_trajectory(8);
    assert_eq!(csv_times(&csv::render(&traj, 3)), [0.0, 3.0, 6.0, 7.0]);
    // The last sample on the stride is not repeated.
    assert_eq!(csv_times(&csv::render(&traj, 7)), [0.0, 7.0]);
    assert_eq!(csv_times(&csv::render(&traj, 1)).len(), 8);
    // A stride of 0 means every sample.
    assert_eq!(csv_times(&csv::render(&traj, 0)).len(), 8);
    assert_eq!(csv_times(&csv::render(&counting_trajectory(1), 5)), [0.0]);
}

#[test]
fn temporary_names_sit_beside_the_target() {
    // FNV-1a 64 of "a" is af63dc4c8601ec8c (the published test vector).
    assert_eq!(
        output::temp_path(Path::new("/x/y/a"), "tmp").unwrap(),
        Path::new("/x/y/.a~af63dc4c8601ec8c.slidemode-tmp")
    );
    // A bare name's parent is the current directory.
    assert_eq!(
        output::temp_path(Path::new("a"), "old").unwrap(),
        Path::new("./.a~af63dc4c8601ec8c.slidemode-old")
    );
    assert_eq!(
        output::temp_path(Path::new("rel/a"), "tmp").unwrap(),
        Path::new("rel/.a~af63dc4c8601ec8c.slidemode-tmp")
    );
    // Another name, another hash: FNV-1a 64 of "foobar" is 85944171f73967e8.
    assert_eq!(
        output::temp_path(Path::new("/foobar"), "tmp").unwrap(),
        Path::new("/.foobar~85944171f73967e8.slidemode-tmp")
    );
}

#[test]
fn end_to_end_at_a_coarse_step() {
    let root = scratch("end_to_end");
    let out = root.join("paper");
    let summary = app::run(&cli::Args {
        out: out.clone(),
        dt: 1e-3,
    })
    .unwrap();

    let mut written = summary.files.clone();
    written.sort();
    assert_eq!(entries(&out), written);
    assert_eq!(written.len(), 2 + 4 + 10, "{written:?}");
    assert_eq!(entries(&root), ["paper"]);

    // results.json follows docs/results-schema.md.
    let json: serde_json::Value =
        serde_json::from_slice(&fs::read(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(json["schema"], results::SCHEMA);
    assert_eq!(json["config"]["integrator"], "rk4");
    assert_eq!(json["config"]["step"], 1e-3);
    assert_eq!(json["config"]["horizon"], 20.0);
    assert_eq!(json["config"]["settling_band"], 0.05);
    assert_eq!(json["config"]["reading"]["rows"], "Swapped");
    let methods = json["methods"].as_array().unwrap();
    let keys: Vec<&str> = methods.iter().map(|m| m["key"].as_str().unwrap()).collect();
    assert_eq!(keys, ["proposed", "ref23", "ref24", "ref24_tanh"]);
    for m in methods {
        let joints = m["joints"].as_array().unwrap();
        assert_eq!(joints.len(), 2);
        assert_eq!(
            (joints[0]["joint"].as_u64(), joints[1]["joint"].as_u64()),
            (Some(1), Some(2))
        );
        for j in joints {
            for k in ["ec", "ise", "iae", "itae", "chattering"] {
                let v = j[k]
                    .as_f64()
                    .unwrap_or_else(|| panic!("{k} missing in {j}"));
                assert!(v.is_finite() && v > 0.0, "{k} = {v}");
            }
            // Every row settles at this step.
            assert!(j["st"].as_f64().unwrap() > 0.0);
            assert!(j["article"]["ec"].as_f64().unwrap() > 0.0);
        }
    }
    let k1 = json["k1_hat_final"].as_f64().unwrap();
    assert_eq!(json["methods"][0]["final_gain"][0].as_f64().unwrap(), k1);
    let rankings: Vec<(&str, u64)> = json["rankings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| (r["index"].as_str().unwrap(), r["joint"].as_u64().unwrap()))
        .collect();
    let want: Vec<(&str, u64)> = ["EC", "ISE", "IAE", "ITAE", "ST"]
        .into_iter()
        .flat_map(|i| [(i, 1), (i, 2)])
        .collect();
    assert_eq!(rankings, want);
    assert_eq!(
        json["methods"][0]["joints"][0]["article"]["misprinted"],
        serde_json::json!(["iae"])
    );

    // The report names every table, every ranking, and K̂1.
    let report = fs::read_to_string(out.join("tables.txt")).unwrap();
    assert_eq!(report, summary.report);
    assert!(report.contains("Table 1.") && report.contains("Table 2."));
    let verdicts = report
        .lines()
        .filter(|l| l.contains(": holds ") || l.contains(": differs "))
        .count();
    assert_eq!(verdicts, 10);
    assert!(report.contains(&format!("Final K̂1 (proposed, t = 20 s): {k1:.4}")));
    check_tables(&report, &json);

    // CSVs: the header and one row per millisecond (h = 1 ms: every step).
    for key in keys {
        let text = fs::read_to_string(out.join(format!("{key}.csv"))).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some(csv::HEADER));
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), 20_001, "{key}");
        assert!(rows.iter().all(|r| r.split(',').count() == 19));
        let last_t: f64 = rows[20_000].split(',').next().unwrap().parse().unwrap();
        assert!((last_t - 20.0).abs() < 1e-9, "{last_t}");
    }

    // SVGs: one per figure 3–12, each titled with its number.
    for n in 3..=12 {
        let file = written
            .iter()
            .find(|f| f.starts_with(&format!("fig{n:02}_")) && f.ends_with(".svg"))
            .unwrap_or_else(|| panic!("no figure {n}"));
        let svg = fs::read_to_string(out.join(file)).unwrap();
        assert!(svg.starts_with("<svg"), "{file}");
        assert!(svg.contains(&format!("Fig. {n}.")), "{file}");
        assert!(svg.contains("<polyline"), "{file} has no line");
        // 60 px for the title and 330 per panel: one per joint, one for Fig. 6's shared K̂1.
        let height = if n == 6 { 390 } else { 720 };
        assert!(svg.contains(&format!("height=\"{height}\"")), "{file}");
        // Each method in its colour, as its min/max envelope: between one and two points
        // per time bucket, and not flat.
        let methods: &[&str] = match n {
            3..=6 => &["#1F77B4"],
            7..=9 => &["#1F77B4", "#FF7F0E", "#2CA02C"],
            _ => &["#1F77B4", "#9467BD"],
        };
        for colour in methods {
            let lines = polylines(&svg, colour);
            let longest = lines
                .iter()
                .max_by_key(|l| l.len())
                .unwrap_or_else(|| panic!("{file}: no line in {colour}"));
            assert!(
                (plots::BUCKETS..=2 * plots::BUCKETS + 2).contains(&longest.len()),
                "{file}: {colour} has {} points",
                longest.len()
            );
            assert!(
                longest.iter().any(|p| p.1 != longest[0].1),
                "{file}: {colour} is flat"
            );
        }
    }

    assert_eq!(json["config"]["csv_interval"], 1e-3);

    // A second run replaces the first completely, and a diverging one leaves it alone.
    // At h = 0.5 ms the CSVs keep every second step: results.json states that interval,
    // and the rows are that far apart.
    fs::write(out.join("stale.txt"), b"old").unwrap();
    app::run(&cli::Args {
        out: out.clone(),
        dt: 5e-4,
    })
    .unwrap();
    assert!(!out.join("stale.txt").exists());
    let json: serde_json::Value =
        serde_json::from_slice(&fs::read(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(json["config"]["step"], 5e-4);
    assert_eq!(json["config"]["csv_interval"], 1e-3);
    let text = fs::read_to_string(out.join("proposed.csv")).unwrap();
    let times: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|r| r.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(times.len(), 20_001);
    assert!((times[1] - times[0] - 1e-3).abs() < 1e-12, "{times:?}");
    let before = fs::read(out.join("results.json")).unwrap();
    let e = app::run(&cli::Args {
        out: out.clone(),
        dt: 0.05,
    })
    .err()
    .expect("RK4 with h = 50 ms diverges");
    let msg = e.to_string();
    assert!(msg.contains("diverged at t = "), "{msg}");
    assert!(msg.contains("q = ["), "{msg}");
    assert_eq!(fs::read(out.join("results.json")).unwrap(), before);
    assert_eq!(entries(&root), ["paper"]);
}

/// The probe's `--dt 1e11`: a step 10¹¹ times the horizon rounds to zero steps; it used
/// to exit 0 with 16 files of zeros. Now refused before any run, nothing written.
#[test]
fn a_step_that_would_take_zero_steps_is_refused_and_writes_nothing() {
    let root = scratch("zero_steps");
    let out = root.join("paper");
    let err = app::run(&cli::Args {
        out: out.clone(),
        dt: 1e11,
    })
    .err()
    .expect("--dt 1e11 was accepted");
    assert!(err.to_string().contains("t_final / step"), "{err}");
    assert!(!out.exists());
    assert!(entries(&root).is_empty());
}

/// A target below a regular file cannot be inspected (ENOTDIR, not "absent"): both checks
/// say so rather than clearing it for writing.
#[test]
fn a_target_below_a_file_is_refused() {
    let root = scratch("below_a_file");
    fs::write(root.join("f"), b"x").unwrap();
    let target = root.join("f").join("out");
    let want = format!("cannot inspect {}: ", target.display());
    let e = output::check_file_target(&target, &[]).unwrap_err();
    assert!(e.to_string().starts_with(&want), "{e}");
    let e = output::check_replaceable(&target, "results.json", &[]).unwrap_err();
    assert!(e.to_string().starts_with(&want), "{e}");
    assert_eq!(fs::read(root.join("f")).unwrap(), b"x");
}
