//! Building the robot's multibody from a saen-model [`Robot`].

use std::sync::Arc;

use nalgebra::{IsometryMatrix3, Rotation3, Unit, Vector3};
use rapier3d::prelude::*;
use saen_model::{JointId, JointKind, LinkId, Model, Robot};

use super::{Actuation, CoupledSlot, DofSlot, RobotMultibody, mounts};
use crate::convert::{mat_to, point_to, pose_to};
use crate::{SimConfig, SimError, shapes};

/// Mass and principal inertia given to links without an `<inertial>`, so that
/// the multibody's mass matrix stays regular.
const MIN_MASS: f64 = 1e-3;
const MIN_INERTIA: f64 = 1e-8;

/// The rotation taking rapier's joint x axis onto `axis`.
fn align_x(axis: &Unit<Vector3<f64>>) -> Rotation3<f64> {
    Rotation3::rotation_between(&Vector3::x(), axis.as_ref()).unwrap_or_else(|| {
        // axis = −x: half a turn about z.
        Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
    })
}

/// The id of the `k`-th link (links are stored root first, depth-first; link
/// `k > 0` is the child of joint `k − 1`).
pub(crate) fn link_id(model: &Model, k: usize) -> LinkId {
    model
        .links()
        .get(k)
        .and_then(|l| l.parent_joint)
        .map_or(model.root(), |j| model.joint(j).child)
}

/// The id of the `j`-th joint.
fn joint_id(model: &Model, j: usize) -> Option<JointId> {
    model.links().get(j + 1).and_then(|l| l.parent_joint)
}

/// Whether `link` is a hand palm or hangs below one.
fn in_hand(robot: &Robot, mut link: LinkId) -> bool {
    let palms: Vec<LinkId> = robot.hand.hands.iter().map(|h| h.palm.link).collect();
    loop {
        if palms.contains(&link) {
            return true;
        }
        match robot.model.link(link).parent_joint {
            Some(j) => link = robot.model.joint(j).parent,
            None => return false,
        }
    }
}

/// How each DOF is driven: joints at or below a palm are servos, the others
/// (the arm) take efforts; a robot without a hand description is all servos.
pub(crate) fn actuation_of(robot: &Robot) -> Vec<Actuation> {
    let model = &robot.model;
    model
        .dof_joints()
        .iter()
        .map(|&j| {
            if robot.hand.hands.is_empty() || in_hand(robot, model.joint(j).child) {
                Actuation::Servo
            } else {
                Actuation::Effort
            }
        })
        .collect()
}

fn mass_properties(model: &Model, link: LinkId, in_body: &IsometryMatrix3<f64>) -> MassProperties {
    let l = model.link(link);
    let local = match &l.inertial {
        Some(i) if i.mass > 0.0 && i.mass.is_finite() => {
            let r = i.origin.rotation.matrix();
            let inertia = r * i.inertia * r.transpose();
            MassProperties::with_inertia_matrix(
                point_to(&i.origin.translation.vector.into()),
                i.mass as f32,
                mat_to(&inertia),
            )
        }
        _ => MassProperties::new(
            rapier3d::math::Vector::ZERO,
            MIN_MASS as f32,
            rapier3d::math::Vector::splat(MIN_INERTIA as f32),
        ),
    };
    local.transform_by(&pose_to(in_body))
}

/// Mass properties of body `b` (its links'), in the body frame.
fn body_mass(model: &Model, lay: &Layout, b: usize) -> MassProperties {
    let mut mprops = MassProperties::default();
    for (k, (lb, in_body)) in lay.link_body.iter().enumerate() {
        if *lb == b {
            mprops += mass_properties(model, link_id(model, k), in_body);
        }
    }
    mprops
}

/// The bodies of the robot before joints: per link, its body index and pose in it.
struct Layout {
    /// Per link: index into `body_links` and the link frame in that body.
    link_body: Vec<(usize, IsometryMatrix3<f64>)>,
    /// Per body, the link whose frame is the body frame.
    body_links: Vec<LinkId>,
}

fn layout(model: &Model) -> Layout {
    let mut link_body = Vec::with_capacity(model.links().len());
    let mut body_links = Vec::new();
    for (k, link) in model.links().iter().enumerate() {
        let entry = match link.parent_joint.map(|j| model.joint(j)) {
            Some(j) if j.kind == JointKind::Fixed => {
                let (b, parent_in_body) = link_body[j.parent.index()];
                (b, parent_in_body * j.origin)
            }
            _ => {
                body_links.push(link_id(model, k));
                (body_links.len() - 1, IsometryMatrix3::identity())
            }
        };
        link_body.push(entry);
    }
    Layout {
        link_body,
        body_links,
    }
}

