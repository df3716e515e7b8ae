//! The scripted operator at run time: firing steps, holding placed objects,
//! pressing with a probe, removing objects.

use nalgebra::{Unit, Vector3};
use rapier3d::prelude::*;

use super::{BodyKind, Probe, Sim};
use crate::SimError;
use crate::convert::{pose_to, vec_from, vec_to};
use crate::objects::Hold;
use crate::scenario::{Action, Placement, Trigger};

/// Gap left between the probe and the surface when a press starts (m).
const PROBE_GAP: f64 = 2e-4;
/// Probe mass (kg).
const PROBE_MASS: f64 = 0.02;
/// Lateral stiffness (N/m) keeping the probe on its press line, lowered for
/// long physics steps: the spring is explicit (applied once per step), so
/// its natural frequency stays at or below `0.5 / physics_dt`.
const PROBE_LATERAL_STIFFNESS: f64 = 2000.0;

impl Sim {
    /// Tells the operator that the task runner entered SAEN state `state`:
    /// steps triggered by [`Trigger::OnEnterState`] for it fire after their delay.
    pub fn state_entered(&mut self, state: &str) {
        let now = self.time();
        for p in &mut self.operator {
            if let Trigger::OnEnterState { state: s, delay } = &p.step.trigger
                && s == state
                && !p.done
                && p.fire_at.is_none()
            {
                p.fire_at = Some(now + delay);
            }
        }
    }

    /// The operator's steps carried out so far, in order.
    pub fn operator_log(&self) -> &[super::OperatorDone] {
        &self.operator_log
    }

    /// Step `i` of the operator's script.
    pub fn operator_step(&self, i: usize) -> Option<&crate::scenario::OperatorStep> {
        self.operator.get(i).map(|p| &p.step)
    }

    pub(crate) fn run_operator(&mut self) -> Result<(), SimError> {
        let t = self.time();
        for i in 0..self.operator.len() {
            let p = &self.operator[i];
            if p.done {
                continue;
            }
            let due = match &p.step.trigger {
                Trigger::At(at) => t + 1e-9 >= *at,
                Trigger::OnEnterState { .. } => p.fire_at.is_some_and(|f| t + 1e-9 >= f),
            };
            if due {
                self.operator[i].done = true;
                // Each step fires once, so the log never outgrows its capacity.
                self.operator_log.push(super::OperatorDone { t, step: i });
                let action = self.operator[i].step.action.clone();
                self.perform(&action)?;
            }
        }
        self.update_holds()?;
        self.retire_probes();
        Ok(())
    }

    fn perform(&mut self, action: &Action) -> Result<(), SimError> {
        let t = self.time();
        match action {
            Action::Place {
                object,
                at,
                hold,
                stiffness,
            } => {
                let i = self.object_index(object)?;
                self.set_present(i, true);
                // Resolved once: the operator holds the object still in the
                // world while the hand closes on it.
                let pose = self.resolve(at)?;
                self.objects[i].hold = Some(Hold {
                    at: Placement::World(pose),
                    until: t + hold.max(0.0),
                    stiffness: *stiffness,
                    springs: Vec::new(),
                });
                self.place(i, true)?;
                if let Some(k) = stiffness {
                    self.hold_by_spring(i, *k);
                }
            }
            Action::Press {
                location,
                force,
                duration,
                radius,
            } => self.start_press(location, *force, t + duration, *radius)?,
            Action::Fit {
                object,
                ring_a,
                ring_b,
                blades_toward,
                hold,
                ring_inset,
            } => self.fit_scissors(object, [ring_a, ring_b], blades_toward, *hold, *ring_inset)?,
            Action::Attach {
                object,
                point,
                link,
                damping,
                joint,
            } => self.attach(object, point, link, *damping, *joint)?,
            Action::Remove { object } => {
                let i = self.object_index(object)?;
                self.objects[i].hold = None;
                self.set_present(i, false);
            }
        }
        Ok(())
    }

    /// Moves object `i` to its hold pose; `teleport` sets the pose at once
    /// (and zeroes velocities), otherwise it is the next kinematic target.
    pub(crate) fn place(&mut self, i: usize, teleport: bool) -> Result<(), SimError> {
        let Some(hold) = self.objects[i].hold.clone() else {
            return Ok(());
        };
        let pose = self.resolve(&hold.at)?;
        self.objects[i].pose = pose;
        let kinematic = self.time() < hold.until && hold.stiffness.is_none();
        for (_, h, offset) in self.objects[i].bodies.clone() {
            let Some(rb) = self.world.bodies.get_mut(h) else {
                continue;
            };
            let target = pose_to(&(pose * offset));
            if teleport {
                rb.set_body_type(
                    if kinematic {
                        RigidBodyType::KinematicPositionBased
                    } else {
                        RigidBodyType::Dynamic
                    },
                    true,
                );
                rb.set_position(target, true);
                rb.set_linvel(rapier3d::math::Vector::ZERO, true);
                rb.set_angvel(rapier3d::math::Vector::ZERO, true);
            } else {
                rb.set_next_kinematic_position(target);
            }
        }
        Ok(())
    }

