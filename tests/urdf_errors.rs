//! Every bad-input case of the URDF loader gives its typed error, naming the file and
//! the joint or link at fault (small inline URDFs).

use slidemode::dynamics::{JointType, UrdfError, expect_dof, load_urdf_file, load_urdf_str};

const FILE: &str = "inline.urdf";

/// A link with a 1 kg point mass 0.5 m along x.
fn link(name: &str) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0.5 0 0"/><mass value="1"/>
        <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>"#
    )
}

fn joint(name: &str, kind: &str, parent: &str, child: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>
        <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>"#
    )
}

fn robot(parts: &[String]) -> String {
    format!(
        r#"<?xml version="1.0"?><robot name="r">{}</robot>"#,
        parts.concat()
    )
}

fn load(parts: &[String]) -> Result<slidemode::dynamics::ChainDescription, UrdfError> {
    load_urdf_str(&robot(parts), FILE)
}

/// The error's message names the file and every `names`.
fn says(e: &UrdfError, names: &[&str]) {
    let msg = e.to_string();
    assert!(
        msg.starts_with(FILE),
        "message should start with the file: {msg}"
    );
    for n in names {
        assert!(msg.contains(n), "message should name `{n}`: {msg}");
    }
}

#[test]
fn a_valid_two_link_chain_loads() {
    let d = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l2"),
        joint("j1", "revolute", "base", "l1"),
        joint("j2", "prismatic", "l1", "l2"),
    ])
    .unwrap();
    assert_eq!(d.bodies.len(), 2);
    assert_eq!(d.bodies[1].joint, JointType::Prismatic);
    assert_eq!(d.bodies[1].parent, Some(0));
    assert_eq!(d.gravity, [0.0, 0.0, -9.81]);
}

#[test]
fn malformed_xml() {
    let e = load_urdf_str("<robot name=\"r\"><link name=\"a\"></robot>", FILE).unwrap_err();
    assert!(matches!(e, UrdfError::Parse { .. }), "{e:?}");
    says(&e, &["malformed"]);
}

#[test]
fn missing_file() {
    let e = load_urdf_file("robots/no_such_robot.urdf").unwrap_err();
    assert!(matches!(e, UrdfError::Io { .. }), "{e:?}");
    assert!(e.to_string().contains("robots/no_such_robot.urdf"), "{e}");
}

#[test]
fn missing_inertial_on_a_moving_link() {
    let parts = [
        "<link name=\"base\"/>".into(),
        link("l1"),
        "<link name=\"tip\"/>".into(),
        joint("j1", "revolute", "base", "l1"),
        joint("j2", "revolute", "l1", "tip"),
    ];
    let e = load(&parts).unwrap_err();
    assert!(
        matches!(&e, UrdfError::MissingInertial { link, joint, .. } if link == "tip" && joint == "j2"),
        "{e:?}"
    );
    says(&e, &["`tip`", "`j2`", "singular"]);
}

/// A massless intermediate link is fine when mass hangs below it (Pinocchio reads the
/// missing inertial as zero mass).
#[test]
fn massless_intermediate_link_is_accepted() {
    let parts = [
        "<link name=\"base\"/>".into(),
        "<link name=\"virtual\"/>".into(),
        link("l2"),
        joint("j1", "revolute", "base", "virtual"),
        joint("j2", "revolute", "virtual", "l2"),
    ];
    let d = load(&parts).unwrap();
    assert_eq!(d.bodies[0].inertial.mass, 0.0);
    assert_eq!(d.bodies[1].inertial.mass, 1.0);
}

/// A prismatic joint that moves only rotational inertia moves no mass: singular.
#[test]
fn prismatic_joint_moving_no_mass() {
    let rotor = r#"<link name="rotor"><inertial><mass value="0"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#;
    let e = load(&[
        "<link name=\"base\"/>".into(),
        rotor.into(),
        joint("slide", "prismatic", "base", "rotor"),
    ])
    .unwrap_err();
    assert!(matches!(e, UrdfError::MissingInertial { .. }), "{e:?}");
    // ... while a revolute joint turning it is fine.
    assert!(
        load(&[
            "<link name=\"base\"/>".into(),
            rotor.into(),
            joint("turn", "revolute", "base", "rotor")
        ])
        .is_ok()
    );
}

