//! `slidemode run` on the shipped scenarios: the article's four rows give exactly the
//! metrics of `PaperScenario` (the paper example's rows), and every shipped file runs.

mod cli_support;
// The sweep's generator, compiled here whole to rebuild the noise a seed gives.
#[allow(dead_code)]
#[path = "../src/bin/slidemode/rng.rs"]
mod rng;

use cli_support::{bin, ok, repo, scratch};
use nalgebra::{Matrix2, Vector2};
use slidemode::metrics::{self, Metrics};
use slidemode::model::RobotModel;
use slidemode::plants::TwoLinkArm;
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::SimConfig;

fn paper_row(method: PaperMethod) -> Metrics<f64, 2> {
    let sc = PaperScenario::<f64>::paper();
    let cfg = SimConfig::rk4(sc.reading.horizon, 1e-4).expect("config");
    let traj = sc
        .closed_loop(method)
        .expect("paper loop")
        .simulate(sc.initial_state(), &cfg)
        .expect("paper run");
    metrics::compute(&traj, &sc.metrics_config().expect("metrics"))
}

fn file_metrics(file: &str, name: &str) -> (Metrics<f64, 2>, String) {
    let out = scratch(name);
    let o = ok(bin().arg("run").arg(repo(file)).arg("--out").arg(&out));
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("results.json")).expect("results.json"))
            .expect("valid JSON");
    let m: Metrics<f64, 2> = serde_json::from_value(json["metrics"].clone()).expect("metrics");
    (m, String::from_utf8_lossy(&o.stdout).into_owned())
}

/// Settling times are NaN-able; compare the rest bit for bit.
fn assert_same(a: &Metrics<f64, 2>, b: &Metrics<f64, 2>, what: &str) {
    for j in 0..2 {
        for (x, y, n) in [
            (a.ec[j], b.ec[j], "EC"),
            (a.ise[j], b.ise[j], "ISE"),
            (a.iae[j], b.iae[j], "IAE"),
            (a.itae[j], b.itae[j], "ITAE"),
            (a.chattering[j], b.chattering[j], "chattering"),
        ] {
            assert_eq!(x.to_bits(), y.to_bits(), "{what}: {n} joint {}", j + 1);
        }
        assert_eq!(
            a.settling_time(j),
            b.settling_time(j),
            "{what}: ST joint {}",
            j + 1
        );
    }
}

#[test]
fn paper_proposed_file_prints_the_paper_examples_proposed_row() {
    let (m, stdout) = file_metrics("scenarios/paper_proposed.toml", "proposed");
    let row = paper_row(PaperMethod::Proposed);
    assert_same(&m, &row, "proposed");
    // The printed table carries the same numbers.
    assert!(stdout.contains(&format!("{:.10e}", row.ec[0])), "{stdout}");
    assert!(stdout.contains(&format!("{:.10e}", row.ise[1])), "{stdout}");
}

#[test]
fn the_comparison_rows_files_match_their_rows() {
    for (file, method) in [
        ("scenarios/paper_ref23.toml", PaperMethod::Ref23),
        ("scenarios/paper_ref24.toml", PaperMethod::Ref24),
        ("scenarios/paper_ref24_tanh.toml", PaperMethod::Ref24Tanh),
    ] {
        let (m, _) = file_metrics(file, method.key());
        assert_same(&m, &paper_row(method), method.label());
    }
}

#[test]
fn json_scenario_gives_the_same_run_as_toml() {
    let dir = scratch("json");
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let tree: serde_json::Value = toml::from_str(&text).expect("toml");
    let json = dir.join("small.json");
    std::fs::write(&json, serde_json::to_string_pretty(&tree).expect("json")).expect("write");
    let a = dir.join("a");
    let b = dir.join("b");
    ok(bin()
        .arg("run")
        .arg(repo("scenarios/sweep_small.toml"))
        .arg("--out")
        .arg(&a));
    ok(bin().arg("run").arg(&json).arg("--out").arg(&b));
    let m = |d: &std::path::Path| {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("results.json")).expect("read"))
                .expect("json");
        v["metrics"].clone()
    };
    assert_eq!(m(&a), m(&b));
}

