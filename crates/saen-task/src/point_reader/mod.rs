//! The one control-point reader: task files (`points = [...]` of a State, TOML) and
//! `saen solve` requests (`"points": [...]`, JSON) hand it what they found for a point,
//! and [`read_point`] decides what the point is — where (a location name or a link
//! point), which kind of reference (position, velocity or force), its orientation
//! (through [`saen_control::rotation::from_rows`]), gains and weight — with the same checks
//! and the same messages for both. Only where a problem is reported differs: a task file's
//! byte span (rendered `file:line:col`) or a request's JSON path (`points[2].weight`).
//!
//! The formats spell a point differently (a task file has `position = [..]` beside
//! `rotation`, a request has `"position": {"to": [..], "rotation": ..}`); each format maps
//! the [`Key`]s it has to its own places ([`PointFields::get`]) and reports keys it does not
//! know itself. What a key's value means is decided here, once.

mod gains;

mod toml;

use std::ops::Range;

use nalgebra::{Point3, Rotation3, Vector3};

pub(crate) use gains::gain;

use crate::action::{OrientationGoal, PointReference, PositionGoal};

/// A value a format found, with where it was: everything [`read_point`] asks of it.
pub trait Field {
    /// Its path for messages (`states.grasp.points[0].kp`, `points[0].position.kp`).
    fn path(&self) -> String;
    /// Its byte span in a file (`None` for a request).
    fn span(&self) -> Option<Range<usize>>;
    /// Records a problem about this value.
    fn error(&self, message: String);
    /// The value as a string (a problem recorded when it is not one).
    fn str(&self) -> Option<String>;
    /// The value as a finite number.
    fn f64(&self) -> Option<f64>;
    /// The value as exactly `N` finite numbers.
    fn numbers<const N: usize>(&self) -> Option<[f64; N]>;
    /// The value as rows of exactly `N` finite numbers (any number of rows).
    fn rows<const N: usize>(&self) -> Option<Vec<[f64; N]>>;
    /// Whether the value is an array (of anything).
    fn is_array(&self) -> bool;
    /// Whether the value is an array whose items are all arrays.
    fn is_nested_array(&self) -> bool;

    /// The value as a number ≥ 0.
    fn non_negative(&self) -> Option<f64> {
        let v = self.f64()?;
        if v < 0.0 {
            self.error(format!("`{}` must be ≥ 0, found {v}", self.path()));
            return None;
        }
        Some(v)
    }

    /// The value as a 3-vector.
    fn vec3(&self) -> Option<Vector3<f64>> {
        self.numbers::<3>().map(Vector3::from)
    }
}

/// The parts of a control point a format may have, named by what they mean.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A location name.
    At,
    /// A link name (with [`Key::Point`]).
    Link,
    /// A point in the link frame (m).
    Point,
    /// An outward normal in the link frame (requests only).
    Normal,
    /// A position goal in the base frame (m).
    Position,
    /// A position goal relative to the start (m, base frame; task files only).
    By,
    /// Velocity at the end of a position trajectory (m/s; task files only).
    EndVelocity,
    /// Duration of a position or force trajectory (s; task files only).
    Duration,
    /// `"free"` or `"hold"` (task files only).
    Orientation,
    /// A goal orientation as 3 rows of a rotation matrix (base frame).
    Rotation,
    /// A goal orientation as roll, pitch, yaw (rad; task files only).
    Rpy,
    /// The position gain `K_p` (1/s).
    Kp,
    /// A linear velocity (m/s, base frame; task files only).
    Velocity,
    /// An angular velocity (rad/s, base frame; task files only).
    Angular,
    /// A twist: linear then angular velocity (base frame; requests only).
    Twist,
    /// Ramp time of a velocity reference (s; task files only).
    Ramp,
    /// A normal force (N).
    Force,
    /// The force gain `K_f` (m/s per N).
    Kf,
    /// Per-axis weights of the point's rows.
    Weight,
}

/// One control point as a format holds it.
pub trait PointFields {
    /// The format's values.
    type Field: Field;
    /// The value of `key`, if the point has it (always `None` for keys the format lacks).
    fn get(&self, key: Key) -> Option<Self::Field>;
    /// The point's path for messages (`states.grasp.points[1]`, `points[1]`).
    fn path(&self) -> String;
    /// The point's byte span in a file (`None` for a request).
    fn span(&self) -> Option<Range<usize>>;
    /// Records a problem about the whole point.
    fn error(&self, message: String);
    /// How the format spells the keys of each kind of reference, for messages.
    fn reference_keys(&self) -> &'static str;
}

