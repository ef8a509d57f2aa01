//! Every invalid description gives its typed error (never a panic), naming the body.

use slidemode::dynamics::{
    BodyDescription, ChainDescription, DhConvention, DhLink, DhTable, DynamicsError, SerialChain,
};

fn unit_inertia() -> [[f64; 3]; 3] {
    [[0.1, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]]
}

/// A valid 3-body chain to break one field at a time.
fn valid() -> ChainDescription {
    let body = |name: &str, parent| {
        BodyDescription::revolute(name, parent, [0.0, 0.0, 1.0])
            .with_translation([0.3, 0.0, 0.0])
            .with_inertia(1.0, [0.1, 0.0, 0.0], unit_inertia())
    };
    ChainDescription {
        name: "test".into(),
        bodies: vec![body("a", None), body("b", Some(0)), body("c", Some(1))],
        gravity: [0.0, 0.0, -9.81],
    }
}

fn build(d: &ChainDescription) -> Result<SerialChain<f64, 3>, DynamicsError> {
    SerialChain::<f64, 3>::from_description(d)
}

fn with(f: impl FnOnce(&mut ChainDescription)) -> DynamicsError {
    let mut d = valid();
    f(&mut d);
    build(&d).expect_err("the broken description was accepted")
}

#[test]
fn the_valid_description_builds() {
    assert!(build(&valid()).is_ok());
}

#[test]
fn wrong_number_of_bodies_says_how_many() {
    let e = SerialChain::<f64, 4>::from_description(&valid()).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::DofMismatch {
            expected: 4,
            found: 3
        }
    );
    assert!(
        e.to_string().contains("N = 4") && e.to_string().contains("has 3"),
        "{e}"
    );
}

#[test]
fn parent_must_be_an_earlier_body() {
    // Out of range, self, and a later body (not topological).
    for parent in [7, 1, 2] {
        let e = with(|d| d.bodies[1].parent = Some(parent));
        assert_eq!(
            e,
            DynamicsError::InvalidParent {
                body: 1,
                name: "b".into(),
                parent
            }
        );
    }
}

#[test]
fn a_tree_is_accepted() {
    let mut d = valid();
    d.bodies[2].parent = Some(0);
    assert_eq!(build(&d).unwrap().parent(2), Ok(Some(0)));
}

#[test]
fn axis_must_be_unit() {
    let e = with(|d| d.bodies[2].axis = [0.0, 0.0, 2.0]);
    assert!(
        matches!(e, DynamicsError::NonUnitAxis { body: 2, norm, .. } if norm == 2.0),
        "{e:?}"
    );
    let e = with(|d| d.bodies[0].axis = [0.0; 3]);
    assert!(
        matches!(e, DynamicsError::NonUnitAxis { body: 0, norm, .. } if norm == 0.0),
        "{e:?}"
    );
}

#[test]
fn placement_must_be_a_rotation() {
    let e = with(|d| {
        d.bodies[1].placement_rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]
    });
    assert!(
        matches!(e, DynamicsError::InvalidRotation { body: 1, determinant, .. } if determinant < 0.0),
        "{e:?}"
    );
    let e = with(|d| d.bodies[1].placement_rotation[0][0] = 1.1);
    assert!(
        matches!(e, DynamicsError::InvalidRotation { body: 1, .. }),
        "{e:?}"
    );
}

#[test]
fn mass_must_not_be_negative() {
    let e = with(|d| d.bodies[1].inertial.mass = -0.5);
    assert_eq!(
        e,
        DynamicsError::NegativeMass {
            body: 1,
            name: "b".into(),
            mass: -0.5
        }
    );
}

#[test]
fn inertia_must_be_symmetric() {
    let e = with(|d| d.bodies[0].inertial.inertia_about_com[0][1] = 0.01);
    assert!(
        matches!(e, DynamicsError::AsymmetricInertia { body: 0, asymmetry, .. } if asymmetry == 0.01),
        "{e:?}"
    );
}

