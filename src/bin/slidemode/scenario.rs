//! The scenario file's schema and how it becomes a closed loop.
//!
//! The controller's parts deserialise straight into the crate's run-time enums
//! ([`AnyReachingLaw`], [`AnyAdaptation`], [`AnyObserver`]), externally tagged by variant
//! name (`law.Modified = { … }`): a variant added to one of those enums is available in
//! scenario files with no change here.

use crate::rng::SplitMix;
use crate::source::{KeyPath, TreeError, from_tree};
use nalgebra::SVector;
use serde::Deserialize;
use serde_json::Value;
use slidemode::ParamError;
use slidemode::adaptation::AnyAdaptation;
use slidemode::controller::SlidingModeController;
use slidemode::dynamics::urdf::load_urdf_file;
use slidemode::dynamics::{
    ChainDescription, DofVisitor, DynamicChain, MAX_DISPATCH_DOF, SerialChain, dispatch,
};
use slidemode::laws::{AnyReachingLaw, ConstantRateReachingLaw, ExponentialReachingLaw};
use slidemode::metrics::MetricsConfig;
use slidemode::observers::{AnyObserver, DisturbanceObserver};
use slidemode::plants::{
    Disturbance, LinkUncertainty, ModelUncertainty, PerturbedPlant, TwoLinkArm,
};
use slidemode::reference::{ExponentialTrajectory, Reference, SinusoidalTrajectory};
use slidemode::scenario::{PaperReading, PaperScenario};
use slidemode::sim::{ClosedLoop, Integrator, SimConfig, Tolerances};
use slidemode::state::{DesiredState, JointState};
use slidemode::surfaces::AnySurface;
use std::path::Path;

/// The whole file.
#[derive(Debug, Clone, Deserialize)]
pub struct ScenarioSpec {
    /// A name for tables and results.json (default: the file's stem).
    #[serde(default)]
    pub name: Option<String>,
    /// The robot.
    pub robot: RobotSpec,
    /// The true plant ([`PlantSpec`], read once the robot's DOF is known).
    pub plant: Value,
    /// The desired trajectory ([`ReferenceSpec`]).
    pub reference: Value,
    /// The controller, composed from the crate's parts ([`ControllerSpec`]).
    pub controller: Value,
    /// Integrator and time grid.
    pub simulation: SimulationSpec,
    /// The indices' horizon and band.
    #[serde(default)]
    pub metrics: MetricsSpec,
    /// What `run` writes.
    #[serde(default)]
    pub output: OutputSpec,
    /// The sweep's parameters (read from the tree by `sweep::plan`; ignored by `run`).
    #[serde(default)]
    #[allow(dead_code)]
    pub sweep: Option<Value>,
}

/// The robot model (the controller's nominal model and the plant's nominal part).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum RobotSpec {
    /// The article's 2-DOF arm, Eq. (29), with its reading choices (any subset of the
    /// `PaperReading` fields; the rest keep their defaults).
    Paper {
        /// `PaperReading` overrides.
        #[serde(default)]
        reading: Option<Value>,
    },
    /// A serial arm from a URDF file (path relative to the scenario file), its movable
    /// joints listed by name in chain order.
    Urdf {
        /// The URDF file.
        file: String,
        /// The movable joints' names, root to tip (all of them: the DOF).
        joints: Vec<String>,
        /// Gravity (m/s²) in the base frame, default the loader's (0, 0, −9.81).
        #[serde(default)]
        gravity: Option<[f64; 3]>,
    },
}

/// The model error: global (one α for M, C, G), per term, or per link. Read by
/// [`uncertainty_spec`] (a number, a `{ mass, coriolis, gravity }` table or a `{ links }`
/// table), so an error names the key inside it.
#[derive(Debug, Clone)]
pub enum UncertaintySpec {
    /// δM = δC = δG = α × nominal.
    Global(f64),
    /// α_M, α_C, α_G.
    Terms {
        /// α_M.
        mass: f64,
        /// α_C.
        coriolis: f64,
        /// α_G.
        gravity: f64,
    },
    /// β_i per link, root to tip: link i's mass and inertia are (1 + β_i) × nominal
    /// ([`LinkUncertainty`]).
    Links {
        /// β_1 … β_N.
        links: Vec<f64>,
    },
}

