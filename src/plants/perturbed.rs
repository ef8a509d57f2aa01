//! A plant made of a nominal model, a multiplicative model error and a disturbance.

use super::{Disturbance, Plant, TwoLinkParams};
use crate::error::{ModelError, ParamError, check};
use crate::model::RobotModel;
use crate::scalar::Real;
use crate::state::JointState;
use nalgebra::{SMatrix, SVector};

/// Relative model errors of Eq. (2): δM = α_M M0, δC = α_C C0, δG = α_G G0.
///
/// The paper's §5 uses α_M = α_C = α_G = −0.2, i.e. the true arm is 0.8 × the
/// nominal one (paper-notes #7).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "UncertaintyFields<T>",
        into = "UncertaintyFields<T>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct ModelUncertainty<T: Real> {
    /// α_M, with 1 + α_M > 0 so that the true M stays positive definite.
    pub mass: T,
    /// α_C.
    pub coriolis: T,
    /// α_G.
    pub gravity: T,
}

impl<T: Real> ModelUncertainty<T> {
    /// No model error.
    pub fn none() -> Self {
        Self {
            mass: T::zero(),
            coriolis: T::zero(),
            gravity: T::zero(),
        }
    }

    /// The same relative error α on M, C and G.
    pub fn uniform(alpha: T) -> Result<Self, ParamError> {
        Self::new(alpha, alpha, alpha)
    }

    /// Validated: all finite, 1 + α_M > 0.
    pub fn new(mass: T, coriolis: T, gravity: T) -> Result<Self, ParamError> {
        check::finite("α_M", mass)?;
        check::finite("α_C", coriolis)?;
        check::finite("α_G", gravity)?;
        if mass <= -T::one() {
            return Err(ParamError {
                name: "α_M",
                value: crate::scalar::to_f64(mass),
                requirement: "> -1 (the true mass matrix must stay positive definite)",
            });
        }
        Ok(Self {
            mass,
            coriolis,
            gravity,
        })
    }
}

/// The serialised form of a [`ModelUncertainty`], validated by its `new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct UncertaintyFields<T> {
    /// α_M.
    pub mass: T,
    /// α_C.
    pub coriolis: T,
    /// α_G.
    pub gravity: T,
}

impl<T: Real> TryFrom<UncertaintyFields<T>> for ModelUncertainty<T> {
    type Error = ParamError;
    fn try_from(f: UncertaintyFields<T>) -> Result<Self, ParamError> {
        Self::new(f.mass, f.coriolis, f.gravity)
    }
}

impl<T: Real> From<ModelUncertainty<T>> for UncertaintyFields<T> {
    fn from(u: ModelUncertainty<T>) -> Self {
        Self {
            mass: u.mass,
            coriolis: u.coriolis,
            gravity: u.gravity,
        }
    }
}

/// Relative errors of each link's inertial parameters: the true link i has mass
/// (1 + β_i) m_i and rotational inertia (1 + β_i) I_i about an unchanged centre of mass,
/// so its spatial inertia is (1 + β_i) × the nominal one.
///
/// M(q), C(q, q̇) and G(q) are linear in the links' spatial inertias (M = Σᵢ Jᵢᵀ Iᵢ Jᵢ,
/// and C q̇ + G from the Newton–Euler recursion, each term linear in one Iᵢ; Featherstone,
/// *Rigid Body Dynamics Algorithms*, 2008): with Mᵢ, Cᵢ, Gᵢ link i's contributions the
/// true arm has M = Σᵢ (1 + β_i) Mᵢ, and the same for C and G. Equal β_i = α give the
/// global error α of [`ModelUncertainty::uniform`]. Assumes the kinematics (lengths,
/// axes, placements) and the joints' armature are known exactly. The true model is the
/// nominal one with scaled links ([`scale_description`](Self::scale_description),
/// [`scale_two_link`](Self::scale_two_link)), simulated with [`ModelUncertainty::none`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        try_from = "LinkUncertaintyFields<T, N>",
        into = "LinkUncertaintyFields<T, N>",
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct LinkUncertainty<T: Real, const N: usize> {
    relative: SVector<T, N>,
}

impl<T: Real, const N: usize> LinkUncertainty<T, N> {
    /// Validated: every β_i finite and > −1 (a link's mass stays positive).
    pub fn new(relative: SVector<T, N>) -> Result<Self, ParamError> {
        for &b in relative.iter() {
            check::finite("β (a link's relative error)", b)?;
            if b <= -T::one() {
                return Err(ParamError {
                    name: "β (a link's relative error)",
                    value: crate::scalar::to_f64(b),
                    requirement: "> -1 (the link's mass must stay positive)",
                });
            }
        }
        Ok(Self { relative })
    }

    /// β_1 … β_N, root to tip.
    pub fn relative(&self) -> &SVector<T, N> {
        &self.relative
    }