/// Inserts the robot into `world` at `base` (world pose of the root link) in
/// the posture `q0` (DOF order). Returns the plant and the pairs of robot
/// bodies whose contacts must be ignored (a link and the nearest ancestor
/// that has collision shapes).
pub(crate) fn build_robot(
    world: &mut PhysicsWorld,
    robot: &Robot,
    base: &IsometryMatrix3<f64>,
    config: &SimConfig,
) -> Result<(RobotMultibody, Vec<(RigidBodyHandle, RigidBodyHandle)>), SimError> {
    let model = Arc::clone(&robot.model);
    let lay = layout(&model);
    let actuation = actuation_of(robot);
    let body_of_link: Vec<usize> = lay.link_body.iter().map(|(b, _)| *b).collect();
    let cuts = if config.multibody_per_chain {
        mounts::cut_joints(robot, &body_of_link)
    } else {
        vec![None; model.joints().len()]
    };
    // A chain's mount frame in its parent body: its first joint's frame.
    let mount_frame = |j: usize| {
        let joint = &model.joints()[j];
        lay.link_body[joint.parent.index()].1 * joint.origin
    };

    // Bodies with their mass properties, at the zero posture; dynamic
    // mounts take a share of the body they sit on.
    let mut mprops: Vec<MassProperties> = (0..lay.body_links.len())
        .map(|b| body_mass(&model, &lay, b))
        .collect();
    let frames: Vec<IsometryMatrix3<f64>> = (0..cuts.len()).map(mount_frame).collect();
    let mount_mass = mounts::split_mass(&mut mprops, &cuts, &frames);
    let mut handles = Vec::with_capacity(lay.body_links.len());
    for (b, mp) in mprops.into_iter().enumerate() {
        let builder = if b == 0 {
            RigidBodyBuilder::fixed()
        } else {
            RigidBodyBuilder::dynamic()
        };
        let rb = builder
            .pose(pose_to(base))
            .additional_mass_properties(mp)
            .can_sleep(false)
            .build();
        handles.push(world.insert_body(rb));
    }

    // Colliders.
    let mut colliders = Vec::new();
    for (k, link) in model.links().iter().enumerate() {
        let (b, in_body) = &lay.link_body[k];
        for g in &link.collisions {
            let c = shapes::collider(&g.shape, &(in_body * g.origin), &link.name)?
                .density(0.0)
                .friction(config.skin_friction as f32)
                .active_hooks(ActiveHooks::FILTER_CONTACT_PAIRS)
                .build();
            let h = world.insert_collider(c, Some(handles[*b]));
            colliders.push((h, link_id(&model, k)));
        }
    }

    // Mounts of the chains cut off at branching bodies.
    let mut mount_of = vec![None; cuts.len()];
    let mut mount_list = Vec::new();
    for (j, cut) in cuts.iter().enumerate() {
        if let Some(b) = *cut {
            let m = mounts::insert_mount(world, handles[b], frames[j], mount_mass[j], base);
            mount_of[j] = Some(m.body);
            mount_list.push(m);
        }
    }

    // Joints, depth-first so that every parent is in the multibody first.
    let mut dofs = Vec::new();
    let mut coupled = Vec::new();
    for (j, joint) in model.joints().iter().enumerate() {
        if joint.kind == JointKind::Fixed {
            continue;
        }
        let (pb, parent_in_body) = lay.link_body[joint.parent.index()];
        let (cb, _) = lay.link_body[joint.child.index()];
        let align = align_x(&joint.axis);
        // A cut joint hangs from its mount, whose frame is the joint frame.
        let (parent, frame1) = match mount_of[j] {
            Some(mount) => (
                mount,
                IsometryMatrix3::from_parts(Default::default(), align),
            ),
            None => (handles[pb], parent_in_body * joint.origin * align),
        };
        let frame2 = IsometryMatrix3::from_parts(Default::default(), align);
        let (locked, axis, coord, rotational) = match joint.kind {
            JointKind::Prismatic => (
                JointAxesMask::LOCKED_PRISMATIC_AXES,
                JointAxis::LinX,
                0,
                false,
            ),
            _ => (
                JointAxesMask::LOCKED_REVOLUTE_AXES,
                JointAxis::AngX,
                3,
                true,
            ),
        };
        let mut data = GenericJointBuilder::new(locked)
            .local_frame1(pose_to(&frame1))
            .local_frame2(pose_to(&frame2))
            .contacts_enabled(false)
            .build();
        if joint.kind != JointKind::Continuous && joint.limits.is_bounded() {
            data.set_limits(axis, [joint.limits.lower as f32, joint.limits.upper as f32]);
        }
        let Some(jid) = joint_id(&model, j) else {
            continue;
        };
        let dof = joint.dof();
        world
            .insert_multibody_joint(parent, handles[cb], data)
            .ok_or_else(|| SimError::JointRejected {
                joint: joint.name.clone(),
            })?;
        match (dof, joint.coupling) {
            (Some(d), _) => {
                let limits = model.dof_limits()[d];
                dofs.push(DofSlot {
                    joint: jid,
                    name: joint.name.clone(),
                    body: handles[cb],
                    parent_body: parent,
                    coord,
                    rotational,
                    axis_in_child: joint.axis.into_inner(),
                    actuation: actuation[d],
                    lower: limits.lower,
                    upper: limits.upper,
                    effort: limits.effort,
                    speed: limits.velocity,
                    stiffness: 0.0,
                    damping: 0.0,
                    command: 0.0,
                    setpoint: 0.0,
                });
            }
            (None, Some(c)) => {
                let leader_dof = model.joint(c.leader).dof().unwrap_or(0);
                coupled.push(CoupledSlot {
                    joint: jid,
                    body: handles[cb],
                    coord,
                    leader_dof,
                    ratio: c.ratio,
                    offset: c.offset,
                });
            }
            (None, None) => {}
        }
    }

    couple(world, &dofs, &coupled);
    let excluded = excluded_pairs(&model, &lay, &handles);
    let link_body = lay
        .link_body
        .iter()
        .map(|(b, iso)| (handles[*b], *iso))
        .collect();
    let n = dofs.len();
    Ok((
        RobotMultibody {
            model,
            base: *base,
            link_body,
            bodies: handles,
            mounts: mount_list,
            colliders,
            dofs,
            coupled,
            q: vec![0.0; n],
            qd: vec![0.0; n],
        },
        excluded,
    ))
}

