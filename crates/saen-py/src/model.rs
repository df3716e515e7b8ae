//! `saen.Model`: a robot (kinematic tree + hand description) with forward
//! kinematics and point Jacobians as numpy arrays, the same numbers as
//! `saen jacobian --json`.

use std::sync::Arc;

use nalgebra::Point3;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use saen_model::{BodyPoint, Kinematics, Robot};

use crate::error::saen_err;

/// A point's pose: position (3,) and rotation (3, 3), base frame.
type Pose<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

/// A robot: `Model("right-hand")`, `Model("left-hand-arm")`,
/// `Model("dual-arm")` or a path to a `.urdf` / `.hand.toml`.
///
/// Poses and Jacobians are in the robot's base frame (its root link, ROS
/// REP 103); Jacobians are 6×n, linear rows first, one column per DOF.
#[pyclass(frozen, module = "saen")]
pub struct Model {
    pub(crate) robot: Robot,
}

impl Model {
    fn check_q(&self, q: &[f64]) -> PyResult<()> {
        let m = &self.robot.model;
        if q.len() != m.dof() {
            return Err(PyValueError::new_err(format!(
                "q has {} values but {} has {} DOF ({})",
                q.len(),
                m.name(),
                m.dof(),
                m.dof_names().collect::<Vec<_>>().join(",")
            )));
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Err(PyValueError::new_err(format!("q[{i}] is not finite")));
        }
        Ok(())
    }

    /// The point `at` names (a location) or `link` + `point` give.
    fn body_point(
        &self,
        at: Option<&str>,
        link: Option<&str>,
        point: Option<[f64; 3]>,
    ) -> PyResult<BodyPoint> {
        let m = &self.robot.model;
        match (at, link) {
            (Some(at), None) => Ok(self.robot.location(at).map_err(saen_err)?.body_point()),
            (None, Some(link)) => {
                let id = m.link_id(link).ok_or_else(|| {
                    let hint =
                        saen_config::did_you_mean(link, m.links().iter().map(|l| l.name.as_str()))
                            .map(|s| format!(" (did you mean `{s}`?)"))
                            .unwrap_or_default();
                    saen_err(format!("unknown link `{link}`{hint}"))
                })?;
                let [x, y, z] = point.unwrap_or([0.0; 3]);
                Ok(BodyPoint::new(id, Point3::new(x, y, z)))
            }
            _ => Err(PyValueError::new_err(
                "give at=<location> or link=<link> (with point=(x, y, z) in the link frame)",
            )),
        }
    }

    fn kinematics(&self, q: Option<Vec<f64>>) -> PyResult<Kinematics> {
        let q = q.unwrap_or_else(|| vec![0.0; self.robot.model.dof()]);
        self.check_q(&q)?;
        let mut kin = Kinematics::new(Arc::clone(&self.robot.model));
        kin.update(&q).map_err(saen_err)?;
        Ok(kin)
    }
}

#[pymethods]
impl Model {
    #[new]
    fn new(name_or_path: &str) -> PyResult<Self> {
        Ok(Self {
            robot: Robot::load(name_or_path).map_err(saen_err)?,
        })
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> &str {
        self.robot.model.name()
    }

    /// The base frame: the root link's name.
    #[getter]
    fn frame(&self) -> String {
        let m = &self.robot.model;
        m.link(m.root()).name.clone()
    }

    /// Number of DOFs (actuated joints; coupled joints are not DOFs).
    #[getter]
    fn dof(&self) -> usize {
        self.robot.model.dof()
    }

    /// DOF names, in DOF order (the columns of a Jacobian).
    #[getter]
    fn dof_names(&self) -> Vec<String> {
        self.robot.model.dof_names().map(str::to_string).collect()
    }

    /// Joint limits per DOF as an (n, 4) array: lower, upper (rad or m),
    /// velocity (rad/s or m/s), effort (N·m or N); ±inf where unbounded.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let rows: Vec<Vec<f64>> = self
            .robot
            .model
            .dof_limits()
            .iter()
            .map(|l| vec![l.lower, l.upper, l.velocity, l.effort])
            .collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, 4], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(saen_err)
    }

    /// Names of the hand locations (e.g. `index.distal.front`).
    #[getter]
    fn locations(&self) -> Vec<String> {
        self.robot
            .hand
            .locations()
            .iter()
            .map(|l| l.name.clone())
            .collect()
    }

    /// Link names, depth-first.
    #[getter]
    fn links(&self) -> Vec<String> {
        self.robot
            .model
            .links()
            .iter()
            .map(|l| l.name.clone())
            .collect()
    }

    /// Pose of a point in the base frame: `(position (3,) m, rotation (3, 3))`.
    /// `q` defaults to zeros; the point is `at=<location>` or
    /// `link=<link>, point=(x, y, z)` (link frame, m).
    #[pyo3(signature = (q=None, at=None, link=None, point=None))]
    fn fk<'py>(
        &self,
        py: Python<'py>,
        q: Option<Vec<f64>>,
        at: Option<&str>,
        link: Option<&str>,
        point: Option<[f64; 3]>,
    ) -> PyResult<Pose<'py>> {
        let bp = self.body_point(at, link, point)?;
        let kin = self.kinematics(q)?;
        let pose = kin.point_pose(&bp);
        let t = pose.translation.vector;
        let r = pose.rotation.matrix();
        let rot: Vec<Vec<f64>> = (0..3).map(|i| r.row(i).iter().copied().collect()).collect();
        Ok((
            PyArray1::from_slice(py, &[t.x, t.y, t.z]),
            PyArray2::from_vec2(py, &rot).map_err(saen_err)?,
        ))
    }

    /// The 6×n point Jacobian in the base frame (rows vx vy vz wx wy wz,
    /// columns in DOF order); same arguments as `fk`.
    #[pyo3(signature = (q=None, at=None, link=None, point=None))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: Option<Vec<f64>>,
        at: Option<&str>,
        link: Option<&str>,
        point: Option<[f64; 3]>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let bp = self.body_point(at, link, point)?;
        let kin = self.kinematics(q)?;
        let jac = kin.point_jacobian(&bp).map_err(saen_err)?;
        let n = jac.ncols();
        let rows: Vec<Vec<f64>> = (0..6)
            .map(|r| jac.row(r).iter().copied().collect())
            .collect();
        if n == 0 {
            return Ok(PyArray2::zeros(py, [6, 0], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(saen_err)
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}: {} DOF, {} locations)",
            self.robot.model.name(),
            self.robot.model.dof(),
            self.robot.hand.locations().len()
        )
    }
}
