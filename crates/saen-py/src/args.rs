//! Reading TaskBuilder arguments: gains, weights, vectors, orientations,
//! each checked (finite, ≥ 0 where it must be) as the task file reader does.

use nalgebra::Vector3;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use saen_task::{Gain, OrientationGoal};

pub fn gain(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Gain> {
    if let Ok(k) = v.extract::<f64>() {
        return finite6(name, [k; 6]).map(Gain::Diagonal);
    }
    if let Ok(d) = v.extract::<[f64; 6]>() {
        return finite6(name, d).map(Gain::Diagonal);
    }
    let m: [[f64; 6]; 6] = v.extract().map_err(|_| {
        PyValueError::new_err(format!("{name}: a number, 6 numbers or 6 rows of 6"))
    })?;
    for row in &m {
        finite6(name, *row)?;
    }
    Ok(Gain::Full(Box::new(m)))
}

fn finite6(name: &str, v: [f64; 6]) -> PyResult<[f64; 6]> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!("{name} must be finite")))
    }
}

pub fn weight(v: Option<&Bound<'_, PyAny>>) -> PyResult<Option<[f64; 6]>> {
    let Some(v) = v else { return Ok(None) };
    let w = match v.extract::<f64>() {
        Ok(k) => [k; 6],
        Err(_) => v.extract::<[f64; 6]>()?,
    };
    if w.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
        return Err(PyValueError::new_err("weights must be finite and ≥ 0"));
    }
    Ok(Some(w))
}

pub fn vec3(name: &str, v: [f64; 3]) -> PyResult<Vector3<f64>> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(Vector3::from(v))
    } else {
        Err(PyValueError::new_err(format!("{name} must be finite")))
    }
}

pub fn orientation(v: Option<&Bound<'_, PyAny>>) -> PyResult<OrientationGoal> {
    let Some(v) = v else {
        return Ok(OrientationGoal::Free);
    };
    if let Ok(s) = v.extract::<String>() {
        return match s.as_str() {
            "free" => Ok(OrientationGoal::Free),
            "hold" => Ok(OrientationGoal::Hold),
            _ => Err(PyValueError::new_err(
                "orientation: \"free\", \"hold\" or a 3×3 rotation (rows, base frame)",
            )),
        };
    }
    let rows: [[f64; 3]; 3] = v.extract()?;
    // The same check (and the same re-orthonormalisation) as task files and
    // `saen solve` requests, so a built task equals its file.
    saen_control::rotation::from_rows(&rows)
        .map(OrientationGoal::To)
        .ok_or_else(|| {
            PyValueError::new_err(format!(
                "orientation: the matrix {}",
                saen_control::rotation::NOT_A_ROTATION
            ))
        })
}
