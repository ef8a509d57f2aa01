//! The paper's scenario runs in f32 and f64 and both agree.

use slidemode::metrics;
use slidemode::scenario::{PaperMethod, PaperScenario};
use slidemode::sim::SimConfig;

#[test]
fn f32_and_f64_run_the_paper_scenario_and_agree() {
    let sc64 = PaperScenario::<f64>::paper();
    let sc32 = PaperScenario::<f32>::paper();
    for method in PaperMethod::ALL {
        let t64 = sc64
            .closed_loop(method)
            .unwrap()
            .simulate(sc64.initial_state(), &SimConfig::rk4(20.0, 1e-3).unwrap());
        let t32 = sc32
            .closed_loop(method)
            .unwrap()
            .simulate(sc32.initial_state(), &SimConfig::rk4(20.0, 1e-3).unwrap());
        let (t64, t32) = (t64.unwrap(), t32.unwrap());
        assert_eq!(t64.len(), 20_001);
        assert_eq!(t32.len(), 20_001);
        let m64 = metrics::compute(&t64, &sc64.metrics_config().unwrap());
        let m32 = metrics::compute(&t32, &sc32.metrics_config().unwrap());
        for i in 0..2 {
            // Both track: the final error is inside the settling band.
            assert!(
                m64.settling_time(i).is_some(),
                "{method:?} joint {i} f64 did not settle"
            );
            assert!(
                m32.settling_time(i).is_some(),
                "{method:?} joint {i} f32 did not settle"
            );
            let rel = |a: f64, b: f32| (a - b as f64).abs() / a.abs().max(1e-12);
            assert!(
                rel(m64.ise[i], m32.ise[i]) < 1e-3,
                "{method:?} ISE {} vs {}",
                m64.ise[i],
                m32.ise[i]
            );
            assert!(
                rel(m64.iae[i], m32.iae[i]) < 1e-3,
                "{method:?} IAE {} vs {}",
                m64.iae[i],
                m32.iae[i]
            );
        }
        let (g64, g32) = (
            t64.last_signal("K").unwrap()[0],
            t32.last_signal("K").unwrap()[0],
        );
        assert!(
            (g64 - g32 as f64).abs() < 1e-2 * g64.max(1.0),
            "{method:?} K̂ {g64} vs {g32}"
        );
    }
}

#[test]
fn proposed_gain_converges_near_the_articles_value() {
    // The article reports K̂1 → 4.5 (Fig. 6); this checks our run ends near a constant.
    let sc = PaperScenario::<f64>::paper();
    let traj = sc
        .closed_loop(PaperMethod::Proposed)
        .unwrap()
        .simulate(sc.initial_state(), &SimConfig::rk4(20.0, 1e-3).unwrap())
        .unwrap();
    let k = |t: f64| traj.signal_at("K", (t * 1000.0) as usize).unwrap()[0];
    assert!(
        (k(20.0) - k(15.0)).abs() < 0.05,
        "K̂1 still moving: {} → {}",
        k(15.0),
        k(20.0)
    );
    assert!(k(20.0) > 3.0 && k(20.0) < 6.0, "K̂1(20) = {}", k(20.0));
}

/// The rows' labels as the article prints them, and their file-name keys.
#[test]
fn row_labels_as_printed() {
    assert_eq!(
        PaperMethod::ALL.map(PaperMethod::label),
        [
            "Proposed method",
            "The method in [23]",
            "The method in [24]",
            "The method in [24] using tanh-function"
        ]
    );
    let keys = PaperMethod::ALL.map(PaperMethod::key);
    for (i, k) in keys.iter().enumerate() {
        assert!(
            k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
            "{k}"
        );
        assert!(!keys[..i].contains(k), "{k} twice");
    }
}
