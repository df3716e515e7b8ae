//! [`SimConfig`]: physics step, solver, contact softness, servo tuning and
//! sanity limits. The defaults are the values the tests were tuned and
//! measured with (see `docs/sim.md`).

use crate::SimError;

/// How the finger servos (RC-servo-like position loops) are tuned.
///
/// Each servo is a spring-damper toward the commanded angle, saturated at the
/// joint's URDF effort limit and slewed at its URDF velocity limit, like an RC
/// servo's internal loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoConfig {
    /// Angle error (rad) at which the servo reaches its torque limit; the
    /// stiffness is `effort / saturation_error` (N·m/rad).
    pub saturation_error: f64,
    /// Damping ratio of the servo loop on the joint's own reflected inertia
    /// (the damping is `2 ζ √(k I)`, with `I` the DOF's inertia at the initial
    /// posture).
    pub damping_ratio: f64,
    /// Whether the servo's set point moves toward the command at no more
    /// than the joint's URDF velocity limit.
    pub slew_limited: bool,
}

impl Default for ServoConfig {
    fn default() -> Self {
        Self {
            saturation_error: 0.05,
            damping_ratio: 1.0,
            slew_limited: true,
        }
    }
}

/// Contact compliance of the skin and of ordinary objects.
///
/// rapier's contacts are soft constraints: a spring of natural frequency `f`
/// on the contact's effective mass `m`, so a steady force `F` sinks about
/// `F / (m (2π f)²)`. The frequency is the knob; see `docs/sim.md` for the
/// measured sink.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactConfig {
    /// Natural frequency of contacts between two moving bodies (Hz).
    pub frequency: f64,
    /// Natural frequency of contacts with a fixed body (Hz).
    pub static_frequency: f64,
    /// Damping ratio of the contact springs.
    pub damping_ratio: f64,
}

impl Default for ContactConfig {
    fn default() -> Self {
        Self {
            frequency: 240.0,
            static_frequency: 480.0,
            damping_ratio: 5.0,
        }
    }
}

/// Simulator settings.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// Physics step (s). [`Sim::step`](crate::Sim::step) runs as many of
    /// these as fit in the control period it is given. The default, 5 ms,
    /// is the control period: collision detection runs at 200 Hz, the
    /// dynamics at `physics_dt / solver_iterations` (1.25 ms substeps).
    pub physics_dt: f64,
    /// Solver iterations (rapier substeps) per physics step. Each one
    /// rebuilds the multibodies' mass matrices, the dominant cost.
    pub solver_iterations: usize,
    /// Constraint-solver (PGS) sweeps per substep. Cheap next to a substep;
    /// the second sweep halves the welds' angular error (`docs/sim.md`).
    pub pgs_iterations: usize,
    /// Sweeps of rapier's relax pass per substep
    /// (`num_internal_stabilization_iterations`). Unless
    /// `friction_in_bias_pass`, friction is solved only there, so this is
    /// the friction sweep count; rapier's default is 1.
    pub friction_iterations: usize,
    /// Whether friction is also solved in the biased pass, where its
    /// tangential anchor bias pulls leftover slip back (rapier's default:
    /// false).
    pub friction_in_bias_pass: bool,
    /// One multibody per kinematic chain: the chains hanging from the
    /// robot's root and from each palm (fingers, thumb, a palm-joint
    /// sub-tree, the arms of a dual-arm robot) are multibodies of their own,
    /// welded to the palm by a fixed impulse joint (exact on a fixed root).
    /// Much cheaper than one multibody for the whole robot; `false` builds
    /// the single multibody (for comparison).
    pub multibody_per_chain: bool,
    /// Gravity in the world frame (m/s², z up).
    pub gravity: [f64; 3],
    /// Contact compliance.
    pub contacts: ContactConfig,
    /// Finger servo tuning.
    pub servo: ServoConfig,
    /// Reflected rotor inertia of the effort-driven (arm) joints per N·m of
    /// their URDF effort limit (kg·m² per N·m): a geared joint's motor inertia
    /// times the gear ratio squared, which URDFs do not carry. 0.005 gives
    /// 0.6 kg·m² on a 120 N·m shoulder and 0.05 kg·m² on a 10 N·m wrist roll,
    /// the order of harmonic-drive arms; without it the wrist is too light to
    /// hold with a 5 ms velocity loop. Servo (finger) joints get none.
    pub armature_per_effort: f64,
    /// Friction coefficient of the robot's skin (combined with an object's by
    /// averaging).
    pub skin_friction: f64,
    /// A body faster than this (m/s) ends the run with
    /// [`SimError::BlowUp`].
    pub max_speed: f64,
    /// A body spinning faster than this (rad/s) ends the run.
    pub max_angular_speed: f64,
    /// A contact force on one link or body larger than this (N) ends the run.
    pub max_contact_force: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            physics_dt: 0.005,
            solver_iterations: 4,
            pgs_iterations: 2,
            friction_iterations: 1,
            friction_in_bias_pass: false,
            multibody_per_chain: true,
            gravity: [0.0, 0.0, -9.81],
            contacts: ContactConfig::default(),
            servo: ServoConfig::default(),
            armature_per_effort: 0.005,
            skin_friction: 1.0,
            max_speed: 50.0,
            max_angular_speed: 500.0,
            max_contact_force: 2000.0,
        }
    }
}

impl SimConfig {
    /// Checks every value; the first bad one is reported.
    pub fn validate(&self) -> Result<(), SimError> {
        let positive = [
            ("physics_dt", self.physics_dt),
            ("contacts.frequency", self.contacts.frequency),
            ("contacts.static_frequency", self.contacts.static_frequency),
            ("servo.saturation_error", self.servo.saturation_error),
            ("max_speed", self.max_speed),
            ("max_angular_speed", self.max_angular_speed),
            ("max_contact_force", self.max_contact_force),
        ];
        let non_negative = [
            ("contacts.damping_ratio", self.contacts.damping_ratio),
            ("servo.damping_ratio", self.servo.damping_ratio),
            ("armature_per_effort", self.armature_per_effort),
            ("skin_friction", self.skin_friction),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(SimError::BadConfig {
                    what: format!("`{name}` must be > 0, found {v}"),
                });
            }
        }
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(SimError::BadConfig {
                    what: format!("`{name}` must be ≥ 0, found {v}"),
                });
            }
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return Err(SimError::BadConfig {
                what: "`gravity` must be finite".into(),
            });
        }
        if self.solver_iterations == 0 || self.pgs_iterations == 0 || self.friction_iterations == 0
        {
            return Err(SimError::BadConfig {
                what: "`solver_iterations`, `pgs_iterations` and `friction_iterations` must be ≥ 1"
                    .into(),
            });
        }
        Ok(())
    }
}
