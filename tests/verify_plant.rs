//! The 2-DOF arm of Eq. (29): M(q) symmetric positive definite, Ṁ − 2C skew-symmetric
//! for the Christoffel-form C, and the article's printed C and m11 found wanting.

use proptest::prelude::*;
use slidemode::plants::{CoriolisForm, GravityForm, InertiaForm, TwoLinkArm, TwoLinkParams};
use slidemode::verify::{
    ModelCheckConfig, Property, cases, check_mass_matrix, check_skew_symmetry, mass_matrix_at,
    run_cases, skew_symmetry_at, strategies,
};

fn arm(inertia: InertiaForm, coriolis: CoriolisForm) -> TwoLinkArm<f64> {
    TwoLinkArm::new(TwoLinkParams {
        inertia,
        coriolis,
        gravity: GravityForm::Physical,
        ..TwoLinkParams::paper()
    })
    .unwrap()
}

#[test]
fn mass_matrix_is_spd_for_all_q_at_the_paper_parameters() {
    for inertia in [InertiaForm::Textbook, InertiaForm::Printed] {
        let report = check_mass_matrix(
            &arm(inertia, CoriolisForm::Textbook),
            &ModelCheckConfig::default(),
        )
        .unwrap_or_else(|e| panic!("{inertia:?}: {e}"));
        assert!(
            report
                .tally(Property::MassMatrixPositiveDefinite)
                .unwrap()
                .evaluations
                > 0
        );
    }
}

#[test]
fn textbook_coriolis_makes_m_dot_minus_2c_skew() {
    check_skew_symmetry(
        &arm(InertiaForm::Textbook, CoriolisForm::Textbook),
        &ModelCheckConfig::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn printed_coriolis_is_not_skew() {
    let err = check_skew_symmetry(
        &arm(InertiaForm::Textbook, CoriolisForm::Printed),
        &ModelCheckConfig::default(),
    )
    .unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::SkewSymmetry);
    assert!(c.measured.1 > c.bound);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    /// The textbook model stays SPD and skew for every parameter within ±30 % of §5's.
    #[test]
    fn textbook_model_is_spd_and_skew_under_parameter_perturbations(
        params in strategies::two_link_params(TwoLinkParams::paper(), 0.3),
        x in strategies::joint_state::<2>(core::f64::consts::PI, 5.0),
    ) {
        let model = TwoLinkArm::new(TwoLinkParams { inertia: InertiaForm::Textbook, coriolis: CoriolisForm::Textbook, ..params }).unwrap();
        if let Err(c) = mass_matrix_at(&model, &x.q) { return Err(TestCaseError::fail(c.to_string())); }
        if let Err(c) = skew_symmetry_at(&model, &x.q, &x.qd) { return Err(TestCaseError::fail(c.to_string())); }
    }
}

/// With j1 small and r1 > r2 the printed m11 = (m1 + m2)r2² + 2m2r1r2 cos q2 + j1 goes
/// negative at q2 ≈ π: the printed M is not an inertia matrix for every arm (it is for
/// §5's, where j1 = 5 dominates). The textbook form is SPD for the same parameters.
#[test]
fn printed_inertia_is_not_positive_definite_for_every_arm() {
    let strategy = (
        strategies::two_link_params(
            TwoLinkParams {
                j1: 0.5,
                j2: 0.5,
                ..TwoLinkParams::paper()
            },
            0.9,
        ),
        strategies::joint_state::<2>(core::f64::consts::PI, 0.0),
    );
    let check = |form: InertiaForm| {
        run_cases(256, 7, &strategy, |(params, x), _| {
            let model = TwoLinkArm::new(TwoLinkParams {
                inertia: form,
                ..*params
            })
            .unwrap();
            mass_matrix_at(&model, &x.q).map(|_| ()).map_err(|c| {
                c.with(
                    "m1, m2, r1, r2, j1, j2",
                    vec![
                        params.m1, params.m2, params.r1, params.r2, params.j1, params.j2,
                    ],
                )
            })
        })
    };
    assert!(check(InertiaForm::Textbook).is_ok());
    let err = check(InertiaForm::Printed).unwrap_err();
    let c = err.counterexample().expect("a counterexample");
    println!("{c}");
    assert_eq!(c.property, Property::MassMatrixPositiveDefinite);
}

/// The perturbed arms span ±30 % of every parameter of the nominal one (m1, m2, r1, r2, j1,
/// j2 each scaled by its own factor in [0.7, 1.3]), g and the forms kept.
#[test]
fn the_perturbed_arms_span_every_parameter() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let nominal = TwoLinkParams::paper();
    let strategy = strategies::two_link_params(nominal, 0.3);
    let mut runner = TestRunner::deterministic();
    let arms: Vec<TwoLinkParams<f64>> = (0..200)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();
    type Field = fn(&TwoLinkParams<f64>) -> f64;
    let fields: [(&str, Field); 6] = [
        ("m1", |p| p.m1),
        ("m2", |p| p.m2),
        ("r1", |p| p.r1),
        ("r2", |p| p.r2),
        ("j1", |p| p.j1),
        ("j2", |p| p.j2),
    ];
    for (name, field) in fields {
        let ratios: Vec<f64> = arms.iter().map(|p| field(p) / field(&nominal)).collect();
        let (lo, hi) = ratios
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
        assert!(lo >= 0.7 && hi <= 1.3, "{name}: ratios in [{lo}, {hi}]");
        assert!(
            lo < 0.75 && hi > 1.25,
            "{name}: ratios only in [{lo}, {hi}]"
        );
    }
    assert!(
        arms.iter()
            .all(|p| p.g == nominal.g && p.inertia == nominal.inertia)
    );
}

