//! The article's Figures 3–12 as SVG plots.
//!
//! Each series is reduced to the minimum and maximum of every one of [`BUCKETS`] time
//! buckets (kept in time order), so a signal that switches at every step — the sgn
//! rows' control input — is drawn as the band it fills rather than aliased away.

use crate::run::{MethodRun, Runs};
use plotters::coord::Shift;
use plotters::prelude::*;
use slidemode::scenario::{ARTICLE_K1_FINAL, PaperMethod, short_label};
use slidemode::sim::{SampleRef, Trajectory};

/// One recorded sample with its signals.
type Row<'a> = SampleRef<'a, f64, 2>;

/// Signal `name` of sample `s`, joint `j` (NaN when not recorded).
fn signal(s: &Row<'_>, name: &str, j: usize) -> f64 {
    s.signal(name).map_or(f64::NAN, |v| v[j])
}
use std::path::Path;

/// Time buckets per plot (about one per horizontal pixel).
pub const BUCKETS: usize = 800;

/// The time window of the transient figures (s); Fig. 6 shows the whole run.
pub const TRANSIENT_WINDOW: f64 = 5.0;

/// A figure that could not be drawn or written.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {file}: {message}")]
pub struct PlotError {
    /// The figure's file name.
    pub file: String,
    /// What plotters reported.
    pub message: String,
}

#[derive(Clone, Copy)]
enum Stroke {
    Solid,
    Dashed,
}

struct Series {
    label: String,
    color: RGBColor,
    stroke: Stroke,
    points: Vec<(f64, f64)>,
}

struct Panel {
    caption: String,
    y_desc: String,
    series: Vec<Series>,
}

fn color(method: PaperMethod) -> RGBColor {
    match method {
        PaperMethod::Proposed => RGBColor(31, 119, 180),
        PaperMethod::Ref23 => RGBColor(255, 127, 14),
        PaperMethod::Ref24 => RGBColor(44, 160, 44),
        PaperMethod::Ref24Tanh => RGBColor(148, 103, 189),
    }
}

/// Min/max of `f` per time bucket over samples with t ≤ `t_end`, in time order.
fn envelope(traj: &Trajectory<f64, 2>, t_end: f64, f: impl Fn(&Row<'_>) -> f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * BUCKETS + 2);
    let mut bucket = usize::MAX;
    let (mut lo, mut hi) = ((0.0, f64::INFINITY), (0.0, f64::NEG_INFINITY));
    let flush = |lo: (f64, f64), hi: (f64, f64), out: &mut Vec<(f64, f64)>| {
        if lo.1.is_finite() {
            let (a, b) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
            out.push(a);
            if b != a {
                out.push(b);
            }
        }
    };
    for s in traj.iter().take_while(|s| s.t <= t_end) {
        let b = ((s.t / t_end) * BUCKETS as f64) as usize;
        if b != bucket {
            flush(lo, hi, &mut out);
            bucket = b;
            lo = (s.t, f64::INFINITY);
            hi = (s.t, f64::NEG_INFINITY);
        }
        let v = f(&s);
        if v < lo.1 {
            lo = (s.t, v);
        }
        if v > hi.1 {
            hi = (s.t, v);
        }
    }
    flush(lo, hi, &mut out);
    out
}

fn method_series(run: &MethodRun, t_end: f64, f: impl Fn(&Row<'_>) -> f64) -> Series {
    Series {
        label: short_label(run.method).to_string(),
        color: color(run.method),
        stroke: Stroke::Solid,
        points: envelope(&run.trajectory, t_end, f),
    }
}

fn y_range(panel: &Panel) -> std::ops::Range<f64> {
    let (lo, hi) = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return -1.0..1.0;
    }
    let pad = ((hi - lo) * 0.06).max(1e-3 * hi.abs().max(1.0));
    // Headroom above the data for the legend in the upper right corner.
    (lo - pad)..(hi + pad + 0.3 * (hi - lo))
}

fn draw_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel,
    t_end: f64,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, y_range(panel))?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc(panel.y_desc.as_str())
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for s in &panel.series {
        let style = ShapeStyle::from(&s.color).stroke_width(1);
        let legend_color = s.color;
        let anno = match s.stroke {
            Stroke::Solid => chart.draw_series(LineSeries::new(s.points.iter().copied(), style))?,
            Stroke::Dashed => chart.draw_series(DashedLineSeries::new(
                s.points.iter().copied(),
                6,
                4,
                style.stroke_width(2),
            ))?,
        };
        anno.label(s.label.as_str()).legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + 22, y)], legend_color.stroke_width(2))
        });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

