//! Reading control points of an Action from a task file.

use std::ops::Range;

use nalgebra::{Point3, Rotation3, Vector3};
use saen_config::{TableReader, Value};

use super::gains::{gain, weight};
use crate::Gain;
use crate::action::{OrientationGoal, PointReference, PositionGoal};

/// Where a point or event is on the hand, as written.
#[derive(Debug, Clone)]
pub(crate) enum AtIr {
    /// `at = "index.tip"`.
    Location { name: String, span: Range<usize> },
    /// `link = "index_distal", point = [x, y, z]`.
    Link {
        link: String,
        point: Point3<f64>,
        span: Range<usize>,
    },
}

/// A control point as written, before locations are resolved.
#[derive(Debug, Clone)]
pub(crate) struct PointIr {
    pub at: AtIr,
    pub reference: PointReference,
    pub weight: Option<[f64; 6]>,
    pub span: Range<usize>,
}

/// `at = "…"` or `link = "…", point = [..]`.
pub(crate) fn read_at(t: &TableReader<'_>) -> Option<AtIr> {
    let at = t.get("at");
    let link = t.get("link");
    let point = t.get("point");
    match (at, link) {
        (Some(a), None) => {
            if let Some(p) = point {
                p.error("`point` goes with `link`, not with `at`");
            }
            Some(AtIr::Location {
                name: a.str()?.to_string(),
                span: a.span(),
            })
        }
        (None, Some(l)) => {
            let Some(p) = point else {
                l.error("`link` needs `point = [x, y, z]` (link frame, m)");
                return None;
            };
            Some(AtIr::Link {
                link: l.str()?.to_string(),
                point: Point3::from(p.vec3()?),
                span: l.span(),
            })
        }
        (Some(a), Some(_)) => {
            a.error("give either `at` (a location) or `link` + `point`, not both");
            None
        }
        (None, None) => {
            t.diags().error(
                format!(
                    "`{}` needs `at = \"<location>\"` or `link` + `point`",
                    t.path()
                ),
                Some(t.span()),
            );
            None
        }
    }
}

fn rotation(v: &Value<'_>) -> Option<Rotation3<f64>> {
    let rows = v.array()?;
    if rows.len() != 3 {
        v.error(format!("`{}` must be 3 rows of 3 numbers", v.path()));
        return None;
    }
    let r: Vec<[f64; 3]> = rows.iter().filter_map(|r| r.numbers::<3>()).collect();
    if r.len() != 3 {
        return None;
    }
    // The same check as `saen solve` requests (saen_control::rotation).
    let rot = saen_control::rotation::from_rows(&[r[0], r[1], r[2]]);
    if rot.is_none() {
        v.error(format!(
            "`{}` {}",
            v.path(),
            saen_control::rotation::NOT_A_ROTATION
        ));
    }
    rot
}

fn orientation(t: &TableReader<'_>) -> Option<OrientationGoal> {
    let o = t.get("orientation");
    let r = t.get("rotation");
    let rpy = t.get("rpy");
    let given = [o.is_some(), r.is_some(), rpy.is_some()]
        .iter()
        .filter(|x| **x)
        .count();
    if given > 1 {
        t.diags().error(
            format!(
                "`{}`: give one of `orientation`, `rotation`, `rpy`",
                t.path()
            ),
            Some(t.span()),
        );
        return None;
    }
    if let Some(o) = o {
        return match o.str()? {
            "free" => Some(OrientationGoal::Free),
            "hold" => Some(OrientationGoal::Hold),
            other => {
                o.error(format!(
                    "`{}` must be \"free\" or \"hold\", found \"{other}\"",
                    o.path()
                ));
                None
            }
        };
    }
    if let Some(r) = r {
        return rotation(&r).map(OrientationGoal::To);
    }
    if let Some(v) = rpy {
        let [roll, pitch, yaw] = v.numbers::<3>()?;
        return Some(OrientationGoal::To(Rotation3::from_euler_angles(
            roll, pitch, yaw,
        )));
    }
    Some(OrientationGoal::Free)
}

