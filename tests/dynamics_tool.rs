//! `slidemode dynamics`: on each reference data file its output matches Pinocchio to the
//! tolerances; bad command lines exit 2, bad robot or states files exit 1 with a clear
//! error and leave no output file (and no temporary file) behind. The states-file parser
//! (`src/bin/slidemode/states.rs`) is included here too, to check its typed errors.

mod cli_support;
mod pinocchio_reference;

#[allow(dead_code)]
#[path = "../src/bin/slidemode/states.rs"]
mod states;

use cli_support::{bin, entries, scratch};
use pinocchio_reference::{MODELS, extras_path, flat, json_path, load, max_rel_err, urdf_path};
use serde_json::Value;
use states::{StatesError, parse_states};
use std::path::Path;
use std::process::Output;

fn run_tool(urdf: &Path, states: &Path, out: &Path) -> Output {
    bin()
        .arg("dynamics")
        .arg("--urdf")
        .arg(urdf)
        .arg("--states")
        .arg(states)
        .arg("--out")
        .arg(out)
        .output()
        .expect("spawn slidemode")
}

/// Runs the tool, expecting success; returns stdout.
fn run_ok(urdf: &Path, states: &Path, out: &Path) -> String {
    let o = run_tool(urdf, states, out);
    assert!(
        o.status.success(),
        "{:?}: {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

/// The summary's comparison line of `field` (`  tau  8.0e-15`), as printed.
fn reported<'a>(stdout: &'a str, field: &str) -> &'a str {
    stdout
        .lines()
        .filter_map(|l| l.trim().split_once(' '))
        .find(|(f, _)| *f == field)
        .map(|(_, v)| v.trim())
        .unwrap_or_else(|| panic!("{field} not compared in:\n{stdout}"))
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    serde_json::from_value(v.clone()).unwrap()
}

fn mats(v: &Value) -> Vec<Vec<Vec<f64>>> {
    serde_json::from_value(v.clone()).unwrap()
}

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

/// Each reference data file is a valid states file (its `model` gives gravity and
/// armature); the output matches the reference's results, and the summary prints the
/// same differences.
#[test]
fn output_matches_the_reference_data() {
    let dir = scratch("dyn-reference");
    for model in MODELS {
        let out = dir.join(format!("{model}.out.json"));
        let stdout = run_ok(&urdf_path(model), &json_path(model), &out);
        let r = load(model);
        let head = format!(
            "({} DOF): {} states -> {}",
            r.q[0].len(),
            r.q.len(),
            out.display()
        );
        assert!(stdout.lines().next().unwrap().contains(&head), "{stdout}");
        let o = read_json(&out);
        let err2 = |field: &str, reference: &[Vec<f64>]| {
            max_rel_err(&flat(&rows(&o[field])), &flat(reference))
        };
        let err3 = |field: &str, reference: &[Vec<Vec<f64>>]| {
            let mine: Vec<f64> = mats(&o[field])
                .iter()
                .flatten()
                .flatten()
                .copied()
                .collect();
            let theirs: Vec<f64> = reference.iter().flatten().flatten().copied().collect();
            max_rel_err(&mine, &theirs)
        };
        let errors = [
            ("tau", err2("tau", &r.tau), 1e-12),
            ("M", err3("M", &r.m), 1e-12),
            ("nle", err2("nle", &r.nle), 1e-12),
            ("g", err2("g", &r.g), 1e-12),
            ("ddq", err2("ddq", &r.ddq), 1e-10),
            ("C", err3("C", &r.c), 1e-12),
        ];
        for (field, err, tol) in errors {
            assert!(err <= tol, "{model}: {field} off by {err:e}");
            assert_eq!(reported(&stdout, field), format!("{err:.1e}"), "{model}");
        }
        assert_eq!(rows(&o["q"]), r.q, "inputs are echoed");
        assert_eq!(o["model"]["joints"].as_array().unwrap().len(), r.q[0].len());
        assert_eq!(
            o["model"]["gravity_linear"],
            r.json["model"]["gravity_linear"]
        );
        assert_eq!(o["model"]["armature"], r.json["model"]["armature"]);
        assert_eq!(o["meta"]["n_samples"], r.q.len());
    }
    assert_eq!(
        entries(&dir).len(),
        MODELS.len(),
        "only the outputs: {:?}",
        entries(&dir)
    );
}

