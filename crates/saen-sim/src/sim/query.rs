//! Reading the simulator: joint states, poses, contacts, objects.

use nalgebra::{IsometryMatrix3, Translation3, Vector3};
use saen_config::did_you_mean;
use saen_model::{LinkId, Location};

use super::{BodyId, BodyInfo, Sim};
use crate::contacts::{self, LinkContacts};
use crate::convert::{pose_from, rot_from};
use crate::objects::PaperState;
use crate::robot::{Actuation, AttachmentError};
use crate::{SimConfig, SimError};

/// A jointed object's joint and its angle.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectJoint {
    /// `<object>/<joint>`, e.g. `scissors/pivot`.
    pub name: String,
    /// Angle (rad); for scissors, the opening angle between the halves.
    pub angle: f64,
}

impl Sim {
    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.config.physics_dt
    }

    /// The configuration in use.
    pub fn config(&self) -> &SimConfig {
        &self.config
    }

    /// The robot.
    pub fn robot(&self) -> &saen_model::Robot {
        &self.robot
    }

    /// Number of DOFs.
    pub fn dof(&self) -> usize {
        self.plant.dofs.len()
    }

    /// How each DOF is driven, in DOF order.
    pub fn actuation(&self) -> &[Actuation] {
        &self.actuation
    }

    /// Joint positions in DOF order (rad or m), after the last step.
    pub fn joint_positions(&self) -> &[f64] {
        &self.plant.q
    }

    /// Joint velocities in DOF order (rad/s or m/s), after the last step.
    pub fn joint_velocities(&self) -> &[f64] {
        &self.plant.qd
    }

    /// Positions of all model joints in joint order, coupled joints as
    /// simulated (fixed joints 0).
    pub fn all_joint_positions(&self) -> Vec<f64> {
        self.plant.all_joint_positions(&self.world.multibody_joints)
    }

    /// Largest deviation of a coupled joint from `ratio · q_leader + offset` (rad or m).
    pub fn coupling_error(&self) -> f64 {
        self.plant.coupling_error(&self.world.multibody_joints)
    }

    /// How far the welded chains (see
    /// [`SimConfig::multibody_per_chain`](crate::SimConfig::multibody_per_chain))
    /// are from their palms now: zero when there are none.
    pub fn attachment_error(&self) -> AttachmentError {
        self.plant.attachment_error(&self.world.bodies)
    }

    /// The current servo set points (DOF order; efforts for effort DOFs).
    pub fn commands(&self) -> Vec<f64> {
        self.plant.dofs.iter().map(|d| d.command).collect()
    }

    /// World pose of the robot's base frame.
    pub fn base_pose(&self) -> IsometryMatrix3<f64> {
        self.plant.base
    }

    /// World pose of a link frame.
    pub fn link_pose(&self, link: LinkId) -> Option<IsometryMatrix3<f64>> {
        self.link_world(link)
    }

    /// A hand location by name.
    pub fn location(&self, name: &str) -> Result<&Location, SimError> {
        self.robot
            .hand
            .location(name)
            .ok_or_else(|| SimError::Unknown {
                kind: "location",
                name: name.to_string(),
                suggestion: self.robot.hand.suggest(name).map(str::to_string),
            })
    }

    /// World pose of a location frame: the link's axes, origin at the location point.
    pub fn location_pose(&self, name: &str) -> Result<IsometryMatrix3<f64>, SimError> {
        let loc = self.location(name)?;
        let link = self.link_world(loc.link).ok_or_else(|| SimError::Unknown {
            kind: "link",
            name: name.to_string(),
            suggestion: None,
        })?;
        Ok(link
            * IsometryMatrix3::from_parts(Translation3::from(loc.point.coords), Default::default()))
    }

    /// Contacts per link (indexed by `LinkId::index`), from the last physics step.
    pub fn link_contacts(&self) -> &[LinkContacts] {
        &self.contacts
    }

    /// Contacts on one link.
    pub fn contacts_on(&self, link: LinkId) -> Option<&LinkContacts> {
        self.contacts.get(link.index())
    }

    /// All bodies of the world: robot links first, then the environment,
    /// objects and probes in the order they were made.
    pub fn bodies(&self) -> &[BodyInfo] {
        &self.bodies
    }

    /// A body by name (`index_distal`, `scissors/blade_a`, `table`).
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.bodies.iter().position(|b| b.name == name).map(BodyId)
    }

    /// World pose of a body frame (`None` for a removed body).
    pub fn body_pose(&self, id: BodyId) -> Option<IsometryMatrix3<f64>> {
        let info = self.bodies.get(id.0)?;
        let rb = self.world.bodies.get(info.handle)?;
        rb.is_enabled().then(|| pose_from(rb.position()))
    }

    /// Mass of a body (kg; 0 for fixed bodies).
    pub fn body_mass(&self, id: BodyId) -> Option<f64> {
        let info = self.bodies.get(id.0)?;
        let rb = self.world.bodies.get(info.handle)?;
        Some(f64::from(rb.mass()))
    }

    /// Linear velocity of a body's centre of mass (m/s, world).
    pub fn body_velocity(&self, id: BodyId) -> Option<Vector3<f64>> {
        let info = self.bodies.get(id.0)?;
        let rb = self.world.bodies.get(info.handle)?;
        Some(crate::convert::vec_from(rb.linvel()))
    }

    /// Every present object body with its world pose, in body order.
    pub fn object_poses(&self) -> Vec<(&str, IsometryMatrix3<f64>)> {
        self.objects
            .iter()
            .filter(|o| o.present)
            .flat_map(|o| o.bodies.iter())
            .filter_map(|(id, _, _)| {
                Some((self.bodies.get(id.0)?.name.as_str(), self.body_pose(*id)?))
            })
            .collect()
    }

    /// Joints of jointed objects (`scissors/pivot`) with their angles.
    pub fn object_joints(&self) -> Vec<ObjectJoint> {
        self.objects
            .iter()
            .filter_map(|o| {
                let p = o.pivot.as_ref()?;
                Some(ObjectJoint {
                    name: p.name.clone(),
                    angle: self.pivot_angle(p)?,
                })
            })
            .collect()
    }

    pub(crate) fn pivot_angle(&self, p: &crate::objects::PivotState) -> Option<f64> {
        let a = self.world.bodies.get(p.a)?;
        let b = self.world.bodies.get(p.b)?;
        let rel = rot_from(*b.rotation()).inverse() * rot_from(*a.rotation());
        let m = rel.matrix();
        Some(m[(1, 0)].atan2(m[(0, 0)]))
    }

    /// The cut record of a paper object.
    pub fn paper(&self, object: &str) -> Option<&PaperState> {
        self.objects
            .iter()
            .find(|o| o.spec.name == object)
            .and_then(|o| o.paper.as_ref())
    }

    /// Index of an object by name.
    pub(crate) fn object_index(&self, name: &str) -> Result<usize, SimError> {
        self.objects
            .iter()
            .position(|o| o.spec.name == name)
            .ok_or_else(|| SimError::Unknown {
                kind: "object",
                name: name.to_string(),
                suggestion: did_you_mean(name, self.objects.iter().map(|o| o.spec.name.as_str()))
                    .map(str::to_string),
            })
    }

    /// Re-reads joint states and contacts after physics steps.
    pub(crate) fn refresh(&mut self) {
        self.plant.read_state(&self.world.multibody_joints);
        let mut out = std::mem::take(&mut self.contacts);
        let link_pose = |l: LinkId| self.link_world(l);
        let body_of = |c: rapier3d::prelude::ColliderHandle| {
            self.world
                .colliders
                .get(c)
                .and_then(|co| co.parent())
                .and_then(|h| self.body_index.get(&h).copied())
                .unwrap_or(BodyId(usize::MAX))
        };
        contacts::collect(
            &self.world,
            &self.plant.colliders,
            &link_pose,
            &body_of,
            self.config.physics_dt,
            &mut out,
        );
        self.contacts = out;
    }
}
