use super::Observer;
use crate::context::{AppliedControl, Context, SignalSink};
use crate::error::{ParamError, check, validated_params};
use crate::scalar::Real;
use nalgebra::{SMatrix, SVector};

/// Parameters of the nonlinear disturbance observer of Chen et al. (2000).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NonlinearDisturbanceObserverParams<T: Real, const N: usize> {
    /// cᵢ > 0: the design matrix is X = diag(1/cᵢ), so p(q̇) = X⁻¹q̇ = diag(cᵢ) q̇ and
    /// L(q) = X⁻¹M0⁻¹(q) (Chen et al. 2000, with X constant).
    pub c: SVector<T, N>,
    /// The initial torque-disturbance estimate d̂(0) (any finite value).
    pub initial_estimate: SVector<T, N>,
}

/// The nonlinear disturbance observer (NDO) for robotic manipulators of
/// W.-H. Chen, D. J. Ballance, P. J. Gawthrop and J. O'Reilly, "A nonlinear disturbance
/// observer for robotic manipulators", IEEE Trans. Ind. Electron. 47(4), 932–938, 2000.
///
/// For the manipulator M0(q)q̈ + C0(q, q̇)q̇ + G0(q) = u + d (the nominal model of the
/// article's Eq. 2, d the lumped torque disturbance, d = M0 F) the observer is
///
/// ż = −L(q) z + L(q) (C0q̇ + G0 − u − p(q̇)),  d̂ = z + p(q̇),
///
/// with p(q̇) = X⁻¹q̇ and L(q) = X⁻¹M0⁻¹(q), so that ṗ = L M0 q̈.
/// Here X = diag(1/cᵢ) (a constant X, Chen's choice for their two-link example), hence p = diag(c) q̇ and
/// L = diag(c) M0⁻¹. Then d̂̇ = L(d − d̂): for a constant d, d̃ = d − d̂ obeys
/// d̃̇ = −X⁻¹M0⁻¹(q) d̃.
///
/// **Convergence (Chen et al. 2000, their main theorem).** With V = d̃ᵀXᵀM0(q)Xd̃,
/// V̇ = −d̃ᵀ(X + Xᵀ − XᵀṀ0X)d̃; if X + Xᵀ − XᵀṀ0(q, q̇)X ≥ Γ > 0 for all (q, q̇) along
/// the motion, then d̂ → d exponentially for a constant d. With X = diag(1/cᵢ) the
/// condition reads diag(2/cᵢ) − diag(1/cᵢ)Ṁ0 diag(1/cᵢ) > 0: large enough gains cᵢ
/// relative to ‖Ṁ0‖ ([`chen_condition_margin`](Self::chen_condition_margin) evaluates a
/// sufficient test at one Ṁ0). With M0 constant, d̃ᵢ(t) = d̃ᵢ(0)e^{−cᵢt/m} for diagonal
/// M0 = mI, and for M0 = I it is the DO of Eq. (11) with K = diag(c).
///
/// The estimate of the lumped disturbance of Eq. (4) in acceleration units is
/// F̂ = M0⁻¹(q) d̂ (d = M0 F), by a Cholesky solve with `ctx.mass`.
///
/// **A mass matrix that is not symmetric positive definite.** The `Observer` methods return
/// values, not `Result`s, so a failed Cholesky factorisation cannot reach the simulator as
/// an error through them. This observer then returns F̂ = 0 and a zero state rate (the
/// estimate is dropped and the state frozen while M0 is not SPD) and records the signal
/// `ndo_mass_spd` = 0 (1 otherwise). The nominal models of the crate are SPD wherever the
/// controller itself can run (the controller's own `nominal_acceleration` already fails
/// with `ModelError::SingularMassMatrix` there).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "NonlinearDisturbanceObserverParams<T, N>",
        into = "NonlinearDisturbanceObserverParams<T, N>"
    )
)]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct NonlinearDisturbanceObserver<T: Real, const N: usize> {
    p: NonlinearDisturbanceObserverParams<T, N>,
}

impl<T: Real, const N: usize> NonlinearDisturbanceObserver<T, N> {
    /// Validates cᵢ > 0 (finite) and a finite d̂(0).
    pub fn new(p: NonlinearDisturbanceObserverParams<T, N>) -> Result<Self, ParamError> {
        check::all_positive("c (NDO gain, X = diag(1/c))", &p.c)?;
        check::all_finite("d̂(0)", &p.initial_estimate)?;
        Ok(Self { p })
    }

