//! One-shot analysis requests (`saen solve`): joint positions, measured
//! forces and control points in, `θ̇`, `E`, rank and each point's share out.
//!
//! ```json
//! { "q": [...], "measured_force": {"index.tip": 0.4},
//!   "points": [
//!     { "at": "index.tip", "force": {"to": 1.0, "kf": [0.01, 0.01, 0.01, 0, 0, 0]} },
//!     { "at": {"link": "palm", "point": [0, 0, 0.05]}, "velocity": [0, 0, 0.01, 0, 0, 0] },
//!     { "at": "thumb.tip", "position": {"to": [0.3, 0.1, 0.9]}, "weight": [1, 1, 1, 0, 0, 0] } ],
//!   "options": { "limits": false } }
//! ```
//!
//! Each point has exactly one of `velocity` (6, base frame), `position`
//! (`to` 3 m, optional `rotation` 3×3 rows, optional `kp` 6 diagonal) or
//! `force` (`to` N, optional `kf` 6 diagonal, optional `measured` N for a
//! link + point site). `weight` (6) defaults to all ones. `at` is a location
//! name or `{"link", "point", "normal"?}`. `options`: `period` (s, default
//! 0.005), `damping` (λ; absent = exact), `rank_tolerance`,
//! `conflict_threshold`, `limits` (default true).
//!
//! serde reads the JSON (types, unknown fields); what each point *is* — its site,
//! reference kind, gains, weight, orientation — is decided by the same reader as a task
//! file's points ([`crate::point_reader`]), with the same checks and messages, at JSON
//! paths. Every problem of every point is reported at once.

use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

mod fields;
mod solved;

use nalgebra::Unit;
use saen_config::did_you_mean;
use saen_control::{
    ControlConfig, ControlError, ControlPoint, Controller, Reference, Site, Solver,
};
use saen_model::{BodyPoint, Robot};
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

pub use solved::Solved;

use crate::point_reader::{self, PointSpec};
use crate::runner::point::gain6;
use crate::{OrientationGoal, PointReference, PositionGoal};
use fields::{JsonPoint, Problems};

/// A whole request.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Request {
    /// Joint positions, DOF order.
    pub q: Vec<f64>,
    /// Measured normal force (N) per location name.
    #[serde(default)]
    pub measured_force: BTreeMap<String, f64>,
    /// The control points.
    pub points: Vec<PointRequest>,
    /// Solver and limit options.
    #[serde(default)]
    pub options: Options,
}

/// `options` of a request.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Options {
    /// Sampling period (s).
    pub period: Option<f64>,
    /// Damped least squares with this λ instead of the exact solve.
    pub damping: Option<f64>,
    /// Rank tolerance of the exact solve.
    pub rank_tolerance: Option<f64>,
    /// `E` above which a conflict is reported.
    pub conflict_threshold: Option<f64>,
    /// Apply joint limits (default true).
    pub limits: Option<bool>,
}

/// Where a requested point is.
#[derive(Debug, Clone, PartialEq)]
pub enum At {
    /// A named location.
    Location(String),
    /// A point on a link, optionally with an outward normal (link frame).
    Body {
        /// Link name.
        link: String,
        /// Point in the link frame (m).
        point: [f64; 3],
        /// Outward normal in the link frame.
        normal: Option<[f64; 3]>,
    },
}

impl fmt::Display for At {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            At::Location(n) => write!(f, "{n}"),
            At::Body { link, point, .. } => {
                write!(f, "{link}@[{}, {}, {}]", point[0], point[1], point[2])
            }
        }
    }
}

impl<'de> Deserialize<'de> for At {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct AtVisitor;
        impl<'de> Visitor<'de> for AtVisitor {
            type Value = At;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a location name or {\"link\": ..., \"point\": [x, y, z]}")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<At, E> {
                Ok(At::Location(v.to_string()))
            }
            fn visit_map<M: MapAccess<'de>>(self, mut map: M) -> Result<At, M::Error> {
                let (mut link, mut point, mut normal) = (None, None, None);
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "link" => link = Some(map.next_value::<String>()?),
                        "point" => point = Some(map.next_value::<[f64; 3]>()?),
                        "normal" => normal = Some(map.next_value::<[f64; 3]>()?),
                        other => {
                            return Err(de::Error::unknown_field(
                                other,
                                &["link", "point", "normal"],
                            ));
                        }
                    }
                }
                Ok(At::Body {
                    link: link.ok_or_else(|| de::Error::missing_field("link"))?,
                    point: point.ok_or_else(|| de::Error::missing_field("point"))?,
                    normal,
                })
            }
        }
        d.deserialize_any(AtVisitor)
    }
}

/// One requested control point.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointRequest {
    /// Where.
    pub at: At,
    /// Velocity reference (twist, base frame).
    pub velocity: Option<[f64; 6]>,
    /// Position reference.
    pub position: Option<PositionRequest>,
    /// Force reference.
    pub force: Option<ForceRequest>,
    /// Per-axis weights.
    pub weight: Option<[f64; 6]>,
}

