//! Where the binary's outputs may land (`examples/paper/output.rs`, shared by `run`,
//! `sweep`, `merge`, `paper` and `dynamics`): never onto an input, never through a
//! symbolic link, never onto a device or a read-only file; temporary names stay short
//! for long target names; what a killed run left is cleaned by the next. And the
//! `dynamics` tool's bounds on its input. Each refusal exits 1 and changes nothing.

mod cli_support;

#[allow(dead_code)]
#[path = "../examples/paper/output.rs"]
mod output;

use cli_support::{bin, chain_urdf, entries, ok, repo, scratch};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `cmd`, expects exit code 1 and `expect` in stderr.
fn refused(cmd: &mut Command, expect: &str) {
    let o: Output = cmd.output().expect("spawn");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains(expect), "expected {expect:?} in:\n{err}");
}

fn dynamics(states: &Path, out: &Path) -> Command {
    let mut c = bin();
    c.arg("dynamics")
        .arg("--urdf")
        .arg(repo("robots/twolink_rigid.urdf"))
        .arg("--states")
        .arg(states)
        .arg("--out")
        .arg(out);
    c
}

/// A copy of the twolink_rigid reference states in `dir`.
fn states_copy(dir: &Path) -> PathBuf {
    let p = dir.join("states.json");
    std::fs::copy(repo("tests/data/twolink_rigid.json"), &p).unwrap();
    p
}

fn small_scenario(dir: &Path) -> PathBuf {
    let p = dir.join("small.toml");
    std::fs::copy(repo("scenarios/sweep_small.toml"), &p).unwrap();
    p
}

fn run(scenario: &Path, out: &Path) -> Command {
    let mut c = bin();
    c.arg("run").arg(scenario).arg("--out").arg(out);
    c
}

#[test]
fn dynamics_output_is_never_an_input() {
    let d = scratch("out-input");
    let states = states_copy(&d);
    let before = std::fs::read(&states).unwrap();
    refused(&mut dynamics(&states, &states), "is the input");
    assert_eq!(std::fs::read(&states).unwrap(), before);
    // The robot file, by another spelling of its path.
    let urdf = d.join("robot.urdf");
    std::fs::copy(repo("robots/twolink_rigid.urdf"), &urdf).unwrap();
    let mut c = bin();
    c.arg("dynamics")
        .arg("--urdf")
        .arg(&urdf)
        .arg("--states")
        .arg(&states)
        .arg("--out")
        .arg(d.join(".").join("robot.urdf"));
    refused(&mut c, "is the input");
    assert_eq!(
        std::fs::read(&urdf).unwrap(),
        std::fs::read(repo("robots/twolink_rigid.urdf")).unwrap()
    );
    assert_eq!(entries(&d), ["robot.urdf", "states.json"]);
}

#[cfg(unix)]
#[test]
fn dynamics_output_is_never_a_hard_link_to_an_input() {
    let d = scratch("out-hardlink");
    let states = states_copy(&d);
    let link = d.join("out.json");
    std::fs::hard_link(&states, &link).unwrap();
    refused(&mut dynamics(&states, &link), "is the input");
    assert_eq!(
        std::fs::read(&states).unwrap(),
        std::fs::read(repo("tests/data/twolink_rigid.json")).unwrap()
    );
}

#[cfg(unix)]
#[test]
fn dynamics_never_writes_through_a_symlink() {
    let d = scratch("out-symlink");
    let states = states_copy(&d);
    let victim = d.join("victim.txt");
    std::fs::write(&victim, "keep").unwrap();
    let link = d.join("out.json");
    std::os::unix::fs::symlink(&victim, &link).unwrap();
    refused(&mut dynamics(&states, &link), "is a symbolic link");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    // A dangling link: nothing is created at its target either.
    let dangling = d.join("dangling.json");
    std::os::unix::fs::symlink(d.join("nowhere.json"), &dangling).unwrap();
    refused(&mut dynamics(&states, &dangling), "is a symbolic link");
    assert!(!d.join("nowhere.json").exists());
    assert_eq!(
        entries(&d),
        ["dangling.json", "out.json", "states.json", "victim.txt"]
    );
}

/// A FIFO stands for a device node (the test cannot make one without root's risks):
/// both are non-regular files that a rename would replace.
#[cfg(unix)]
#[test]
fn dynamics_never_replaces_a_device_fifo_or_directory() {
    let d = scratch("out-fifo");
    let states = states_copy(&d);
    let fifo = d.join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    refused(&mut dynamics(&states, &fifo), "is not a regular file");
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    let dir = d.join("a-dir");
    std::fs::create_dir(&dir).unwrap();
    refused(&mut dynamics(&states, &dir), "is not a regular file");
    assert!(dir.is_dir());
    // /dev/null is checked before anything is computed or written (and stays a device).
    refused(
        &mut dynamics(&states, Path::new("/dev/null")),
        "is not a regular file",
    );
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device()
    );
}

