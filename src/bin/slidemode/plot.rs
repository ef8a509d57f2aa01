//! SVG figures: line plots of time series and histograms of sweep metrics.
//!
//! A line series is reduced to the minimum and maximum of each of [`BUCKETS`] x-buckets
//! (in order), so a control input that switches every step is drawn as the band it fills.

use plotters::prelude::*;

/// x-buckets per line plot (about one per horizontal pixel).
pub const BUCKETS: usize = 900;

/// Figure size (px).
pub const SIZE: (u32, u32) = (1000, 600);

/// A figure that could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {title:?}: {message}")]
pub struct PlotError {
    /// The figure.
    pub title: String,
    /// The backend's message.
    pub message: String,
}

/// One labelled line.
pub struct Series {
    /// The legend entry.
    pub label: String,
    /// (x, y) in x order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series, decimated to min/max per bucket.
    pub fn new(label: String, points: Vec<(f64, f64)>) -> Self {
        Self {
            label,
            points: decimate(&points),
        }
    }
}

fn decimate(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if p.len() <= 2 * BUCKETS {
        return p.to_vec();
    }
    let per = p.len().div_ceil(BUCKETS);
    let mut out = Vec::with_capacity(2 * BUCKETS + 2);
    for chunk in p.chunks(per) {
        let (mut lo, mut hi) = (chunk[0], chunk[0]);
        for &q in chunk {
            if q.1 < lo.1 {
                lo = q;
            }
            if q.1 > hi.1 {
                hi = q;
            }
        }
        if lo.0 <= hi.0 {
            out.extend([lo, hi]);
        } else {
            out.extend([hi, lo]);
        }
    }
    out
}

fn err(title: &str) -> impl Fn(String) -> PlotError + '_ {
    move |message| PlotError {
        title: title.to_string(),
        message,
    }
}

/// The axis range of the finite `values`: padded each side by 5 % of the larger of their
/// span and their magnitude (so a constant series such as settling times all 0 gets a
/// readable axis), and above by `headroom` (at most 1) times the padded span, for a
/// legend. plotters' tick search never ends on an axis of infinite span, so the padding
/// is halved until the span is a finite f64; values that span more than f64::MAX
/// themselves cannot be drawn (an error).
fn range(values: impl Iterator<Item = f64>, headroom: f64) -> Result<(f64, f64), String> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let (lo, hi) = if lo.is_finite() {
        (lo, hi)
    } else {
        (-1.0, 1.0)
    };
    let span = hi - lo;
    let pad = (span * 0.05).max(0.05 * hi.abs().max(lo.abs()));
    let pad = if pad > 0.0 { pad } else { 1.0 };
    // Each term finite when the span is: the sum stays below f64::MAX for headroom <= 1.
    let (mut below, mut above) = (pad, pad + headroom * span + 2.0 * headroom * pad);
    // A finite span is reached by 1075 halvings at most (the padding is then 0).
    for _ in 0..1100 {
        let (a, b) = ((lo - below).max(-f64::MAX), (hi + above).min(f64::MAX));
        if (b - a).is_finite() {
            return Ok((a, b));
        }
        below /= 2.0;
        above /= 2.0;
    }
    Err(format!(
        "its values span {lo:e} to {hi:e}, more than an axis can"
    ))
}

/// A line plot with labelled axes and a legend, as SVG text.
pub fn lines(title: &str, x: &str, y: &str, series: &[Series]) -> Result<String, PlotError> {
    let e = err(title);
    let (x0, x1) = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        0.0,
    )
    .map_err(&e)?;
    let (y0, y1) = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        0.0,
    )
    .map_err(&e)?;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 26))
            .margin(18)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|x| e(x.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(x)
            .y_desc(y)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        for (k, s) in series.iter().enumerate() {
            let color = Palette99::pick(k).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    s.points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(|x| e(x.to_string()))?
                .label(s.label.clone())
                .legend(move |(a, b)| {
                    PathElement::new(vec![(a, b), (a + 24, b)], color.stroke_width(3))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|x| e(x.to_string()))?;
        root.present().map_err(|x| e(x.to_string()))?;
    }
    Ok(svg)
}

/// A histogram of `values` in `bins` bins, as SVG text.
pub fn histogram(title: &str, x: &str, values: &[f64], bins: usize) -> Result<String, PlotError> {
    let e = err(title);
    let (lo, hi) = range(values.iter().copied(), 0.0).map_err(&e)?;
    let w = (hi - lo) / bins as f64;
    let mut counts = vec![0u32; bins];
    for v in values.iter().filter(|v| v.is_finite()) {
        let k = (((v - lo) / w) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 26))
            .margin(18)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(lo..hi, 0u32..top + top / 10 + 1)
            .map_err(|x| e(x.to_string()))?;
        chart
            .configure_mesh()
            .x_desc(x)
            .y_desc("samples")
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        let color = Palette99::pick(0).to_rgba();
        chart
            .draw_series(counts.iter().enumerate().map(|(k, &c)| {
                let a = lo + k as f64 * w;
                Rectangle::new([(a, 0), (a + w, c)], color.filled())
            }))
            .map_err(|x| e(x.to_string()))?
            .label(format!("{} samples", values.len()))
            .legend(move |(a, b)| Rectangle::new([(a, b - 6), (a + 16, b + 6)], color.filled()));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        root.present().map_err(|x| e(x.to_string()))?;
    }
    Ok(svg)
}

