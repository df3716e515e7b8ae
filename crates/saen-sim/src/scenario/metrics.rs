//! Task metrics a scenario defines (`[[metrics]]`): quantities of the world
//! that say how well a task went — a cut's length, a gap between two tips,
//! whether an object was lifted or is squeezed.

use nalgebra::Point3;
use saen_config::TableReader;

/// A point fixed on a scenario body, in the body frame (m).
#[derive(Debug, Clone, PartialEq)]
pub struct BodyPointSpec {
    /// Body name, `<object>/<part>`.
    pub body: String,
    /// The point in the body frame.
    pub point: Point3<f64>,
}

/// What a metric measures.
#[derive(Debug, Clone, PartialEq)]
pub enum MetricKind {
    /// Length of cut (m) recorded by a paper object.
    CutLength {
        /// The paper object's name.
        paper: String,
    },
    /// Distance between two body points (m).
    Distance {
        /// First point.
        a: BodyPointSpec,
        /// Second point.
        b: BodyPointSpec,
    },
    /// 1 when a body is higher than where it started by `height` (m), else 0.
    Lifted {
        /// The body.
        body: String,
        /// Height above its initial position (m).
        height: f64,
    },
    /// The angle of an object's joint (rad), e.g. `scissors/pivot`'s opening.
    JointAngle {
        /// Joint name, `<object>/<joint>`.
        joint: String,
    },
    /// How far a body point has moved, in the frame of another body (a
    /// robot link such as `palm`), since the operator let go of its object
    /// (m): "never dropped" as a number. No value until the operator lets
    /// go; for an object the operator never holds, measured from the start.
    Drift {
        /// The point that moves.
        at: BodyPointSpec,
        /// The body whose frame it is measured in.
        frame: String,
    },
    /// 1 when a body is in contact (non-zero force) with every body listed, else 0.
    Touching {
        /// The body.
        body: String,
        /// Bodies it must touch, all of them.
        with: Vec<String>,
    },
}

/// A named metric.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricSpec {
    /// Name as recorded (`cut_length_m`, `tip_gap_m`, `sponge_picked` …).
    pub name: String,
    /// What it measures.
    pub kind: MetricKind,
}

fn body_point(t: Option<TableReader<'_>>) -> Option<BodyPointSpec> {
    let t = t?;
    let body = t.require("body").and_then(|v| v.str());
    let point = t
        .get("point")
        .map_or(Some(nalgebra::Vector3::zeros()), |v| v.vec3());
    Some(BodyPointSpec {
        body: body?.to_string(),
        point: Point3::from(point?),
    })
}

/// Reads one `[[metrics]]` table.
pub(crate) fn metric(t: &TableReader<'_>) -> Option<MetricSpec> {
    let name = t.require("name").and_then(|v| v.str());
    let kind_v = t.require("kind")?;
    let kind = match kind_v.str()? {
        "cut_length" => MetricKind::CutLength {
            paper: t.require("paper")?.str()?.to_string(),
        },
        "distance" => {
            let a = body_point(t.require("a").and_then(|v| v.table()));
            let b = body_point(t.require("b").and_then(|v| v.table()));
            MetricKind::Distance { a: a?, b: b? }
        }
        "drift" => {
            let body = t.require("body").and_then(|v| v.str());
            let point = t
                .get("point")
                .map_or(Some(nalgebra::Vector3::zeros()), |v| v.vec3());
            let frame = t.require("frame").and_then(|v| v.str());
            MetricKind::Drift {
                at: BodyPointSpec {
                    body: body?.to_string(),
                    point: Point3::from(point?),
                },
                frame: frame?.to_string(),
            }
        }
        "lifted" => MetricKind::Lifted {
            body: t.require("body")?.str()?.to_string(),
            height: t.require("height")?.non_negative()?,
        },
        "joint_angle" => MetricKind::JointAngle {
            joint: t.require("joint")?.str()?.to_string(),
        },
        "touching" => {
            let body = t.require("body").and_then(|v| v.str());
            let with: Option<Vec<String>> = t
                .require("with")?
                .array()?
                .iter()
                .map(|v| v.str().map(str::to_string))
                .collect();
            MetricKind::Touching {
                body: body?.to_string(),
                with: with?,
            }
        }
        other => {
            kind_v.error_with_help(
                format!("unknown metric kind `{other}`"),
                "kinds are cut_length, distance, drift, joint_angle, lifted, touching",
            );
            t.entries();
            return None;
        }
    };
    Some(MetricSpec {
        name: name?.to_string(),
        kind,
    })
}
