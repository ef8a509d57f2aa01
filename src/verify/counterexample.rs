//! What a check returns: a [`Report`] when every case passed, a [`Counterexample`]
//! a person can read when one did not.

use std::boxed::Box;
use std::fmt;
use std::string::String;
use std::vec::Vec;

/// The claim a check tests. Each names its source.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[non_exhaustive]
pub enum Property {
    /// r(−s) = −r(s): the law treats both sides of the surface alike.
    Oddness,
    /// r is continuous away from s = 0, and at s = 0 when the law claims continuity.
    Continuity,
    /// sᵢ ṡᵢ < 0 whenever |sᵢ| exceeds the law's band (the reaching condition).
    ReachingCondition,
    /// V̇ ≤ −η |s| with V = ½ s² per joint, η the law's claimed decrease rate.
    LyapunovDecrease,
    /// The simulated time to reach |s| ≤ ε does not exceed the law's analytic bound.
    ReachingTime,
    /// Theorem 1 (Eq. 23–25): V̇ ≤ −η ‖s‖₁ for V = ½ sᵀs + V_K(K̃) under Assumption 1.
    AdaptiveLyapunovDecrease,
    /// Lemma 2: for a constant F, F̃(t) = F̃(0) e^{−k t}.
    ObserverExponentialDecay,
    /// Lemma 2: |F̃ᵢ(t)| ≤ e^{−kᵢt}|F̃ᵢ(0)| + (1 − e^{−kᵢt}) sup|Ḟᵢ|/kᵢ.
    ObserverErrorBound,
    /// M(q) = M(q)ᵀ.
    MassMatrixSymmetric,
    /// M(q) positive definite.
    MassMatrixPositiveDefinite,
    /// Ṁ − 2C is skew-symmetric (the passivity property of a Christoffel-form C).
    SkewSymmetry,
    /// Closed loop: s enters the band |sᵢ| ≤ ε no later than the bound and stays.
    ClosedLoopReaching,
    /// Closed loop: the tracking error ends within |e1ᵢ| ≤ ε/cᵢ.
    ClosedLoopTracking,
    /// A claim of the caller's own, stated in the text (for checks run with
    /// [`run_cases`](super::run_cases)).
    Custom(&'static str),
    /// The verification harness itself ran to completion (a failure here is not the
    /// law's: the step budget was exhausted or the code under test panicked).
    Harness,
    /// An adaptive gain stays in its claimed interval (σ-modification, projection,
    /// Plestan et al. 2010).
    GainBounded,
    /// Moreno & Osorio (2012): V̇ ≤ −γV^{1/2} for the super-twisting V = ζᵀPζ.
    SuperTwistingLyapunovDecrease,
    /// Moreno & Osorio (2012): V^{1/2} falls to r within 2(V0^{1/2} − r)/γ.
    SuperTwistingReachingTime,
    /// Shtessel, Taleb & Plestan (2012): the adaptive super-twisting gain stays bounded
    /// and s reaches the real sliding band.
    AdaptiveSuperTwisting,
    /// An observer's error follows its claimed linear error dynamics exactly (DO, NDO,
    /// ESO, high-gain observer).
    ObserverLinearErrorDynamics,
    /// For a constant F, |F̃(t)| ≤ |F̃(0)|e^{−λt}Σ_{k<μ}(λt)^k/k! (the ESO: λ = ω0, μ = 3).
    ObserverExponentialEnvelope,
    /// A sliding-mode differentiator/FTDO: F̂ = F (to the sampling accuracy) after the
    /// claimed finite time T, for |F^{(n)}| ≤ L.
    ObserverFiniteTimeExactness,
    /// Chen et al. (2000): V = d̃ᵀXᵀM0Xd̃ decreases as V̇ = −d̃ᵀ(X + Xᵀ − XᵀṀ0X)d̃ for a
    /// constant torque disturbance d.
    ChenLyapunovDecrease,
    /// A surface's claimed sliding velocity e2 = v(e1, ζ) lies on s = 0 (and its claimed
    /// ζ̇ is the surface's own state rate).
    SurfaceSlidingVelocity,
    /// A surface's rate terms: ṡ = Γ ë1 + ψ (central difference), Γ ≥ 0, Γ·(Γ⁻¹ψ) = ψ.
    SurfaceRate,
    /// On s = 0, e1 reaches |e1| ≤ the surface's band by its claimed origin time.
    SurfaceOriginTime,
    /// On s = 0, |e1(t)| stays within the surface's claimed decay envelope.
    SurfaceDecay,
}

impl Property {
    /// A one-line statement of the claim, with its source.
    pub fn statement(&self) -> &'static str {
        match self {
            Self::Oddness => "oddness: r(−s) = −r(s)",
            Self::Continuity => "continuity of r(s) (away from s = 0; at s = 0 if claimed)",
            Self::ReachingCondition => "reaching condition: sᵢ·ṡᵢ < 0 outside the band",
            Self::LyapunovDecrease => "Lyapunov decrease: V̇ ≤ −η(|s|)·|s|, V = ½s²",
            Self::ReachingTime => "finite-time reaching: t(|s| ≤ ε) ≤ the law's bound",
            Self::AdaptiveLyapunovDecrease => {
                "Theorem 1 (Eq. 23–25): V̇ ≤ −η‖s‖₁, V = ½sᵀs + V_K(K̃), under Assumption 1"
            }
            Self::ObserverExponentialDecay => "Lemma 2: F̃(t) = F̃(0)·e^{−kt} for constant F",
            Self::ObserverErrorBound => "Lemma 2: |F̃(t)| ≤ e^{−kt}|F̃(0)| + (1 − e^{−kt})·sup|Ḟ|/k",
            Self::MassMatrixSymmetric => "M(q) symmetric",
            Self::MassMatrixPositiveDefinite => "M(q) positive definite",
            Self::SkewSymmetry => "Ṁ − 2C skew-symmetric",
            Self::ClosedLoopReaching => "closed loop: |sᵢ| ≤ ε reached within the bound, and kept",
            Self::ClosedLoopTracking => "closed loop: final |e1ᵢ| ≤ ε/cᵢ",
            Self::Custom(statement) => statement,
            Self::Harness => "the verification harness completed",
            Self::GainBounded => "adaptive gain bounded: K stays in its claimed interval",
            Self::SuperTwistingLyapunovDecrease => {
                "super-twisting (Moreno & Osorio 2012): V̇ ≤ −γ·V^{1/2}, V = ζᵀPζ"
            }
            Self::SuperTwistingReachingTime => {
                "super-twisting (Moreno & Osorio 2012): V^{1/2} ≤ r within 2(V0^{1/2} − r)/γ"
            }
            Self::AdaptiveSuperTwisting => {
                "adaptive super-twisting (Shtessel et al. 2012): α bounded, |s| ≤ band reached"
            }
            Self::ObserverLinearErrorDynamics => {
                "observer: F̃ follows the claimed linear error dynamics"
            }
            Self::ObserverExponentialEnvelope => {
                "observer, constant F: |F̃(t)| ≤ |F̃(0)|e^{−λt}Σ_{k<μ}(λt)^k/k!"
            }
            Self::ObserverFiniteTimeExactness => {
                "observer: F̂ = F (to L·hⁿ) after T, for |F^{(n)}| ≤ L"
            }
            Self::ChenLyapunovDecrease => {
                "Chen et al. 2000: V̇ = −d̃ᵀ(X + Xᵀ − XᵀṀ0X)d̃, V = d̃ᵀXᵀM0Xd̃"
            }
            Self::SurfaceSlidingVelocity => "surface: the claimed e2 = v(e1, ζ) lies on s = 0",
            Self::SurfaceRate => "surface: ṡ = Γë1 + ψ, Γ ≥ 0, Γ·(Γ⁻¹ψ) = ψ",
            Self::SurfaceOriginTime => "surface: on s = 0, |e1| ≤ band by the claimed time",
            Self::SurfaceDecay => "surface: on s = 0, |e1(t)| ≤ the claimed envelope",
        }
    }
}

