//! # saen-control: many points on the hand, one joint velocity vector
//!
//! This crate is the controller of the seed paper (§3.2–3.3, eq. 1–12). The
//! user picks **control points** anywhere on the hand — a named location
//! such as `index.distal.front` or any point on a link — and gives each one
//! reference: a velocity (eq. 2), a position and orientation (eq. 3–6) or a
//! normal force (eq. 7–8). Every cycle the [`Controller`] turns each
//! reference into a velocity reference `v_r`, stacks them with the points'
//! Jacobians and solves eq. 12, `θ̇ = (JᵀCᵀCJ)⁺ JᵀCᵀC V_r`, *exactly* — the
//! minimum-norm least-squares solution, valid whether the points
//! over-constrain the hand, leave it redundant or meet a singularity — then
//! keeps the command within joint limits and reports the integrated error
//! `E` of eq. 11, each point's share of it and the rank, so the operator
//! sees which references conflict.
//!
//! The solve ([`lsq`]) never forms `JᵀCᵀCJ`: a row-block QR that follows the
//! kinematic tree (a fingertip touches its finger's and the arm's columns
//! only) gives a small triangle, certified full-rank in one pass or else
//! handled by a complete orthogonal decomposition. Joints that move no
//! control point get exactly zero velocity. The cycle allocates nothing
//! after set-up.
//!
//! Below the solve sit the [`joint`] controllers that turn `θ̇_r` into what
//! actuators take: a PI velocity loop producing effort (the seed's arm) or a
//! servo integrator producing position commands (its RC servos).
//!
//! `saen solve`'s requests are read in saen-task (`saen_task::request`), by the same
//! control-point reader as task files; this crate only solves them.
//!
//! What this crate is not: it knows nothing of touch sensing (a
//! [`ForceReadout`] hands it measured forces), of tasks and events (the SAEN
//! runner sequences controller set-ups) or of physics (a plant applies the
//! commands).

#![warn(missing_docs)]

pub mod baseline;
mod config;
mod controller;
mod cycle;
mod error;
mod force;
pub mod joint;
pub mod limits;
pub mod lsq;
mod point;
mod reduce;
pub mod reference;
mod report;
pub mod rotation;
pub mod stability;
#[cfg(feature = "stages")]
pub mod stages;
#[cfg(feature = "test-support")]
pub mod test_support;
pub mod workload;

pub use config::ControlConfig;
pub use controller::Controller;
pub use error::ControlError;
pub use force::{ForceReadout, NoForces};
pub use lsq::{Method, Solver};
pub use point::{ControlPoint, Gain6, MAX_WEIGHT, Reference, Site};
pub use report::{Conflict, IntegratedError, PointError, Report};
