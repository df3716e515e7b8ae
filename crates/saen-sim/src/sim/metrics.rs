//! Evaluating the scenario's task metrics on the running world.

use nalgebra::Point3;
use rapier3d::prelude::{ColliderHandle, RigidBodyHandle};

use super::Sim;
use crate::scenario::{MetricKind, MetricSpec};
use crate::{BodyId, SimError};

/// The frame a drift is measured in: a scenario body or a robot link.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Frame {
    Body(BodyId),
    Link(saen_model::LinkId),
}

/// A metric with its names resolved to bodies.
#[derive(Debug, Clone)]
pub(crate) enum MetricState {
    CutLength {
        paper: String,
    },
    Distance {
        a: (BodyId, Point3<f64>),
        b: (BodyId, Point3<f64>),
    },
    Lifted {
        body: BodyId,
        start_z: f64,
        height: f64,
    },
    Touching {
        body: RigidBodyHandle,
        with: Vec<RigidBodyHandle>,
    },
    /// `reference`: the point in `frame`'s frame when the operator let go
    /// of `object` (set by [`Sim::note_released`]).
    Drift {
        at: (BodyId, Point3<f64>),
        frame: Frame,
        object: Option<usize>,
        reference: Option<Point3<f64>>,
    },
    /// Index into `Sim::objects` of the object whose pivot it is.
    JointAngle {
        object: usize,
    },
}

impl MetricState {
    /// A drift metric's point in its frame body's frame now.
    fn in_frame(&self, sim: &Sim) -> Option<Point3<f64>> {
        let Self::Drift { at, frame, .. } = self else {
            return None;
        };
        let pf = match frame {
            Frame::Body(b) => sim.body_pose(*b)?,
            Frame::Link(l) => sim.link_world(*l)?,
        };
        let pa = sim.body_pose(at.0)?;
        Some(pf.inverse_transform_point(&(pa * at.1)))
    }

    fn take_reference(&mut self, sim: &Sim) {
        let now = self.in_frame(sim);
        if let Self::Drift { reference, .. } = self {
            *reference = now;
        }
    }
}

impl Sim {
    /// The operator let go of object `i`: drift metrics of its bodies start
    /// measuring from here.
    pub(crate) fn note_released(&mut self, i: usize) {
        let mut metrics = std::mem::take(&mut self.metrics);
        for (_, m) in &mut metrics {
            if matches!(m, MetricState::Drift { object: Some(o), .. } if *o == i) {
                m.take_reference(self);
            }
        }
        self.metrics = metrics;
    }

    fn metric_body(&self, name: &str) -> Result<BodyId, SimError> {
        self.body_id(name).ok_or_else(|| SimError::Unknown {
            kind: "body",
            name: name.to_string(),
            suggestion: saen_config::did_you_mean(
                name,
                self.bodies.iter().map(|b| b.name.as_str()),
            )
            .map(str::to_string),
        })
    }

