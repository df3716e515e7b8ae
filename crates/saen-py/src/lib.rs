//! # saen-py: `import saen`
//!
//! Python bindings of saen, built with maturin into the extension module
//! `saen._saen` (abi3, Python ≥ 3.10); the pure-Python package around it
//! (`python/saen/`) adds keyword-argument conveniences and type stubs.
//!
//! What it offers: robot models with forward kinematics and point Jacobians
//! as numpy arrays ([`model`]), the eq. 12 solve of a `saen solve` request
//! ([`solve`]), tasks loaded from files or built State by State like
//! `saen_task::TaskBuilder`, with events written in Python ([`task`],
//! [`event`]), `saen check` diagnostics as objects ([`check`]), a run in the
//! embedded simulator with its channels as numpy arrays ([`run`]), run
//! records read back into numpy arrays ([`record`]), and the variants and
//! report of `saen sweep` for `python -m saen.sweep` on Ray ([`sweep`]).
//!
//! What it is not: a second implementation. Every number comes from the
//! same library calls the `saen` CLI makes, so the bindings agree with
//! `saen jacobian --json` and `saen solve --json` exactly; this crate only
//! converts types, releases the GIL while simulating and turns saen's
//! errors into Python exceptions carrying saen's message.

mod args;
mod check;
mod error;
mod event;
mod model;
mod record;
mod run;
mod solve;
mod sweep;
mod task;

use pyo3::prelude::*;

/// The extension module `saen._saen`; `saen/__init__.py` re-exports it.
#[pymodule]
fn _saen(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SaenError", py.get_type::<error::SaenError>())?;
    m.add("TaskFileError", py.get_type::<error::TaskFileError>())?;
    m.add_class::<model::Model>()?;
    m.add_function(wrap_pyfunction!(solve::solve_request, m)?)?;
    m.add_class::<check::Diagnostic>()?;
    m.add_function(wrap_pyfunction!(check::check, m)?)?;
    m.add_class::<event::EventSpec>()?;
    m.add_class::<event::Cycle>()?;
    m.add_function(wrap_pyfunction!(event::time_up, m)?)?;
    m.add_function(wrap_pyfunction!(event::reached_to_force, m)?)?;
    m.add_function(wrap_pyfunction!(event::force_below, m)?)?;
    m.add_function(wrap_pyfunction!(event::reached_to_position, m)?)?;
    m.add_function(wrap_pyfunction!(event::distance_watch, m)?)?;
    m.add_function(wrap_pyfunction!(event::watch_integrated_error, m)?)?;
    m.add_function(wrap_pyfunction!(event::signal, m)?)?;
    m.add_function(wrap_pyfunction!(event::all, m)?)?;
    m.add_function(wrap_pyfunction!(event::held, m)?)?;
    m.add_function(wrap_pyfunction!(event::custom, m)?)?;
    m.add_class::<task::Task>()?;
    m.add_class::<task::TaskBuilder>()?;
    m.add_function(wrap_pyfunction!(task::load, m)?)?;
    m.add_class::<run::Run>()?;
    m.add_class::<run::Transition>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_class::<record::Record>()?;
    m.add_class::<sweep::PyVariantRun>()?;
    m.add_class::<sweep::PySweepReport>()?;
    m.add_function(wrap_pyfunction!(sweep::sweep_check, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_variant, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_report, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
