//! Building a [`Runner`]: one controller per State (so that switching State
//! allocates nothing), touch readouts for every task location, joint
//! controllers.

use std::sync::Arc;

use nalgebra::{Point3, Vector6};
use saen_control::joint::{
    JointController, JointState, PiVelocity, ServoIntegrator, effective_inertia,
};
use saen_control::{ControlConfig, ControlPoint, Controller, Reference, Site, Solver};
use saen_model::{Kinematics, Location};
use saen_touch::{ReadoutConfig, TouchReadouts};

use super::{RunError, RunStats, Runner, StateCtl};
use crate::plant::Plant;
use crate::{ForceReading, PointReference, StateId, Task, TaskLocation};

/// Settings of a run beyond the task file.
#[derive(Debug, Clone, PartialEq)]
pub struct RunnerOptions {
    /// How touch readouts are taken (footprint radius …).
    pub readout: ReadoutConfig,
    /// Bandwidth of the arm's PI velocity loops (rad/s): `K_p = ω·I` with `I`
    /// each DOF's effective inertia at the start posture.
    pub pi_bandwidth: f64,
    /// Integral rate of the PI loops (1/s): `K_i = K_p·rate`.
    pub pi_integral_rate: f64,
    /// Joint-reading failures in a row after which the run stops.
    pub max_bad_readings: u32,
}

impl Default for RunnerOptions {
    fn default() -> Self {
        Self {
            readout: ReadoutConfig::default(),
            pi_bandwidth: 40.0,
            pi_integral_rate: 10.0,
            max_bad_readings: 20,
        }
    }
}

fn site(loc: &TaskLocation, named: bool) -> Site {
    if named {
        Site::Location {
            name: loc.name.clone(),
            point: loc.point,
            normal: loc.normal,
        }
    } else {
        Site::Body {
            point: loc.point,
            normal: Some(loc.normal),
        }
    }
}

fn setup_err(task: &Task, id: StateId, e: impl std::fmt::Display) -> RunError {
    RunError::Setup {
        state: task.state(id).name.clone(),
        message: e.to_string(),
    }
}

fn controllers(task: &Task) -> Result<Vec<StateCtl>, RunError> {
    let s = &task.settings;
    let config = ControlConfig {
        period: s.period,
        solver: match s.damping {
            Some(lambda) => Solver::Damped { lambda },
            None => Solver::default(),
        },
        enforce_limits: true,
        conflict_threshold: s.conflict_threshold.unwrap_or(f64::INFINITY),
        contact_stiffness: s.skin_stiffness,
    };
    let mut out = Vec::with_capacity(task.states.len());
    for id in task.state_ids() {
        let mut c = Controller::new(Arc::clone(&task.robot.model), config)
            .map_err(|e| setup_err(task, id, e))?;
        let mut points = Vec::new();
        let mut force_locs = Vec::new();
        let mut cps = Vec::new();
        for p in &task.state(id).action.points {
            let loc = task.locations.get(p.at);
            let named = task.robot.hand.location(&loc.name).is_some();
            // A placeholder reference; the real one is set when the State starts.
            let reference = match p.reference {
                PointReference::Force { .. } => {
                    force_locs.push(p.at);
                    Reference::force(0.0)
                }
                _ => Reference::Velocity {
                    twist: Vector6::zeros(),
                },
            };
            let cp = ControlPoint::new(site(loc, named), reference).with_weight(p.weight());
            cps.push(cp);
            points.push(p.at);
        }
        // Planned once (one by one is quadratic in a State's points).
        c.add_points(cps).map_err(|e| setup_err(task, id, e))?;
        let n_force = force_locs.len();
        out.push(StateCtl {
            controller: c,
            points,
            force_locs,
            force_in: vec![f64::NAN; n_force],
        });
    }
    Ok(out)
}