/// The true plant: model error, disturbance, initial state.
#[derive(Debug, Clone, Deserialize)]
pub struct PlantSpec<const N: usize> {
    /// Relative model error (Eq. 2), an [`UncertaintySpec`]; default 0.
    #[serde(default)]
    pub uncertainty: Option<Value>,
    /// q(0) (rad).
    pub q0: SVector<f64, N>,
    /// q̇(0) (rad/s), default 0.
    #[serde(default = "SVector::zeros")]
    pub qd0: SVector<f64, N>,
    /// The external disturbance: the sum of these terms (none: d = 0).
    #[serde(default)]
    pub disturbance: Vec<DisturbanceSpec<N>>,
}

/// The per-term table of [`UncertaintySpec::Terms`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TermsSpec {
    mass: f64,
    coriolis: f64,
    gravity: f64,
}

/// The per-link table of [`UncertaintySpec::Links`].
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinksSpec {
    links: Vec<f64>,
}

/// Reads `plant.uncertainty`: absent (0), a number, `{ links = [...] }` or `{ mass,
/// coriolis, gravity }`.
fn uncertainty_spec(v: Option<&Value>) -> Result<UncertaintySpec, TreeError> {
    let path = at("plant.uncertainty");
    Ok(match v {
        None => UncertaintySpec::Global(0.0),
        Some(Value::Number(n)) => UncertaintySpec::Global(n.as_f64().unwrap_or(f64::NAN)),
        Some(t @ Value::Object(m)) if m.contains_key("links") => {
            let l: LinksSpec = from_tree(t, &path)?;
            UncertaintySpec::Links { links: l.links }
        }
        Some(t @ Value::Object(_)) => {
            let t: TermsSpec = from_tree(t, &path)?;
            UncertaintySpec::Terms {
                mass: t.mass,
                coriolis: t.coriolis,
                gravity: t.gravity,
            }
        }
        Some(_) => {
            return Err(TreeError::at(
                path,
                "expected a number (global α), { mass, coriolis, gravity } or { links = [...] }",
            ));
        }
    })
}

/// One term of the disturbance d(t) (N·m per joint).
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DisturbanceSpec<const N: usize> {
    /// The article's d = [18 cos πt, 10 sin πt] (2-DOF only).
    Paper,
    /// aᵢ sin(ωᵢ t + φᵢ).
    Sinusoid {
        /// aᵢ (N·m).
        amplitude: SVector<f64, N>,
        /// ωᵢ (rad/s).
        omega: SVector<f64, N>,
        /// φᵢ (rad), default 0.
        #[serde(default = "SVector::zeros")]
        phase: SVector<f64, N>,
    },
    /// A constant torque.
    Constant {
        /// dᵢ (N·m).
        value: SVector<f64, N>,
    },
    /// 0 before `time`, `value` from `time` on.
    Step {
        /// Switch time (s).
        time: f64,
        /// dᵢ after the step (N·m).
        value: SVector<f64, N>,
    },
    /// `slope` · (t − `start`) for t ≥ `start`, held after `stop`.
    Ramp {
        /// Start time (s).
        start: f64,
        /// Slope (N·m/s).
        slope: SVector<f64, N>,
        /// End of the ramp (s), default never.
        #[serde(default)]
        stop: Option<f64>,
    },
    /// Band-limited noise: a sum of `components` sinusoids per joint with frequencies
    /// uniform in (0, `cutoff`] rad/s and random phases, scaled to standard deviation
    /// `std`; drawn from `seed`, smooth, so RK4 integrates it like any torque.
    Noise {
        /// Standard deviation per joint (N·m).
        std: SVector<f64, N>,
        /// Highest angular frequency (rad/s).
        cutoff: f64,
        /// Seed of the draw.
        seed: u64,
        /// Number of sinusoids (default 64).
        #[serde(default = "default_components")]
        components: usize,
    },
}

fn default_components() -> usize {
    64
}

/// The desired trajectory.
#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ReferenceSpec<const N: usize> {
    /// The article's q_d(t) of §5 (2-DOF only).
    Paper,
    /// cᵢ + aᵢ sin(ωᵢ t + φᵢ).
    Sinusoid {
        /// cᵢ (rad).
        center: SVector<f64, N>,
        /// aᵢ (rad).
        amplitude: SVector<f64, N>,
        /// ωᵢ (rad/s).
        omega: SVector<f64, N>,
        /// φᵢ (rad), default 0.
        #[serde(default = "SVector::zeros")]
        phase: SVector<f64, N>,
    },
    /// q_d = q.
    Constant {
        /// The set point (rad).
        q: SVector<f64, N>,
    },
    /// Rest-to-rest quintic segments through via-points (zero velocity and acceleration
    /// at each), held after the last.
    Quintic {
        /// The via-point times (s), increasing.
        times: Vec<f64>,
        /// The via-points (rad), one per time.
        points: Vec<SVector<f64, N>>,
    },
}

