//! [`Sim`]: the physics world with the robot, the scenario's objects and the
//! scripted operator, stepped by the control loop.

mod attach;
mod build;
mod fit;
mod hold_spring;
mod metrics;
mod operator;
mod query;
pub use query::ObjectJoint;
mod step;

use std::collections::HashMap;

use nalgebra::IsometryMatrix3;
use rapier3d::prelude::*;
use saen_model::{LinkId, Location, Robot};

use crate::SimConfig;
use crate::contacts::LinkContacts;
use crate::hooks::Hooks;
use crate::objects::ObjectState;
use crate::robot::{Actuation, RobotMultibody};
use crate::scenario::OperatorStep;

/// Index of a body in [`Sim::bodies`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BodyId(pub usize);

/// What a body belongs to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BodyKind {
    /// A robot link (the link whose frame is the body frame; links on fixed
    /// joints share their parent's body).
    Link(LinkId),
    /// A part of a scenario object (the object's name).
    Object(String),
    /// The fixed environment.
    Environment,
    /// The operator's pressing fingertip.
    Probe,
}

/// A body of the world.
#[derive(Debug, Clone)]
pub struct BodyInfo {
    /// `<link>` for robot links, `<object>/<part>` for objects, the body's
    /// name for the environment, `operator/probe<k>` for probes.
    pub name: String,
    /// What it belongs to.
    pub kind: BodyKind,
    pub(crate) handle: RigidBodyHandle,
}

/// An operator step waiting to fire.
#[derive(Debug, Clone)]
pub(crate) struct PendingStep {
    pub step: OperatorStep,
    /// Time at which it fires once its trigger has been met (s).
    pub fire_at: Option<f64>,
    pub done: bool,
}

/// A step of the scripted operator that was carried out: when, and which
/// step of [`Scenario::operator`](crate::Scenario::operator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatorDone {
    /// Simulated time at which it was carried out (s).
    pub t: f64,
    /// Index of the step in the scenario's operator script.
    pub step: usize,
}

/// The operator's pressing fingertip while it presses.
#[derive(Debug, Clone)]
pub(crate) struct Probe {
    pub body: RigidBodyHandle,
    pub id: BodyId,
    pub location: Location,
    pub force: f64,
    pub until: f64,
}

/// The embedded physics plant.
///
/// Build it with [`Sim::new`], give it commands with
/// [`Sim::set_commands`] (one per DOF: a position target for servo DOFs, an
/// effort for effort DOFs, see [`Sim::actuation`]), advance it with
/// [`Sim::step`] by one control period, and read joint states, contacts
/// and object poses back. Simulated time ([`Sim::time`]) is independent of
/// wall time: the simulator runs as fast as it can.
pub struct Sim {
    pub(crate) config: SimConfig,
    pub(crate) world: PhysicsWorld,
    pub(crate) hooks: Hooks,
    pub(crate) robot: Robot,
    pub(crate) plant: RobotMultibody,
    pub(crate) actuation: Vec<Actuation>,
    pub(crate) bodies: Vec<BodyInfo>,
    pub(crate) body_index: HashMap<RigidBodyHandle, BodyId>,
    pub(crate) objects: Vec<ObjectState>,
    pub(crate) operator: Vec<PendingStep>,
    /// Steps carried out, in order (each fires once: capacity = steps).
    pub(crate) operator_log: Vec<OperatorDone>,
    pub(crate) probes: Vec<Probe>,
    pub(crate) probe_count: usize,
    pub(crate) steps: u64,
    pub(crate) pending: f64,
    pub(crate) contacts: Vec<LinkContacts>,
    pub(crate) stopped: Option<(f64, String)>,
    pub(crate) metrics: Vec<(String, metrics::MetricState)>,
}

impl std::fmt::Debug for Sim {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Sim")
            .field("robot", &self.robot.name())
            .field("time", &self.time())
            .field("bodies", &self.bodies.len())
            .finish_non_exhaustive()
    }
}

impl Sim {
    pub(crate) fn register(
        &mut self,
        name: String,
        kind: BodyKind,
        handle: RigidBodyHandle,
    ) -> BodyId {
        let id = BodyId(self.bodies.len());
        self.bodies.push(BodyInfo { name, kind, handle });
        self.body_index.insert(handle, id);
        id
    }

    /// World pose of a robot link frame.
    pub(crate) fn link_world(&self, link: LinkId) -> Option<IsometryMatrix3<f64>> {
        let (body, in_body) = self.plant.link_body.get(link.index())?;
        let rb = self.world.bodies.get(*body)?;
        Some(crate::convert::pose_from(rb.position()) * in_body)
    }
}
