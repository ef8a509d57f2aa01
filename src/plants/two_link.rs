//! The paper's planar 2-DOF arm, Eq. (29), with its printed and textbook variants.

use crate::error::{ModelError, ParamError, check, validated_params};
use crate::model::RobotModel;
use crate::scalar::{Real, lit};
use nalgebra::{Matrix2, SVector, Vector2};

/// Which m11 of Eq. (29) to use (paper-notes #4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum InertiaForm {
    /// As printed: m11 = (m1 + m2) r2² + 2 m2 r1 r2 cos q2 + j1.
    Printed,
    /// Textbook (physical): m11 = (m1 + m2) r1² + m2 r2² + 2 m2 r1 r2 cos q2 + j1.
    #[default]
    Textbook,
}

/// Which C(q, q̇) of Eq. (29) to use (paper-notes #5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CoriolisForm {
    /// As printed: c11 = −h q̇1, c12 = −2h q̇1, c21 = 0, c22 = h q̇2 with h = m2 r1 r2 sin q2.
    /// Not a Coriolis matrix of this M (Ṁ − 2C is not skew-symmetric).
    Printed,
    /// Christoffel form: [[−h q̇2, −h (q̇1 + q̇2)], [h q̇1, 0]], so Ṁ − 2C is skew.
    #[default]
    Textbook,
}

/// Which g1 of Eq. (29) to use (paper-notes #6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum GravityForm {
    /// As printed: g1 = [(m1 + m2) r1 cos q2 + m2 r2 cos(q1 + q2)] g. No rigid-body
    /// model gives cos q2 here (link 1's potential energy depends on q1 only).
    Printed,
    /// Physical: g1 = [(m1 + m2) r1 cos q1 + m2 r2 cos(q1 + q2)] g.
    #[default]
    Physical,
}

/// Physical parameters of the 2-DOF arm of Eq. (29) (§5: m1 = 0.5, m2 = 1.5, r1 = 1,
/// r2 = 0.5, j1 = j2 = 5, g = 9.8). Point masses mᵢ at distance rᵢ, rotor inertias jᵢ.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TwoLinkParams<T: Real> {
    /// Link masses m1, m2 (kg).
    pub m1: T,
    /// Mass of link 2 (kg).
    pub m2: T,
    /// Link lengths r1, r2 (m); the OCR'd article prints "kg" (paper-notes #14).
    pub r1: T,
    /// Length of link 2 (m).
    pub r2: T,
    /// Joint inertias j1, j2 (kg·m²).
    pub j1: T,
    /// Inertia of joint 2 (kg·m²).
    pub j2: T,
    /// Gravitational acceleration g (m/s²).
    pub g: T,
    /// m11 variant.
    pub inertia: InertiaForm,
    /// C variant.
    pub coriolis: CoriolisForm,
    /// g1 variant.
    pub gravity: GravityForm,
}

impl<T: Real> TwoLinkParams<T> {
    /// The article's §5 values with the physical (default) forms; the scenario's
    /// [`PaperReading`](crate::scenario::PaperReading) selects the printed ones.
    pub fn paper() -> Self {
        Self {
            m1: lit(0.5),
            m2: lit(1.5),
            r1: lit(1.0),
            r2: lit(0.5),
            j1: lit(5.0),
            j2: lit(5.0),
            g: lit(9.8),
            inertia: InertiaForm::default(),
            coriolis: CoriolisForm::default(),
            gravity: GravityForm::default(),
        }
    }
}

/// The 2-DOF arm of Eq. (29), implementing [`RobotModel`]. Validated parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(try_from = "TwoLinkParams<T>", into = "TwoLinkParams<T>")
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct TwoLinkArm<T: Real> {
    p: TwoLinkParams<T>,
    // Products of parameters, computed once: the hot path then does only the q-dependent
    // work. Each is the leading factor of the same left-to-right product as in Eq. (29),
    // so M, C and G are bitwise the same as when multiplied out at every call.
    k: Coefficients<T>,
}

/// Parameter products of Eq. (29) (see the field comment in [`TwoLinkArm`]).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Coefficients<T> {
    /// m11's constant part (the variant's first term).
    m11_base: T,
    /// 2 m2 r1 r2 (m11's cos q2 coefficient).
    m11_cos: T,
    /// m2 r2² (m12's constant part).
    m12_base: T,
    /// m2 r1 r2 (m12's cos q2 coefficient and h / sin q2).
    m2r1r2: T,
    /// m22 = m2 r2² + j2.
    m22: T,
    /// (m1 + m2) r1 (g1's first term).
    g1_first: T,
    /// m2 r2 (g1's second term).
    g1_second: T,
    /// m2 r2 g (g2).
    g2: T,
}

impl<T: Real> Coefficients<T> {
    fn of(p: &TwoLinkParams<T>) -> Self {
        Self {
            m11_base: match p.inertia {
                InertiaForm::Printed => (p.m1 + p.m2) * p.r2 * p.r2,
                InertiaForm::Textbook => (p.m1 + p.m2) * p.r1 * p.r1 + p.m2 * p.r2 * p.r2,
            },
            m11_cos: lit::<T>(2.0) * p.m2 * p.r1 * p.r2,
            m12_base: p.m2 * p.r2 * p.r2,
            m2r1r2: p.m2 * p.r1 * p.r2,
            m22: p.m2 * p.r2 * p.r2 + p.j2,
            g1_first: (p.m1 + p.m2) * p.r1,
            g1_second: p.m2 * p.r2,
            g2: p.m2 * p.r2 * p.g,
        }
    }
}

