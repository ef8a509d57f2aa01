//! Shared helpers of the `dynamics_*` tests: the Pinocchio reference data
//! (`tests/data/*.json`) as fixed-size samples with the chain description of its `model`
//! field, comparisons, and a reproducible generator.
#![allow(dead_code)]

#[path = "../pinocchio_reference/mod.rs"]
pub mod pinocchio_reference;

use nalgebra::{SMatrix, SVector};
use serde::Deserialize;
use slidemode::dynamics::{BodyDescription, ChainDescription, Inertial, JointDynamics, JointType};

#[derive(Deserialize)]
struct JsonJoint {
    name: String,
    parent: usize,
    #[serde(rename = "type")]
    kind: String,
    axis: [f64; 3],
    placement_rotation: [[f64; 3]; 3],
    placement_translation: [f64; 3],
    mass: f64,
    com: [f64; 3],
    inertia_about_com: [[f64; 3]; 3],
}

#[derive(Deserialize)]
struct JsonModel {
    gravity_linear: [f64; 3],
    armature: Vec<f64>,
    joints: Vec<JsonJoint>,
}

/// One reference state and Pinocchio 4.1.0's outputs at it.
pub struct Sample<const N: usize> {
    pub q: SVector<f64, N>,
    pub v: SVector<f64, N>,
    pub a: SVector<f64, N>,
    pub tau2: SVector<f64, N>,
    pub tau: SVector<f64, N>,
    pub m: SMatrix<f64, N, N>,
    pub nle: SVector<f64, N>,
    pub g: SVector<f64, N>,
    pub ddq: SVector<f64, N>,
    pub c: SMatrix<f64, N, N>,
}

/// A reference model: the description built from the JSON `model` field, and its samples.
pub struct Reference<const N: usize> {
    pub description: ChainDescription,
    pub samples: Vec<Sample<N>>,
}

fn vector<const N: usize>(row: &[f64]) -> SVector<f64, N> {
    assert_eq!(row.len(), N, "reference row of the wrong width");
    SVector::from_column_slice(row)
}

fn matrix<const N: usize>(rows: &[Vec<f64>]) -> SMatrix<f64, N, N> {
    assert_eq!(rows.len(), N, "reference matrix of the wrong size");
    SMatrix::from_fn(|r, c| rows[r][c])
}

/// The JSON `model` (Pinocchio's merged per-joint model) as a `ChainDescription`:
/// JSON parents are 1-based (0 = ground); every joint type in the data is revolute.
fn description_of(name: &str, m: &JsonModel) -> ChainDescription {
    let bodies = m
        .joints
        .iter()
        .zip(&m.armature)
        .map(|(j, &armature)| {
            assert!(
                j.kind.starts_with("JointModelR"),
                "unexpected joint type {}",
                j.kind
            );
            BodyDescription {
                name: j.name.clone(),
                parent: j.parent.checked_sub(1),
                joint: JointType::Revolute,
                axis: j.axis,
                placement_rotation: j.placement_rotation,
                placement_translation: j.placement_translation,
                inertial: Inertial {
                    mass: j.mass,
                    com: j.com,
                    inertia_about_com: j.inertia_about_com,
                },
                dynamics: JointDynamics {
                    armature,
                    damping: 0.0,
                    friction: 0.0,
                },
                limits: Default::default(),
            }
        })
        .collect();
    ChainDescription {
        name: name.into(),
        bodies,
        gravity: m.gravity_linear,
    }
}

/// Loads `tests/data/<name>.json` (read by the shared `pinocchio_reference` helper); the
/// chain is built from its `model` field, not from a URDF.
pub fn load<const N: usize>(name: &str) -> Reference<N> {
    let r = pinocchio_reference::load(name);
    let model: JsonModel =
        serde_json::from_value(r.json["model"].clone()).expect("the reference `model` field");
    let samples = (0..r.q.len())
        .map(|k| Sample {
            q: vector(&r.q[k]),
            v: vector(&r.v[k]),
            a: vector(&r.a[k]),
            tau2: vector(&r.tau2[k]),
            tau: vector(&r.tau[k]),
            m: matrix(&r.m[k]),
            nle: vector(&r.nle[k]),
            g: vector(&r.g[k]),
            ddq: vector(&r.ddq[k]),
            c: matrix(&r.c[k]),
        })
        .collect();
    Reference {
        description: description_of(name, &model),
        samples,
    }
}

/// max over entries of |x − y| / max(1, |y|).
pub fn rel_err<const R: usize, const C: usize>(
    x: &SMatrix<f64, R, C>,
    y: &SMatrix<f64, R, C>,
) -> f64 {
    x.iter()
        .zip(y.iter())
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// A deterministic generator (SplitMix64) for test inputs, so runs are reproducible.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    pub fn vector<const N: usize>(&mut self, lo: f64, hi: f64) -> SVector<f64, N> {
        SVector::from_fn(|_, _| self.uniform(lo, hi))
    }
}

/// The state at which `benches/versus_pinocchio.rs`, `examples/dynamics_calls.rs` and
/// `scripts/pinocchio-bench/bench.cpp` time the algorithms: q = linspace(−2, 2.5),
/// q̇ = linspace(0.7, −0.9), q̈ (or τ) = linspace(−0.5, 0.8).
pub fn linspace_state<const N: usize>() -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
    let linspace = |a: f64, b: f64| {
        SVector::<f64, N>::from_fn(|i, _| a + (b - a) * i as f64 / (N.max(2) - 1) as f64)
    };
    (
        linspace(-2.0, 2.5),
        linspace(0.7, -0.9),
        linspace(-0.5, 0.8),
    )
}