// ---------------------------------------------------------------------------------
// The model checks by hand, on models written out entry by entry.
// ---------------------------------------------------------------------------------

/// M(q) = `m` + q₁³·e₁e₁ᵀ and C(q, q̇) = `c_scale`·½Ṁ (Ṁ = 3q₁²q̇₁·e₁e₁ᵀ): with c_scale = 1,
/// Ṁ − 2C = 0 up to the central difference's error.
struct HandModel<const N: usize> {
    m: nalgebra::SMatrix<f64, N, N>,
    c_scale: f64,
}

impl<const N: usize> slidemode::model::RobotModel<f64, N> for HandModel<N> {
    fn mass_matrix(&self, q: &nalgebra::SVector<f64, N>) -> nalgebra::SMatrix<f64, N, N> {
        let mut m = self.m;
        m[(0, 0)] += q[0].powi(3);
        m
    }
    fn coriolis_matrix(
        &self,
        q: &nalgebra::SVector<f64, N>,
        qd: &nalgebra::SVector<f64, N>,
    ) -> nalgebra::SMatrix<f64, N, N> {
        let mut c = nalgebra::SMatrix::zeros();
        c[(0, 0)] = self.c_scale * 0.5 * 3.0 * q[0] * q[0] * qd[0];
        c
    }
    fn gravity(&self, _: &nalgebra::SVector<f64, N>) -> nalgebra::SVector<f64, N> {
        nalgebra::SVector::zeros()
    }
}

fn hand<const N: usize>(rows: [[f64; N]; N], c_scale: f64) -> HandModel<N> {
    HandModel {
        m: nalgebra::SMatrix::from_fn(|i, j| rows[i][j]),
        c_scale,
    }
}

/// Slacks: 1e-12·max|Mᵢⱼ| − max|M − Mᵀ| and the smallest Cholesky pivot dₖ = Mₖₖ −
/// Σⱼ<ₖ Lₖⱼ² minus that tolerance. For [[4, 2, 2], [2, 5, 3], [2, 3, 3]]: L = [[2], [1, 2],
/// [1, 1, 1]], pivots 4, 4, 1.
#[test]
fn mass_matrix_slacks_by_hand() {
    let q = nalgebra::SVector::zeros();
    let (symmetry, pivot) = mass_matrix_at(&hand([[4.0, 1.0], [1.0, 2.0]], 1.0), &q).unwrap();
    assert!((symmetry - 4e-12).abs() < 1e-26, "{symmetry}");
    // d₂ = 2 − (1/2)² = 1.75.
    assert!((pivot - (1.75 - 4e-12)).abs() < 1e-15, "{pivot}");
    let m3 = [[4.0, 2.0, 2.0], [2.0, 5.0, 3.0], [2.0, 3.0, 3.0]];
    let (symmetry, pivot) = mass_matrix_at(&hand(m3, 1.0), &nalgebra::SVector::zeros()).unwrap();
    assert!((symmetry - 5e-12).abs() < 1e-26, "{symmetry}");
    assert!((pivot - (1.0 - 5e-12)).abs() < 1e-15, "{pivot}");
}