#[test]
fn a_run_writes_results_csv_and_every_plot() {
    let out = scratch("outputs");
    let dir = out.join("run");
    ok(bin()
        .arg("run")
        .arg(repo("scenarios/sweep_small.toml"))
        .arg("--out")
        .arg(&dir));
    let csv = std::fs::read_to_string(dir.join("timeseries.csv")).expect("csv");
    let header = csv.lines().next().expect("header");
    assert_eq!(
        header,
        "t,q1,q2,q_d1,q_d2,e1,e2,u1,u2,s1,s2,F_hat1,F_hat2,F1,F2,K1,K2"
    );
    // 5 s at 10 ms rows: 501 rows plus the header.
    assert_eq!(csv.lines().count(), 502);
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 17, "row {k}");
        assert!(r.iter().all(|v| v.is_finite()), "row {k}: {r:?}");
        assert!(
            (r[0] - 0.01 * k as f64).abs() < 1e-9,
            "row {k}: t = {}",
            r[0]
        );
        // e = q − q_d, column by column.
        for j in 0..2 {
            assert!(
                (r[5 + j] - (r[1 + j] - r[3 + j])).abs() < 1e-12,
                "row {k}: {r:?}"
            );
        }
        // One shared gain.
        assert_eq!(r[15], r[16], "row {k}");
    }
    // The file's q0 and first via-point, then tracking within the settling band at 5 s.
    assert_eq!(rows[0][1..5], [1.0, 1.5, 1.0, 1.5]);
    let last = &rows[500];
    assert!(last[5].abs() < 0.05 && last[6].abs() < 0.05, "{last:?}");
    assert!(
        rows.iter().any(|r| r[7] != 0.0 && r[8] != 0.0),
        "u is applied"
    );
    for (fig, title) in [
        ("q", "Joint positions q and desired q_d"),
        ("e", "Tracking error e = q"),
        ("u", "Control torque u"),
        ("s", "Sliding variable s"),
        ("F_hat", "Disturbance estimate"),
        ("K", "Switching gain K"),
    ] {
        let svg = std::fs::read_to_string(dir.join(format!("{fig}.svg"))).expect("svg");
        assert!(
            svg.starts_with("<svg") && svg.contains("time (s)"),
            "{fig}.svg"
        );
        assert!(svg.contains(title), "{fig}.svg is not titled {title:?}");
    }
}

#[test]
fn the_urdf_scenarios_run_and_the_panda_matches_examples_panda() {
    let (_, stdout) = {
        let out = scratch("panda");
        let o = ok(bin()
            .arg("run")
            .arg(repo("scenarios/panda.toml"))
            .arg("--out")
            .arg(&out));
        let r: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("results.json")).expect("read"))
                .expect("json");
        // examples/panda.rs prints joint 4's EC as 2941.951 and joint 7's ISE as 1.430e-2.
        let ec4 = r["metrics"]["ec"][3].as_f64().expect("ec");
        let ise7 = r["metrics"]["ise"][6].as_f64().expect("ise");
        assert!((ec4 - 2941.951).abs() < 1e-3, "{ec4}");
        assert!((ise7 - 1.430e-2).abs() < 1e-5, "{ise7}");
        (r, String::from_utf8_lossy(&o.stdout).into_owned())
    };
    assert_eq!(
        stdout
            .lines()
            .filter(|l| l.starts_with(char::is_numeric))
            .count(),
        7
    );
    let out = scratch("ur5");
    let o = ok(bin()
        .arg("run")
        .arg(repo("scenarios/ur5.toml"))
        .arg("--out")
        .arg(&out));
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        text.lines()
            .filter(|l| l.starts_with(char::is_numeric))
            .count(),
        6
    );
    assert!(out.join("q.svg").exists());
}

/// The metrics `slidemode run` reports for the scenario `text` with `from` replaced by
/// `to` (written to a scratch directory `name`).
fn metrics_with(name: &str, text: &str, from: &str, to: &str) -> serde_json::Value {
    let d = scratch(name);
    assert!(text.contains(from), "{from:?}");
    let f = d.join("x.toml");
    std::fs::write(&f, text.replacen(from, to, 1)).expect("write");
    let out = d.join("out");
    ok(bin().arg("run").arg(&f).arg("--out").arg(&out));
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("results.json")).expect("read"))
            .expect("json");
    json["metrics"].clone()
}

/// `metrics_with` on the small sweep scenario.
fn small_metrics_with(name: &str, from: &str, to: &str) -> serde_json::Value {
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    metrics_with(name, &text, from, to)
}

