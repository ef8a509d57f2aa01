//! Scenario files (TOML and JSON, chosen by the first input byte): any text gives a
//! built scenario or a located `file:line:col` error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

// The command's own modules, as the binary compiles them.
#[allow(dead_code)]
#[path = "../../examples/paper/output.rs"]
mod output;
#[allow(dead_code)]
#[path = "../../src/bin/slidemode/plot.rs"]
mod plot;
#[allow(dead_code)]
#[path = "../../src/bin/slidemode/rng.rs"]
mod rng;
#[allow(dead_code)]
#[path = "../../src/bin/slidemode/run_cmd.rs"]
mod run_cmd;
#[allow(dead_code)]
#[path = "../../src/bin/slidemode/scenario.rs"]
mod scenario;
#[allow(dead_code)]
#[path = "../../src/bin/slidemode/source.rs"]
mod source;

fuzz_target!(|data: &[u8]| {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let name = if first % 2 == 0 { "fuzz.toml" } else { "fuzz.json" };
    // Relative URDF paths resolve as for the shipped scenarios (`../robots/…`).
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios");
    let Ok(src) = source::Source::from_text(&base.join(name), text.to_string()) else {
        return;
    };
    if let Err(e) = scenario::build(&src.tree, "fuzz", &base) {
        let located = src.locate(&e);
        assert!(located.line >= 1 && located.col >= 1, "{located}");
    }
});
