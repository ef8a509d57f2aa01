//! The article's published results as data — Table 1 (EC), Table 2 (ISE, IAE, ITAE, ST)
//! and the final K̂1 of Fig. 6 — and a check of whether the article's ranking of the four
//! methods holds in a given set of results.
//!
//! Every metric of the tables is "lower is better". The check compares, for one metric
//! and one joint, the order of the four methods pair by pair:
//!
//! - where the article orders two methods strictly (a < b), ours must order them the
//!   same way (any margin);
//! - where the article prints equal values (a tie, e.g. the ISE of "\[24\]" and "\[24\]
//!   using tanh"), ours must differ by less than a relative tolerance:
//!   |a − b| < tol · max(|a|, |b|).
//!
//! A value that is not available — NaN, e.g. the settling time of a joint that never
//! settled — ranks as the worst (+∞); two such values tie.
//!
//! ```
//! use slidemode::scenario::{PaperMethod, TableMetric, article_value, check_ranking};
//!
//! // The article's own values reproduce its ranking.
//! let ise1 = PaperMethod::ALL.map(|m| article_value(m, TableMetric::Ise, 0).unwrap());
//! let check = check_ranking(TableMetric::Ise, 0, ise1, 0.01).unwrap();
//! assert!(check.holds);
//! assert_eq!(check.article.to_string(), "Proposed < [23] < [24] = [24]-tanh");
//! ```

use super::PaperMethod;
use crate::error::ParamError;
use crate::metrics::Metrics;
use crate::scalar::Real;
use core::cmp::Ordering;
use core::fmt;
use nalgebra::SVector;

/// The final value of the proposed method's adaptive gain K̂1 the article reports
/// ("the estimated value of the adaptive parameter tended to K̂1 = 4.5", §5, Fig. 6).
pub const ARTICLE_K1_FINAL: f64 = 4.5;

/// A column of Tables 1–2. Lower is better for every one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum TableMetric {
    /// Energy consumption ∫₀^{t_f} uᵢ² dt, Eq. (32), Table 1.
    Ec,
    /// Integral squared error ∫₀^{t_f} e1ᵢ² dt, Eq. (33), Table 2.
    Ise,
    /// Integral absolute error ∫₀^{t_f} |e1ᵢ| dt, Eq. (33), Table 2.
    Iae,
    /// Integral time-weighted absolute error ∫₀^{t_f} t |e1ᵢ| dt, Eq. (33), Table 2.
    Itae,
    /// Settling time (s), Table 2.
    St,
}

impl TableMetric {
    /// The columns in the article's order: Table 1, then Table 2.
    pub const ALL: [TableMetric; 5] = [Self::Ec, Self::Ise, Self::Iae, Self::Itae, Self::St];

    /// The column heading as the article prints it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Ec => "EC",
            Self::Ise => "ISE",
            Self::Iae => "IAE",
            Self::Itae => "ITAE",
            Self::St => "ST",
        }
    }

    /// The article's table holding the column (1 or 2).
    pub fn table(self) -> u8 {
        match self {
            Self::Ec => 1,
            _ => 2,
        }
    }

    /// Our values of this column, one per joint (NaN for a joint that never settled).
    pub fn of<T: Real, const N: usize>(self, m: &Metrics<T, N>) -> SVector<T, N> {
        match self {
            Self::Ec => m.ec,
            Self::Ise => m.ise,
            Self::Iae => m.iae,
            Self::Itae => m.itae,
            Self::St => m.st,
        }
    }
}

