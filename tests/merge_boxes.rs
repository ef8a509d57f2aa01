//! The merge's box plots: the summary behind each box (`BoxStats::of`, nearest-rank
//! percentiles as the merged summary's) and a figure that draws it.

#[allow(dead_code)]
#[path = "../src/bin/slidemode/plot.rs"]
mod plot;

use plot::BoxStats;

/// Values 1..=20 in a shuffled order, a NaN and an infinity (dropped): nearest rank
/// ⌈p·20⌉ gives p5 = 1, p25 = 5, p50 = 10, p75 = 15, p95 = 19; mean 10.5.
#[test]
fn box_stats_are_nearest_rank_percentiles_of_the_finite_values() {
    let mut v: Vec<f64> = (1..=20).map(f64::from).rev().collect();
    v.swap(3, 17);
    v.push(f64::NAN);
    v.push(f64::INFINITY);
    let b = BoxStats::of("ise1".into(), &v).unwrap();
    assert_eq!(
        (b.min, b.p5, b.q1, b.median, b.q3, b.p95, b.max),
        (1.0, 1.0, 5.0, 10.0, 15.0, 19.0, 20.0)
    );
    assert_eq!(b.mean, 10.5);
    assert!(BoxStats::of("x".into(), &[f64::NAN]).is_none());
}

#[test]
fn the_figure_labels_each_box_and_its_axis() {
    let boxes: Vec<BoxStats> = ["ise1", "ise2"]
        .iter()
        .enumerate()
        .map(|(k, n)| {
            let v: Vec<f64> = (0..50).map(|i| (k + 1) as f64 * f64::from(i)).collect();
            BoxStats::of(n.to_string(), &v).unwrap()
        })
        .collect();
    let svg = plot::boxes("ise per joint over 50 samples", "ise (rad²·s)", &boxes).unwrap();
    for text in [
        "ise1",
        "ise2",
        "ise (rad²·s)",
        "metric, joint",
        "whiskers: p5 and p95",
        "minimum and maximum",
        "mean",
    ] {
        assert!(svg.contains(text), "{text}");
    }
    // A constant metric (all settling times 0) still gets a non-degenerate axis.
    let zero = BoxStats::of("st1".into(), &[0.0; 10]).unwrap();
    let svg = plot::boxes("st", "st (s)", &[zero]).unwrap();
    assert!(
        svg.contains("0.5\n") || svg.contains("0.4\n"),
        "axis ticks away from 0"
    );
}