fn figure(
    dir: &Path,
    file: &str,
    title: &str,
    panels: &[Panel],
    t_end: f64,
) -> Result<(), PlotError> {
    let path = dir.join(file);
    let err = |e: DrawingAreaErrorKind<std::io::Error>| PlotError {
        file: file.to_string(),
        message: e.to_string(),
    };
    let height = 60 + 330 * panels.len() as u32;
    let root = SVGBackend::new(&path, (900, height)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 21)).map_err(err)?;
    for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
        draw_panel(area, panel, t_end).map_err(err)?;
    }
    root.present().map_err(err)
}

fn run_of(runs: &Runs, method: PaperMethod) -> &MethodRun {
    runs.runs
        .iter()
        .find(|r| r.method == method)
        .expect("every method is simulated")
}

/// Per joint: the methods' series of `f(sample, joint)`.
fn comparison(
    runs: &Runs,
    methods: &[PaperMethod],
    y_desc: &str,
    f: impl Fn(&Row<'_>, usize) -> f64 + Copy,
) -> Vec<Panel> {
    (0..2)
        .map(|j| Panel {
            caption: format!("Joint {}", j + 1),
            y_desc: format!("{y_desc}{}", j + 1),
            // Drawn in reverse so the first method (the proposed one) is on top.
            series: methods
                .iter()
                .rev()
                .map(|&m| method_series(run_of(runs, m), TRANSIENT_WINDOW, move |s| f(s, j)))
                .collect(),
        })
        .collect()
}

/// Per joint: the proposed method's signal and its desired value.
fn tracking(
    run: &MethodRun,
    y_desc: &str,
    actual: fn(&Row<'_>) -> [f64; 2],
    desired: fn(&Row<'_>) -> [f64; 2],
    names: [&str; 2],
) -> Vec<Panel> {
    (0..2)
        .map(|j| Panel {
            caption: format!("Joint {}", j + 1),
            y_desc: format!("{y_desc}{}", j + 1),
            series: vec![
                Series {
                    label: format!("{}{}", names[1], j + 1),
                    color: BLACK,
                    stroke: Stroke::Dashed,
                    points: envelope(&run.trajectory, TRANSIENT_WINDOW, |s| desired(s)[j]),
                },
                Series {
                    label: format!("{}{}", names[0], j + 1),
                    color: color(run.method),
                    stroke: Stroke::Solid,
                    points: envelope(&run.trajectory, TRANSIENT_WINDOW, |s| actual(s)[j]),
                },
            ],
        })
        .collect()
}

/// Writes fig03…fig12 into `dir`; returns the file names.
pub fn write_all(dir: &Path, runs: &Runs) -> Result<Vec<String>, PlotError> {
    use PaperMethod::*;
    let proposed = run_of(runs, Proposed);
    let t_final = proposed.trajectory.last().map_or(1.0, |s| s.t);
    let e1 = |s: &Row<'_>, j: usize| s.q[j] - s.q_d[j];
    let e2 = |s: &Row<'_>, j: usize| s.qd[j] - s.qd_d[j];
    let u = |s: &Row<'_>, j: usize| s.u[j];
    let w = TRANSIENT_WINDOW;
    let three = [Proposed, Ref23, Ref24];
    let tanh = [Proposed, Ref24Tanh];
    let mut gain = vec![Series {
        label: format!("article's final value {ARTICLE_K1_FINAL}"),
        color: RGBColor(120, 120, 120),
        stroke: Stroke::Dashed,
        points: vec![(0.0, ARTICLE_K1_FINAL), (t_final, ARTICLE_K1_FINAL)],
    }];
    let shared = proposed
        .trajectory
        .iter()
        .all(|s| signal(&s, "K", 0) == signal(&s, "K", 1));
    for j in 0..if shared { 1 } else { 2 } {
        gain.push(Series {
            label: if shared {
                "K̂1".into()
            } else {
                format!("K̂1 (joint {})", j + 1)
            },
            color: color(Proposed),
            stroke: Stroke::Solid,
            points: envelope(&proposed.trajectory, t_final, |s| signal(s, "K", j)),
        });
    }
    let figures: Vec<(&str, String, Vec<Panel>, f64)> = vec![
        (
            "fig03_position_tracking.svg",
            "Fig. 3. Two-joint trajectory tracking (proposed): q and q_d".into(),
            tracking(
                proposed,
                "q (rad), joint ",
                |s| [s.q[0], s.q[1]],
                |s| [s.q_d[0], s.q_d[1]],
                ["q", "q_d"],
            ),
            w,
        ),
        (
            "fig04_velocity_tracking.svg",
            "Fig. 4. Two-joint velocity tracking (proposed): q̇ and q̇_d".into(),
            tracking(
                proposed,
                "q̇ (rad/s), joint ",
                |s| [s.qd[0], s.qd[1]],
                |s| [s.qd_d[0], s.qd_d[1]],
                ["q̇", "q̇_d"],
            ),
            w,
        ),
        (
            "fig05_sliding_functions.svg",
            "Fig. 5. Sliding functions s = e2 + c e1 (proposed)".into(),
            comparison(runs, &[Proposed], "s, joint ", |s, j| signal(s, "s", j)),
            w,
        ),
        (
            "fig06_adaptive_gain.svg",
            "Fig. 6. Adaptive parameter K̂1 (proposed)".into(),
            vec![Panel {
                caption: "K̂1 (Eq. 17)".into(),
                y_desc: "K̂1".into(),
                series: gain,
            }],
            t_final,
        ),
        (
            "fig07_position_error.svg",
            "Fig. 7. Position tracking error e1 via different methods".into(),
            comparison(runs, &three, "e1 (rad), joint ", e1),
            w,
        ),
        (
            "fig08_velocity_error.svg",
            "Fig. 8. Velocity tracking error e2 via different methods".into(),
            comparison(runs, &three, "e2 (rad/s), joint ", e2),
            w,
        ),
        (
            "fig09_control_input.svg",
            "Fig. 9. Control input u via different methods".into(),
            comparison(runs, &three, "u (N·m), joint ", u),
            w,
        ),
        (
            "fig10_position_error_tanh.svg",
            "Fig. 10. Position tracking error e1: proposed vs [24] using tanh".into(),
            comparison(runs, &tanh, "e1 (rad), joint ", e1),
            w,
        ),
        (
            "fig11_velocity_error_tanh.svg",
            "Fig. 11. Velocity tracking error e2: proposed vs [24] using tanh".into(),
            comparison(runs, &tanh, "e2 (rad/s), joint ", e2),
            w,
        ),
        (
            "fig12_control_input_tanh.svg",
            "Fig. 12. Control input u: proposed vs [24] using tanh".into(),
            comparison(runs, &tanh, "u (N·m), joint ", u),
            w,
        ),
    ];
    let mut files = Vec::with_capacity(figures.len());
    for (file, title, panels, t_end) in figures {
        figure(dir, file, &title, &panels, t_end)?;
        files.push(file.to_string());
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;
    use slidemode::sim::Sample;

    /// Samples at the times `t` with q1 = `v`.
    fn trajectory(points: &[(f64, f64)]) -> Trajectory<f64, 2> {
        let mut traj = Trajectory::with_capacity(points.len(), 0);
        for &(t, v) in points {
            let z = Vector2::zeros();
            let sample = Sample {
                t,
                q: Vector2::new(v, 0.0),
                qd: z,
                q_d: z,
                qd_d: z,
                u: z,
            };
            assert!(traj.push(sample, |_| {}));
        }
        traj
    }

    #[test]
    fn envelope_keeps_each_buckets_extremes_in_time_order() {
        // Over [0, 2] s each of the 800 buckets (2.5 ms) holds two samples, at a quarter
        // and three quarters of it; q1 = +k then −(k + 1) alternate, so a bucket's maximum
        // comes first, then its minimum.
        let mut points = Vec::new();
        for b in 0..BUCKETS {
            let k = 2.0 * b as f64;
            points.push(((b as f64 + 0.25) / 400.0, k));
            points.push(((b as f64 + 0.75) / 400.0, -(k + 1.0)));
        }
        let mut want = points.clone();
        // t = 2 s starts a bucket of its own; later samples are past the window.
        points.push((2.0, 5.0));
        want.push((2.0, 5.0));
        points.push((2.001, 9.0));
        let traj = trajectory(&points);
        let env = envelope(&traj, 2.0, |s| s.q[0]);
        assert_eq!(env.len(), want.len());
        let first_wrong = env.iter().zip(&want).position(|(a, b)| a != b);
        assert_eq!(
            first_wrong,
            None,
            "{:?}",
            first_wrong.map(|i| (env[i], want[i]))
        );

        // Negated: the minimum comes first, still in time order.
        let env = envelope(&traj, 2.0, |s| -s.q[0]);
        assert_eq!(env[2..4], [(1.25 / 400.0, -2.0), (1.75 / 400.0, 3.0)]);

        // Three samples in one bucket: the middle one is neither extreme.
        let three = trajectory(&[(0.0, 1.0), (0.001, 0.5), (0.002, 0.0)]);
        assert_eq!(
            envelope(&three, 2.0, |s| s.q[0]),
            [(0.0, 1.0), (0.002, 0.0)]
        );
        // A constant bucket is one point; values that are all NaN draw nothing.
        let flat = trajectory(&[(0.0, 7.0), (0.001, 7.0)]);
        assert_eq!(envelope(&flat, 2.0, |s| s.q[0]), [(0.0, 7.0)]);
        assert!(envelope(&flat, 2.0, |_| f64::NAN).is_empty());
    }

    fn panel(points: Vec<(f64, f64)>) -> Panel {
        Panel {
            caption: String::new(),
            y_desc: String::new(),
            series: vec![Series {
                label: String::new(),
                color: BLACK,
                stroke: Stroke::Solid,
                points,
            }],
        }
    }

    #[test]
    fn y_range_pads_the_data_and_leaves_room_for_the_legend() {
        // Data in [−1, 3]: 6 % of the span below and above, and 30 % more above.
        let r = y_range(&panel(vec![(0.0, 3.0), (1.0, -1.0), (2.0, f64::NAN)]));
        assert!(
            (r.start - -1.24).abs() < 1e-12 && (r.end - 4.44).abs() < 1e-12,
            "{r:?}"
        );
        // A flat line gets a pad of 1e-3 of its level (at least 1e-3).
        let r = y_range(&panel(vec![(0.0, 5.0), (1.0, 5.0)]));
        assert!(
            (r.start - 4.995).abs() < 1e-12 && (r.end - 5.005).abs() < 1e-12,
            "{r:?}"
        );
        let r = y_range(&panel(vec![(0.0, -5.0)]));
        assert!(
            (r.start - -5.005).abs() < 1e-12 && (r.end - -4.995).abs() < 1e-12,
            "{r:?}"
        );
        let r = y_range(&panel(vec![(0.0, 0.0)]));
        assert!(
            (r.start - -1e-3).abs() < 1e-15 && (r.end - 1e-3).abs() < 1e-15,
            "{r:?}"
        );
        // Nothing finite to show: the unit band.
        assert_eq!(y_range(&panel(vec![(0.0, f64::NAN)])), -1.0..1.0);
        assert_eq!(y_range(&panel(vec![])), -1.0..1.0);
    }
}
