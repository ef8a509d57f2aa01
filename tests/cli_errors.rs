//! Bad scenario files: each gives `file:line:col: key: message`, exit code 2, and writes
//! nothing.

mod cli_support;

use cli_support::{bin, repo, scratch};
use std::path::Path;

/// The shipped proposed-row file with `from` replaced by `to`.
fn variant(dir: &Path, name: &str, from: &str, to: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(repo("scenarios/paper_proposed.toml")).expect("read");
    assert!(text.contains(from), "{from:?} not in the file");
    let p = dir.join(name);
    std::fs::write(&p, text.replacen(from, to, 1)).expect("write");
    p
}

/// Runs `run` on `file`, checks exit code 2, nothing written, and returns stderr.
fn fails(file: &Path, out: &Path) -> String {
    let o = bin()
        .arg("run")
        .arg(file)
        .arg("--out")
        .arg(out)
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!out.exists(), "wrote {}", out.display());
    err
}

fn case(name: &str, from: &str, to: &str, expect: &str) {
    let d = scratch(name);
    let f = variant(&d, "x.toml", from, to);
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:{expect}", f.display());
    assert!(err.contains(&want), "expected {want:?} in:\n{err}");
}

#[test]
fn unknown_key() {
    case(
        "unknown-key",
        "theta = 0.1\n",
        "theta = 0.1\nthetta = 3\n",
        "34:1: controller.law.Modified.thetta: unknown key",
    );
}

#[test]
fn unknown_key_in_a_plain_table() {
    case(
        "unknown-key-plant",
        "qd0 = [0.0, 0.0]\n",
        "qd0 = [0.0, 0.0]\nq00 = [1.0, 1.0]\n",
        "15:1: plant.q00: unknown key",
    );
}

#[test]
fn wrong_type() {
    case(
        "wrong-type",
        "xi = 2.5",
        "xi = \"big\"",
        "41:1: controller.adaptation.DeadZone.xi: invalid type: string \"big\", expected f64",
    );
}

#[test]
fn out_of_range_parameter() {
    case(
        "out-of-range",
        "theta = 0.1",
        "theta = 1.5",
        "33:1: controller.law.Modified.theta: invalid parameter `θ` = 1.5: must be in the open interval (0, 1)",
    );
}

#[test]
fn out_of_range_simulation_step() {
    case(
        "bad-step",
        "step = 1e-4",
        "step = -1e-4",
        "49:1: simulation.step: invalid parameter `step` = -0.0001: must be finite and > 0",
    );
}

#[test]
fn unknown_component_name() {
    case(
        "unknown-component",
        "[controller.law.Modified]",
        "[controller.law.SuperTwistin]",
        "30:13: controller.law: unknown variant `SuperTwistin`",
    );
}

#[test]
fn unknown_disturbance_kind() {
    case(
        "unknown-disturbance",
        "kind = \"sinusoid\"",
        "kind = \"chirp\"",
        "18:1: plant.disturbance[0].kind: unknown variant `chirp`",
    );
}

#[test]
fn json_unknown_key_is_located() {
    let d = scratch("json-unknown");
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let mut tree: serde_json::Value = toml::from_str(&text).expect("toml");
    tree["simulation"]["stepp"] = serde_json::json!(1.0);
    let f = d.join("x.json");
    std::fs::write(&f, serde_json::to_string_pretty(&tree).expect("json")).expect("write");
    let err = fails(&f, &d.join("out"));
    let line = serde_json::to_string_pretty(&tree)
        .expect("json")
        .lines()
        .position(|l| l.contains("\"stepp\""))
        .expect("line")
        + 1;
    let want = format!(
        "{}:{line}:5: simulation.stepp: unknown key, expected",
        f.display()
    );
    assert!(err.contains(&want), "expected {want:?} in:\n{err}");
}

#[test]
fn syntax_error() {
    case(
        "syntax",
        "theta = 0.1",
        "theta = = 0.1",
        "33:9: (top level): syntax error",
    );
}

