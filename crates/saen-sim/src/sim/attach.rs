//! The operator seating an object in the hand (`action = "attach"`), and
//! the joint between a robot link and an object body that it and the
//! scissors fit share.

use std::f64::consts::PI;

use nalgebra::{IsometryMatrix3, Point3, Rotation3, Translation3, Unit, Vector3};
use rapier3d::prelude::*;
use saen_model::LinkId;

use super::Sim;
use crate::SimError;
use crate::convert::{point_to, pose_from, pose_to};
use crate::robot::mounts::WELD_FREQUENCY;
use crate::scenario::Seat;

impl Sim {
    /// A robot link by name.
    pub(crate) fn link_id(&self, name: &str) -> Result<LinkId, SimError> {
        let model = &self.robot.model;
        model.link_id(name).ok_or_else(|| SimError::Unknown {
            kind: "link",
            name: name.to_string(),
            suggestion: saen_config::did_you_mean(
                name,
                model.link_ids().map(|l| model.link(l).name.as_str()),
            )
            .map(str::to_string),
        })
    }

    pub(crate) fn attach(
        &mut self,
        object: &str,
        point: &Point3<f64>,
        link: &str,
        damping: f64,
        seat: Seat,
    ) -> Result<(), SimError> {
        let i = self.object_index(object)?;
        let link_id = self.link_id(link)?;
        let fail = |what: String| SimError::CannotFit {
            object: object.to_string(),
            what,
        };
        // rapier cannot join a disabled body (it hits `unreachable`).
        if !self.objects[i].present {
            return Err(fail(
                "it is not present (`present = false` and not placed yet, or removed)".into(),
            ));
        }
        let Some((_, body, offset)) = self.objects[i].bodies.first().copied() else {
            return Err(fail("it has no body".into()));
        };
        let body_pose = self
            .handle_pose(body)
            .ok_or_else(|| fail("its body is missing".into()))?;
        // `point` is in the object frame; the body sits at `offset` in it.
        let world = body_pose * offset.inverse() * point;
        self.join(link_id, (body, &body_pose), &world, seat, damping)
            .map_err(fail)
    }

    /// World pose of a body by handle (enabled or not; `body_pose` takes a `BodyId`).
    fn handle_pose(&self, h: RigidBodyHandle) -> Option<IsometryMatrix3<f64>> {
        self.world.bodies.get(h).map(|rb| pose_from(rb.position()))
    }

    /// Joins `body` (at world pose `body_pose`) to robot link `link` at the
    /// world point `at`, where both are now, with a `seat` joint as soft as
    /// the palm welds (rigid joints in a loop through fingers fight the
    /// finger servos), contacts between the two off and viscous `damping`
    /// (N·m·s/rad) on the angular axes.
    pub(crate) fn join(
        &mut self,
        link: LinkId,
        (body, body_pose): (RigidBodyHandle, &IsometryMatrix3<f64>),
        at: &Point3<f64>,
        seat: Seat,
        damping: f64,
    ) -> Result<(), String> {
        let Some((link_body, _)) = self.plant.link_body.get(link.index()).copied() else {
            return Err("the link has no body".into());
        };
        let link_pose = self
            .handle_pose(link_body)
            .ok_or("the link's body is missing")?;
        let on_link = link_pose.inverse() * at;
        let on_body = body_pose.inverse() * at;
        let (mask, axis) = match seat {
            Seat::Ball => (JointAxesMask::LOCKED_SPHERICAL_AXES, None),
            Seat::Hinge(axis) => (JointAxesMask::LOCKED_REVOLUTE_AXES, Some(axis)),
            // A weld keeps the two frames as they are now: any axis will do.
            Seat::Weld => (JointAxesMask::LOCKED_FIXED_AXES, Some(Vector3::x())),
        };
        let mut joint = match axis {
            None => GenericJointBuilder::new(mask)
                .local_anchor1(point_to(&on_link))
                .local_anchor2(point_to(&on_body))
                .contacts_enabled(false)
                .build(),
            Some(axis) => {
                let axis = Unit::try_new(axis, 1e-9).ok_or("the hinge axis is zero")?;
                // rapier's free revolute axis is the joint frame's x.
                let to_axis = Rotation3::rotation_between(&Vector3::x(), &axis)
                    .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::z_axis(), PI));
                let frame = |pose: &IsometryMatrix3<f64>, p: &Point3<f64>| {
                    IsometryMatrix3::from_parts(
                        Translation3::from(p.coords),
                        pose.rotation.inverse() * to_axis,
                    )
                };
                GenericJointBuilder::new(mask)
                    .local_frame1(pose_to(&frame(&link_pose, &on_link)))
                    .local_frame2(pose_to(&frame(body_pose, &on_body)))
                    .contacts_enabled(false)
                    .build()
            }
        };
        joint.softness = SpringCoefficients::new(WELD_FREQUENCY as f32, 1.0);
        for axis in [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ] {
            joint.set_motor_model(axis, MotorModel::ForceBased);
            joint.set_motor_velocity(axis, 0.0, damping as f32);
        }
        self.world.insert_impulse_joint(link_body, body, joint);
        Ok(())
    }
}
