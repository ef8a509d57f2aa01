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

/// An axis needs a finite span: values up to ±f64::MAX are drawn (the padding shrinks to
/// fit), values spanning more than f64::MAX are a typed error. Before, the padded range
/// overflowed to ±∞ and plotters' tick search never returned: `merge` hung on a sample
/// whose metric was above 8.6e307.
#[test]
fn figures_of_extreme_values_are_drawn_or_refused_not_hung() {
    let m = f64::MAX;
    let line = |v: &[f64]| {
        let points = v.iter().map(|&y| (y, y)).collect();
        plot::lines("l", "x", "y", &[plot::Series::new("s".into(), points)])
    };
    for v in [
        vec![m],
        vec![0.0, m],
        vec![-m],
        vec![-m / 2.0, m / 2.0],
        vec![1e308],
    ] {
        assert!(plot::histogram("h", "x", &v, 30).is_ok(), "{v:?}");
        let b = BoxStats::of("a1".into(), &v).unwrap();
        assert!(plot::boxes("b", "y", &[b]).is_ok(), "{v:?}");
        assert!(line(&v).is_ok(), "{v:?}");
    }
    let wide = [-1e308, 1e308];
    let errors = [
        plot::histogram("wide", "x", &wide, 30).unwrap_err(),
        plot::boxes("wide", "y", &[BoxStats::of("a1".into(), &wide).unwrap()]).unwrap_err(),
        plot::lines(
            "wide",
            "x",
            "y",
            &[plot::Series::new(
                "s".into(),
                vec![(0.0, -1e308), (1.0, 1e308)],
            )],
        )
        .unwrap_err(),
    ];
    for e in errors {
        assert_eq!(e.title, "wide");
        assert!(e.message.contains("-1e308 to 1e308"), "{e}");
    }
}
