//! Generic explicit Runge–Kutta integrators over any [`OdeState`].
//!
//! The closed loop, the verification harness and the analytic test systems share these.

use crate::error::{ParamError, check};
use crate::scalar::{Real, lit, to_f64};
pub use crate::state::OdeState;

/// One classical Runge–Kutta step of order 4 (Kutta 1901): y(t + h) from y(t).
pub fn rk4_step<T: Real, S: OdeState<T>, E>(
    f: &mut impl FnMut(T, &S) -> Result<S, E>,
    t: T,
    y: &S,
    h: T,
) -> Result<S, E> {
    let k1 = f(t, y)?;
    rk4_step_from(f, t, y, h, &k1)
}

/// [`rk4_step`] given its first stage k1 = f(t, y), e.g. the evaluation a simulator
/// already made at (t, y) to record it.
pub fn rk4_step_from<T: Real, S: OdeState<T>, E>(
    f: &mut impl FnMut(T, &S) -> Result<S, E>,
    t: T,
    y: &S,
    h: T,
    k1: &S,
) -> Result<S, E> {
    let half = h * lit(0.5);
    let k2 = f(t + half, &y.axpy(half, k1))?;
    let k3 = f(t + half, &y.axpy(half, &k2))?;
    let k4 = f(t + h, &y.axpy(h, &k3))?;
    let sixth = h / lit(6.0);
    Ok(y.axpy(sixth, k1)
        .axpy(sixth * lit(2.0), &k2)
        .axpy(sixth * lit(2.0), &k3)
        .axpy(sixth, &k4))
}

/// Error-control settings of the adaptive integrator.
///
/// A plain record: [`validate`](Self::validate) holds its one rule set, applied by every
/// consumer ([`SimConfig::new`](super::SimConfig::new), [`DormandPrince::new`]), so a
/// deserialised or literal value is checked wherever it is used.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Tolerances<T> {
    /// Relative tolerance.
    pub rtol: T,
    /// Absolute tolerance.
    pub atol: T,
    /// First trial step.
    pub initial_step: T,
    /// Smallest step allowed before giving up (step-size collapse, e.g. at a sgn switch).
    pub min_step: T,
    /// Largest step allowed.
    pub max_step: T,
}

impl<T: Real> Tolerances<T> {
    /// Every field finite and > 0, and `min_step ≤ max_step` (zero tolerances or a zero
    /// minimum step would let the step size shrink forever instead of failing).
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive("rtol", self.rtol)?;
        check::positive("atol", self.atol)?;
        check::positive("initial_step", self.initial_step)?;
        check::positive("min_step", self.min_step)?;
        check::positive("max_step", self.max_step)?;
        if self.min_step > self.max_step {
            return Err(ParamError {
                name: "min_step",
                value: to_f64(self.min_step),
                requirement: "<= max_step",
            });
        }
        Ok(())
    }
}

/// Statistics of an adaptive integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct StepStats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
}

/// Why an adaptive integration stopped.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum AdaptiveFailure<T, S, E> {
    /// The right-hand side failed.
    Rhs {
        /// Time of the failing evaluation's step start.
        t: T,
        /// State at the step start.
        y: S,
        /// The right-hand side's error.
        error: E,
    },
    /// The step size fell below `min_step`.
    StepSizeUnderflow {
        /// Time reached.
        t: T,
        /// State reached.
        y: S,
        /// The step that was still rejected.
        h: T,
    },
    /// The step limit ([`DormandPrince::with_step_limit`]) was reached before t1.
    StepLimit {
        /// Time reached.
        t: T,
        /// State reached.
        y: S,
        /// The limit: steps tried, accepted and rejected, since the integrator was made.
        steps: usize,
    },
}

// Dormand & Prince (1980), "A family of embedded Runge-Kutta formulae",
// J. Comput. Appl. Math. 6(1), Table 2 (the 5(4) pair known as DOPRI5).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// e = b (5th order) − b̂ (4th order).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// One Dormand–Prince 5(4) step with first-same-as-last: given k1 = f(t, y), returns
/// (y(t + h), k7 = f(t + h, y(t + h)), the error estimate y5 − y4 as a state).
fn dopri5_step<T: Real, S: OdeState<T>, E>(
    f: &mut impl FnMut(T, &S) -> Result<S, E>,
    t: T,
    y: &S,
    h: T,
    k1: &S,
) -> Result<(S, S, S), E> {
    let c = |x: f64| h * lit::<T>(x);
    let k2 = f(t + c(C2), &y.axpy(c(A21), k1))?;
    let k3 = f(t + c(C3), &y.axpy(c(A31), k1).axpy(c(A32), &k2))?;
    let k4 = f(
        t + c(C4),
        &y.axpy(c(A41), k1).axpy(c(A42), &k2).axpy(c(A43), &k3),
    )?;
    let y5s = y
        .axpy(c(A51), k1)
        .axpy(c(A52), &k2)
        .axpy(c(A53), &k3)
        .axpy(c(A54), &k4);
    let k5 = f(t + c(C5), &y5s)?;
    let y6s = y
        .axpy(c(A61), k1)
        .axpy(c(A62), &k2)
        .axpy(c(A63), &k3)
        .axpy(c(A64), &k4)
        .axpy(c(A65), &k5);
    let k6 = f(t + h, &y6s)?;
    let y_new = y
        .axpy(c(B1), k1)
        .axpy(c(B3), &k3)
        .axpy(c(B4), &k4)
        .axpy(c(B5), &k5)
        .axpy(c(B6), &k6);
    let k7 = f(t + h, &y_new)?;
    let err = S::zero()
        .axpy(c(E1), k1)
        .axpy(c(E3), &k3)
        .axpy(c(E4), &k4)
        .axpy(c(E5), &k5)
        .axpy(c(E6), &k6)
        .axpy(c(E7), &k7);
    Ok((y_new, k7, err))
}