/// Enforces each coupled joint with rapier's multibody DOF coupling: a
/// velocity-level equality `q_f = ratio · q_leader + offset` solved with the
/// joints (like a mechanical linkage, it passes torque back to the leader).
fn couple(world: &mut PhysicsWorld, dofs: &[DofSlot], coupled: &[CoupledSlot]) {
    for c in coupled {
        let Some(leader) = dofs.get(c.leader_dof) else {
            continue;
        };
        let (Some(l1), Some(l2)) = (
            world.multibody_joints.rigid_body_link(leader.body).copied(),
            world.multibody_joints.rigid_body_link(c.body).copied(),
        ) else {
            continue;
        };
        if l1.multibody != l2.multibody {
            continue;
        }
        if let Some(mb) = world.multibody_joints.get_multibody_mut(l1.multibody) {
            mb.add_dof_coupling(MultibodyDofCoupling {
                link1: l1.id,
                dof1: 0,
                axis1: leader.coord,
                link2: l2.id,
                dof2: 0,
                axis2: c.coord,
                coeff: c.ratio as f32,
                offset: c.offset as f32,
            });
        }
    }
}

/// Body pairs whose contacts are ignored: a link and its two nearest
/// ancestors that have collision shapes. A finger's first segment overlaps
/// the palm at its knuckle by construction, and the shapes of a wrist's
/// links overlap around its short middle link.
fn excluded_pairs(
    model: &Model,
    lay: &Layout,
    handles: &[RigidBodyHandle],
) -> Vec<(RigidBodyHandle, RigidBodyHandle)> {
    const LEVELS: usize = 2;
    let mut out = Vec::new();
    for (k, link) in model.links().iter().enumerate() {
        if link.collisions.is_empty() {
            continue;
        }
        let mut found = 0;
        let mut up = link.parent_joint.map(|j| model.joint(j).parent);
        while let Some(a) = up {
            if found == LEVELS {
                break;
            }
            if !model.link(a).collisions.is_empty() {
                let (b1, b2) = (lay.link_body[k].0, lay.link_body[a.index()].0);
                if b1 != b2 {
                    out.push((handles[b1], handles[b2]));
                }
                found += 1;
            }
            up = model.link(a).parent_joint.map(|j| model.joint(j).parent);
        }
    }
    out
}
