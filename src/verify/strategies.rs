//! proptest strategies for the quantities the stability claims quantify over.
//!
//! Magnitudes are drawn log-uniformly so that tiny (|s| ~ 1e-9) and large (|s| ~ 1e3)
//! values are as likely as moderate ones; the range's endpoints and the worst-case
//! disturbance directions (±bound) are drawn explicitly as well.

use super::harness::DisturbanceSignal;
use crate::plants::{ModelUncertainty, TwoLinkParams};
use crate::state::{JointState, TrackingError};
use nalgebra::SVector;
use proptest::prelude::*;

/// A magnitude in [min, max] (0 < min ≤ max), log-uniform, with min and max themselves
/// drawn one time in eight each. Shrinks towards 1 when 1 is in range.
///
/// # Panics
/// Unless 0 < `min` ≤ `max` (like proptest's own empty ranges: a test-construction error;
/// the checkers validate their configurations into a [`ParamError`](crate::ParamError)
/// first).
pub fn magnitude(min: f64, max: f64) -> BoxedStrategy<f64> {
    assert!(
        min > 0.0 && min <= max,
        "magnitude range must satisfy 0 < min <= max"
    );
    if min == max {
        return Just(min).boxed();
    }
    prop_oneof![
        6 => (min.ln()..=max.ln()).prop_map(f64::exp),
        1 => Just(min),
        1 => Just(max),
    ]
    .boxed()
}

/// A sliding-variable value with |s| in [min_abs, max_abs], either sign.
pub fn sliding_value(min_abs: f64, max_abs: f64) -> impl Strategy<Value = f64> {
    (any::<bool>(), magnitude(min_abs, max_abs)).prop_map(|(neg, m)| if neg { -m } else { m })
}

/// A sliding vector s, each |sᵢ| in [min_abs, max_abs] (default use: 1e-9 to 1e3).
pub fn sliding_vector<const N: usize>(
    min_abs: f64,
    max_abs: f64,
) -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(sliding_value(min_abs, max_abs)).prop_map(SVector::from)
}

/// A sliding vector whose entries all satisfy |sᵢ| > `band` (up to `max_abs`).
pub fn sliding_vector_outside<const N: usize>(
    band: f64,
    max_abs: f64,
) -> impl Strategy<Value = SVector<f64, N>> {
    // Strictly outside: the smallest magnitude is the next float above the band.
    let min = if band > 0.0 {
        band * (1.0 + 1e-12)
    } else {
        1e-9
    };
    sliding_vector(min, max_abs)
}

/// A sliding vector with every sᵢ > `level` (the literal gate of Eq. 17 adapts there).
pub fn sliding_vector_above<const N: usize>(
    level: f64,
    max_abs: f64,
) -> impl Strategy<Value = SVector<f64, N>> {
    let min = if level > 0.0 {
        level * (1.0 + 1e-12)
    } else {
        1e-9
    };
    proptest::array::uniform::<_, N>(magnitude(min, max_abs)).prop_map(SVector::from)
}

/// A positive gain in [min, max], log-uniform.
pub fn gain(min: f64, max: f64) -> BoxedStrategy<f64> {
    magnitude(min, max)
}

/// A fraction a ∈ [−1, 1] that scales a disturbance bound; ±1 (the worst cases) are drawn
/// one time in four each.
pub fn alignment() -> impl Strategy<Value = f64> {
    prop_oneof![2 => -1.0..=1.0_f64, 1 => Just(1.0), 1 => Just(-1.0)]
}

/// One [`alignment`] per joint.
pub fn alignment_vector<const N: usize>() -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(alignment()).prop_map(SVector::from)
}

/// A disturbance vector with |dᵢ| ≤ `bound` (the bound itself included).
pub fn bounded_vector<const N: usize>(bound: f64) -> impl Strategy<Value = SVector<f64, N>> {
    alignment_vector::<N>().prop_map(move |a| a * bound)
}

