//! A long run: 10⁷ sample periods (10⁴ s at 1 kHz) of the article's controller on the
//! Franka Panda (7 DOF, from its URDF; the closed loop of `examples/panda.rs`) under
//! sampled-data control, recording every 10 s. While it runs, a monitor thread
//! prints the process's resident memory (VmRSS) and peak (VmHWM) from
//! /proc/self/status, and the allocations made on the simulating thread (a counting
//! global allocator): both must stay flat — the run allocates its recording once, before
//! the first step, and nothing per step.
//!
//! `cargo run --release --example long_run [-- [--project K_MAX] [STEPS]]` (default 10⁷
//! steps; `--project` keeps Eq. 17's gain in [0, K_MAX]; Linux for the memory figures).

use nalgebra::SVector;
use slidemode::adaptation::{
    AdaptationLaw, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, Projection, ProjectionParams,
};
use slidemode::controller::SlidingModeController;
use slidemode::dynamics::{SerialChain, load_urdf_file};
use slidemode::laws::{ModifiedReachingLaw, ModifiedReachingLawParams, Switching};
use slidemode::observers::DisturbanceObserver;
use slidemode::plants::{ModelUncertainty, PerturbedPlant, SinusoidalDisturbance};
use slidemode::reference::{Reference, SinusoidalTrajectory};
use slidemode::sim::{ClosedLoop, Integrator, SimConfig};
use slidemode::state::{DesiredState, JointState};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::error::Error;
use std::sync::Barrier;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// Counts allocations (and their bytes) made on the thread that set `COUNTING`.
struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static BYTES: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
            BYTES.fetch_add(layout.size(), Ordering::Relaxed);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
            BYTES.fetch_add(new_size, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The simulated time reached, for the monitor (the reference is evaluated every stage).
static SIMULATED: AtomicU64 = AtomicU64::new(0);

/// The reference, reporting the time it is asked for.
struct Progress<R>(R);

impl<R: Reference<f64, N>, const N: usize> Reference<f64, N> for Progress<R> {
    fn desired(&self, t: f64) -> DesiredState<f64, N> {
        SIMULATED.store(t.to_bits(), Ordering::Relaxed);
        self.0.desired(t)
    }
}

/// (VmRSS, VmHWM) in kB, from /proc/self/status (`None` off Linux).
fn memory_kb() -> Option<(u64, u64)> {
    Some((status_kb("VmRSS:")?, status_kb("VmHWM:")?))
}

/// One `kB` field of /proc/self/status (`None` off Linux).
fn status_kb(name: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find(|l| l.starts_with(name))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// (RssAnon, RssFile) in kB.
fn split_kb() -> Option<(u64, u64)> {
    Some((status_kb("RssAnon:")?, status_kb("RssFile:")?))
}

fn report(label: &str, started: Instant) {
    let t = f64::from_bits(SIMULATED.load(Ordering::Relaxed));
    let (rss, hwm) = memory_kb().unwrap_or((0, 0));
    println!(
        "{label:>8} {:>8.1} {:>12.0} {:>12} {:>12} {:>12} {:>14}",
        started.elapsed().as_secs_f64(),
        t,
        rss,
        hwm,
        ALLOCATIONS.load(Ordering::Relaxed),
        BYTES.load(Ordering::Relaxed)
    );
}

const N: usize = 7;

fn main() -> Result<(), Box<dyn Error>> {
    let (mut steps, mut project) = (10_000_000u64, None);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--project" => project = Some(args.next().ok_or("--project needs K_MAX")?.parse()?),
            n => steps = n.parse()?,
        }
    }
    let eq17 = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?;
    match project {
        None => run(eq17, steps),
        Some(k_max) => run(
            Projection::new(ProjectionParams {
                k_min: 0.0,
                k_max,
                inner: eq17,
            })?,
            steps,
        ),
    }
}

