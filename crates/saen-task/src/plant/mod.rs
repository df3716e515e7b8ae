//! The [`Plant`] interface: what the runner needs from a hand, simulated or
//! real — joint positions and velocities in, joint commands out, touch scans
//! in, and a clock.

mod ideal;

pub use ideal::{IdealPlant, TouchScript};

use saen_touch::Scan;

/// How a DOF takes its command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Actuation {
    /// A position servo with its own loop (rad or m): the seed's RC servos.
    Position,
    /// An effort (N·m or N): the seed's arm, under a PI velocity loop.
    Effort,
}

/// A plant failure. The runner stops on any of them and reports it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlantError {
    /// The plant refused a command (wrong length, non-finite value …).
    #[error("the plant refused the command: {reason}")]
    Command {
        /// Why.
        reason: String,
    },
    /// The plant failed while advancing (a simulation blew up, a driver lost
    /// its device …); it will not run again.
    #[error("the plant stopped: {reason}")]
    Stopped {
        /// Why.
        reason: String,
    },
}

/// A hand the runner can drive. One control cycle is: [`read`](Self::read)
/// → [`touch`](Self::touch) → [`command`](Self::command) →
/// [`advance`](Self::advance) by one control period.
pub trait Plant {
    /// How each DOF takes its command (DOF order of the robot model).
    fn actuation(&self) -> &[Actuation];

    /// The plant's time (s): simulated time for a simulator, time since start
    /// for hardware.
    fn time(&self) -> f64;

    /// Fills the measured joint positions and velocities (DOF order).
    fn read(&mut self, q: &mut [f64], qdot: &mut [f64]) -> Result<(), PlantError>;

    /// The latest complete touch scan and its age, if the hand has a touch
    /// sensor and has scanned at least once. `None` also when the source's
    /// latest scan is too old to use (a real skin that stopped sending): the
    /// runner then reads "no data" at every location.
    fn touch(&mut self) -> Option<Scan<'_>>;

    /// Sends one command per DOF: a position for [`Actuation::Position`]
    /// DOFs, an effort for [`Actuation::Effort`] ones. Commands are finite.
    fn command(&mut self, command: &[f64]) -> Result<(), PlantError>;

    /// Lets `dt` seconds pass (a simulator steps; hardware waits for the
    /// next period).
    fn advance(&mut self, dt: f64) -> Result<(), PlantError>;

    /// Tells the plant that the task entered a State (a simulator's scripted
    /// operator may act on it). Default: nothing.
    fn state_entered(&mut self, _state: &str) {}
}
