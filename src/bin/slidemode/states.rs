//! The states file of `slidemode dynamics`: JSON text in, validated states out.
//!
//! A states file is a JSON object with `q`, `v`, `a` and `tau2`, each a list of rows of
//! n numbers (n = the robot's moving joints, in the loader's order), and optionally
//! `gravity` `[x, y, z]` (m/s²) and `armature` `[a_1, …, a_n]` (kg·m²). Without them, a
//! `model` object with `gravity_linear` / `armature` (the layout of Pinocchio's reference
//! data) is used, and otherwise the caller's defaults. Other fields are ignored, so a
//! reference data file is itself a valid states file; the results it holds (the fields of
//! [`RESULTS`]) are kept, flattened, for the comparison the tool prints.
//!
//! Bounded work: the text is at most [`MAX_INPUT_BYTES`], the robot at most [`MAX_DOF`]
//! joints, the file at most [`MAX_STATES`] states and states × n² at most [`MAX_WORK`];
//! each limit is checked before the memory it guards is allocated.
//!
//! This file depends only on `serde_json` and `std` (no sibling module), so the fuzz
//! targets include it with `#[path]`; its one entry point is [`parse_states`].

use serde_json::{Map, Value};
use std::fmt;

/// Largest states file read (bytes): 32 MiB, about 10⁶ numbers. Parsed as a JSON value
/// tree it takes a few times its size in memory.
pub const MAX_INPUT_BYTES: usize = 32 << 20;

/// Largest number of moving joints.
pub const MAX_DOF: usize = 64;

/// Largest number of states in one file.
pub const MAX_STATES: usize = 100_000;

/// Largest states × n²: the output has about 7 n² + 19 n numbers per state (seven n×n
/// matrices, two 6×n Jacobians), so this caps it at about 1.2·10⁸ numbers (≈ 2.5 GB of
/// JSON), streamed to disk.
pub const MAX_WORK: usize = 1 << 24;

/// The results a states file may also hold: the name and the nesting depth of one
/// state's value (1: a vector, 2: a matrix as a list of rows).
pub const RESULTS: [(&str, usize); 15] = [
    ("tau", 1),
    ("M", 2),
    ("nle", 1),
    ("g", 1),
    ("ddq", 1),
    ("C", 2),
    ("oMi_rotation", 2),
    ("oMi_translation", 1),
    ("J_local", 2),
    ("J_world_aligned", 2),
    ("Minv", 2),
    ("dtau_dq", 2),
    ("dtau_dv", 2),
    ("dddq_dq", 2),
    ("dddq_dv", 2),
];

/// The states of one file.
#[derive(Debug, Clone, PartialEq)]
pub struct States {
    /// Joint positions, one row of n per state.
    pub q: Vec<Vec<f64>>,
    /// Joint velocities.
    pub v: Vec<Vec<f64>>,
    /// Joint accelerations (the input of RNEA).
    pub a: Vec<Vec<f64>>,
    /// Joint torques (the input of ABA).
    pub tau2: Vec<Vec<f64>>,
    /// Gravity (m/s²) from `gravity` or `model.gravity_linear`, if either is given.
    pub gravity: Option<[f64; 3]>,
    /// Armature (kg·m²) from `armature` or `model.armature`, if either is given.
    pub armature: Option<Vec<f64>>,
    /// For each field of [`RESULTS`] the file holds: its name and its numbers in order
    /// (`None` when it is not a list nested to that field's depth + 1 of numbers).
    pub results: Vec<(&'static str, Option<Vec<f64>>)>,
}

/// Why a states file is refused. The display names the place (`v[0][1]`), not the file:
/// the caller prefixes it.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum StatesError {
    /// The text is larger than [`MAX_INPUT_BYTES`].
    TooLarge {
        /// Its size (bytes).
        bytes: usize,
    },
    /// The robot has 0 or more than [`MAX_DOF`] moving joints.
    Dof {
        /// Its number of moving joints.
        dof: usize,
    },
    /// More than [`MAX_STATES`] states, or more than [`MAX_WORK`] states × n².
    TooManyStates {
        /// The number of states.
        states: usize,
        /// The largest number accepted for this robot.
        max: usize,
    },
    /// Not JSON.
    Json(String),
    /// The top level is not a JSON object.
    NotAnObject,
    /// A required field is absent.
    MissingField(&'static str),
    /// A field (or one of its rows) is not a list; where, e.g. `q` or `q[3]`.
    NotAList(String),
    /// An entry is not a number; where, e.g. `v[3][1]`.
    NotNumeric(String),
    /// A row of the wrong length.
    WrongWidth {
        /// Where, e.g. `q[0]` or `gravity`.
        at: String,
        /// The needed length (the robot's number of joints, or 3 for gravity).
        expected: usize,
        /// The length found.
        found: usize,
    },
    /// `v`, `a` or `tau2` has a different number of rows than `q`.
    RowCountMismatch {
        /// The field.
        field: &'static str,
        /// Rows of `q`.
        expected: usize,
        /// Rows of `field`.
        found: usize,
    },
}

impl fmt::Display for StatesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::TooLarge { bytes } => write!(
                f,
                "the file has {bytes} bytes; states files are limited to {MAX_INPUT_BYTES}"
            ),
            Self::Dof { dof } => write!(
                f,
                "the robot has {dof} moving joints; the tool handles 1 to {MAX_DOF}"
            ),
            Self::TooManyStates { states, max } => write!(
                f,
                "{states} states; at most {max} for this robot \
                 ({MAX_STATES} states and states x dof^2 <= {MAX_WORK})"
            ),
            Self::Json(m) => write!(f, "invalid JSON: {m}"),
            Self::NotAnObject => f.write_str("the top level is not a JSON object"),
            Self::MissingField(field) => write!(f, "missing field `{field}`"),
            Self::NotAList(at) => write!(f, "`{at}` is not a list"),
            Self::NotNumeric(at) => write!(f, "`{at}` is not a number"),
            Self::WrongWidth {
                at,
                expected,
                found,
            } => write!(f, "`{at}` has {found} entries, expected {expected}"),
            Self::RowCountMismatch {
                field,
                expected,
                found,
            } => write!(f, "`{field}` has {found} rows, `q` has {expected}"),
        }
    }
}

