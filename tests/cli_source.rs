//! The scenario files' text layer (`src/bin/slidemode/source.rs`), compiled here whole:
//! key paths, the `file:line:col` of a key in TOML and in JSON, syntax errors, and the
//! value tree's `get`/`set` that sweeps use. Every position is counted by hand from the
//! text in the test (lines and columns are 1-based, columns in characters).

#[allow(dead_code)]
#[path = "../src/bin/slidemode/source.rs"]
mod source;

use serde_json::json;
use source::{FileError, KeyPath, Seg, Source, TreeError, get, set};
use std::path::Path;

fn key(s: &str) -> Seg {
    Seg::Key(s.into())
}

fn path(s: &str) -> KeyPath {
    KeyPath::parse(s).unwrap_or_else(|| panic!("{s:?} is a key path"))
}

fn toml(text: &str) -> Source {
    Source::from_text(Path::new("x.toml"), text.to_string()).expect("valid TOML")
}

fn json(text: &str) -> Source {
    Source::from_text(Path::new("x.json"), text.to_string()).expect("valid JSON")
}

/// Where `src` places an error at key path `p`.
fn at(src: &Source, p: KeyPath) -> (usize, usize) {
    let e = src.locate(&TreeError::at(p, "m"));
    (e.line, e.col)
}

#[test]
fn key_paths_parse() {
    let cases = [
        ("theta", vec![key("theta")]),
        (
            "a.b[2].c",
            vec![key("a"), key("b"), Seg::Index(2), key("c")],
        ),
        ("a.2", vec![key("a"), Seg::Index(2)]),
        ("a[1][20]", vec![key("a"), Seg::Index(1), Seg::Index(20)]),
        ("[3].x", vec![Seg::Index(3), key("x")]),
    ];
    for (text, want) in cases {
        assert_eq!(path(text).0, want, "{text:?}");
    }
    for bad in [
        "", "a..b", ".a", "a.", "a[x]", "a[1", "a[1]b", "a[-1]", "a[]",
    ] {
        assert_eq!(KeyPath::parse(bad), None, "{bad:?}");
    }
}

#[test]
fn key_paths_display_as_written() {
    assert_eq!(path("plant.q0[1]").to_string(), "plant.q0[1]");
    assert_eq!(path("a.2.b").to_string(), "a[2].b");
    assert_eq!(path("[0].x").to_string(), "[0].x");
    assert_eq!(KeyPath::default().to_string(), "(top level)");
    let joined = path("a").join(&path("b[1]")).key("c");
    assert_eq!(joined.to_string(), "a.b[1].c");
}

const TOML: &str = r#"name = "t"
[plant]
q0 = [1.0, 2.0, 3.0]
t = { s = "αβ", y = 1 }

[[d]]
kind = "a"

[[d]]
kind = "b"
"#;

#[test]
fn toml_keys_are_located() {
    let src = toml(TOML);
    assert_eq!(at(&src, path("name")), (1, 1));
    assert_eq!(at(&src, path("plant")), (2, 2));
    assert_eq!(at(&src, path("plant.q0")), (3, 1));
    assert_eq!(at(&src, path("plant.q0[2]")), (3, 17));
    // Columns count characters: α and β are two bytes each.
    assert_eq!(at(&src, path("plant.t.y")), (4, 17));
    assert_eq!(at(&src, path("d[1].kind")), (10, 1));
    assert_eq!(at(&src, KeyPath::default()), (1, 1));
}

/// A key the text does not have (a default, or a sweep's new key) is placed at the deepest
/// key of its path that the text has.
#[test]
fn a_missing_key_is_placed_at_its_deepest_present_parent() {
    let src = toml(TOML);
    assert_eq!(at(&src, path("plant.zz")), (2, 2));
    assert_eq!(at(&src, path("plant.q0[7]")), (3, 1));
    assert_eq!(at(&src, path("plant.t.s.deeper")), (4, 7));
    assert_eq!(at(&src, path("nothing.here")), (1, 1));
    let src = json(JSON);
    assert_eq!(at(&src, path("plant.zz")), (4, 3));
    assert_eq!(at(&src, path("plant.q0[5]")), (4, 13));
    assert_eq!(at(&src, path("nothing.here")), (1, 1));
}

// The string at "s" holds an escaped quote and brackets, the array at q0 a nested array
// whose string holds a bracket: skipping past them must not lose count.
const JSON: &str = r#"{
  "name": "t",
  "s": "x\"}]",
  "plant": {"q0": [1.0, [2, {"k": "]"}], 3.0], "t": {"y": 1}},
  "d": [{"kind": "a"}, {"kind": "b"}]
}
"#;

