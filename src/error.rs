//! Typed errors of the controller side (parameter validation, model evaluation).

use thiserror::Error;

/// A parameter failed validation at construction.
///
/// `name` is the paper's symbol or the field name; `requirement` says what it must be.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("invalid parameter `{name}` = {value}: must be {requirement}")]
pub struct ParamError {
    /// The parameter, in the paper's notation where there is one (e.g. `θ`, `∂0`).
    pub name: &'static str,
    /// The offending value, as `f64`.
    pub value: f64,
    /// What the parameter must satisfy, e.g. `in (0, 1)`.
    pub requirement: &'static str,
}

/// A model evaluation that cannot proceed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ModelError {
    /// The mass matrix M(q) is not symmetric positive definite at this configuration,
    /// so q̈ = M⁻¹(…) is undefined: pivot `pivot` (0-based, a joint index) of its
    /// factorisation (Cholesky, or the articulated-body D_i) is not > 0 or not finite.
    #[error("the mass matrix is not positive definite at this configuration (pivot {pivot})")]
    SingularMassMatrix {
        /// The first pivot that is not > 0.
        pivot: usize,
    },
    /// An input of the model is NaN or infinite.
    #[error("`{argument}`[{index}] is not finite")]
    NonFiniteInput {
        /// The argument, e.g. `q`.
        argument: &'static str,
        /// The first non-finite entry.
        index: usize,
    },
    /// A result computed from finite inputs is NaN or infinite (e.g. the control u).
    #[error("`{what}`[{index}] is not finite although its inputs are")]
    NonFiniteOutput {
        /// The quantity, e.g. `u`.
        what: &'static str,
        /// The first non-finite entry.
        index: usize,
    },
}

/// The first index of `x` that is not finite, if any.
pub(crate) fn first_non_finite<T: crate::scalar::Real>(x: &[T]) -> Option<usize> {
    x.iter().position(|v| !v.is_finite())
}

/// Implements `TryFrom<Params> for Type` (validating through `Type::new`) and
/// `From<Type> for Params`: the pair serde's `try_from`/`into` attributes use, so that
/// deserialised parameters are validated like constructed ones.
macro_rules! validated_params {
    (impl[$($gen:tt)*] $ty:ty => $params:ty, $field:ident) => {
        impl<$($gen)*> TryFrom<$params> for $ty {
            type Error = $crate::error::ParamError;
            fn try_from(p: $params) -> Result<Self, Self::Error> {
                Self::new(p)
            }
        }

        impl<$($gen)*> From<$ty> for $params {
            fn from(v: $ty) -> Self {
                v.$field
            }
        }
    };
}
pub(crate) use validated_params;

pub(crate) mod check {
    //! Validation helpers: each returns the value or a [`ParamError`] naming it.
    use super::ParamError;
    use crate::scalar::{Real, to_f64};

    fn err<T: Real>(name: &'static str, v: T, requirement: &'static str) -> ParamError {
        ParamError {
            name,
            value: to_f64(v),
            requirement,
        }
    }

    /// `v` finite and `> 0`.
    pub fn positive<T: Real>(name: &'static str, v: T) -> Result<T, ParamError> {
        if v.is_finite() && v > T::zero() {
            Ok(v)
        } else {
            Err(err(name, v, "finite and > 0"))
        }
    }

    /// `v` finite and `≥ 0`.
    pub fn non_negative<T: Real>(name: &'static str, v: T) -> Result<T, ParamError> {
        if v.is_finite() && v >= T::zero() {
            Ok(v)
        } else {
            Err(err(name, v, "finite and >= 0"))
        }
    }

    /// `v` in the open interval (0, 1).
    pub fn unit_open<T: Real>(name: &'static str, v: T) -> Result<T, ParamError> {
        if v.is_finite() && v > T::zero() && v < T::one() {
            Ok(v)
        } else {
            Err(err(name, v, "in the open interval (0, 1)"))
        }
    }

