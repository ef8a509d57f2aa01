//! The recorded time series of a closed-loop run: the plant's and reference's values at
//! each sample, and the named signals the controller's components expose.

use crate::context::SignalSink;
use crate::scalar::Real;
use nalgebra::SVector;
use std::borrow::Cow;
use std::vec::Vec;

/// One recorded instant of a run: what every closed loop has.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Sample<T: Real, const N: usize> {
    /// Time t.
    pub t: T,
    /// Joint positions q.
    pub q: SVector<T, N>,
    /// Joint velocities q̇.
    pub qd: SVector<T, N>,
    /// Desired positions q_d.
    pub q_d: SVector<T, N>,
    /// Desired velocities q̇_d.
    pub qd_d: SVector<T, N>,
    /// Applied control u: the torque that reached the plant
    /// ([`Controller::torque`](crate::controller::Controller::torque); the commanded u
    /// unless actuators stand between).
    pub u: SVector<T, N>,
}

impl<T: Real, const N: usize> Sample<T, N> {
    /// Position error e1 = q − q_d.
    pub fn e1(&self) -> SVector<T, N> {
        self.q - self.q_d
    }

    /// Velocity error e2 = q̇ − q̇_d.
    pub fn e2(&self) -> SVector<T, N> {
        self.qd - self.qd_d
    }
}

/// The name of the true lumped disturbance F = ẋ2 − Q(x) − P(x) u (Eq. 6), a signal the
/// simulator records beside the controller's.
pub const TRUE_DISTURBANCE: &str = "F";

/// One recorded sample with its named signals (dereferences to the [`Sample`]).
#[derive(Debug, Clone, Copy)]
pub struct SampleRef<'a, T: Real, const N: usize> {
    sample: &'a Sample<T, N>,
    names: &'a [Cow<'static, str>],
    values: &'a [SVector<T, N>],
}

impl<'a, T: Real, const N: usize> SampleRef<'a, T, N> {
    /// Signal `name` at this sample (`None` if it was not recorded).
    pub fn signal(&self, name: &str) -> Option<&'a SVector<T, N>> {
        let j = self.names.iter().position(|n| n == name)?;
        self.values.get(j)
    }
}

impl<T: Real, const N: usize> core::ops::Deref for SampleRef<'_, T, N> {
    type Target = Sample<T, N>;
    fn deref(&self) -> &Sample<T, N> {
        self.sample
    }
}

/// A recorded run: samples at the configured output interval, in time order, each with
/// the same named signals (one value per joint each).
///
/// Signals come from [`Controller::signals`](crate::controller::Controller::signals)
/// (for the composed SMC: `s`, `u_eq`, `u_sw`, `F_hat`, `K` and its parts' own, e.g. a
/// super-twisting law's `v`) and from the simulator (`F`, the true disturbance).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Trajectory<T: Real, const N: usize> {
    /// The samples.
    pub samples: Vec<Sample<T, N>>,
    /// The signal names, in recording order.
    signal_names: Vec<Cow<'static, str>>,
    /// The signal values: sample k's signal j at `k · names + j`.
    signal_values: Vec<SVector<T, N>>,
}

impl<T: Real, const N: usize> Trajectory<T, N> {
    /// An empty trajectory with room for `n` samples of `signals` signals each (the only
    /// allocations of a run).
    pub fn with_capacity(n: usize, signals: usize) -> Self {
        Self {
            samples: Vec::with_capacity(n),
            signal_names: Vec::with_capacity(signals),
            signal_values: Vec::with_capacity(n.saturating_mul(signals)),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// `true` when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// The last sample.
    pub fn last(&self) -> Option<&Sample<T, N>> {
        self.samples.last()
    }

    /// The recorded times.
    pub fn times(&self) -> impl Iterator<Item = T> + '_ {
        self.samples.iter().map(|s| s.t)
    }

    /// One scalar series, e.g. `traj.series(|s| s.u[0])`.
    pub fn series<'a>(
        &'a self,
        f: impl Fn(&Sample<T, N>) -> T + 'a,
    ) -> impl Iterator<Item = T> + 'a {
        self.samples.iter().map(f)
    }

    /// The samples with their signals, in time order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = SampleRef<'_, T, N>> + '_ {
        (0..self.len()).map(move |k| self.get(k).expect("k < len"))
    }

    /// Sample `k` with its signals.
    pub fn get(&self, k: usize) -> Option<SampleRef<'_, T, N>> {
        let m = self.signal_names.len();
        Some(SampleRef {
            sample: self.samples.get(k)?,
            names: &self.signal_names,
            values: self.signal_values.get(k * m..(k + 1) * m)?,
        })
    }

    /// The names of the recorded signals.
    pub fn signal_names(&self) -> impl Iterator<Item = &str> + '_ {
        self.signal_names.iter().map(|n| n.as_ref())
    }

    /// The position of signal `name` among the recorded ones.
    pub fn signal_index(&self, name: &str) -> Option<usize> {
        self.signal_names.iter().position(|n| n == name)
    }

    /// Signal `name` at every sample, in time order (`None` if it was not recorded).
    pub fn signal(&self, name: &str) -> Option<impl Iterator<Item = &SVector<T, N>> + '_> {
        let j = self.signal_index(name)?;
        let m = self.signal_names.len();
        Some(self.signal_values.iter().skip(j).step_by(m))
    }

    /// Signal `name` at sample `k`.
    pub fn signal_at(&self, name: &str, k: usize) -> Option<&SVector<T, N>> {
        let j = self.signal_index(name)?;
        self.signal_values.get(k * self.signal_names.len() + j)
    }

    /// Signal `name` at the last sample.
    pub fn last_signal(&self, name: &str) -> Option<&SVector<T, N>> {
        self.signal_at(name, self.len().checked_sub(1)?)
    }

    /// Appends a sample; `signals` is called with a sink that records its values. The
    /// first sample fixes the signal names; later samples must give the same signals in
    /// the same order (`false` if they do not, and nothing is appended).
    pub fn push(
        &mut self,
        sample: Sample<T, N>,
        signals: impl FnOnce(&mut dyn SignalSink<T, N>),
    ) -> bool {
        let start = self.signal_values.len();
        let mut sink = Recording {
            traj: self,
            next: 0,
            consistent: true,
        };
        signals(&mut sink);
        let (next, consistent) = (sink.next, sink.consistent);
        // The first sample names its signals as it sends them, so only a later one can
        // differ: the sink refuses an unknown or out-of-order name, and one left out shows
        // as fewer values than names.
        if !consistent || next != self.signal_names.len() {
            self.signal_values.truncate(start);
            return false;
        }
        self.samples.push(sample);
        true
    }
}

impl<T: Real, const N: usize> Default for Trajectory<T, N> {
    /// An empty trajectory with no room reserved.
    fn default() -> Self {
        Self {
            samples: Vec::new(),
            signal_names: Vec::new(),
            signal_values: Vec::new(),
        }
    }
}

/// The sink [`Trajectory::push`] hands to the signal sources.
struct Recording<'a, T: Real, const N: usize> {
    traj: &'a mut Trajectory<T, N>,
    next: usize,
    consistent: bool,
}

impl<T: Real, const N: usize> SignalSink<T, N> for Recording<'_, T, N> {
    fn signal(&mut self, name: &'static str, value: &SVector<T, N>) {
        let names = &mut self.traj.signal_names;
        if self.traj.samples.is_empty() {
            names.push(Cow::Borrowed(name));
        } else if names.get(self.next).is_none_or(|n| n != name) {
            self.consistent = false;
            return;
        }
        self.next += 1;
        self.traj.signal_values.push(*value);
    }
}