fn readouts(
    task: &Task,
    config: &ReadoutConfig,
) -> Result<(Option<TouchReadouts>, Vec<Option<saen_touch::LocationId>>), RunError> {
    let hand = &task.robot.hand;
    if hand.taxels.is_empty() {
        return Ok((None, vec![None; task.locations.len()]));
    }
    let mut r = TouchReadouts::new(hand, *config).map_err(|e| RunError::Setup {
        state: String::new(),
        message: format!("touch readouts: {e}"),
    })?;
    let mut ids = Vec::with_capacity(task.locations.len());
    for loc in task.locations.items() {
        let id = match r.location(&loc.name) {
            Ok(id) => id,
            Err(_) => {
                let l = Location {
                    name: loc.name.clone(),
                    link: loc.point.link,
                    point: loc.point.point,
                    normal: loc.normal,
                    generated: false,
                };
                r.add_location(&hand.taxels, &l)
                    .map_err(|e| RunError::Setup {
                        state: String::new(),
                        message: format!("touch readout at {}: {e}", loc.name),
                    })?
            }
        };
        ids.push(Some(id));
    }
    Ok((Some(r), ids))
}

impl Runner {
    /// Prepares a run of `task` on `plant` (which must be at its start
    /// posture: the PI gains use the inertia there).
    pub fn new(
        task: Task,
        plant: &mut dyn Plant,
        options: &RunnerOptions,
    ) -> Result<Self, RunError> {
        let model = std::sync::Arc::clone(&task.robot.model);
        let model = &model;
        let n = model.dof();
        let actuation = plant.actuation().to_vec();
        if actuation.len() != n {
            return Err(RunError::Mismatch {
                reason: format!(
                    "plant has {} DOFs, robot `{}` has {n}",
                    actuation.len(),
                    model.name()
                ),
            });
        }
        let mut q = vec![0.0; n];
        let mut qdot = vec![0.0; n];
        plant.read(&mut q, &mut qdot)?;
        let mut kin = Kinematics::new(Arc::clone(model));
        kin.update(&q).map_err(|e| RunError::Sensor {
            cycles: 1,
            reason: e.to_string(),
        })?;
        let period = task.settings.period;
        let inertia = effective_inertia(&kin);
        let kp: Vec<f64> = inertia
            .iter()
            .map(|i| options.pi_bandwidth * i.max(1e-6))
            .collect();
        let ki: Vec<f64> = kp.iter().map(|k| k * options.pi_integral_rate).collect();
        let err = |e: saen_control::ControlError| RunError::Setup {
            state: String::new(),
            message: e.to_string(),
        };
        let mut pi = PiVelocity::with_gains(model, kp, ki, period)
            .map_err(err)?
            .with_inertia(inertia);
        let mut servo = ServoIntegrator::new(model, period).map_err(err)?;
        let state = JointState { q: &q, qdot: &qdot };
        servo.reset(state);
        pi.reset(state);
        let (readouts, touch_ids) = readouts(&task, &options.readout)?;
        let states = controllers(&task)?;
        let max_points = task
            .states
            .iter()
            .map(|s| s.action.points.len())
            .max()
            .unwrap_or(0);
        let nl = task.locations.len();
        let start = task.start;
        let n_states = task.states.len();
        Ok(Self {
            states,
            kin,
            readouts,
            touch_ids,
            last_scan: None,
            forces: vec![ForceReading::NoData; nl],
            positions: vec![Point3::origin(); nl],
            pos_cmd: q.clone(),
            eff_cmd: vec![0.0; n],
            cmd: q.clone(),
            q,
            qdot,
            servo,
            pi,
            actuation,
            current: start,
            max_bad_readings: options.max_bad_readings,
            entered_at: 0.0,
            trajectories: Vec::with_capacity(max_points),
            pending_signals: Vec::new(),
            signals: Vec::new(),
            trace: Vec::new(),
            stats: RunStats {
                time_in_state: vec![0.0; n_states],
                entries: vec![0; n_states],
                ..RunStats::default()
            },
            finished: false,
            started: false,
            bad_readings: 0,
            now: plant.time(),
            task,
        })
    }
}
