//! The runner: one control cycle at a time over any [`Plant`].
//!
//! Each cycle (the main loop of §4.4): read the joints and the latest touch
//! scan → evaluate the current State's events (first listed wins) → if one
//! fired, switch State now, starting the new Action's trajectories from the
//! actual state → compute every point's reference → solve eq. 12 → joint
//! controllers → command → let one period pass.

mod cycle;
pub(crate) mod point;
mod sense;
mod setup;
mod trace;

pub use setup::RunnerOptions;
pub use trace::{RunEnd, RunStats, TransitionRecord};

use nalgebra::Point3;
use saen_control::joint::{PiVelocity, ServoIntegrator};
use saen_control::{Controller, Report};
use saen_model::Kinematics;
use saen_touch::{LocationId, TouchReadouts};

use crate::plant::{Actuation, PlantError};
use crate::{ForceReading, LocationIx, StateId, Task};
use point::PointTrajectory;

/// Errors that stop a run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunError {
    /// The plant failed.
    #[error(transparent)]
    Plant(#[from] PlantError),
    /// Setting up the controllers for a State failed.
    #[error("state `{state}`: {message}")]
    Setup {
        /// The State.
        state: String,
        /// What went wrong.
        message: String,
    },
    /// The plant's DOF count or actuation does not match the task's robot.
    #[error("the plant does not fit the task: {reason}")]
    Mismatch {
        /// Why.
        reason: String,
    },
    /// The joint readings stayed unusable (NaN, wrong length) for too long.
    #[error("joint readings unusable for {cycles} cycles: {reason}")]
    Sensor {
        /// How many cycles in a row.
        cycles: u32,
        /// The last problem.
        reason: String,
    },
}

/// The controller set-up of one State.
struct StateCtl {
    controller: Controller,
    /// Task location of each control point, in controller order.
    points: Vec<LocationIx>,
    /// Task location of each force point, in controller force order.
    force_locs: Vec<LocationIx>,
    /// Measured force per force point this cycle (NaN: no data).
    force_in: Vec<f64>,
}

/// What one call of [`Runner::step`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CycleOutcome {
    /// The task goes on.
    Running,
    /// The task entered a terminal State in this cycle, or had already.
    Finished,
}

/// Runs a [`Task`] one control cycle at a time.
pub struct Runner {
    task: Task,
    states: Vec<StateCtl>,
    kin: Kinematics,
    readouts: Option<TouchReadouts>,
    touch_ids: Vec<Option<LocationId>>,
    last_scan: Option<u64>,
    forces: Vec<ForceReading>,
    positions: Vec<Point3<f64>>,
    q: Vec<f64>,
    qdot: Vec<f64>,
    servo: ServoIntegrator,
    pi: PiVelocity,
    pos_cmd: Vec<f64>,
    eff_cmd: Vec<f64>,
    cmd: Vec<f64>,
    actuation: Vec<Actuation>,
    current: StateId,
    entered_at: f64,
    trajectories: Vec<PointTrajectory>,
    pending_signals: Vec<String>,
    signals: Vec<String>,
    trace: Vec<TransitionRecord>,
    stats: RunStats,
    finished: bool,
    started: bool,
    bad_readings: u32,
    max_bad_readings: u32,
    now: f64,
}

impl std::fmt::Debug for Runner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Runner")
            .field("task", &self.task.name)
            .field("state", &self.task.state(self.current).name)
            .field("time", &self.now)
            .finish_non_exhaustive()
    }
}

impl Runner {
    /// The task.
    pub fn task(&self) -> &Task {
        &self.task
    }

    /// Gives the task back.
    pub fn into_task(self) -> Task {
        self.task
    }

    /// The current State.
    pub fn current(&self) -> StateId {
        self.current
    }

    /// Plant time of the last cycle (s).
    pub fn time(&self) -> f64 {
        self.now
    }

    /// Seconds since the current State was entered.
    pub fn time_in_state(&self) -> f64 {
        self.now - self.entered_at
    }

    /// Sends a named signal; `Signal` events see it in the next cycle.
    pub fn send_signal(&mut self, name: &str) {
        self.pending_signals.push(name.to_string());
    }

    /// Every State switch so far, the start first.
    pub fn trace(&self) -> &[TransitionRecord] {
        &self.trace
    }

    /// Totals so far.
    pub fn stats(&self) -> &RunStats {
        &self.stats
    }

    /// The controller report of the last cycle (θ̇, E, shares, rank).
    pub fn report(&self) -> &Report {
        self.states[self.current.index()].controller.report()
    }

    /// The control points' task locations in the current State, in report order.
    pub fn report_points(&self) -> &[LocationIx] {
        &self.states[self.current.index()].points
    }

    /// Force at every task location this cycle.
    pub fn forces(&self) -> &[ForceReading] {
        &self.forces
    }

    /// Position of every task location this cycle (base frame, m).
    pub fn positions(&self) -> &[Point3<f64>] {
        &self.positions
    }

    /// Joint positions read this cycle (DOF order).
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Joint velocities read this cycle (DOF order).
    pub fn qdot(&self) -> &[f64] {
        &self.qdot
    }

    /// The command sent this cycle (DOF order; positions or efforts).
    pub fn command(&self) -> &[f64] {
        &self.cmd
    }

    /// Whether a terminal State has been entered.
    pub fn is_finished(&self) -> bool {
        self.finished
    }
}
