//! The article's simulation study (§5): the 2-DOF arm of Eq. (29), its uncertainty and
//! disturbance, the desired trajectory, and the four compared controllers (Tables 1–2).

use crate::adaptation::{
    AnyAdaptation, DeadZoneAdaptiveLaw, DeadZoneAdaptiveParams, DeadZoneGate, FixedGain,
    GainSharing,
};
use crate::controller::SlidingModeController;
use crate::error::ParamError;
use crate::laws::{
    AnyReachingLaw, ModifiedReachingLaw, ModifiedReachingLawParams, NerlParams, NerlVariant,
    NewExponentialReachingLaw, NovelReachingLaw, NrlMeasure, NrlParams, Switching,
};
use crate::metrics::MetricsConfig;
use crate::observers::{AnyObserver, DisturbanceObserver, NullObserver};
use crate::plants::{
    CoriolisForm, GravityForm, InertiaForm, ModelUncertainty, PerturbedPlant,
    SinusoidalDisturbance, TwoLinkArm, TwoLinkParams,
};
use crate::reference::ExponentialTrajectory;
use crate::scalar::{Real, lit};
use crate::sim::ClosedLoop;
use crate::state::JointState;
use crate::surfaces::LinearSurface;
use nalgebra::Vector2;

/// The article's controller on any model: the DO of Eq. (11), the modified reaching law of
/// Eq. (14) with tanh(Λs), the adaptive law of Eq. (17), and the linear surface of Eq. (15).
pub type ArticleController<M, T, const N: usize> = SlidingModeController<
    M,
    LinearSurface<T, N>,
    ModifiedReachingLaw<T>,
    DeadZoneAdaptiveLaw<T>,
    DisturbanceObserver<T, N>,
>;

/// The article's controller with its §5 gains (c = 3, K = 40, Λ = 70, ξ = 2.5 and the
/// parameters of [`ModifiedReachingLawParams::paper`]) on `model` — the 2-DOF arm or any
/// n-DOF chain.
pub fn article_controller<M, T: Real, const N: usize>(
    model: M,
) -> Result<ArticleController<M, T, N>, ParamError> {
    Ok(SlidingModeController::new(
        model,
        LinearSurface::uniform(lit(3.0))?,
        ModifiedReachingLaw::new(ModifiedReachingLawParams::paper(Switching::tanh(lit(
            70.0,
        ))?))?,
        DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams::paper())?,
        DisturbanceObserver::uniform(lit(40.0))?,
    ))
}

/// The rows of Tables 1–2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum PaperMethod {
    /// "Proposed method": Eq. (22) with the modified law (14), adaptation (17) and the DO.
    Proposed,
    /// "The method in \[23\]".
    Ref23,
    /// "The method in \[24\]".
    Ref24,
    /// "The method in \[24\] using tanh-function".
    Ref24Tanh,
}

impl PaperMethod {
    /// The four rows in table order.
    pub const ALL: [PaperMethod; 4] = [Self::Proposed, Self::Ref23, Self::Ref24, Self::Ref24Tanh];

    /// The row label as the article prints it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Proposed => "Proposed method",
            Self::Ref23 => "The method in [23]",
            Self::Ref24 => "The method in [24]",
            Self::Ref24Tanh => "The method in [24] using tanh-function",
        }
    }

    /// A short file-name-safe key.
    pub fn key(self) -> &'static str {
        match self {
            Self::Proposed => "proposed",
            Self::Ref23 => "ref23",
            Self::Ref24 => "ref24",
            Self::Ref24Tanh => "ref24_tanh",
        }
    }
}

/// Which comparison equation each row simulates (paper-notes #1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RowAssignment {
    /// Rows "\[24\]" and "\[24\] using tanh" run the NERL, Eq. (30) (sgn / tanh); row "\[23\]"
    /// runs the NRL, Eq. (31). The parameter sentence "reaching law in \[24\] … k1 = K̂1 = 4.5,
    /// ∂ = 0.5, ε1 = 1, p1 = 1" lists Eq. (30)'s parameters.
    #[default]
    Swapped,
    /// As the text says: "\[23\]" = NERL (Eq. 30), "\[24\]" = NRL (Eq. 31).
    AsPrinted,
}

/// The switching function of the proposed law (paper-notes #10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ProposedSwitching {
    /// tanh(Λ s) with Λ = 70 (Remark 4, contribution (2)).
    #[default]
    Tanh,
    /// sgn(s), as Eq. (14)/(22) are printed.
    Sign,
}