/// One box of a box plot: a label and the summary of its values.
pub struct BoxStats {
    /// The box's label on the x axis.
    pub label: String,
    /// Smallest value.
    pub min: f64,
    /// 5th percentile (the lower whisker).
    pub p5: f64,
    /// 25th percentile (the box's bottom).
    pub q1: f64,
    /// Median (the bar).
    pub median: f64,
    /// 75th percentile (the box's top).
    pub q3: f64,
    /// 95th percentile (the upper whisker).
    pub p95: f64,
    /// Largest value.
    pub max: f64,
    /// Mean (a diamond).
    pub mean: f64,
}

impl BoxStats {
    /// The summary of `values` (finite ones; percentiles by nearest rank, as the merged
    /// summary's), or `None` when none is finite.
    pub fn of(label: String, values: &[f64]) -> Option<Self> {
        let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        let n = v.len();
        let pct = |p: f64| v[((p * n as f64).ceil() as usize).clamp(1, n) - 1];
        Some(Self {
            label,
            min: v[0],
            p5: pct(0.05),
            q1: pct(0.25),
            median: pct(0.5),
            q3: pct(0.75),
            p95: pct(0.95),
            max: v[n - 1],
            mean: v.iter().sum::<f64>() / n as f64,
        })
    }
}

/// Box plots side by side (one per [`BoxStats`]): box from the 25th to the 75th
/// percentile with a bar at the median, whiskers to the 5th and 95th, dots at the
/// minimum and maximum, a diamond at the mean; as SVG text.
pub fn boxes(title: &str, y: &str, stats: &[BoxStats]) -> Result<String, PlotError> {
    let e = err(title);
    let n = stats.len().max(1);
    // Headroom for the legend above the highest box.
    let (y0, y1) = range(stats.iter().flat_map(|b| [b.min, b.max]), 0.3).map_err(&e)?;
    let labels: Vec<String> = stats.iter().map(|b| b.label.clone()).collect();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|x| e(x.to_string()))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 26))
            .margin(18)
            .x_label_area_size(50)
            .y_label_area_size(90)
            .build_cartesian_2d(-0.5..n as f64 - 0.5, y0..y1)
            .map_err(|x| e(x.to_string()))?;
        let label_of = |x: &f64| {
            let k = x.round();
            if (x - k).abs() < 1e-6 && k >= 0.0 {
                labels.get(k as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(2 * n + 1)
            .x_label_formatter(&label_of)
            .x_desc("metric, joint")
            .y_desc(y)
            .label_style(("sans-serif", 16))
            .axis_desc_style(("sans-serif", 18))
            .draw()
            .map_err(|x| e(x.to_string()))?;
        let fill = Palette99::pick(0).to_rgba();
        let line = BLACK.stroke_width(2);
        let w = 0.25;
        chart
            .draw_series(stats.iter().enumerate().map(|(k, b)| {
                let x = k as f64;
                Rectangle::new([(x - w, b.q1), (x + w, b.q3)], fill.mix(0.45).filled())
            }))
            .map_err(|x| e(x.to_string()))?
            .label("p25 to p75, bar at the median")
            .legend(move |(a, b)| {
                Rectangle::new([(a, b - 6), (a + 16, b + 6)], fill.mix(0.45).filled())
            });
        chart
            .draw_series(stats.iter().enumerate().flat_map(|(k, b)| {
                let x = k as f64;
                [
                    PathElement::new(vec![(x - w, b.q1), (x + w, b.q1)], line),
                    PathElement::new(vec![(x - w, b.q3), (x + w, b.q3)], line),
                    PathElement::new(vec![(x - w, b.q1), (x - w, b.q3)], line),
                    PathElement::new(vec![(x + w, b.q1), (x + w, b.q3)], line),
                    PathElement::new(
                        vec![(x - w, b.median), (x + w, b.median)],
                        BLACK.stroke_width(4),
                    ),
                ]
            }))
            .map_err(|x| e(x.to_string()))?;
        chart
            .draw_series(stats.iter().enumerate().flat_map(|(k, b)| {
                let x = k as f64;
                [
                    PathElement::new(vec![(x, b.q1), (x, b.p5)], line),
                    PathElement::new(vec![(x, b.q3), (x, b.p95)], line),
                    PathElement::new(vec![(x - w / 2.0, b.p5), (x + w / 2.0, b.p5)], line),
                    PathElement::new(vec![(x - w / 2.0, b.p95), (x + w / 2.0, b.p95)], line),
                ]
            }))
            .map_err(|x| e(x.to_string()))?
            .label("whiskers: p5 and p95")
            .legend(move |(a, b)| PathElement::new(vec![(a, b), (a + 16, b)], line));
        let dot = RGBColor(200, 40, 40);
        chart
            .draw_series(stats.iter().enumerate().flat_map(|(k, b)| {
                let x = k as f64;
                [
                    Circle::new((x, b.min), 4, dot.filled()),
                    Circle::new((x, b.max), 4, dot.filled()),
                ]
            }))
            .map_err(|x| e(x.to_string()))?
            .label("minimum and maximum")
            .legend(move |(a, b)| Circle::new((a + 8, b), 4, dot.filled()));
        let mean = RGBColor(30, 120, 30);
        chart
            .draw_series(stats.iter().enumerate().map(|(k, b)| {
                let x = k as f64;
                let d = w / 3.0;
                let h = (y1 - y0) * 0.012;
                Polygon::new(
                    vec![
                        (x - d, b.mean),
                        (x, b.mean + h),
                        (x + d, b.mean),
                        (x, b.mean - h),
                    ],
                    mean.filled(),
                )
            }))
            .map_err(|x| e(x.to_string()))?
            .label("mean")
            .legend(move |(a, b)| {
                Polygon::new(
                    vec![(a + 2, b), (a + 8, b - 6), (a + 14, b), (a + 8, b + 6)],
                    mean.filled(),
                )
            });
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|x| e(x.to_string()))?;
        root.present().map_err(|x| e(x.to_string()))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::range;

    fn close(got: (f64, f64), want: (f64, f64)) -> bool {
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
        near(got.0, want.0) && near(got.1, want.1)
    }

    /// By hand: 5 % of the larger of the span and the magnitude each side, 1 for zeros;
    /// the headroom adds its fraction of the span and of twice the padding above;
    /// non-finite values are ignored, and no finite value at all is the axis of [−1, 1].
    #[test]
    fn the_axis_pads_five_percent_and_the_headroom_above() {
        let r = |v: &[f64], headroom| range(v.iter().copied(), headroom).unwrap();
        assert!(close(r(&[-1.0, 3.0], 0.0), (-1.2, 3.2)));
        assert!(close(
            r(&[3.0, f64::NAN, -1.0, f64::INFINITY], 0.0),
            (-1.2, 3.2)
        ));
        // Above: 0.2 + 0.3 · 4 + 0.6 · 0.2 = 1.52.
        assert!(close(r(&[-1.0, 3.0], 0.3), (-1.2, 4.52)));
        // The magnitude, 5.05, outweighs 5 % of the span, 0.05.
        assert!(close(r(&[100.0, 101.0], 0.0), (94.95, 106.05)));
        assert!(close(r(&[-4.0, -4.0], 0.0), (-4.2, -3.8)));
        assert!(close(r(&[0.0, 0.0], 0.0), (-1.0, 1.0)));
        assert!(close(r(&[], 0.0), (-1.1, 1.1)));
        assert!(close(r(&[f64::NAN], 0.5), (-1.1, 2.2)));
    }

    /// The span stays a finite f64: the padding is clamped at ±f64::MAX, and halved until
    /// the span fits (for ±MAX/2 it fits only unpadded).
    #[test]
    fn the_axis_span_stays_finite() {
        let m = f64::MAX;
        let r = |v: &[f64]| range(v.iter().copied(), 0.0);
        assert!(close(r(&[m]).unwrap(), (0.95 * m, m)));
        assert!(close(r(&[-m]).unwrap(), (-m, -0.95 * m)));
        assert_eq!(r(&[-m / 2.0, m / 2.0]), Ok((-m / 2.0, m / 2.0)));
        // [0, 0.96 MAX]: padding 0.048 MAX each side overflows, 0.024 MAX still does
        // (a span of 1.008 MAX), 0.012 MAX fits.
        assert!(close(r(&[0.0, 0.96 * m]).unwrap(), (-0.012 * m, 0.972 * m)));
        let e = r(&[-1e308, 1e308]).unwrap_err();
        assert!(e.contains("-1e308 to 1e308"), "{e}");
    }
}
