//! `slidemode dynamics`: a robot file and a list of states in; τ, M, nle, g, q̈, C, the
//! last joint's placement and Jacobians, M⁻¹ and the derivatives out, as JSON.
//!
//! ```text
//! slidemode dynamics --urdf FILE --states STATES.json --out OUT.json
//! ```
//!
//! The states file's format is [`crate::states`]'s. `OUT.json` gets, per state k,
//! `tau` = RNEA(q, v, a), `M` = CRBA(q), `nle`(q, v), `g`(q), `ddq` = ABA(q, v, tau2),
//! `C`(q, v), `oMi_rotation`, `oMi_translation` (the last joint's placement),
//! `J_local`, `J_world_aligned` (its 6×n Jacobians), `Minv`, `dtau_dq`, `dtau_dv` (at
//! (q, v, a)), `dddq_dq`, `dddq_dv` (at (q, v, tau2)) — lists of rows, matrices N×r×c
//! row-major — the inputs `q`, `v`, `a`, `tau2`, `model` (the loaded description in the
//! layout of Pinocchio's reference data) and `meta`. The results are computed field by
//! field and streamed to a temporary file beside `OUT.json`, renamed into place when
//! complete: memory does not grow with the output, and on any error no output exists.
//!
//! When the states file also holds results (as a reference data file does), the summary
//! reports the largest relative difference |x − y| / max(1, |y|) of each.

use crate::output::{IoError, OutputError, check_file_target, write_file_atomically};
use crate::states::{MAX_DOF, MAX_INPUT_BYTES, RESULTS, States, StatesError, parse_states};
use serde_json::{Value, json};
use slidemode::dynamics::{
    ChainDescription, DynamicChain, DynamicsError, JacobianFrame, JointType, UrdfError, Workspace,
    load_urdf_str,
};
use std::fmt;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// Largest robot file read (bytes).
pub const MAX_URDF_BYTES: usize = 16 << 20;

/// Why the tool stopped. Every variant names the file and the problem.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsToolError {
    /// An input file cannot be read, is not a regular file, or is too large.
    #[error("{file}: cannot read the file: {source}")]
    Read {
        /// The file.
        file: String,
        /// The operating system's error, or what is wrong with the file.
        #[source]
        source: std::io::Error,
    },
    /// The robot file cannot be loaded.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// The robot has more moving joints than [`MAX_DOF`].
    #[error("{file}: {dof} moving joints; the tool handles 1 to {MAX_DOF}")]
    Dof {
        /// The robot file.
        file: String,
        /// Its moving joints.
        dof: usize,
    },
    /// The loaded robot (with the states file's gravity and armature) cannot be simulated.
    #[error("{file}: {source}")]
    Model {
        /// The robot file.
        file: String,
        /// What is wrong.
        #[source]
        source: DynamicsError,
    },
    /// The states file is refused.
    #[error("{file}: {source}")]
    States {
        /// The states file.
        file: String,
        /// What is wrong, and where.
        #[source]
        source: StatesError,
    },
    /// An algorithm failed at one state (e.g. a singular mass matrix).
    #[error("{file}: state {row}: {source}")]
    State {
        /// The states file.
        file: String,
        /// The state (row) index.
        row: usize,
        /// The algorithm's error.
        #[source]
        source: DynamicsError,
    },
    /// A result is not finite (inputs too large), so it cannot be written as JSON.
    #[error("{file}: state {row}: `{field}` is not finite")]
    NonFiniteResult {
        /// The states file.
        file: String,
        /// The state.
        row: usize,
        /// The result.
        field: &'static str,
    },
    /// The output could not be written (nothing is left behind).
    #[error(transparent)]
    Write(#[from] IoError),
    /// The output path is refused (an input, a symbolic link, a device, read-only, …).
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// A report of one run.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Robot name (URDF `<robot name>`).
    pub robot: String,
    /// Number of degrees of freedom.
    pub dof: usize,
    /// Number of states.
    pub states: usize,
    /// The output file.
    pub out: PathBuf,
    /// For each result the states file also holds: the field and the largest
    /// |x − y| / max(1, |y|) over all entries; `None` when its shape differs.
    pub comparisons: Vec<(&'static str, Option<f64>)>,
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ({} DOF): {} states -> {}",
            self.robot,
            self.dof,
            self.states,
            self.out.display()
        )?;
        if !self.comparisons.is_empty() {
            write!(
                f,
                "\nmax |x - y| / max(1, |y|) against the states file's results:"
            )?;
            for (field, err) in &self.comparisons {
                match err {
                    Some(e) => write!(f, "\n  {field:<4} {e:.1e}")?,
                    None => write!(f, "\n  {field:<4} not compared (other shape)")?,
                }
            }
        }
        Ok(())
    }
}

