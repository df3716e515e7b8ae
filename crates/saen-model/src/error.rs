//! Errors of model loading and kinematics.

use std::fmt;
use std::path::PathBuf;

use saen_config::Diagnostics;

/// Which element of a robot description a [`Problem`] is about.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Element {
    /// The robot as a whole (e.g. it has two roots).
    Robot,
    /// A `<link>` by name.
    Link {
        /// The link's name.
        name: String,
    },
    /// A `<joint>` by name.
    Joint {
        /// The joint's name.
        name: String,
    },
}

impl fmt::Display for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Element::Robot => write!(f, "<robot>"),
            Element::Link { name } => write!(f, "<link name=\"{name}\">"),
            Element::Joint { name } => write!(f, "<joint name=\"{name}\">"),
        }
    }
}

/// One thing wrong with a robot's structure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The element at fault.
    pub element: Element,
    /// 1-based line of the element (or of the attribute at fault) in its
    /// file, when known.
    pub line: Option<usize>,
    /// 1-based column of the attribute at fault, when known.
    pub col: Option<usize>,
    /// What is wrong.
    pub message: String,
    /// The attribute at fault: the tags leading to it inside the element,
    /// and its name (e.g. `["inertial", "mass"]`, `value`).
    pub(crate) attribute: Option<(&'static [&'static str], &'static str)>,
}

impl Problem {
    pub(crate) fn new(element: Element, message: impl Into<String>) -> Self {
        Self {
            element,
            line: None,
            col: None,
            message: message.into(),
            attribute: None,
        }
    }

    /// The same problem, located at an attribute of the element.
    pub(crate) fn at(mut self, tags: &'static [&'static str], attribute: &'static str) -> Self {
        self.attribute = Some((tags, attribute));
        self
    }
}

fn list_problems(file: &str, problems: &[Problem]) -> String {
    problems
        .iter()
        .map(|p| match (p.line, p.col) {
            (Some(line), Some(col)) => {
                format!("  {file}:{line}:{col}: {}: {}", p.element, p.message)
            }
            (Some(line), None) => format!("  {file}:{line}: {}: {}", p.element, p.message),
            _ => format!("  {file}: {}: {}", p.element, p.message),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn suggest(s: &Option<String>) -> String {
    s.as_ref()
        .map(|s| format!(" (did you mean `{s}`?)"))
        .unwrap_or_default()
}

/// Errors from loading a robot or its hand description.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The URDF is not well-formed XML or does not match the URDF schema.
    #[error("{file}: not a valid URDF: {message}")]
    UrdfParse {
        /// The file (or the shipped model's name).
        file: String,
        /// The parser's message.
        message: String,
    },
    /// The URDF parsed but describes no valid kinematic tree.
    #[error("{file}: invalid robot model ({} problem(s)):\n{}", problems.len(), list_problems(file, problems))]
    InvalidModel {
        /// The file (or the shipped model's name).
        file: String,
        /// Every problem found.
        problems: Vec<Problem>,
    },
    /// The hand description file has problems.
    #[error("{diagnostics}")]
    Config {
        /// Every problem found, with positions.
        diagnostics: Box<Diagnostics>,
    },
    /// A robot name that is neither a file nor a shipped model.
    #[error("unknown robot `{name}`{}: not a file, and the shipped robots are {}", suggest(suggestion), known.join(", "))]
    UnknownRobot {
        /// What was asked for.
        name: String,
        /// A close shipped name.
        suggestion: Option<String>,
        /// All shipped names.
        known: Vec<String>,
    },
    /// A link name not in the model.
    #[error("unknown link `{name}`{}", suggest(suggestion))]
    UnknownLink {
        /// What was asked for.
        name: String,
        /// A close link name.
        suggestion: Option<String>,
    },
    /// A DOF name not in the model.
    #[error("unknown DOF `{name}`{}", suggest(suggestion))]
    UnknownDof {
        /// What was asked for.
        name: String,
        /// A close DOF name.
        suggestion: Option<String>,
    },
    /// A location name not in the hand description.
    #[error("unknown location `{name}`{}", suggest(suggestion))]
    UnknownLocation {
        /// What was asked for.
        name: String,
        /// A close location name.
        suggestion: Option<String>,
    },
}

/// Errors from kinematics calls (cheap to create; used in the control cycle).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The joint vector does not have one entry per DOF.
    #[error("expected {expected} joint positions (one per DOF), got {got}")]
    WrongLength {
        /// The model's DOF count.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A joint position is NaN or infinite.
    #[error("joint position {index} (DOF order) is not finite")]
    NonFinite {
        /// DOF index of the bad value.
        index: usize,
    },
    /// An output matrix has the wrong shape.
    #[error("output matrix is {rows}x{cols}, expected {expected_rows}x{expected_cols}")]
    WrongShape {
        /// Rows given.
        rows: usize,
        /// Columns given.
        cols: usize,
        /// Rows expected.
        expected_rows: usize,
        /// Columns expected.
        expected_cols: usize,
    },
    /// A link id from another model.
    #[error("link index {index} is not in this model")]
    BadLink {
        /// The index.
        index: usize,
    },
}