/// The article's values of one row: `[joint 1, joint 2]` per column.
const fn row(method: PaperMethod) -> [[f64; 2]; 5] {
    // [EC, ISE, IAE, ITAE, ST], each [joint 1, joint 2]: Tables 1 and 2 of the article.
    match method {
        PaperMethod::Proposed => [
            [4412.7768, 1962.5625],
            [0.9530, 0.2688],
            [0.2688, 0.2688],
            [0.3910, 0.2046],
            [1.357, 1.115],
        ],
        PaperMethod::Ref23 => [
            [4555.5988, 1975.5307],
            [0.9806, 0.2811],
            [1.0149, 0.5401],
            [1.8104, 1.0826],
            [1.389, 1.126],
        ],
        PaperMethod::Ref24 => [
            [13511.2920, 9898.1141],
            [1.4739, 0.3239],
            [1.2006, 0.5129],
            [0.6805, 0.3032],
            [1.583, 1.179],
        ],
        PaperMethod::Ref24Tanh => [
            [7208.9799, 4590.9251],
            [1.4739, 0.3239],
            [1.1907, 0.5053],
            [0.5709, 0.2172],
            [1.576, 1.181],
        ],
    }
}

fn column(metric: TableMetric) -> usize {
    match metric {
        TableMetric::Ec => 0,
        TableMetric::Ise => 1,
        TableMetric::Iae => 2,
        TableMetric::Itae => 3,
        TableMetric::St => 4,
    }
}

/// The article's value of one cell of Tables 1–2; `joint` is 0 or 1 (`None` otherwise).
pub fn article_value(method: PaperMethod, metric: TableMetric, joint: usize) -> Option<f64> {
    row(method)[column(metric)].get(joint).copied()
}

/// Why a cell of the article is believed misprinted, if it is (paper-notes #15).
///
/// The proposed method's IAE is printed as 0.2688 for both joints, the same number as its
/// joint-2 ISE. The joint-2 error starts at e1₂(0) = 3 − q_d,2(0) = 1 rad and stays within
/// |e1₂| ≤ 1 rad (paper-notes #15), where |e| ≥ e², so IAE₂ > ISE₂ must hold for an error
/// that is not constantly 0 or 1. The joint-1 cell repeats the same number; both look
/// copied from the ISE column and are flagged.
pub fn article_misprint(
    method: PaperMethod,
    metric: TableMetric,
    joint: usize,
) -> Option<&'static str> {
    match (method, metric, joint) {
        (PaperMethod::Proposed, TableMetric::Iae, 0 | 1) => Some(
            "equals the joint-2 ISE of the same row (0.2688); IAE ≥ ISE must hold where |e| ≤ 1: a misprint (paper-notes #15)",
        ),
        _ => None,
    }
}

/// (ours − article) / |article|; NaN when either is NaN or the article's value is 0.
pub fn relative_difference(ours: f64, article: f64) -> f64 {
    if article == 0.0 {
        f64::NAN
    } else {
        (ours - article) / article.abs()
    }
}

/// A short label of a row for rankings: "Proposed", "\[23\]", "\[24\]", "\[24\]-tanh".
pub fn short_label(method: PaperMethod) -> &'static str {
    match method {
        PaperMethod::Proposed => "Proposed",
        PaperMethod::Ref23 => "[23]",
        PaperMethod::Ref24 => "[24]",
        PaperMethod::Ref24Tanh => "[24]-tanh",
    }
}

/// The four methods sorted best (lowest) first, with ties between neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Ranking {
    /// Best first.
    pub order: [PaperMethod; 4],
    /// `tied[k]`: `order[k]` and `order[k + 1]` tie.
    pub tied: [bool; 3],
    /// Whether a tie means "printed equal" (`=`) or "within the tolerance" (`≈`).
    pub exact: bool,
}

impl fmt::Display for Ranking {
    /// E.g. `Proposed < [23] < [24] = [24]-tanh` (`≈` for a tie within the tolerance).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let tie = if self.exact { " = " } else { " ≈ " };
        for (k, m) in self.order.iter().enumerate() {
            if k > 0 {
                f.write_str(if self.tied[k - 1] { tie } else { " < " })?;
            }
            f.write_str(short_label(*m))?;
        }
        Ok(())
    }
}

