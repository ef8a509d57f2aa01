//! Every sensible composition of the crate's SMC parts (surface × reaching law × observer ×
//! adaptation), run on the article's scenario and on the 7-DOF Panda, ranked by ISE, ITAE,
//! EC, chattering and settling time; the article's qualitative claims judged on the numbers.
//!
//! `cargo run --release --example compare [-- --out DIR]` (default `target/compare/`):
//! prints the ranked tables and the verdicts; writes `results.json` and SVG plots, all or
//! nothing.

#[path = "../paper/output.rs"]
mod output;
mod plots;
mod runs;

use runs::{Row, Scenario};
use std::path::PathBuf;

fn main() {
    if let Err(e) = run() {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mut out = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/target/compare"));
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = PathBuf::from(args.next().ok_or("--out needs a directory")?),
            "-h" | "--help" => {
                println!("usage: compare [--out DIR]");
                return Ok(());
            }
            other => return Err(format!("unknown argument `{other}` (try --help)").into()),
        }
    }
    let started = std::time::Instant::now();
    let paper = runs::paper()?;
    let panda = runs::panda()?;
    let elapsed = started.elapsed().as_secs_f64();
    for (scenario, rows) in [
        (Scenario::Paper, &paper.rows),
        (Scenario::Panda, &panda.rows),
    ] {
        print!("{}", runs::table(scenario, rows));
    }
    let verdicts = runs::verdicts(&paper.rows);
    println!("\nThe article's qualitative claims (§5, §6), judged on the paper scenario's rows:");
    for v in &verdicts {
        println!("- {}: {}\n  {}", v.claim, v.verdict, v.evidence);
    }
    let runs = paper.rows.len() + panda.rows.len();
    println!("\n{runs} runs in {elapsed:.1} s (one thread)");
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "paper": paper.rows,
        "panda": panda.rows,
        "verdicts": verdicts,
    }))?;
    let svgs = plots::all(&paper, &panda)?;
    output::write_dir_atomically(
        &out,
        "results.json",
        &[],
        |dir| -> Result<(), output::OutputError> {
            output::write_file(dir, "results.json", json.as_bytes())?;
            for (name, svg) in &svgs {
                output::write_file(dir, name, svg.as_bytes())?;
            }
            Ok(())
        },
    )?;
    println!(
        "Wrote results.json and {} plots to {}",
        svgs.len(),
        out.display()
    );
    Ok(())
}

/// Rows of one scenario with the time series the plots need.
pub struct Runs {
    /// One row per composition.
    pub rows: Vec<Row>,
    /// (name, t, u joint 1, e2 joint 1) of the compositions the plots show.
    pub series: Vec<(String, Vec<[f64; 3]>)>,
}
