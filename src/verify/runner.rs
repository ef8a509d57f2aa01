//! Runs a pointwise check over proptest-generated cases and turns the shrunk failure
//! into a [`Counterexample`].

use super::counterexample::{Counterexample, Property, Relation, Report};
use crate::error::ParamError;
use core::cell::RefCell;
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestError, TestRunner};
use std::boxed::Box;
use std::format;
use thiserror::Error;

/// Why a check did not pass.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum VerifyError {
    /// A case on which the claim fails (shrunk by proptest).
    #[error("{0}")]
    Counterexample(Box<Counterexample>),
    /// The check's configuration is invalid (nothing was run).
    #[error("invalid check configuration: {0}")]
    Config(#[from] ParamError),
}

impl VerifyError {
    /// The counterexample, if that is why the check failed.
    pub fn counterexample(&self) -> Option<&Counterexample> {
        match self {
            Self::Counterexample(c) => Some(c),
            Self::Config(_) => None,
        }
    }
}

impl From<Counterexample> for VerifyError {
    fn from(c: Counterexample) -> Self {
        Self::Counterexample(Box::new(c))
    }
}

/// The number of cases to run: `PROPTEST_CASES` if set (and a number), else `default`.
///
/// proptest's `Config::with_cases(n)` overrides the variable; the crate's checks and tests
/// use this instead so that `PROPTEST_CASES=10000 cargo test` raises every count.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or(default)
}

/// Shrinking re-runs simulations: at most this many shrink steps…
const MAX_SHRINK_ITERS: u32 = 2048;
/// …and this long (ms) per failure.
const MAX_SHRINK_TIME_MS: u32 = 20_000;

/// The proptest configuration of [`run_cases`]: `cases` cases from the fixed seed, no
/// regression files (library runs leave nothing behind), shrinking capped.
fn runner_config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        max_shrink_iters: MAX_SHRINK_ITERS,
        max_shrink_time: MAX_SHRINK_TIME_MS,
        ..Config::default()
    }
}

/// Runs `check` on `cases` values of `strategy` drawn from the seeded RNG `seed`
/// (reproducible), each check recording its slack in a [`Report`]. On failure, proptest
/// shrinks the input and the minimal one's [`Counterexample`] is returned.
///
/// `check` runs under `catch_unwind`: a panic in the code under test is reported as a
/// counterexample to [`Property::Harness`] with the panic message.
pub fn run_cases<S: Strategy>(
    cases: u32,
    seed: u64,
    strategy: &S,
    check: impl Fn(&S::Value, &mut Report) -> Result<(), Counterexample>,
) -> Result<Report, VerifyError> {
    if cases == 0 {
        return Err(ParamError {
            name: "cases",
            value: 0.0,
            requirement: ">= 1",
        }
        .into());
    }
    let mut runner = TestRunner::new(runner_config(cases, seed));
    let report = RefCell::new(Report::default());
    let outcome = runner.run(strategy, |value| {
        let mut local = Report::default();
        match check(&value, &mut local) {
            Ok(()) => {
                report.borrow_mut().merge(&local);
                Ok(())
            }
            Err(c) => Err(TestCaseError::fail(c.to_string())),
        }
    });
    match outcome {
        Ok(()) => {
            let mut report = report.into_inner();
            report.cases = cases;
            Ok(report)
        }
        Err(TestError::Fail(reason, minimal)) => {
            let rerun = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                check(&minimal, &mut Report::default())
            }));
            Err(match rerun {
                Ok(Err(c)) => c.into(),
                _ => Counterexample::new(
                    Property::Harness,
                    ("failures", 1.0),
                    Relation::AtMost,
                    0.0,
                    "0",
                )
                .with("input", format!("{minimal:?}"))
                .note(format!("the check failed or panicked: {reason}"))
                .into(),
            })
        }
        Err(TestError::Abort(reason)) => Err(Counterexample::new(
            Property::Harness,
            ("aborted", 1.0),
            Relation::AtMost,
            0.0,
            "0",
        )
        .note(format!("proptest aborted the run: {reason}"))
        .into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The environment (PROPTEST_DISABLE_FAILURE_PERSISTENCE, PROPTEST_MAX_SHRINK_*) does
    /// not change what a library check does: no regression files, the shrink caps.
    #[test]
    fn the_runner_writes_no_files_and_caps_shrinking() {
        let config = runner_config(7, 42);
        assert_eq!(config.cases, 7);
        assert_eq!(config.rng_seed, RngSeed::Fixed(42));
        assert!(config.failure_persistence.is_none());
        assert_eq!(config.max_shrink_iters, 2048);
        assert_eq!(config.max_shrink_time, 20_000);
    }

    /// A check that always fails on a long vector: shrinking stops after the cap (the
    /// vector's shrinking alone would take thousands of steps).
    #[test]
    fn shrinking_stops_at_its_cap() {
        let calls = core::cell::Cell::new(0u32);
        let strategy = proptest::collection::vec(0u32..1000, 5000);
        let err = run_cases(1, 3, &strategy, |_, _| {
            calls.set(calls.get() + 1);
            Err(Counterexample::new(
                Property::Harness,
                ("x", 1.0),
                Relation::AtMost,
                0.0,
                "0",
            ))
        })
        .unwrap_err();
        assert!(err.counterexample().is_some(), "{err}");
        let n = calls.get();
        assert!(n > 100 && n <= 1 + MAX_SHRINK_ITERS + 1, "{n} calls");
    }
}