#[test]
fn an_asymmetric_or_indefinite_mass_matrix_is_rejected_with_its_entries() {
    use slidemode::verify::Relation;
    let q = nalgebra::SVector::zeros();
    // Asymmetry at rounding level passes; 1e-9 does not.
    // Its slack is the tolerance minus the asymmetry: 1e-12 − 1e-13 (to the rounding of
    // 0.5 + 1e-13).
    let (symmetry, _) = mass_matrix_at(&hand([[1.0, 0.5], [0.5 + 1e-13, 1.0]], 1.0), &q).unwrap();
    assert!((symmetry - 9e-13).abs() < 1e-16, "{symmetry}");
    let c = mass_matrix_at(&hand([[1.0, 0.5], [0.5 + 1e-9, 1.0]], 1.0), &q).unwrap_err();
    assert_eq!(c.property, Property::MassMatrixSymmetric, "{c}");
    assert!((c.measured.1 - 1e-9).abs() < 1e-15, "{c}");
    assert_eq!((c.relation, c.bound), (Relation::AtMost, 1e-12), "{c}");
    assert_eq!(
        c.input("M (row-major)"),
        Some(&vec![1.0, 0.5, 0.5 + 1e-9, 1.0].into())
    );
    // Pivot 1 − 2² = −3 (scale 2).
    let c = mass_matrix_at(&hand([[1.0, 2.0], [2.0, 1.0]], 1.0), &q).unwrap_err();
    assert_eq!(c.property, Property::MassMatrixPositiveDefinite, "{c}");
    assert_eq!(c.measured.1, -3.0, "{c}");
    assert_eq!((c.relation, c.bound), (Relation::Above, 2e-12), "{c}");
    // Positive but below 1e-12·max|Mᵢⱼ|: numerically singular.
    let c = mass_matrix_at(&hand([[1.0, 0.0], [0.0, 1e-13]], 1.0), &q).unwrap_err();
    assert_eq!(c.property, Property::MassMatrixPositiveDefinite, "{c}");
    assert_eq!(c.measured.1, 1e-13, "{c}");
    // A pivot of exactly the tolerance is refused too: it must be above it.
    let c = mass_matrix_at(&hand([[1.0, 0.0], [0.0, 1e-12]], 1.0), &q).unwrap_err();
    assert_eq!((c.measured.1, c.bound), (1e-12, 1e-12), "{c}");
    // A zero pivot before the last: the factorisation stops there and reports 0 (going on
    // would divide by it).
    let singular = [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let c = mass_matrix_at(&hand(singular, 1.0), &nalgebra::SVector::zeros()).unwrap_err();
    assert_eq!(c.measured.1, 0.0, "{c}");
}

/// Cholesky of [[4, 4, 2], [4, 5, 3], [2, 3, 3]] = L Lᵀ with L = [[2], [2, 1], [1, 1, 1]]:
/// L₂₁ = (3 − L₂₀L₁₀)/L₁₁ = 1 uses an off-diagonal product that is not 1, so pivots 4, 1, 1.
#[test]
fn a_cholesky_with_non_unit_factors_by_hand() {
    let m = [[4.0, 4.0, 2.0], [4.0, 5.0, 3.0], [2.0, 3.0, 3.0]];
    let (_, pivot) = mass_matrix_at(&hand(m, 1.0), &nalgebra::SVector::zeros()).unwrap();
    assert!((pivot - (1.0 - 5e-12)).abs() < 1e-15, "{pivot}");
}

/// With C = ½Ṁ the skew check passes with slack ≈ its tolerance 1e-6·(1 + max|Ṁ| +
/// 2·max|C|) = 1e-6·(1 + 2·3q₁²q̇₁) at q₁ = 1, q̇₁ = 3 (Ṁ₁₁ = 9); with C = 0, A = Ṁ and
/// max|A + Aᵀ| = 18 and q̇ᵀ(Ṁ − 2C)q̇ = 9·3² = 81.
#[test]
fn skew_symmetry_by_hand() {
    use slidemode::verify::Relation;
    let (q, qd) = (
        nalgebra::SVector::from([1.0, 0.0]),
        nalgebra::SVector::from([3.0, -1.0]),
    );
    let rows = [[2.0, 0.0], [0.0, 1.0]];
    let slack = skew_symmetry_at(&hand(rows, 1.0), &q, &qd).unwrap();
    let tol = 1e-6 * (1.0 + 9.0 + 9.0);
    assert!((slack - tol).abs() < 1e-8, "{slack} vs {tol}");
    let c = skew_symmetry_at(&hand(rows, 0.0), &q, &qd).unwrap_err();
    assert_eq!(c.property, Property::SkewSymmetry, "{c}");
    assert!((c.measured.1 - 18.0).abs() < 1e-6, "{c}");
    assert_eq!(c.relation, Relation::AtMost);
    assert!((c.bound - 1e-6 * (1.0 + 9.0)).abs() < 1e-12, "{c}");
    let Some(slidemode::verify::Value::Scalar(power)) = c.input("q̇ᵀ(Ṁ − 2C)q̇") else {
        panic!("{c}")
    };
    assert!((power - 81.0).abs() < 1e-6, "{c}");
}

/// M = I (so Ṁ = 0 exactly), C = [[0, ε], [0, 0]], G = 0: A = Ṁ − 2C has
/// max|A + Aᵀ| = 2ε, against 1e-6·(1 + max|Ṁ| + 2·max|C|) = 1e-6·(1 + 2ε).
struct ConstantInertia(f64);

impl slidemode::model::RobotModel<f64, 2> for ConstantInertia {
    fn mass_matrix(&self, _: &nalgebra::Vector2<f64>) -> nalgebra::Matrix2<f64> {
        nalgebra::Matrix2::identity()
    }
    fn coriolis_matrix(
        &self,
        _: &nalgebra::Vector2<f64>,
        _: &nalgebra::Vector2<f64>,
    ) -> nalgebra::Matrix2<f64> {
        nalgebra::Matrix2::new(0.0, self.0, 0.0, 0.0)
    }
    fn gravity(&self, _: &nalgebra::Vector2<f64>) -> nalgebra::Vector2<f64> {
        nalgebra::Vector2::zeros()
    }
}

#[test]
fn the_skew_symmetry_slack_by_hand() {
    let (q, qd) = (
        nalgebra::Vector2::new(0.3, -1.0),
        nalgebra::Vector2::new(2.0, 0.5),
    );
    let eps = 1e-7;
    let slack = skew_symmetry_at(&ConstantInertia(eps), &q, &qd).unwrap();
    assert!(
        (slack - (1e-6 * (1.0 + 2.0 * eps) - 2.0 * eps)).abs() < 1e-20,
        "{slack}"
    );
    let c = skew_symmetry_at(&ConstantInertia(1e-6), &q, &qd).unwrap_err();
    assert_eq!(c.property, Property::SkewSymmetry, "{c}");
    assert_eq!(c.measured.1, 2e-6);
    assert!((c.bound - 1e-6 * (1.0 + 2e-6)).abs() < 1e-20, "{c}");
}

/// Ṁ comes from a central difference of step 1e-6/max(1, ‖q̇‖∞) in time, a move of at most
/// 1e-6 rad: the Christoffel-form arm stays skew at ‖q̇‖∞ = 10³ and 10⁶ rad/s (a fixed
/// step of 1e-6 s would move q by 1 rad at 10⁶ rad/s).
#[test]
fn skew_symmetry_holds_at_high_speed() {
    let model = arm(InertiaForm::Textbook, CoriolisForm::Textbook);
    for qd in [
        nalgebra::Vector2::new(1000.0, -300.0),
        nalgebra::Vector2::new(-20.0, 1000.0),
        nalgebra::Vector2::new(1e6, -3e5),
    ] {
        let q = nalgebra::Vector2::new(0.4, 1.3);
        skew_symmetry_at(&model, &q, &qd).unwrap_or_else(|c| panic!("{c}"));
    }
}

/// The arm, recording every q it is evaluated at.
struct Recording(TwoLinkArm<f64>, std::sync::Mutex<Vec<f64>>);

impl slidemode::model::RobotModel<f64, 2> for Recording {
    fn mass_matrix(&self, q: &nalgebra::Vector2<f64>) -> nalgebra::Matrix2<f64> {
        self.1.lock().unwrap().extend(q.iter());
        self.0.mass_matrix(q)
    }
    fn coriolis_matrix(
        &self,
        q: &nalgebra::Vector2<f64>,
        qd: &nalgebra::Vector2<f64>,
    ) -> nalgebra::Matrix2<f64> {
        self.0.coriolis_matrix(q, qd)
    }
    fn gravity(&self, q: &nalgebra::Vector2<f64>) -> nalgebra::Vector2<f64> {
        self.0.gravity(q)
    }
}

/// check_mass_matrix draws each qᵢ from [−q_max, q_max], both ends reached.
#[test]
fn the_mass_matrix_check_samples_q_over_its_range() {
    let model = Recording(
        arm(InertiaForm::Textbook, CoriolisForm::Textbook),
        Default::default(),
    );
    let config = ModelCheckConfig {
        cases: 200,
        q_max: 2.0,
        ..Default::default()
    };
    check_mass_matrix(&model, &config).unwrap();
    let q = model.1.into_inner().unwrap();
    let (min, max) = q
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    assert!(
        min >= -2.0 && max <= 2.0 && min < -1.8 && max > 1.8,
        "[{min}, {max}]"
    );
}
