//! The operator holding an object by a spring (`action = "place"` with
//! `hold_stiffness`) instead of perfectly still.
//!
//! A kinematic hold cannot yield: a finger that closes on an object placed
//! 0.5 mm or 0.5° off presses into it with its servo's full force (9–60 N
//! measured on a chopstick's end), and all of it is released at once when
//! the operator lets go, shooting the object out of the hand. A hand that
//! puts something between fingers holds it compliantly. Here each body of
//! the object is joined to a fixed anchor at its placed pose by a joint
//! with every axis free and a critically damped spring motor on each
//! (implicit in rapier's solver, so stiff springs stay stable); letting go
//! removes the joints and the anchors. Gravity sags the object by
//! `m·g / k` while it is held.

use rapier3d::prelude::*;

use super::Sim;

impl Sim {
    /// Joins each body of object `i` to a fixed anchor where it is now, by
    /// springs of `[linear N/m, angular N·m/rad]` stiffness.
    pub(crate) fn hold_by_spring(&mut self, i: usize, [k_lin, k_ang]: [f64; 2]) {
        let mut springs = Vec::with_capacity(self.objects[i].bodies.len());
        for (_, h, _) in self.objects[i].bodies.clone() {
            let Some(rb) = self.world.bodies.get(h) else {
                continue;
            };
            let pose = *rb.position();
            let mass = f64::from(rb.mass());
            let inertia = rb.mass_properties().local_mprops.principal_inertia();
            let inertia = f64::from(inertia.x.max(inertia.y).max(inertia.z));
            let anchor = self
                .world
                .insert_body(RigidBodyBuilder::fixed().pose(pose).build());
            let mut joint = GenericJointBuilder::new(JointAxesMask::empty())
                .contacts_enabled(false)
                .build();
            for (axes, k, m) in [
                (
                    [JointAxis::LinX, JointAxis::LinY, JointAxis::LinZ],
                    k_lin,
                    mass,
                ),
                (
                    [JointAxis::AngX, JointAxis::AngY, JointAxis::AngZ],
                    k_ang,
                    inertia,
                ),
            ] {
                // Critical damping for the body alone: c = 2·√(k·m).
                let c = 2.0 * (k * m).sqrt();
                for axis in axes {
                    joint.set_motor_model(axis, MotorModel::ForceBased);
                    joint.set_motor_position(axis, 0.0, k as f32, c as f32);
                }
            }
            let j = self.world.insert_impulse_joint(anchor, h, joint);
            springs.push((anchor, j));
        }
        if let Some(hold) = &mut self.objects[i].hold {
            hold.springs = springs;
        }
    }

    /// Removes the springs of a hold and their anchors.
    pub(crate) fn let_go_of_spring(&mut self, springs: &[(RigidBodyHandle, ImpulseJointHandle)]) {
        for &(anchor, joint) in springs {
            self.world.remove_impulse_joint(joint);
            self.world.remove_body(anchor);
        }
    }
}