#[test]
fn missing_file() {
    let d = scratch("missing");
    let err = fails(&d.join("nope.toml"), &d.join("out"));
    assert!(
        err.contains("nope.toml:1:1: (top level): cannot read the file"),
        "{err}"
    );
}

#[test]
fn bad_sweep_path() {
    let d = scratch("sweep-path");
    let f = variant(
        &d,
        "x.toml",
        "path = \"plant.uncertainty\"",
        "path = \"plant.uncertanty\"",
    );
    let out = d.join("out");
    let o = bin()
        .arg("sweep")
        .arg(&f)
        .args(["--samples", "2", "--out"])
        .arg(&out)
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!out.exists());
    assert!(
        err.contains(&format!(
            "{}:67:1: sweep.param[0].path: plant.uncertanty is not a key of this scenario",
            f.display()
        )),
        "{err}"
    );
}

/// The shipped Panda file copied into `dir` with `from` replaced by `to` (its URDF path
/// made absolute, as the copy is elsewhere).
fn panda_variant(dir: &Path, from: &str, to: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(repo("scenarios/panda.toml")).expect("read");
    let urdf = repo("robots/panda_arm7.urdf");
    let text = text.replace("../robots/panda_arm7.urdf", &urdf.display().to_string());
    assert!(text.contains(from), "{from:?} not in the file");
    let p = dir.join("panda.toml");
    std::fs::write(&p, text.replacen(from, to, 1)).expect("write");
    p
}

#[test]
fn missing_urdf() {
    let d = scratch("missing-urdf");
    let urdf = repo("robots/panda_arm7.urdf").display().to_string();
    let f = panda_variant(&d, &urdf, "/nonexistent/panda.urdf");
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:8:1: robot.file: ", f.display());
    assert!(
        err.contains(&want) && err.contains("/nonexistent/panda.urdf"),
        "{err}"
    );
}

#[test]
fn urdf_with_the_wrong_joint_names() {
    let d = scratch("wrong-joints");
    let f = panda_variant(&d, "\"panda_joint3\"", "\"elbow_joint\"");
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:9:43: robot.joints[2]: ", f.display());
    assert!(err.contains(&want), "{err}");
    assert!(
        err.contains("has no movable joint \"elbow_joint\""),
        "{err}"
    );
    assert!(
        err.contains("panda_joint1, panda_joint2, panda_joint3"),
        "{err}"
    );
}

#[test]
fn urdf_with_too_few_joints() {
    let d = scratch("few-joints");
    let f = panda_variant(&d, ", \"panda_joint7\"", "");
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:9:1: robot.joints: ", f.display());
    assert!(
        err.contains(&want) && err.contains("lists 6 joints; the chain has 7"),
        "{err}"
    );
}

#[test]
fn vector_of_the_wrong_length_for_the_robot() {
    let d = scratch("wrong-length");
    let f = panda_variant(&d, "q0 = [0.1, ", "q0 = [");
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:13:1: plant.q0: invalid length 6", f.display());
    assert!(err.contains(&want), "{err}");
}

/// A ramp may not stop before it starts (it starts at 3 s in the small sweep file).
#[test]
fn a_ramp_that_stops_before_it_starts() {
    small_case(
        "ramp-backwards",
        "stop = 4.0",
        "stop = 2.0",
        "27:1: plant.disturbance[2].stop: must be finite and >= start",
    );
}

/// Band-limited noise needs a standard deviation ≥ 0 on every joint (zero is allowed:
/// `cli_run`'s `noise_of_zero_std_adds_nothing`).
#[test]
fn noise_with_a_negative_std() {
    small_case(
        "noise-negative-std",
        "std = [1.0, 0.5]",
        "std = [1.0, -0.5]",
        "31:1: plant.disturbance[3].std: must be >= 0",
    );
}

