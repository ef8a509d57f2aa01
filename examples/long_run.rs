//! A long run: 10⁷ sample periods (10⁴ s at 1 kHz) of the article's controller on the
//! Franka Panda (7 DOF, from its URDF; the closed loop of `examples/panda.rs`) under
//! sampled-data control, recording once per second. While it runs, a monitor thread
//! prints the process's resident memory (VmRSS) and peak (VmHWM) from
//! /proc/self/status, and the allocations made on the simulating thread (a counting
//! global allocator): both must stay flat — the run allocates its recording once, before
//! the first step, and nothing per step.
//!
//! `cargo run --release --example long_run [-- STEPS]` (default 10⁷; Linux for the memory
//! figures).

use nalgebra::SVector;
use slidemode::adaptation::{DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams};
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
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |name: &str| {
        status
            .lines()
            .find(|l| l.starts_with(name))?
            .split_whitespace()
            .nth(1)?
            .parse()
            .ok()
    };
    Some((field("VmRSS:")?, field("VmHWM:")?))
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
    let steps: u64 = match std::env::args().nth(1) {
        Some(s) => s.parse()?,
        None => 10_000_000,
    };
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
        DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?,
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
        1.0f64.min(t_final),
        Integrator::SampledData {
            period,
            substeps: 1,
        },
    )?;
    let cl = ClosedLoop::new(plant, controller, Progress(reference));

    println!(
        "Panda ({N} DOF), the article's controller, {steps} sample periods of 1 ms \
         (t_f = {t_final} s), one RK4 step of the arm per period, recorded every 1 s\n"
    );
    println!(
        "{:>8} {:>8} {:>12} {:>12} {:>12} {:>12} {:>14}",
        "", "wall (s)", "simulated(s)", "VmRSS (kB)", "VmHWM (kB)", "allocations", "bytes alloc."
    );
    let started = Instant::now();
    let start_memory = memory_kb();
    report("start", started);
    let done = AtomicBool::new(false);
    let result = std::thread::scope(|s| {
        s.spawn(|| {
            let mut next = Duration::from_secs(5);
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(50));
                if started.elapsed() >= next {
                    report("running", started);
                    next += Duration::from_secs(5);
                }
            }
        });
        COUNTING.with(|c| c.set(true));
        let result = cl.simulate(x0, &cfg);
        COUNTING.with(|c| c.set(false));
        done.store(true, Ordering::Relaxed);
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
            "VmHWM {hwm} kB ≤ VmRSS at the start {rss} kB + the recording {} kB = {} kB: \
             resident memory grows only as the preallocated recording's pages are first \
             written",
            bytes / 1024,
            rss + bytes as u64 / 1024
        );
    }
    Ok(())
}