/// The tool also writes the kinematics and derivatives in the layout of
/// `tests/data/extras/*.json`; run on an extras file (with the reference `model` for
/// gravity and armature) it matches Pinocchio's values.
#[test]
fn output_matches_the_extras_data() {
    let dir = scratch("dyn-extras");
    for model in MODELS {
        let mut states = read_json(&extras_path(model));
        states["model"] = load(model).json["model"].clone();
        let file = dir.join(format!("{model}.states.json"));
        std::fs::write(&file, states.to_string()).unwrap();
        let out = dir.join(format!("{model}.out.json"));
        let stdout = run_ok(&urdf_path(model), &file, &out);
        assert!(stdout.contains(": 50 states -> "), "{stdout}");
        for (field, tol) in [
            ("oMi_rotation", 1e-12),
            ("oMi_translation", 1e-12),
            ("J_local", 1e-12),
            ("J_world_aligned", 1e-12),
            ("Minv", 1e-10),
            ("dtau_dq", 1e-12),
            ("dtau_dv", 1e-12),
            ("dddq_dq", 1e-10),
            ("dddq_dv", 1e-10),
        ] {
            let printed = reported(&stdout, field);
            let err: f64 = printed
                .parse()
                .unwrap_or_else(|_| panic!("{model}: {field}: {printed}"));
            assert!(err <= tol, "{model}: {field} off by {err:e}");
        }
    }
}

/// A states file whose `tau` has another shape is reported as not compared.
#[test]
fn results_of_another_shape_are_not_compared() {
    let dir = scratch("dyn-shape");
    let states = dir.join("states.json");
    std::fs::write(
        &states,
        r#"{"q": [[0.3, -0.2]], "v": [[0, 0]], "a": [[0, 0]], "tau2": [[0, 0]],
            "tau": [[1, 2, 3]], "g": [[0, "x"]]}"#,
    )
    .unwrap();
    let stdout = run_ok(&urdf_path("twolink_rigid"), &states, &dir.join("o.json"));
    assert_eq!(reported(&stdout, "tau"), "not compared (other shape)");
    assert_eq!(reported(&stdout, "g"), "not compared (other shape)");
}

#[test]
fn gravity_and_armature_overrides() {
    let dir = scratch("dyn-overrides");
    let states = dir.join("states.json");
    std::fs::write(
        &states,
        r#"{"q": [[0.3, -0.2]], "v": [[0.0, 0.0]], "a": [[0.0, 0.0]], "tau2": [[1.0, 0.0]],
            "gravity": [0, 0, 0], "armature": [2.0, 0.5],
            "model": {"gravity_linear": [0, -9.8, 0], "armature": [5, 5]}}"#,
    )
    .unwrap();
    let out = dir.join("out.json");
    run_ok(&urdf_path("twolink_rigid"), &states, &out);
    let o = read_json(&out);
    assert_eq!(rows(&o["g"]), [[0.0, 0.0]], "zero gravity");
    assert_eq!(o["model"]["armature"], serde_json::json!([2.0, 0.5]));
    // M22 of twolink_rigid = m2 r2² + J2 = 1.5·0.25 + 5, plus the armature 0.5.
    let m = mats(&o["M"]);
    assert!(
        (m[0][1][1] - (1.5 * 0.25 + 5.0 + 0.5)).abs() < 1e-12,
        "{}",
        m[0][1][1]
    );
}