impl std::error::Error for StatesError {}

/// The most states accepted for a robot of `dof` joints (`dof` ≥ 1).
pub fn max_states(dof: usize) -> usize {
    MAX_STATES.min(MAX_WORK / (dof * dof).max(1))
}

/// Parses and checks a states file's `text` for a robot of `dof` moving joints.
///
/// Every row of `q`, `v`, `a`, `tau2` must have `dof` numbers, the four fields the same
/// number of rows; `gravity` 3 numbers and `armature` `dof` (at the top level, else in
/// `model` as `gravity_linear` / `armature`). The limits of the module are checked first.
pub fn parse_states(text: &str, dof: usize) -> Result<States, StatesError> {
    if text.len() > MAX_INPUT_BYTES {
        return Err(StatesError::TooLarge { bytes: text.len() });
    }
    if dof == 0 || dof > MAX_DOF {
        return Err(StatesError::Dof { dof });
    }
    let json: Value = serde_json::from_str(text).map_err(|e| StatesError::Json(e.to_string()))?;
    let Value::Object(obj) = json else {
        return Err(StatesError::NotAnObject);
    };
    let count = match obj.get("q") {
        Some(Value::Array(rows)) => rows.len(),
        Some(_) => return Err(StatesError::NotAList("q".into())),
        None => return Err(StatesError::MissingField("q")),
    };
    let max = max_states(dof);
    if count > max {
        return Err(StatesError::TooManyStates { states: count, max });
    }
    let q = rows(&obj, "q", dof, count)?;
    let mut others = Vec::with_capacity(3);
    for field in ["v", "a", "tau2"] {
        others.push(rows(&obj, field, dof, count)?);
    }
    let tau2 = others.pop().unwrap_or_default();
    let a = others.pop().unwrap_or_default();
    let v = others.pop().unwrap_or_default();

    let model = obj.get("model").and_then(Value::as_object);
    let pick = |top: &'static str, nested: &'static str| match obj.get(top) {
        Some(v) => Some((top.to_string(), v)),
        None => model
            .and_then(|m| m.get(nested))
            .map(|v| (format!("model.{nested}"), v)),
    };
    let gravity = match pick("gravity", "gravity_linear") {
        Some((at, value)) => {
            let g = row(value, &at, 3)?;
            Some([g[0], g[1], g[2]])
        }
        None => None,
    };
    let armature = match pick("armature", "armature") {
        Some((at, value)) => Some(row(value, &at, dof)?),
        None => None,
    };
    let results = RESULTS
        .iter()
        .filter_map(|&(field, depth)| {
            obj.get(field).map(|value| {
                let mut numbers = Vec::new();
                let ok = flatten(value, depth + 1, &mut numbers);
                (field, ok.then_some(numbers))
            })
        })
        .collect();
    Ok(States {
        q,
        v,
        a,
        tau2,
        gravity,
        armature,
        results,
    })
}

/// A list of `width` numbers at `at`.
fn row(value: &Value, at: &str, width: usize) -> Result<Vec<f64>, StatesError> {
    let list = value
        .as_array()
        .ok_or_else(|| StatesError::NotAList(at.into()))?;
    if list.len() != width {
        return Err(StatesError::WrongWidth {
            at: at.into(),
            expected: width,
            found: list.len(),
        });
    }
    list.iter()
        .enumerate()
        .map(|(k, x)| {
            x.as_f64()
                .ok_or_else(|| StatesError::NotNumeric(format!("{at}[{k}]")))
        })
        .collect()
}

/// The `count` rows of `field`, each `width` numbers.
fn rows(
    obj: &Map<String, Value>,
    field: &'static str,
    width: usize,
    count: usize,
) -> Result<Vec<Vec<f64>>, StatesError> {
    let value = obj.get(field).ok_or(StatesError::MissingField(field))?;
    let list = value
        .as_array()
        .ok_or_else(|| StatesError::NotAList(field.into()))?;
    if list.len() != count {
        return Err(StatesError::RowCountMismatch {
            field,
            expected: count,
            found: list.len(),
        });
    }
    list.iter()
        .enumerate()
        .map(|(k, r)| row(r, &format!("{field}[{k}]"), width))
        .collect()
}

/// Appends the numbers of a list nested `depth` deep to `out`, in order; false if it is
/// not one.
fn flatten(v: &Value, depth: usize, out: &mut Vec<f64>) -> bool {
    if depth == 0 {
        return v.as_f64().map(|x| out.push(x)).is_some();
    }
    match v.as_array() {
        Some(items) => items.iter().all(|item| flatten(item, depth - 1, out)),
        None => false,
    }
}