    fn update_holds(&mut self) -> Result<(), SimError> {
        let t = self.time();
        for i in 0..self.objects.len() {
            let Some(hold) = self.objects[i].hold.clone() else {
                continue;
            };
            if t + 1e-9 >= hold.until {
                self.objects[i].hold = None;
                self.let_go_of_spring(&hold.springs);
                for (_, h, _) in &self.objects[i].bodies {
                    if let Some(rb) = self.world.bodies.get_mut(*h)
                        && !rb.is_dynamic()
                    {
                        rb.set_body_type(RigidBodyType::Dynamic, true);
                    }
                }
                self.note_released(i);
            } else if hold.stiffness.is_none()
                && (matches!(hold.at, Placement::AtLocation { .. })
                    || self.objects[i].bodies.is_empty())
            {
                self.place(i, false)?;
            }
        }
        Ok(())
    }

    /// Shows or hides object `i` (disabled bodies neither move nor collide).
    pub(crate) fn set_present(&mut self, i: usize, present: bool) {
        self.objects[i].present = present;
        for (_, h, _) in &self.objects[i].bodies {
            if let Some(rb) = self.world.bodies.get_mut(*h) {
                rb.set_enabled(present);
            }
        }
    }

    /// World press line of a location: (surface point, outward normal).
    fn press_line(
        &self,
        loc: &saen_model::Location,
    ) -> Option<(nalgebra::Point3<f64>, Unit<Vector3<f64>>)> {
        let link = self.link_world(loc.link)?;
        Some((
            link * loc.point,
            Unit::new_normalize(link.rotation * loc.normal.as_ref()),
        ))
    }

    fn start_press(
        &mut self,
        location: &str,
        force: f64,
        until: f64,
        radius: f64,
    ) -> Result<(), SimError> {
        let loc = self.location(location)?.clone();
        let Some((p, n)) = self.press_line(&loc) else {
            return Ok(());
        };
        let center = p + n.as_ref() * (radius + PROBE_GAP);
        let volume = 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
        let body = self.world.insert_body(
            RigidBodyBuilder::dynamic()
                .translation(vec_to(&center.coords))
                .gravity_scale(0.0)
                .lock_rotations()
                .can_sleep(false)
                .build(),
        );
        let collider = ColliderBuilder::ball(radius as f32)
            .density((PROBE_MASS / volume) as f32)
            .friction(0.0)
            .build();
        self.world.insert_collider(collider, Some(body));
        self.probe_count += 1;
        let id = self.register(
            format!("operator/probe{}", self.probe_count),
            BodyKind::Probe,
            body,
        );
        self.probes.push(Probe {
            body,
            id,
            location: loc,
            force,
            until,
        });
        Ok(())
    }

    pub(crate) fn apply_probes(&mut self) {
        for k in 0..self.probes.len() {
            let probe = self.probes[k].clone();
            let Some((p, n)) = self.press_line(&probe.location) else {
                continue;
            };
            let Some(rb) = self.world.bodies.get_mut(probe.body) else {
                continue;
            };
            let x = crate::convert::point_from(rb.translation());
            let v = vec_from(rb.linvel());
            let lateral = |w: Vector3<f64>| w - n.as_ref() * n.dot(&w);
            let e = lateral(x - p);
            let omega = (PROBE_LATERAL_STIFFNESS / PROBE_MASS)
                .sqrt()
                .min(0.5 / self.config.physics_dt);
            let (k, c) = (PROBE_MASS * omega * omega, 2.0 * PROBE_MASS * omega);
            let f = -n.as_ref() * probe.force - e * k - lateral(v) * c;
            rb.reset_forces(true);
            rb.add_force(vec_to(&f), true);
        }
    }

    fn retire_probes(&mut self) {
        let t = self.time();
        let (done, keep): (Vec<Probe>, Vec<Probe>) = std::mem::take(&mut self.probes)
            .into_iter()
            .partition(|p| t + 1e-9 >= p.until);
        self.probes = keep;
        for p in done {
            self.world.remove_body(p.body);
            self.unregister(p.body);
            let _ = p.id;
        }
    }
}