/// One failing run: exit code 1 with nothing written (a file already at `--out` is
/// left untouched, and no temporary file remains); returns stderr.
fn fails(name: &str, urdf: Option<&str>, states: Option<&str>) -> String {
    let dir = scratch(&format!("dyn-{name}"));
    let urdf_file = match urdf {
        Some(xml) => {
            let p = dir.join("robot.urdf");
            std::fs::write(&p, xml).unwrap();
            p
        }
        None => urdf_path("twolink_armature"),
    };
    let states_file = match states {
        Some(text) => {
            let p = dir.join("states.json");
            std::fs::write(&p, text).unwrap();
            p
        }
        None => json_path("twolink_armature"),
    };
    let out = dir.join("out.json");
    std::fs::write(&out, "previous").unwrap();
    let before = entries(&dir);
    let o = run_tool(&urdf_file, &states_file, &out);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "{name}: {err}");
    assert_eq!(entries(&dir), before, "{name}: the directory changed");
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "previous",
        "{name}: output touched"
    );
    err
}

const LINK: &str = r#"<link name="l1"><inertial><mass value="1"/><origin xyz="1 0 0"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#;

fn robot(body: &str) -> String {
    format!(r#"<robot name="bad"><link name="base"/>{body}</robot>"#)
}

#[test]
fn bad_robot_files() {
    let msg = fails(
        "missing_inertial",
        Some(&robot(
            r#"<link name="l1"/><joint name="j1" type="revolute"><parent link="base"/><child link="l1"/></joint>"#,
        )),
        None,
    );
    assert!(msg.contains("robot.urdf") && msg.contains("`l1`"), "{msg}");

    let msg = fails(
        "unknown_type",
        Some(&robot(&format!(
            r#"{LINK}<joint name="j1" type="ball"><parent link="base"/><child link="l1"/></joint>"#
        ))),
        None,
    );
    assert!(msg.contains("`j1`") && msg.contains("ball"), "{msg}");

    let msg = fails(
        "planar",
        Some(&robot(&format!(
            r#"{LINK}<joint name="j1" type="planar"><parent link="base"/><child link="l1"/></joint>"#
        ))),
        None,
    );
    assert!(msg.contains("planar"), "{msg}");

    let msg = fails(
        "loop",
        Some(&robot(&format!(
            r#"{LINK}<link name="l2"/><joint name="j1" type="revolute"><parent link="base"/><child link="l1"/></joint>
        <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/></joint>
        <joint name="j3" type="revolute"><parent link="l2"/><child link="l1"/></joint>"#
        ))),
        None,
    );
    assert!(msg.contains("two parents"), "{msg}");

    let msg = fails(
        "malformed_xml",
        Some("<robot name=\"bad\"><link name=\"base\">"),
        None,
    );
    assert!(msg.contains("malformed URDF"), "{msg}");
}

/// The binary's message for a states file the parser refuses: the file, then the place.
#[test]
fn bad_states_files() {
    let msg = fails(
        "wrong_width",
        Some(&std::fs::read_to_string(urdf_path("ur5")).unwrap()),
        None,
    );
    assert!(
        msg.contains("twolink_armature.json: `q[0]` has 2 entries, expected 6"),
        "{msg}"
    );
    let msg = fails(
        "non_numeric",
        None,
        Some(r#"{"q": [[0, 0]], "v": [[0, "fast"]], "a": [[0, 0]], "tau2": [[0, 0]]}"#),
    );
    assert!(
        msg.contains("states.json: `v[0][1]` is not a number"),
        "{msg}"
    );
    let msg = fails("malformed_json", None, Some(r#"{"q": [[0, 0]"#));
    assert!(msg.contains("states.json: invalid JSON"), "{msg}");

    // A negative armature is refused by the model, naming the robot file.
    let ok_rows = r#""q": [[0.1, 0.2]], "v": [[0, 0]], "a": [[0, 0]], "tau2": [[0, 0]]"#;
    let msg = fails(
        "negative_armature",
        None,
        Some(&format!(r#"{{{ok_rows}, "armature": [-1, 0]}}"#)),
    );
    assert!(
        msg.contains("twolink_pointmass.urdf") && msg.contains("armature"),
        "{msg}"
    );
}

/// The parser's typed errors, case by case.
#[test]
fn states_parser_errors() {
    let ok_rows = r#""q": [[0.1, 0.2]], "v": [[0, 0]], "a": [[0, 0]], "tau2": [[0, 0]]"#;
    let err = |text: &str| parse_states(text, 2).unwrap_err();
    assert_eq!(
        parse_states(&format!("{{{ok_rows}}}"), 6).unwrap_err(),
        StatesError::WrongWidth {
            at: "q[0]".into(),
            expected: 6,
            found: 2
        }
    );
    assert_eq!(
        err(r#"{"q": [[0, 0]], "v": [[0, 0]], "tau2": [[0, 0]]}"#),
        StatesError::MissingField("a")
    );
    let e = err(r#"{"q": [[0, 0]], "v": [[0, "fast"]], "a": [[0, 0]], "tau2": [[0, 0]]}"#);
    assert_eq!(e, StatesError::NotNumeric("v[0][1]".into()));
    assert_eq!(e.to_string(), "`v[0][1]` is not a number");
    assert_eq!(
        err(r#"{"q": 3, "v": [], "a": [], "tau2": []}"#),
        StatesError::NotAList("q".into())
    );
    assert_eq!(
        err(r#"{"q": [[0, 0], [1, 1]], "v": [[0, 0]], "a": [[0, 0]], "tau2": [[0, 0]]}"#),
        StatesError::RowCountMismatch {
            field: "v",
            expected: 2,
            found: 1
        }
    );
    assert_eq!(
        err(&format!(r#"{{{ok_rows}, "gravity": [0, -9.8]}}"#)),
        StatesError::WrongWidth {
            at: "gravity".into(),
            expected: 3,
            found: 2
        }
    );
    assert_eq!(
        err(&format!(
            r#"{{{ok_rows}, "model": {{"armature": [1, 2, 3]}}}}"#
        )),
        StatesError::WrongWidth {
            at: "model.armature".into(),
            expected: 2,
            found: 3
        }
    );
    assert!(matches!(err(r#"{"q": [[0, 0]"#), StatesError::Json(_)));
    assert_eq!(err("[1, 2]"), StatesError::NotAnObject);
    assert_eq!(
        parse_states("{}", 0).unwrap_err(),
        StatesError::Dof { dof: 0 }
    );

    // The `model` fallback, and the top level's precedence over it.
    let s = parse_states(
        &format!(
            r#"{{{ok_rows}, "armature": [2, 0.5],
                "model": {{"gravity_linear": [0, -9.8, 0], "armature": [5, 5]}}}}"#
        ),
        2,
    )
    .unwrap();
    assert_eq!(s.gravity, Some([0.0, -9.8, 0.0]));
    assert_eq!(s.armature, Some(vec![2.0, 0.5]));
    assert_eq!(s.q, [[0.1, 0.2]]);
    assert!(s.results.is_empty());
}

#[test]
fn bad_command_lines_exit_2() {
    let help = bin().args(["dynamics", "--help"]).output().unwrap();
    assert_eq!(help.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&help.stdout).contains("--states"));
    for args in [
        vec![
            "--urdf",
            "robots/ur5.urdf",
            "--states",
            "tests/data/ur5.json",
        ],
        vec!["--urdf", "robots/ur5.urdf", "--states"],
        vec!["--urdf", "a", "--urdf", "b", "--states", "c", "--out", "d"],
        vec!["--robot", "robots/ur5.urdf"],
    ] {
        let o = bin().arg("dynamics").args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("slidemode dynamics") || err.contains("try '--help'"),
            "{err}"
        );
    }
}

/// An output directory that does not exist: exit 1, nothing created.
#[test]
fn unwritable_output() {
    let dir = scratch("dyn-unwritable");
    let out = dir.join("missing").join("out.json");
    let o = run_tool(
        &urdf_path("twolink_armature"),
        &json_path("twolink_armature"),
        &out,
    );
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("cannot open the output directory") && err.contains("missing"),
        "{err}"
    );
    assert!(entries(&dir).is_empty());
}

/// `--name=value` works as well as `--name value`.
#[test]
fn equals_form_of_the_flags() {
    let dir = scratch("dyn-equals");
    let out = dir.join("o.json");
    let o = bin()
        .arg("dynamics")
        .arg(format!("--urdf={}", urdf_path("twolink_rigid").display()))
        .arg(format!("--states={}", json_path("twolink_rigid").display()))
        .arg(format!("--out={}", out.display()))
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(out.exists());
}

/// A states file of one state of `n` joints, with a `tau` result only.
fn one_state(n: usize) -> String {
    let row = format!("[[{}]]", vec!["0.1"; n].join(","));
    format!(r#"{{"q":{row},"v":{row},"a":{row},"tau2":{row},"tau":{row}}}"#)
}

/// The tool takes robots of up to 64 moving joints; a 65-joint robot is refused by the
/// robot check (naming the URDF) before its states file is read. Only the results the
/// states file holds are compared.
#[test]
fn robots_of_up_to_64_joints() {
    let dir = scratch("dyn-dof-limit");
    for n in [64, 65] {
        let urdf = dir.join(format!("chain{n}.urdf"));
        std::fs::write(&urdf, cli_support::chain_urdf(n)).unwrap();
        let states = dir.join(format!("states{n}.json"));
        std::fs::write(&states, one_state(n)).unwrap();
        let out = dir.join(format!("out{n}.json"));
        if n == 64 {
            let stdout = run_ok(&urdf, &states, &out);
            assert!(stdout.contains("(64 DOF): 1 states"), "{stdout}");
            let compared: Vec<&str> = stdout
                .lines()
                .skip_while(|l| !l.contains("states file's results"))
                .skip(1)
                .map(|l| l.split_whitespace().next().unwrap())
                .collect();
            assert_eq!(compared, ["tau"], "{stdout}");
            assert_eq!(read_json(&out)["meta"]["nv"], 64);
        } else {
            let o = run_tool(&urdf, &states, &out);
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(1), "{err}");
            let want = format!(
                "{}: 65 moving joints; the tool handles 1 to 64",
                urdf.display()
            );
            assert!(err.contains(&want), "{err}");
            assert!(!out.exists());
        }
    }
}

/// The parser's limits at their edges: the text's size, the states (at most 100 000, and
/// states × dof² at most 2²⁴), each accepted exactly at the limit and refused one above.
#[test]
fn states_parser_limits_at_their_edges() {
    use states::{MAX_INPUT_BYTES, MAX_STATES, MAX_WORK, max_states};
    assert_eq!(max_states(1), MAX_STATES);
    // 2²⁴ / 13² = 99 273.5…: the work bound is the smaller one from 13 joints on.
    assert_eq!(max_states(12), MAX_STATES);
    assert_eq!(max_states(13), 99_273);
    assert_eq!(max_states(64), MAX_WORK / 4096);

    // A text of exactly the limit (a states file padded with spaces) is read; one byte more
    // is refused before parsing.
    let body = r#"{"q": [[0]], "v": [[0]], "a": [[0]], "tau2": [[0]]}"#;
    let padded = format!("{body}{}", " ".repeat(MAX_INPUT_BYTES - body.len()));
    assert_eq!(padded.len(), MAX_INPUT_BYTES);
    assert_eq!(parse_states(&padded, 1).unwrap().q, [[0.0]]);
    assert_eq!(
        parse_states(&format!("{padded} "), 1).unwrap_err(),
        StatesError::TooLarge {
            bytes: MAX_INPUT_BYTES + 1
        }
    );

    // 4096 states of a 64-joint robot is the work bound; 4097 is refused.
    let rows = |n: usize, dof: usize| {
        let row = format!("[{}]", vec!["0"; dof].join(","));
        format!("[{}]", vec![row; n].join(","))
    };
    let file = |n: usize, dof: usize| {
        let r = rows(n, dof);
        format!(r#"{{"q": {r}, "v": {r}, "a": {r}, "tau2": {r}}}"#)
    };
    assert_eq!(parse_states(&file(4096, 64), 64).unwrap().q.len(), 4096);
    assert_eq!(
        parse_states(&file(4097, 64), 64).unwrap_err(),
        StatesError::TooManyStates {
            states: 4097,
            max: 4096
        }
    );
}
