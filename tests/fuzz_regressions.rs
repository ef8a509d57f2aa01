//! The fuzz targets' inputs on stable: every seed of `fuzz/seeds/urdf` loads, and every
//! regression input under `tests/data/fuzz/urdf` (a crash found once, by the fuzzer or a
//! probe) gets its typed error. CI runs these, not the fuzzer (`fuzz/README.md`).

use slidemode::dynamics::{DynamicChain, UrdfError, load_urdf_file};
use std::path::Path;

fn files(dir: &str) -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut v: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

#[test]
fn every_urdf_seed_loads_builds_and_evaluates() {
    let seeds = files("fuzz/seeds/urdf");
    assert!(seeds.len() >= 5, "{seeds:?}");
    for path in seeds {
        let desc = load_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
        let chain = DynamicChain::<f64>::from_description(&desc).unwrap();
        let mut ws = chain.workspace();
        let q = vec![0.1; chain.dof()];
        let ddq = chain.aba(&mut ws, &q, &q, &q).unwrap();
        assert!(ddq.iter().all(|v| v.is_finite()), "{}", path.display());
    }
}

#[test]
fn every_urdf_regression_input_is_a_typed_error() {
    // file name → the error it must give.
    let expected = |name: &str, e: &UrdfError| match name {
        "deep_nesting.urdf" => matches!(e, UrdfError::TooDeep { line: 4, .. }),
        _ => false,
    };
    let inputs = files("tests/data/fuzz/urdf");
    assert!(!inputs.is_empty());
    for path in inputs {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        match load_urdf_file(&path) {
            Err(e) => assert!(expected(&name, &e), "{name}: unexpected error {e}"),
            Ok(_) => panic!("{name} loaded"),
        }
    }
}