/// A time signal with |F̃(t)| ≤ δ (as a fraction of δ): adversarial δ·sgn(s), constant,
/// or sinusoidal with ω in `omega` (rad per unit of time).
pub fn disturbance_signal(omega: (f64, f64)) -> impl Strategy<Value = DisturbanceSignal> {
    prop_oneof![
        2 => Just(DisturbanceSignal::Adversarial),
        1 => alignment().prop_map(DisturbanceSignal::Constant),
        1 => (alignment(), omega.0..=omega.1, 0.0..core::f64::consts::TAU).prop_map(
            |(amplitude, omega, phase)| DisturbanceSignal::Sinusoid { amplitude, omega, phase }
        ),
    ]
}

fn symmetric_vector<const N: usize>(max: f64) -> impl Strategy<Value = SVector<f64, N>> {
    proptest::array::uniform::<_, N>(-max..=max).prop_map(SVector::from)
}

/// Tracking errors with |e1ᵢ|, |e2ᵢ| ≤ `max`.
pub fn tracking_error<const N: usize>(max: f64) -> impl Strategy<Value = TrackingError<f64, N>> {
    (symmetric_vector::<N>(max), symmetric_vector::<N>(max))
        .prop_map(|(e1, e2)| TrackingError { e1, e2 })
}

/// Joint states with |qᵢ| ≤ `q_max`, |q̇ᵢ| ≤ `qd_max`.
pub fn joint_state<const N: usize>(
    q_max: f64,
    qd_max: f64,
) -> impl Strategy<Value = JointState<f64, N>> {
    (symmetric_vector::<N>(q_max), symmetric_vector::<N>(qd_max))
        .prop_map(|(q, qd)| JointState { q, qd })
}

/// Relative model errors α_M, α_C, α_G each in [−`max_relative`, `max_relative`]
/// (`max_relative` < 1 so the true M stays positive definite).
///
/// # Panics
/// Unless 0 ≤ `max_relative` < 1.
pub fn model_uncertainty(max_relative: f64) -> impl Strategy<Value = ModelUncertainty<f64>> {
    assert!(
        (0.0..1.0).contains(&max_relative),
        "max_relative must be in [0, 1)"
    );
    let r = max_relative;
    (-r..=r, -r..=r, -r..=r)
        .prop_map(|(m, c, g)| ModelUncertainty::new(m, c, g).expect("|α| < 1 keeps 1 + α_M > 0"))
}

