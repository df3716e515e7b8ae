//! What the runner hands the recorder: borrowed views of one cycle, a transition, the
//! scenario's bodies. Nothing here owns data, so filling them allocates nothing.

use serde::Serialize;

/// How a control point is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PointKind {
    /// Position (and orientation) reference.
    Position,
    /// Velocity reference.
    Velocity,
    /// Normal force reference.
    Force,
}

impl PointKind {
    /// The recorded name (`position`, `velocity`, `force`).
    pub fn as_str(self) -> &'static str {
        match self {
            PointKind::Position => "position",
            PointKind::Velocity => "velocity",
            PointKind::Force => "force",
        }
    }
}

/// One control point of the active Action and its share of E.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointShare<'a> {
    /// Hand location name.
    pub at: &'a str,
    /// Reference kind.
    pub kind: PointKind,
    /// This point's part of E divided by E (0–1; what the runner computes, recorded as given).
    pub share: f64,
}

/// One control cycle, as the runner sees it after the solve.
#[derive(Debug, Clone, Copy)]
pub struct Cycle<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// Joint positions, DOF order (rad or m).
    pub q: &'a [f64],
    /// Joint velocities, DOF order (rad/s or m/s).
    pub qd: &'a [f64],
    /// The active State.
    pub state: &'a str,
    /// Integrated weighted velocity error E (eq. 11).
    pub e: f64,
    /// Numerical rank of the solve.
    pub rank: usize,
    /// The active Action's control points.
    pub points: &'a [PointShare<'a>],
    /// Normal forces (N) at the watched locations, `(location, force)`.
    pub forces: &'a [(&'a str, f64)],
}

/// A State switch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TransitionEvent<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// State left (`""` for the first State at the start).
    pub from: &'a str,
    /// State entered.
    pub to: &'a str,
    /// Label of the event that fired (`Event::label`).
    pub event: &'a str,
    /// The event's value (force N, time s, distance m, E).
    pub value: f64,
}

/// The pose of a scenario body in the world frame (z up).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BodyPose<'a> {
    /// `<object>/<part>`, as in [`ObjectShape::body`](crate::ObjectShape::body).
    pub name: &'a str,
    /// Position (m), world frame.
    pub position: [f64; 3],
    /// Orientation, unit quaternion `[w, x, y, z]`, world frame.
    pub orientation: [f64; 4],
}

impl<'a> BodyPose<'a> {
    /// Body `name` at world pose `pose`.
    pub fn from_isometry(name: &'a str, pose: &nalgebra::IsometryMatrix3<f64>) -> Self {
        let q = nalgebra::UnitQuaternion::from_rotation_matrix(&pose.rotation);
        let p = pose.translation.vector;
        Self {
            name,
            position: [p.x, p.y, p.z],
            orientation: [q.w, q.i, q.j, q.k],
        }
    }
}

/// A scenario joint's angle (e.g. `scissors/pivot`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ObjectJoint<'a> {
    /// `<object>/<joint>`.
    pub name: &'a str,
    /// Angle (rad).
    pub angle: f64,
}

/// One contact on the hand, in the robot's base frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactSample<'a> {
    /// Robot link touched.
    pub link: &'a str,
    /// Contact point (m), base frame.
    pub point: [f64; 3],
    /// Outward unit normal of the link's surface at the point, base frame.
    pub normal: [f64; 3],
    /// Normal force pressing on the link (N).
    pub force: f64,
    /// Whether the point lies on covered skin (taxels took its force).
    pub sensed: bool,
    /// The nearest taxel when sensed.
    pub taxel: Option<usize>,
    /// The body touching the link.
    pub other: &'a str,
}

/// A step of the scripted operator, when it was carried out.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct OperatorEvent<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// `place`, `press`, `fit`, `attach` or `remove`.
    pub action: &'a str,
    /// The object acted on (for `press`: the hand location pressed).
    pub object: &'a str,
}