#[test]
fn unsupported_joint_types() {
    for kind in ["floating", "planar", "spherical"] {
        let e = load(&[
            "<link name=\"base\"/>".into(),
            link("l1"),
            joint("free", kind, "base", "l1"),
        ])
        .unwrap_err();
        assert!(
            matches!(&e, UrdfError::UnsupportedJoint { joint, kind: k, .. } if joint == "free" && *k == kind),
            "{e:?}"
        );
        says(&e, &["`free`", kind]);
    }
}

#[test]
fn unknown_joint_type() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l2"),
        joint("j1", "revolute", "base", "l1"),
        joint("j2", "hinge", "l1", "l2"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::UnknownJointType { joint, kind, .. } if joint == "j2" && kind == "hinge"),
        "{e:?}"
    );
    says(&e, &["`j2`", "`hinge`"]);
}

#[test]
fn zero_axis() {
    let j = r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 0"/></joint>"#;
    let e = load(&["<link name=\"base\"/>".into(), link("l1"), j.into()]).unwrap_err();
    assert!(
        matches!(&e, UrdfError::ZeroAxis { joint, .. } if joint == "j1"),
        "{e:?}"
    );
    says(&e, &["`j1`", "zero axis"]);
}

/// An axis that is not unit length is normalised.
#[test]
fn axis_is_normalised() {
    let j = r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 3 4"/></joint>"#;
    let d = load(&["<link name=\"base\"/>".into(), link("l1"), j.into()]).unwrap();
    assert_eq!(d.bodies[0].axis, [0.0, 0.6, 0.8]);
}

#[test]
fn non_finite_numbers() {
    let j = r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="inf 0 0"/></joint>"#;
    let e = load(&["<link name=\"base\"/>".into(), link("l1"), j.into()]).unwrap_err();
    assert!(matches!(e, UrdfError::NonFinite { .. }), "{e:?}");
    says(&e, &["origin of joint `j1`"]);
}

#[test]
fn unphysical_inertials() {
    let bad = |mass: &str, ixx: &str| {
        format!(
            r#"<link name="l1"><inertial><mass value="{mass}"/>
            <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#
        )
    };
    let e = load(&[
        "<link name=\"base\"/>".into(),
        bad("-1", "1"),
        joint("j1", "revolute", "base", "l1"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::InvalidInertial { link, reason, .. } if link == "l1" && reason.contains("negative mass")),
        "{e:?}"
    );
    let e = load(&[
        "<link name=\"base\"/>".into(),
        bad("1", "-1"),
        joint("j1", "revolute", "base", "l1"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::InvalidInertial { reason, .. } if reason.contains("semi-definite")),
        "{e:?}"
    );
    says(&e, &["`l1`"]);
}

#[test]
fn joint_naming_an_undefined_link() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        joint("j1", "revolute", "base", "ghost"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::UnknownLink { joint, link, .. } if joint == "j1" && link == "ghost"),
        "{e:?}"
    );
    says(&e, &["`j1`", "`ghost`"]);
}

#[test]
fn link_with_two_parents() {
    let parts = [
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l2"),
        joint("a", "revolute", "base", "l1"),
        joint("b", "revolute", "l1", "l2"),
        joint("c", "revolute", "base", "l2"),
    ];
    let e = load(&parts).unwrap_err();
    assert!(
        matches!(&e, UrdfError::MultipleParents { link, first, second, .. } if link == "l2" && first == "b" && second == "c"),
        "{e:?}"
    );
    says(&e, &["`l2`", "`b`", "`c`"]);
}

#[test]
fn kinematic_loop_detached_from_the_root() {
    // base → l1 is a tree; l2 → l3 → l2 is a loop no root reaches.
    let parts = [
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l2"),
        link("l3"),
        joint("j1", "revolute", "base", "l1"),
        joint("x", "revolute", "l2", "l3"),
        joint("y", "revolute", "l3", "l2"),
    ];
    let e = load(&parts).unwrap_err();
    assert!(
        matches!(&e, UrdfError::Loop { joint, .. } if joint == "x"),
        "{e:?}"
    );
    says(&e, &["`x`", "loop"]);
}

#[test]
fn joint_from_a_link_to_itself() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        joint("j1", "revolute", "base", "l1"),
        joint("self", "revolute", "l1", "l1"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::Loop { joint, .. } if joint == "self"),
        "{e:?}"
    );
}