/// The 2-DOF arm's parameters with every physical constant (m1, m2, r1, r2, j1, j2) scaled
/// by an independent factor in [1 − `relative`, 1 + `relative`] (g kept).
///
/// # Panics
/// Unless 0 ≤ `relative` < 1.
pub fn two_link_params(
    nominal: TwoLinkParams<f64>,
    relative: f64,
) -> impl Strategy<Value = TwoLinkParams<f64>> {
    assert!((0.0..1.0).contains(&relative), "relative must be in [0, 1)");
    let f = move || (1.0 - relative)..=(1.0 + relative);
    (f(), f(), f(), f(), f(), f()).prop_map(move |(a, b, c, d, e, g)| TwoLinkParams {
        m1: nominal.m1 * a,
        m2: nominal.m2 * b,
        r1: nominal.r1 * c,
        r2: nominal.r2 * d,
        j1: nominal.j1 * e,
        j2: nominal.j2 * g,
        ..nominal
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;

    fn draws<S: Strategy>(strategy: S, n: usize) -> std::vec::Vec<S::Value> {
        let mut runner = TestRunner::deterministic();
        (0..n)
            .map(|_| strategy.new_tree(&mut runner).unwrap().current())
            .collect()
    }

    fn share(values: &[f64], pred: impl Fn(f64) -> bool) -> f64 {
        values.iter().filter(|&&x| pred(x)).count() as f64 / values.len() as f64
    }

    /// Every value in [lo, hi], both ends approached within 5 % of the width.
    fn spans(name: &str, values: &[f64], lo: f64, hi: f64) {
        let min = values.iter().copied().fold(f64::INFINITY, f64::min);
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(
            min >= lo && max <= hi,
            "{name}: [{min}, {max}] outside [{lo}, {hi}]"
        );
        let near = 0.05 * (hi - lo);
        assert!(
            min < lo + near && max > hi - near,
            "{name}: only [{min}, {max}]"
        );
    }

    #[test]
    fn magnitudes_are_log_uniform_with_both_ends_drawn() {
        let m = draws(magnitude(1e-3, 1e3), 4000);
        assert!(m.iter().all(|&x| (1e-3..=1e3).contains(&x)));
        // One in eight each: the ends themselves.
        for end in [1e-3, 1e3] {
            let p = share(&m, |x| x == end);
            assert!((p - 0.125).abs() < 0.03, "{end}: {p}");
        }
        // Log-uniform in between: as many below 1 as above, a sixth per decade.
        let inner: std::vec::Vec<f64> = m.into_iter().filter(|&x| x > 1e-3 && x < 1e3).collect();
        assert!((share(&inner, |x| x < 1.0) - 0.5).abs() < 0.05);
        assert!((share(&inner, |x| x > 100.0) - 1.0 / 6.0).abs() < 0.04);
        assert!(draws(magnitude(2.0, 2.0), 20).iter().all(|&x| x == 2.0));
    }

    #[test]
    fn sliding_values_take_both_signs_and_stay_outside_or_above_their_level() {
        let s = draws(sliding_value(1e-2, 10.0), 2000);
        assert!(s.iter().all(|x| (1e-2..=10.0).contains(&x.abs())));
        assert!((share(&s, |x| x < 0.0) - 0.5).abs() < 0.05);
        let outside: std::vec::Vec<f64> = draws(sliding_vector_outside::<2>(0.5, 10.0), 1000)
            .iter()
            .flat_map(|v| v.iter().copied().collect::<std::vec::Vec<_>>())
            .collect();
        assert!(outside.iter().all(|x| x.abs() > 0.5 && x.abs() <= 10.0));
        assert!(outside.iter().any(|&x| x < 0.0) && outside.iter().any(|&x| x > 0.0));
        assert!(outside.iter().any(|x| x.abs() == 0.5 * (1.0 + 1e-12)));
        let above: std::vec::Vec<f64> = draws(sliding_vector_above::<2>(0.5, 10.0), 1000)
            .iter()
            .flat_map(|v| v.iter().copied().collect::<std::vec::Vec<_>>())
            .collect();
        assert!(above.iter().all(|&x| x > 0.5 && x <= 10.0));
        assert!(
            above.contains(&(0.5 * (1.0 + 1e-12))),
            "the level's next value is drawn"
        );
        // No band or level: from 1e-9.
        for v in [
            draws(sliding_vector_outside::<1>(0.0, 1.0), 400),
            draws(sliding_vector_above::<1>(0.0, 1.0), 400),
        ] {
            let x: std::vec::Vec<f64> = v.iter().map(|v| v[0].abs()).collect();
            assert!(x.iter().all(|&x| (1e-9..=1.0).contains(&x)));
            assert!(x.contains(&1e-9));
        }
    }

    #[test]
    fn alignments_and_bounded_vectors_draw_the_worst_cases() {
        let a = draws(alignment(), 4000);
        assert!(a.iter().all(|x| (-1.0..=1.0).contains(x)));
        for end in [-1.0, 1.0] {
            let p = share(&a, |x| x == end);
            assert!((p - 0.25).abs() < 0.03, "{end}: {p}");
        }
        let d: std::vec::Vec<f64> = draws(bounded_vector::<3>(3.0), 500)
            .iter()
            .flat_map(|v| v.iter().copied().collect::<std::vec::Vec<_>>())
            .collect();
        spans("d", &d, -3.0, 3.0);
        assert!(d.contains(&3.0) && d.contains(&-3.0));
    }

    #[test]
    fn disturbance_signals_draw_every_kind_in_range() {
        let signals = draws(disturbance_signal((0.5, 2.0)), 2000);
        let (mut adversarial, mut constant, mut omegas, mut phases) = (0, 0, vec![], vec![]);
        for s in &signals {
            match *s {
                DisturbanceSignal::Adversarial => adversarial += 1,
                DisturbanceSignal::Constant(a) => {
                    assert!((-1.0..=1.0).contains(&a));
                    constant += 1;
                }
                DisturbanceSignal::Sinusoid {
                    amplitude,
                    omega,
                    phase,
                } => {
                    assert!((-1.0..=1.0).contains(&amplitude));
                    omegas.push(omega);
                    phases.push(phase);
                }
            }
        }
        let n = signals.len() as f64;
        assert!((f64::from(adversarial) / n - 0.5).abs() < 0.05);
        assert!((f64::from(constant) / n - 0.25).abs() < 0.05);
        spans("ω", &omegas, 0.5, 2.0);
        spans("φ", &phases, 0.0, core::f64::consts::TAU);
    }

    #[test]
    fn errors_states_and_model_errors_span_their_ranges() {
        let errors = draws(tracking_error::<2>(2.0), 500);
        let e1: std::vec::Vec<f64> = errors.iter().flat_map(|e| [e.e1[0], e.e1[1]]).collect();
        let e2: std::vec::Vec<f64> = errors.iter().flat_map(|e| [e.e2[0], e.e2[1]]).collect();
        spans("e1", &e1, -2.0, 2.0);
        spans("e2", &e2, -2.0, 2.0);
        let states = draws(joint_state::<2>(3.0, 5.0), 500);
        let q: std::vec::Vec<f64> = states.iter().flat_map(|x| [x.q[0], x.q[1]]).collect();
        let qd: std::vec::Vec<f64> = states.iter().flat_map(|x| [x.qd[0], x.qd[1]]).collect();
        spans("q", &q, -3.0, 3.0);
        spans("q̇", &qd, -5.0, 5.0);
        let alphas = draws(model_uncertainty(0.3), 500);
        spans(
            "α_M",
            &alphas.iter().map(|a| a.mass).collect::<std::vec::Vec<_>>(),
            -0.3,
            0.3,
        );
        spans(
            "α_C",
            &alphas
                .iter()
                .map(|a| a.coriolis)
                .collect::<std::vec::Vec<_>>(),
            -0.3,
            0.3,
        );
        spans(
            "α_G",
            &alphas
                .iter()
                .map(|a| a.gravity)
                .collect::<std::vec::Vec<_>>(),
            -0.3,
            0.3,
        );
    }

    /// Each physical constant of the arm has its own factor in [1 − r, 1 + r] (both ends
    /// approached), the six factors differ within a draw, and g is kept.
    #[test]
    fn arm_parameters_are_scaled_one_by_one() {
        let nominal = TwoLinkParams::<f64>::paper();
        let draws = draws(two_link_params(nominal, 0.2), 600);
        type Field = fn(&TwoLinkParams<f64>) -> f64;
        let fields: [(&str, Field); 6] = [
            ("m1", |p| p.m1),
            ("m2", |p| p.m2),
            ("r1", |p| p.r1),
            ("r2", |p| p.r2),
            ("j1", |p| p.j1),
            ("j2", |p| p.j2),
        ];
        for (name, field) in fields {
            let ratios: std::vec::Vec<f64> =
                draws.iter().map(|p| field(p) / field(&nominal)).collect();
            spans(name, &ratios, 0.8 * (1.0 - 1e-12), 1.2 * (1.0 + 1e-12));
        }
        for p in &draws {
            assert_eq!(p.g, nominal.g);
            let ratios = fields.map(|(_, field)| field(p) / field(&nominal));
            assert!(ratios.iter().any(|&r| r != ratios[0]), "{ratios:?}");
        }
    }
}