impl fmt::Display for Property {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.statement())
    }
}

/// The relation a measured value had to satisfy with its bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// measured ≤ bound.
    AtMost,
    /// measured < bound.
    Below,
    /// measured > bound.
    Above,
    /// measured ≥ bound.
    AtLeast,
    /// measured = bound (within the stated tolerance).
    Equal,
}

impl fmt::Display for Relation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::AtMost => "≤",
            Self::Below => "<",
            Self::Above => ">",
            Self::AtLeast => "≥",
            Self::Equal => "=",
        })
    }
}

/// A named input of a counterexample: a scalar or a vector.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// One number.
    Scalar(f64),
    /// One number per joint.
    Vector(Vec<f64>),
    /// Text (e.g. the kind of disturbance signal).
    Text(String),
}

impl From<f64> for Value {
    fn from(x: f64) -> Self {
        Self::Scalar(x)
    }
}

impl<const N: usize> From<nalgebra::SVector<f64, N>> for Value {
    fn from(v: nalgebra::SVector<f64, N>) -> Self {
        Self::Vector(v.iter().copied().collect())
    }
}

impl From<Vec<f64>> for Value {
    fn from(v: Vec<f64>) -> Self {
        Self::Vector(v)
    }
}

impl From<String> for Value {
    fn from(s: String) -> Self {
        Self::Text(s)
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Self {
        Self::Text(s.into())
    }
}

fn fmt_num(x: f64, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if x == 0.0 || (1e-3..1e4).contains(&x.abs()) {
        write!(f, "{x:.6}")
    } else {
        write!(f, "{x:.6e}")
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Scalar(x) => fmt_num(*x, f),
            Self::Vector(v) => {
                f.write_str("[")?;
                for (i, x) in v.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    fmt_num(*x, f)?;
                }
                f.write_str("]")
            }
            Self::Text(s) => f.write_str(s),
        }
    }
}

