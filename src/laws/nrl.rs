use super::{ReachingContext, ReachingLaw, Switching};
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// What X in Eq. (31) measures (paper-notes #3: the article does not define it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum NrlMeasure {
    /// X = ‖e1‖₂, the same for every joint (best fit).
    #[default]
    PositionErrorNorm,
    /// Xᵢ = |e1ᵢ|, per joint.
    JointPositionError,
    /// Xᵢ = |sᵢ|, per joint.
    SlidingVariable,
    /// X = ‖(e1, e2)‖₂.
    ErrorNorm,
    /// X = ‖(q, q̇)‖₂, the system state.
    StateNorm,
}

/// Parameters of the NRL, Eq. (31).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NrlParams<T> {
    /// k3 > 0, the proportional rate (§5: 5).
    pub k3: T,
    /// The power of |X| (printed: 2), > 0.
    pub power: T,
    /// What X is.
    pub measure: NrlMeasure,
    /// The switching function (sgn in Eq. 31).
    pub switching: Switching<T>,
}

/// The novel reaching law (NRL) of Eq. (31): ṡ = −K |X|^2 sgn(s) − k3 s.
///
/// The gain K is k2 of Eq. (31) (§5: 1).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "NrlParams<T>", into = "NrlParams<T>")
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NovelReachingLaw<T> {
    p: NrlParams<T>,
}

impl<T: Real> NovelReachingLaw<T> {
    /// Validates k3 > 0, power > 0 and the switching function.
    pub fn new(p: NrlParams<T>) -> Result<Self, ParamError> {
        check::positive("k3", p.k3)?;
        check::positive("power", p.power)?;
        p.switching.validate()?;
        Ok(Self { p })
    }

    /// The parameters.
    pub fn params(&self) -> &NrlParams<T> {
        &self.p
    }

    /// |Xᵢ| for joint `i`.
    fn measure<const N: usize>(
        &self,
        i: usize,
        s: &SVector<T, N>,
        ctx: &ReachingContext<'_, T, N>,
    ) -> T {
        let e = ctx.error;
        match self.p.measure {
            NrlMeasure::PositionErrorNorm => e.e1.norm(),
            NrlMeasure::JointPositionError => e.e1[i].abs(),
            NrlMeasure::SlidingVariable => s[i].abs(),
            NrlMeasure::ErrorNorm => (e.e1.norm_squared() + e.e2.norm_squared()).sqrt(),
            NrlMeasure::StateNorm => {
                (ctx.state.q.norm_squared() + ctx.state.qd.norm_squared()).sqrt()
            }
        }
    }
}

validated_params!(impl[T: Real] NovelReachingLaw<T> => NrlParams<T>, p);

impl<T: Real, const N: usize> ReachingLaw<T, N> for NovelReachingLaw<T> {
    type State = ();

    /// Eq. (31): ṡᵢ = −Kᵢ |Xᵢ|^power sw(sᵢ) − k3 sᵢ.
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| {
            let x = self.measure(i, s, ctx).powf(self.p.power);
            -ctx.gain[i] * x * self.p.switching.apply(s[i]) - self.p.k3 * s[i]
        })
    }
}
