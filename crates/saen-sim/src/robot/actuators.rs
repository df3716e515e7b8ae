//! Actuators: commands in, servo set points and joint efforts out, once per
//! physics step.
//!
//! Servo DOFs are an implicit spring-damper in the multibody's own dynamics
//! (rapier's per-DOF joint spring and damping, integrated with the mass
//! matrix, so the stiffness holds exactly whatever else the solver does):
//! torque `k (q_s − q) + c (q̇_s − q̇)` toward the set point `q_s`, which
//! slews toward the command at the URDF speed limit. The spring's rest
//! position is `q_s + (c/k) q̇_s` (the damper acts on the set point's
//! velocity), clamped to `q ± effort/k` at the start of each physics step so
//! that the servo saturates at the URDF effort like an RC servo.
//! Effort DOFs get a torque pair: `+τ a` on the child link's body and `−τ a`
//! on the parent's, which is exactly a generalized force `τ` on that joint
//! and nothing else.

use std::collections::HashMap;

use rapier3d::prelude::*;

use super::{Actuation, RobotMultibody};
use crate::convert::vec_to;
use crate::{ServoConfig, SimError};

impl RobotMultibody {
    /// Stores a command vector (DOF order): servo targets are clamped into the
    /// DOF's limits, efforts into ±its effort limit.
    pub fn set_commands(&mut self, commands: &[f64]) -> Result<(), SimError> {
        if commands.len() != self.dofs.len() {
            return Err(SimError::CommandLength {
                expected: self.dofs.len(),
                got: commands.len(),
            });
        }
        if let Some((dof, &value)) = commands.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(SimError::NonFiniteCommand {
                dof,
                joint: self.dofs[dof].name.clone(),
                value,
            });
        }
        for (d, &c) in self.dofs.iter_mut().zip(commands) {
            d.command = match d.actuation {
                Actuation::Servo => c.max(d.lower).min(d.upper),
                Actuation::Effort => c.max(-d.effort).min(d.effort),
            };
        }
        Ok(())
    }

    /// Sets servo gains from the DOFs' inertia in the current posture (with
    /// the mounts still fixed: the inertia a servo sees on its palm), and the
    /// effort DOFs' armature (`armature_per_effort` × effort limit).
    pub fn tune_actuators(
        &mut self,
        world: &mut PhysicsWorld,
        servo: &ServoConfig,
        armature_per_effort: f64,
    ) {
        self.set_armature(world, armature_per_effort);
        self.prepare_mass_properties(world);
        let mut inverse: HashMap<MultibodyIndex, Vec<f64>> = HashMap::new();
        for d in &mut self.dofs {
            if d.actuation != Actuation::Servo {
                continue;
            }
            let Some(link) = world.multibody_joints.rigid_body_link(d.body).copied() else {
                continue;
            };
            let Some(mb) = world.multibody_joints.get_multibody_mut(link.multibody) else {
                continue;
            };
            let inv_inertia = inverse.entry(link.multibody).or_insert_with(|| {
                let inv = mb.dof_inverse_inertia(&world.bodies);
                inv.iter().map(|&v| f64::from(v)).collect()
            });
            let inv = mb
                .link(link.id)
                .and_then(|l| inv_inertia.get(l.assembly_id()).copied())
                .unwrap_or(1e3);
            let inertia = if inv > 0.0 { 1.0 / inv } else { 1e-6 };
            let effort = if d.effort.is_finite() {
                d.effort
            } else {
                100.0
            };
            d.stiffness = effort / servo.saturation_error;
            d.damping = 2.0 * servo.damping_ratio * (d.stiffness * inertia).sqrt();
        }
    }

    /// rapier derives a body's mass properties in its first step; the
    /// multibodies' mass matrices (for the servo inertias) need them now.
    fn prepare_mass_properties(&self, world: &mut PhysicsWorld) {
        let mounts = self.mounts.iter().map(|m| &m.body);
        for &b in self.bodies.iter().chain(mounts.clone()) {
            if let Some(rb) = world.bodies.get_mut(b) {
                rb.recompute_mass_properties_from_colliders(&world.colliders);
            }
        }
        for &root in self.bodies.first().into_iter().chain(mounts) {
            if let Some(link) = world.multibody_joints.rigid_body_link(root).copied()
                && let Some(mb) = world.multibody_joints.get_multibody_mut(link.multibody)
            {
                mb.forward_kinematics(&world.bodies, true);
                mb.update_rigid_bodies(&mut world.bodies, true);
            }
        }
    }

    /// Gives each effort DOF its reflected rotor inertia.
    fn set_armature(&self, world: &mut PhysicsWorld, per_effort: f64) {
        for d in self
            .dofs
            .iter()
            .filter(|d| d.actuation == Actuation::Effort)
        {
            let Some(id) = world.multibody_joints.rigid_body_link(d.body).copied() else {
                continue;
            };
            let Some(mb) = world.multibody_joints.get_multibody_mut(id.multibody) else {
                continue;
            };
            let Some(index) = mb.link(id.id).map(|l| l.assembly_id()) else {
                continue;
            };
            let effort = if d.effort.is_finite() { d.effort } else { 0.0 };
            if let Some(slot) = mb.armature_mut().get_mut(index) {
                *slot = (per_effort * effort) as f32;
            }
        }
    }

    /// Applies the commands for one physics step of length `dt`.
    pub fn apply(&mut self, world: &mut PhysicsWorld, dt: f64, servo: &ServoConfig) {
        for d in &mut self.dofs {
            match d.actuation {
                Actuation::Servo => {
                    let step = if servo.slew_limited && d.speed.is_finite() {
                        d.speed * dt
                    } else {
                        f64::INFINITY
                    };
                    let delta = (d.command - d.setpoint).max(-step).min(step);
                    d.setpoint += delta;
                    let Some(id) = world.multibody_joints.rigid_body_link(d.body).copied() else {
                        continue;
                    };
                    let Some(mb) = world.multibody_joints.get_multibody_mut(id.multibody) else {
                        continue;
                    };
                    let Some((q, index)) = mb
                        .link(id.id)
                        .map(|l| (f64::from(l.joint().coords()[d.coord]), l.assembly_id()))
                    else {
                        continue;
                    };
                    let reach = d.effort / d.stiffness.max(f64::MIN_POSITIVE);
                    let rest =
                        d.setpoint + d.damping / d.stiffness.max(f64::MIN_POSITIVE) * (delta / dt);
                    let rest = rest.clamp(q - reach, q + reach);
                    if let Some(slot) = mb.damping_mut().get_mut(index) {
                        *slot = d.damping as f32;
                    }
                    if let Some(link) = mb.link_mut(id.id) {
                        link.joint
                            .set_spring(d.coord, d.stiffness as f32, rest as f32);
                    }
                }
                Actuation::Effort => {
                    let tau = d.command;
                    let Some(child) = world.bodies.get_mut(d.body) else {
                        continue;
                    };
                    let axis = child.rotation() * vec_to(&d.axis_in_child);
                    let wrench = axis * tau as f32;
                    if d.rotational {
                        child.add_torque(wrench, true);
                    } else {
                        child.add_force(wrench, true);
                    }
                    if let Some(parent) = world.bodies.get_mut(d.parent_body) {
                        if d.rotational {
                            parent.add_torque(-wrench, true);
                        } else {
                            parent.add_force(-wrench, true);
                        }
                    }
                }
            }
        }
    }

    /// Clears the efforts applied by the previous [`apply`](Self::apply).
    pub fn clear_efforts(&self, world: &mut PhysicsWorld) {
        for &b in self
            .bodies
            .iter()
            .chain(self.mounts.iter().map(|m| &m.body))
        {
            if let Some(rb) = world.bodies.get_mut(b) {
                rb.reset_forces(false);
                rb.reset_torques(false);
            }
        }
    }
}