/// The controller of Eq. (20)–(22) composed from its parts.
#[derive(Debug, Clone, Deserialize)]
pub struct ControllerSpec<const N: usize> {
    /// The sliding surface (any `AnySurface` variant).
    pub surface: AnySurface<f64, N>,
    /// The reaching law (any `AnyReachingLaw` variant).
    pub law: AnyReachingLaw<f64>,
    /// The switching gain's adaptation (any `AnyAdaptation` variant).
    pub adaptation: AnyAdaptation<f64, N>,
    /// The disturbance observer (any `AnyObserver` variant).
    pub observer: AnyObserver<f64, N>,
}

/// How the loop is advanced.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(tag = "integrator", rename_all = "snake_case", deny_unknown_fields)]
pub enum SimulationSpec {
    /// Fixed-step RK4.
    Rk4 {
        /// Step h (s).
        step: f64,
        /// End time (s).
        t_final: f64,
        /// Recording interval (s), default the step.
        #[serde(default)]
        record_interval: Option<f64>,
    },
    /// Sampled-data control with zero-order hold.
    SampledData {
        /// Sample period T_s (s).
        period: f64,
        /// RK4 plant steps per period.
        substeps: usize,
        /// End time (s).
        t_final: f64,
        /// Recording interval (s), default the period.
        #[serde(default)]
        record_interval: Option<f64>,
    },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince {
        /// End time (s).
        t_final: f64,
        /// Recording interval (s).
        record_interval: f64,
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
        /// First trial step (s).
        initial_step: f64,
        /// Smallest step (s).
        min_step: f64,
        /// Largest step (s).
        max_step: f64,
        /// Most steps (accepted and rejected) over the run, default
        /// [`SimConfig::step_limit`]'s rule: a run that needs more fails (exit 1) with its
        /// time and state instead of crawling.
        #[serde(default)]
        step_limit: Option<usize>,
    },
}

/// Settings of the indices.
#[derive(Debug, Clone, Copy, Default, Deserialize)]
pub struct MetricsSpec {
    /// t_f of Eq. (32)–(33) (s), default the simulation's end.
    #[serde(default)]
    pub horizon: Option<f64>,
    /// Settling band (rad), default 0.05.
    #[serde(default)]
    pub settling_band: Option<f64>,
}

/// What `run` writes.
#[derive(Debug, Clone, Deserialize)]
pub struct OutputSpec {
    /// Columns of the CSV time series (signal names; see `SIGNALS`).
    #[serde(default = "default_signals")]
    pub csv: Vec<String>,
    /// CSV row spacing (s), a multiple of the recording interval; default 1e-3.
    #[serde(default = "default_csv_interval")]
    pub csv_interval: f64,
    /// Figures to draw (`q`, `e`, `u`, `s`, `F_hat`, `K`).
    #[serde(default = "default_plots")]
    pub plots: Vec<String>,
}

impl Default for OutputSpec {
    fn default() -> Self {
        Self {
            csv: default_signals(),
            csv_interval: default_csv_interval(),
            plots: default_plots(),
        }
    }
}

/// Signals every run has besides the controller's own.
pub const BUILTIN_SIGNALS: [&str; 5] = ["q", "qd", "q_d", "e", "u"];

/// Figures `run` can draw.
pub const PLOTS: [&str; 6] = ["q", "e", "u", "s", "F_hat", "K"];

fn default_signals() -> Vec<String> {
    ["q", "q_d", "e", "u", "s", "F_hat", "F", "K"]
        .map(String::from)
        .to_vec()
}

fn default_plots() -> Vec<String> {
    PLOTS.map(String::from).to_vec()
}

fn default_csv_interval() -> f64 {
    1e-3
}

/// The disturbance of a scenario file: the sum of its terms.
#[derive(Debug, Clone, PartialEq)]
pub struct DisturbanceSum<const N: usize> {
    terms: Vec<Term<N>>,
}