/// A (shrunk) input on which a claim fails, with the values that show it.
///
/// `Display` prints the claim, every input (s, gains, disturbance, …), the measured
/// quantity (V̇, a reaching time, …) and the bound it broke.
#[derive(Debug, Clone, PartialEq)]
pub struct Counterexample {
    /// The claim that failed.
    pub property: Property,
    /// The inputs, by name (e.g. `s`, `K̂`, `F̃`), in the order they are printed.
    pub inputs: Vec<(String, Value)>,
    /// The name of the measured quantity (e.g. `V̇`) and its value.
    pub measured: (&'static str, f64),
    /// The relation the measured value had to satisfy.
    pub relation: Relation,
    /// The bound it had to satisfy the relation with.
    pub bound: f64,
    /// What the bound is (e.g. `−η·‖s‖₁`).
    pub bound_description: &'static str,
    /// Free-form explanation (which joint, which region, …); may be empty.
    pub note: Box<str>,
}

impl Counterexample {
    /// A counterexample to `property`: `measured` should have been `relation` `bound`.
    pub fn new(
        property: Property,
        measured: (&'static str, f64),
        relation: Relation,
        bound: f64,
        bound_description: &'static str,
    ) -> Self {
        Self {
            property,
            inputs: Vec::new(),
            measured,
            relation,
            bound,
            bound_description,
            note: Box::default(),
        }
    }

    /// Adds a named input.
    pub fn with(mut self, name: &str, value: impl Into<Value>) -> Self {
        self.inputs.push((name.into(), value.into()));
        self
    }

    /// Sets the note.
    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.note = note.into().into_boxed_str();
        self
    }