/// The verdict for one metric and one joint.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct RankingCheck {
    /// The column.
    pub metric: TableMetric,
    /// The joint, 0-based.
    pub joint: usize,
    /// The article's order (ties: printed equal).
    pub article: Ranking,
    /// Our order (ties: within the tolerance).
    pub ours: Ranking,
    /// Whether every pair is ordered as in the article (see the module docs).
    pub holds: bool,
    /// Whether the article's order uses a cell believed misprinted ([`article_misprint`]).
    pub uses_misprint: bool,
}

/// NaN (not available) ranks worst.
fn key(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x }
}

/// Relation of a and b: `Equal` when they tie under `tol`, |a − b| < tol·max(|a|, |b|)
/// (0: exact). An infinite (or NaN, i.e. not settled) value ties only with another: the
/// gap is then ∞, never below tol·∞ = ∞.
fn relation(a: f64, b: f64, tol: f64) -> Ordering {
    let (a, b) = (key(a), key(b));
    if a == b {
        return Ordering::Equal;
    }
    if (a - b).abs() < tol * a.abs().max(b.abs()) {
        Ordering::Equal
    } else {
        a.total_cmp(&b)
    }
}

fn rank(values: &[f64; 4], tol: f64) -> Ranking {
    let mut idx = [0usize, 1, 2, 3];
    // Stable: methods that compare equal keep the table order.
    idx.sort_by(|&i, &j| key(values[i]).total_cmp(&key(values[j])));
    let order = idx.map(|i| PaperMethod::ALL[i]);
    let tied = [0, 1, 2].map(|k| relation(values[idx[k]], values[idx[k + 1]], tol).is_eq());
    Ranking {
        order,
        tied,
        exact: tol == 0.0,
    }
}

/// Whether the article's ranking of the four methods for `metric` on `joint` holds in
/// `ours` (values in [`PaperMethod::ALL`] order); see the module docs for the rule.
///
/// Errors: `joint` not 0 or 1, or `tie_tolerance` not finite and ≥ 0.
pub fn check_ranking(
    metric: TableMetric,
    joint: usize,
    ours: [f64; 4],
    tie_tolerance: f64,
) -> Result<RankingCheck, ParamError> {
    if !(tie_tolerance.is_finite() && tie_tolerance >= 0.0) {
        return Err(ParamError {
            name: "tie_tolerance",
            value: tie_tolerance,
            requirement: "finite and >= 0",
        });
    }
    if joint > 1 {
        return Err(ParamError {
            name: "joint",
            value: joint as f64,
            requirement: "0 or 1 (the article's arm has two joints)",
        });
    }
    let article = PaperMethod::ALL.map(|m| row(m)[column(metric)][joint]);
    let mut holds = true;
    for i in 0..4 {
        for j in i + 1..4 {
            let ours_rel = relation(ours[i], ours[j], tie_tolerance);
            holds &= match relation(article[i], article[j], 0.0) {
                Ordering::Equal => ours_rel.is_eq(),
                // Direction only: a near-tie of ours in the right direction still holds.
                strict => key(ours[i]).total_cmp(&key(ours[j])) == strict,
            };
        }
    }
    Ok(RankingCheck {
        metric,
        joint,
        article: rank(&article, 0.0),
        ours: rank(&ours, tie_tolerance),
        holds,
        uses_misprint: PaperMethod::ALL
            .iter()
            .any(|&m| article_misprint(m, metric, joint).is_some()),
    })
}