#[derive(Debug, Clone, PartialEq)]
enum Term<const N: usize> {
    Sinusoid {
        amplitude: SVector<f64, N>,
        omega: SVector<f64, N>,
        phase: SVector<f64, N>,
    },
    Constant(SVector<f64, N>),
    Step(f64, SVector<f64, N>),
    Ramp(f64, SVector<f64, N>, f64),
    /// Per joint: (amplitude, ω, φ) of each component.
    Noise(Vec<[(f64, f64, f64); N]>),
}

impl<const N: usize> Disturbance<f64, N> for DisturbanceSum<N> {
    fn torque(&self, t: f64, _x: &JointState<f64, N>) -> SVector<f64, N> {
        let mut d = SVector::<f64, N>::zeros();
        for term in &self.terms {
            match term {
                Term::Sinusoid {
                    amplitude,
                    omega,
                    phase,
                } => {
                    for i in 0..N {
                        d[i] += amplitude[i] * (omega[i] * t + phase[i]).sin();
                    }
                }
                Term::Constant(v) => d += v,
                Term::Step(at, v) => {
                    if t >= *at {
                        d += v
                    }
                }
                Term::Ramp(start, slope, stop) => {
                    if t > *start {
                        d += slope * (t.min(*stop) - start)
                    }
                }
                Term::Noise(components) => {
                    for c in components {
                        for i in 0..N {
                            let (a, w, p) = c[i];
                            d[i] += a * (w * t + p).sin();
                        }
                    }
                }
            }
        }
        d
    }
}

/// The reference of a scenario file.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyReference<const N: usize> {
    /// The article's (2-DOF; `None` for other N).
    Exponential(ExponentialTrajectory<f64, N, 2>),
    /// Sinusoids.
    Sinusoid(SinusoidalTrajectory<f64, N>),
    /// A set point.
    Constant(SVector<f64, N>),
    /// Quintic via-points.
    Quintic(Vec<f64>, Vec<SVector<f64, N>>),
}

impl<const N: usize> Reference<f64, N> for AnyReference<N> {
    fn desired(&self, t: f64) -> DesiredState<f64, N> {
        match self {
            Self::Exponential(r) => r.desired(t),
            Self::Sinusoid(r) => r.desired(t),
            Self::Constant(q) => DesiredState {
                q: *q,
                qd: SVector::zeros(),
                qdd: SVector::zeros(),
            },
            Self::Quintic(times, points) => {
                let last = times.len() - 1;
                if t <= times[0] || t >= times[last] {
                    let q = if t <= times[0] {
                        points[0]
                    } else {
                        points[last]
                    };
                    return DesiredState {
                        q,
                        qd: SVector::zeros(),
                        qdd: SVector::zeros(),
                    };
                }
                let k = times.partition_point(|&tk| tk <= t) - 1;
                let (t0, t1) = (times[k], times[k + 1]);
                let d = t1 - t0;
                let r = (t - t0) / d;
                // s(r) = 10r³ − 15r⁴ + 6r⁵ and its derivatives.
                let s = r * r * r * (10.0 - 15.0 * r + 6.0 * r * r);
                let ds = 30.0 * r * r * (1.0 - r) * (1.0 - r) / d;
                let dds = 60.0 * r * (1.0 - r) * (1.0 - 2.0 * r) / (d * d);
                let dq = points[k + 1] - points[k];
                DesiredState {
                    q: points[k] + dq * s,
                    qd: dq * ds,
                    qdd: dq * dds,
                }
            }
        }
    }
}

/// The controller of a scenario on model `M`.
pub type FileController<M, const N: usize> = SlidingModeController<
    M,
    AnySurface<f64, N>,
    AnyReachingLaw<f64>,
    AnyAdaptation<f64, N>,
    AnyObserver<f64, N>,
>;

/// The true plant of a scenario on model `M`.
pub type FilePlant<M, const N: usize> = PerturbedPlant<M, ModelUncertainty<f64>, DisturbanceSum<N>>;

/// The closed loop of a scenario on model `M`.
pub type FileLoop<M, const N: usize> =
    ClosedLoop<FilePlant<M, N>, FileController<M, N>, AnyReference<N>>;