/// `position` of a point.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionRequest {
    /// Target position, base frame (m).
    pub to: [f64; 3],
    /// Target orientation, rows of a rotation matrix (base frame).
    pub rotation: Option<[[f64; 3]; 3]>,
    /// Diagonal of `K_p` (1/s).
    pub kp: Option<[f64; 6]>,
}

/// `force` of a point.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceRequest {
    /// Reference normal force (N).
    pub to: f64,
    /// Diagonal of `K_f` (m/s per N).
    pub kf: Option<[f64; 6]>,
    /// Measured force (N) for a point without a location name.
    pub measured: Option<f64>,
}

/// What is wrong with a request.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RequestError {
    /// `q` has the wrong length.
    #[error("`q` has {got} values but the robot has {expected} DOF ({names})")]
    WrongQLength {
        /// DOF count.
        expected: usize,
        /// Values given.
        got: usize,
        /// DOF names in order.
        names: String,
    },
    /// A number is NaN or infinite.
    #[error("`{path}` is not finite")]
    NonFinite {
        /// Where, e.g. `q[2]`.
        path: String,
    },
    /// Points that do not read or do not resolve on the robot, every problem at once.
    #[error("{}", problems.join("\n"))]
    Points {
        /// One message per problem, each naming its JSON path (`points[2].weight`).
        problems: Vec<String>,
    },
    /// A measured force for a location with no force point.
    #[error(
        "`measured_force.\"{name}\"`: no force point at that location{}",
        hint(suggestion)
    )]
    UnusedForce {
        /// The key.
        name: String,
        /// A force point location with a close name.
        suggestion: Option<String>,
    },
    /// The controller refused the set-up or the cycle.
    #[error(transparent)]
    Control(#[from] ControlError),
}

fn hint(s: &Option<String>) -> String {
    s.as_ref()
        .map(|s| format!(" (did you mean `{s}`?)"))
        .unwrap_or_default()
}

fn finite(path: impl FnOnce() -> String, v: &[f64]) -> Result<(), RequestError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(RequestError::NonFinite { path: path() })
    }
}

/// A request turned into a controller, ready for one cycle.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The controller with the request's points.
    pub controller: Controller,
    /// Joint positions.
    pub q: Vec<f64>,
    /// Measured forces, one per force point.
    pub forces: Vec<f64>,
    /// Each point's `at`, as requested.
    pub labels: Vec<At>,
}

fn config(o: &Options) -> Result<ControlConfig, RequestError> {
    let mut c = ControlConfig::default();
    for (name, v) in [
        ("options.period", o.period),
        ("options.damping", o.damping),
        ("options.rank_tolerance", o.rank_tolerance),
        ("options.conflict_threshold", o.conflict_threshold),
    ] {
        if let Some(v) = v {
            finite(|| name.to_string(), &[v])?;
        }
    }
    if let Some(p) = o.period {
        c.period = p;
    }
    if let Some(t) = o.rank_tolerance {
        c.solver = Solver::Exact { rank_tolerance: t };
    }
    if let Some(lambda) = o.damping {
        c.solver = Solver::Damped { lambda };
    }
    if let Some(t) = o.conflict_threshold {
        c.conflict_threshold = t;
    }
    c.enforce_limits = o.limits.unwrap_or(true);
    c.check()?;
    Ok(c)
}

/// The site of a read point on `robot` (a problem recorded when its name is unknown).
fn site(robot: &Robot, index: usize, at: &point_reader::At, problems: &Problems) -> Option<Site> {
    match at {
        point_reader::At::Location { name, .. } => match robot.hand.location(name) {
            Some(l) => Some(Site::from(l)),
            None => {
                let hint = hint(&robot.hand.suggest(name).map(str::to_string));
                problems.push(format!("points[{index}]: unknown location `{name}`{hint}"));
                None
            }
        },
        point_reader::At::Link {
            link,
            point,
            normal,
            ..
        } => {
            let m = &robot.model;
            let Some(id) = m.link_id(link) else {
                let names = m.links().iter().map(|l| l.name.as_str());
                let hint = hint(&did_you_mean(link, names).map(str::to_string));
                problems.push(format!("points[{index}]: unknown link `{link}`{hint}"));
                return None;
            };
            Some(Site::Body {
                point: BodyPoint::new(id, *point),
                normal: normal.map(Unit::new_normalize),
            })
        }
    }
}

/// A read point's reference as the controller's: a request's points are instantaneous
/// (no durations, ramps or relative goals; its format has no keys for them).
fn reference(spec: &PointSpec) -> Option<Reference> {
    Some(match &spec.reference {
        PointReference::Velocity {
            linear: Some(l),
            angular: Some(a),
            ..
        } => Reference::velocity([l.x, l.y, l.z, a.x, a.y, a.z]),
        PointReference::Position {
            goal: PositionGoal::To(p),
            orientation,
            kp,
            ..
        } => {
            let rot = match orientation {
                OrientationGoal::To(r) => Some(*r),
                OrientationGoal::Free => None,
                OrientationGoal::Hold => return None,
            };
            let mut r = Reference::position(*p, rot);
            if let (Some(k), Reference::Position { gain, .. }) = (kp, &mut r) {
                *gain = gain6(k);
            }
            r
        }
        PointReference::Force { force, kf, .. } => {
            let mut r = Reference::force(*force);
            if let (Some(k), Reference::Force { gain, .. }) = (kf, &mut r) {
                *gain = gain6(k);
            }
            r
        }
        _ => return None,
    })
}