    /// The description of the true arm: body i's mass and inertia about its COM times
    /// (1 + β_i), everything else as in `desc`.
    ///
    /// # Errors
    /// When `desc` does not have N bodies.
    pub fn scale_description(
        &self,
        desc: &crate::dynamics::ChainDescription,
    ) -> Result<crate::dynamics::ChainDescription, ParamError> {
        if desc.bodies.len() != N {
            return Err(ParamError {
                name: "β (a link's relative error)",
                value: desc.bodies.len() as f64,
                requirement: "one per moving body of the chain (the value is the chain's count)",
            });
        }
        let mut out = desc.clone();
        for (body, &b) in out.bodies.iter_mut().zip(self.relative.iter()) {
            let f = 1.0 + crate::scalar::to_f64(b);
            body.inertial.mass *= f;
            for row in &mut body.inertial.inertia_about_com {
                for x in row {
                    *x *= f;
                }
            }
        }
        Ok(out)
    }
}

impl<T: Real> LinkUncertainty<T, 2> {
    /// The article's arm with link i's mass m_i and inertia j_i times (1 + β_i).
    pub fn scale_two_link(&self, p: TwoLinkParams<T>) -> TwoLinkParams<T> {
        let f = |i: usize| T::one() + self.relative[i];
        TwoLinkParams {
            m1: p.m1 * f(0),
            j1: p.j1 * f(0),
            m2: p.m2 * f(1),
            j2: p.j2 * f(1),
            ..p
        }
    }
}

/// The serialised form of a [`LinkUncertainty`] (`links = [β_1, …]`), validated by its
/// `new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        deny_unknown_fields,
        bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned"
    )
)]
pub struct LinkUncertaintyFields<T: Real, const N: usize> {
    /// β_1 … β_N.
    pub links: SVector<T, N>,
}

impl<T: Real, const N: usize> TryFrom<LinkUncertaintyFields<T, N>> for LinkUncertainty<T, N> {
    type Error = ParamError;
    fn try_from(f: LinkUncertaintyFields<T, N>) -> Result<Self, ParamError> {
        Self::new(f.links)
    }
}

impl<T: Real, const N: usize> From<LinkUncertainty<T, N>> for LinkUncertaintyFields<T, N> {
    fn from(u: LinkUncertainty<T, N>) -> Self {
        Self { links: u.relative }
    }
}

/// The true arm of Eq. (1)–(2): (M0 + δM) q̈ + (C0 + δC) q̇ + (G0 + δG) = u + d.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PerturbedPlant<M, U, D> {
    /// The nominal model M0, C0, G0.
    pub nominal: M,
    /// The model error δM, δC, δG.
    pub uncertainty: U,
    /// The external disturbance d(t, x).
    pub disturbance: D,
}

impl<M, T: Real, D> PerturbedPlant<M, ModelUncertainty<T>, D> {
    /// A plant from its parts.
    pub fn new(nominal: M, uncertainty: ModelUncertainty<T>, disturbance: D) -> Self {
        Self {
            nominal,
            uncertainty,
            disturbance,
        }
    }
}

impl<T, const N: usize, M, D> Plant<T, N> for PerturbedPlant<M, ModelUncertainty<T>, D>
where
    T: Real,
    M: RobotModel<T, N>,
    D: Disturbance<T, N>,
{
    /// q̈ = [(1 + α_M) M0]⁻¹ (u + d − (1 + α_C) C0 q̇ − (1 + α_G) G0).
    ///
    /// Computed with the nominal model's forward dynamics when α_M = α_C = α_G.
    fn acceleration(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        let a = &self.uncertainty;
        if a.mass == a.coriolis && a.coriolis == a.gravity {
            // (1 + α)(M0 q̈ + b0) = τ: the nominal forward dynamics (ABA for chains)
            // at τ / (1 + α).
            let tau = self.scaled_torque(t, x, u);
            return self.nominal.forward_dynamics(&x.q, &x.qd, &tau);
        }
        let (m0, b0) = self.nominal.mass_and_bias(&x.q, &x.qd);
        self.acceleration_with_nominal(t, x, u, &m0, &b0)
    }

    /// The same from M0(q), b0(q, q̇) of the nominal model, evaluated by the caller.
    fn acceleration_with_nominal(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
        m0: &SMatrix<T, N, N>,
        b0: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ModelError> {
        let one = T::one();
        let a = &self.uncertainty;
        if a.mass == a.coriolis && a.coriolis == a.gravity {
            let tau = self.scaled_torque(t, x, u);
            return self.nominal.solve_dynamics(m0, b0, &tau);
        }
        let tau = u + self.disturbance.torque(t, x);
        let bias = if a.coriolis == a.gravity {
            b0 * (one + a.gravity)
        } else {
            let g0 = self.nominal.gravity(&x.q);
            (b0 - g0) * (one + a.coriolis) + g0 * (one + a.gravity)
        };
        crate::model::cholesky_solve(&(m0 * (one + a.mass)), &(tau - bias))
    }
}

impl<M, T: Real, D> PerturbedPlant<M, ModelUncertainty<T>, D> {
    /// (u + d) / (1 + α) for a uniform relative error α.
    fn scaled_torque<const N: usize>(
        &self,
        t: T,
        x: &JointState<T, N>,
        u: &SVector<T, N>,
    ) -> SVector<T, N>
    where
        D: Disturbance<T, N>,
    {
        (u + self.disturbance.torque(t, x)) / (T::one() + self.uncertainty.mass)
    }
}