#[test]
fn no_root() {
    let e = load(&[
        link("l1"),
        link("l2"),
        joint("x", "revolute", "l1", "l2"),
        joint("y", "revolute", "l2", "l1"),
    ])
    .unwrap_err();
    assert!(matches!(e, UrdfError::NoRoot { .. }), "{e:?}");
    says(&e, &["no root"]);
}

#[test]
fn two_roots() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("stray"),
        joint("j1", "revolute", "base", "l1"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::MultipleRoots { roots, .. } if roots == &["base", "stray"]),
        "{e:?}"
    );
    says(&e, &["base", "stray"]);
}

#[test]
fn duplicate_names() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l1"),
        joint("j1", "revolute", "base", "l1"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::DuplicateLink { link, .. } if link == "l1"),
        "{e:?}"
    );
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        link("l2"),
        joint("j", "revolute", "base", "l1"),
        joint("j", "revolute", "l1", "l2"),
    ])
    .unwrap_err();
    assert!(
        matches!(&e, UrdfError::DuplicateJoint { joint, .. } if joint == "j"),
        "{e:?}"
    );
}

#[test]
fn only_fixed_joints() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        joint("weld", "fixed", "base", "l1"),
    ])
    .unwrap_err();
    assert!(matches!(e, UrdfError::NoMovingJoint { .. }), "{e:?}");
}

#[test]
fn dof_mismatch() {
    let d = load(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        joint("j1", "revolute", "base", "l1"),
    ])
    .unwrap();
    assert!(expect_dof(&d, 1, FILE).is_ok());
    let e = expect_dof(&d, 2, FILE).unwrap_err();
    assert!(
        matches!(&e, UrdfError::DofMismatch { file, expected: 2, found: 1 } if file == FILE),
        "{e:?}"
    );
    says(&e, &["expected 2", "found 1"]);
}

/// Fixed joints: the welded link's inertia joins the moving body (placed by the fixed
/// origin), its origin is composed into the joint below it, and links welded to the
/// root are ground.
#[test]
fn fixed_joints_merge_and_compose() {
    let parts = [
        "<link name=\"world\"/>".into(),
        link("base"), // welded to the world: ground, its mass is dropped
        link("l1"),
        link("flange"), // welded to l1 1 m along x: point mass at (1.5, 0, 0) of l1
        link("l2"),
        joint("w", "fixed", "world", "base"),
        joint("j1", "revolute", "base", "l1"),
        joint("f", "fixed", "l1", "flange"),
        joint("j2", "revolute", "flange", "l2"),
    ];
    let d = load(&parts).unwrap();
    assert_eq!(d.bodies.len(), 2);
    // j1: base is 1 m along x of the world (fixed origin), then j1's own 1 m.
    assert_eq!(d.bodies[0].placement_translation, [2.0, 0.0, 0.0]);
    assert_eq!(d.bodies[0].inertial.mass, 2.0);
    assert_eq!(d.bodies[0].inertial.com, [1.0, 0.0, 0.0]); // mean of 0.5 and 1.5
    // Parallel axis: two 1 kg points 0.5 m from their mean, |d|² = 1: I = m_a m_b/m |d|²
    // = 0.5 about y and z.
    assert_eq!(
        d.bodies[0].inertial.inertia_about_com,
        [[0.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.5]]
    );
    // j2 hangs from the flange: its placement is the fixed origin then its own.
    assert_eq!(d.bodies[1].parent, Some(0));
    assert_eq!(d.bodies[1].placement_translation, [2.0, 0.0, 0.0]);
}

/// rpy is fixed-axis roll–pitch–yaw, R = Rz(y) Ry(p) Rx(r), and an inertial's own
/// rotation turns its inertia: I_link = R I Rᵀ.
#[test]
fn rpy_convention_and_rotated_inertial() {
    let half_pi = std::f64::consts::FRAC_PI_2;
    let l1 = format!(
        r#"<link name="l1"><inertial><origin xyz="0 0 0" rpy="0 0 {half_pi}"/><mass value="1"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/></inertial></link>"#
    );
    let j = format!(
        r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
        <origin rpy="{half_pi} 0 {half_pi}"/></joint>"#
    );
    let d = load(&["<link name=\"base\"/>".into(), l1, j]).unwrap();
    let b = &d.bodies[0];
    // Rz(π/2) Rx(π/2) maps x → y, y → z, z → x (columns are the images of the axes).
    let expected = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    for (row, want) in b.placement_rotation.iter().zip(&expected) {
        for (x, y) in row.iter().zip(want) {
            assert!((x - y).abs() < 1e-15, "{:?}", b.placement_rotation);
        }
    }
    // Yaw π/2 swaps the x and y principal axes: diag(1, 2, 3) → diag(2, 1, 3).
    let i = b.inertial.inertia_about_com;
    for (r, want) in [(0, 2.0), (1, 1.0), (2, 3.0)] {
        assert!((i[r][r] - want).abs() < 1e-15, "{i:?}");
    }
}