/// Reads `path` as text: a regular file of at most `max` bytes (checked before reading,
/// and again while reading, so a growing file or a device cannot exhaust memory).
pub fn read_input(path: &Path, max: usize) -> Result<String, std::io::Error> {
    let file = std::fs::File::open(path)?;
    let meta = file.metadata()?;
    if !meta.is_file() {
        return Err(std::io::Error::other("not a regular file"));
    }
    let too_large = || std::io::Error::other(format!("larger than the limit of {max} bytes"));
    if meta.len() > max as u64 {
        return Err(too_large());
    }
    let mut text = String::with_capacity(meta.len() as usize);
    file.take(max as u64 + 1).read_to_string(&mut text)?;
    if text.len() > max {
        return Err(too_large());
    }
    Ok(text)
}

/// Loads `urdf`, evaluates every state of `states` and writes `out` (complete or not
/// at all).
pub fn run(urdf: &Path, states_path: &Path, out: &Path) -> Result<Summary, DynamicsToolError> {
    let urdf_file = urdf.display().to_string();
    let file = states_path.display().to_string();
    let read = |path: &Path, name: &String, max| {
        read_input(path, max).map_err(|source| DynamicsToolError::Read {
            file: name.clone(),
            source,
        })
    };
    let inputs = [urdf, states_path];
    check_file_target(out, &inputs)?;
    let xml = read(urdf, &urdf_file, MAX_URDF_BYTES)?;
    let mut desc = load_urdf_str(&xml, &urdf_file)?;
    drop(xml);
    let n = desc.bodies.len();
    if n > MAX_DOF {
        return Err(DynamicsToolError::Dof {
            file: urdf_file,
            dof: n,
        });
    }
    let text = read(states_path, &file, MAX_INPUT_BYTES)?;
    let states = parse_states(&text, n).map_err(|source| DynamicsToolError::States {
        file: file.clone(),
        source,
    })?;
    drop(text);
    if let Some(g) = states.gravity {
        desc.gravity = g;
    }
    if let Some(arm) = &states.armature {
        for (b, &a) in desc.bodies.iter_mut().zip(arm) {
            b.dynamics.armature = a;
        }
    }
    let model =
        DynamicChain::from_description(&desc).map_err(|source| DynamicsToolError::Model {
            file: urdf_file.clone(),
            source,
        })?;
    let meta = json!({
        "tool": "slidemode dynamics",
        "urdf": urdf_file,
        "states": file,
        "robot": desc.name,
        "nv": n,
        "n_samples": states.q.len(),
        "conventions": "joint order = the URDF loader's (Pinocchio's depth-first order); \
                        matrices are row-major lists of rows; M is full and symmetric; \
                        tau = rnea(q, v, a), ddq = aba(q, v, tau2), C v = nle - g, dM/dt = C + C^T",
    });
    let mut comparisons = Vec::new();
    write_file_atomically(
        out,
        &inputs,
        |w: &mut dyn Write| -> Result<(), DynamicsToolError> {
            let io = |e: std::io::Error| IoError::new("write", out, e);
            let js = |e: serde_json::Error| IoError::new("write", out, e.into());
            write!(w, "{{\"meta\":").map_err(io)?;
            serde_json::to_writer(&mut *w, &meta).map_err(js)?;
            write!(w, ",\"model\":").map_err(io)?;
            serde_json::to_writer(&mut *w, &model_json(&desc)).map_err(js)?;
            for (name, rows) in [
                ("q", &states.q),
                ("v", &states.v),
                ("a", &states.a),
                ("tau2", &states.tau2),
            ] {
                write!(w, ",\"{name}\":").map_err(io)?;
                serde_json::to_writer(&mut *w, rows).map_err(js)?;
            }
            let mut ev = Evaluator::new(&model, &states, &file);
            for (k, &(field, _)) in RESULTS.iter().enumerate() {
                write!(w, ",\"{field}\":").map_err(io)?;
                let max_err = ev.field(k, w, out)?;
                if states.results.iter().any(|(f, _)| *f == field) {
                    comparisons.push((field, max_err));
                }
            }
            w.write_all(b"}").map_err(io)?;
            Ok(())
        },
    )?;
    Ok(Summary {
        robot: desc.name,
        dof: n,
        states: states.q.len(),
        out: out.to_path_buf(),
        comparisons,
    })
}