/// RMS of errᵢ / (atol + rtol · max(|y0ᵢ|, |y1ᵢ|)) (Hairer, Nørsett & Wanner,
/// Solving ODEs I, §II.4, Eq. 4.11).
fn scaled_rms<T: Real, S: OdeState<T>>(err: &S, y0: &S, y1: &S, tol: &Tolerances<T>) -> T {
    let mut sum = T::zero();
    let mut n = T::zero();
    for ((e, a), b) in err.values().zip(y0.values()).zip(y1.values()) {
        let sc = tol.atol + tol.rtol * a.abs().max(b.abs());
        sum += (e / sc) * (e / sc);
        n += T::one();
    }
    (sum / n.max(T::one())).sqrt()
}

/// An adaptive Dormand–Prince 5(4) integrator that keeps its step size and FSAL stage
/// between calls; [`advance`](Self::advance) lands exactly on the requested time.
#[derive(Debug, Clone, Copy)]
pub struct DormandPrince<T, S> {
    tol: Tolerances<T>,
    h: T,
    k1: Option<S>,
    stats: StepStats,
    step_limit: Option<usize>,
}

impl<T: Real, S: OdeState<T>> DormandPrince<T, S> {
    /// A new integrator, with its tolerances validated ([`Tolerances::validate`]).
    pub fn new(tol: Tolerances<T>) -> Result<Self, ParamError> {
        tol.validate()?;
        Ok(Self::prevalidated(tol))
    }

    /// For tolerances already checked (a [`SimConfig`](super::SimConfig)'s).
    pub(crate) fn prevalidated(tol: Tolerances<T>) -> Self {
        Self {
            tol,
            h: tol.initial_step,
            k1: None,
            stats: StepStats::default(),
            step_limit: None,
        }
    }

    /// Fails with [`AdaptiveFailure::StepLimit`] once `steps` steps (accepted and
    /// rejected, counted since the integrator was made) have been tried: a stiff or
    /// broken right-hand side can otherwise shrink the step towards `min_step` and crawl
    /// for hours without failing. No limit by default.
    pub fn with_step_limit(mut self, steps: usize) -> Self {
        self.step_limit = Some(steps);
        self
    }

    /// Accepted/rejected step counts so far.
    pub fn stats(&self) -> StepStats {
        self.stats
    }

    /// Integrates y from t0 to t1 (> t0).
    ///
    /// Step control: h ← h · clamp(0.9 · err^{−1/5}, 0.2, 5) (Hairer et al. §II.4).
    pub fn advance<E>(
        &mut self,
        f: &mut impl FnMut(T, &S) -> Result<S, E>,
        t0: T,
        y0: S,
        t1: T,
    ) -> Result<S, AdaptiveFailure<T, S, E>> {
        let mut t = t0;
        let mut y = y0;
        let mut k1 = match self.k1 {
            Some(k) => k,
            None => f(t, &y).map_err(|error| AdaptiveFailure::Rhs { t, y, error })?,
        };
        let eps = (t1 - t0).abs() * lit(1e-12);
        while t1 - t > eps {
            if self
                .step_limit
                .is_some_and(|m| self.stats.accepted + self.stats.rejected >= m)
            {
                self.k1 = None;
                let steps = self.stats.accepted + self.stats.rejected;
                return Err(AdaptiveFailure::StepLimit { t, y, steps });
            }
            let last = self.h >= t1 - t;
            let h = if last { t1 - t } else { self.h };
            // A step below t's resolution would never advance t: fail, not spin.
            if t + h == t {
                self.k1 = None;
                return Err(AdaptiveFailure::StepSizeUnderflow { t, y, h });
            }
            let (y_new, k7, err) = dopri5_step(f, t, &y, h, &k1)
                .map_err(|error| AdaptiveFailure::Rhs { t, y, error })?;
            let e = scaled_rms(&err, &y, &y_new, &self.tol);
            let factor = if e.is_finite() {
                (lit::<T>(0.9) * e.max(lit(1e-10)).powf(lit(-0.2))).clamp(lit(0.2), lit(5.0))
            } else {
                lit(0.2)
            };
            if e <= T::one() {
                t = if last { t1 } else { t + h };
                y = y_new;
                k1 = k7;
                self.stats.accepted += 1;
                // A shortened final step says nothing about the step size the
                // solution needs: keep the previous one in that case.
                if !last || factor < T::one() {
                    self.h = (h * factor).min(self.tol.max_step);
                }
            } else {
                self.stats.rejected += 1;
                self.h = h * factor;
                if self.h < self.tol.min_step {
                    self.k1 = None;
                    return Err(AdaptiveFailure::StepSizeUnderflow { t, y, h: self.h });
                }
            }
        }
        self.k1 = Some(k1);
        Ok(y)
    }
}