/// The run with the adaptation `adaptation` in place of Eq. (17).
fn run<A: AdaptationLaw<f64, N> + Copy>(adaptation: A, steps: u64) -> Result<(), Box<dyn Error>> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda_arm7.urdf");
    let nominal = SerialChain::<f64, N>::from_description(&load_urdf_file(path)?)?;

    // The closed loop of examples/panda.rs: −20 % model error, a disturbance of 2 N·m at
    // the base falling to 0.2 N·m at the wrist, the article's controller with its §5 gains,
    // a periodic motion about the middle of each joint's range.
    let amplitude = SVector::<f64, N>::from_fn(|i, _| 2.0 * 0.1f64.powf(i as f64 / 6.0));
    let disturbance = SinusoidalDisturbance::new(
        amplitude,
        SVector::repeat(std::f64::consts::PI),
        SVector::from_fn(|i, _| 0.5 * i as f64),
    )?;
    let plant = PerturbedPlant::new(nominal, ModelUncertainty::uniform(-0.2)?, disturbance);
    let law = ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::tanh(70.0)?))?;
    let controller = SlidingModeController::new(
        nominal,
        slidemode::surfaces::LinearSurface::uniform(3.0)?,
        law,
        adaptation,
        DisturbanceObserver::uniform(40.0)?,
    );
    let (lower, upper) = nominal.position_limits();
    let reference = SinusoidalTrajectory {
        center: SVector::from_fn(|i, _| 0.5 * (lower[i] + upper[i])),
        amplitude: SVector::from_fn(|i, _| 0.3f64.min(0.1 * (upper[i] - lower[i]))),
        omega: SVector::from_fn(|i, _| 0.6 + 0.1 * i as f64),
        phase: SVector::zeros(),
    };
    let x0 = JointState::new(
        reference.desired(0.0).q + SVector::repeat(0.1),
        SVector::zeros(),
    );
    let period = 1e-3;
    let t_final = steps as f64 * period;
    let cfg = SimConfig::new(
        t_final,
        10.0f64.min(t_final),
        Integrator::SampledData {
            period,
            substeps: 1,
        },
    )?;
    let cl = ClosedLoop::new(plant, controller, Progress(reference));

    println!(
        "Panda ({N} DOF), the article's controller, {steps} sample periods of 1 ms \
         (t_f = {t_final} s), one RK4 step of the arm per period, recorded every 10 s\n"
    );
    println!(
        "{:>8} {:>8} {:>12} {:>12} {:>12} {:>12} {:>14}",
        "", "wall (s)", "simulated(s)", "VmRSS (kB)", "VmHWM (kB)", "allocations", "bytes alloc."
    );
    let started = Instant::now();
    let done = AtomicBool::new(false);
    // The monitor reports the starting memory once it runs (its own stack and buffers
    // included), then the simulation starts.
    let ready = Barrier::new(2);
    let mut start_memory = None;
    let mut start_split = None;
    let result = std::thread::scope(|s| {
        let monitor = s.spawn(|| {
            report("start", started);
            let start = (memory_kb(), split_kb());
            ready.wait();
            let mut next = Duration::from_secs(5);
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(50));
                if started.elapsed() >= next {
                    report("running", started);
                    next += Duration::from_secs(5);
                }
            }
            start
        });
        ready.wait();
        COUNTING.with(|c| c.set(true));
        let result = cl.simulate(x0, &cfg);
        COUNTING.with(|c| c.set(false));
        done.store(true, Ordering::Relaxed);
        if let Ok((memory, split)) = monitor.join() {
            (start_memory, start_split) = (memory, split);
        }
        result
    });
    report("end", started);
    let elapsed = started.elapsed();
    let traj = result?;
    let last = traj.last().ok_or("empty trajectory")?;
    let k = traj.last_signal("K").map_or(f64::NAN, |k| k[0]);
    println!(
        "\n{steps} steps in {:.1} s ({:.2} µs per sample period), {} samples recorded",
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e6 / steps as f64,
        traj.len()
    );
    println!(
        "at t_f: max |e1| = {:.2e} rad, K̂1 = {k:.4}",
        last.e1().abs().max()
    );
    let bytes = BYTES.load(Ordering::Relaxed);
    println!(
        "allocations on the simulating thread: {} ({bytes} bytes) — the recording's buffers, \
         made before the first step",
        ALLOCATIONS.load(Ordering::Relaxed),
    );
    if let (Some((rss, _)), Some((_, hwm))) = (start_memory, memory_kb()) {
        println!(
            "peak resident memory VmHWM {hwm} kB = {rss} kB at the start + {} kB; the \
             recording, allocated before the first step, is {} kB (its pages become \
             resident as it fills)",
            hwm.saturating_sub(rss),
            bytes / 1024,
        );
    }
    if let (Some((anon0, file0)), Some((anon, file))) = (start_split, split_kb()) {
        println!(
            "resident now: anonymous (heap, stacks) {anon} kB (+{} since the start), \
             file-backed (the program's code) {file} kB (+{})",
            anon.saturating_sub(anon0),
            file.saturating_sub(file0)
        );
    }
    Ok(())
}
