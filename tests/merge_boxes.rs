//! The command's figures (`plot.rs`): the merge's box plots (the summary behind each box,
//! `BoxStats::of`, nearest-rank percentiles as the merged summary's, and a figure that
//! draws it), a line series' decimation, and axes of extreme values.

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

/// A series of up to 2·BUCKETS points is drawn as given; a longer one keeps, per bucket of
/// ⌈n / BUCKETS⌉ points, its lowest and highest point in x order: the band a switching
/// signal fills, with every extreme.
#[test]
fn a_long_series_is_reduced_to_each_buckets_extremes() {
    let flat: Vec<(f64, f64)> = (0..2 * plot::BUCKETS).map(|i| (i as f64, 1.0)).collect();
    assert_eq!(plot::Series::new("s".into(), flat.clone()).points, flat);
    // n = 9000: buckets of 10 points, a saw whose low is at k = 3 and high at k = 7.
    let n = 10 * plot::BUCKETS;
    let saw = |i: usize| match i % 10 {
        3 => -1.0 - (i / 10) as f64,
        7 => 1.0 + (i / 10) as f64,
        _ => 0.0,
    };
    let points: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, saw(i))).collect();
    let got = plot::Series::new("s".into(), points).points;
    let want: Vec<(f64, f64)> = (0..plot::BUCKETS)
        .flat_map(|b| [10 * b + 3, 10 * b + 7])
        .map(|i| (i as f64, saw(i)))
        .collect();
    assert_eq!(got, want);
    // Of equal extremes the first is kept: a flat bucket gives its first point twice.
    let flat: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, 1.0)).collect();
    let got = plot::Series::new("s".into(), flat).points;
    assert!(
        got.chunks(2)
            .enumerate()
            .all(|(b, p)| p == [((10 * b) as f64, 1.0); 2])
    );
    // Falling within a bucket: the high point comes first, as in x.
    let fall: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, -saw(i))).collect();
    let got = plot::Series::new("s".into(), fall).points;
    assert!(got.chunks(2).all(|p| p[0].0 < p[1].0 && p[0].1 > p[1].1));
}
