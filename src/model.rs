//! What the controller knows about the arm: the nominal model M0, C0, G0 of Eq. (2)–(4).

use crate::error::ModelError;
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// A manipulator model M(q) q̈ + C(q, q̇) q̇ + G(q) = τ (Eq. 1 without d).
///
/// The controller uses it as the nominal model (M0, C0, G0 of Eq. 2); the simulator's
/// [`Plant`](crate::plants::Plant)s are built from one. The three required methods
/// are the terms of Eq. (1); the provided ones derive Q(x) and P(x) of Eq. (4).
///
/// Assumption: M(q) is symmetric positive definite for every q.
pub trait RobotModel<T: Real, const N: usize> {
    /// Inertia matrix M(q), N×N, symmetric positive definite.
    fn mass_matrix(&self, q: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// Coriolis–centripetal matrix C(q, q̇), N×N.
    fn coriolis_matrix(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// Gravity torque G(q), dim N.
    fn gravity(&self, q: &SVector<T, N>) -> SVector<T, N>;

    /// Bias torque b(q, q̇) = C(q, q̇) q̇ + G(q). Override when a cheaper route
    /// exists (e.g. RNEA with q̈ = 0).
    fn bias(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SVector<T, N> {
        self.coriolis_matrix(q, qd) * qd + self.gravity(q)
    }

    /// M(q) and b(q, q̇) together: the controller and the plant need both at every
    /// evaluation, and a model can share work between them (e.g. sin/cos of q).
    fn mass_and_bias(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> (SMatrix<T, N, N>, SVector<T, N>) {
        (self.mass_matrix(q), self.bias(q, qd))
    }

    /// Forward dynamics q̈ = M(q)⁻¹ (τ − C(q, q̇) q̇ − G(q)).
    ///
    /// With τ = u this is Q(x) + P(x) u of Eq. (4), the nominal acceleration.
    fn forward_dynamics(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        let (m, b) = self.mass_and_bias(q, qd);
        self.solve_dynamics(&m, &b, tau)
    }

    /// q̈ = M⁻¹ (τ − b) given M(q) and b(q, q̇) already evaluated (by
    /// [`mass_and_bias`](Self::mass_and_bias) at the same state): what
    /// [`forward_dynamics`](Self::forward_dynamics) computes after evaluating them, so a
    /// caller that has them (a controller's [`Context`](crate::context::Context)) skips the
    /// model's trigonometry. Cholesky by default; errors if M is not positive definite.
    fn solve_dynamics(
        &self,
        mass: &SMatrix<T, N, N>,
        bias: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        cholesky_solve(mass, &(tau - bias))
    }
}

/// x = M⁻¹ r by Cholesky; on failure, the index of the first pivot that is not > 0.
pub(crate) fn cholesky_solve<T: Real, const N: usize>(
    m: &SMatrix<T, N, N>,
    r: &SVector<T, N>,
) -> Result<SVector<T, N>, ModelError> {
    match m.cholesky() {
        Some(chol) => Ok(chol.solve(r)),
        None => Err(ModelError::SingularMassMatrix {
            pivot: failing_pivot(m),
        }),
    }
}

/// The first k whose Cholesky pivot m_kk − Σ_{j<k} l_kj² is not > 0 (or not finite);
/// N − 1 if none fails (round-off at the last pivot). Only on the error path.
fn failing_pivot<T: Real, const N: usize>(m: &SMatrix<T, N, N>) -> usize {
    let mut l = SMatrix::<T, N, N>::zeros();
    for k in 0..N {
        let d = m[(k, k)] - (0..k).fold(T::zero(), |acc, j| acc + l[(k, j)] * l[(k, j)]);
        // `!(d > 0)` also catches NaN.
        if !(d > T::zero() && d.is_finite()) {
            return k;
        }
        let dk = d.sqrt();
        l[(k, k)] = dk;
        for i in k + 1..N {
            let sum = (0..k).fold(T::zero(), |acc, j| acc + l[(i, j)] * l[(k, j)]);
            l[(i, k)] = (m[(i, k)] - sum) / dk;
        }
    }
    N.saturating_sub(1)
}

/// Lets a model be shared by reference (e.g. by the controller and the plant).
impl<T: Real, const N: usize, M: RobotModel<T, N> + ?Sized> RobotModel<T, N> for &M {
    fn mass_matrix(&self, q: &SVector<T, N>) -> SMatrix<T, N, N> {
        (**self).mass_matrix(q)
    }
    fn coriolis_matrix(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SMatrix<T, N, N> {
        (**self).coriolis_matrix(q, qd)
    }
    fn gravity(&self, q: &SVector<T, N>) -> SVector<T, N> {
        (**self).gravity(q)
    }
    fn bias(&self, q: &SVector<T, N>, qd: &SVector<T, N>) -> SVector<T, N> {
        (**self).bias(q, qd)
    }
    fn mass_and_bias(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
    ) -> (SMatrix<T, N, N>, SVector<T, N>) {
        (**self).mass_and_bias(q, qd)
    }
    fn forward_dynamics(
        &self,
        q: &SVector<T, N>,
        qd: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        (**self).forward_dynamics(q, qd, tau)
    }
    fn solve_dynamics(
        &self,
        mass: &SMatrix<T, N, N>,
        bias: &SVector<T, N>,
        tau: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        (**self).solve_dynamics(mass, bias, tau)
    }
}

#[cfg(test)]
mod tests {
    use super::{RobotModel, cholesky_solve};
    use crate::error::ModelError;
    use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

    /// Only the three required terms: M = diag(2, 4), C = [[0, 1], [0, 0]], G = (1, 2).
    struct Terms;

    impl RobotModel<f64, 2> for Terms {
        fn mass_matrix(&self, _: &Vector2<f64>) -> Matrix2<f64> {
            Matrix2::new(2.0, 0.0, 0.0, 4.0)
        }
        fn coriolis_matrix(&self, _: &Vector2<f64>, _: &Vector2<f64>) -> Matrix2<f64> {
            Matrix2::new(0.0, 1.0, 0.0, 0.0)
        }
        fn gravity(&self, _: &Vector2<f64>) -> Vector2<f64> {
            Vector2::new(1.0, 2.0)
        }
    }

    #[test]
    fn the_provided_terms_follow_from_the_required_ones() {
        let (q, qd) = (Vector2::zeros(), Vector2::new(3.0, 5.0));
        // b = C q̇ + G = (5, 0) + (1, 2) = (6, 2).
        assert_eq!(Terms.bias(&q, &qd), Vector2::new(6.0, 2.0));
        assert_eq!(
            Terms.mass_and_bias(&q, &qd),
            (Matrix2::new(2.0, 0.0, 0.0, 4.0), Vector2::new(6.0, 2.0))
        );
        // q̈ = M⁻¹(τ − b) = ((10 − 6)/2, (10 − 2)/4) = (2, 2) (Cholesky: to round-off).
        let qdd = Terms
            .forward_dynamics(&q, &qd, &Vector2::repeat(10.0))
            .unwrap();
        assert!((qdd - Vector2::new(2.0, 2.0)).amax() < 1e-15, "{qdd}");
    }

    #[test]
    fn a_failed_cholesky_names_its_first_bad_pivot() {
        let singular = |pivot| ModelError::SingularMassMatrix { pivot };
        // [[1, 2], [2, 1]]: l11 = 1, l21 = 2, d2 = 1 − 4 = −3 < 0.
        let m = Matrix2::new(1.0, 2.0, 2.0, 1.0);
        assert_eq!(
            cholesky_solve(&m, &Vector2::zeros()).unwrap_err(),
            singular(1)
        );
        assert_eq!(
            cholesky_solve(&-m, &Vector2::zeros()).unwrap_err(),
            singular(0)
        );
        // diag(4, 1, 0): pivots 2, 1, then 0 at index 2.
        let m = Matrix3::from_diagonal(&Vector3::new(4.0, 1.0, 0.0));
        assert_eq!(
            cholesky_solve(&m, &Vector3::zeros()).unwrap_err(),
            singular(2)
        );
        let mut m = Matrix3::identity();
        m[(1, 1)] = f64::NAN;
        assert_eq!(
            cholesky_solve(&m, &Vector3::zeros()).unwrap_err(),
            singular(1)
        );
        // M = L Lᵀ with L = [[2,0,0,0],[2,3,0,0],[−1,1,2,0],[−2,1,−2,1]], and m22 lowered by
        // l22² = 4: l00 = 2, l10 = 2, l20 = −1, l11 = 3, l21 = (1 − (−1)(2))/3 = 1, so the
        // third pivot is 2 − (1 + 1) = 0 exactly (every sum over earlier columns counts).
        let m = nalgebra::Matrix4::new(
            4.0, 4.0, -2.0, -4.0, 4.0, 13.0, 1.0, -1.0, -2.0, 1.0, 2.0, -1.0, -4.0, -1.0, -1.0,
            10.0,
        );
        assert_eq!(
            cholesky_solve(&m, &nalgebra::Vector4::zeros()).unwrap_err(),
            singular(2)
        );
        // And a good one solves: diag(4, 1) x = (2, 3) → x = (0.5, 3).
        let m = Matrix2::new(4.0, 0.0, 0.0, 1.0);
        assert_eq!(
            cholesky_solve(&m, &Vector2::new(2.0, 3.0)),
            Ok(Vector2::new(0.5, 3.0))
        );
    }
}