/// Band-limited noise needs a cutoff frequency > 0 and between 1 and 4096 components
/// (`cli_run`'s `noise_of_4096_components_runs` runs the largest).
#[test]
fn noise_with_a_bad_cutoff_or_component_count() {
    let want = "32:1: plant.disturbance[3].cutoff: must be finite and > 0";
    small_case("noise-cutoff-zero", "cutoff = 30.0", "cutoff = 0.0", want);
    small_case(
        "noise-cutoff-negative",
        "cutoff = 30.0",
        "cutoff = -1.0",
        want,
    );
    let want = "34:1: plant.disturbance[3].components: must lie in 1..=4096";
    for (name, n) in [("noise-components-0", 0), ("noise-components-4097", 4097)] {
        small_case(
            name,
            "seed = 7",
            &format!("seed = 7\ncomponents = {n}"),
            want,
        );
    }
}

/// Quintic via-points need at least two points, one per time, at strictly increasing
/// times (two points suffice: `cli_run`'s `a_quintic_of_two_points`).
#[test]
fn quintic_via_points_that_do_not_fit() {
    let times = "times = [0.0, 1.5, 3.5, 5.0]";
    let points = "points = [[1.0, 1.5], [1.4, 1.0], [0.8, 1.3], [1.0, 1.2]]";
    let need = "38:1: reference.points: need at least two via-points, one per time";
    small_case(
        "quintic-one-point",
        &format!("{times}\n{points}"),
        "times = [0.0]\npoints = [[1.0, 1.5]]",
        need,
    );
    small_case(
        "quintic-more-points",
        times,
        "times = [0.0, 1.5, 5.0]",
        need,
    );
    small_case(
        "quintic-more-times",
        times,
        "times = [0.0, 1.5, 3.5, 4.0, 5.0]",
        need,
    );
    let order = "times must be finite and strictly increasing";
    small_case(
        "quintic-repeated-time",
        times,
        "times = [0.0, 1.5, 1.5, 5.0]",
        &format!("37:20: reference.times[2]: {order}"),
    );
    small_case(
        "quintic-decreasing-time",
        times,
        "times = [0.0, 1.5, 3.5, 3.0]",
        &format!("37:25: reference.times[3]: {order}"),
    );
}

/// `output.plots` names figures from the list; `output.csv_interval` is a whole multiple
/// (≥ 1) of the recording interval (1 ms in the small sweep file).
#[test]
fn bad_output_tables() {
    small_case(
        "unknown-plot",
        "csv_interval = 1e-2",
        "csv_interval = 1e-2\nplots = [\"q\", \"torque\"]",
        "65:15: output.plots[1]: unknown figure \"torque\" (one of q, e, u, s, F_hat, K)",
    );
    let want = "64:1: output.csv_interval: must be a positive multiple of the recording interval";
    for (name, v) in [
        ("csv-half", "5e-4"),
        ("csv-fraction", "1.5e-3"),
        ("csv-zero", "0.0"),
    ] {
        small_case(
            name,
            "csv_interval = 1e-2",
            &format!("csv_interval = {v}"),
            want,
        );
    }
}

/// An error at a key the file leaves to its default is placed at the table that would
/// hold it: here the default CSV interval (1 ms) is no multiple of a 3 ms recording.
#[test]
fn an_error_at_a_defaulted_key_points_at_its_table() {
    let d = scratch("csv-default-refused");
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    let text = text
        .replacen("t_final = 5.0", "t_final = 5.0\nrecord_interval = 3e-3", 1)
        .replacen("csv_interval = 1e-2\n", "", 1);
    let f = d.join("x.toml");
    std::fs::write(&f, text).expect("write");
    let err = fails(&f, &d.join("out"));
    let want = format!(
        "{}:64:2: output.csv_interval: must be a positive multiple of the recording interval",
        f.display()
    );
    assert!(err.contains(&want), "expected {want:?} in:\n{err}");
}

/// The article's reference q_d (Eq. 31) is a 2-DOF curve: on the 7-DOF Panda it is refused.
#[test]
fn the_articles_reference_on_another_arm() {
    let d = scratch("paper-reference-panda");
    let start = "[reference]\nkind = \"sinusoid\"\n";
    let text = std::fs::read_to_string(repo("scenarios/panda.toml")).expect("read");
    let table = &text[text.find(start).unwrap()..text.find("[controller]").unwrap()];
    let f = panda_variant(&d, table, "[reference]\nkind = \"paper\"\n\n");
    let err = fails(&f, &d.join("out"));
    assert!(
        err.contains("reference.kind: the article's reference is 2-DOF"),
        "{err}"
    );
}

