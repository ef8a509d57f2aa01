//! Calls one rigid-body algorithm K times at a fixed state, for counting instructions
//! per call with callgrind (docs/dynamics.md, *Performance*):
//!
//! ```text
//! cargo build --release --example dynamics_calls
//! valgrind --tool=callgrind target/release/examples/dynamics_calls ur5 crba 2000
//! valgrind --tool=callgrind target/release/examples/dynamics_calls ur5 crba 0
//! ```
//!
//! (instructions per call = difference of the two totals / 2000). Arms: `ur5`, `panda`;
//! algorithms: `crba`, `fk`, `jacobian`, `rnea`, `rnea_derivatives`, `aba_derivatives`;
//! a fourth argument `rt` selects the run-time path. The state is the one of
//! `benches/versus_pinocchio.rs`.

#[path = "../tests/dynamics_support/mod.rs"]
mod dynamics_support;

use nalgebra::SVector;
use slidemode::dynamics::{
    ChainDescription, DynamicChain, JacobianFrame, SerialChain, aba_derivatives, crba,
    forward_kinematics, joint_jacobian, load_urdf_file, rnea, rnea_derivatives,
};
use std::hint::black_box;
use std::process::ExitCode;

/// The sum of one entry of each call's result (so that no call is optimised away), or
/// `None` for an unknown algorithm.
fn run<const N: usize>(desc: &ChainDescription, alg: &str, calls: usize, rt: bool) -> Option<f64> {
    let c = SerialChain::<f64, N>::from_description(desc).ok()?;
    let dc = DynamicChain::from_description(desc).ok()?;
    let mut ws = dc.workspace();
    let (q, v, a) = dynamics_support::linspace_state::<N>();
    let (qs, vs, as_) = (q.as_slice(), v.as_slice(), a.as_slice());
    let bb = black_box::<&SVector<f64, N>>;
    let bs = black_box::<&[f64]>;
    let mut call: Box<dyn FnMut() -> f64> = match (alg, rt) {
        ("crba", false) => Box::new(|| crba(black_box(&c), bb(&q))[0]),
        ("crba", true) => Box::new(|| dc.crba(&mut ws, bs(qs)).map_or(f64::NAN, |m| m[0])),
        ("fk", false) => {
            Box::new(|| forward_kinematics(black_box(&c), bb(&q))[N - 1].translation[0])
        }
        ("fk", true) => Box::new(|| {
            dc.forward_kinematics(&mut ws, bs(qs))
                .map_or(f64::NAN, |o| o[N - 1].translation[0])
        }),
        ("jacobian", false) => Box::new(|| {
            joint_jacobian(black_box(&c), bb(&q), N - 1, JacobianFrame::Local)
                .map_or(f64::NAN, |j| j[0])
        }),
        ("jacobian", true) => Box::new(|| {
            dc.joint_jacobian(&mut ws, bs(qs), N - 1, JacobianFrame::Local)
                .map_or(f64::NAN, |j| j[0])
        }),
        ("rnea", false) => Box::new(|| rnea(black_box(&c), bb(&q), bb(&v), bb(&a))[0]),
        ("rnea", true) => Box::new(|| {
            dc.rnea(&mut ws, bs(qs), bs(vs), bs(as_))
                .map_or(f64::NAN, |t| t[0])
        }),
        ("rnea_derivatives", false) => {
            Box::new(|| rnea_derivatives(black_box(&c), bb(&q), bb(&v), bb(&a)).0[0])
        }
        ("rnea_derivatives", true) => Box::new(|| {
            dc.rnea_derivatives(&mut ws, bs(qs), bs(vs), bs(as_))
                .map_or(f64::NAN, |d| d.0[0])
        }),
        ("aba_derivatives", false) => Box::new(|| {
            aba_derivatives(black_box(&c), bb(&q), bb(&v), bb(&a)).map_or(f64::NAN, |d| d.0[0])
        }),
        ("aba_derivatives", true) => Box::new(|| {
            dc.aba_derivatives(&mut ws, bs(qs), bs(vs), bs(as_))
                .map_or(f64::NAN, |d| d.0[0])
        }),
        _ => return None,
    };
    Some((0..calls).map(|_| call()).sum())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let (Some(arm), Some(alg), Some(calls)) = (
        args.get(1),
        args.get(2),
        args.get(3).and_then(|k| k.parse::<usize>().ok()),
    ) else {
        eprintln!("usage: dynamics_calls ur5|panda ALGORITHM CALLS [rt]");
        return ExitCode::FAILURE;
    };
    let rt = args.get(4).is_some_and(|a| a == "rt");
    let sum = match arm.as_str() {
        "ur5" => run::<6>(
            &dynamics_support::load::<6>("ur5").description,
            alg,
            calls,
            rt,
        ),
        "panda" => load_urdf_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/robots/panda_arm7.urdf"
        ))
        .ok()
        .and_then(|d| run::<7>(&d, alg, calls, rt)),
        _ => None,
    };
    match sum {
        Some(s) => {
            println!("{s}");
            ExitCode::SUCCESS
        }
        None => {
            eprintln!("unknown arm or algorithm: {arm} {alg}");
            ExitCode::FAILURE
        }
    }
}
