//! The example's figures as SVG text: the saturation runs with and without projection, the
//! tracking error under each effect, and the realistic combination's torque.

use crate::Row;
use plotters::coord::Shift;
use plotters::prelude::*;

type Error = Box<dyn std::error::Error>;

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn err(e: impl std::fmt::Display) -> Error {
    e.to_string().into()
}

/// Every figure: (file name, SVG text).
pub fn all(rows: &[Row]) -> Result<Vec<(String, String)>, Error> {
    let find = |label: &str| {
        rows.iter()
            .find(|r| r.label == label)
            .ok_or_else(|| format!("no row {label:?}"))
    };
    let saturation = [
        "saturation 45 N·m",
        "saturation 45 N·m, projected K̂",
        "saturation 40 N·m",
        "saturation 40 N·m, projected K̂",
    ]
    .map(find);
    let effects = [
        "ideal (the article's setting)",
        "dead zone 2 N·m",
        "rate limit 2000 N·m/s, T_a 1 ms",
        "noise σ 1e-4 rad, 1e-2 rad/s",
        "encoder 2^16 counts, q̇ at 1 kHz",
        "delay 2 ms (4-stage lag chain)",
        "sample-and-hold 1 kHz",
        "combination, 1 kHz, projected K̂",
    ]
    .map(find);
    let saturation: Vec<Curve> = saturation
        .into_iter()
        .map(|r| r.map(Curve::of))
        .collect::<Result<_, _>>()?;
    let effects: Vec<Curve> = effects
        .into_iter()
        .map(|r| r.map(|r| Curve::of(r).envelope(0.1)))
        .collect::<Result<_, _>>()?;
    let combination = Curve::of(find("combination, 1 kHz, projected K̂")?);
    Ok(vec![
        (
            "saturation.svg".into(),
            figure(
                "Torque saturation, joint 1: Eq. (17) against Eq. (17) projected on [0, 10]",
                &saturation,
                &[
                    Panel::LogError,
                    Panel::Column(2, "applied torque τ₁ (N·m)"),
                    Panel::LogColumn(4, "adaptive gain K̂1, log scale"),
                ],
                (0.0, 20.0),
            )?,
        ),
        (
            "effects.svg".into(),
            figure(
                "Tracking error of joint 1 under each effect alone and combined \
                 (max over each 0.1 s)",
                &effects,
                &[Panel::LogError],
                (0.0, 20.0),
            )?,
        ),
        (
            "combination.svg".into(),
            figure(
                "Realistic combination at 1 kHz (projected K̂): commanded u₁ and applied τ₁",
                &[combination],
                &[Panel::Pair(3, 2, "joint-1 torque (N·m)")],
                (0.0, 2.0),
            )?,
        ),
    ])
}

/// One run's recorded series: (t, e1₁, τ₁, u₁, K̂1) per sample.
struct Curve {
    label: String,
    points: Vec<[f64; 5]>,
}

impl Curve {
    fn of(row: &Row) -> Self {
        Self {
            label: row.label.clone(),
            points: row.series.clone(),
        }
    }

    /// max |e1₁| over consecutive windows of `width` seconds, at each window's start.
    fn envelope(self, width: f64) -> Self {
        let mut points: Vec<[f64; 5]> = Vec::new();
        for p in &self.points {
            let start = (p[0] / width).floor() * width;
            match points.last_mut() {
                Some(last) if last[0] == start => last[1] = last[1].max(p[1].abs()),
                _ => points.push([start, p[1].abs(), p[2], p[3], p[4]]),
            }
        }
        Self { points, ..self }
    }
}

/// What a panel shows.
enum Panel {
    /// |e1₁| on a log scale.
    LogError,
    /// One column of the series.
    Column(usize, &'static str),
    /// One column of the series, log scale.
    LogColumn(usize, &'static str),
    /// Two columns of the first row (commanded, applied).
    Pair(usize, usize, &'static str),
}

impl Panel {
    fn is_log(&self) -> bool {
        matches!(self, Self::LogError | Self::LogColumn(..))
    }
}

fn figure(
    title: &str,
    rows: &[Curve],
    panels: &[Panel],
    span: (f64, f64),
) -> Result<String, Error> {
    let mut svg = String::new();
    {
        let height = 120 + 300 * panels.len() as u32;
        let root = SVGBackend::with_string(&mut svg, (1100, height)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
        let areas = root.split_evenly((panels.len(), 1));
        for (area, panel) in areas.iter().zip(panels) {
            draw(area, rows, panel, span)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

fn draw(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    rows: &[Curve],
    panel: &Panel,
    (t0, t1): (f64, f64),
) -> Result<(), Error> {
    // (label, column) per drawn series.
    let series: Vec<(&str, &Curve, usize)> = match panel {
        Panel::LogError => rows.iter().map(|r| (r.label.as_str(), r, 1)).collect(),
        Panel::Column(c, _) | Panel::LogColumn(c, _) => {
            rows.iter().map(|r| (r.label.as_str(), r, *c)).collect()
        }
        Panel::Pair(a, b, _) => vec![
            ("commanded u₁", &rows[0], *a),
            (
                "applied τ₁ (60 N·m limit, rate limit, dead zone)",
                &rows[0],
                *b,
            ),
        ],
    };
    let in_span = |p: &&[f64; 5]| p[0] >= t0 && p[0] <= t1;
    let value = |p: &[f64; 5], c: usize| {
        if let Panel::LogColumn(..) = panel {
            p[c].abs().max(0.1)
        } else if panel.is_log() {
            p[c].abs().max(1e-7)
        } else {
            p[c]
        }
    };
    let all = || {
        series.iter().flat_map(|(_, r, c)| {
            r.points
                .iter()
                .filter(in_span)
                .map(move |p| value(p, *c))
                .filter(|v| v.is_finite())
        })
    };
    let lo = all().fold(f64::INFINITY, f64::min);
    let hi = all().fold(f64::NEG_INFINITY, f64::max);
    let desc = match panel {
        Panel::LogError => "|e1₁| = |q₁ − qd₁| (rad), log scale",
        Panel::Column(_, d) | Panel::LogColumn(_, d) | Panel::Pair(_, _, d) => d,
    };
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(90);
    macro_rules! body {
        ($chart:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc("t (s)")
                .y_desc(desc)
                .y_label_formatter(&|v: &f64| {
                    if panel.is_log() {
                        format!("{v:.0e}")
                    } else {
                        format!("{v}")
                    }
                })
                .label_style(("sans-serif", 16))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(err)?;
            for (i, (name, r, c)) in series.iter().enumerate() {
                let color = COLORS[i % COLORS.len()];
                let width = if matches!(panel, Panel::Pair(..)) && i == 1 {
                    2
                } else {
                    1
                };
                chart
                    .draw_series(LineSeries::new(
                        r.points
                            .iter()
                            .filter(in_span)
                            .map(|p| (p[0], value(p, *c)))
                            .filter(|p| p.1.is_finite()),
                        color.stroke_width(width),
                    ))
                    .map_err(err)?
                    .label(*name)
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
                    });
            }
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.9))
                .border_style(BLACK)
                .label_font(("sans-serif", 15))
                .draw()
                .map_err(err)?;
        }};
    }
    if panel.is_log() {
        // Headroom of five decades for the legend.
        body!(
            builder
                .build_cartesian_2d(t0..t1, (lo / 2.0..hi * 1e5).log_scale())
                .map_err(err)?
        );
    } else {
        let pad = 0.08 * (hi - lo).max(1e-9);
        body!(
            builder
                .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad + 0.6 * (hi - lo)))
                .map_err(err)?
        );
    }
    Ok(())
}
