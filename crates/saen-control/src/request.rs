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

use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;

use nalgebra::{Point3, Rotation3, Unit, Vector3};
use saen_config::did_you_mean;
use saen_model::{BodyPoint, Robot};
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};

use crate::{
    ControlConfig, ControlError, ControlPoint, Controller, Gain6, Method, PointError, Reference,
    Site, Solver,
};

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
        /// Where, e.g. `points[2].velocity[1]`.
        path: String,
    },
    /// A location name that does not exist.
    #[error("points[{index}]: unknown location `{name}`{}", hint(suggestion))]
    UnknownLocation {
        /// Point index.
        index: usize,
        /// The name.
        name: String,
        /// A close name.
        suggestion: Option<String>,
    },
    /// A link name that does not exist.
    #[error("points[{index}]: unknown link `{name}`{}", hint(suggestion))]
    UnknownLink {
        /// Point index.
        index: usize,
        /// The name.
        name: String,
        /// A close name.
        suggestion: Option<String>,
    },
    /// Not exactly one reference.
    #[error("points[{index}]: give exactly one of `velocity`, `position`, `force` (got {count})")]
    ReferenceCount {
        /// Point index.
        index: usize,
        /// How many were given.
        count: usize,
    },
    /// A force point without a measured force.
    #[error(
        "points[{index}] has a force reference: give `measured_force.\"{at}\"` (or `force.measured`)"
    )]
    MissingForce {
        /// Point index.
        index: usize,
        /// Its site.
        at: String,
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
    /// A force point on a link point without `normal`.
    #[error("points[{index}]: a force reference on a link point needs `at.normal`")]
    NoNormal {
        /// Point index.
        index: usize,
    },
    /// A bad vector (zero normal) or rotation matrix.
    #[error("points[{index}]: {reason}")]
    Invalid {
        /// Point index.
        index: usize,
        /// What is wrong.
        reason: &'static str,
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

/// The answer to a request.
#[derive(Debug, Clone)]
pub struct Solved {
    /// `θ̇` (DOF order).
    pub qdot: Vec<f64>,
    /// `E`.
    pub error: f64,
    /// Rank of `C J`.
    pub rank: usize,
    /// DOFs moving some weighted point.
    pub active: usize,
    /// Kernel used.
    pub method: Method,
    /// Per point: its `at` and its part of `E`.
    pub points: Vec<(At, PointError)>,
    /// Names of the DOFs the limits saturated.
    pub saturated: Vec<String>,
    /// Whether `E` passed `conflict_threshold` (and the worst point).
    pub conflict: Option<usize>,
    /// Stability warnings of the gains.
    pub warnings: Vec<String>,
}

impl Solved {
    /// The answer as `saen solve --json` writes it (and `saen.solve` returns it):
    /// `dof_names`, `qdot`, `E`, `rank`, `active`, `method`, `points` (`at`,
    /// `share`, `contribution`, `residual`), `saturated`, `conflict`, `warnings`.
    pub fn to_json(&self, dof_names: &[&str]) -> serde_json::Value {
        use serde_json::json;
        let at_json = |at: &At| match at {
            At::Location(n) => json!(n),
            At::Body { link, point, .. } => json!({"link": link, "point": point}),
        };
        let points: Vec<serde_json::Value> = self
            .points
            .iter()
            .map(|(at, e)| {
                json!({"at": at_json(at), "share": e.share, "contribution": e.contribution, "residual": e.residual})
            })
            .collect();
        json!({
            "dof_names": dof_names,
            "qdot": self.qdot,
            "E": self.error,
            "rank": self.rank,
            "active": self.active,
            "method": self.method,
            "points": points,
            "saturated": self.saturated,
            "conflict": self.conflict.map(|p| json!({"worst_point": p})),
            "warnings": self.warnings,
        })
    }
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

fn site(robot: &Robot, index: usize, at: &At) -> Result<Site, RequestError> {
    match at {
        At::Location(name) => match robot.hand.location(name) {
            Some(l) => Ok(Site::from(l)),
            None => Err(RequestError::UnknownLocation {
                index,
                name: name.clone(),
                suggestion: robot.hand.suggest(name).map(str::to_string),
            }),
        },
        At::Body {
            link,
            point,
            normal,
        } => {
            let m = &robot.model;
            let id = m.link_id(link).ok_or_else(|| RequestError::UnknownLink {
                index,
                name: link.clone(),
                suggestion: did_you_mean(link, m.links().iter().map(|l| l.name.as_str()))
                    .map(str::to_string),
            })?;
            finite(|| format!("points[{index}].at.point"), point)?;
            let normal = match normal {
                Some(nv) => {
                    finite(|| format!("points[{index}].at.normal"), nv)?;
                    let v = Vector3::from(*nv);
                    if v.norm() < 1e-9 {
                        return Err(RequestError::Invalid {
                            index,
                            reason: "`at.normal` must not be zero",
                        });
                    }
                    Some(Unit::new_normalize(v))
                }
                None => None,
            };
            Ok(Site::Body {
                point: BodyPoint::new(id, Point3::from(*point)),
                normal,
            })
        }
    }
}

fn rotation(index: usize, rows: &[[f64; 3]; 3]) -> Result<Rotation3<f64>, RequestError> {
    for (r, row) in rows.iter().enumerate() {
        finite(|| format!("points[{index}].position.rotation[{r}]"), row)?;
    }
    crate::rotation::from_rows(rows).ok_or(RequestError::Invalid {
        index,
        reason: "`position.rotation` is not a rotation matrix (orthonormal rows within 1e-6, determinant +1)",
    })
}

fn reference(index: usize, p: &PointRequest) -> Result<Reference, RequestError> {
    let count = usize::from(p.velocity.is_some())
        + usize::from(p.position.is_some())
        + usize::from(p.force.is_some());
    if count != 1 {
        return Err(RequestError::ReferenceCount { index, count });
    }
    if let Some(v) = &p.velocity {
        finite(|| format!("points[{index}].velocity"), v)?;
        return Ok(Reference::velocity(*v));
    }
    if let Some(pos) = &p.position {
        finite(|| format!("points[{index}].position.to"), &pos.to)?;
        let rot = pos
            .rotation
            .as_ref()
            .map(|r| rotation(index, r))
            .transpose()?;
        let mut r = Reference::position(Point3::from(pos.to), rot);
        if let (Some(kp), Reference::Position { gain, .. }) = (&pos.kp, &mut r) {
            finite(|| format!("points[{index}].position.kp"), kp)?;
            *gain = Gain6::diagonal(*kp);
        }
        return Ok(r);
    }
    let f = p
        .force
        .as_ref()
        .ok_or(RequestError::ReferenceCount { index, count: 0 })?;
    finite(|| format!("points[{index}].force.to"), &[f.to])?;
    let mut r = Reference::force(f.to);
    if let (Some(kf), Reference::Force { gain, .. }) = (&f.kf, &mut r) {
        finite(|| format!("points[{index}].force.kf"), kf)?;
        *gain = Gain6::diagonal(*kf);
    }
    Ok(r)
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
    let mut forces = Vec::new();
    let mut labels = Vec::new();
    let mut cps = Vec::with_capacity(req.points.len());
    for (index, p) in req.points.iter().enumerate() {
        let site = site(robot, index, &p.at)?;
        let reference = reference(index, p)?;
        if let (Some(f), At::Location(name)) = (&p.force, &p.at) {
            let v = f.measured.or_else(|| req.measured_force.get(name).copied());
            let v = v.ok_or_else(|| RequestError::MissingForce {
                index,
                at: name.clone(),
            })?;
            finite(|| format!("measured_force.\"{name}\""), &[v])?;
            forces.push(v);
        } else if let (Some(f), At::Body { normal, .. }) = (&p.force, &p.at) {
            if normal.is_none() {
                return Err(RequestError::NoNormal { index });
            }
            let v = f.measured.ok_or_else(|| RequestError::MissingForce {
                index,
                at: p.at.to_string(),
            })?;
            finite(|| format!("points[{index}].force.measured"), &[v])?;
            forces.push(v);
        }
        let mut cp = ControlPoint::new(site, reference);
        if let Some(w) = p.weight {
            finite(|| format!("points[{index}].weight"), &w)?;
            cp = cp.with_weight(w);
        }
        cps.push(cp);
        labels.push(p.at.clone());
    }
    // Planned once for all points (one by one is quadratic in points).
    controller.add_points(cps)?;
    let force_sites: Vec<&str> = req
        .points
        .iter()
        .filter(|p| p.force.is_some())
        .filter_map(|p| match &p.at {
            At::Location(n) => Some(n.as_str()),
            At::Body { .. } => None,
        })
        .collect();
    if let Some(name) = req
        .measured_force
        .keys()
        .find(|k| !force_sites.contains(&k.as_str()))
    {
        return Err(RequestError::UnusedForce {
            name: name.clone(),
            suggestion: did_you_mean(name, force_sites.iter().copied()).map(str::to_string),
        });
    }
    Ok(Prepared {
        controller,
        q: req.q.clone(),
        forces,
        labels,
    })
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
