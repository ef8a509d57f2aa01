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

/// The `<rect>`s of `svg` filled with `fill` at `opacity`, as (x, y, width, height) pixels,
/// in drawing order.
fn rects(svg: &str, fill: &str, opacity: &str) -> Vec<[i64; 4]> {
    let attr = |tag: &str, name: &str| -> Option<String> {
        let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(tag[at..at + tag[at..].find('"')?].to_string())
    };
    svg.split("<rect")
        .skip(1)
        .map(|t| &t[..t.find('>').unwrap()])
        .filter(|t| {
            attr(t, "fill").as_deref() == Some(fill)
                && attr(t, "opacity").as_deref() == Some(opacity)
        })
        .map(|t| ["x", "y", "width", "height"].map(|a| attr(t, a).unwrap().parse().unwrap()))
        .collect()
}

/// Nearly equal, to `px` pixels.
fn near(a: i64, b: f64, px: f64) -> bool {
    (a as f64 - b).abs() <= px
}

/// A histogram's 30 bars tile the plot (x from 88 to 982 px: the 18 px margin and the 70 px
/// label area) and count the values in each: [0, 0, 0, 10] pads to [−0.5, 10.5], bins of
/// 11/30, so 0 falls in bin 1 and 10 in bin 28; bar heights are counts on an axis to
/// top + top/10 + 1 (4 for a tallest count of 3, 12 for 10).
#[test]
fn histogram_bars_count_the_values_of_each_bin() {
    let bars = |v: &[f64]| {
        let svg = plot::histogram("h", "x", v, 30).unwrap();
        let mut r = rects(&svg, "#E6194B", "1");
        assert_eq!(
            r.pop().map(|l| (l[2], l[3])),
            Some((16, 12)),
            "the legend's swatch"
        );
        r
    };
    let a = bars(&[0.0, 10.0, 0.0, 0.0]);
    assert_eq!(a.len(), 30);
    assert!(near(a[0][0], 88.0, 1.0), "{:?}", a[0]);
    assert!(near(a[29][0] + a[29][2], 982.0, 1.0), "{:?}", a[29]);
    assert!(
        a.windows(2)
            .all(|p| near(p[1][0], (p[0][0] + p[0][2]) as f64, 1.0))
    );
    assert!(a.iter().all(|r| near(r[2], 894.0 / 30.0, 1.0)));
    let tall: Vec<usize> = (0..30).filter(|&k| a[k][3] > 0).collect();
    assert_eq!(tall, [1, 28]);
    assert!(
        near(a[1][3], 3.0 * a[28][3] as f64, 2.0),
        "{:?} {:?}",
        a[1],
        a[28]
    );
    // Ten zeros and a ten: the count-10 bar fills 10/12 of the plot's height, the count-3
    // bar above 3/4 of it.
    let b = bars(&[[0.0; 10].as_slice(), &[10.0]].concat());
    assert!(near(b[1][3], 10.0 * b[28][3] as f64, 3.0));
    let ratio = a[1][3] as f64 / b[1][3] as f64;
    assert!((ratio - 0.75 / (10.0 / 12.0)).abs() < 0.01, "{ratio}");
}

/// Box k is centred at x = k on an axis from −0.5 to n − 0.5 (so at the centre of its nth
/// of the plot, 108 to 982 px: the 90 px label area), half a unit wide, and labelled once.
#[test]
fn boxes_are_centred_on_their_labels() {
    let stats: Vec<BoxStats> = (1..=3)
        .map(|j| BoxStats::of(format!("iae{j}"), &[1.0, 2.0 * f64::from(j), 3.0]).unwrap())
        .collect();
    let svg = plot::boxes("iae", "iae (rad·s)", &stats).unwrap();
    let boxes = rects(&svg, "#E6194B", "0.45");
    let unit = 874.0 / 3.0;
    assert_eq!(boxes.len(), 4, "three boxes and the legend's swatch");
    for (k, r) in boxes[..3].iter().enumerate() {
        assert!(
            near(
                2 * r[0] + r[2],
                2.0 * (108.0 + (k as f64 + 0.5) * unit),
                3.0
            ),
            "{r:?}"
        );
        assert!(near(r[2], unit / 2.0, 1.0), "{r:?}");
    }
    for j in 1..=3 {
        assert_eq!(
            svg.matches(&format!(">\niae{j}\n</text>")).count(),
            1,
            "iae{j}"
        );
    }
}
