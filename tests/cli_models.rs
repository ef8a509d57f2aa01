//! Scenario files on any robot: a URDF of any DOF from 1 to 12 runs (through
//! `dynamics::dispatch`), and the model error may be given per link.

mod cli_support;

use cli_support::{bin, chain_urdf, ok, repo, scratch};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A scenario on `tests/data/three_link.urdf` with the plant's `uncertainty` line.
fn three_link(dir: &Path, uncertainty: &str) -> PathBuf {
    let text = format!(
        r#"name = "three links"

[robot]
model = "urdf"
file = "{urdf}"
joints = ["joint1", "joint2", "joint3"]

[plant]
uncertainty = {uncertainty}
q0 = [0.1, -0.4, 0.5]

[[plant.disturbance]]
kind = "sinusoid"
amplitude = [2.0, 1.0, 0.5]
omega = [3.0, 3.0, 3.0]

[reference]
kind = "sinusoid"
center = [0.0, -0.5, 0.5]
amplitude = [0.3, 0.3, 0.3]
omega = [0.6, 0.8, 1.0]

[controller]
surface = {{ Linear = [3.0, 3.0, 3.0] }}
observer = {{ Disturbance = {{ gain = [40.0, 40.0, 40.0], initial_estimate = [0.0, 0.0, 0.0] }} }}
adaptation = {{ DeadZone = {{ xi = 2.5, sigma0 = 0.0, initial = 0.0, gate = "Magnitude", sharing = "Shared" }} }}

[controller.law.Modified]
delta0 = 0.5
delta1 = 0.001
theta = 0.1
epsilon = 1.0
p = 1.0
phi = 5.0
lambda = 1.6
switching = {{ Tanh = {{ lambda = 70.0 }} }}

[simulation]
integrator = "sampled_data"
period = 1e-3
substeps = 4
t_final = 2.0
"#,
        urdf = repo("tests/data/three_link.urdf").display()
    );
    let p = dir.join("three.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn metrics(file: &Path, out: &Path) -> Value {
    ok(bin().arg("run").arg(file).arg("--out").arg(out));
    let v: Value = serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap())
        .expect("results.json");
    v["metrics"].clone()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// 3 moving joints: refused before (`Built` had 2, 6 and 7 only), now run. The error
/// starts at e(0) = q0 − q_d(0) = (0.1, 0.1, 0) rad and is driven down: each joint's ISE
/// over 2 s stays below 0.02 rad²·s, the ISE of an error stuck at 0.1 rad; and a
/// per-link model error changes the result.
#[test]
fn a_three_joint_urdf_runs() {
    let d = scratch("models-three");
    let m = metrics(&three_link(&d, "0.0"), &d.join("exact"));
    let ise = numbers(&m["ise"]);
    assert_eq!(ise.len(), 3, "{m}");
    for (j, x) in ise.iter().enumerate() {
        assert!(x.is_finite() && *x < 0.02, "joint {}: ISE {x}", j + 1);
    }
    let per_link = metrics(
        &three_link(&d, "{ links = [-0.2, 0.1, 0.3] }"),
        &d.join("links"),
    );
    let ise_links = numbers(&per_link["ise"]);
    assert!(ise_links.iter().all(|x| x.is_finite() && *x < 0.02));
    assert_ne!(ise, ise_links, "the per-link error must change the plant");
}

/// Equal per-link errors β_i = α are the global error α (M, C, G are linear in each
/// link's inertia): the article's proposed row with `links = [-0.2, -0.2]` gives the
/// metrics of `uncertainty = -0.2` (to 1e-9 relative; the two paths round differently).
#[test]
fn equal_link_errors_are_the_global_error() {
    let d = scratch("models-equal");
    let text = std::fs::read_to_string(repo("scenarios/paper_proposed.toml")).unwrap();
    assert!(text.contains("\nuncertainty = -0.2\n"));
    let links = d.join("links.toml");
    std::fs::write(
        &links,
        text.replacen(
            "\nuncertainty = -0.2\n",
            "\nuncertainty = { links = [-0.2, -0.2] }\n",
            1,
        ),
    )
    .unwrap();
    let global = metrics(&repo("scenarios/paper_proposed.toml"), &d.join("global"));
    let per_link = metrics(&links, &d.join("links"));
    for key in ["ec", "ise", "iae", "itae", "chattering"] {
        for (a, b) in numbers(&global[key]).iter().zip(numbers(&per_link[key])) {
            assert!((a - b).abs() <= 1e-9 * a.abs(), "{key}: {a} vs {b}");
        }
    }
}

fn fails(file: &Path, out: &Path) -> String {
    let o = bin()
        .arg("run")
        .arg(file)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!out.exists());
    err
}

#[test]
fn bad_link_errors() {
    let d = scratch("models-bad-links");
    let f = three_link(&d, "{ links = [-0.2, 0.1] }");
    let err = fails(&f, &d.join("out"));
    assert!(
        err.contains("plant.uncertainty.links: 2 values; the robot has 3 links"),
        "{err}"
    );
    let f = three_link(&d, "{ links = [-0.2, -1.5, 0.0] }");
    let err = fails(&f, &d.join("out"));
    assert!(
        err.contains("plant.uncertainty.links") && err.contains("> -1"),
        "{err}"
    );
}

/// 13 moving joints is past `dispatch`'s 12: a file error naming the key.
#[test]
fn a_thirteen_joint_urdf_is_refused() {
    let d = scratch("models-thirteen");
    let xml = chain_urdf(13);
    let urdf = d.join("long.urdf");
    std::fs::write(&urdf, xml).unwrap();
    let names: Vec<String> = (1..=13).map(|k| format!("\"j{k}\"")).collect();
    let text = std::fs::read_to_string(three_link(&d, "0.0"))
        .unwrap()
        .replace(
            &repo("tests/data/three_link.urdf").display().to_string(),
            &urdf.display().to_string(),
        )
        .replace(r#""joint1", "joint2", "joint3""#, &names.join(", "));
    let f = d.join("long.toml");
    std::fs::write(&f, text).unwrap();
    let err = fails(&f, &d.join("out"));
    assert!(
        err.contains(
            "robot.joints: 13 moving joints: scenario files support URDF robots of 1 to 12"
        ),
        "{err}"
    );
}
