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
