use super::{ReachingContext, ReachingLaw};
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::SVector;

/// Parameters of the boundary-layer (saturation) reaching law.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct BoundaryLayerParams<T> {
    /// Φ > 0, the boundary layer's half-width.
    pub phi: T,
    /// k ≥ 0, the optional proportional rate (0: the pure saturation law).
    pub k: T,
}

/// The boundary-layer law ṡ = −K sat(s/Φ) − k s, sat(x) = clamp(x, −1, 1): the
/// classical boundary layer of Slotine & Sastry ("Tracking control of non-linear systems
/// using sliding surfaces, with application to robot manipulators", Int. J. Control
/// 38(2), 1983), which replaces sgn(s) by sat(s/Φ) inside the layer |s| ≤ Φ.
///
/// K is the switching gain from the adaptation. With |F̃| ≤ δ the law reaches the band
/// b = Φδ/(K + kΦ) when δ < K + kΦ, b = (δ − K)/k when δ ≥ K + kΦ and k > 0, and claims
/// nothing otherwise: g(x) = K min(x/Φ, 1) + k x exceeds δ exactly for x > b (worked out in the
/// `verify` guarantee, which also gives the closed-form reaching time).
///
/// Assumption: Γ = ∂s/∂e2 > 0; inside the layer the law is linear (a first-order filter
/// of bandwidth K/Φ + k), so s settles to the band rather than to 0.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "BoundaryLayerParams<T>", into = "BoundaryLayerParams<T>")
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct BoundaryLayerReachingLaw<T> {
    p: BoundaryLayerParams<T>,
}

impl<T: Real> BoundaryLayerReachingLaw<T> {
    /// Validates Φ > 0 and k ≥ 0.
    pub fn new(p: BoundaryLayerParams<T>) -> Result<Self, ParamError> {
        check::positive("Φ", p.phi)?;
        check::non_negative("k", p.k)?;
        Ok(Self { p })
    }

    /// The parameters.
    pub fn params(&self) -> &BoundaryLayerParams<T> {
        &self.p
    }

    /// sat(s/Φ) ∈ [−1, 1]: the regressor Y = −∂ṡ/∂K.
    #[inline]
    pub fn saturation(&self, s: T) -> T {
        (s / self.p.phi).clamp(-T::one(), T::one())
    }
}

validated_params!(impl[T: Real] BoundaryLayerReachingLaw<T> => BoundaryLayerParams<T>, p);

impl<T: Real, const N: usize> ReachingLaw<T, N> for BoundaryLayerReachingLaw<T> {
    type State = ();

    /// Slotine & Sastry (1983): ṡᵢ = −Kᵢ sat(sᵢ/Φ) − k sᵢ.
    fn rate(&self, s: &SVector<T, N>, ctx: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        SVector::from_fn(|i, _| -ctx.gain[i] * self.saturation(s[i]) - self.p.k * s[i])
    }

    /// Yᵢ = sat(sᵢ/Φ).
    fn gain_regressor(&self, s: &SVector<T, N>, _: &ReachingContext<'_, T, N>) -> SVector<T, N> {
        s.map(|si| self.saturation(si))
    }
}