/// Band-limited noise is a sum of 64 sinusoids unless the file says otherwise.
#[test]
fn noise_has_64_components_by_default() {
    let default = small_metrics_with("noise-default", "seed = 7", "seed = 7");
    let explicit = small_metrics_with("noise-64", "seed = 7", "seed = 7\ncomponents = 64");
    let one = small_metrics_with("noise-1", "seed = 7", "seed = 7\ncomponents = 1");
    assert_eq!(default, explicit);
    assert_ne!(default, one);
}

/// A noise term of zero standard deviation is a zero torque: the run is the one without
/// that table, to the bit.
#[test]
fn noise_of_zero_std_adds_nothing() {
    let table =
        "[[plant.disturbance]]\nkind = \"noise\"\nstd = [1.0, 0.5]\ncutoff = 30.0\nseed = 7\n";
    let zero = small_metrics_with("noise-zero-std", "std = [1.0, 0.5]", "std = [0.0, 0.0]");
    let none = small_metrics_with("noise-none", table, "");
    let half = small_metrics_with("noise-half", "std = [1.0, 0.5]", "std = [0.0, 0.5]");
    assert_eq!(zero, none);
    assert_ne!(half, none);
}

/// The largest component count a file may give runs, and differs from the default's.
#[test]
fn noise_of_4096_components_runs() {
    let many = small_metrics_with("noise-4096", "seed = 7", "seed = 7\ncomponents = 4096");
    let default = small_metrics_with("noise-4096-default", "seed = 7", "seed = 7");
    assert_ne!(many, default);
}

/// Runs the small sweep scenario with its `[plant]` table replaced by an exact model
/// starting at q0 = [1, 1.5] with the disturbance tables `disturbances`, and checks
/// every CSV row's lumped disturbance against F = M(q)⁻¹ d(t) (Eq. 6).
fn assert_lumped_disturbance(name: &str, disturbances: &str, d: impl Fn(f64) -> Vector2<f64>) {
    let dir = scratch(name);
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let start = text.find("[plant]").unwrap();
    let end = text.find("[reference]").unwrap();
    let plant = format!("[plant]\nuncertainty = 0.0\nq0 = [1.0, 1.5]\n\n{disturbances}\n");
    let f = dir.join("x.toml");
    std::fs::write(&f, format!("{}{plant}{}", &text[..start], &text[end..])).expect("write");
    let out = dir.join("out");
    ok(bin().arg("run").arg(&f).arg("--out").arg(&out));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (q1, f1) = (col("q1"), col("F1"));

    let arm = TwoLinkArm::new(PaperScenario::<f64>::paper().arm).expect("arm");
    let mut rows = 0;
    for line in lines {
        let r: Vec<f64> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let t = r[0];
        let m: Matrix2<f64> = arm.mass_matrix(&Vector2::new(r[q1], r[q1 + 1]));
        let want = m.try_inverse().unwrap() * d(t);
        let got = Vector2::new(r[f1], r[f1 + 1]);
        assert!(
            (got - want).norm() <= 1e-9 * (1.0 + want.norm()),
            "t = {t}: F = {got:?}, M⁻¹d = {want:?}"
        );
        rows += 1;
    }
    assert_eq!(rows, 501);
}

/// A scenario's disturbance is the sum of its terms: d = [5, 3] sin 3t + [0.5, −1]
/// + a step of [4, −2] from t = 2 s + a ramp of slope [1, 0.5] from 3 s, held after 4 s.
#[test]
fn the_disturbance_is_the_sum_of_its_terms() {
    let tables = r#"[[plant.disturbance]]
kind = "sinusoid"
amplitude = [5.0, 3.0]
omega = [3.0, 3.0]

[[plant.disturbance]]
kind = "constant"
value = [0.5, -1.0]

[[plant.disturbance]]
kind = "step"
time = 2.0
value = [4.0, -2.0]

[[plant.disturbance]]
kind = "ramp"
start = 3.0
slope = [1.0, 0.5]
stop = 4.0
"#;
    assert_lumped_disturbance("disturbance-sum", tables, |t| {
        let mut d = Vector2::new(5.0, 3.0) * (3.0 * t).sin() + Vector2::new(0.5, -1.0);
        if t >= 2.0 {
            d += Vector2::new(4.0, -2.0);
        }
        if t > 3.0 {
            d += Vector2::new(1.0, 0.5) * (t.min(4.0) - 3.0);
        }
        d
    });
}

