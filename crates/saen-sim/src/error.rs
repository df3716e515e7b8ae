//! Errors of the simulator: building a plant, commanding it, stepping it.

use saen_config::Diagnostics;
use saen_model::ModelError;

/// Why the simulator could not be built or could not go on.
///
/// A stepping error ([`SimError::NonFinite`], [`SimError::BlowUp`]) ends the
/// run: every later [`Sim::step`](crate::Sim::step) returns
/// [`SimError::Stopped`] with the first error's message.
#[derive(Debug, Clone, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// A collision shape the simulator cannot build.
    #[error("link `{link}`: collision shape {shape} is not supported by the simulator")]
    UnsupportedShape {
        /// The link (or object part) carrying the shape.
        link: String,
        /// The shape kind.
        shape: &'static str,
    },
    /// A shape dimension that is not a positive finite number.
    #[error("`{part}`: {what} must be a positive finite number, found {value}")]
    BadDimension {
        /// The link or object part.
        part: String,
        /// Which dimension.
        what: &'static str,
        /// The value found.
        value: f64,
    },
    /// rapier refused a joint (it would close a kinematic loop).
    #[error("joint `{joint}` could not be added to the multibody")]
    JointRejected {
        /// The joint.
        joint: String,
    },
    /// A command vector of the wrong length.
    #[error("command has {got} entries, the robot has {expected} DOFs")]
    CommandLength {
        /// DOFs of the robot.
        expected: usize,
        /// Entries given.
        got: usize,
    },
    /// A non-finite command entry.
    #[error("command for DOF {dof} (`{joint}`) is not finite: {value}")]
    NonFiniteCommand {
        /// DOF index.
        dof: usize,
        /// Joint name.
        joint: String,
        /// The value given.
        value: f64,
    },
    /// A control period that is not positive and finite.
    #[error("step length must be a positive finite number of seconds, found {dt}")]
    BadStep {
        /// The value given.
        dt: f64,
    },
    /// A configuration value out of range.
    #[error("simulator configuration: {what}")]
    BadConfig {
        /// What is wrong.
        what: String,
    },
    /// A name that the scenario or the robot does not know.
    #[error("unknown {kind} `{name}`{}", suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    Unknown {
        /// What kind of thing (object, location, joint).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The closest known name.
        suggestion: Option<String>,
    },
    /// The operator could not fit an object onto the hand.
    #[error("operator cannot fit `{object}`: {what}")]
    CannotFit {
        /// Object name.
        object: String,
        /// Why.
        what: String,
    },
    /// rapier quarantined a body whose state became non-finite.
    #[error(
        "body `{body}` became non-finite at t = {time:.4} s and was quarantined by the physics engine"
    )]
    NonFinite {
        /// Body name (`<link>` or `<object>/<part>`).
        body: String,
        /// Simulated time (s).
        time: f64,
    },
    /// A body moved or was pushed beyond the configured sanity limits.
    #[error(
        "simulation blew up at t = {time:.4} s: {what} of `{body}` is {value:.3e}, limit {limit:.3e}"
    )]
    BlowUp {
        /// Body name.
        body: String,
        /// `speed (m/s)`, `angular speed (rad/s)` or `contact force (N)`.
        what: &'static str,
        /// Value found.
        value: f64,
        /// Configured limit.
        limit: f64,
        /// Simulated time (s).
        time: f64,
    },
    /// Stepping was refused because an earlier step failed.
    #[error("the simulation stopped at t = {time:.4} s: {cause}")]
    Stopped {
        /// Simulated time of the failure (s).
        time: f64,
        /// The first error's message.
        cause: String,
    },
}

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario `{path}`: {source}")]
    Io {
        /// Path given.
        path: std::path::PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Problems in the file, every one with its `file:line:col`.
    #[error("{diagnostics}")]
    Config {
        /// All problems found.
        diagnostics: Box<Diagnostics>,
    },
    /// The robot named by the scenario could not be loaded.
    #[error("scenario robot: {0}")]
    Robot(#[from] ModelError),
}
