//! # saen-sim: the embedded physics plant
//!
//! The seed ran on real hands; saen runs the same tasks on this simulator,
//! which needs nothing beyond cargo. It is the *plant*: joint commands go
//! in, joint positions and velocities, contacts and object poses come out.
//! A real hand's driver will implement the same `Plant` interface later
//! (the trait lives in `saen-task`); this crate has no knowledge of States,
//! Actions or the controller.
//!
//! What it does:
//!
//! * **The robot as rapier3d multibodies** ([`Sim::new`]) built from a
//!   `saen_model::Robot` rooted at a fixed base: one reduced-coordinate
//!   multibody per kinematic chain (the arm with the palm; each finger, the
//!   thumb and a palm-joint sub-tree on a mount welded to the palm by a
//!   fixed impulse joint, see [`SimConfig::multibody_per_chain`]), collision
//!   shapes from the model, gravity on, self-collision between fingers on (a
//!   link never collides with its two nearest ancestors that have shapes).
//!   Coupled joints (URDF `mimic`) are held by rapier's multibody DOF
//!   coupling, an equality constraint solved with the joints.
//! * **Actuators as the seed had them** ([`Actuation`]): finger joints are
//!   RC-servo-like position loops (stiffness from the URDF effort and a
//!   saturation angle, damping from the joint's inertia, torque limit = URDF
//!   effort, slewed at the URDF speed), integrated implicitly as joint
//!   springs; arm joints take efforts (the PI velocity loop that computes
//!   them belongs to the controller) and carry a reflected rotor inertia.
//! * **Stepping** ([`Sim::step`]): one control period as physics steps of
//!   [`SimConfig::physics_dt`] (5 ms by default, 4 substeps); simulated time
//!   is separate from wall time. A non-finite body or a blow-up ends the run
//!   with a [`SimError`].
//! * **Soft skin and contacts** ([`Sim::link_contacts`]): stiffened contact
//!   springs (a 10 N press sinks ~0.1 mm), friction per material, and per
//!   link the contact points, outward normals and normal forces in the link
//!   frame, from the solver's impulses: what `saen-touch` turns into taxels.
//!   [`SimPlant::hand_contacts`] lists them in the robot's base frame with
//!   whether covered skin sensed each ([`HandContact`]), and
//!   [`SimPlant::contact_tally`] counts per link how often the hand was
//!   touched on bare skin — what run records and the run summary show.
//! * **Scenarios** ([`scenario`]): the environment, objects (boxes, spheres,
//!   capsules, cylinders, compounds, scissors on a pivot, paper that records
//!   cuts, soft sponges), initial poses, and a scripted operator (place,
//!   press, remove; at a time or on entering a SAEN state), from TOML.
//! * **Sweeps** ([`sweep`]): variants of a scenario drawn from its
//!   `[sweep]` ranges, run in parallel and judged by its `[[outcomes]]`
//!   ([`sweep::run_variant`] is the one per-variant function).
//!
//! What it is not: no controller, no touch model (taxels, spread, scan
//! period), no run records. Frames: the world frame is z up; every pose and
//! vector says its frame. Units are SI. saen's API is nalgebra f64; rapier's
//! glam f32 types stay inside this crate (module `convert`).
//!
//! ```
//! use saen_model::Robot;
//! use saen_sim::{Scenario, Sim, SimConfig};
//!
//! let robot = Robot::load("right-hand").unwrap();
//! let mut sim = Sim::new(&robot, &Scenario::robot_only("right-hand"), SimConfig::default()).unwrap();
//! let mut q = sim.joint_positions().to_vec();
//! q[5] = 0.5; // a finger joint: a servo target (rad)
//! sim.set_commands(&q).unwrap();
//! for _ in 0..100 {
//!     sim.step(0.005).unwrap(); // one 5 ms control period
//! }
//! assert!((sim.joint_positions()[5] - 0.5).abs() < 0.05);
//! assert!((sim.time() - 0.5).abs() < 1e-9);
//! ```

#![warn(missing_docs)]

mod config;
mod contacts;
mod convert;
mod error;
mod hand_contacts;
mod hooks;
mod metric_changes;
pub mod objects;
mod robot;
pub mod scenario;
mod shapes;
mod sim;
mod sim_plant;
pub mod sweep;

pub use config::{ContactConfig, ServoConfig, SimConfig};
pub use contacts::{ContactPoint, LinkContacts};
pub use error::{ScenarioError, SimError};
pub use hand_contacts::{ContactTally, HandContact, LinkTally, MAX_HAND_CONTACTS, contact_summary};
pub use metric_changes::MetricChanges;
pub use robot::{Actuation, AttachmentError};
pub use scenario::{PhysicsSpec, Scenario};
pub use sim::{BodyId, BodyInfo, BodyKind, ObjectJoint, OperatorDone, Sim};
pub use sim_plant::SimPlant;
