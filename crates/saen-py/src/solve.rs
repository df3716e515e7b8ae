//! `saen.solve`: one eq. 12 solve of a `saen solve` request, answered with
//! the same fields (and numbers) as `saen solve --json`.

use pyo3::prelude::*;
use saen_task::request::{Request, solve};

use crate::error::saen_err;
use crate::model::Model;

/// Solves a request given as JSON text (the `saen solve` request format);
/// returns the answer as a dict. `saen.solve` builds the request from
/// keyword arguments and calls this.
#[pyfunction]
pub fn solve_request<'py>(
    py: Python<'py>,
    model: &Model,
    request: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let req: Request =
        serde_json::from_str(request).map_err(|e| saen_err(format!("solve request: {e}")))?;
    let robot = &model.robot;
    let solved = py.detach(|| solve(robot, &req)).map_err(saen_err)?;
    let names: Vec<&str> = robot.model.dof_names().collect();
    let text = serde_json::to_string(&solved.to_json(&names)).map_err(saen_err)?;
    // Through Python's json: serde_json writes shortest round-trip floats,
    // so the dict holds exactly the numbers the CLI prints.
    py.import("json")?.call_method1("loads", (text,))
}