#[cfg(unix)]
#[test]
fn dynamics_never_replaces_a_read_only_file() {
    use std::os::unix::fs::PermissionsExt;
    let d = scratch("out-readonly");
    let states = states_copy(&d);
    let out = d.join("out.json");
    std::fs::write(&out, "previous").unwrap();
    std::fs::set_permissions(&out, std::fs::Permissions::from_mode(0o444)).unwrap();
    refused(&mut dynamics(&states, &out), "is read-only");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "previous");
    assert_eq!(entries(&d), ["out.json", "states.json"]);
}

/// A valid 250-byte file name works: the temporary name is short.
#[test]
fn dynamics_long_output_name() {
    let d = scratch("out-long");
    let states = states_copy(&d);
    let name = format!("{}.json", "x".repeat(245));
    assert_eq!(name.len(), 250);
    let tmp = output::temp_path(&d.join(&name), "tmp").unwrap();
    assert!(tmp.file_name().unwrap().len() < 100, "{}", tmp.display());
    ok(&mut dynamics(&states, &d.join(&name)));
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(d.join(&name)).unwrap()).unwrap();
    assert_eq!(v["meta"]["n_samples"], 200);
    assert_eq!(entries(&d), ["states.json".to_string(), name]);
}

/// What a run killed mid-write left (its fixed temporary file, partly written) is
/// removed by the next run on the same target.
#[test]
fn dynamics_cleans_a_killed_runs_temporary_file() {
    let d = scratch("out-leftover");
    let states = states_copy(&d);
    let out = d.join("out.json");
    let tmp = output::temp_path(&out, "tmp").unwrap();
    std::fs::write(&tmp, "{\"meta\": {\"tool\": \"slid").unwrap();
    ok(&mut dynamics(&states, &out));
    assert!(!tmp.exists());
    assert_eq!(entries(&d), ["out.json", "states.json"]);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(v["meta"]["tool"], "slidemode dynamics");
}

/// A real `kill -9` during the write: the temporary file it leaves is gone after the
/// next run. (The tool is stopped as soon as its temporary file exists, which it does
/// while it computes 4 000 states; if it finished first the case is skipped, not failed.)
#[cfg(unix)]
#[test]
fn dynamics_after_kill_9() {
    let d = scratch("out-kill");
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(repo("tests/data/ur5.json")).unwrap()).unwrap();
    let mut big = serde_json::Map::new();
    for f in ["q", "v", "a", "tau2"] {
        let rows = v[f].as_array().unwrap();
        big.insert(
            f.into(),
            serde_json::Value::Array(rows.iter().cycle().take(4000).cloned().collect()),
        );
    }
    let states = d.join("big.json");
    std::fs::write(&states, serde_json::Value::Object(big).to_string()).unwrap();
    let out = d.join("out.json");
    let tmp = output::temp_path(&out, "tmp").unwrap();
    let mut c = bin();
    c.arg("dynamics")
        .arg("--urdf")
        .arg(repo("robots/ur5.urdf"))
        .arg("--states")
        .arg(&states)
        .arg("--out")
        .arg(&out);
    let mut child = c.spawn().unwrap();
    let killed = loop {
        if tmp.exists() {
            child.kill().unwrap(); // SIGKILL
            child.wait().unwrap();
            break true;
        }
        if child.try_wait().unwrap().is_some() {
            break false;
        }
        std::thread::yield_now();
    };
    if killed {
        assert!(tmp.exists(), "the killed run leaves its temporary file");
        assert!(!out.exists());
    } else {
        eprintln!("the tool finished before it could be killed: only the rerun is checked");
    }
    ok(&mut c);
    assert!(!tmp.exists());
    assert_eq!(entries(&d), ["big.json", "out.json"]);
}

