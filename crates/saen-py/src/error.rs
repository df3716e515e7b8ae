//! saen's errors as Python exceptions: the message is saen's own text
//! (with `file:line:col` where the error has a position).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use saen_config::Diagnostics;

create_exception!(
    saen,
    SaenError,
    PyException,
    "An error reported by saen; the message is saen's own text."
);
create_exception!(
    saen,
    TaskFileError,
    SaenError,
    "A task or scenario file with problems: the message lists every one as \
     `file:line:col: error: …`; `diagnostics` holds them as `saen.Diagnostic` objects."
);

/// Any displayable saen error as a `SaenError`.
pub fn saen_err(e: impl std::fmt::Display) -> PyErr {
    SaenError::new_err(e.to_string())
}

/// A file's diagnostics as a `TaskFileError` whose `diagnostics` attribute
/// lists them.
pub fn file_err(py: Python<'_>, diagnostics: &Diagnostics) -> PyErr {
    let err = TaskFileError::new_err(diagnostics.to_string());
    let items: Vec<crate::check::Diagnostic> = crate::check::Diagnostic::all(diagnostics);
    if let Ok(list) = items.into_pyobject(py) {
        let _ = err.value(py).setattr("diagnostics", list);
    }
    err
}
