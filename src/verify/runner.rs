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
    let config = Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        // Library runs leave no regression files behind.
        failure_persistence: None,
        // Shrinking re-runs simulations: cap it (iterations and 20 s).
        max_shrink_iters: 2048,
        max_shrink_time: 20_000,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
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