impl<T: Real> TwoLinkArm<T> {
    /// Validates: masses, lengths and g positive; inertias non-negative.
    pub fn new(p: TwoLinkParams<T>) -> Result<Self, ParamError> {
        check::positive("m1", p.m1)?;
        check::positive("m2", p.m2)?;
        check::positive("r1", p.r1)?;
        check::positive("r2", p.r2)?;
        check::non_negative("j1", p.j1)?;
        check::non_negative("j2", p.j2)?;
        check::non_negative("g", p.g)?;
        Ok(Self {
            p,
            k: Coefficients::of(&p),
        })
    }

    /// The article's arm (§5) with the physical forms (see [`TwoLinkParams::paper`]).
    pub fn paper() -> Self {
        let p = TwoLinkParams::paper();
        Self {
            p,
            k: Coefficients::of(&p),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &TwoLinkParams<T> {
        &self.p
    }
}

validated_params!(impl[T: Real] TwoLinkArm<T> => TwoLinkParams<T>, p);

impl<T: Real> TwoLinkArm<T> {
    /// M from c2 = cos q2.
    #[inline]
    fn mass_from(&self, c2: T) -> Matrix2<T> {
        let k = &self.k;
        let m11 = k.m11_base + k.m11_cos * c2 + self.p.j1;
        let m12 = k.m12_base + k.m2r1r2 * c2;
        Matrix2::new(m11, m12, m12, k.m22)
    }

    /// C from s2 = sin q2.
    #[inline]
    fn coriolis_from(&self, s2: T, qd: &SVector<T, 2>) -> Matrix2<T> {
        let h = self.k.m2r1r2 * s2;
        match self.p.coriolis {
            CoriolisForm::Printed => {
                Matrix2::new(-h * qd[0], -lit::<T>(2.0) * h * qd[0], T::zero(), h * qd[1])
            }
            CoriolisForm::Textbook => {
                Matrix2::new(-h * qd[1], -h * (qd[0] + qd[1]), h * qd[0], T::zero())
            }
        }
    }

    /// G from the cosine in g1's first term and c12 = cos(q1 + q2).
    #[inline]
    fn gravity_from(&self, c_first: T, c12: T) -> Vector2<T> {
        let k = &self.k;
        Vector2::new(
            (k.g1_first * c_first + k.g1_second * c12) * self.p.g,
            k.g2 * c12,
        )
    }

    /// The cosine in g1's first term: cos q2 (printed) or cos q1 (physical).
    fn g1_cos(&self, q: &SVector<T, 2>, c2: T) -> T {
        match self.p.gravity {
            GravityForm::Printed => c2,
            GravityForm::Physical => q[0].cos(),
        }
    }
}

impl<T: Real> RobotModel<T, 2> for TwoLinkArm<T> {
    /// M(q) of Eq. (29).
    fn mass_matrix(&self, q: &SVector<T, 2>) -> Matrix2<T> {
        self.mass_from(q[1].cos())
    }

    /// C(q, q̇) of Eq. (29).
    fn coriolis_matrix(&self, q: &SVector<T, 2>, qd: &SVector<T, 2>) -> Matrix2<T> {
        self.coriolis_from(q[1].sin(), qd)
    }

    /// G(q) of Eq. (29).
    fn gravity(&self, q: &SVector<T, 2>) -> Vector2<T> {
        let c2 = q[1].cos();
        self.gravity_from(self.g1_cos(q, c2), (q[0] + q[1]).cos())
    }

    /// M, C q̇ + G with sin q2, cos q2 computed once.
    #[inline]
    fn mass_and_bias(&self, q: &SVector<T, 2>, qd: &SVector<T, 2>) -> (Matrix2<T>, Vector2<T>) {
        let (s2, c2) = q[1].sin_cos();
        let g = self.gravity_from(self.g1_cos(q, c2), (q[0] + q[1]).cos());
        (self.mass_from(c2), self.coriolis_from(s2, qd) * qd + g)
    }

    #[inline]
    fn forward_dynamics(
        &self,
        q: &SVector<T, 2>,
        qd: &SVector<T, 2>,
        tau: &SVector<T, 2>,
    ) -> Result<SVector<T, 2>, ModelError> {
        let (m, b) = self.mass_and_bias(q, qd);
        self.solve_dynamics(&m, &b, tau)
    }

    /// q̈ = M⁻¹ (τ − b) by Cramer's rule for the symmetric 2×2 M of Eq. (29):
    /// M⁻¹ = [[m22, −m12], [−m12, m11]] / (m11 m22 − m12²). Cheaper than the generic
    /// Cholesky route; agrees with it to round-off.
    ///
    /// Errors with [`ModelError::SingularMassMatrix`] unless m11 > 0 and det M > 0
    /// (Sylvester's criterion for positive definiteness, the condition under which the
    /// Cholesky factorisation exists).
    #[inline]
    fn solve_dynamics(
        &self,
        m: &Matrix2<T>,
        b: &Vector2<T>,
        tau: &Vector2<T>,
    ) -> Result<Vector2<T>, ModelError> {
        let (m11, m12, m22) = (m[(0, 0)], m[(0, 1)], m[(1, 1)]);
        let det = m11 * m22 - m12 * m12;
        // Written so that NaN entries also fail.
        if !(m11 > T::zero() && m11.is_finite()) {
            return Err(ModelError::SingularMassMatrix { pivot: 0 });
        }
        if !(det > T::zero() && det.is_finite()) {
            return Err(ModelError::SingularMassMatrix { pivot: 1 });
        }
        let r = tau - b;
        Ok(Vector2::new(
            (m22 * r[0] - m12 * r[1]) / det,
            (m11 * r[1] - m12 * r[0]) / det,
        ))
    }
}