/// A scenario ready to simulate, on model `M` with `N` joints.
pub struct BuiltN<M, const N: usize> {
    /// The scenario's name.
    pub name: String,
    /// The closed loop.
    pub closed_loop: FileLoop<M, N>,
    /// q(0), q̇(0).
    pub x0: JointState<f64, N>,
    /// The simulation settings.
    pub sim: SimConfig<f64>,
    /// The indices' settings.
    pub metrics: MetricsConfig<f64>,
    /// Integrator name for results.json.
    pub integrator: &'static str,
    /// What to write.
    pub output: OutputSpec,
    /// The interpretation choices of the article's arm (`None` for a URDF robot).
    pub reading: Option<PaperReading<f64>>,
    /// The robot file the scenario read (an input no output may replace).
    pub robot_file: Option<std::path::PathBuf>,
}

/// A built scenario of any supported robot and DOF: the const-N code chosen once, when
/// the file is read (for a URDF robot through [`dispatch`], 1 to [`MAX_DISPATCH_DOF`]
/// moving joints).
pub type Built = Box<dyn crate::run_cmd::Scenario>;

fn at(path: &str) -> KeyPath {
    KeyPath::parse(path).unwrap_or_default()
}

fn param(path: &str) -> impl Fn(ParamError) -> TreeError + '_ {
    move |e| TreeError::at(at(path), e.to_string())
}

/// Parses and validates a whole scenario from its tree; `default_name` is used when the
/// file has no `name`, `base` is the directory URDF paths are relative to.
pub fn build(tree: &Value, default_name: &str, base: &Path) -> Result<Built, TreeError> {
    build_checked(tree, default_name, base).map_err(|e| crate::source::refine(tree, e))
}

fn build_checked(tree: &Value, default_name: &str, base: &Path) -> Result<Built, TreeError> {
    let spec: ScenarioSpec = from_tree(tree, &KeyPath::default())?;
    match &spec.robot {
        RobotSpec::Paper { reading } => {
            let reading = match reading {
                None => PaperReading::default(),
                Some(over) => {
                    let mut base = serde_json::to_value(PaperReading::<f64>::default())
                        .map_err(|e| TreeError::at(at("robot.reading"), e.to_string()))?;
                    let Value::Object(over) = over else {
                        return Err(TreeError::at(at("robot.reading"), "expected a table"));
                    };
                    for (k, v) in over {
                        if base.get(k).is_none() {
                            return Err(TreeError::at(at("robot.reading").key(k), "unknown key"));
                        }
                        base[k] = v.clone();
                    }
                    from_tree(&base, &at("robot.reading"))?
                }
            };
            let paper = PaperScenario::new(reading);
            let arm = TwoLinkArm::new(paper.arm).map_err(param("robot"))?;
            let truth = |links: &LinkUncertainty<f64, 2>| {
                TwoLinkArm::new(links.scale_two_link(paper.arm)).map_err(param(LINKS))
            };
            let b = build_n(&spec, arm, truth, default_name, Some(reading))?;
            Ok(Box::new(b))
        }
        RobotSpec::Urdf {
            file,
            joints,
            gravity,
        } => {
            let path = base.join(file);
            let mut desc = load_urdf_file(&path)
                .map_err(|e| TreeError::at(at("robot.file"), e.to_string()))?;
            let names: Vec<&str> = desc.bodies.iter().map(|b| b.name.as_str()).collect();
            for (k, j) in joints.iter().enumerate() {
                if names.get(k) != Some(&j.as_str()) {
                    let why = if names.contains(&j.as_str()) {
                        format!("joint {j:?} is not movable joint {} of the chain", k + 1)
                    } else {
                        format!("{} has no movable joint {j:?}", path.display())
                    };
                    return Err(TreeError::at(
                        at(&format!("robot.joints[{k}]")),
                        format!(
                            "{why} (its movable joints, root to tip: {})",
                            names.join(", ")
                        ),
                    ));
                }
            }
            if joints.len() != names.len() {
                return Err(TreeError::at(
                    at("robot.joints"),
                    format!(
                        "{} lists {} joints; the chain has {} movable joints: {}",
                        path.display(),
                        joints.len(),
                        names.len(),
                        names.join(", ")
                    ),
                ));
            }
            if let Some(g) = gravity {
                if g.iter().any(|x| !x.is_finite()) {
                    return Err(TreeError::at(at("robot.gravity"), "must be finite"));
                }
                desc.gravity = *g;
            }
            let chain = DynamicChain::from_description(&desc)
                .map_err(|e| TreeError::at(at("robot.file"), e.to_string()))?;
            let visitor = UrdfBuild {
                spec: &spec,
                desc: &desc,
                default_name,
                robot_file: &path,
            };
            dispatch(&chain, visitor).map_err(|_| {
                TreeError::at(
                    at("robot.joints"),
                    format!(
                        "{} moving joints: scenario files support URDF robots of 1 to \
                         {MAX_DISPATCH_DOF} moving joints",
                        names.len()
                    ),
                )
            })?
        }
    }
}