/// Band-limited noise as documented: joint i's torque is Σₖ stdᵢ √(2/n) sin(ωₖᵢ t + φₖᵢ)
/// over n components, each (ω, φ) = (cutoff (1 − u), 2π u′) from two uniform draws of
/// SplitMix64 seeded with `seed` (pinned in `cli_rng.rs`), component by component, joint
/// by joint; so a seed reproduces the same torque on every machine.
#[test]
fn band_limited_noise_is_its_seeded_sum_of_sinusoids() {
    let tables = r#"[[plant.disturbance]]
kind = "noise"
std = [1.0, 0.5]
cutoff = 30.0
seed = 11
components = 3
"#;
    let mut g = rng::SplitMix::new(11);
    let comps: Vec<[(f64, f64); 2]> = (0..3)
        .map(|_| {
            std::array::from_fn(|_| {
                let w = 30.0 * (1.0 - g.next_f64());
                (w, 2.0 * std::f64::consts::PI * g.next_f64())
            })
        })
        .collect();
    let std = [1.0, 0.5];
    let scale = (2.0f64 / 3.0).sqrt();
    assert_lumped_disturbance("disturbance-noise", tables, |t| {
        Vector2::from_fn(|i, _| {
            comps
                .iter()
                .map(|c| std[i] * scale * (c[i].0 * t + c[i].1).sin())
                .sum()
        })
    });
}

/// The number of CSV rows (header included) of the small sweep scenario with `from`
/// replaced by `to`.
fn csv_lines_with(name: &str, from: &str, to: &str) -> usize {
    let d = scratch(name);
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    assert!(text.contains(from), "{from:?}");
    let f = d.join("x.toml");
    std::fs::write(&f, text.replacen(from, to, 1)).expect("write");
    let out = d.join("out");
    ok(bin().arg("run").arg(&f).arg("--out").arg(&out));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    csv.lines().count()
}

/// Without `output.csv_interval` the CSV keeps a row per millisecond.
#[test]
fn the_csv_interval_defaults_to_a_millisecond() {
    // 5 s at 1 ms: 5001 rows and the header.
    assert_eq!(
        csv_lines_with("csv-default", "csv_interval = 1e-2\n", ""),
        5002
    );
}

/// A CSV interval within 1e-6 (relative) of a multiple of the recording interval is that
/// multiple: 10.000005 ms keeps every 10th row, as 10 ms does.
#[test]
fn a_csv_interval_near_a_multiple_is_that_multiple() {
    let near = csv_lines_with(
        "csv-near",
        "csv_interval = 1e-2",
        "csv_interval = 1.0000005e-2",
    );
    assert_eq!(near, 502);
}

/// The small sweep scenario with its `[plant]` and `[reference]` tables replaced, run; its
/// CSV as rows of numbers, and the column index of each header name.
fn run_small_with(name: &str, plant: &str, reference: &str) -> (Vec<Vec<f64>>, Vec<String>) {
    let dir = scratch(name);
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let (start, end) = (
        text.find("[plant]").unwrap(),
        text.find("[controller]").unwrap(),
    );
    let f = dir.join("x.toml");
    let scenario = format!(
        "{}{plant}\n\n{reference}\n\n{}",
        &text[..start],
        &text[end..]
    );
    std::fs::write(&f, scenario).expect("write");
    let out = dir.join("out");
    ok(bin().arg("run").arg(&f).arg("--out").arg(&out));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("csv");
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    (rows, header)
}

/// Quintic via-points as documented: q_d holds the first point before the first time and
/// the last after the last, and between points k and k + 1 it is
/// p_k + (p_{k+1} − p_k)·(10r³ − 15r⁴ + 6r⁵), r = (t − t_k)/(t_{k+1} − t_k): e.g. halfway
/// through a segment, its midpoint. With the exact model, no disturbance and q(0) = q_d(0),
/// the arm follows it to rounding (|e| < 1e-9 rad; 2.2e-13 measured): its q̇_d and q̈_d
/// are those of the same curve.
#[test]
fn the_quintic_reference_by_hand() {
    let plant = "[plant]\nuncertainty = 0.0\nq0 = [0.2, -0.1]";
    let reference = "[reference]\nkind = \"quintic\"\ntimes = [0.5, 2.0, 3.5]\n\
                     points = [[0.2, -0.1], [1.0, 0.5], [0.4, 0.9]]";
    let (rows, header) = run_small_with("quintic", plant, reference);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (qd1, e1) = (col("q_d1"), col("e1"));
    let (times, points) = (
        [0.5, 2.0, 3.5],
        [
            Vector2::new(0.2, -0.1),
            Vector2::new(1.0, 0.5),
            Vector2::new(0.4, 0.9),
        ],
    );
    let quintic = |t: f64| {
        if t <= times[0] {
            return points[0];
        }
        if t >= times[2] {
            return points[2];
        }
        let k = if t < times[1] { 0 } else { 1 };
        let r = (t - times[k]) / (times[k + 1] - times[k]);
        points[k] + (points[k + 1] - points[k]) * (r.powi(3) * (10.0 - 15.0 * r + 6.0 * r * r))
    };
    assert_eq!(rows.len(), 501);
    let mut max_e = 0.0f64;
    for r in &rows {
        let (t, got) = (r[0], Vector2::new(r[qd1], r[qd1 + 1]));
        assert!((got - quintic(t)).norm() < 1e-12, "t = {t}: q_d = {got:?}");
        max_e = max_e.max(r[e1].abs()).max(r[e1 + 1].abs());
    }
    // Halfway through the first segment (t = 1.25 s): the midpoint.
    let mid = rows.iter().find(|r| r[0] == 1.25).expect("a row at 1.25 s");
    assert!((mid[qd1] - 0.6).abs() < 1e-12 && (mid[qd1 + 1] - 0.2).abs() < 1e-12);
    assert!(max_e < 1e-9, "max |e| = {max_e}");
}

