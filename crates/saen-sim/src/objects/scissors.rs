//! Scissors: two rigid halves on a revolute pivot.
//!
//! Each half is a blade box ahead of the pivot (+x of the half's frame), a
//! handle box behind it and a finger ring (an octagon of capsules around the
//! half's z axis, so that a finger can go through it) at the handle's end.
//! Half `a` is turned by +θ/2 about the pivot axis, half `b` by −θ/2, θ the
//! opening angle; `a` lies just above the pivot plane (+z), `b` just below.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{IsometryMatrix3, Point3, Rotation3, Translation3, Vector3};
use rapier3d::prelude::*;
use saen_model::Shape;

use super::build::{add_parts, dynamic_body};
use super::{ObjectState, PivotState};
use crate::BodyId;
use crate::scenario::{Material, Part, ScissorsSpec};
use crate::{SimError, convert::pose_to};

const RING_SEGMENTS: usize = 12;

fn at(x: f64, y: f64, z: f64) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(Translation3::new(x, y, z), Rotation3::identity())
}

/// Centre of half `side`'s finger ring in the half's frame (m): behind the
/// pivot by the handle length, offset sideways away from the other half.
pub(crate) fn ring_centre(s: &ScissorsSpec, side: f64) -> Point3<f64> {
    Point3::new(
        -s.handle_length,
        -side * s.ring_offset,
        side * 0.5 * s.thickness,
    )
}

/// The parts of one half in its own frame; `side` is +1 for `a`, −1 for `b`.
pub(crate) fn half_parts(s: &ScissorsSpec, side: f64) -> Vec<Part> {
    let z = side * 0.5 * s.thickness;
    let ring = ring_centre(s, side);
    // The ring's inner semi-axes along the half's x (the blade) and y (the
    // line between the rings): a circle for ring `a`, an oval for two
    // fingers side by side in ring `b`.
    let (rx, ry) = if side > 0.0 {
        (s.ring_radius, s.ring_radius)
    } else {
        (s.ring_b_width, s.ring_b_radius)
    };
    // The handle runs from the pivot toward the ring, stopping at the ring.
    let reach = ring.coords.xy().norm();
    let handle_len = (reach - rx).max(s.thickness);
    let dir = ring.coords.xy() / reach.max(1e-12);
    let yaw = dir.y.atan2(dir.x);
    let mut parts = vec![
        Part {
            name: "blade".into(),
            shape: Shape::Box {
                size: Vector3::new(s.blade_length, s.blade_width, s.thickness),
            },
            pose: at(0.5 * s.blade_length, 0.0, z),
        },
        Part {
            name: "handle".into(),
            shape: Shape::Box {
                size: Vector3::new(handle_len, 0.6 * s.blade_width, s.thickness),
            },
            pose: IsometryMatrix3::from_parts(
                Translation3::new(0.5 * handle_len * dir.x, 0.5 * handle_len * dir.y, z),
                Rotation3::from_axis_angle(&Vector3::z_axis(), yaw),
            ),
        },
    ];
    // The rod's axis runs on an ellipse one rod radius outside the inner one.
    let (ax, ay) = (rx + s.ring_rod, ry + s.ring_rod);
    let on_ring = |k: usize| {
        let phi = 2.0 * PI * k as f64 / RING_SEGMENTS as f64;
        nalgebra::Vector2::new(ax * phi.cos(), ay * phi.sin())
    };
    for k in 0..RING_SEGMENTS {
        let (p, q) = (on_ring(k), on_ring(k + 1));
        let (mid, d) = (0.5 * (p + q), q - p);
        // Capsule z onto the segment: z → x (about y), then x → d (about z).
        let rot = Rotation3::from_axis_angle(&Vector3::z_axis(), d.y.atan2(d.x))
            * Rotation3::from_axis_angle(&Vector3::y_axis(), FRAC_PI_2);
        parts.push(Part {
            name: format!("ring{k}"),
            shape: Shape::Capsule {
                radius: s.ring_rod,
                length: d.norm(),
            },
            pose: IsometryMatrix3::from_parts(
                Translation3::new(ring.x + mid.x, ring.y + mid.y, z),
                rot,
            ),
        });
    }
    parts
}

/// Pose of half `side` in the object (pivot) frame at opening angle `theta`.
pub(crate) fn half_offset(theta: f64, side: f64) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(
        Translation3::identity(),
        Rotation3::from_axis_angle(&Vector3::z_axis(), side * 0.5 * theta),
    )
}

/// Builds both halves and the pivot into `state`.
pub(crate) fn build(
    world: &mut PhysicsWorld,
    name: &str,
    s: &ScissorsSpec,
    pose: &IsometryMatrix3<f64>,
    material: Option<&Material>,
    state: &mut ObjectState,
) -> Result<(), SimError> {
    let mut handles = [RigidBodyHandle::invalid(); 2];
    for (i, (side, part)) in [(1.0, "blade_a"), (-1.0, "blade_b")].iter().enumerate() {
        let offset = half_offset(s.initial_angle, *side);
        let h = dynamic_body(world, &(pose * offset));
        let owner = format!("{name}/{part}");
        let cs = add_parts(
            world,
            h,
            &half_parts(s, *side),
            &owner,
            Some(s.half_mass),
            material,
        )?;
        state.colliders.extend(cs);
        state.bodies.push((BodyId(usize::MAX), h, offset));
        handles[i] = h;
    }
    let (lo, hi) = (
        s.angle_limits[0].min(s.angle_limits[1]),
        s.angle_limits[0].max(s.angle_limits[1]),
    );
    // Joint frames: rapier's free axis is the joint frame's x; put it on the
    // pivot axis (z). The same frame on both halves (each in its own body
    // frame) makes the joint angle the opening angle θ.
    let to_x = Rotation3::from_axis_angle(&Vector3::y_axis(), -FRAC_PI_2);
    let f1 = IsometryMatrix3::from_parts(Translation3::identity(), to_x);
    let mut joint = GenericJointBuilder::new(JointAxesMask::LOCKED_REVOLUTE_AXES)
        .local_frame1(pose_to(&f1))
        .local_frame2(pose_to(&f1))
        .contacts_enabled(false)
        .build();
    joint.set_limits(JointAxis::AngX, [lo as f32, hi as f32]);
    joint.set_motor_model(JointAxis::AngX, MotorModel::ForceBased);
    joint.set_motor_velocity(JointAxis::AngX, 0.0, s.pivot_damping as f32);
    world.insert_impulse_joint(handles[1], handles[0], joint);
    state.pivot = Some(PivotState {
        name: format!("{name}/pivot"),
        a: handles[0],
        b: handles[1],
    });
    Ok(())
}