/// A parameter error names the key whose value holds the offending number, in an array
/// too: the observer gain's −3, not the observer's table (its `initial_estimate` holds
/// other numbers).
#[test]
fn a_bad_element_of_an_array_parameter_names_its_key() {
    small_case(
        "observer-gain-element",
        "gain = [40.0, 40.0]",
        "gain = [40.0, -3.0]",
        "42:30: controller.observer.Disturbance.gain: invalid parameter `K (observer gain)` = -3: must be finite and > 0",
    );
}

/// The article's disturbance is a 2-DOF term: on the 7-DOF Panda it is refused.
#[test]
fn the_articles_disturbance_on_another_arm() {
    let d = scratch("paper-disturbance-panda");
    let table = "[[plant.disturbance]]\nkind = \"paper\"\n\n[reference]";
    let f = panda_variant(&d, "[reference]", table);
    let err = fails(&f, &d.join("out"));
    assert!(
        err.contains("plant.disturbance[1]: the article's disturbance is 2-DOF"),
        "{err}"
    );
}

/// `case` on the shipped small sweep file (disturbance terms, per-term uncertainty).
fn small_case(name: &str, from: &str, to: &str, expect: &str) {
    let d = scratch(name);
    let text = std::fs::read_to_string(repo("scenarios/sweep_small.toml")).expect("read");
    assert!(text.contains(from), "{from:?} not in the file");
    let f = d.join("x.toml");
    std::fs::write(&f, text.replacen(from, to, 1)).expect("write");
    let err = fails(&f, &d.join("out"));
    let want = format!("{}:{expect}", f.display());
    assert!(err.contains(&want), "expected {want:?} in:\n{err}");
}

/// Inside an internally tagged table (`kind = "sinusoid"`), a wrong type names the key
/// and the element, not the table's header.
#[test]
fn wrong_type_inside_an_internally_tagged_table() {
    small_case(
        "wrong-type-tagged",
        "amplitude = [5.0, 3.0]",
        "amplitude = [5.0, \"q\"]",
        "15:19: plant.disturbance[0].amplitude[1]: invalid type: string \"q\", expected f64",
    );
    small_case(
        "wrong-type-tagged-scalar",
        "time = 2.0",
        "time = \"t\"",
        "20:1: plant.disturbance[1].time: invalid type: string \"t\", expected f64",
    );
    // Every kind of offending value serde names: an integer, a float, a boolean — each the
    // one such value of its table.
    small_case(
        "wrong-value-tagged-integer",
        "seed = 7",
        "seed = -7",
        "33:1: plant.disturbance[3].seed: invalid value: integer `-7`, expected u64",
    );
    small_case(
        "wrong-type-tagged-float",
        "seed = 7",
        "seed = 7\ncomponents = 1.5",
        "34:1: plant.disturbance[3].components: invalid type: floating point `1.5`, expected usize",
    );
    small_case(
        "wrong-type-tagged-boolean",
        "time = 2.0",
        "time = true",
        "20:1: plant.disturbance[1].time: invalid type: boolean `true`, expected f64",
    );
}

/// The model error's three forms each locate their own mistakes.
#[test]
fn bad_uncertainty_tables() {
    let line = "uncertainty = { mass = -0.2, coriolis = -0.1, gravity = -0.2 }";
    small_case(
        "uncertainty-links-type",
        line,
        "uncertainty = { links = [\"x\", 0.1] }",
        "10:26: plant.uncertainty.links[0]: invalid type: string \"x\", expected f64",
    );
    small_case(
        "uncertainty-term-type",
        line,
        "uncertainty = { mass = -0.2, coriolis = true, gravity = 0.0 }",
        "10:30: plant.uncertainty.coriolis: invalid type: boolean `true`, expected f64",
    );
    small_case(
        "uncertainty-mixed",
        line,
        "uncertainty = { links = [0.1, 0.1], mass = 0.1 }",
        "10:37: plant.uncertainty.mass: unknown key",
    );
    small_case(
        "uncertainty-kind",
        line,
        "uncertainty = \"big\"",
        "10:1: plant.uncertainty: expected a number (global α)",
    );
}