/// [`check_ranking`] for every column of Tables 1–2 and both joints, in the order
/// (EC, j1), (EC, j2), (ISE, j1), … ; `results` in [`PaperMethod::ALL`] order.
pub fn check_rankings(
    results: &[Metrics<f64, 2>; 4],
    tie_tolerance: f64,
) -> Result<[RankingCheck; 10], ParamError> {
    let mut out = [None; 10];
    for (k, metric) in TableMetric::ALL.into_iter().enumerate() {
        for joint in 0..2 {
            let ours = [0, 1, 2, 3].map(|i| metric.of(&results[i])[joint]);
            out[2 * k + joint] = Some(check_ranking(metric, joint, ours, tie_tolerance)?);
        }
    }
    Ok(out.map(|c| c.expect("all ten cells filled above")))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn article(metric: TableMetric, joint: usize) -> [f64; 4] {
        PaperMethod::ALL.map(|m| article_value(m, metric, joint).unwrap())
    }

    #[test]
    fn the_articles_own_values_hold_everywhere() {
        for metric in TableMetric::ALL {
            for joint in 0..2 {
                let c = check_ranking(metric, joint, article(metric, joint), 0.01).unwrap();
                assert!(c.holds, "{metric:?} joint {joint}: {}", c.ours);
            }
        }
    }

    #[test]
    fn article_orders_print_as_in_the_tables() {
        let s = |m, j| {
            check_ranking(m, j, article(m, j), 0.01)
                .unwrap()
                .article
                .to_string()
        };
        assert_eq!(s(TableMetric::Ec, 0), "Proposed < [23] < [24]-tanh < [24]");
        assert_eq!(s(TableMetric::Ise, 1), "Proposed < [23] < [24] = [24]-tanh");
        assert_eq!(
            s(TableMetric::Itae, 0),
            "Proposed < [24]-tanh < [24] < [23]"
        );
        assert_eq!(s(TableMetric::St, 1), "Proposed < [23] < [24] < [24]-tanh");
    }

    #[test]
    fn column_names_and_tables_as_printed() {
        assert_eq!(
            TableMetric::ALL.map(TableMetric::name),
            ["EC", "ISE", "IAE", "ITAE", "ST"]
        );
        assert_eq!(TableMetric::ALL.map(TableMetric::table), [1, 2, 2, 2, 2]);
    }

    #[test]
    fn a_tie_is_a_gap_below_the_tolerance() {
        // |3 − 4| = 1 = 0.25 · 4: on the edge, not a tie; just inside, a tie.
        assert_eq!(relation(3.0, 4.0, 0.25), Ordering::Less);
        assert_eq!(relation(3.0, 4.0, 0.2500001), Ordering::Equal);
        assert_eq!(relation(4.0, 3.0, 0.2500001), Ordering::Equal);
        // Not settled (NaN) ranks after any value, even at a huge tolerance, and ties with
        // another unsettled one.
        assert_eq!(relation(f64::NAN, 1e300, 10.0), Ordering::Greater);
        assert_eq!(relation(1.0, f64::NAN, f64::INFINITY), Ordering::Less);
        assert_eq!(relation(f64::NAN, f64::NAN, 0.0), Ordering::Equal);
    }

    #[test]
    fn a_swapped_pair_differs() {
        let mut v = article(TableMetric::Ec, 0);
        v.swap(0, 1); // [23] now better than Proposed
        let c = check_ranking(TableMetric::Ec, 0, v, 0.01).unwrap();
        assert!(!c.holds);
        assert_eq!(c.ours.to_string(), "[23] < Proposed < [24]-tanh < [24]");
    }

    #[test]
    fn an_article_tie_needs_ours_within_the_tolerance() {
        // ISE j1: the article prints [24] = [24]-tanh = 1.4739.
        let mut v = article(TableMetric::Ise, 0);
        v[3] = v[2] * 1.005;
        let c = check_ranking(TableMetric::Ise, 0, v, 0.01).unwrap();
        assert!(c.holds);
        assert_eq!(c.ours.to_string(), "Proposed < [23] < [24] ≈ [24]-tanh");
        v[3] = v[2] * 1.02;
        assert!(!check_ranking(TableMetric::Ise, 0, v, 0.01).unwrap().holds);
        // With no tolerance only exact equality ties.
        v[3] = v[2] * 1.005;
        assert!(!check_ranking(TableMetric::Ise, 0, v, 0.0).unwrap().holds);
    }

    #[test]
    fn a_strict_order_holds_in_direction_even_when_close() {
        // EC j2: Proposed 1962.56 < [23] 1975.53 in the article (0.7 % apart).
        let mut v = article(TableMetric::Ec, 1);
        v[1] = v[0] * 1.001;
        assert!(check_ranking(TableMetric::Ec, 1, v, 0.01).unwrap().holds);
        v[1] = v[0] * 0.999;
        assert!(!check_ranking(TableMetric::Ec, 1, v, 0.01).unwrap().holds);
    }

    #[test]
    fn an_unsettled_joint_ranks_last() {
        // ST j1 article: Proposed < [23] < [24]-tanh < [24]; make [24] NaN: still last.
        let mut v = article(TableMetric::St, 0);
        v[2] = f64::NAN;
        let c = check_ranking(TableMetric::St, 0, v, 0.01).unwrap();
        assert!(c.holds);
        assert_eq!(c.ours.order[3], PaperMethod::Ref24);
        // NaN for the proposed method puts it last: differs.
        let mut v = article(TableMetric::St, 0);
        v[0] = f64::NAN;
        let c = check_ranking(TableMetric::St, 0, v, 0.01).unwrap();
        assert!(!c.holds);
        assert_eq!(c.ours.order[3], PaperMethod::Proposed);
    }

    #[test]
    fn bad_arguments_are_errors() {
        let v = article(TableMetric::Ec, 0);
        assert_eq!(
            check_ranking(TableMetric::Ec, 2, v, 0.01).unwrap_err().name,
            "joint"
        );
        for tol in [-0.1, f64::NAN, f64::INFINITY] {
            assert_eq!(
                check_ranking(TableMetric::Ec, 0, v, tol).unwrap_err().name,
                "tie_tolerance"
            );
        }
        assert_eq!(
            article_value(PaperMethod::Proposed, TableMetric::Ec, 2),
            None
        );
    }

    #[test]
    fn only_the_proposed_iae_cells_are_flagged() {
        for m in PaperMethod::ALL {
            for metric in TableMetric::ALL {
                for j in 0..2 {
                    let flagged = article_misprint(m, metric, j).is_some();
                    let expected = m == PaperMethod::Proposed && metric == TableMetric::Iae;
                    assert_eq!(flagged, expected, "{m:?} {metric:?} {j}");
                }
            }
        }
        let c = check_ranking(TableMetric::Iae, 0, article(TableMetric::Iae, 0), 0.01).unwrap();
        assert!(c.uses_misprint);
    }

    #[test]
    fn relative_difference_is_signed_and_safe() {
        assert!((relative_difference(110.0, 100.0) - 0.1).abs() < 1e-12);
        assert!((relative_difference(90.0, 100.0) + 0.1).abs() < 1e-12);
        assert!(relative_difference(1.0, 0.0).is_nan());
        assert!(relative_difference(f64::NAN, 1.0).is_nan());
    }

    #[test]
    fn check_rankings_covers_every_cell_in_order() {
        let mut results = [Metrics::<f64, 2> {
            ec: SVector::zeros(),
            ise: SVector::zeros(),
            iae: SVector::zeros(),
            itae: SVector::zeros(),
            st: SVector::zeros(),
            chattering: SVector::zeros(),
        }; 4];
        for (i, m) in PaperMethod::ALL.into_iter().enumerate() {
            for j in 0..2 {
                results[i].ec[j] = article_value(m, TableMetric::Ec, j).unwrap();
                results[i].ise[j] = article_value(m, TableMetric::Ise, j).unwrap();
                results[i].iae[j] = article_value(m, TableMetric::Iae, j).unwrap();
                results[i].itae[j] = article_value(m, TableMetric::Itae, j).unwrap();
                results[i].st[j] = article_value(m, TableMetric::St, j).unwrap();
            }
        }
        // Make one cell differ: ITAE joint 2, Proposed worst.
        results[0].itae[1] = 10.0;
        let checks = check_rankings(&results, 0.01).unwrap();
        for (k, c) in checks.iter().enumerate() {
            assert_eq!(c.metric, TableMetric::ALL[k / 2]);
            assert_eq!(c.joint, k % 2);
            assert_eq!(c.holds, !(c.metric == TableMetric::Itae && c.joint == 1));
        }
    }
}