#[test]
fn dynamics_input_bounds() {
    let d = scratch("out-bounds");
    // More states than the cap (100 000 for a 2-DOF robot), refused after parsing and
    // before any computation or output.
    let rows = vec!["[0,0]"; 100_001].join(",");
    let text = format!(r#"{{"q":[{rows}],"v":[{rows}],"a":[{rows}],"tau2":[{rows}]}}"#);
    let states = d.join("many.json");
    std::fs::write(&states, text).unwrap();
    let out = d.join("out.json");
    refused(
        &mut dynamics(&states, &out),
        "100001 states; at most 100000 for this robot",
    );
    // An input over the size cap (32 MiB; a sparse file) is refused before it is read.
    let huge = d.join("huge.json");
    let f = std::fs::File::create(&huge).unwrap();
    f.set_len((32 << 20) + 1).unwrap();
    refused(
        &mut dynamics(&huge, &out),
        "larger than the limit of 33554432 bytes",
    );
    // A robot of more moving joints than the cap (64).
    let xml = chain_urdf(65);
    let urdf = d.join("long.urdf");
    std::fs::write(&urdf, xml).unwrap();
    let mut c = bin();
    c.arg("dynamics")
        .arg("--urdf")
        .arg(&urdf)
        .arg("--states")
        .arg(&states)
        .arg("--out")
        .arg(&out);
    refused(&mut c, "65 moving joints; the tool handles 1 to 64");
    assert!(!out.exists());
}

#[test]
fn run_output_directory_never_holds_an_input() {
    let d = scratch("out-run-input");
    let out = d.join("out");
    std::fs::create_dir(&out).unwrap();
    // An earlier output (it has the marker) that now holds the scenario file.
    std::fs::write(out.join("results.json"), "{}").unwrap();
    let scenario = small_scenario(&out);
    refused(
        &mut run(&scenario, &out),
        "the output directory holds the input",
    );
    assert!(scenario.exists());
    assert_eq!(entries(&out), ["results.json", "small.toml"]);
}

#[test]
fn run_output_that_is_a_file() {
    let d = scratch("out-run-file");
    let scenario = small_scenario(&d);
    let out = d.join("out");
    std::fs::write(&out, "a file").unwrap();
    refused(&mut run(&scenario, &out), "exists and is not a directory");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "a file");
}

#[cfg(unix)]
#[test]
fn run_output_directory_symlink_and_read_only() {
    use std::os::unix::fs::PermissionsExt;
    let d = scratch("out-run-link");
    let scenario = small_scenario(&d);
    let real = d.join("real");
    std::fs::create_dir(&real).unwrap();
    let link = d.join("out");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    refused(&mut run(&scenario, &link), "is a symbolic link");
    assert!(entries(&real).is_empty());
    // `paper` shares the writer: refused before it simulates.
    let mut c = bin();
    c.arg("paper").arg("--out").arg(&link);
    refused(&mut c, "is a symbolic link");
    let ro = d.join("ro");
    std::fs::create_dir(&ro).unwrap();
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o555)).unwrap();
    refused(&mut run(&scenario, &ro), "is read-only");
    assert!(entries(&ro).is_empty());
    std::fs::set_permissions(&ro, std::fs::Permissions::from_mode(0o755)).unwrap();
}

/// A 250-byte directory name works, and what a killed run left beside it (its
/// temporary directory, and the previous output moved aside) is cleaned up: the moved
/// copy is put back first when the kill came between the two renames.
#[test]
fn run_long_name_and_leftovers() {
    let d = scratch("out-run-long");
    let scenario = small_scenario(&d);
    let out = d.join("r".repeat(250));
    let tmp = output::temp_path(&out, "tmp").unwrap();
    let old = output::temp_path(&out, "old").unwrap();
    std::fs::create_dir(&tmp).unwrap();
    std::fs::write(tmp.join("results.json"), "partial").unwrap();
    std::fs::create_dir(&old).unwrap();
    std::fs::write(old.join("results.json"), "previous").unwrap();
    ok(&mut run(&scenario, &out));
    assert!(!tmp.exists() && !old.exists());
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(v["name"], "small sweep");
    assert_eq!(entries(&d), ["r".repeat(250), "small.toml".into()]);
}

#[test]
fn merge_output_is_never_an_input_directory() {
    let d = scratch("out-merge");
    let scenario = small_scenario(&d);
    let shards = d.join("shards");
    ok(bin()
        .arg("sweep")
        .arg(&scenario)
        .args(["--samples", "2", "--out"])
        .arg(&shards));
    let before = entries(&shards);
    let mut c = bin();
    c.arg("merge").arg(&shards).arg("--out").arg(&shards);
    refused(&mut c, "the output directory holds the input");
    assert_eq!(entries(&shards), before);
}

#[cfg(unix)]
#[test]
fn sweep_files_never_through_a_symlink_or_read_only() {
    use std::os::unix::fs::PermissionsExt;
    let d = scratch("out-sweep");
    let scenario = small_scenario(&d);
    let out = d.join("s");
    std::fs::create_dir(&out).unwrap();
    let victim = d.join("victim.txt");
    std::fs::write(&victim, "keep").unwrap();
    let lines = out.join("samples-0-of-1.jsonl");
    std::os::unix::fs::symlink(&victim, &lines).unwrap();
    let sweep = || {
        let mut c = bin();
        c.arg("sweep")
            .arg(&scenario)
            .args(["--samples", "1", "--resume", "--out"])
            .arg(&out);
        c
    };
    refused(&mut sweep(), "is a symbolic link");
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep");
    std::fs::remove_file(&lines).unwrap();
    let manifest = out.join("shard-0-of-1.json");
    std::fs::write(&manifest, "previous").unwrap();
    std::fs::set_permissions(&manifest, std::fs::Permissions::from_mode(0o444)).unwrap();
    refused(&mut sweep(), "is read-only");
    assert_eq!(std::fs::read_to_string(&manifest).unwrap(), "previous");
    assert!(!lines.exists());
}
