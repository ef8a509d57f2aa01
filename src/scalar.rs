//! The scalar bound used throughout the crate, collected in one place.

use nalgebra::RealField;

/// A real scalar the crate computes with: `f32` or `f64` (or any other
/// [`RealField`] that is `Copy`).
///
/// Every generic item of the crate is bounded by `T: Real` only, so user code
/// stays free of where-clauses.
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// Converts an `f64` literal to the scalar `T` (exact for `f64`, rounded for `f32`).
#[inline(always)]
pub fn lit<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// `T` as `f64`, for reports and error messages.
#[inline(always)]
pub fn to_f64<T: Real>(x: T) -> f64 {
    x.to_subset().unwrap_or(f64::NAN)
}

/// (sin x, cos x) with one shared argument reduction for `f64` and `f32` (musl's
/// `sincos`, through the `libm` crate), `T::sin_cos` for any other scalar.
///
/// Why: with `std`, `f64::sin_cos` calls `sin` and `cos` separately, and each joint
/// transform of the rigid-body algorithms needs both; one `sincos` costs about two thirds
/// of the pair (10–12 ns against 16–18 ns per call in a loop on this project's machine,
/// see docs/dynamics.md). The results agree with the separate calls to 1 ulp.
#[inline(always)]
pub(crate) fn sin_cos<T: Real>(x: T) -> (T, T) {
    let any = &x as &dyn core::any::Any;
    if let Some(&x) = any.downcast_ref::<f64>() {
        let (s, c) = libm::sincos(x);
        (nalgebra::convert(s), nalgebra::convert(c))
    } else if let Some(&x) = any.downcast_ref::<f32>() {
        let (s, c) = libm::sincosf(x);
        (
            nalgebra::convert(f64::from(s)),
            nalgebra::convert(f64::from(c)),
        )
    } else {
        x.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// The shared-reduction sincos agrees with the separate sin and cos to an ulp, for
    /// f64 and f32, at angles small, negative, past 2π and large (the reduction's cases).
    #[test]
    fn sin_cos_matches_separate_calls() {
        for x in [
            0.0_f64,
            1e-9,
            0.5,
            -0.78,
            2.0,
            -3.1,
            7.5,
            -100.25,
            1.0e6,
            123_456.789,
        ] {
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() <= f64::EPSILON, "sin({x}) = {s}");
            assert!((c - x.cos()).abs() <= f64::EPSILON, "cos({x}) = {c}");
            let xf = x as f32;
            let (sf, cf) = sin_cos(xf);
            assert!((sf - xf.sin()).abs() <= f32::EPSILON, "sin({xf}) = {sf}");
            assert!((cf - xf.cos()).abs() <= f32::EPSILON, "cos({xf}) = {cf}");
        }
    }
}