/// Child joints are visited in the byte-wise order of their names (Pinocchio's order,
/// from urdfdom's name-keyed joint map), not in file order.
#[test]
fn tree_order_is_pinocchios() {
    let parts = [
        "<link name=\"base\"/>".into(),
        link("torso"),
        link("right"),
        link("left"),
        link("left_hand"),
        joint("waist", "revolute", "base", "torso"),
        joint("r_shoulder", "revolute", "torso", "right"),
        joint("l_shoulder", "revolute", "torso", "left"),
        joint("l_wrist", "revolute", "left", "left_hand"),
    ];
    let d = load(&parts).unwrap();
    let order: Vec<(&str, Option<usize>)> = d
        .bodies
        .iter()
        .map(|b| (b.name.as_str(), b.parent))
        .collect();
    assert_eq!(
        order,
        [
            ("waist", None),
            ("l_shoulder", Some(0)),
            ("l_wrist", Some(1)),
            ("r_shoulder", Some(0))
        ]
    );
}

/// The issue's probe: a ~105 KB document of deeply nested elements used to overflow the
/// stack inside urdf-rs (rc 134); it is now refused before parsing.
#[test]
fn deep_nesting_is_a_typed_error_not_a_stack_overflow() {
    let depth = 15_000;
    let deep = format!(
        "{}{}{}",
        "<visual>".repeat(depth),
        "x",
        "</visual>".repeat(depth)
    );
    let parts = [
        link("base"),
        format!("<link name=\"l1\">{deep}</link>"),
        joint("j1", "revolute", "base", "l1"),
    ];
    let xml = robot(&parts);
    assert!(xml.len() > 100_000);
    let e = load_urdf_str(&xml, FILE).unwrap_err();
    assert!(
        // `link` spans two lines, so the nested elements start on line 2.
        matches!(e, UrdfError::TooDeep { line: 2, limit, .. } if limit == slidemode::dynamics::MAX_URDF_DEPTH),
        "{e}"
    );
    says(&e, &["nested deeper than 64"]);
}

#[test]
fn oversized_files_and_element_counts_are_refused() {
    use slidemode::dynamics::{MAX_URDF_BYTES, MAX_URDF_ELEMENTS};
    // A file one byte over the limit is refused without reading it whole.
    let dir = std::env::temp_dir().join(format!("slidemode-urdf-big-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("big.urdf");
    let mut text = robot(&[link("base")]);
    text.push_str(&" ".repeat(MAX_URDF_BYTES + 1 - text.len()));
    std::fs::write(&path, &text).unwrap();
    let e = load_urdf_file(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        matches!(e, UrdfError::TooLarge { bytes, .. } if bytes == MAX_URDF_BYTES as u64 + 1),
        "{e}"
    );
    // A chain of more links and joints than the limit.
    let n = MAX_URDF_ELEMENTS / 2 + 1;
    let mut parts = vec![link("l0")];
    for k in 1..=n {
        parts.push(link(&format!("l{k}")));
        parts.push(joint(
            &format!("j{k}"),
            "revolute",
            &format!("l{}", k - 1),
            &format!("l{k}"),
        ));
    }
    let e = load(&parts).unwrap_err();
    assert!(
        matches!(e, UrdfError::TooManyElements { count, .. } if count == 2 * n + 1),
        "{e}"
    );
    says(&e, &["links and joints"]);
}

#[test]
fn welding_finite_links_into_an_infinite_body_is_an_error() {
    let heavy = |name: &str| {
        format!(
            r#"<link name="{name}"><inertial><mass value="1e308"/>
            <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#
        )
    };
    let parts = [
        link("base"),
        heavy("l1"),
        heavy("tool"),
        joint("j1", "revolute", "base", "l1"),
        joint("weld", "fixed", "l1", "tool"),
    ];
    let e = load(&parts).unwrap_err();
    assert!(matches!(e, UrdfError::NonFinite { .. }), "{e}");
    says(&e, &["`j1`", "welded"]);
}

/// A revolute joint whose link has no mass still moves something when a rotor (inertia,
/// no mass) hangs below it: the rotor turns with it.
#[test]
fn a_massless_link_carrying_a_rotor_is_accepted() {
    let rotor = r#"<link name="rotor"><inertial><mass value="0"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#;
    let d = load(&[
        "<link name=\"base\"/>".into(),
        "<link name=\"virtual\"/>".into(),
        rotor.into(),
        joint("j1", "revolute", "base", "virtual"),
        joint("j2", "revolute", "virtual", "rotor"),
    ])
    .unwrap();
    assert_eq!(d.bodies.len(), 2);
}

/// Runs `f` on its own thread; the test fails unless it returns within `secs`. The
/// loader's scans of the raw text must end on every input: a scan that stops advancing
/// would hang the caller instead of returning an error.
fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs))
        .expect("the load did not return in time (or panicked)")
}