/// The key of per-link model errors.
const LINKS: &str = "plant.uncertainty.links";

/// Builds a URDF scenario once its DOF is a constant.
struct UrdfBuild<'a> {
    spec: &'a ScenarioSpec,
    desc: &'a ChainDescription,
    default_name: &'a str,
    robot_file: &'a Path,
}

impl DofVisitor<f64> for UrdfBuild<'_> {
    type Output = Result<Built, TreeError>;

    fn visit<const N: usize>(self, chain: SerialChain<f64, N>) -> Self::Output {
        let desc = self.desc;
        let truth = |links: &LinkUncertainty<f64, N>| {
            let scaled = links.scale_description(desc).map_err(param(LINKS))?;
            SerialChain::from_description(&scaled)
                .map_err(|e| TreeError::at(at(LINKS), e.to_string()))
        };
        let mut b = build_n(self.spec, chain, truth, self.default_name, None)?;
        b.robot_file = Some(self.robot_file.to_path_buf());
        Ok(Box::new(b))
    }
}

/// Builds the scenario on the nominal `model`; `truth` makes the true arm from per-link
/// errors, when the file gives them.
fn build_n<M, const N: usize>(
    spec: &ScenarioSpec,
    model: M,
    truth: impl FnOnce(&LinkUncertainty<f64, N>) -> Result<M, TreeError>,
    default_name: &str,
    reading: Option<PaperReading<f64>>,
) -> Result<BuiltN<M, N>, TreeError>
where
    M: Clone + PartialEq,
{
    let p: PlantSpec<N> = from_tree(&spec.plant, &at("plant"))?;
    let global = |u: Result<ModelUncertainty<f64>, ParamError>| {
        u.map(|u| (u, model.clone()))
            .map_err(param("plant.uncertainty"))
    };
    let (uncertainty, true_model) = match uncertainty_spec(p.uncertainty.as_ref())? {
        UncertaintySpec::Global(a) => global(ModelUncertainty::uniform(a))?,
        UncertaintySpec::Terms {
            mass,
            coriolis,
            gravity,
        } => global(ModelUncertainty::new(mass, coriolis, gravity))?,
        UncertaintySpec::Links { links } => {
            if links.len() != N {
                return Err(TreeError::at(
                    at(LINKS),
                    format!("{} values; the robot has {N} links", links.len()),
                ));
            }
            let links =
                LinkUncertainty::new(SVector::from_column_slice(&links)).map_err(param(LINKS))?;
            (ModelUncertainty::none(), truth(&links)?)
        }
    };
    check_vec("plant.q0", &p.q0)?;
    check_vec("plant.qd0", &p.qd0)?;
    let mut terms = Vec::new();
    for (k, d) in p.disturbance.iter().enumerate() {
        terms.push(disturbance_term(d, &format!("plant.disturbance[{k}]"))?);
    }
    let plant = PerturbedPlant::new(true_model, uncertainty, DisturbanceSum { terms });

    let r: ReferenceSpec<N> = from_tree(&spec.reference, &at("reference"))?;
    let reference = reference(&r)?;
    let c: ControllerSpec<N> = from_tree(&spec.controller, &at("controller"))?;
    let surface = c.surface;
    revalidate_law(&c.law).map_err(param("controller.law"))?;
    revalidate_observer(&c.observer).map_err(param("controller.observer"))?;
    let controller = SlidingModeController::new(model, surface, c.law, c.adaptation, c.observer);

    let (sim, integrator) = sim_config(&spec.simulation)?;
    let metrics = MetricsConfig::new(
        spec.metrics.horizon.unwrap_or(sim.t_final()),
        spec.metrics.settling_band.unwrap_or(0.05),
    )
    .map_err(param("metrics"))?;
    check_output(&spec.output, &sim)?;
    Ok(BuiltN {
        name: spec
            .name
            .clone()
            .unwrap_or_else(|| default_name.to_string()),
        closed_loop: ClosedLoop::new(plant, controller, reference).sharing_nominal_model(),
        x0: JointState::new(p.q0, p.qd0),
        sim,
        metrics,
        integrator,
        output: spec.output.clone(),
        reading,
        robot_file: None,
    })
}

