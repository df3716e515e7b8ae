//! `saen.Record(path)`: a run record (MCAP) read back into numpy arrays,
//! without the CLI; a cut file reads up to the cut and says so.

use std::path::PathBuf;

use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::saen_err;
use crate::run::Transition;

/// A run record: the channels of `saen run --record` / `saen.run(record=…)`.
#[pyclass(frozen, get_all, module = "saen")]
pub struct Record {
    /// The file.
    pub path: PathBuf,
    /// Task name from the record's header.
    pub task: String,
    /// Whether the file was cut (the reader stopped early; what is there is valid).
    pub cut: bool,
    /// Joint sample times, shape (N,), s.
    pub joint_time: Py<PyArray1<f64>>,
    /// Joint positions, shape (N, dof), rad or m.
    pub q: Py<PyArray2<f64>>,
    /// Joint velocities, shape (N, dof), rad/s or m/s.
    pub qdot: Py<PyArray2<f64>>,
    /// Joint names, the columns of `q`.
    pub joint_names: Vec<String>,
    /// Control sample times, shape (M,), s.
    pub control_time: Py<PyArray1<f64>>,
    /// Integrated error E per control sample, shape (M,).
    #[pyo3(name = "E")]
    pub e: Py<PyArray1<f64>>,
    /// Solve rank per control sample, shape (M,).
    pub rank: Py<PyArray1<i64>>,
    /// The State of each control sample.
    pub state: Vec<String>,
    /// Touch sample times, shape (K,), s.
    pub touch_time: Py<PyArray1<f64>>,
    /// Watched normal forces per location name, each shape (K,), N; NaN: no data.
    pub forces: Py<PyDict>,
    /// Every State switch.
    pub transitions: Vec<Transition>,
    /// Every metric sample: `(t, name, value)`.
    pub metrics: Vec<(f64, String, f64)>,
}

fn rows_2d(
    py: Python<'_>,
    rows: impl ExactSizeIterator<Item = Vec<f64>>,
    cols: usize,
) -> PyResult<Py<PyArray2<f64>>> {
    let n = rows.len();
    let mut flat = Vec::with_capacity(n * cols);
    for r in rows {
        // A sample with a different joint count (a corrupt message) is
        // padded with NaN or cut to the header's width.
        flat.extend((0..cols).map(|i| r.get(i).copied().unwrap_or(f64::NAN)));
    }
    Ok(PyArray1::from_vec(py, flat).reshape([n, cols])?.unbind())
}

#[pymethods]
impl Record {
    #[new]
    fn new(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let r = py
            .detach(|| saen_record::Record::read(&path))
            .map_err(saen_err)?;
        let joint_names = r
            .joints
            .first()
            .map(|j| j.names.clone())
            .unwrap_or_default();
        let dof = joint_names.len();
        let forces = PyDict::new(py);
        let mut names: Vec<&String> = Vec::new();
        for s in &r.touch {
            for n in s.forces.keys() {
                if !names.contains(&n) {
                    names.push(n);
                }
            }
        }
        for n in names {
            let v: Vec<f64> = r
                .touch
                .iter()
                .map(|s| s.forces.get(n).copied().flatten().unwrap_or(f64::NAN))
                .collect();
            forces.set_item(n, PyArray1::from_vec(py, v))?;
        }
        let transitions = r
            .transitions
            .iter()
            .map(|t| Transition {
                t: t.t,
                from_state: (!t.from.is_empty()).then(|| t.from.clone()),
                to_state: t.to.clone(),
                event: t.event.clone(),
                kind: t.event.split('(').next().unwrap_or("").to_string(),
                value: t.value,
            })
            .collect();
        Ok(Self {
            task: r.header.task.clone(),
            cut: r.is_cut(),
            joint_time: PyArray1::from_vec(py, r.joints.iter().map(|j| j.t).collect()).unbind(),
            q: rows_2d(py, r.joints.iter().map(|j| j.position.clone()), dof)?,
            qdot: rows_2d(py, r.joints.iter().map(|j| j.velocity.clone()), dof)?,
            joint_names,
            control_time: PyArray1::from_vec(py, r.control.iter().map(|c| c.t).collect()).unbind(),
            e: PyArray1::from_vec(py, r.control.iter().map(|c| c.e).collect()).unbind(),
            rank: PyArray1::from_vec(py, r.control.iter().map(|c| c.rank as i64).collect())
                .unbind(),
            state: r.control.iter().map(|c| c.state.clone()).collect(),
            touch_time: PyArray1::from_vec(py, r.touch.iter().map(|s| s.t).collect()).unbind(),
            forces: forces.unbind(),
            transitions,
            metrics: r
                .metrics
                .iter()
                .map(|m| (m.t, m.name.clone(), m.value))
                .collect(),
            path,
        })
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "Record({}: {} joint samples, {} transitions{})",
            self.path.display(),
            numpy::PyUntypedArrayMethods::len(self.joint_time.bind(py)),
            self.transitions.len(),
            if self.cut { ", cut" } else { "" }
        )
    }
}