/// A document holding every construct the pre-parse depth scan skips, each with a `<a>`
/// inside (a declaration's internal subset, a processing instruction, a comment, CDATA, a
/// quoted attribute value) and an end tag, then one level too deep: the load returns, with
/// the depth error on the deep line; one level less passes the scan (any `<a>` counted
/// would not). And the scan for an unknown joint type (after urdf-rs rejects the document)
/// returns.
#[test]
fn every_scan_of_the_raw_text_ends() {
    use slidemode::dynamics::MAX_URDF_DEPTH;
    let doc = |levels: usize| {
        format!(
            "<!DOCTYPE r [<!ENTITY e \"<a>\">]><?pi <a>?>\n<robot name=\"r\"><!-- <a> -->\
             <![CDATA[<a>]]>\n<a x='<a>'/></x>\n{}",
            "<a>".repeat(levels)
        )
    };
    let too_deep = doc(MAX_URDF_DEPTH + 1);
    let e = within(20, move || load_urdf_str(&too_deep, FILE)).unwrap_err();
    assert!(matches!(e, UrdfError::TooDeep { line: 4, .. }), "{e}");
    // At the limit the scan lets it through (urdf-rs then refuses the broken document).
    let at_limit = doc(MAX_URDF_DEPTH);
    let e = within(20, move || load_urdf_str(&at_limit, FILE)).unwrap_err();
    assert!(!matches!(e, UrdfError::TooDeep { .. }), "{e}");
    let xml = robot(&[
        "<link name=\"base\"/>".into(),
        link("l1"),
        joint("j1", "hinge", "base", "l1"),
    ]);
    let e = within(20, move || load_urdf_str(&xml, FILE)).unwrap_err();
    assert!(
        matches!(&e, UrdfError::UnknownJointType { joint, kind, .. } if joint == "j1" && kind == "hinge"),
        "{e:?}"
    );
}

/// A link with `mass` kg at `com` and the diagonal inertia `diag` about it.
fn body(name: &str, mass: f64, com: f64, diag: [f64; 3]) -> String {
    let [x, y, z] = diag;
    format!(
        r#"<link name="{name}"><inertial><origin xyz="{com} 0 0"/><mass value="{mass}"/>
        <inertia ixx="{x}" ixy="0" ixz="0" iyy="{y}" iyz="0" izz="{z}"/></inertial></link>"#
    )
}

/// Links welded by a fixed joint become one body (parallel-axis theorem): rotational
/// inertias add, with the shift m_a m_b/m (|d|² 1 − d dᵀ); massless ones just add.
#[test]
fn welded_rotational_inertias_add() {
    let welded = |a: String, b: String| {
        load(&[
            "<link name=\"base\"/>".into(),
            a,
            b,
            joint("j1", "revolute", "base", "a"),
            joint("weld", "fixed", "a", "b"),
        ])
        .unwrap()
        .bodies[0]
            .inertial
    };
    // Two rotors without mass: diag(1, 1, 1) + diag(1, 2, 3).
    let i = welded(
        body("a", 0.0, 0.0, [1.0; 3]),
        body("b", 0.0, 0.0, [1.0, 2.0, 3.0]),
    );
    assert_eq!(i.mass, 0.0);
    assert_eq!(
        i.inertia_about_com,
        [[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 4.0]]
    );
    // 1 kg at x = 0 and 3 kg at x = 1 + 1 (the weld is 1 m along x): m = 4, c = 1.5,
    // d = 2, shift = (1·3/4)·4 = 3 about y and z.
    let i = welded(
        body("a", 1.0, 0.0, [1.0; 3]),
        body("b", 3.0, 1.0, [1.0, 2.0, 3.0]),
    );
    assert_eq!((i.mass, i.com), (4.0, [1.5, 0.0, 0.0]));
    assert_eq!(
        i.inertia_about_com,
        [[2.0, 0.0, 0.0], [0.0, 6.0, 0.0], [0.0, 0.0, 7.0]]
    );
}