fn check_vec<const N: usize>(path: &str, v: &SVector<f64, N>) -> Result<(), TreeError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(TreeError::at(
            at(path).join(&KeyPath(vec![crate::source::Seg::Index(i)])),
            "must be finite",
        )),
        None => Ok(()),
    }
}

fn disturbance_term<const N: usize>(
    d: &DisturbanceSpec<N>,
    path: &str,
) -> Result<Term<N>, TreeError> {
    let finite = |name: &str, x: f64| {
        if x.is_finite() {
            Ok(x)
        } else {
            Err(TreeError::at(at(path).key(name), "must be finite"))
        }
    };
    let sub = |name: &str| format!("{path}.{name}");
    Ok(match d {
        DisturbanceSpec::Paper => {
            if N != 2 {
                return Err(TreeError::at(
                    at(path),
                    "the article's disturbance is 2-DOF",
                ));
            }
            let pi = std::f64::consts::PI;
            Term::Sinusoid {
                amplitude: SVector::from_fn(|i, _| [18.0, 10.0][i]),
                omega: SVector::repeat(pi),
                phase: SVector::from_fn(|i, _| [std::f64::consts::FRAC_PI_2, 0.0][i]),
            }
        }
        DisturbanceSpec::Sinusoid {
            amplitude,
            omega,
            phase,
        } => {
            check_vec(&sub("amplitude"), amplitude)?;
            check_vec(&sub("omega"), omega)?;
            check_vec(&sub("phase"), phase)?;
            Term::Sinusoid {
                amplitude: *amplitude,
                omega: *omega,
                phase: *phase,
            }
        }
        DisturbanceSpec::Constant { value } => {
            check_vec(&sub("value"), value)?;
            Term::Constant(*value)
        }
        DisturbanceSpec::Step { time, value } => {
            check_vec(&sub("value"), value)?;
            Term::Step(finite("time", *time)?, *value)
        }
        DisturbanceSpec::Ramp { start, slope, stop } => {
            check_vec(&sub("slope"), slope)?;
            let start = finite("start", *start)?;
            let stop = match stop {
                Some(s) if !s.is_finite() || *s < start => {
                    return Err(TreeError::at(
                        at(path).key("stop"),
                        "must be finite and >= start",
                    ));
                }
                Some(s) => *s,
                None => f64::INFINITY,
            };
            Term::Ramp(start, *slope, stop)
        }
        DisturbanceSpec::Noise {
            std,
            cutoff,
            seed,
            components,
        } => {
            check_vec(&sub("std"), std)?;
            if std.iter().any(|s| *s < 0.0) {
                return Err(TreeError::at(at(path).key("std"), "must be >= 0"));
            }
            if !(cutoff.is_finite() && *cutoff > 0.0) {
                return Err(TreeError::at(
                    at(path).key("cutoff"),
                    "must be finite and > 0",
                ));
            }
            if *components == 0 || *components > 4096 {
                return Err(TreeError::at(
                    at(path).key("components"),
                    "must lie in 1..=4096",
                ));
            }
            let mut rng = SplitMix::new(*seed);
            let scale = (2.0 / *components as f64).sqrt();
            let comps = (0..*components)
                .map(|_| {
                    std::array::from_fn(|i| {
                        let w = cutoff * (1.0 - rng.next_f64());
                        let p = 2.0 * std::f64::consts::PI * rng.next_f64();
                        (std[i] * scale, w, p)
                    })
                })
                .collect();
            Term::Noise(comps)
        }
    })
}

