//! The simulation's inner loop does not allocate; a run allocates its recording's three
//! buffers up front, however many steps it takes (a counting global allocator,
//! `tests/alloc_counter`).

use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::{Integrator, SimConfig, Tolerances};
mod alloc_counter;

fn count<R>(f: impl FnOnce() -> R) -> (usize, R) {
    let mut out = None;
    let n = alloc_counter::allocations(|| out = Some(f()));
    (n, out.expect("f ran"))
}

#[test]
fn inner_loop_and_runs_do_not_allocate_per_step() {
    // The counter does see an allocation on this thread.
    assert_eq!(count(|| std::hint::black_box(vec![0.0f64; 16])).0, 1);
    let sc = PaperScenario::<f64>::paper();
    for method in PaperMethod::ALL {
        let cl = sc.closed_loop(method).unwrap();
        let y0 = cl.initial_state(sc.initial_state());
        // 1000 RK4 steps of the closed loop: zero allocations.
        let (n, y) = count(|| {
            let mut y = y0;
            for i in 0..1000 {
                y = cl.rk4_step(i as f64 * 1e-4, &y, 1e-4).unwrap();
            }
            y
        });
        assert_eq!(n, 0, "{method:?}: {n} allocations in 1000 RK4 steps");
        assert!(y.x.q.iter().all(|v| v.is_finite()));
        // Whole runs: the same three allocations (the recording) for 10× the steps.
        let tol = Tolerances {
            rtol: 1e-6,
            atol: 1e-9,
            initial_step: 1e-4,
            min_step: 1e-14,
            max_step: 1e-2,
        };
        for integrator in [
            Integrator::Rk4 { step: 1e-3 },
            Integrator::Rk4 { step: 1e-4 },
            Integrator::SampledData {
                period: 1e-3,
                substeps: 1,
            },
            Integrator::SampledData {
                period: 1e-4,
                substeps: 4,
            },
            Integrator::DormandPrince(tol),
        ] {
            if matches!(integrator, Integrator::DormandPrince(_)) && method == PaperMethod::Ref24 {
                continue; // sgn switching makes the adaptive step collapse (see STYLE.md)
            }
            // 10⁵ steps: a broken integrator fails fast instead of crawling at min_step.
            let cfg = SimConfig::new(2.0, 0.01, integrator)
                .unwrap()
                .with_step_limit(100_000)
                .unwrap();
            let (n, traj) = count(|| cl.simulate(sc.initial_state(), &cfg).unwrap());
            assert_eq!(traj.len(), 201);
            // The trajectory's three buffers (samples, signal names, signal values).
            assert_eq!(n, 3, "{method:?} {integrator:?}: {n} allocations");
        }
    }
}