/// The proposed row's `[simulation]` as Dormand–Prince with `step_limit = LIMIT`.
fn dormand_prince_limit(limit: &str) -> String {
    format!(
        "integrator = \"dormand_prince\"\nrecord_interval = 1e-3\nrtol = 1e-6\natol = 1e-9\n\
         initial_step = 1e-4\nmin_step = 1e-12\nmax_step = 1e-2\nstep_limit = {limit}\n"
    )
}

#[test]
fn a_step_limit_of_zero_is_located() {
    case(
        "step-limit-zero",
        "integrator = \"rk4\"\nstep = 1e-4\n",
        &dormand_prince_limit("0"),
        "55:1: simulation.step_limit: invalid parameter `step_limit` = 0: must be >= 1",
    );
}

/// A run that needs more steps than its limit fails (exit 1) with the time and the number
/// of steps, and writes nothing.
#[test]
fn a_run_past_its_step_limit_fails_and_writes_nothing() {
    let d = scratch("step-limit-reached");
    let f = variant(
        &d,
        "x.toml",
        "integrator = \"rk4\"\nstep = 1e-4\n",
        &dormand_prince_limit("50"),
    );
    let out = d.join("out");
    let o = bin()
        .arg("run")
        .arg(&f)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("spawn");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("reached its limit of 50 steps"), "{err}");
    assert!(!out.exists(), "wrote {}", out.display());
}

/// Runs the binary with `args`: its exit code and stderr.
fn code_and_stderr(args: &[&std::ffi::OsStr]) -> (Option<i32>, String) {
    let o = bin().args(args).output().expect("spawn");
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// A CSV column that names no signal of the run is the file's mistake: exit 2, the
/// column and the signals there are named, nothing written.
#[test]
fn an_unknown_csv_signal_is_a_usage_error() {
    let d = scratch("unknown-signal");
    let f = variant(&d, "x.toml", "\"F_hat\", \"F\"", "\"F_hat\", \"F_bogus\"");
    let err = fails(&f, &d.join("out"));
    assert!(err.contains("F_bogus"), "{err}");
    assert!(err.contains("F_hat"), "the signals there are listed: {err}");
}

/// `paper --dt` below 1e-5 or not finite is refused before any run, with exit code 2.
#[test]
fn a_paper_step_out_of_range_is_refused() {
    for dt in ["inf", "NaN", "1e-6"] {
        let out = scratch(&format!("paper-dt-{dt}")).join("out");
        let (code, err) = code_and_stderr(&[
            "paper".as_ref(),
            "--dt".as_ref(),
            dt.as_ref(),
            "--out".as_ref(),
            out.as_os_str(),
        ]);
        assert_eq!(code, Some(2), "--dt {dt}: {err}");
        assert!(err.contains("must be a number of seconds >= 1e-5"), "{err}");
        assert!(!out.exists(), "--dt {dt} wrote {}", out.display());
    }
}

/// Merging what is not one sweep is a usage error (exit 2): a directory without shards,
/// and shards of two different sweeps.
#[test]
fn merging_no_sweep_or_two_sweeps_is_a_usage_error() {
    let d = scratch("merge-usage");
    let empty = d.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = d.join("merged");
    let (code, err) = code_and_stderr(&[
        "merge".as_ref(),
        empty.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("no samples-*.jsonl in"), "{err}");

    for (dir, samples) in [("a", "2"), ("b", "3")] {
        let (code, err) = code_and_stderr(&[
            "sweep".as_ref(),
            repo("scenarios/sweep_small.toml").as_os_str(),
            "--samples".as_ref(),
            samples.as_ref(),
            "--out".as_ref(),
            d.join(dir).as_os_str(),
        ]);
        assert_eq!(code, Some(0), "{err}");
    }
    let (code, err) = code_and_stderr(&[
        "merge".as_ref(),
        d.join("a").as_os_str(),
        d.join("b").as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("another sweep"), "{err}");
    assert!(!out.exists(), "wrote {}", out.display());
}
