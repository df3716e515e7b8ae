//! One multibody per kinematic chain: the robot is cut at its branching
//! bodies (its root and each hand's palm), and every chain hanging there
//! (a finger, the thumb, a palm-joint sub-tree, one arm of a dual-arm robot)
//! becomes its own multibody rooted at a *mount* body.
//!
//! Why: rapier's reduced-coordinate multibody rebuilds and factors its
//! joint-space mass matrix every substep and solves with it once per
//! constraint row, at a cost that grows with the square (and more) of its
//! DOF count. A 26-DOF hand and arm costs about twice a 6-DOF arm and five
//! 10-DOF chains (4 joints on a 6-DOF free root), see `docs/sim.md`.
//!
//! A mount is a body without shapes whose frame is the chain's first joint frame (as
//! given by the URDF, before the axis alignment). On a fixed body (the root)
//! the mount is itself fixed at that pose and the cut is exact. On a moving
//! body (a palm at the end of an arm) the mount is a dynamic body carrying a
//! share of the palm's mass properties ([`MOUNT_SHARE`], so that the welded
//! assembly keeps the palm's mass, centre of mass and inertia), welded to the
//! palm by a fixed impulse joint (softened to [`WELD_FREQUENCY`]). The
//! chain's multibody then has a free 6-DOF root; the weld's residual error
//! is measured by
//! [`RobotMultibody::attachment_error`](super::RobotMultibody::attachment_error).

use nalgebra::IsometryMatrix3;
use rapier3d::prelude::*;
use saen_model::{JointKind, Robot};

use super::RobotMultibody;
use crate::convert::{pose_from, pose_to};

/// Share of a moving body's mass properties given to the mounts welded to
/// it (split evenly among them). A light mount makes the weld converge
/// poorly: the first joint's servo torque reacts on it, and its rotation
/// about that joint's axis is held only by the weld. Half of a palm gives
/// each of five mounts ~0.13 kg.
pub(crate) const MOUNT_SHARE: f64 = 0.5;

/// Natural frequency of the welds' constraint softness (Hz, critically
/// damped). rapier's joint default (1 MHz) is rigid at any substep; with a
/// rigid weld, two fingers pushing on each other close a loop palm – finger –
/// contact – finger – palm that the one-sweep solver at 0.25 ms substeps
/// (1 ms step, 4 substeps) drove unstable. At 2 kHz the weld still corrects
/// 89 % of its error per 1.25 ms substep (and is stable in every setting
/// swept, `docs/sim.md`); its static give is below 1 µm per 10 N.
pub(crate) const WELD_FREQUENCY: f64 = 2000.0;

/// A chain's mount.
#[derive(Debug, Clone)]
pub(crate) struct Mount {
    /// The mount body, root of the chain's multibody.
    pub body: RigidBodyHandle,
    /// The robot body it sits on (the root or a palm).
    pub parent: RigidBodyHandle,
    /// Mount frame in the parent body's frame (the chain's first joint frame).
    pub in_parent: IsometryMatrix3<f64>,
    /// Whether the parent moves: the mount is then dynamic and welded.
    pub dynamic: bool,
    /// The weld, once [`RobotMultibody::release_mounts`] has made it.
    pub weld: Option<ImpulseJointHandle>,
}

/// Where to cut: per model joint (joint order), the index of the body its
/// chain is mounted on, or `None` if it stays in its parent's multibody.
///
/// A movable joint is cut when its parent body is the root or a palm's body
/// and that body has two or more movable child joints.
pub(crate) fn cut_joints(robot: &Robot, body_of_link: &[usize]) -> Vec<Option<usize>> {
    let model = &robot.model;
    let palm_bodies: Vec<usize> = robot
        .hand
        .hands
        .iter()
        .map(|h| body_of_link[h.palm.link.index()])
        .collect();
    let movable = |j: &saen_model::Joint| j.kind != JointKind::Fixed;
    let mut children = vec![0usize; body_of_link.len()];
    for j in model.joints().iter().filter(|j| movable(j)) {
        if let Some(c) = children.get_mut(body_of_link[j.parent.index()]) {
            *c += 1;
        }
    }
    model
        .joints()
        .iter()
        .map(|j| {
            let b = body_of_link[j.parent.index()];
            let branching = children.get(b).is_some_and(|&c| c >= 2);
            (movable(j) && branching && (b == 0 || palm_bodies.contains(&b))).then_some(b)
        })
        .collect()
}