/// Every interpretation choice the article leaves open (see docs/paper-notes.md).
/// `Default` is the reading that best reproduces Tables 1–2 in our runs.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PaperReading<T> {
    /// #1: which equation each row runs.
    pub rows: RowAssignment,
    /// #2: N1(s) of Eq. (30).
    pub nerl: NerlVariant,
    /// #3: X of Eq. (31).
    pub nrl_measure: NrlMeasure,
    /// #3: the power of |X| in Eq. (31).
    pub nrl_power: T,
    /// #4: m11 of Eq. (29).
    pub inertia: InertiaForm,
    /// #5: C of Eq. (29).
    pub coriolis: CoriolisForm,
    /// #6: g1 of Eq. (29).
    pub gravity: GravityForm,
    /// #8: one K̂1 or one per joint.
    pub sharing: GainSharing,
    /// #9: K̂1(0).
    pub k1_initial: T,
    /// #9: σ0 of Eq. (17).
    pub sigma0: T,
    /// #9: |s| > σ0 or s > σ0.
    pub gate: DeadZoneGate,
    /// #10: sgn or tanh in the proposed law.
    pub proposed_switching: ProposedSwitching,
    /// #11: whether the comparison controllers use the DO.
    pub comparison_observer: bool,
    /// #12: t_f of Eq. (32)–(33).
    pub horizon: T,
    /// #13: the settling band |e1ᵢ| ≤ band (rad).
    pub settling_band: T,
}

impl<T: Real> Default for PaperReading<T> {
    fn default() -> Self {
        Self {
            rows: RowAssignment::Swapped,
            nerl: NerlVariant::Original,
            nrl_measure: NrlMeasure::PositionErrorNorm,
            nrl_power: lit(2.0),
            inertia: InertiaForm::Printed,
            coriolis: CoriolisForm::Textbook,
            gravity: GravityForm::Printed,
            sharing: GainSharing::Shared,
            k1_initial: T::zero(),
            sigma0: T::zero(),
            gate: DeadZoneGate::Magnitude,
            proposed_switching: ProposedSwitching::Tanh,
            comparison_observer: true,
            horizon: lit(20.0),
            settling_band: lit(0.05),
        }
    }
}

/// The controller type of every row: the same structure (Eq. 20–22), different parts.
pub type PaperController<T> = SlidingModeController<
    TwoLinkArm<T>,
    LinearSurface<T, 2>,
    AnyReachingLaw<T>,
    AnyAdaptation<T, 2>,
    AnyObserver<T, 2>,
>;

/// The true arm of §5: 0.8 × nominal (δ = −0.2 M0, C0, G0) with d = [18 cos πt, 10 sin πt].
pub type PaperPlant<T> =
    PerturbedPlant<TwoLinkArm<T>, ModelUncertainty<T>, SinusoidalDisturbance<T, 2>>;

/// The closed loop of one row.
pub type PaperLoop<T> =
    ClosedLoop<PaperPlant<T>, PaperController<T>, ExponentialTrajectory<T, 2, 2>>;

/// All parameters of §5, with the interpretation choices in `reading`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(bound = "T: Real + serde::Serialize + serde::de::DeserializeOwned")
)]
pub struct PaperScenario<T: Real> {
    /// Interpretation choices.
    pub reading: PaperReading<T>,
    /// m1, m2, r1, r2, j1, j2, g (forms from `reading`).
    pub arm: TwoLinkParams<T>,
    /// δM = δC = δG = α × nominal; α = −0.2.
    pub uncertainty: T,
    /// q(0) = (2, 3) rad.
    pub q0: Vector2<T>,
    /// q̇(0) = 0.
    pub qd0: Vector2<T>,
    /// c = 3.
    pub c: T,
    /// Observer gain K = 40.
    pub observer_gain: T,
    /// Parameters of Eq. (14): ∂0 = 0.5, ∂1 = 0.001, θ = 0.1, ε = 1, p = 1, λ = 1.6, φ = 5.
    pub modified: ModifiedReachingLawParams<T>,
    /// Λ = 70.
    pub tanh_slope: T,
    /// ξ = 2.5.
    pub xi: T,
    /// NERL (Eq. 30): k1 = 4.5, ∂ = 0.5, ε1 = 1, p1 = 1.
    pub nerl_k1: T,
    /// ∂ of Eq. (30).
    pub nerl_delta: T,
    /// ε1 of Eq. (30).
    pub nerl_epsilon: T,
    /// p1 of Eq. (30).
    pub nerl_p: T,
    /// NRL (Eq. 31): k2 = 1.
    pub nrl_k2: T,
    /// k3 = 5.
    pub nrl_k3: T,
}

impl<T: Real> PaperScenario<T> {
    /// The article's §5 with the given reading.
    pub fn new(reading: PaperReading<T>) -> Self {
        let mut arm = TwoLinkParams::paper();
        arm.inertia = reading.inertia;
        arm.coriolis = reading.coriolis;
        arm.gravity = reading.gravity;
        let l = lit::<T>;
        Self {
            reading,
            arm,
            uncertainty: l(-0.2),
            q0: Vector2::new(l(2.0), l(3.0)),
            qd0: Vector2::zeros(),
            c: l(3.0),
            observer_gain: l(40.0),
            modified: ModifiedReachingLawParams::paper(Switching::Sign),
            tanh_slope: l(70.0),
            xi: l(2.5),
            nerl_k1: l(4.5),
            nerl_delta: l(0.5),
            nerl_epsilon: l(1.0),
            nerl_p: l(1.0),
            nrl_k2: l(1.0),
            nrl_k3: l(5.0),
        }
    }