    /// The input called `name`, if present.
    pub fn input(&self, name: &str) -> Option<&Value> {
        self.inputs.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }
}

impl fmt::Display for Counterexample {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "counterexample to \"{}\"", self.property)?;
        let width = self
            .inputs
            .iter()
            .map(|(n, _)| n.chars().count())
            .chain([self.measured.0.chars().count(), 5])
            .max()
            .unwrap_or(5);
        for (name, value) in &self.inputs {
            writeln!(f, "  {name:<width$} = {value}")?;
        }
        write!(f, "  {:<width$} = ", self.measured.0)?;
        fmt_num(self.measured.1, f)?;
        writeln!(f)?;
        write!(f, "  {:<width$} = ", "bound")?;
        fmt_num(self.bound, f)?;
        writeln!(
            f,
            "   ({} must be {} {})",
            self.measured.0, self.relation, self.bound_description
        )?;
        if !self.note.is_empty() {
            writeln!(f, "  note: {}", self.note)?;
        }
        Ok(())
    }
}

impl std::error::Error for Counterexample {}

/// The tally of one property over the cases a check ran.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PropertyTally {
    /// The property.
    pub property: Property,
    /// Evaluations that carried a claim (joints inside a band, or conditions under which
    /// the law claims nothing, are not counted).
    pub evaluations: u64,
    /// The smallest slack (bound − measured, in the measured quantity's units) seen;
    /// `+∞` when nothing was evaluated. Near 0: the claim is tight there.
    pub min_slack: f64,
}

/// What a passing check did: how many cases, and per property how many evaluations
/// carried a claim and how tight it was.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Report {
    /// Random cases generated (proptest cases).
    pub cases: u32,
    /// Per property, in the order first evaluated.
    pub properties: Vec<PropertyTally>,
}

impl Report {
    /// Records one evaluation of `property` with slack `slack` (≥ 0 when it held).
    pub fn record(&mut self, property: Property, slack: f64) {
        match self.properties.iter_mut().find(|t| t.property == property) {
            Some(t) => {
                t.evaluations += 1;
                t.min_slack = t.min_slack.min(slack);
            }
            None => self.properties.push(PropertyTally {
                property,
                evaluations: 1,
                min_slack: slack,
            }),
        }
    }

    /// Declares `property` as checked even if no case carried a claim for it.
    pub fn declare(&mut self, property: Property) {
        if !self.properties.iter().any(|t| t.property == property) {
            self.properties.push(PropertyTally {
                property,
                evaluations: 0,
                min_slack: f64::INFINITY,
            });
        }
    }

    /// The tally of `property`, if it was checked.
    pub fn tally(&self, property: Property) -> Option<&PropertyTally> {
        self.properties.iter().find(|t| t.property == property)
    }

