//! Putting the robot in a posture: every multibody's coordinates set, its
//! bodies moved there at rest, mounts following their parents.

use rapier3d::prelude::*;

use super::{Actuation, RobotMultibody, joint_state};

impl RobotMultibody {
    /// Puts the robot in posture `q` (DOF order, already checked), coupled
    /// joints following, all at rest; servo set points follow.
    pub fn set_posture(&mut self, world: &mut PhysicsWorld, q: &[f64]) {
        let mut targets: Vec<(RigidBodyHandle, usize, f64)> = self
            .dofs
            .iter()
            .zip(q)
            .map(|(d, &v)| (d.body, d.coord, v))
            .collect();
        targets.extend(
            self.coupled
                .iter()
                .map(|c| (c.body, c.coord, c.ratio * q[c.leader_dof] + c.offset)),
        );
        // (multibody, link, displacement) per target.
        let mut disp = Vec::with_capacity(targets.len());
        for (body, coord, v) in targets {
            let Some((now, _)) = joint_state(&world.multibody_joints, body, coord) else {
                continue;
            };
            let Some(link) = world.multibody_joints.rigid_body_link(body).copied() else {
                continue;
            };
            disp.push((link.multibody, link.id, v - now));
        }
        // The root's multibody first, then each mount's after its parent
        // (mounts are listed parents first).
        if let Some(&root) = self.bodies.first() {
            pose_multibody(world, root, &disp);
        }
        for k in 0..self.mounts.len() {
            self.place_mount(world, k);
            pose_multibody(world, self.mounts[k].body, &disp);
        }
        for (d, &v) in self.dofs.iter_mut().zip(q) {
            d.setpoint = v;
            if d.actuation == Actuation::Servo {
                d.command = v;
            }
        }
        self.read_state(&world.multibody_joints);
    }
}

/// Applies the displacements of the multibody whose root is `root` (if any)
/// and moves its bodies there at rest; the root pose is read from its body.
fn pose_multibody(
    world: &mut PhysicsWorld,
    root: RigidBodyHandle,
    disp: &[(MultibodyIndex, usize, f64)],
) {
    let Some(id) = world.multibody_joints.rigid_body_link(root).copied() else {
        return;
    };
    let Some(mb) = world.multibody_joints.get_multibody_mut(id.multibody) else {
        return;
    };
    let mut gdisp = vec![0.0f32; mb.ndofs()];
    for &(_, link_id, dq) in disp.iter().filter(|(m, _, _)| *m == id.multibody) {
        if let Some(l) = mb.link(link_id)
            && let Some(slot) = gdisp.get_mut(l.assembly_id())
        {
            *slot = dq as f32;
        }
    }
    mb.apply_displacements(&gdisp);
    mb.generalized_velocity_mut().fill(0.0);
    mb.forward_kinematics(&world.bodies, true);
    mb.update_rigid_bodies(&mut world.bodies, true);
}
