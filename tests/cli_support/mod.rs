//! Helpers of the `slidemode` command's tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary under test.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_slidemode"))
}

/// A fresh, empty scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("scratch dir");
    d
}

/// The repository's file `rel`.
pub fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// Runs `cmd`, panicking with its stderr if it fails.
pub fn ok(cmd: &mut Command) -> Output {
    let out = cmd.output().expect("spawn slidemode");
    assert!(
        out.status.success(),
        "slidemode failed ({:?}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The sorted names in `dir`.
pub fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A URDF chain of `n` revolute joints `j1`…`jn` about y, 1 kg links 0.1 m apart.
pub fn chain_urdf(n: usize) -> String {
    let mut xml = String::from(r#"<robot name="long"><link name="l0"/>"#);
    for k in 1..=n {
        xml.push_str(&format!(
            r#"<link name="l{k}"><inertial><mass value="1"/><origin xyz="0.1 0 0"/>
            <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
            <joint name="j{k}" type="revolute"><parent link="l{}"/><child link="l{k}"/>
            <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/></joint>"#,
            k - 1
        ));
    }
    xml.push_str("</robot>");
    xml
}