    /// Resolves the scenario's metrics (after every body exists).
    pub(crate) fn resolve_metrics(&mut self, specs: &[MetricSpec]) -> Result<(), SimError> {
        let mut out = Vec::with_capacity(specs.len());
        for m in specs {
            let state = match &m.kind {
                MetricKind::CutLength { paper } => {
                    if self.paper(paper).is_none() {
                        return Err(SimError::Unknown {
                            kind: "paper object",
                            name: paper.clone(),
                            suggestion: None,
                        });
                    }
                    MetricState::CutLength {
                        paper: paper.clone(),
                    }
                }
                MetricKind::Distance { a, b } => MetricState::Distance {
                    a: (self.metric_body(&a.body)?, a.point),
                    b: (self.metric_body(&b.body)?, b.point),
                },
                MetricKind::Drift { at, frame } => {
                    let body = self.metric_body(&at.body)?;
                    // A robot link's own frame (`palm`) also where the
                    // simulator merged it into a parent's body.
                    let frame = match self.robot().model.link_id(frame) {
                        Some(l) => Frame::Link(l),
                        None => Frame::Body(self.metric_body(frame)?),
                    };
                    let object = self
                        .objects
                        .iter()
                        .position(|o| o.bodies.iter().any(|(id, _, _)| *id == body));
                    // Measured from the start unless the operator will hold it.
                    let held_later = object.is_some_and(|i| {
                        self.operator
                            .iter()
                            .any(|p| p.step.action.holds(&self.objects[i].spec.name))
                    });
                    let mut state = MetricState::Drift {
                        at: (body, at.point),
                        frame,
                        object,
                        reference: None,
                    };
                    if !held_later {
                        state.take_reference(self);
                    }
                    state
                }
                MetricKind::Lifted { body, height } => {
                    let id = self.metric_body(body)?;
                    let start_z = self.body_pose(id).map_or(0.0, |p| p.translation.vector.z);
                    MetricState::Lifted {
                        body: id,
                        start_z,
                        height: *height,
                    }
                }
                MetricKind::JointAngle { joint } => {
                    let found = self
                        .objects
                        .iter()
                        .position(|o| o.pivot.as_ref().is_some_and(|p| p.name == *joint));
                    let Some(object) = found else {
                        let names = self.objects.iter().filter_map(|o| o.pivot.as_ref());
                        return Err(SimError::Unknown {
                            kind: "object joint",
                            name: joint.clone(),
                            suggestion: saen_config::did_you_mean(
                                joint,
                                names.map(|p| p.name.as_str()),
                            )
                            .map(str::to_string),
                        });
                    };
                    MetricState::JointAngle { object }
                }
                MetricKind::Touching { body, with } => {
                    let h = |n: &str| self.metric_body(n).map(|id| self.bodies[id.0].handle);
                    MetricState::Touching {
                        body: h(body)?,
                        with: with.iter().map(|w| h(w)).collect::<Result<_, _>>()?,
                    }
                }
            };
            out.push((m.name.clone(), state));
        }
        self.metrics = out;
        Ok(())
    }

    fn touching(&self, a: RigidBodyHandle, b: RigidBodyHandle) -> bool {
        let colliders = |h: RigidBodyHandle| -> Vec<ColliderHandle> {
            self.world
                .bodies
                .get(h)
                .map(|rb| rb.colliders().to_vec())
                .unwrap_or_default()
        };
        let theirs = colliders(b);
        colliders(a).into_iter().any(|ca| {
            self.world.narrow_phase.contact_pairs_with(ca).any(|pair| {
                let other = if pair.collider1 == ca {
                    pair.collider2
                } else {
                    pair.collider1
                };
                theirs.contains(&other)
                    && pair
                        .solver_manifolds()
                        .iter()
                        .any(|m| m.points.iter().any(|p| p.data.impulse > 0.0))
            })
        })
    }

    /// The scenario's metrics now, in file order, as `(name, value)`.
    pub fn metrics(&self) -> Vec<(&str, f64)> {
        self.metrics
            .iter()
            .map(|(name, m)| {
                let v = match m {
                    MetricState::CutLength { paper } => {
                        self.paper(paper).map_or(f64::NAN, |p| p.cut_length())
                    }
                    MetricState::Distance { a, b } => {
                        match (self.body_pose(a.0), self.body_pose(b.0)) {
                            (Some(pa), Some(pb)) => ((pa * a.1) - (pb * b.1)).norm(),
                            _ => f64::NAN,
                        }
                    }
                    MetricState::Drift { reference, .. } => match (reference, m.in_frame(self)) {
                        (Some(r), Some(p)) => (p - r).norm(),
                        _ => f64::NAN,
                    },
                    MetricState::Lifted {
                        body,
                        start_z,
                        height,
                    } => self.body_pose(*body).map_or(0.0, |p| {
                        f64::from(u8::from(p.translation.vector.z > start_z + height))
                    }),
                    MetricState::Touching { body, with } => {
                        f64::from(u8::from(with.iter().all(|w| self.touching(*body, *w))))
                    }
                    MetricState::JointAngle { object } => self.objects[*object]
                        .pivot
                        .as_ref()
                        .and_then(|p| self.pivot_angle(p))
                        .unwrap_or(f64::NAN),
                };
                (name.as_str(), v)
            })
            .collect()
    }
}