/// rpy at angles where no sine or cosine is 0 or ±1: R = Rz(y) Ry(p) Rx(r), each factor
/// written out.
#[test]
fn rpy_is_yaw_pitch_roll_at_a_generic_angle() {
    let (r, p, y) = (0.3_f64, 0.4_f64, 0.5_f64);
    let j = format!(
        r#"<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
        <origin rpy="{r} {p} {y}"/></joint>"#
    );
    let d = load(&["<link name=\"base\"/>".into(), link("l1"), j]).unwrap();
    let (s, c) = (f64::sin, f64::cos);
    let rz = nalgebra::Matrix3::new(c(y), -s(y), 0.0, s(y), c(y), 0.0, 0.0, 0.0, 1.0);
    let ry = nalgebra::Matrix3::new(c(p), 0.0, s(p), 0.0, 1.0, 0.0, -s(p), 0.0, c(p));
    let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, c(r), -s(r), 0.0, s(r), c(r));
    let want = rz * ry * rx;
    for (i, row) in d.bodies[0].placement_rotation.iter().enumerate() {
        for (k, x) in row.iter().enumerate() {
            assert!((x - want[(i, k)]).abs() < 1e-15, "{row:?} vs {want}");
        }
    }
}

/// A link's inertia may be indefinite by the rounding of its printed digits: by
/// 10⁻¹²·(1 + |tr I|), inclusive.
#[test]
fn an_inertial_is_positive_semidefinite_up_to_its_trace_scaled_rounding() {
    let rotor = |diag| {
        load(&[
            "<link name=\"base\"/>".into(),
            body("a", 1.0, 0.5, diag),
            joint("j1", "revolute", "base", "a"),
        ])
    };
    // tr = 2000: the allowance is 2.001e-9, so −1e-10 is rounding.
    assert!(rotor([1e3, 1e3, -1e-10]).is_ok());
    // tr = 0: the allowance is 1e-12 itself; −1e-12 is allowed, −2e-12 is not.
    assert!(rotor([1e-12, 0.0, -1e-12]).is_ok());
    let e = rotor([2e-12, 0.0, -2e-12]).unwrap_err();
    assert!(
        matches!(&e, UrdfError::InvalidInertial { link, .. } if link == "a"),
        "{e:?}"
    );
    says(&e, &["`a`", "positive semi-definite"]);
}

/// Two finite links whose union's COM overflows (10³⁰⁸ kg · 10 m): a typed error naming
/// the body, though the mass itself stays finite.
#[test]
fn a_welded_centre_of_mass_that_overflows_is_an_error() {
    let e = load(&[
        "<link name=\"base\"/>".into(),
        body("a", 1e308, 10.0, [1.0; 3]),
        body("b", 1.0, 0.0, [1.0; 3]),
        joint("j1", "revolute", "base", "a"),
        joint("weld", "fixed", "a", "b"),
    ])
    .unwrap_err();
    assert!(matches!(e, UrdfError::NonFinite { .. }), "{e:?}");
    says(&e, &["`j1`", "welded"]);
}

/// The unknown-type message is worded from the raw text; single-quoted attributes count.
#[test]
fn an_unknown_joint_type_in_single_quotes_is_named() {
    let j = "<joint name='j1' type='hinge'><parent link='base'/><child link='l1'/></joint>";
    let e = load(&["<link name='base'/>".into(), link("l1"), j.into()]).unwrap_err();
    assert!(
        matches!(&e, UrdfError::UnknownJointType { joint, kind, .. } if joint == "j1" && kind == "hinge"),
        "{e:?}"
    );
}