fn reference<const N: usize>(r: &ReferenceSpec<N>) -> Result<AnyReference<N>, TreeError> {
    Ok(match r {
        ReferenceSpec::Paper => {
            if N != 2 {
                return Err(TreeError::at(
                    at("reference.kind"),
                    "the article's reference is 2-DOF",
                ));
            }
            // ExponentialTrajectory::paper()'s values, for N = 2.
            let offset = SVector::<f64, N>::from_fn(|i, _| [1.25, 1.25][i]);
            let coefficients =
                nalgebra::SMatrix::<f64, N, 2>::from_fn(|i, k| [[-1.4, 0.35], [1.0, -0.25]][i][k]);
            let rates = SVector::<f64, 2>::new(1.0, 4.0);
            AnyReference::Exponential(
                ExponentialTrajectory::new(offset, coefficients, rates)
                    .map_err(param("reference"))?,
            )
        }
        ReferenceSpec::Sinusoid {
            center,
            amplitude,
            omega,
            phase,
        } => {
            for (n, v) in [
                ("center", center),
                ("amplitude", amplitude),
                ("omega", omega),
                ("phase", phase),
            ] {
                check_vec(&format!("reference.{n}"), v)?;
            }
            AnyReference::Sinusoid(SinusoidalTrajectory {
                center: *center,
                amplitude: *amplitude,
                omega: *omega,
                phase: *phase,
            })
        }
        ReferenceSpec::Constant { q } => {
            check_vec("reference.q", q)?;
            AnyReference::Constant(*q)
        }
        ReferenceSpec::Quintic { times, points } => {
            if times.len() < 2 || times.len() != points.len() {
                return Err(TreeError::at(
                    at("reference.points"),
                    "need at least two via-points, one per time",
                ));
            }
            if let Some(k) = times
                .windows(2)
                .position(|w| !(w[0].is_finite() && w[1].is_finite() && w[1] > w[0]))
            {
                return Err(TreeError::at(
                    at(&format!("reference.times[{}]", k + 1)),
                    "times must be finite and strictly increasing",
                ));
            }
            for (k, p) in points.iter().enumerate() {
                check_vec(&format!("reference.points[{k}]"), p)?;
            }
            AnyReference::Quintic(times.clone(), points.clone())
        }
    })
}

/// Re-runs the constructors of the variants whose deserialisation does not validate yet.
fn revalidate_law(law: &AnyReachingLaw<f64>) -> Result<(), ParamError> {
    match law {
        AnyReachingLaw::Exponential(l) => {
            ExponentialReachingLaw::new(l.k(), l.switching()).map(drop)
        }
        AnyReachingLaw::ConstantRate(l) => ConstantRateReachingLaw::new(l.switching()).map(drop),
        #[allow(unreachable_patterns)]
        _ => Ok(()),
    }
}

fn revalidate_observer<const N: usize>(o: &AnyObserver<f64, N>) -> Result<(), ParamError> {
    match o {
        AnyObserver::Disturbance(d) => DisturbanceObserver::new(*d.gain()).map(drop),
        #[allow(unreachable_patterns)]
        _ => Ok(()),
    }
}

fn sim_config(s: &SimulationSpec) -> Result<(SimConfig<f64>, &'static str), TreeError> {
    let sim = param("simulation");
    Ok(match *s {
        SimulationSpec::Rk4 {
            step,
            t_final,
            record_interval,
        } => (
            SimConfig::new(
                t_final,
                record_interval.unwrap_or(step),
                Integrator::Rk4 { step },
            )
            .map_err(sim)?,
            "rk4",
        ),
        SimulationSpec::SampledData {
            period,
            substeps,
            t_final,
            record_interval,
        } => (
            SimConfig::new(
                t_final,
                record_interval.unwrap_or(period),
                Integrator::SampledData { period, substeps },
            )
            .map_err(sim)?,
            "sampled_data",
        ),
        SimulationSpec::DormandPrince {
            t_final,
            record_interval,
            rtol,
            atol,
            initial_step,
            min_step,
            max_step,
            step_limit,
        } => {
            let c = SimConfig::new(
                t_final,
                record_interval,
                Integrator::DormandPrince(Tolerances {
                    rtol,
                    atol,
                    initial_step,
                    min_step,
                    max_step,
                }),
            )
            .map_err(&sim)?;
            let c = match step_limit {
                Some(steps) => c.with_step_limit(steps).map_err(&sim)?,
                None => c,
            };
            (c, "dormand_prince")
        }
    })
}

fn check_output(o: &OutputSpec, sim: &SimConfig<f64>) -> Result<(), TreeError> {
    if let Some(k) = o.plots.iter().position(|p| !PLOTS.contains(&p.as_str())) {
        return Err(TreeError::at(
            at(&format!("output.plots[{k}]")),
            format!(
                "unknown figure {:?} (one of {})",
                o.plots[k],
                PLOTS.join(", ")
            ),
        ));
    }
    let r = o.csv_interval / sim.output_interval();
    if !(o.csv_interval.is_finite() && r >= 1.0 - 1e-9 && (r - r.round()).abs() < 1e-6 * r) {
        return Err(TreeError::at(
            at("output.csv_interval"),
            "must be a positive multiple of the recording interval",
        ));
    }
    Ok(())
}
