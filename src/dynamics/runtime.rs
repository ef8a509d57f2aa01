//! The run-time-DOF path: [`DynamicChain<T>`] with a [`Workspace<T>`] allocated once
//! (Pinocchio's `Model` + `Data`). Each method runs the same algorithm as the fixed-size
//! free function of the same name, on heap buffers, and returns a reference to its
//! result in the workspace. Wrong lengths are [`DynamicsError`]s.

use super::aba::{AbaData, aba_into};
use super::chain::DynamicChain;
use super::coriolis::{CoriolisData, coriolis_into};
use super::crba::{CrbaData, crba_into};
use super::derivatives::{
    AbaDerivativesData, AbaDerivativesOut, RneaDerivativesData, aba_derivatives_into,
    rnea_derivatives_into,
};
use super::error::{DynamicsError, check_finite};
use super::kinematics::{JacobianFrame, KinematicsData, jacobian_into, placements_into};
use super::minverse::{MinverseData, minverse_into};
use super::rnea::{GravityData, RneaData, gravity_into, rnea_into};
use super::spatial::Transform;
use super::storage::Heap;
use crate::scalar::Real;
use nalgebra::{DMatrix, DVector};

/// Every buffer the run-time-DOF algorithms use, sized once for one chain, and their
/// results (Pinocchio's `Data`). Made by [`DynamicChain::workspace`]; after that no
/// algorithm allocates. A result stays readable here until the next call that
/// overwrites it.
pub struct Workspace<T: Real = f64> {
    n: usize,
    rnea: RneaData<T, Heap>,
    gravity: GravityData<T, Heap>,
    crba: CrbaData<T, Heap>,
    aba: AbaData<T, Heap>,
    coriolis: CoriolisData<T, Heap>,
    kinematics: KinematicsData<T, Heap>,
    minverse: MinverseData<T, Heap>,
    rnea_derivatives: RneaDerivativesData<T, Heap>,
    aba_derivatives: AbaDerivativesData<T, Heap>,
    tau: DVector<T>,
    nle: DVector<T>,
    g: DVector<T>,
    ddq: DVector<T>,
    m: DMatrix<T>,
    c: DMatrix<T>,
    minv: DMatrix<T>,
    jacobian: DMatrix<T>,
    placements: Vec<Transform<T>>,
    dtau_dq: DMatrix<T>,
    dtau_dv: DMatrix<T>,
    dddq_dq: DMatrix<T>,
    dddq_dv: DMatrix<T>,
    // ABA derivatives' intermediate q̈, M⁻¹, ∂τ/∂q, ∂τ/∂q̇.
    ad_ddq: DVector<T>,
    ad_minv: DMatrix<T>,
    ad_dq: DMatrix<T>,
    ad_dv: DMatrix<T>,
}

impl<T: Real> Workspace<T> {
    /// A workspace for chains of `n` degrees of freedom.
    pub fn new(n: usize) -> Self {
        let sq = || DMatrix::zeros(n, n);
        Self {
            n,
            rnea: RneaData::new(n),
            gravity: GravityData::new(n),
            crba: CrbaData::new(n),
            aba: AbaData::new(n),
            coriolis: CoriolisData::new(n),
            kinematics: KinematicsData::new(n),
            minverse: MinverseData::new(n),
            rnea_derivatives: RneaDerivativesData::new(n),
            aba_derivatives: AbaDerivativesData::new(n),
            tau: DVector::zeros(n),
            nle: DVector::zeros(n),
            g: DVector::zeros(n),
            ddq: DVector::zeros(n),
            m: sq(),
            c: sq(),
            minv: sq(),
            jacobian: DMatrix::zeros(6, n),
            placements: vec![Transform::identity(); n],
            dtau_dq: sq(),
            dtau_dv: sq(),
            dddq_dq: sq(),
            dddq_dv: sq(),
            ad_ddq: DVector::zeros(n),
            ad_minv: sq(),
            ad_dq: sq(),
            ad_dv: sq(),
        }
    }

    /// The number of degrees of freedom it is sized for.
    pub fn dof(&self) -> usize {
        self.n
    }
}

impl<T: Real> core::fmt::Debug for Workspace<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Workspace")
            .field("dof", &self.n)
            .finish_non_exhaustive()
    }
}

impl<T: Real> DynamicChain<T> {
    /// A workspace sized for this chain (Pinocchio's `Data(model)`); make it once and
    /// pass it to every call.
    pub fn workspace(&self) -> Workspace<T> {
        Workspace::new(self.dof())
    }

    /// Rotor (armature) inertia per joint.
    pub fn armature(&self) -> DVector<T> {
        DVector::from_iterator(self.dof(), self.bodies().iter().map(|b| b.armature))
    }

    fn check(&self, ws: &Workspace<T>, args: &[(&'static str, &[T])]) -> Result<(), DynamicsError> {
        let n = self.dof();
        if ws.n != n {
            return Err(DynamicsError::WorkspaceMismatch {
                expected: n,
                found: ws.n,
            });
        }
        for &(argument, x) in args {
            if x.len() != n {
                return Err(DynamicsError::DimensionMismatch {
                    argument,
                    expected: n,
                    found: x.len(),
                });
            }
        }
        check_finite(args)
    }

    /// τ = RNEA(q, q̇, q̈); see [`rnea`](super::rnea).
    pub fn rnea<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
        qdd: &[T],
    ) -> Result<&'w DVector<T>, DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd), ("qdd", qdd)])?;
        let (b, g) = (self.bodies(), &self.gravity);
        rnea_into(b, g, &mut ws.rnea, q, qd, Some(qdd), ws.tau.as_mut_slice());
        Ok(&ws.tau)
    }

