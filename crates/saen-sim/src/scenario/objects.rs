//! Scenario objects: rigid and compound bodies, scissors, paper, sponges.

use nalgebra::{IsometryMatrix3, Vector3};
use saen_model::Shape;

use super::Placement;

/// A surface material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Name used by objects (`material = "wood"`).
    pub name: String,
    /// Coulomb friction coefficient (combined with the other surface's by
    /// averaging).
    pub friction: f64,
    /// Restitution coefficient in [0, 1].
    pub restitution: f64,
}

/// One shape of a body, placed in the body frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Name of the part (for messages).
    pub name: String,
    /// The shape (capsules and cylinders along the part frame's z; a
    /// capsule's length is its cylindrical part).
    pub shape: Shape,
    /// Pose of the part frame in the body frame.
    pub pose: IsometryMatrix3<f64>,
}

/// A fixed body of the environment.
#[derive(Debug, Clone, PartialEq)]
pub struct StaticBody {
    /// Name (`table`).
    pub name: String,
    /// Its shapes.
    pub parts: Vec<Part>,
    /// World pose of its frame.
    pub pose: IsometryMatrix3<f64>,
    /// Material name, if any.
    pub material: Option<String>,
}

/// Scissors: two halves on a pivot, each a blade ahead of the pivot and a
/// handle ending in a finger ring behind it. The object frame is the pivot:
/// x along the closed blades toward the tips, z the pivot axis, y toward the
/// second half's ring. Half `a` lies in +z of the pivot plane, half `b` in −z.
#[derive(Debug, Clone, PartialEq)]
pub struct ScissorsSpec {
    /// Blade length from the pivot to the tip (m).
    pub blade_length: f64,
    /// Blade width (m).
    pub blade_width: f64,
    /// Thickness of each half (m).
    pub thickness: f64,
    /// Handle length from the pivot to the ring centre (m).
    pub handle_length: f64,
    /// Inner radius of half `a`'s finger ring (m).
    pub ring_radius: f64,
    /// Inner radius of half `b`'s finger ring (m): larger than `a`'s when it
    /// takes two fingers (the seed's forefinger and middle finger).
    pub ring_b_radius: f64,
    /// Inner half-width of ring `b` along its blade (m); with a larger
    /// `ring_b_radius` the ring is an oval for two fingers side by side.
    pub ring_b_width: f64,
    /// Sideways offset of each ring centre from its blade's line, away from
    /// the other half (m): the bent handles of real scissors, which keep the
    /// rings (and the fingers in them) apart when the blades are closed.
    pub ring_offset: f64,
    /// Radius of the ring's rod (m).
    pub ring_rod: f64,
    /// Mass of each half (kg).
    pub half_mass: f64,
    /// Opening angle range of the pivot, [closed, open] (rad).
    pub angle_limits: [f64; 2],
    /// Initial opening angle (rad).
    pub initial_angle: f64,
    /// Offset of each cutting edge from the pivot line (m): the edges cross at
    /// `edge_offset / sin(θ/2)` from the pivot at opening angle θ (the cut model).
    pub edge_offset: f64,
    /// Viscous friction of the pivot (N·m·s/rad).
    pub pivot_damping: f64,
}

impl Default for ScissorsSpec {
    fn default() -> Self {
        Self {
            blade_length: 0.16,
            blade_width: 0.018,
            thickness: 0.004,
            handle_length: 0.09,
            ring_radius: 0.022,
            ring_b_radius: 0.022,
            ring_b_width: 0.022,
            ring_offset: 0.0,
            ring_rod: 0.004,
            half_mass: 0.05,
            angle_limits: [0.0, 0.7],
            initial_angle: 0.5,
            edge_offset: 0.004,
            pivot_damping: 0.002,
        }
    }
}

/// A sheet of paper held fixed in the world (by the operator), recording
/// where scissors cut it. It has no collision response: blades pass
/// through it, and the cut model decides what is cut. The sheet frame has
/// z along its normal, the sheet spanning `[0, width] × [−height/2,
/// height/2]` in x and y (so x = 0 is the edge the scissors start from).
#[derive(Debug, Clone, PartialEq)]
pub struct PaperSpec {
    /// Extent along the sheet's x (m).
    pub width: f64,
    /// Extent along the sheet's y (m).
    pub height: f64,
    /// The blades' crossing point counts as cutting while it is within this
    /// distance of the sheet's plane (m).
    pub plane_tolerance: f64,
    /// A new cut point counts toward the cut length only if it is farther
    /// than this from the cut so far (m).
    pub resolution: f64,
    /// The scissors object that cuts it.
    pub scissors: String,
}

impl Default for PaperSpec {
    fn default() -> Self {
        Self {
            width: 0.2,
            height: 0.15,
            plane_tolerance: 0.01,
            resolution: 0.001,
            scissors: "scissors".into(),
        }
    }
}

/// A soft cube: a box whose contacts are `stiffness_scale` times as stiff as
/// ordinary contacts.
#[derive(Debug, Clone, PartialEq)]
pub struct SpongeSpec {
    /// Side lengths (m).
    pub size: Vector3<f64>,
    /// Mass (kg).
    pub mass: f64,
    /// Contact stiffness relative to ordinary contacts, (0, 1].
    pub stiffness_scale: f64,
}

/// What an object is.
#[derive(Debug, Clone, PartialEq)]
pub enum ObjectKind {
    /// One rigid body of one or more shapes (a box, a sphere, a compound).
    Rigid {
        /// Its shapes, in the object frame.
        parts: Vec<Part>,
        /// Total mass (kg), spread over the parts by volume.
        mass: f64,
    },
    /// Scissors on a pivot (`<name>/blade_a`, `<name>/blade_b`, joint `<name>/pivot`).
    Scissors(ScissorsSpec),
    /// A sheet of paper that records cuts.
    Paper(PaperSpec),
    /// A soft sponge cube.
    Sponge(SpongeSpec),
}

/// A movable object.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectSpec {
    /// Name; its bodies are `<name>/<part>`.
    pub name: String,
    /// What it is.
    pub kind: ObjectKind,
    /// Initial pose.
    pub placement: Placement,
    /// Material name, if any.
    pub material: Option<String>,
    /// Whether it exists from the start (false: the operator places it later).
    pub present: bool,
}