#[test]
fn json_keys_are_located() {
    let src = json(JSON);
    assert_eq!(at(&src, path("name")), (2, 3));
    assert_eq!(at(&src, path("s")), (3, 3));
    assert_eq!(at(&src, path("plant")), (4, 3));
    assert_eq!(at(&src, path("plant.q0")), (4, 13));
    assert_eq!(at(&src, path("plant.q0[0]")), (4, 20));
    assert_eq!(at(&src, path("plant.q0[1][1].k")), (4, 30));
    assert_eq!(at(&src, path("plant.q0[2]")), (4, 42));
    assert_eq!(at(&src, path("plant.t.y")), (4, 54));
    assert_eq!(at(&src, path("d[1].kind")), (5, 25));
}

#[test]
fn json_keys_with_escapes_and_wide_characters() {
    let src = json(r#"{"αβ": 1, "a\"b": {"c": 2}}"#);
    assert_eq!(at(&src, path("αβ")), (1, 2));
    assert_eq!(at(&src, KeyPath(vec![key("a\"b")])), (1, 11));
    assert_eq!(at(&src, KeyPath(vec![key("a\"b"), key("c")])), (1, 20));
}

#[test]
fn the_extension_decides_the_format() {
    // Valid JSON is not TOML, and the other way round.
    let text = r#"{"a": 1}"#;
    assert!(Source::from_text(Path::new("x.json"), text.into()).is_ok());
    assert!(Source::from_text(Path::new("x.toml"), text.into()).is_err());
    assert!(Source::from_text(Path::new("x"), text.into()).is_err());
    assert!(Source::from_text(Path::new("x.json"), "a = 1".into()).is_err());
}

fn syntax_error(file: &str, text: &str) -> FileError {
    let e = Source::from_text(Path::new(file), text.into()).expect_err("a syntax error");
    assert_eq!((e.file.as_str(), e.key.as_str()), (file, "(top level)"));
    assert!(e.message.starts_with("syntax error: "), "{}", e.message);
    e
}

#[test]
fn syntax_errors_are_located() {
    // The second `=` of line 2.
    let e = syntax_error("x.toml", "a = 1\nb = = 2\n");
    assert_eq!((e.line, e.col), (2, 5));
    // serde_json places an error at the character it stopped on: the `}` of line 3.
    let e = syntax_error("x.json", "{\n  \"a\": 1,\n  \"b\": }\n");
    assert_eq!((e.line, e.col), (3, 8));
    let e = syntax_error("x.json", "");
    assert_eq!((e.line, e.col), (1, 1));
}

#[test]
fn load_reads_the_file_or_says_why_not() {
    let e = Source::load(Path::new("/nonexistent/x.toml")).expect_err("no file");
    assert_eq!((e.line, e.col, e.key.as_str()), (1, 1, "(top level)"));
    assert!(
        e.message.starts_with("cannot read the file: "),
        "{}",
        e.message
    );
    assert!(
        e.to_string()
            .starts_with("/nonexistent/x.toml:1:1: (top level): cannot read")
    );
    let dir = std::env::temp_dir().join(format!("slidemode-cli-source-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let f = dir.join("s.json");
    std::fs::write(&f, JSON).expect("write");
    let src = Source::load(&f).expect("loads");
    assert_eq!(src.tree["plant"]["t"]["y"], json!(1));
    assert_eq!(at(&src, path("d[1].kind")), (5, 25));
    std::fs::remove_dir_all(&dir).expect("clean");
}

#[test]
fn get_and_set_in_the_value_tree() {
    let mut tree = json!({"a": {"c": [0, 0]}});
    assert_eq!(get(&tree, &path("a.c[1]")), Some(&json!(0)));
    assert_eq!(get(&tree, &path("a.c[2]")), None);
    assert_eq!(get(&tree, &path("a.b")), None);
    assert_eq!(get(&tree, &KeyPath::default()), Some(&tree.clone()));
    set(&mut tree, &path("a.c[1]"), json!(5)).expect("an element");
    set(&mut tree, &path("a.b"), json!("new")).expect("a new last key");
    assert_eq!(tree, json!({"a": {"c": [0, 5], "b": "new"}}));
    for (p, message) in [
        ("a.c[2]", "no such key in the scenario"),
        ("x.y", "no such key in the scenario"),
        ("a.c.k", "no such key in the scenario"),
        ("a.b[0]", "no such key in the scenario"),
    ] {
        let e = set(&mut tree, &path(p), json!(1)).expect_err(p);
        assert_eq!((e.path, e.message.as_str()), (path(p), message));
    }
    let e = set(&mut tree, &KeyPath::default(), json!(1)).expect_err("the root");
    assert_eq!(e.message, "cannot replace the whole scenario");
    assert_eq!(tree, json!({"a": {"c": [0, 5], "b": "new"}}));
}
