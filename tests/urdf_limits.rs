//! URDF `<limit>` (position, velocity, effort) carried into the description and the
//! chains; inconsistent limits are typed errors.

use nalgebra::SVector;
use slidemode::dynamics::{
    DynamicChain, DynamicsError, JointLimits, SerialChain, load_urdf_file, load_urdf_str,
};

fn repo(rel: &str) -> String {
    format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn panda_limits_are_loaded() {
    let desc = load_urdf_file(repo("robots/panda_arm7.urdf")).unwrap();
    assert_eq!(
        desc.bodies[0].limits,
        JointLimits {
            position: Some((-2.8973, 2.8973)),
            velocity: Some(2.175),
            effort: Some(87.0),
        }
    );
    assert_eq!(desc.bodies[3].limits.position, Some((-3.0718, -0.0698)));
    let chain = SerialChain::<f64, 7>::from_description(&desc).unwrap();
    let (lower, upper) = chain.position_limits();
    assert_eq!(lower[3], -3.0718);
    assert_eq!(upper[3], -0.0698);
    assert_eq!(chain.velocity_limits()[0], 2.175);
    assert_eq!(chain.effort_limits()[6], 12.0);
    let dynamic = DynamicChain::<f64>::from_description(&desc).unwrap();
    assert_eq!(dynamic.limits(3), chain.limits(3));
    assert!(chain.limits(3).is_ok());
    assert_eq!(
        dynamic.limits(7),
        Err(slidemode::dynamics::DynamicsError::JointOutOfRange { index: 7, dof: 7 })
    );
}

#[test]
fn continuous_and_unlimited_joints() {
    let xml = r#"<robot name="r">
      <link name="base"/>
      <joint name="spin" type="continuous">
        <parent link="base"/> <child link="a"/> <axis xyz="0 0 1"/>
        <limit effort="5" velocity="3"/>
      </joint>
      <link name="a"><inertial><mass value="1"/><origin xyz="0.1 0 0"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
      <joint name="free" type="revolute">
        <parent link="a"/> <child link="b"/> <axis xyz="0 1 0"/>
      </joint>
      <link name="b"><inertial><mass value="1"/><origin xyz="0.1 0 0"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
    </robot>"#;
    let desc = load_urdf_str(xml, "r.urdf").unwrap();
    // A continuous joint has no position limits; its velocity and effort limits stay.
    assert_eq!(
        desc.bodies[0].limits,
        JointLimits {
            position: None,
            velocity: Some(3.0),
            effort: Some(5.0),
        }
    );
    // No <limit> at all: nothing.
    assert_eq!(desc.bodies[1].limits, JointLimits::default());
    let chain = SerialChain::<f64, 2>::from_description(&desc).unwrap();
    let (lower, upper) = chain.position_limits();
    assert_eq!(lower, SVector::<f64, 2>::repeat(f64::NEG_INFINITY));
    assert_eq!(upper, SVector::<f64, 2>::repeat(f64::INFINITY));
    assert_eq!(chain.velocity_limits()[1], f64::INFINITY);
}

#[test]
fn inconsistent_limits_are_errors() {
    let good = load_urdf_file(repo("robots/ur5.urdf")).unwrap();
    for (limits, what) in [
        (
            JointLimits {
                position: Some((1.0, -1.0)),
                ..Default::default()
            },
            "lower > upper",
        ),
        (
            JointLimits {
                position: Some((f64::NAN, 1.0)),
                ..Default::default()
            },
            "NaN",
        ),
        (
            JointLimits {
                velocity: Some(-1.0),
                ..Default::default()
            },
            "velocity",
        ),
        (
            JointLimits {
                effort: Some(f64::INFINITY),
                ..Default::default()
            },
            "effort",
        ),
    ] {
        let mut d = good.clone();
        d.bodies[2].limits = limits;
        let e = SerialChain::<f64, 6>::from_description(&d).unwrap_err();
        match &e {
            DynamicsError::InvalidLimits { body: 2, name, .. } => {
                assert_eq!(name, "elbow_joint");
                assert!(e.to_string().contains(what), "{e}");
            }
            other => panic!("expected InvalidLimits, got {other:?}"),
        }
        assert_eq!(DynamicChain::<f64>::from_description(&d).unwrap_err(), e);
    }
}
