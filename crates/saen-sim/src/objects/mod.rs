//! Objects in the physics world: building them from their specs, and their
//! run-time state (held by the operator, present or removed, cut records).

mod build;
pub(crate) mod paper;
pub(crate) mod scissors;

pub(crate) use build::{build_object, build_static};
pub use paper::{Cut, PaperState};

use nalgebra::IsometryMatrix3;
use rapier3d::prelude::*;

use crate::BodyId;
use crate::scenario::ObjectSpec;

/// The pivot of a jointed object.
#[derive(Debug, Clone)]
pub(crate) struct PivotState {
    /// Joint name (`scissors/pivot`).
    pub name: String,
    /// Bodies of the two halves.
    pub a: RigidBodyHandle,
    pub b: RigidBodyHandle,
}

/// Who is holding an object and where.
#[derive(Debug, Clone)]
pub(crate) struct Hold {
    /// World pose of the object frame, or a location and the pose in its frame.
    pub at: crate::scenario::Placement,
    /// Simulated time at which the operator lets go (s).
    pub until: f64,
    /// `[N/m, N·m/rad]`: held by a spring (`action = "place"`,
    /// `hold_stiffness`) instead of kinematically.
    pub stiffness: Option<[f64; 2]>,
    /// The spring's fixed anchors and joints, one per body, while it holds.
    pub springs: Vec<(RigidBodyHandle, ImpulseJointHandle)>,
}

/// An object at run time.
#[derive(Debug, Clone)]
pub(crate) struct ObjectState {
    pub spec: ObjectSpec,
    /// Its bodies (empty for paper), with each body's pose in the object
    /// frame at placement.
    pub bodies: Vec<(BodyId, RigidBodyHandle, IsometryMatrix3<f64>)>,
    /// Colliders of its bodies.
    pub colliders: Vec<ColliderHandle>,
    pub pivot: Option<PivotState>,
    pub paper: Option<PaperState>,
    pub hold: Option<Hold>,
    pub present: bool,
    /// World pose of the object frame for bodiless objects (paper).
    pub pose: IsometryMatrix3<f64>,
}
