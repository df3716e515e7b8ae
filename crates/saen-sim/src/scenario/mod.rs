//! Scenarios: what is in the world besides the robot, and what the operator
//! does. A [`Scenario`] is plain data; [`Scenario::from_toml`] reads one
//! from a file (see [`file`] for the format), or build one in code.
//!
//! All poses are in the **world frame** (z up) unless said otherwise; a
//! pose relative to a hand location is in that location's frame, which has
//! the location's link axes and its origin at the location point.

mod file;
mod metrics;
mod names;
mod objects;
mod operator;
mod outcomes;
mod sweep;
mod validate;

pub use file::SCENARIO_KEYS;
pub use metrics::{BodyPointSpec, MetricKind, MetricSpec};
pub use objects::{
    Material, ObjectKind, ObjectSpec, PaperSpec, Part, ScissorsSpec, SpongeSpec, StaticBody,
};
pub use operator::{Action, OperatorStep, Seat, Trigger};
pub use outcomes::{OutcomeSpec, Statistic};
pub use sweep::{Interval, PlacementRange, Sample, SweepSpec, Variant, uniform};
pub use validate::UnknownState;

use nalgebra::IsometryMatrix3;

/// Where something is put: a world pose, or a pose in a hand location's frame.
#[derive(Debug, Clone, PartialEq)]
pub enum Placement {
    /// A pose in the world frame.
    World(IsometryMatrix3<f64>),
    /// A pose in the frame of a hand location (the location's link axes,
    /// origin at the location point), e.g. "2 cm in front of `index.tip`".
    AtLocation {
        /// Location name (`index.tip`, `palm.center`, …).
        location: String,
        /// Pose of the object in the location frame.
        offset: IsometryMatrix3<f64>,
    },
}

impl Default for Placement {
    fn default() -> Self {
        Placement::World(IsometryMatrix3::identity())
    }
}

/// The robot of a scenario: which one, where its base is, its first posture.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSetup {
    /// Shipped robot name or path, as `saen_model::Robot::load` takes it.
    pub name: String,
    /// World pose of the robot's base (root link) frame.
    pub base: IsometryMatrix3<f64>,
    /// Initial joint positions by DOF name (rad or m); DOFs not listed start
    /// at their neutral value (0 clamped into the limits).
    pub initial: Vec<(String, f64)>,
}

impl Default for RobotSetup {
    fn default() -> Self {
        Self {
            name: "right-hand".into(),
            base: IsometryMatrix3::identity(),
            initial: Vec::new(),
        }
    }
}

/// A whole scenario.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Scenario {
    /// Name (for messages and records).
    pub name: String,
    /// The robot.
    pub robot: RobotSetup,
    /// Named materials; `skin` is the robot's surface if present.
    pub materials: Vec<Material>,
    /// The fixed environment (table, walls).
    pub environment: Vec<StaticBody>,
    /// Movable objects.
    pub objects: Vec<ObjectSpec>,
    /// The scripted operator, in file order.
    pub operator: Vec<OperatorStep>,
    /// Task metrics to compute while running.
    pub metrics: Vec<MetricSpec>,
    /// Ranges the variants of a sweep are drawn from (`[sweep]`).
    pub sweep: SweepSpec,
    /// What counts as success (`[[outcomes]]`), judged by `saen run` and
    /// `saen sweep` alike.
    pub outcomes: Vec<OutcomeSpec>,
    /// Contact-solver settings this scene needs (`[physics]`); unset keys keep
    /// the [`SimConfig`](crate::SimConfig) given to [`Sim::new`](crate::Sim::new).
    pub physics: PhysicsSpec,
}

/// `[physics]`: rapier solver settings a scene overrides (`docs/sim.md`).
/// Each `None` keeps the [`SimConfig`](crate::SimConfig) value.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhysicsSpec {
    /// Substeps per physics step ([`SimConfig::solver_iterations`](crate::SimConfig::solver_iterations)).
    pub substeps: Option<usize>,
    /// PGS sweeps of the biased pass per substep
    /// ([`SimConfig::pgs_iterations`](crate::SimConfig::pgs_iterations)).
    pub pgs_iterations: Option<usize>,
    /// Sweeps of the relax pass per substep, the only pass that solves
    /// friction unless `friction_in_bias_pass`
    /// ([`SimConfig::friction_iterations`](crate::SimConfig::friction_iterations)).
    pub friction_iterations: Option<usize>,
    /// Whether friction is also solved, with its anchor bias, in the biased
    /// pass ([`SimConfig::friction_in_bias_pass`](crate::SimConfig::friction_in_bias_pass)).
    pub friction_in_bias_pass: Option<bool>,
}

impl PhysicsSpec {
    /// `config` with this scene's overrides applied.
    pub fn apply(&self, mut config: crate::SimConfig) -> crate::SimConfig {
        if let Some(n) = self.substeps {
            config.solver_iterations = n;
        }
        if let Some(n) = self.pgs_iterations {
            config.pgs_iterations = n;
        }
        if let Some(n) = self.friction_iterations {
            config.friction_iterations = n;
        }
        if let Some(b) = self.friction_in_bias_pass {
            config.friction_in_bias_pass = b;
        }
        config
    }
}

impl Scenario {
    /// A scenario with only a robot at the world origin.
    pub fn robot_only(robot: &str) -> Self {
        Self {
            name: robot.to_string(),
            robot: RobotSetup {
                name: robot.to_string(),
                ..RobotSetup::default()
            },
            ..Self::default()
        }
    }

    /// A material by name.
    pub fn material(&self, name: &str) -> Option<&Material> {
        self.materials.iter().find(|m| m.name == name)
    }
}