/// Computes one result field for every state, writes it, and compares it with the
/// states file's own values.
struct Evaluator<'a> {
    model: &'a DynamicChain<f64>,
    states: &'a States,
    file: &'a str,
    ws: Workspace<f64>,
    /// One state's value, row-major.
    buf: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    fn new(model: &'a DynamicChain<f64>, states: &'a States, file: &'a str) -> Self {
        let n = model.dof();
        Self {
            model,
            states,
            file,
            ws: model.workspace(),
            buf: Vec::with_capacity((6 * n).max(n * n).max(9)),
        }
    }

    /// Writes result `RESULTS[k]` for every state as a JSON list; returns the largest
    /// relative difference with the states file's values of that field, if it has them
    /// with the same number of entries.
    fn field(
        &mut self,
        k: usize,
        w: &mut dyn Write,
        out: &Path,
    ) -> Result<Option<f64>, DynamicsToolError> {
        let (field, _) = RESULTS[k];
        let count = self.states.q.len();
        let theirs = self
            .states
            .results
            .iter()
            .find(|(f, _)| *f == field)
            .and_then(|(_, v)| v.as_deref());
        let mut offset = 0;
        let mut max_err = 0.0f64;
        let mut comparable = theirs.is_some();
        let io = |e: std::io::Error| IoError::new("write", out, e);
        w.write_all(b"[").map_err(io)?;
        for row in 0..count {
            let cols = self.compute(k, row)?;
            if self.buf.iter().any(|x| !x.is_finite()) {
                return Err(DynamicsToolError::NonFiniteResult {
                    file: self.file.into(),
                    row,
                    field,
                });
            }
            if row > 0 {
                w.write_all(b",").map_err(io)?;
            }
            write_value(w, &self.buf, cols).map_err(io)?;
            if let Some(t) = theirs.filter(|_| comparable) {
                match t.get(offset..offset + self.buf.len()) {
                    Some(t) => {
                        for (x, y) in self.buf.iter().zip(t) {
                            max_err = max_err.max((x - y).abs() / y.abs().max(1.0));
                        }
                    }
                    None => comparable = false,
                }
            }
            offset += self.buf.len();
        }
        w.write_all(b"]").map_err(io)?;
        Ok(theirs
            .filter(|t| comparable && t.len() == offset)
            .map(|_| max_err))
    }

    /// State `row`'s value of result `RESULTS[k]` into `buf` (row-major); returns its
    /// number of columns (0 for a vector).
    fn compute(&mut self, k: usize, row: usize) -> Result<usize, DynamicsToolError> {
        let s = self.states;
        let (q, v, a, tau2) = (&s.q[row], &s.v[row], &s.a[row], &s.tau2[row]);
        let at = |source| DynamicsToolError::State {
            file: self.file.into(),
            row,
            source,
        };
        let m = self.model;
        let ws = &mut self.ws;
        let last = m.dof() - 1;
        self.buf.clear();
        let buf = &mut self.buf;
        let vector = |buf: &mut Vec<f64>, x: &nalgebra::DVector<f64>| {
            buf.extend(x.iter());
            0
        };
        let matrix = |buf: &mut Vec<f64>, x: &nalgebra::DMatrix<f64>| {
            for i in 0..x.nrows() {
                buf.extend(x.row(i).iter());
            }
            x.ncols()
        };
        Ok(match RESULTS[k].0 {
            "tau" => vector(buf, m.rnea(ws, q, v, a).map_err(at)?),
            "M" => matrix(buf, m.crba(ws, q).map_err(at)?),
            "nle" => vector(buf, m.nonlinear_effects(ws, q, v).map_err(at)?),
            "g" => vector(buf, m.generalized_gravity(ws, q).map_err(at)?),
            "ddq" => vector(buf, m.aba(ws, q, v, tau2).map_err(at)?),
            "C" => matrix(buf, m.coriolis_matrix(ws, q, v).map_err(at)?),
            "oMi_rotation" => {
                let r = m.forward_kinematics(ws, q).map_err(at)?[last].rotation;
                for i in 0..3 {
                    buf.extend(r.row(i).iter());
                }
                3
            }
            "oMi_translation" => {
                let p = m.forward_kinematics(ws, q).map_err(at)?[last].translation;
                buf.extend(p.iter());
                0
            }
            "J_local" => matrix(
                buf,
                m.joint_jacobian(ws, q, last, JacobianFrame::Local)
                    .map_err(at)?,
            ),
            "J_world_aligned" => matrix(
                buf,
                m.joint_jacobian(ws, q, last, JacobianFrame::LocalWorldAligned)
                    .map_err(at)?,
            ),
            "Minv" => matrix(buf, m.inverse_mass_matrix(ws, q).map_err(at)?),
            "dtau_dq" => matrix(buf, m.rnea_derivatives(ws, q, v, a).map_err(at)?.0),
            "dtau_dv" => matrix(buf, m.rnea_derivatives(ws, q, v, a).map_err(at)?.1),
            "dddq_dq" => matrix(buf, m.aba_derivatives(ws, q, v, tau2).map_err(at)?.0),
            "dddq_dv" => matrix(buf, m.aba_derivatives(ws, q, v, tau2).map_err(at)?.1),
            other => unreachable!("RESULTS lists {other} and compute does not"),
        })
    }
}