/// The measured force of a force point, from `force.measured` or `measured_force`.
fn measured(req: &Request, index: usize, p: &PointRequest, problems: &Problems) -> Option<f64> {
    let f = p.force.as_ref()?;
    let v = match &p.at {
        At::Location(name) => f.measured.or_else(|| req.measured_force.get(name).copied()),
        At::Body { normal: None, .. } => {
            problems.push(format!(
                "points[{index}]: a force reference on a link point needs `at.normal`"
            ));
            return None;
        }
        At::Body { .. } => f.measured,
    };
    match v {
        Some(v) if v.is_finite() => Some(v),
        Some(_) => {
            problems.push(format!("`points[{index}]` measured force is not finite"));
            None
        }
        None => {
            let key = match &p.at {
                At::Location(name) => format!("`measured_force.\"{name}\"` (or `force.measured`)"),
                At::Body { .. } => "`force.measured`".to_string(),
            };
            problems.push(format!("points[{index}] has a force reference: give {key}"));
            None
        }
    }
}

/// Checks a request against `robot` and builds its controller.
pub fn prepare(robot: &Robot, req: &Request) -> Result<Prepared, RequestError> {
    let m = &robot.model;
    if req.q.len() != m.dof() {
        return Err(RequestError::WrongQLength {
            expected: m.dof(),
            got: req.q.len(),
            names: m.dof_names().collect::<Vec<_>>().join(", "),
        });
    }
    if let Some(i) = req.q.iter().position(|v| !v.is_finite()) {
        return Err(RequestError::NonFinite {
            path: format!("q[{i}]"),
        });
    }
    let mut controller = Controller::new(Arc::clone(m), config(&req.options)?)?;
    let problems = Problems::default();
    let mut forces = Vec::new();
    let mut cps = Vec::with_capacity(req.points.len());
    for (index, p) in req.points.iter().enumerate() {
        let fields = JsonPoint {
            point: p,
            index,
            problems: &problems,
        };
        let spec = point_reader::read_point(&fields);
        let at = match &spec {
            Ok(s) => Some(&s.at),
            Err(at) => at.as_ref(),
        };
        let site = at.and_then(|at| site(robot, index, at, &problems));
        let force = p
            .force
            .as_ref()
            .and_then(|_| measured(req, index, p, &problems));
        let (Ok(spec), Some(site)) = (spec, site) else {
            continue;
        };
        let Some(reference) = reference(&spec) else {
            problems.push(format!(
                "points[{index}]: not a reference a request can hold"
            ));
            continue;
        };
        forces.extend(force);
        let mut cp = ControlPoint::new(site, reference);
        if let Some(w) = spec.weight {
            cp = cp.with_weight(w);
        }
        cps.push(cp);
    }
    let problems = problems.into_inner();
    if !problems.is_empty() {
        return Err(RequestError::Points { problems });
    }
    // Planned once for all points (one by one is quadratic in points).
    controller.add_points(cps)?;
    unused_forces(req)?;
    Ok(Prepared {
        controller,
        q: req.q.clone(),
        forces,
        labels: req.points.iter().map(|p| p.at.clone()).collect(),
    })
}

/// A `measured_force` key naming no force point's location is an error (a typo).
fn unused_forces(req: &Request) -> Result<(), RequestError> {
    let force_sites: Vec<&str> = req
        .points
        .iter()
        .filter(|p| p.force.is_some())
        .filter_map(|p| match &p.at {
            At::Location(n) => Some(n.as_str()),
            At::Body { .. } => None,
        })
        .collect();
    match req
        .measured_force
        .keys()
        .find(|k| !force_sites.contains(&k.as_str()))
    {
        Some(name) => Err(RequestError::UnusedForce {
            name: name.clone(),
            suggestion: did_you_mean(name, force_sites.iter().copied()).map(str::to_string),
        }),
        None => Ok(()),
    }
}

/// Runs one cycle of a request.
pub fn solve(robot: &Robot, req: &Request) -> Result<Solved, RequestError> {
    let mut p = prepare(robot, req)?;
    let warnings = p
        .controller
        .stability_warnings()
        .iter()
        .map(|w| w.to_string())
        .collect();
    let names: Vec<String> = robot.model.dof_names().map(str::to_string).collect();
    let r = p.controller.cycle(&p.q, p.forces.as_slice())?;
    Ok(Solved {
        qdot: r.qdot.clone(),
        error: r.error.total,
        rank: r.rank,
        active: r.active,
        method: r.method,
        points: p
            .labels
            .into_iter()
            .zip(r.error.points.iter().copied())
            .collect(),
        saturated: names
            .iter()
            .zip(&r.saturated_dofs)
            .filter(|(_, s)| **s)
            .map(|(n, _)| n.clone())
            .collect(),
        conflict: r.conflict.map(|c| c.worst_point),
        warnings,
    })
}