#[test]
fn inertia_must_be_positive_semidefinite() {
    let e = with(|d| {
        d.bodies[2].inertial.inertia_about_com =
            [[0.1, 0.0, 0.0], [0.0, -0.05, 0.0], [0.0, 0.0, 0.1]]
    });
    assert!(
        matches!(
            e,
            DynamicsError::InertiaNotPositiveSemidefinite { body: 2, min_eigenvalue, .. }
                if (min_eigenvalue + 0.05).abs() < 1e-12
        ),
        "{e:?}"
    );
    // Symmetric with positive diagonal, but indefinite.
    let e = with(|d| {
        d.bodies[2].inertial.inertia_about_com = [[0.1, 0.2, 0.0], [0.2, 0.1, 0.0], [0.0, 0.0, 0.1]]
    });
    assert!(
        matches!(
            e,
            DynamicsError::InertiaNotPositiveSemidefinite { body: 2, .. }
        ),
        "{e:?}"
    );
}

/// Sets one field of a body to an invalid value.
type Breaker = fn(&mut BodyDescription);

#[test]
fn nan_and_infinity_are_rejected_by_field() {
    let cases: [(&str, Breaker); 9] = [
        ("axis", |b| b.axis[0] = f64::NAN),
        ("placement_rotation", |b| {
            b.placement_rotation[2][2] = f64::NAN
        }),
        ("placement_translation", |b| {
            b.placement_translation[1] = f64::INFINITY
        }),
        ("mass", |b| b.inertial.mass = f64::NAN),
        ("com", |b| b.inertial.com[2] = f64::NAN),
        ("inertia_about_com", |b| {
            b.inertial.inertia_about_com[1][1] = f64::NAN
        }),
        ("armature", |b| b.dynamics.armature = f64::NAN),
        ("damping", |b| b.dynamics.damping = f64::INFINITY),
        ("friction", |b| b.dynamics.friction = f64::NAN),
    ];
    for (field, broken) in cases {
        let e = with(|d| broken(&mut d.bodies[1]));
        assert_eq!(
            e,
            DynamicsError::NonFinite {
                body: 1,
                name: "b".into(),
                field
            },
            "{field}"
        );
        assert!(e.to_string().contains(field), "{e}");
    }
    let e = with(|d| d.gravity[2] = f64::NAN);
    assert!(matches!(e, DynamicsError::NonFiniteGravity { .. }), "{e:?}");
    let chain = build(&valid()).unwrap();
    assert!(
        chain
            .with_gravity(nalgebra::Vector3::new(0.0, f64::INFINITY, 0.0))
            .is_err()
    );
}

#[test]
fn joint_parameters_must_not_be_negative() {
    for (parameter, set) in [
        ("armature", (|b| b.dynamics.armature = -1.0) as Breaker),
        ("damping", |b| b.dynamics.damping = -1.0),
        ("friction", |b| b.dynamics.friction = -1.0),
    ] {
        let e = with(|d| set(&mut d.bodies[0]));
        assert_eq!(
            e,
            DynamicsError::NegativeJointParameter {
                body: 0,
                name: "a".into(),
                parameter,
                value: -1.0
            }
        );
    }
}

#[test]
fn dh_table_with_nan_is_rejected() {
    let table = DhTable {
        name: "bad".into(),
        convention: DhConvention::Standard,
        links: vec![
            DhLink::revolute(0.5, 0.0, 0.0, 0.0),
            DhLink::revolute(f64::NAN, 0.0, 0.0, 0.0),
        ],
        gravity: [0.0, 0.0, -9.81],
    };
    let e = table.to_description().unwrap_err();
    assert!(
        matches!(
            e,
            DynamicsError::NonFinite {
                body: 1,
                field: "DH parameters",
                ..
            }
        ),
        "{e:?}"
    );
}

/// A chain whose M is singular is built (the description is valid), but forward dynamics
/// reports the singular mass matrix instead of returning NaN.
#[test]
fn singular_mass_matrix_is_an_error_not_a_nan() {
    let mut d = valid();
    d.bodies[2].inertial.mass = 0.0;
    d.bodies[2].inertial.inertia_about_com = [[0.0; 3]; 3];
    let chain = build(&d).unwrap();
    let z = nalgebra::Vector3::zeros();
    assert_eq!(
        slidemode::dynamics::aba(&chain, &z, &z, &z),
        // Body 2 is the leaf: the backward pass meets its pivot first.
        Err(slidemode::ModelError::SingularMassMatrix { pivot: 2 })
    );
}

