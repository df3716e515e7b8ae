//! # saen-session: one run of a task on a plant
//!
//! A *session* is what `saen run` does between loading the files and printing the summary:
//! the cycle loop that calls [`Runner::step`] on any [`Plant`] — the embedded simulator, the
//! ideal plant, a Dynamixel bus — until a stop condition holds (the time limit, a terminal
//! State, Ctrl-C, an error), optionally paced to wall-clock time, and with [`Observer`]s that
//! watch every cycle: the run record ([`Recording`]), the progress line ([`Progress`]), and
//! whatever a caller adds (a live stream, the simulator's task metrics).
//!
//! ```no_run
//! # fn demo(task: saen_task::Task, plant: &mut saen_task::plant::IdealPlant) -> Result<(), Box<dyn std::error::Error>> {
//! use saen_session::{Observer, SessionOptions, run_session};
//! use saen_task::runner::{Runner, RunnerOptions};
//! let mut runner = Runner::new(task, plant, &RunnerOptions::default())?;
//! let options = SessionOptions { until: 2.0, ..SessionOptions::default() };
//! let end = run_session(&mut runner, plant, &options, &mut [])?;
//! println!("{}", saen_session::summary::text(&runner, &end, &[], "", "simulated"));
//! # Ok(()) }
//! ```
//!
//! ## What it is not
//!
//! It loads no files, builds no plant and parses no arguments (the CLI does), and it holds no
//! hardware knowledge: a plant that paces itself (hardware waits for its period in
//! [`Plant::advance`]) runs with [`Pacing::AsFastAsPossible`]. Errors of the plant end the
//! session as a *failure* in [`SessionEnd`], not as an `Err`: the observers are finished either
//! way, so a record is readable after a lost bus.

#![warn(missing_docs)]

mod cpu;
mod observer;
mod progress;
mod record;
mod session;
mod stop;
pub mod summary;

pub use observer::{CycleView, Observer, ObserverError};
pub use progress::{Progress, Watched};
pub use record::Recording;
pub use session::{Pacing, SessionEnd, SessionError, SessionOptions, run_session};
pub use stop::StopFlag;

#[doc(no_inline)]
pub use saen_task::plant::Plant;
#[doc(no_inline)]
pub use saen_task::runner::Runner;
