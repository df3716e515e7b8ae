//! The scripted operator's steps: when, and what.

use super::Placement;

/// When an operator step happens.
///
/// Steps fire once. [`Trigger::OnEnterState`] fires when the task runner
/// tells the simulator that it entered the named state
/// ([`Sim::state_entered`](crate::Sim::state_entered)).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Trigger {
    /// At this simulated time (s).
    At(f64),
    /// On entering the named SAEN state, optionally after a delay (s).
    OnEnterState {
        /// State name.
        state: String,
        /// Delay after entering (s).
        delay: f64,
    },
}

/// What the operator does.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Action {
    /// Puts an object at a pose (adding it if it is absent) and holds it
    /// still there for `hold` seconds before letting go. A pose relative to a
    /// hand location is resolved when the step fires.
    Place {
        /// Object name.
        object: String,
        /// Where.
        at: Placement,
        /// How long the operator keeps holding it (s).
        hold: f64,
        /// `Some([linear N/m, angular N·m/rad])`: the operator holds the
        /// object by a critically damped spring toward the placed pose, so
        /// fingers closing on a slightly misplaced object push it aside
        /// instead of storing force against an immovable hold (which is
        /// released at once when the operator lets go). `None`: held
        /// kinematically, perfectly still.
        stiffness: Option<[f64; 2]>,
    },
    /// Presses a hand location with a fingertip-like probe (a sphere of
    /// `radius`) with a constant force along the location's inward normal.
    Press {
        /// Location name.
        location: String,
        /// Force (N).
        force: f64,
        /// Duration (s).
        duration: f64,
        /// Probe radius (m).
        radius: f64,
    },
    /// Threads a pair of scissors onto the hand, as the seed's operator
    /// slipped the fingers through the rings: puts it so that the centre of
    /// `blade_a`'s finger ring is at location `ring_a` and `blade_b`'s at
    /// `ring_b` (each `ring_inset` below the surface), the rings' axis along
    /// `ring_a`'s finger segment (so the fingers pass through them), opened
    /// to match the rings' distance across that axis, blades pointing as
    /// close to `blades_toward` (world) as the rings allow; holds it still
    /// there for `hold` seconds and lets go. Nothing joins scissors and hand:
    /// from then on only contact and friction keep them on the fingers.
    Fit {
        /// Object name (a `scissors` object).
        object: String,
        /// Location that ring `a` goes onto.
        ring_a: String,
        /// Location that ring `b` goes onto.
        ring_b: String,
        /// Direction the blades should point (world, need not be unit).
        blades_toward: nalgebra::Vector3<f64>,
        /// How long the operator holds the scissors still before letting go (s).
        hold: f64,
        /// Depth of ring `a`'s and ring `b`'s centres below their locations'
        /// surface points, along the inward normals (m): a finger's radius
        /// puts the ring centre on the finger's axis; a negative depth puts
        /// it outside the surface (between two fingers sharing one ring).
        ring_inset: [f64; 2],
    },
    /// Seats an object in the hand: joins the point `point` of the object
    /// (its frame; the object's first body) to robot link `link` with a ball
    /// joint where that point is now. The object turns about that point,
    /// driven by whatever touches it, but cannot leave it: a stand-in for a
    /// grip the simulated hand cannot form (e.g. a chopstick's rear end
    /// resting in the web between thumb and fingers).
    Attach {
        /// Object name.
        object: String,
        /// Point in the object's frame (m).
        point: nalgebra::Point3<f64>,
        /// Robot link name.
        link: String,
        /// Viscous friction about every free axis (N·m·s/rad).
        damping: f64,
        /// Which joint.
        joint: Seat,
    },
    /// Takes an object out of the world.
    Remove {
        /// Object name.
        object: String,
    },
}

impl Action {
    /// The action's name as in scenario files (`place`, `press`, `fit`,
    /// `attach`, `remove`).
    pub fn name(&self) -> &'static str {
        match self {
            Action::Place { .. } => "place",
            Action::Press { .. } => "press",
            Action::Fit { .. } => "fit",
            Action::Attach { .. } => "attach",
            Action::Remove { .. } => "remove",
        }
    }

    /// What it acts on: the object's name, or for `press` the hand
    /// location pressed.
    pub fn target(&self) -> &str {
        match self {
            Action::Place { object, .. }
            | Action::Fit { object, .. }
            | Action::Attach { object, .. }
            | Action::Remove { object } => object,
            Action::Press { location, .. } => location,
        }
    }

    /// Whether it holds `object` and later lets go of it (`place`, `fit`).
    pub fn holds(&self, object: &str) -> bool {
        matches!(self, Action::Place { .. } | Action::Fit { .. }) && self.target() == object
    }
}

/// The joint an `attach` step makes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Seat {
    /// A ball joint: the object turns freely about the point.
    Ball,
    /// A hinge about an axis (world, at the time of attaching).
    Hinge(nalgebra::Vector3<f64>),
    /// A weld: no free axis.
    Weld,
}

/// One step of the operator's script.
#[derive(Debug, Clone, PartialEq)]
pub struct OperatorStep {
    /// When.
    pub trigger: Trigger,
    /// What.
    pub action: Action,
}