/// Where a point is on the hand, as read.
#[derive(Debug, Clone, PartialEq)]
pub enum At {
    /// A named location.
    Location {
        /// The name.
        name: String,
        /// Where it was written in a file.
        span: Option<Range<usize>>,
    },
    /// A point on a link.
    Link {
        /// The link's name.
        link: String,
        /// The point, link frame (m).
        point: Point3<f64>,
        /// Its outward normal, link frame, unit length (requests only).
        normal: Option<Vector3<f64>>,
        /// Where it was written in a file.
        span: Option<Range<usize>>,
    },
}

impl At {
    /// Where it was written in a file (an empty span for a request).
    pub fn span(&self) -> Range<usize> {
        match self {
            At::Location { span, .. } | At::Link { span, .. } => span.clone().unwrap_or_default(),
        }
    }
}

/// A control point as [`read_point`] decided it.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSpec {
    /// Where.
    pub at: At,
    /// Its reference.
    pub reference: PointReference,
    /// Per-axis weights, if given.
    pub weight: Option<[f64; 6]>,
}

/// Where a point or event is: a location name or a link and a point.
pub fn read_at<P: PointFields>(t: &P) -> Option<At> {
    let (at, link, point) = (t.get(Key::At), t.get(Key::Link), t.get(Key::Point));
    match (at, link) {
        (Some(a), None) => {
            if let Some(p) = point {
                p.error("`point` goes with `link`, not with `at`".to_string());
            }
            Some(At::Location {
                name: a.str()?,
                span: a.span(),
            })
        }
        (None, Some(l)) => {
            let Some(p) = point else {
                l.error("`link` needs `point = [x, y, z]` (link frame, m)".to_string());
                return None;
            };
            // `Some(None)` when absent, `None` when unreadable.
            let normal = t
                .get(Key::Normal)
                .map_or(Some(None), |n| unit(&n).map(Some));
            let (link, point) = (l.str(), p.vec3());
            Some(At::Link {
                link: link?,
                point: Point3::from(point?),
                normal: normal?,
                span: l.span(),
            })
        }
        (Some(a), Some(_)) => {
            a.error("give either `at` (a location) or `link` + `point`, not both".to_string());
            None
        }
        (None, None) => {
            t.error(format!(
                "`{}` needs `at = \"<location>\"` or `link` + `point`",
                t.path()
            ));
            None
        }
    }
}

fn unit<F: Field>(v: &F) -> Option<Vector3<f64>> {
    let n = v.vec3()?;
    if n.norm() < 1e-9 {
        v.error(format!("`{}` must not be a zero vector", v.path()));
        return None;
    }
    Some(n.normalize())
}

fn rotation<F: Field>(v: &F) -> Option<Rotation3<f64>> {
    let rows = v.rows::<3>()?;
    let [a, b, c] = rows[..] else {
        v.error(format!("`{}` must be 3 rows of 3 numbers", v.path()));
        return None;
    };
    let rot = saen_control::rotation::from_rows(&[a, b, c]);
    if rot.is_none() {
        v.error(format!(
            "`{}` {}",
            v.path(),
            saen_control::rotation::NOT_A_ROTATION
        ));
    }
    rot
}

