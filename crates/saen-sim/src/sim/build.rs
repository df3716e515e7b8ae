//! [`Sim::new`]: the world from a robot, a scenario and a configuration.

use std::collections::HashMap;

use nalgebra::IsometryMatrix3;
use rapier3d::prelude::*;
use saen_config::did_you_mean;
use saen_model::Robot;

use super::{BodyKind, PendingStep, Sim};
use crate::contacts::LinkContacts;
use crate::hooks::Hooks;
use crate::objects::{build_object, build_static};
use crate::robot::build::{actuation_of, build_robot};
use crate::scenario::{Placement, Scenario};
use crate::{SimConfig, SimError};

fn integration_parameters(config: &SimConfig) -> IntegrationParameters {
    let mut p = IntegrationParameters {
        dt: config.physics_dt as f32,
        num_solver_iterations: config.solver_iterations,
        num_internal_pgs_iterations: config.pgs_iterations,
        num_internal_stabilization_iterations: config.friction_iterations,
        friction_in_bias_pass: config.friction_in_bias_pass,
        ..IntegrationParameters::default()
    };
    p.contact_softness = SpringCoefficients::new(
        config.contacts.frequency as f32,
        config.contacts.damping_ratio as f32,
    );
    p.static_contact_softness = SpringCoefficients::new(
        config.contacts.static_frequency as f32,
        config.contacts.damping_ratio as f32,
    );
    // Contacts are re-computed every step: recycling (default drift 5 cm)
    // would leave touch readings stale at hand scale.
    p.contact_recycling = false;
    p
}

impl Sim {
    /// Builds the world: the robot at the scenario's base pose and initial
    /// posture, the environment, the objects present from the start, and the
    /// operator's script. `robot` is the robot the scenario names (load it
    /// with `Robot::load(&scenario.robot.name)`).
    /// The scenario's `[physics]` overrides `config`'s solver settings.
    pub fn new(robot: &Robot, scenario: &Scenario, config: SimConfig) -> Result<Sim, SimError> {
        let config = scenario.physics.apply(config);
        config.validate()?;
        let mut world = PhysicsWorld::new();
        world.gravity = crate::convert::vec_to(&config.gravity.into());
        world.integration_parameters = integration_parameters(&config);
        let mut config = config;
        if let Some(skin) = scenario.material("skin") {
            config.skin_friction = skin.friction;
        }

        let (plant, excluded) = build_robot(&mut world, robot, &scenario.robot.base, &config)?;
        let mut hooks = Hooks::default();
        for (a, b) in excluded {
            hooks.exclude(a, b);
        }
        let q0 = initial_posture(robot, scenario)?;
        let nlinks = robot.model.links().len();
        let mut sim = Sim {
            actuation: actuation_of(robot),
            config,
            world,
            hooks,
            robot: robot.clone(),
            plant,
            bodies: Vec::new(),
            body_index: HashMap::new(),
            objects: Vec::new(),
            operator: scenario
                .operator
                .iter()
                .map(|s| PendingStep {
                    step: s.clone(),
                    fire_at: None,
                    done: false,
                })
                .collect(),
            operator_log: Vec::with_capacity(scenario.operator.len()),
            probes: Vec::new(),
            probe_count: 0,
            steps: 0,
            pending: 0.0,
            contacts: vec![LinkContacts::default(); nlinks],
            stopped: None,
            metrics: Vec::new(),
        };
        let robot_bodies: Vec<_> = sim.plant.bodies.clone();
        for (k, (body, _)) in sim.plant.link_body.clone().iter().enumerate() {
            if sim.body_index.contains_key(body) {
                continue;
            }
            let link = crate::robot::build::link_id(&sim.robot.model, k);
            let name = sim.robot.model.link(link).name.clone();
            sim.register(name, BodyKind::Link(link), *body);
        }
        debug_assert_eq!(robot_bodies.len(), sim.bodies.len());
        sim.plant.set_posture(&mut sim.world, &q0);
        let servo = sim.config.servo;
        let armature = sim.config.armature_per_effort;
        sim.plant.tune_actuators(&mut sim.world, &servo, armature);
        sim.plant.release_mounts(&mut sim.world);

        for body in &scenario.environment {
            let material = body.material.as_deref().and_then(|m| scenario.material(m));
            let (h, _) = build_static(&mut sim.world, body, material)?;
            sim.register(body.name.clone(), BodyKind::Environment, h);
        }
        for spec in &scenario.objects {
            let material = spec.material.as_deref().and_then(|m| scenario.material(m));
            let pose = sim.resolve(&spec.placement)?;
            let (mut state, names) = build_object(&mut sim.world, spec, &pose, material)?;
            for ((id, h, _), name) in state.bodies.iter_mut().zip(names) {
                *id = sim.register(name, BodyKind::Object(spec.name.clone()), *h);
            }
            if let crate::scenario::ObjectKind::Sponge(s) = &spec.kind {
                for &c in &state.colliders {
                    sim.hooks.set_soft(c, s.stiffness_scale);
                }
            }
            sim.objects.push(state);
            if !spec.present {
                let last = sim.objects.len() - 1;
                sim.set_present(last, false);
            }
        }
        sim.check_operator()?;
        sim.refresh();
        sim.resolve_metrics(&scenario.metrics)?;
        Ok(sim)
    }

    /// World pose of a placement, with the robot as it is now.
    pub(crate) fn resolve(&self, at: &Placement) -> Result<IsometryMatrix3<f64>, SimError> {
        match at {
            Placement::World(p) => Ok(*p),
            Placement::AtLocation { location, offset } => {
                Ok(self.location_pose(location)? * offset)
            }
        }
    }

    /// Checks the names the operator's script uses.
    fn check_operator(&self) -> Result<(), SimError> {
        use crate::scenario::Action;
        for p in &self.operator {
            match &p.step.action {
                Action::Place { object, at, .. } => {
                    self.object_index(object)?;
                    if let Placement::AtLocation { location, .. } = at {
                        self.location(location)?;
                    }
                }
                Action::Press { location, .. } => {
                    self.location(location)?;
                }
                Action::Fit {
                    object,
                    ring_a,
                    ring_b,
                    ..
                } => {
                    self.object_index(object)?;
                    self.location(ring_a)?;
                    self.location(ring_b)?;
                }
                Action::Attach { object, link, .. } => {
                    self.object_index(object)?;
                    self.link_id(link)?;
                }
                Action::Remove { object } => {
                    self.object_index(object)?;
                }
            }
        }
        Ok(())
    }
}

/// The scenario's initial posture in DOF order.
fn initial_posture(robot: &Robot, scenario: &Scenario) -> Result<Vec<f64>, SimError> {
    let model = &robot.model;
    let mut q = model.neutral_dofs();
    let names: Vec<&str> = model.dof_names().collect();
    for (name, value) in &scenario.robot.initial {
        let Some(i) = names.iter().position(|n| n == name) else {
            return Err(SimError::Unknown {
                kind: "DOF",
                name: name.clone(),
                suggestion: did_you_mean(name, names.iter().copied()).map(str::to_string),
            });
        };
        if !value.is_finite() {
            return Err(SimError::NonFiniteCommand {
                dof: i,
                joint: name.clone(),
                value: *value,
            });
        }
        q[i] = model.dof_limits()[i].clamp(*value);
    }
    Ok(q)
}