/// The tolerances of `validate` (1e-9 on a rotation's max |RᵀR − 1|, 1e-10 · max(1,
/// max |I_ij|) on an inertia's asymmetry and negative eigenvalue) are inclusive: a value
/// exactly at the tolerance is accepted, one past it refused. The values are exact in
/// floating point, by hand.
#[test]
fn the_tolerances_are_inclusive_and_the_inertias_scale_with_its_size() {
    // R = [[1, e, 0], [0, 1, 0], [0, 0, 1]]: RᵀR − 1 has e off the diagonal and
    // fl(1 + e²) − 1 = 0 on it, so the orthogonality error is e exactly; det R = 1.
    let skewed = |e: f64| [[1.0, e, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut d = valid();
    d.bodies[1].placement_rotation = skewed(1e-9);
    assert!(build(&d).is_ok());
    let e = with(|d| d.bodies[1].placement_rotation = skewed(2e-9));
    assert!(
        matches!(e, DynamicsError::InvalidRotation { body: 1, orthogonality_error, .. } if orthogonality_error == 2e-9),
        "{e:?}"
    );
    // Inertia entries ≤ 1: the tolerance is 1e-10 itself.
    let mut d = valid();
    d.bodies[0].inertial.inertia_about_com[0][1] = 1e-10;
    assert!(build(&d).is_ok());
    let e = with(|d| d.bodies[0].inertial.inertia_about_com[0][1] = 2e-10);
    assert!(
        matches!(e, DynamicsError::AsymmetricInertia { body: 0, asymmetry, .. } if asymmetry == 2e-10),
        "{e:?}"
    );
    // diag(1, 1, low): the tolerance is 1e-10, and the eigen-solver returns the diagonal
    // exactly (checked first, since the boundary case rests on it).
    let diagonal = |low: f64| [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, low]];
    let lowest = |low| {
        nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, low)
            .symmetric_eigenvalues()
            .min()
    };
    assert_eq!(lowest(-1e-10), -1e-10);
    let mut d = valid();
    d.bodies[2].inertial.inertia_about_com = diagonal(-1e-10);
    assert!(build(&d).is_ok());
    let e = with(|d| d.bodies[2].inertial.inertia_about_com = diagonal(-2e-10));
    assert!(
        matches!(e, DynamicsError::InertiaNotPositiveSemidefinite { body: 2, min_eigenvalue, .. } if min_eigenvalue == lowest(-2e-10)),
        "{e:?}"
    );
    // Entries of 1e4: the tolerance grows to 1e-6, so an asymmetry of 5e-7 is rounding.
    let big = |off: f64| [[1e4, off, 0.0], [0.0, 1e4, 0.0], [0.0, 0.0, 1e4]];
    let mut d = valid();
    d.bodies[0].inertial.inertia_about_com = big(5e-7);
    assert!(build(&d).is_ok());
    let e = with(|d| d.bodies[0].inertial.inertia_about_com = big(2e-6));
    assert!(
        matches!(e, DynamicsError::AsymmetricInertia { body: 0, asymmetry, .. } if asymmetry == 2e-6),
        "{e:?}"
    );
}

/// Joint limits: lower = upper is a joint held at one position (accepted); a velocity or
/// effort limit must be > 0, so 0 is refused.
#[test]
fn limits_may_pin_a_joint_but_a_zero_rate_limit_is_refused() {
    use slidemode::dynamics::JointLimits;
    let mut d = valid();
    d.bodies[1].limits.position = Some((0.5, 0.5));
    assert!(build(&d).is_ok());
    for limits in [
        JointLimits {
            velocity: Some(0.0),
            ..Default::default()
        },
        JointLimits {
            effort: Some(0.0),
            ..Default::default()
        },
    ] {
        let e = with(|d| d.bodies[1].limits = limits);
        assert!(
            matches!(e, DynamicsError::InvalidLimits { body: 1, .. }),
            "{limits:?}: {e:?}"
        );
    }
}