    /// Adds another report's tallies to this one.
    pub fn merge(&mut self, other: &Report) {
        self.cases += other.cases;
        for t in &other.properties {
            match self
                .properties
                .iter_mut()
                .find(|m| m.property == t.property)
            {
                Some(m) => {
                    m.evaluations += t.evaluations;
                    m.min_slack = m.min_slack.min(t.min_slack);
                }
                None => self.properties.push(*t),
            }
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "passed {} random cases:", self.cases)?;
        for t in &self.properties {
            write!(
                f,
                "  holds  {:<58} {:>7} evaluations, min slack ",
                t.property.statement(),
                t.evaluations
            )?;
            if t.min_slack.is_finite() {
                fmt_num(t.min_slack, f)?;
            } else {
                f.write_str("—")?;
            }
            writeln!(f)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_counterexample_prints_its_inputs_measured_value_bound_and_note() {
        let c = Counterexample::new(
            Property::Oddness,
            ("‖r(−s) + r(s)‖∞", 0.25),
            Relation::AtMost,
            1e-12,
            "1e-12·(1 + ‖r(s)‖∞)",
        )
        .with("s", Value::Vector(vec![0.0, -2.5, 12345.0]))
        .with("K", 0.001)
        .with("disturbance", "adversarial")
        .note("a note");
        // The names are padded to the widest, "‖r(−s) + r(s)‖∞" (15 characters).
        let expected = "counterexample to \"oddness: r(−s) = −r(s)\"\n\
            \x20 s               = [0.000000, -2.500000, 1.234500e4]\n\
            \x20 K               = 0.001000\n\
            \x20 disturbance     = adversarial\n\
            \x20 ‖r(−s) + r(s)‖∞ = 0.250000\n\
            \x20 bound           = 1.000000e-12   (‖r(−s) + r(s)‖∞ must be ≤ 1e-12·(1 + ‖r(s)‖∞))\n\
            \x20 note: a note\n";
        assert_eq!(c.to_string(), expected);
        // Without a note, no note line; short names pad to 5.
        let c = Counterexample::new(Property::Harness, ("t", 3.0), Relation::Below, 2.0, "T");
        assert_eq!(
            c.to_string(),
            "counterexample to \"the verification harness completed\"\n\
             \x20 t     = 3.000000\n\
             \x20 bound = 2.000000   (t must be < T)\n"
        );
    }

    #[test]
    fn numbers_print_fixed_from_1e_minus_3_to_below_1e4_and_as_exponents_elsewhere() {
        for (x, text) in [
            (0.0, "0.000000"),
            (1e-3, "0.001000"),
            (-1e-3, "-0.001000"),
            (9.99e-4, "9.990000e-4"),
            (9999.5, "9999.500000"),
            (1e4, "1.000000e4"),
            (-2e5, "-2.000000e5"),
            (f64::INFINITY, "inf"),
        ] {
            assert_eq!(Value::Scalar(x).to_string(), text, "{x}");
        }
        assert_eq!(Value::Vector(vec![]).to_string(), "[]");
        assert_eq!(Value::Vector(vec![1.0]).to_string(), "[1.000000]");
        assert_eq!(
            Value::Vector(vec![1.0, 2e-5]).to_string(),
            "[1.000000, 2.000000e-5]"
        );
    }

    #[test]
    fn relations_print_as_their_symbols() {
        let symbols = [
            (Relation::AtMost, "≤"),
            (Relation::Below, "<"),
            (Relation::Above, ">"),
            (Relation::AtLeast, "≥"),
            (Relation::Equal, "="),
        ];
        for (relation, symbol) in symbols {
            assert_eq!(relation.to_string(), symbol);
        }
    }

    #[test]
    fn a_report_prints_each_property_with_its_evaluations_and_slack() {
        let mut report = Report {
            cases: 3,
            ..Report::default()
        };
        report.record(Property::Oddness, 0.5);
        report.record(Property::Oddness, 2e-13);
        report.declare(Property::ReachingTime);
        let pad = |p: Property| " ".repeat(58 - p.statement().chars().count());
        let expected = format!(
            "passed 3 random cases:\n\
             \x20 holds  oddness: r(−s) = −r(s){}       2 evaluations, min slack 2.000000e-13\n\
             \x20 holds  finite-time reaching: t(|s| ≤ ε) ≤ the law's bound{}       0 evaluations, min slack —\n",
            pad(Property::Oddness),
            pad(Property::ReachingTime),
        );
        assert_eq!(report.to_string(), expected);
    }

    #[test]
    fn merged_reports_add_cases_and_evaluations_and_keep_the_smallest_slack() {
        let mut a = Report {
            cases: 3,
            ..Report::default()
        };
        a.record(Property::Oddness, 0.5);
        a.record(Property::Oddness, 0.25);
        let mut b = Report {
            cases: 4,
            ..Report::default()
        };
        b.record(Property::Oddness, 0.125);
        b.record(Property::Continuity, 2.0);
        a.merge(&b);
        assert_eq!(a.cases, 7);
        let tally = |p| *a.tally(p).unwrap();
        assert_eq!(tally(Property::Oddness).evaluations, 3);
        assert_eq!(tally(Property::Oddness).min_slack, 0.125);
        assert_eq!(tally(Property::Continuity).evaluations, 1);
        assert_eq!(tally(Property::Continuity).min_slack, 2.0);
        assert_eq!(a.properties.len(), 2);
    }
}
