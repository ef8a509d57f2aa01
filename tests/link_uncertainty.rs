//! `plants::LinkUncertainty`: per-link relative errors of the inertial parameters. M and
//! C q̇ + g are linear in each link's spatial inertia, so scaling link i by (1 + β_i)
//! gives M0 + Σ β_i M_i with M_i link i's contribution; validated in `new` and through
//! serde.

use slidemode::dynamics::{ChainDescription, DynamicChain, load_urdf_file};
use slidemode::plants::{LinkUncertainty, TwoLinkParams};

fn ur5() -> ChainDescription {
    load_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur5.urdf")).unwrap()
}

/// M(q) and nle(q, q̇) of `desc`, flattened.
fn terms(desc: &ChainDescription, q: &[f64], qd: &[f64]) -> Vec<f64> {
    let chain = DynamicChain::from_description(desc).unwrap();
    let mut ws = chain.workspace();
    let mut out: Vec<f64> = chain.crba(&mut ws, q).unwrap().iter().copied().collect();
    out.extend(chain.nonlinear_effects(&mut ws, q, qd).unwrap().iter());
    out
}

#[test]
fn scaled_links_are_the_linear_combination_of_their_contributions() {
    let desc = ur5();
    let q = [0.3, -1.1, 1.2, -0.7, 0.4, 0.9];
    let qd = [0.5, -0.3, 0.8, 0.2, -0.6, 1.0];
    let beta = nalgebra::SVector::<f64, 6>::from([-0.2, 0.1, 0.3, -0.5, 0.0, 0.25]);
    let nominal = terms(&desc, &q, &qd);
    // Link i's contribution: the terms with link i doubled, minus the nominal ones.
    let contributions: Vec<Vec<f64>> = (0..6)
        .map(|i| {
            let mut e = nalgebra::SVector::<f64, 6>::zeros();
            e[i] = 1.0;
            let doubled = LinkUncertainty::new(e)
                .unwrap()
                .scale_description(&desc)
                .unwrap();
            terms(&doubled, &q, &qd)
                .iter()
                .zip(&nominal)
                .map(|(a, b)| a - b)
                .collect()
        })
        .collect();
    let scaled = LinkUncertainty::new(beta)
        .unwrap()
        .scale_description(&desc)
        .unwrap();
    let got = terms(&scaled, &q, &qd);
    let scale = nominal.iter().fold(1.0f64, |m, x| m.max(x.abs()));
    for (k, &x) in got.iter().enumerate() {
        let want = nominal[k] + (0..6).map(|i| beta[i] * contributions[i][k]).sum::<f64>();
        assert!(
            (x - want).abs() <= 1e-12 * scale,
            "entry {k}: {x} vs {want}"
        );
    }
    // Not the nominal model: the check above is not vacuous.
    assert!(got.iter().zip(&nominal).any(|(a, b)| (a - b).abs() > 1e-3));
    // Only masses and inertias change.
    for (a, b) in scaled.bodies.iter().zip(&desc.bodies) {
        assert_eq!(a.inertial.com, b.inertial.com);
        assert_eq!(a.placement_translation, b.placement_translation);
    }
    assert_eq!(
        scaled.bodies[3].inertial.mass,
        0.5 * desc.bodies[3].inertial.mass
    );
}

#[test]
fn the_two_link_arm_scales_mass_and_inertia_per_link() {
    let p = TwoLinkParams::<f64>::paper();
    let u = LinkUncertainty::new(nalgebra::Vector2::new(-0.5, 1.0)).unwrap();
    let s = u.scale_two_link(p);
    assert_eq!((s.m1, s.j1), (0.5 * p.m1, 0.5 * p.j1));
    assert_eq!((s.m2, s.j2), (2.0 * p.m2, 2.0 * p.j2));
    assert_eq!((s.r1, s.r2, s.g), (p.r1, p.r2, p.g));
}

#[test]
fn validation_in_new_and_through_serde() {
    for bad in [-1.0, -1.5, f64::NAN, f64::INFINITY] {
        let e = LinkUncertainty::new(nalgebra::Vector2::new(0.0, bad)).unwrap_err();
        assert_eq!(e.name, "β (a link's relative error)", "{bad}");
    }
    let ok: LinkUncertainty<f64, 2> = serde_json::from_str(r#"{"links": [-0.2, 0.3]}"#).unwrap();
    assert_eq!(ok.relative().as_slice(), [-0.2, 0.3]);
    assert_eq!(
        serde_json::to_string(&ok).unwrap(),
        r#"{"links":[-0.2,0.3]}"#
    );
    for bad in [
        r#"{"links": [-0.2, -1.0]}"#,
        r#"{"links": [0.1]}"#,
        r#"{"links": [0.1, 0.2], "mass": 0.1}"#,
    ] {
        assert!(
            serde_json::from_str::<LinkUncertainty<f64, 2>>(bad).is_err(),
            "{bad}"
        );
    }
    // A description with another number of bodies is refused.
    let u = LinkUncertainty::new(nalgebra::Vector2::new(0.1, 0.2)).unwrap();
    assert!(u.scale_description(&ur5()).is_err());
}
