//! The robot as a rapier multibody: construction ([`build`]), actuators
//! ([`actuators`]) and the joint state read back in saen's DOF order.
//!
//! Every link with a movable parent joint is one rapier body, joined to its
//! parent's body by a reduced-coordinate multibody joint whose frame is the
//! URDF joint frame turned so that the joint axis is rapier's local x (the
//! only free axis of a rapier revolute or prismatic joint). Links on fixed
//! joints are merged into their parent's body. The root link is a fixed body
//! at the robot's base pose in the world. With
//! [`SimConfig::multibody_per_chain`](crate::SimConfig::multibody_per_chain)
//! each chain hanging from a branching body is a multibody of its own
//! ([`mounts`]).

pub(crate) mod actuators;
pub(crate) mod build;
pub(crate) mod mounts;
mod posture;

pub use mounts::AttachmentError;

use nalgebra::{IsometryMatrix3, Vector3};
use rapier3d::prelude::*;
use saen_model::{JointId, LinkId, Model};
use std::sync::Arc;

/// How a DOF is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Actuation {
    /// An RC-servo-like position loop: the command is a joint angle (rad) or
    /// position (m).
    Servo,
    /// A torque (N·m) or force (N) source: the command is the effort, as the
    /// seed's arm took it from its PI velocity loop.
    Effort,
}

/// One actuated joint as built in rapier.
#[derive(Debug, Clone)]
pub(crate) struct DofSlot {
    pub joint: JointId,
    pub name: String,
    /// Body of the child link (a multibody link).
    pub body: RigidBodyHandle,
    /// Body of the parent link.
    pub parent_body: RigidBodyHandle,
    /// Index of rapier's free axis in the joint's spatial coordinates
    /// (`AngX` = 3 for revolute joints, `LinX` = 0 for prismatic ones).
    pub coord: usize,
    pub rotational: bool,
    /// Joint axis in the child body frame (unit).
    pub axis_in_child: Vector3<f64>,
    pub actuation: Actuation,
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub speed: f64,
    /// Servo gains (N·m/rad, N·m·s/rad), zero for effort DOFs.
    pub stiffness: f64,
    pub damping: f64,
    /// Last command (target position or effort).
    pub command: f64,
    /// Servo set point after slew limiting.
    pub setpoint: f64,
}

/// A coupled (mimic) joint and its rapier body, for reading its angle.
#[derive(Debug, Clone)]
pub(crate) struct CoupledSlot {
    pub joint: JointId,
    pub body: RigidBodyHandle,
    pub coord: usize,
    pub leader_dof: usize,
    pub ratio: f64,
    pub offset: f64,
}

/// The robot inside the physics world.
#[derive(Debug, Clone)]
pub(crate) struct RobotMultibody {
    pub model: Arc<Model>,
    /// World pose of the base (root link) frame.
    pub base: IsometryMatrix3<f64>,
    /// Per link: its body and the link frame in the body frame.
    pub link_body: Vec<(RigidBodyHandle, IsometryMatrix3<f64>)>,
    /// All robot bodies, root first, in link order.
    pub bodies: Vec<RigidBodyHandle>,
    /// The mounts of the chains that are multibodies of their own, parents
    /// before children.
    pub mounts: Vec<mounts::Mount>,
    /// Per robot collider, the link it belongs to (construction order).
    pub colliders: Vec<(ColliderHandle, LinkId)>,
    pub dofs: Vec<DofSlot>,
    pub coupled: Vec<CoupledSlot>,
    /// Joint positions and velocities in DOF order (refreshed after each step).
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
}

/// Reads a multibody joint coordinate and velocity of the link whose body is `body`.
pub(crate) fn joint_state(
    multibodies: &MultibodyJointSet,
    body: RigidBodyHandle,
    coord: usize,
) -> Option<(f64, f64)> {
    let id = multibodies.rigid_body_link(body)?;
    let mb = multibodies.get_multibody(id.multibody)?;
    let link = mb.link(id.id)?;
    let q = link.joint().coords()[coord];
    let qd = mb.joint_velocity(link).get(0).copied().unwrap_or(0.0);
    Some((f64::from(q), f64::from(qd)))
}

impl RobotMultibody {
    /// Refreshes `q` and `qd` from the multibody.
    pub fn read_state(&mut self, multibodies: &MultibodyJointSet) {
        for (i, d) in self.dofs.iter().enumerate() {
            if let Some((q, qd)) = joint_state(multibodies, d.body, d.coord) {
                self.q[i] = q;
                self.qd[i] = qd;
            }
        }
    }

    /// Position of every model joint (coupled ones as simulated, fixed ones 0),
    /// in joint order.
    pub fn all_joint_positions(&self, multibodies: &MultibodyJointSet) -> Vec<f64> {
        let mut out = vec![0.0; self.model.joints().len()];
        for (d, q) in self.dofs.iter().zip(&self.q) {
            out[d.joint.index()] = *q;
        }
        for c in &self.coupled {
            if let Some((q, _)) = joint_state(multibodies, c.body, c.coord) {
                out[c.joint.index()] = q;
            }
        }
        out
    }

    /// Largest |q_follower − (ratio·q_leader + offset)| over the coupled joints (rad or m).
    pub fn coupling_error(&self, multibodies: &MultibodyJointSet) -> f64 {
        self.coupled
            .iter()
            .filter_map(|c| {
                let (q, _) = joint_state(multibodies, c.body, c.coord)?;
                Some((q - (c.ratio * self.q[c.leader_dof] + c.offset)).abs())
            })
            .fold(0.0, f64::max)
    }
}