    /// The article's §5 with the default (best-fit) reading.
    pub fn paper() -> Self {
        Self::new(PaperReading::default())
    }

    /// q(0), q̇(0).
    pub fn initial_state(&self) -> JointState<T, 2> {
        JointState::new(self.q0, self.qd0)
    }

    /// The desired trajectory q_d(t) of §5.
    pub fn reference(&self) -> ExponentialTrajectory<T, 2, 2> {
        ExponentialTrajectory::paper()
    }

    /// The true arm with the model error and the disturbance.
    pub fn plant(&self) -> Result<PaperPlant<T>, ParamError> {
        Ok(PerturbedPlant::new(
            TwoLinkArm::new(self.arm)?,
            ModelUncertainty::uniform(self.uncertainty)?,
            SinusoidalDisturbance::paper(),
        ))
    }

    /// The integrals' horizon and settling band of the reading.
    pub fn metrics_config(&self) -> Result<MetricsConfig<T>, ParamError> {
        MetricsConfig::new(self.reading.horizon, self.reading.settling_band)
    }

    fn nerl(&self, switching: Switching<T>) -> Result<AnyReachingLaw<T>, ParamError> {
        NewExponentialReachingLaw::new(NerlParams {
            delta: self.nerl_delta,
            epsilon: self.nerl_epsilon,
            p: self.nerl_p,
            variant: self.reading.nerl,
            switching,
        })
        .map(AnyReachingLaw::Nerl)
    }

    fn nrl(&self) -> Result<AnyReachingLaw<T>, ParamError> {
        NovelReachingLaw::new(NrlParams {
            k3: self.nrl_k3,
            power: self.reading.nrl_power,
            measure: self.reading.nrl_measure,
            switching: Switching::Sign,
        })
        .map(AnyReachingLaw::Nrl)
    }

    /// The controller of one table row; every parameter validated.
    pub fn controller(&self, method: PaperMethod) -> Result<PaperController<T>, ParamError> {
        let r = &self.reading;
        let tanh = Switching::tanh(self.tanh_slope)?;
        let dob = AnyObserver::Disturbance(DisturbanceObserver::uniform(self.observer_gain)?);
        let comparison_observer = if r.comparison_observer {
            dob
        } else {
            AnyObserver::Null(NullObserver)
        };
        let (law, adaptation, observer) = match (method, r.rows) {
            (PaperMethod::Proposed, _) => {
                let mut p = self.modified;
                p.switching = match r.proposed_switching {
                    ProposedSwitching::Tanh => tanh,
                    ProposedSwitching::Sign => Switching::Sign,
                };
                let adapt = DeadZoneAdaptiveLaw::new(DeadZoneAdaptiveParams {
                    xi: self.xi,
                    sigma0: r.sigma0,
                    initial: r.k1_initial,
                    gate: r.gate,
                    sharing: r.sharing,
                })?;
                (
                    AnyReachingLaw::Modified(ModifiedReachingLaw::new(p)?),
                    AnyAdaptation::DeadZone(adapt),
                    dob,
                )
            }
            (PaperMethod::Ref23, RowAssignment::Swapped)
            | (PaperMethod::Ref24, RowAssignment::AsPrinted) => (
                self.nrl()?,
                AnyAdaptation::Fixed(FixedGain::uniform(self.nrl_k2)?),
                comparison_observer,
            ),
            (PaperMethod::Ref23, RowAssignment::AsPrinted)
            | (PaperMethod::Ref24, RowAssignment::Swapped) => (
                self.nerl(Switching::Sign)?,
                AnyAdaptation::Fixed(FixedGain::uniform(self.nerl_k1)?),
                comparison_observer,
            ),
            (PaperMethod::Ref24Tanh, RowAssignment::Swapped) => (
                self.nerl(tanh)?,
                AnyAdaptation::Fixed(FixedGain::uniform(self.nerl_k1)?),
                comparison_observer,
            ),
            (PaperMethod::Ref24Tanh, RowAssignment::AsPrinted) => {
                let mut nrl = self.nrl()?;
                if let AnyReachingLaw::Nrl(l) = nrl {
                    let mut p = *l.params();
                    p.switching = tanh;
                    nrl = AnyReachingLaw::Nrl(NovelReachingLaw::new(p)?);
                }
                (
                    nrl,
                    AnyAdaptation::Fixed(FixedGain::uniform(self.nrl_k2)?),
                    comparison_observer,
                )
            }
        };
        Ok(SlidingModeController::new(
            TwoLinkArm::new(self.arm)?,
            LinearSurface::uniform(self.c)?,
            law,
            adaptation,
            observer,
        ))
    }

    /// The closed loop of one row (plant and controller share the nominal arm, whose
    /// evaluation the loop then makes once per stage).
    pub fn closed_loop(&self, method: PaperMethod) -> Result<PaperLoop<T>, ParamError> {
        Ok(
            ClosedLoop::new(self.plant()?, self.controller(method)?, self.reference())
                .sharing_nominal_model(),
        )
    }
}