/// An optional gain: `Some(None)` when absent, `None` when unreadable.
fn optional_gain(t: &TableReader<'_>, key: &'static str) -> Option<Option<Gain>> {
    match t.get(key) {
        Some(v) => gain(&v).map(Some),
        None => Some(None),
    }
}

fn duration(t: &TableReader<'_>, default: f64) -> Option<f64> {
    t.get("duration")
        .map_or(Some(default), |v| v.non_negative())
}

/// Reads one entry of `points = [...]`.
///
/// A point that does not read still gives its `at` (the second half), so
/// that an unknown location is reported beside the point's other errors.
pub(crate) fn read_point(t: &TableReader<'_>) -> Result<PointIr, Option<AtIr>> {
    let at = read_at(t);
    match (at, read_reference(t)) {
        (Some(at), Some((reference, weight))) => Ok(PointIr {
            at,
            reference,
            weight,
            span: t.span(),
        }),
        (at, _) => Err(at),
    }
}

/// A point's reference and weight.
fn read_reference(t: &TableReader<'_>) -> Option<(PointReference, Option<[f64; 6]>)> {
    let kinds: Vec<&str> = ["position", "by", "velocity", "angular", "force"]
        .into_iter()
        .filter(|k| t.has(k))
        .collect();
    let is_position = kinds.iter().any(|k| matches!(*k, "position" | "by"));
    let is_velocity = kinds.iter().any(|k| matches!(*k, "velocity" | "angular"));
    let is_force = kinds.contains(&"force");
    let n_kinds = [is_position, is_velocity, is_force]
        .iter()
        .filter(|x| **x)
        .count();
    if n_kinds != 1 {
        let msg = if n_kinds == 0 {
            "a point needs a reference: `position`/`by` (position), `velocity`/`angular` (velocity) or `force`"
        } else {
            "a point has one kind of reference; this one mixes position, velocity and force keys"
        };
        t.diags()
            .error(format!("`{}`: {msg}", t.path()), Some(t.span()));
        return None;
    }
    // Every key is read before any failure returns, so that one bad value
    // (a NaN position) neither hides the point's other errors nor makes its
    // other keys look unknown.
    let reference = if is_position {
        let goal = match (t.get("position"), t.get("by")) {
            (Some(p), None) => p.vec3().map(|p| PositionGoal::To(Point3::from(p))),
            (None, Some(b)) => b.vec3().map(PositionGoal::By),
            _ => {
                t.diags().error(
                    format!("`{}`: give `position` or `by`, not both", t.path()),
                    Some(t.span()),
                );
                None
            }
        };
        let end_velocity = t
            .get("end_velocity")
            .map_or(Some(Vector3::zeros()), |v| v.vec3());
        let orientation = orientation(t);
        let duration = duration(t, 1.0);
        let kp = optional_gain(t, "kp");
        Some(PointReference::Position {
            goal: goal?,
            orientation: orientation?,
            end_velocity: end_velocity?,
            duration: duration?,
            kp: kp?,
        })
    } else if is_velocity {
        // `Some(None)` when absent, `None` when unreadable.
        let vector = |key: &'static str| match t.get(key) {
            Some(v) => v.vec3().map(Some),
            None => Some(None),
        };
        let (linear, angular) = (vector("velocity"), vector("angular"));
        let ramp = t.get("ramp").map_or(Some(0.0), |v| v.non_negative());
        Some(PointReference::Velocity {
            linear: linear?,
            angular: angular?,
            ramp: ramp?,
        })
    } else {
        let force = t.get("force").and_then(|v| v.f64());
        let duration = duration(t, 0.0);
        let kf = optional_gain(t, "kf");
        Some(PointReference::Force {
            force: force?,
            duration: duration?,
            kf: kf?,
        })
    };
    let weight = match t.get("weight") {
        Some(v) => weight(&v).map(Some),
        None => Some(None),
    };
    Some((reference?, weight?))
}