fn orientation<P: PointFields>(t: &P) -> Option<OrientationGoal> {
    let (o, r, rpy) = (
        t.get(Key::Orientation),
        t.get(Key::Rotation),
        t.get(Key::Rpy),
    );
    let given = [o.is_some(), r.is_some(), rpy.is_some()];
    if given.iter().filter(|x| **x).count() > 1 {
        t.error(format!(
            "`{}`: give one of `orientation`, `rotation`, `rpy`",
            t.path()
        ));
        return None;
    }
    if let Some(o) = o {
        return match o.str()?.as_str() {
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

/// `Some(None)` when absent, `None` when unreadable.
fn optional<P: PointFields, T>(
    t: &P,
    key: Key,
    read: impl FnOnce(&P::Field) -> Option<T>,
) -> Option<Option<T>> {
    match t.get(key) {
        Some(v) => read(&v).map(Some),
        None => Some(None),
    }
}

fn duration<P: PointFields>(t: &P, default: f64) -> Option<f64> {
    optional(t, Key::Duration, Field::non_negative).map(|d| d.unwrap_or(default))
}

/// Reads one control point: where it is, its reference and its weight.
///
/// A point that does not read still gives its `at` (the second half), so that an unknown
/// location is reported beside the point's other errors.
pub fn read_point<P: PointFields>(t: &P) -> Result<PointSpec, Option<At>> {
    let at = read_at(t);
    match (at, read_reference(t)) {
        (Some(at), Some((reference, weight))) => Ok(PointSpec {
            at,
            reference,
            weight,
        }),
        (at, _) => Err(at),
    }
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Position,
    Velocity,
    Force,
}

fn kind<P: PointFields>(t: &P) -> Option<Kind> {
    let has = |keys: &[Key]| keys.iter().any(|k| t.get(*k).is_some());
    let kinds = [
        (Kind::Position, has(&[Key::Position, Key::By])),
        (
            Kind::Velocity,
            has(&[Key::Velocity, Key::Angular, Key::Twist]),
        ),
        (Kind::Force, has(&[Key::Force])),
    ];
    let mut given = kinds.iter().filter(|(_, g)| *g).map(|(k, _)| *k);
    match (given.next(), given.next()) {
        (Some(k), None) => Some(k),
        (None, _) => {
            t.error(format!(
                "`{}`: a point needs a reference: give exactly one of {}",
                t.path(),
                t.reference_keys()
            ));
            None
        }
        (Some(_), Some(_)) => {
            t.error(format!(
                "`{}`: a point has one kind of reference; this one mixes position, velocity and force keys",
                t.path()
            ));
            None
        }
    }
}

/// A point's reference and weight.
fn read_reference<P: PointFields>(t: &P) -> Option<(PointReference, Option<[f64; 6]>)> {
    let kind = kind(t)?;
    // Every key is read before any failure returns, so that one bad value
    // (a NaN position) neither hides the point's other errors nor makes its
    // other keys look unknown.
    let reference = match kind {
        Kind::Position => position(t),
        Kind::Velocity => velocity(t),
        Kind::Force => {
            let force = t.get(Key::Force).and_then(|v| v.f64());
            let duration = duration(t, 0.0);
            let kf = optional(t, Key::Kf, gain);
            Some(PointReference::Force {
                force: force?,
                duration: duration?,
                kf: kf?,
            })
        }
    };
    let weight = optional(t, Key::Weight, gains::weight);
    Some((reference?, weight?))
}

fn position<P: PointFields>(t: &P) -> Option<PointReference> {
    let goal = match (t.get(Key::Position), t.get(Key::By)) {
        (Some(p), None) => p.vec3().map(|p| PositionGoal::To(Point3::from(p))),
        (None, Some(b)) => b.vec3().map(PositionGoal::By),
        _ => {
            t.error(format!("`{}`: give `position` or `by`, not both", t.path()));
            None
        }
    };
    let end_velocity = optional(t, Key::EndVelocity, Field::vec3);
    let orientation = orientation(t);
    let duration = duration(t, 1.0);
    let kp = optional(t, Key::Kp, gain);
    Some(PointReference::Position {
        goal: goal?,
        orientation: orientation?,
        end_velocity: end_velocity?.unwrap_or_else(Vector3::zeros),
        duration: duration?,
        kp: kp?,
    })
}

fn velocity<P: PointFields>(t: &P) -> Option<PointReference> {
    let linear = optional(t, Key::Velocity, Field::vec3);
    let angular = optional(t, Key::Angular, Field::vec3);
    let twist = optional(t, Key::Twist, Field::numbers::<6>);
    let ramp = optional(t, Key::Ramp, Field::non_negative);
    let (mut linear, mut angular) = (linear?, angular?);
    if let Some(tw) = twist? {
        linear = Some(Vector3::new(tw[0], tw[1], tw[2]));
        angular = Some(Vector3::new(tw[3], tw[4], tw[5]));
    }
    Some(PointReference::Velocity {
        linear,
        angular,
        ramp: ramp?.unwrap_or(0.0),
    })
}
