//! Errors of task building, loading and running.

use saen_config::Diagnostics;

fn hint(s: &Option<String>) -> String {
    s.as_ref()
        .map(|s| format!(" (did you mean `{s}`?)"))
        .unwrap_or_default()
}

/// Errors from building, loading or running a task.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TaskError {
    /// A location the robot's hand description does not have.
    #[error("unknown location `{name}`{}", hint(suggestion))]
    UnknownLocation {
        /// What was asked for.
        name: String,
        /// A close name.
        suggestion: Option<String>,
    },
    /// A link the robot does not have.
    #[error("unknown link `{name}`{}", hint(suggestion))]
    UnknownLink {
        /// What was asked for.
        name: String,
        /// A close name.
        suggestion: Option<String>,
    },
    /// A task with no State.
    #[error("the task has no states")]
    NoStates,
    /// A setting out of range.
    #[error("setting `{name}` = {value} is out of range")]
    BadSetting {
        /// Which.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A task file with problems (every one, with positions).
    #[error("{diagnostics}")]
    File {
        /// The problems.
        diagnostics: Box<Diagnostics>,
    },
    /// A file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        message: String,
    },
}