    /// The same cᵢ = c for every joint (X = I/c), d̂(0) = 0.
    pub fn uniform(c: T) -> Result<Self, ParamError> {
        Self::new(NonlinearDisturbanceObserverParams {
            c: SVector::repeat(c),
            initial_estimate: SVector::zeros(),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &NonlinearDisturbanceObserverParams<T, N> {
        &self.p
    }

    /// p(q̇) = X⁻¹q̇ = diag(c) q̇ (X = diag(1/cᵢ)).
    pub fn p_of(&self, qd: &SVector<T, N>) -> SVector<T, N> {
        self.p.c.component_mul(qd)
    }

    /// The torque-disturbance estimate d̂ = z + p(q̇).
    pub fn torque_estimate(&self, z: &SVector<T, N>, ctx: &Context<T, N>) -> SVector<T, N> {
        z + self.p_of(&ctx.x.qd)
    }

    /// A sufficient test of Chen's condition X + Xᵀ − XᵀṀ0X > 0 at one Ṁ0,
    /// by Gershgorin's theorem on A = X + Xᵀ − XᵀṀ0X with X = diag(1/cᵢ): returns
    /// minᵢ (Aᵢᵢ − Σ_{j≠i}|Aᵢⱼ|). A positive value proves A > 0 at that Ṁ0 (and bounds its
    /// smallest eigenvalue from below, a valid Γ = margin·I).
    pub fn chen_condition_margin(&self, mass_rate: &SMatrix<T, N, N>) -> T {
        let two = T::one() + T::one();
        let x = |i: usize| T::one() / self.p.c[i];
        let a = SMatrix::<T, N, N>::from_fn(|i, j| {
            let sym = if i == j { two * x(i) } else { T::zero() };
            sym - x(i) * mass_rate[(i, j)] * x(j)
        });
        (0..N)
            .map(|i| {
                let off = (0..N)
                    .filter(|&j| j != i)
                    .fold(T::zero(), |acc, j| acc + a[(i, j)].abs());
                a[(i, i)] - off
            })
            .reduce(|m, v| m.min(v))
            // No joints: nothing to prove, the empty minimum +∞.
            .unwrap_or_else(|| T::one() / T::zero())
    }
}

validated_params!(impl[T: Real, const N: usize] NonlinearDisturbanceObserver<T, N> => NonlinearDisturbanceObserverParams<T, N>, p);

impl<T: Real, const N: usize> Observer<T, N> for NonlinearDisturbanceObserver<T, N> {
    /// z (torque units).
    type State = SVector<T, N>;

    /// z(0) = d̂(0) − p(q̇(0)).
    fn initial_state(&self, ctx: &Context<T, N>) -> SVector<T, N> {
        self.p.initial_estimate - self.p_of(&ctx.x.qd)
    }

    /// F̂ = M0⁻¹(q) d̂ (d = M0 F); F̂ = 0 when M0 is not SPD (see the type's docs).
    fn estimate(&self, z: &SVector<T, N>, ctx: &Context<T, N>) -> SVector<T, N> {
        match ctx.mass.cholesky() {
            Some(chol) => chol.solve(&self.torque_estimate(z, ctx)),
            None => SVector::zeros(),
        }
    }

    /// Chen et al.: ż = −L z + L(C0q̇ + G0 − u − p) = −diag(c) M0⁻¹ (d̂ + u − b0),
    /// with L = diag(c) M0⁻¹ and b0 = C0q̇ + G0 = `ctx.bias`; 0 when M0 is not SPD.
    fn state_rate(
        &self,
        z: &SVector<T, N>,
        ctx: &Context<T, N>,
        applied: &AppliedControl<T, N>,
    ) -> SVector<T, N> {
        match ctx.mass.cholesky() {
            Some(chol) => {
                let w = self.torque_estimate(z, ctx) + applied.u - ctx.bias;
                -self.p.c.component_mul(&chol.solve(&w))
            }
            None => SVector::zeros(),
        }
    }

    /// `d_hat` (the torque estimate d̂) and `ndo_mass_spd` (1 while M0 is SPD, else 0).
    fn signals(&self, z: &SVector<T, N>, ctx: &Context<T, N>, sink: &mut dyn SignalSink<T, N>) {
        sink.signal("d_hat", &self.torque_estimate(z, ctx));
        let spd = if ctx.mass.cholesky().is_some() {
            T::one()
        } else {
            T::zero()
        };
        sink.signal("ndo_mass_spd", &SVector::repeat(spd));
    }
}