    /// A range (lo, hi) of finite positive values with lo ≤ hi (the verify strategies').
    #[cfg_attr(not(feature = "verify"), allow(dead_code))]
    pub fn positive_range(name: &'static str, (lo, hi): (f64, f64)) -> Result<(), ParamError> {
        positive(name, lo)?;
        positive(name, hi)?;
        if lo > hi {
            return Err(err(name, lo, "a range with min <= max"));
        }
        Ok(())
    }

    /// A count `n ≥ 1` (cases, steps, substeps).
    #[cfg_attr(not(feature = "std"), allow(dead_code))]
    pub fn at_least_one<N: PartialOrd + From<u8>>(
        name: &'static str,
        n: N,
    ) -> Result<(), ParamError> {
        if n >= N::from(1) {
            Ok(())
        } else {
            Err(ParamError {
                name,
                value: 0.0,
                requirement: ">= 1",
            })
        }
    }

    /// `v` finite (any sign).
    pub fn finite<T: Real>(name: &'static str, v: T) -> Result<T, ParamError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(err(name, v, "finite"))
        }
    }

    /// Every entry of `v` finite and `> 0`.
    pub fn all_positive<T: Real, const N: usize>(
        name: &'static str,
        v: &nalgebra::SVector<T, N>,
    ) -> Result<(), ParamError> {
        v.iter().try_for_each(|&x| positive(name, x).map(|_| ()))
    }

    /// Every entry of `v` finite.
    pub fn all_finite<T: Real, const N: usize>(
        name: &'static str,
        v: &nalgebra::SVector<T, N>,
    ) -> Result<(), ParamError> {
        v.iter().try_for_each(|&x| finite(name, x).map(|_| ()))
    }
}

#[cfg(test)]
mod tests {
    use super::check;
    use nalgebra::Vector2;

    /// The name of the parameter a check refuses, or `None` when it accepts.
    fn refused<T>(r: Result<T, super::ParamError>) -> Option<&'static str> {
        r.err().map(|e| e.name)
    }

    #[test]
    fn each_check_accepts_its_range_and_names_what_it_refuses() {
        let (inf, nan) = (f64::INFINITY, f64::NAN);
        assert_eq!(check::positive("p", 0.5), Ok(0.5));
        for v in [0.0, -1.0, inf, nan] {
            assert_eq!(refused(check::positive("p", v)), Some("p"), "{v}");
        }
        assert_eq!(check::non_negative("n", 0.0), Ok(0.0));
        assert_eq!(check::non_negative("n", 2.0), Ok(2.0));
        for v in [-1e-300, inf, nan] {
            assert_eq!(refused(check::non_negative("n", v)), Some("n"), "{v}");
        }
        assert_eq!(check::unit_open("u", 0.5), Ok(0.5));
        for v in [0.0, 1.0, -0.5, 1.5, nan] {
            assert_eq!(refused(check::unit_open("u", v)), Some("u"), "{v}");
        }
        // A range: both ends positive, lo ≤ hi (a single point allowed).
        assert_eq!(check::positive_range("r", (1.0, 2.0)), Ok(()));
        assert_eq!(check::positive_range("r", (2.0, 2.0)), Ok(()));
        for r in [(2.0, 1.0), (0.0, 1.0), (1.0, inf), (nan, 1.0)] {
            assert_eq!(refused(check::positive_range("r", r)), Some("r"), "{r:?}");
        }
        assert_eq!(check::at_least_one("k", 1usize), Ok(()));
        assert_eq!(refused(check::at_least_one("k", 0usize)), Some("k"));
        assert_eq!(check::finite("f", -3.0), Ok(-3.0));
        assert_eq!(refused(check::finite("f", -inf)), Some("f"));
        assert_eq!(check::all_positive("v", &Vector2::new(1.0, 2.0)), Ok(()));
        assert_eq!(
            refused(check::all_positive("v", &Vector2::new(1.0, 0.0))),
            Some("v")
        );
        assert_eq!(check::all_finite("w", &Vector2::new(-1.0, 0.0)), Ok(()));
        assert_eq!(
            refused(check::all_finite("w", &Vector2::new(1.0, nan))),
            Some("w")
        );
    }
}
