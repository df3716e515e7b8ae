//! `saen.check(path)`: a task file's problems as `Diagnostic` objects, the
//! same list `saen check` prints.

use std::path::PathBuf;

use pyo3::prelude::*;
use saen_config::{Diagnostics, Severity};
use saen_task::TaskError;
use saen_task::file::load_task;

use crate::error::saen_err;

/// One problem in a file: severity, message, position and help.
#[pyclass(frozen, get_all, module = "saen")]
#[derive(Debug, Clone)]
pub struct Diagnostic {
    /// `"error"` or `"warning"`.
    pub severity: String,
    /// What is wrong.
    pub message: String,
    /// The file name as saen reports it.
    pub file: String,
    /// 1-based line, or `None` when the problem has no position.
    pub line: Option<usize>,
    /// 1-based column, or `None`.
    pub column: Option<usize>,
    /// A hint (e.g. "did you mean …"), if any.
    pub help: Option<String>,
}

impl Diagnostic {
    /// Every item of `d`, in file order.
    pub fn all(d: &Diagnostics) -> Vec<Self> {
        d.items
            .iter()
            .map(|item| {
                let pos = item.span.as_ref().map(|s| d.source.line_col(s.start));
                Self {
                    severity: match item.severity {
                        Severity::Error => "error",
                        Severity::Warning => "warning",
                    }
                    .to_string(),
                    message: item.message.clone(),
                    file: d.source.name().to_string(),
                    line: pos.map(|p| p.0),
                    column: pos.map(|p| p.1),
                    help: item.help.clone(),
                }
            })
            .collect()
    }
}

#[pymethods]
impl Diagnostic {
    /// `file:line:col: severity: message`, as `saen check` prints it.
    fn __str__(&self) -> String {
        let pos = match (self.line, self.column) {
            (Some(l), Some(c)) => format!("{}:{l}:{c}", self.file),
            _ => self.file.clone(),
        };
        format!("{pos}: {}: {}", self.severity, self.message)
    }

    fn __repr__(&self) -> String {
        format!("Diagnostic({:?})", self.__str__())
    }
}

/// Loads and validates a task file; returns every problem (errors and
/// warnings) as a list of `Diagnostic`, empty for a clean file.
///
/// Raises `SaenError` only when the file cannot be read at all.
#[pyfunction]
pub fn check(path: PathBuf) -> PyResult<Vec<Diagnostic>> {
    match load_task(&path) {
        Ok(loaded) => Ok(Diagnostic::all(&Diagnostics {
            source: loaded.source,
            items: loaded.warnings,
        })),
        Err(TaskError::File { diagnostics }) => Ok(Diagnostic::all(&diagnostics)),
        Err(e) => Err(saen_err(e)),
    }
}
