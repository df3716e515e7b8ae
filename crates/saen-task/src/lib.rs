//! # saen-task: the State Action Event Network (SAEN)
//!
//! The task description system of the seed paper (§4). A task is a network
//! of [`State`]s; each State holds an [`Action`] — control points on named
//! hand locations with position, velocity or force references — and an
//! [`EventList`]; when an [`Event`] fires, the task switches to that event's
//! destination State, and the new Action starts from the *actual* state of
//! the hand.
//!
//! This crate owns the task-level vocabulary and its semantics: reference
//! trajectories ([`trajectory`]: cubic positions, SO(3) orientations, force
//! ramps), the seed's events (`ReachedToForce`, `ReachedToPosition`,
//! `TimeUp`, `DistanceWatch`, `WatchIntegratedError`) and saen's additions
//! (`All`, `ForceBelow`, `Signal`), the [`Event`] trait through which users
//! add their own, and two ways to write a task with the same result: the
//! Rust [`TaskBuilder`] and TOML task files.
//!
//! It does not solve for joint velocities (that is `saen-control`), read
//! taxels (`saen-touch`) or simulate anything (`saen-sim`).

#![warn(missing_docs)]

pub mod action;
mod builder;
mod error;
pub mod event;
pub mod file;
pub mod graph;
mod location;
pub mod plant;
pub mod point_reader;
pub mod request;
pub mod runner;
mod state;
mod task;
pub mod trajectory;

pub use action::{Action, ActionPoint, Gain, OrientationGoal, PointReference, PositionGoal};
pub use builder::TaskBuilder;
pub use error::TaskError;
pub use event::{
    All, DistanceWatch, Event, EventContext, ForceBelow, ForceReading, ForceThreshold, Held,
    PositionTarget, ReachedToForce, ReachedToPosition, Signal, TimeUp, WatchIntegratedError,
};
pub use location::{LocationIx, LocationTable, TaskLocation};
pub use state::{EventList, State, StateId, Transition};
pub use task::{Task, TaskSettings};
