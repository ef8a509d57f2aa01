//! Our rigid-body algorithms timed exactly as `scripts/pinocchio-bench/bench.cpp` times
//! Pinocchio's, so that the two can run side by side on one machine
//! (`scripts/pinocchio-bench/run.sh` alternates them and prints the ratios):
//! the thread's CPU time per call in the fastest of 101 batches of 2000 calls after a warm-up
//! of 20 000 calls, at the state q = linspace(−2, 2.5), q̇ = linspace(0.7, −0.9),
//! q̈ (or τ) = linspace(−0.5, 0.8) of the C++ harness.
//!
//! `cargo bench --bench versus_pinocchio` prints `arm<TAB>algorithm<TAB>ns` for the
//! fixed path (`two_link`, `ur5`, `panda`) and the run-time path (`rt_…`).

#[path = "../tests/dynamics_support/mod.rs"]
mod dynamics_support;

use slidemode::dynamics::{
    ChainDescription, DynamicChain, JacobianFrame, SerialChain, aba, aba_derivatives,
    coriolis_matrix, crba, forward_kinematics, generalized_gravity, inverse_mass_matrix,
    joint_jacobian, load_urdf_file, nonlinear_effects, rnea, rnea_derivatives,
};
use slidemode::plants::TwoLinkParams;
use std::hint::black_box;

#[cfg(unix)]
fn thread_ns() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec to write into.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 * 1e9 + t.tv_nsec as f64
}

#[cfg(not(unix))]
fn thread_ns() -> f64 {
    use std::sync::OnceLock;
    static START: OnceLock<std::time::Instant> = OnceLock::new();
    START
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_nanos() as f64
}

/// The per-call time of the fastest batch, as `fastest_ns` in bench.cpp.
fn fastest_ns<R>(mut f: impl FnMut() -> R) -> f64 {
    const BATCH: usize = 2000;
    const BATCHES: usize = 101;
    for _ in 0..BATCH * 10 {
        black_box(f());
    }
    let per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let t0 = thread_ns();
            for _ in 0..BATCH {
                black_box(f());
            }
            (thread_ns() - t0) / BATCH as f64
        })
        .collect();
    // The fastest batch: the machine's noise (other tenants, interrupts) only adds time.
    per_call.into_iter().fold(f64::INFINITY, f64::min)
}

/// The command line's filters (arguments other than cargo's `--bench`): an algorithm runs
/// when `arm/algorithm` contains one of them, or when there are none.
fn selected(arm: &str, algorithm: &str) -> bool {
    let name = format!("{arm}/{algorithm}");
    let mut filters = std::env::args().skip(1).filter(|a| !a.starts_with("--"));
    let mut any = false;
    let hit = filters.any(|f| {
        any = true;
        name.contains(&f)
    });
    hit || !any
}

fn report<R>(arm: &str, algorithm: &str, f: impl FnMut() -> R) {
    if selected(arm, algorithm) {
        println!("{arm}\t{algorithm}\t{:.1}", fastest_ns(f));
    }
}

fn fixed<const N: usize>(arm: &str, desc: &ChainDescription) {
    let chain = SerialChain::<f64, N>::from_description(desc).unwrap();
    let (q, v, a) = dynamics_support::linspace_state::<N>();
    // Fresh opaque inputs on every call, so nothing is hoisted out of the timing loop.
    let c = || black_box(&chain);
    let (q, v, a) = (|| black_box(&q), || black_box(&v), || black_box(&a));
    // Each call's first entry is read, as the C++ harness reads one entry of Pinocchio's
    // `Data` (not a copy of the whole result).
    report(arm, "rnea", || rnea(c(), q(), v(), a())[0]);
    report(arm, "crba", || crba(c(), q())[0]);
    report(arm, "aba", || aba(c(), q(), v(), a()).unwrap()[0]);
    report(arm, "coriolis", || coriolis_matrix(c(), q(), v())[0]);
    report(arm, "nle", || nonlinear_effects(c(), q(), v())[0]);
    report(arm, "gravity", || generalized_gravity(c(), q())[0]);
    report(arm, "minv", || inverse_mass_matrix(c(), q()).unwrap()[0]);
    report(arm, "fk", || {
        forward_kinematics(c(), q())[N - 1].translation[0]
    });
    report(arm, "jacobian", || {
        joint_jacobian(c(), q(), N - 1, JacobianFrame::Local).unwrap()[0]
    });
    report(arm, "rnea_derivatives", || {
        rnea_derivatives(c(), q(), v(), a()).0[0]
    });
    report(arm, "aba_derivatives", || {
        aba_derivatives(c(), q(), v(), a()).unwrap().0[0]
    });
}

fn run_time<const N: usize>(arm: &str, desc: &ChainDescription) {
    let chain = DynamicChain::from_description(desc).unwrap();
    let mut ws = chain.workspace();
    let (q, v, a) = dynamics_support::linspace_state::<N>();
    let (q, v, a) = (q.as_slice(), v.as_slice(), a.as_slice());
    let w = &mut ws;
    let c = &chain;
    report(arm, "rnea", || {
        c.rnea(w, black_box(q), black_box(v), black_box(a)).unwrap()[0]
    });
    report(arm, "crba", || c.crba(w, black_box(q)).unwrap()[0]);
    report(arm, "aba", || {
        c.aba(w, black_box(q), black_box(v), black_box(a)).unwrap()[0]
    });
    report(arm, "coriolis", || {
        c.coriolis_matrix(w, black_box(q), black_box(v)).unwrap()[0]
    });
    report(arm, "nle", || {
        c.nonlinear_effects(w, black_box(q), black_box(v)).unwrap()[0]
    });
    report(arm, "gravity", || {
        c.generalized_gravity(w, black_box(q)).unwrap()[0]
    });
    report(arm, "minv", || {
        c.inverse_mass_matrix(w, black_box(q)).unwrap()[0]
    });
    report(arm, "fk", || {
        c.forward_kinematics(w, black_box(q)).unwrap()[0]
    });
    report(arm, "jacobian", || {
        c.joint_jacobian(w, black_box(q), N - 1, JacobianFrame::Local)
            .unwrap()[0]
    });
    report(arm, "rnea_derivatives", || {
        c.rnea_derivatives(w, black_box(q), black_box(v), black_box(a))
            .unwrap()
            .0[0]
    });
    report(arm, "aba_derivatives", || {
        c.aba_derivatives(w, black_box(q), black_box(v), black_box(a))
            .unwrap()
            .0[0]
    });
}

fn main() {
    let two_link = slidemode::dynamics::two_link_description(&TwoLinkParams::<f64>::paper());
    let ur5 = dynamics_support::load::<6>("ur5").description;
    let panda = load_urdf_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/robots/panda_arm7.urdf"
    ))
    .unwrap();
    fixed::<2>("two_link", &two_link);
    fixed::<6>("ur5", &ur5);
    fixed::<7>("panda", &panda);
    run_time::<2>("rt_two_link", &two_link);
    run_time::<6>("rt_ur5", &ur5);
    run_time::<7>("rt_panda", &panda);
}