/// Splits the moving bodies' mass properties with their mounts: a body
/// carrying `n` dynamic mounts keeps `1 − MOUNT_SHARE` of its mass
/// properties (same centre of mass, inertia scaled), each mount gets
/// `MOUNT_SHARE / n` of them in its own frame, so that the welded assembly has
/// exactly the body's mass, centre of mass and inertia. Returns per joint
/// the mass properties of its mount (`None` for uncut joints and for mounts
/// on the fixed root).
pub(crate) fn split_mass(
    bodies: &mut [MassProperties],
    cuts: &[Option<usize>],
    frames: &[IsometryMatrix3<f64>],
) -> Vec<Option<MassProperties>> {
    let mut out = vec![None; cuts.len()];
    for (b, mprops) in bodies.iter_mut().enumerate().skip(1) {
        let on_b: Vec<usize> = (0..cuts.len()).filter(|&j| cuts[j] == Some(b)).collect();
        if on_b.is_empty() {
            continue;
        }
        let mass = mprops.mass();
        let mut part = *mprops;
        part.set_mass(mass * (MOUNT_SHARE / on_b.len() as f64) as f32, true);
        for &j in &on_b {
            out[j] = Some(part.transform_by(&pose_to(&frames[j].inverse())));
        }
        mprops.set_mass(mass * (1.0 - MOUNT_SHARE) as f32, true);
    }
    out
}

/// Inserts a mount at `base` (moved into place by the posture update),
/// fixed for now: [`RobotMultibody::release_mounts`] makes the dynamic ones
/// dynamic after the servos have been tuned on fixed-based chains.
pub(crate) fn insert_mount(
    world: &mut PhysicsWorld,
    parent: RigidBodyHandle,
    in_parent: IsometryMatrix3<f64>,
    mass: Option<MassProperties>,
    base: &IsometryMatrix3<f64>,
) -> Mount {
    let dynamic = mass.is_some();
    let mut builder = RigidBodyBuilder::fixed()
        .pose(pose_to(&(base * in_parent)))
        .can_sleep(false);
    if let Some(m) = mass {
        builder = builder.additional_mass_properties(m);
    }
    Mount {
        body: world.insert_body(builder.build()),
        parent,
        in_parent,
        dynamic,
        weld: None,
    }
}

/// Largest weld error over the mounts: how far each mount frame is from
/// where its parent body puts it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AttachmentError {
    /// Largest distance between a mount's origin (the chain's first joint)
    /// and where its parent body puts it (m).
    pub position: f64,
    /// Largest rotation angle between a mount's frame and where its parent
    /// body puts it (rad).
    pub angle: f64,
}

impl RobotMultibody {
    /// Makes the dynamic mounts dynamic and welds each to its parent.
    pub fn release_mounts(&mut self, world: &mut PhysicsWorld) {
        for m in &mut self.mounts {
            if !m.dynamic || m.weld.is_some() {
                continue;
            }
            if let Some(rb) = world.bodies.get_mut(m.body) {
                rb.set_body_type(RigidBodyType::Dynamic, true);
            }
            let mut weld = GenericJointBuilder::new(JointAxesMask::LOCKED_FIXED_AXES)
                .local_frame1(pose_to(&m.in_parent))
                .local_frame2(pose_to(&IsometryMatrix3::identity()))
                .contacts_enabled(false)
                .build();
            weld.softness = SpringCoefficients::new(WELD_FREQUENCY as f32, 1.0);
            m.weld = Some(world.insert_impulse_joint(m.parent, m.body, weld));
        }
        // The chains' roots become free joints at their current poses.
        for m in &self.mounts {
            if let Some(link) = world.multibody_joints.rigid_body_link(m.body).copied()
                && let Some(mb) = world.multibody_joints.get_multibody_mut(link.multibody)
            {
                mb.forward_kinematics(&world.bodies, true);
                mb.update_rigid_bodies(&mut world.bodies, true);
            }
        }
    }

    /// Puts each mount where its parent body is now, at rest (after the
    /// parent's chain has been posed).
    pub(crate) fn place_mount(&self, world: &mut PhysicsWorld, k: usize) {
        let Some(m) = self.mounts.get(k) else {
            return;
        };
        let Some(parent) = world
            .bodies
            .get(m.parent)
            .map(|rb| pose_from(rb.position()))
        else {
            return;
        };
        if let Some(rb) = world.bodies.get_mut(m.body) {
            rb.set_position(pose_to(&(parent * m.in_parent)), false);
            rb.set_linvel(rapier3d::math::Vector::ZERO, false);
            rb.set_angvel(rapier3d::math::Vector::ZERO, false);
        }
    }

    /// The welds' current error.
    pub fn attachment_error(&self, bodies: &RigidBodySet) -> AttachmentError {
        let mut out = AttachmentError::default();
        for m in self.mounts.iter().filter(|m| m.weld.is_some()) {
            let (Some(p), Some(b)) = (bodies.get(m.parent), bodies.get(m.body)) else {
                continue;
            };
            let want = pose_from(p.position()) * m.in_parent;
            let have = pose_from(b.position());
            let d = want.inverse() * have;
            out.position = out.position.max(d.translation.vector.norm());
            out.angle = out.angle.max(d.rotation.angle());
        }
        out
    }
}