/// Two via-points are a quintic: one segment from the first to the second, its
/// midpoint halfway.
#[test]
fn a_quintic_of_two_points() {
    let plant = "[plant]\nuncertainty = 0.0\nq0 = [0.2, -0.1]";
    let reference =
        "[reference]\nkind = \"quintic\"\ntimes = [1.0, 4.0]\npoints = [[0.2, -0.1], [1.0, 0.5]]";
    let (rows, header) = run_small_with("quintic-two", plant, reference);
    let qd1 = header.iter().position(|h| h == "q_d1").unwrap();
    let at = |t: f64| {
        rows.iter()
            .find(|r| (r[0] - t).abs() < 1e-9)
            .expect("a row")
    };
    assert_eq!((at(0.5)[qd1], at(0.5)[qd1 + 1]), (0.2, -0.1));
    let mid = at(2.5);
    assert!((mid[qd1] - 0.6).abs() < 1e-12 && (mid[qd1 + 1] - 0.2).abs() < 1e-12);
    assert_eq!((at(4.5)[qd1], at(4.5)[qd1 + 1]), (1.0, 0.5));
}

/// The article's disturbance as a scenario term: d = [18 cos πt, 10 sin πt] N·m.
#[test]
fn the_articles_disturbance_is_a_term() {
    let table = "[[plant.disturbance]]\nkind = \"paper\"\n";
    assert_lumped_disturbance("disturbance-paper", table, |t| {
        let w = std::f64::consts::PI;
        Vector2::new(18.0 * (w * t).cos(), 10.0 * (w * t).sin())
    });
}

/// `metrics_with` on the Panda scenario, its URDF by absolute path and 1 s long.
fn panda_metrics_with(name: &str, from: &str, to: &str) -> serde_json::Value {
    let urdf = repo("robots/panda_arm7.urdf").display().to_string();
    let text = std::fs::read_to_string(repo("scenarios/panda.toml"))
        .expect("read")
        .replace("../robots/panda_arm7.urdf", &urdf)
        .replacen("t_final = 10.0", "t_final = 1.0", 1);
    metrics_with(name, &text, from, to)
}

/// `robot.gravity` replaces a URDF model's gravity: [0, 0, −9.81] m/s² is the default (the
/// same run), Mars' [0, 0, −3.71] another.
#[test]
fn a_urdf_robots_gravity_can_be_set() {
    let model = "model = \"urdf\"\n";
    let with = |g: &str| format!("{model}gravity = {g}\n");
    let default = panda_metrics_with("gravity-default", model, model);
    let earth = panda_metrics_with("gravity-earth", model, &with("[0.0, 0.0, -9.81]"));
    let mars = panda_metrics_with("gravity-mars", model, &with("[0.0, 0.0, -3.71]"));
    assert_eq!(default, earth);
    assert_ne!(default, mars);
}

/// A ramp that stops where it starts adds nothing: the same run as a ramp of slope 0.
#[test]
fn a_ramp_stopped_at_its_start_adds_nothing() {
    let stopped = small_metrics_with("ramp-stopped", "stop = 4.0", "stop = 3.0");
    let flat = small_metrics_with("ramp-flat", "slope = [1.0, 0.5]", "slope = [0.0, 0.0]");
    assert_eq!(stopped, flat);
}
