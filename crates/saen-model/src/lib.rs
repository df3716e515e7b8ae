//! # saen-model: the robot as a kinematic tree, and its hand surface
//!
//! This crate is the bottom layer of saen. It knows what the robot *is*: a
//! tree of links and joints that may branch at any link (a hand on an arm,
//! two arms on one base, §3.1 of the seed paper), joint kinds and limits,
//! and **coupled joints** (`q = ratio · q_leader + offset`, the seed's finger
//! tip joint) which are not degrees of freedom. It loads that tree from URDF
//! ([`urdf::model_from_urdf_str`], [`Robot::load`]), reports every problem in
//! a bad file with its line, and ships the seed's robots by name
//! ([`shipped`]).
//!
//! On top of the tree sits the **hand description** ([`hand`]): named
//! locations on the hand surface — `index.distal.front`, `thumb.tip`,
//! `palm.center` — each a link, a point and an outward normal. These are the
//! control points and touch readouts the rest of saen talks about. The hand
//! description also carries the touch sensor's taxel layout
//! ([`hand::TaxelLayout`]): compact patch descriptions expanded into every
//! taxel's link, position, normal and area.
//!
//! [`Kinematics`] computes forward kinematics of every link and the 6×n
//! Jacobian of any point on any link (eq. 1: linear rows first, then
//! angular, base frame, one column per DOF with couplings folded in), into
//! preallocated storage, in f64.
//!
//! What this crate is not: it has no notion of references, control, touch
//! pressure or physics. Those live in `saen-control`, `saen-touch` and
//! `saen-sim`, which depend on it. It also hosts [`config`], the small
//! TOML-reading layer all of saen's configuration files share (every problem
//! at once, `file:line:col`, "did you mean").
//!
//! ```
//! use std::sync::Arc;
//! use saen_model::{Kinematics, Robot};
//!
//! let robot = Robot::load("left-hand-arm").unwrap();
//! assert_eq!(robot.model.dof(), 22);
//! let mut kin = Kinematics::new(Arc::clone(&robot.model));
//! kin.update(&vec![0.0; 22]).unwrap();
//! let tip = robot.location("index.tip").unwrap().body_point();
//! let jac = kin.point_jacobian(&tip).unwrap(); // 6 x 22, base frame
//! assert_eq!(jac.ncols(), 22);
//! ```

#![warn(missing_docs)]

mod error;
pub mod hand;
pub mod kinematics;
mod robot;
pub mod shipped;
mod tree;
pub mod urdf;
pub mod workload;

pub use error::{Element, KinematicsError, ModelError, Problem};
pub use hand::{HandDescription, Location};
pub use kinematics::facing::{Facing, FacingMeasure, FacingPosture};
pub use kinematics::{BodyPoint, Kinematics};
pub use robot::{Robot, RobotOrigin};
pub use tree::{
    ChainEntry, Coupling, Geometry, Inertial, Joint, JointId, JointKind, JointSpec, Limits, Link,
    LinkId, LinkSpec, MimicSpec, Model, Shape,
};