    /// nle(q, q̇) = C q̇ + g; see [`nonlinear_effects`](super::nonlinear_effects).
    pub fn nonlinear_effects<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
    ) -> Result<&'w DVector<T>, DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd)])?;
        let (b, g) = (self.bodies(), &self.gravity);
        rnea_into(b, g, &mut ws.rnea, q, qd, None, ws.nle.as_mut_slice());
        Ok(&ws.nle)
    }

    /// g(q); see [`generalized_gravity`](super::generalized_gravity).
    pub fn generalized_gravity<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
    ) -> Result<&'w DVector<T>, DynamicsError> {
        self.check(ws, &[("q", q)])?;
        let (b, g) = (self.bodies(), &self.gravity);
        gravity_into(b, g, &mut ws.gravity, q, ws.g.as_mut_slice());
        Ok(&ws.g)
    }

    /// M(q); see [`crba`](super::crba).
    pub fn crba<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
    ) -> Result<&'w DMatrix<T>, DynamicsError> {
        self.check(ws, &[("q", q)])?;
        crba_into(self.bodies(), &mut ws.crba, q, ws.m.as_mut_slice());
        Ok(&ws.m)
    }

    /// q̈ = ABA(q, q̇, τ); see [`aba`](super::aba).
    ///
    /// # Errors
    /// Wrong lengths, or [`DynamicsError::SingularMassMatrix`].
    pub fn aba<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
        tau: &[T],
    ) -> Result<&'w DVector<T>, DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd), ("tau", tau)])?;
        let (b, g) = (self.bodies(), &self.gravity);
        aba_into(b, g, &mut ws.aba, q, qd, tau, ws.ddq.as_mut_slice())?;
        Ok(&ws.ddq)
    }

    /// C(q, q̇); see [`coriolis_matrix`](super::coriolis_matrix).
    pub fn coriolis_matrix<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
    ) -> Result<&'w DMatrix<T>, DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd)])?;
        coriolis_into(self.bodies(), &mut ws.coriolis, q, qd, ws.c.as_mut_slice());
        Ok(&ws.c)
    }

    /// M(q)⁻¹; see [`inverse_mass_matrix`](super::inverse_mass_matrix).
    pub fn inverse_mass_matrix<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
    ) -> Result<&'w DMatrix<T>, DynamicsError> {
        self.check(ws, &[("q", q)])?;
        minverse_into(self.bodies(), &mut ws.minverse, q, ws.minv.as_mut_slice())?;
        Ok(&ws.minv)
    }

    /// The joint placements in the ground frame; see
    /// [`forward_kinematics`](super::forward_kinematics).
    pub fn forward_kinematics<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
    ) -> Result<&'w [Transform<T>], DynamicsError> {
        self.check(ws, &[("q", q)])?;
        placements_into(self.bodies(), q, &mut ws.placements);
        Ok(&ws.placements)
    }

    /// The 6×n Jacobian of joint `joint`; see [`joint_jacobian`](super::joint_jacobian).
    pub fn joint_jacobian<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        joint: usize,
        frame: JacobianFrame,
    ) -> Result<&'w DMatrix<T>, DynamicsError> {
        self.check(ws, &[("q", q)])?;
        jacobian_into(
            self.bodies(),
            &mut ws.kinematics,
            q,
            joint,
            frame,
            ws.jacobian.as_mut_slice(),
        )?;
        Ok(&ws.jacobian)
    }

    /// (∂τ/∂q, ∂τ/∂q̇); see [`rnea_derivatives`](super::rnea_derivatives).
    pub fn rnea_derivatives<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
        qdd: &[T],
    ) -> Result<(&'w DMatrix<T>, &'w DMatrix<T>), DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd), ("qdd", qdd)])?;
        rnea_derivatives_into(
            self.bodies(),
            &self.gravity,
            &mut ws.rnea_derivatives,
            q,
            qd,
            qdd,
            ws.dtau_dq.as_mut_slice(),
            ws.dtau_dv.as_mut_slice(),
        );
        Ok((&ws.dtau_dq, &ws.dtau_dv))
    }

    /// (∂q̈/∂q, ∂q̈/∂q̇); see [`aba_derivatives`](super::aba_derivatives).
    pub fn aba_derivatives<'w>(
        &self,
        ws: &'w mut Workspace<T>,
        q: &[T],
        qd: &[T],
        tau: &[T],
    ) -> Result<(&'w DMatrix<T>, &'w DMatrix<T>), DynamicsError> {
        self.check(ws, &[("q", q), ("qd", qd), ("tau", tau)])?;
        aba_derivatives_into(
            self.bodies(),
            &self.gravity,
            &mut ws.aba_derivatives,
            ws.minverse.bufs(),
            [q, qd, tau],
            AbaDerivativesOut {
                ddq: ws.ad_ddq.as_mut_slice(),
                minv: ws.ad_minv.as_mut_slice(),
                dtau_dq: ws.ad_dq.as_mut_slice(),
                dtau_dv: ws.ad_dv.as_mut_slice(),
                dddq_dq: ws.dddq_dq.as_mut_slice(),
                dddq_dv: ws.dddq_dv.as_mut_slice(),
            },
        )?;
        Ok((&ws.dddq_dq, &ws.dddq_dv))
    }
}
