//! Switching functions: sgn(s), tanh(Λs) (Eq. 28) and the boundary-layer saturation.

use crate::error::{ParamError, check};
use crate::scalar::Real;

/// The switching function applied element-wise to s in a reaching law.
///
/// Built by [`tanh`](Self::tanh) / [`saturation`](Self::saturation) (validated); a
/// value written as a literal is re-checked by every law that embeds it, and a
/// deserialised one goes through the same checks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "SwitchingFields<T>",
        into = "SwitchingFields<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub enum Switching<T> {
    /// sgn(s), with sgn(0) = 0 (Eq. 13, 14, 30, 31).
    #[default]
    Sign,
    /// tanh(Λ s), Λ > 0 (Eq. 28, Remark 4); 1/Λ is the boundary layer.
    Tanh {
        /// Λ, the slope at s = 0.
        lambda: T,
    },
    /// sat(s/Φ) = clamp(s/Φ, −1, 1), Φ > 0: the classical boundary layer of width Φ.
    Saturation {
        /// Φ, the boundary-layer half-width.
        phi: T,
    },
}

impl<T: Real> Switching<T> {
    /// tanh(Λ s), validated (Λ finite and > 0).
    pub fn tanh(lambda: T) -> Result<Self, ParamError> {
        check::positive("Λ", lambda).map(|lambda| Self::Tanh { lambda })
    }

    /// sat(s/Φ), validated (Φ finite and > 0).
    pub fn saturation(phi: T) -> Result<Self, ParamError> {
        check::positive("Φ", phi).map(|phi| Self::Saturation { phi })
    }

    /// Re-checks the parameters (used by laws that embed a `Switching`).
    pub fn validate(&self) -> Result<(), ParamError> {
        match *self {
            Self::Sign => Ok(()),
            Self::Tanh { lambda } => check::positive("Λ", lambda).map(|_| ()),
            Self::Saturation { phi } => check::positive("Φ", phi).map(|_| ()),
        }
    }

    /// The function's value at s, in [−1, 1].
    #[inline]
    pub fn apply(&self, s: T) -> T {
        match *self {
            Self::Sign => sign(s),
            Self::Tanh { lambda } => (lambda * s).tanh(),
            Self::Saturation { phi } => (s / phi).clamp(-T::one(), T::one()),
        }
    }

    /// Half-width of the band around s = 0 inside which the function is not ±1
    /// (or not near it): 0 for sgn, 1/Λ for tanh (Remark 4), Φ for saturation.
    pub fn boundary_layer(&self) -> T {
        match *self {
            Self::Sign => T::zero(),
            Self::Tanh { lambda } => T::one() / lambda,
            Self::Saturation { phi } => phi,
        }
    }

    /// `true` when the function is continuous (tanh, saturation).
    pub fn is_continuous(&self) -> bool {
        !matches!(self, Self::Sign)
    }
}

/// The serialised form of a [`Switching`] (same variants), validated on the way in.
#[cfg(feature = "serde")]
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub enum SwitchingFields<T> {
    /// sgn(s).
    Sign,
    /// tanh(Λ s).
    Tanh {
        /// Λ.
        lambda: T,
    },
    /// sat(s/Φ).
    Saturation {
        /// Φ.
        phi: T,
    },
}

#[cfg(feature = "serde")]
impl<T: Real> TryFrom<SwitchingFields<T>> for Switching<T> {
    type Error = ParamError;
    fn try_from(f: SwitchingFields<T>) -> Result<Self, ParamError> {
        match f {
            SwitchingFields::Sign => Ok(Self::Sign),
            SwitchingFields::Tanh { lambda } => Self::tanh(lambda),
            SwitchingFields::Saturation { phi } => Self::saturation(phi),
        }
    }
}

#[cfg(feature = "serde")]
impl<T> From<Switching<T>> for SwitchingFields<T> {
    fn from(s: Switching<T>) -> Self {
        match s {
            Switching::Sign => Self::Sign,
            Switching::Tanh { lambda } => Self::Tanh { lambda },
            Switching::Saturation { phi } => Self::Saturation { phi },
        }
    }
}

/// sgn(s) with sgn(0) = 0 (and sgn(NaN) = NaN).
#[inline]
pub fn sign<T: Real>(s: T) -> T {
    if s > T::zero() {
        T::one()
    } else if s < T::zero() {
        -T::one()
    } else {
        s
    }
}
