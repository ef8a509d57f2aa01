//! What a check's case strategy draws: `n` deterministic samples, and the assertion that
//! a drawn quantity fills its documented range (both ends, within a tenth of its width).

#![allow(dead_code, reason = "each test file uses the helpers it needs")]

use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

/// `n` values of `strategy` from proptest's deterministic runner.
pub fn sample<S: Strategy>(strategy: &S, n: usize) -> Vec<S::Value> {
    let mut runner = TestRunner::deterministic();
    (0..n)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect()
}

/// Every value in [lo, hi], and the smallest and largest within 10 % of its ends.
pub fn spans(what: &str, values: impl IntoIterator<Item = f64>, lo: f64, hi: f64) {
    let (min, max) = values
        .into_iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
    assert!(
        min >= lo && max <= hi,
        "{what}: [{min}, {max}] outside [{lo}, {hi}]"
    );
    let w = hi - lo;
    assert!(
        min < lo + 0.1 * w && max > hi - 0.1 * w,
        "{what}: [{min}, {max}] only"
    );
}

/// Every joint's value of the vector `f` picks from each case.
pub fn joints<C, const N: usize>(
    cases: &[C],
    f: impl Fn(&C) -> nalgebra::SVector<f64, N>,
) -> Vec<f64> {
    cases.iter().flat_map(|c| f(c).data.0[0]).collect()
}