/// Writes `x` as a JSON list, or as a list of rows of `cols` when `cols` > 0.
fn write_value(w: &mut dyn Write, x: &[f64], cols: usize) -> std::io::Result<()> {
    let number =
        |w: &mut dyn Write, v: f64| serde_json::to_writer(w, &v).map_err(std::io::Error::from);
    w.write_all(b"[")?;
    if cols == 0 {
        for (i, &v) in x.iter().enumerate() {
            if i > 0 {
                w.write_all(b",")?;
            }
            number(w, v)?;
        }
    } else {
        for (r, row) in x.chunks(cols).enumerate() {
            w.write_all(if r > 0 { b",[" } else { b"[" })?;
            for (i, &v) in row.iter().enumerate() {
                if i > 0 {
                    w.write_all(b",")?;
                }
                number(w, v)?;
            }
            w.write_all(b"]")?;
        }
    }
    w.write_all(b"]")
}

/// The description in the layout of the reference data's `model` field (parent 0 is
/// the ground, joint i + 1 is body i).
fn model_json(d: &ChainDescription) -> Value {
    let joints: Vec<Value> = d
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| {
            json!({
                "name": b.name,
                "parent": b.parent.map_or(0, |p| p + 1),
                "type": match b.joint { JointType::Revolute => "revolute", JointType::Prismatic => "prismatic" },
                "axis": b.axis,
                "idx_q": i,
                "idx_v": i,
                "placement_rotation": b.placement_rotation,
                "placement_translation": b.placement_translation,
                "mass": b.inertial.mass,
                "com": b.inertial.com,
                "inertia_about_com": b.inertial.inertia_about_com,
            })
        })
        .collect();
    json!({
        "nq": d.bodies.len(),
        "nv": d.bodies.len(),
        "njoints": d.bodies.len() + 1,
        "gravity_linear": d.gravity,
        "armature": d.bodies.iter().map(|b| b.dynamics.armature).collect::<Vec<_>>(),
        "joints": joints,
    })
}

#[cfg(test)]
mod tests {
    use super::read_input;

    fn scratch_file(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("slidemode-read-input-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    #[test]
    fn read_input_takes_files_up_to_the_limit() {
        let p = scratch_file("ten", b"0123456789");
        assert_eq!(read_input(&p, 10).unwrap(), "0123456789");
        let e = read_input(&p, 9).unwrap_err();
        assert_eq!(e.to_string(), "larger than the limit of 9 bytes");
        let dir = p.parent().unwrap().to_path_buf();
        assert_eq!(
            read_input(&dir, 10).unwrap_err().to_string(),
            "not a regular file"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }

    /// A file whose size the system reports as 0 but that reads longer (a /proc file, or
    /// a file growing after the size check) is stopped by the limit while reading.
    #[cfg(target_os = "linux")]
    #[test]
    fn read_input_bounds_what_it_reads_not_only_the_reported_size() {
        let status = std::path::Path::new("/proc/self/status");
        assert_eq!(std::fs::metadata(status).unwrap().len(), 0);
        let e = read_input(status, 10).unwrap_err();
        assert_eq!(e.to_string(), "larger than the limit of 10 bytes");
        assert!(read_input(status, 1 << 20).unwrap().starts_with("Name:"));
    }
}
