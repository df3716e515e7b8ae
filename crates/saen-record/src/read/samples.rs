//! The plain structs a record reads back into, and their JSON forms. A `null` number (a value
//! that was not finite when written) reads back as NaN.

use std::collections::BTreeMap;

use serde::{Deserialize, Deserializer};

fn nan_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

fn nans_if_null<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    let v = Vec::<Option<f64>>::deserialize(d)?;
    Ok(v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
}

fn nan_array<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    let v = nans_if_null(d)?;
    let mut out = [f64::NAN; N];
    for (o, x) in out.iter_mut().zip(v) {
        *o = x;
    }
    Ok(out)
}

/// `/joint_states`: one sample, DOF order ([`RunHeader::dof_names`](crate::RunHeader::dof_names)).
/// Reads `foxglove.JointStates` (`joints: [{name, position, velocity}]`) and the
/// `saen.JointState` of older records (parallel `name`, `position`, `velocity` arrays).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "JointStatesForm")]
pub struct JointSample {
    /// Simulated time (s).
    pub t: f64,
    /// DOF names as written in the message.
    pub names: Vec<String>,
    /// Positions (rad or m).
    pub position: Vec<f64>,
    /// Velocities (rad/s or m/s).
    pub velocity: Vec<f64>,
}

#[derive(Deserialize)]
struct OneJoint {
    name: String,
    #[serde(deserialize_with = "nan_if_null")]
    position: f64,
    #[serde(deserialize_with = "nan_if_null")]
    velocity: f64,
}

/// The two recorded forms of `/joint_states`.
#[derive(Deserialize)]
#[serde(untagged)]
enum JointStatesForm {
    Foxglove {
        t: f64,
        joints: Vec<OneJoint>,
    },
    Saen {
        t: f64,
        name: Vec<String>,
        #[serde(deserialize_with = "nans_if_null")]
        position: Vec<f64>,
        #[serde(deserialize_with = "nans_if_null")]
        velocity: Vec<f64>,
    },
}

impl From<JointStatesForm> for JointSample {
    fn from(form: JointStatesForm) -> Self {
        match form {
            JointStatesForm::Foxglove { t, joints } => Self {
                t,
                names: joints.iter().map(|j| j.name.clone()).collect(),
                position: joints.iter().map(|j| j.position).collect(),
                velocity: joints.iter().map(|j| j.velocity).collect(),
            },
            JointStatesForm::Saen {
                t,
                name,
                position,
                velocity,
            } => Self {
                t,
                names: name,
                position,
                velocity,
            },
        }
    }
}

/// One control point in a [`ControlSample`].
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct PointSample {
    /// Hand location.
    pub at: String,
    /// `position`, `velocity` or `force`.
    pub kind: String,
    /// Share of E.
    #[serde(deserialize_with = "nan_if_null")]
    pub share: f64,
}

/// `/saen/control`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ControlSample {
    /// Simulated time (s).
    pub t: f64,
    /// Active State.
    pub state: String,
    /// Integrated error E.
    #[serde(rename = "E", deserialize_with = "nan_if_null")]
    pub e: f64,
    /// Solve rank.
    pub rank: usize,
    /// Control points.
    pub points: Vec<PointSample>,
}

/// One reading of a [`TouchSample`].
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ForceSample {
    /// Hand location.
    pub at: String,
    /// Normal force (N).
    #[serde(deserialize_with = "nan_if_null")]
    pub force: f64,
    /// The active State's threshold for it (N), if it watches it.
    pub threshold: Option<f64>,
}

/// `/saen/touch`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct TouchSample {
    /// Simulated time (s).
    pub t: f64,
    /// Location → normal force (N); `None` for a value that was not finite.
    pub forces: BTreeMap<String, Option<f64>>,
    /// The same forces in the order written, with the active thresholds.
    pub readings: Vec<ForceSample>,
}

/// A body in an [`ObjectsSample`] (world frame).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BodySample {
    /// `<object>/<part>`.
    pub name: String,
    /// Position (m).
    #[serde(deserialize_with = "nan_array")]
    pub position: [f64; 3],
    /// Unit quaternion `[w, x, y, z]`.
    #[serde(deserialize_with = "nan_array")]
    pub orientation: [f64; 4],
}

/// A scenario joint in an [`ObjectsSample`].
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct JointAngle {
    /// `<object>/<joint>`.
    pub name: String,
    /// Angle (rad).
    #[serde(deserialize_with = "nan_if_null")]
    pub angle: f64,
}

/// `/saen/objects`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ObjectsSample {
    /// Simulated time (s).
    pub t: f64,
    /// Bodies.
    pub bodies: Vec<BodySample>,
    /// Joints.
    pub joints: Vec<JointAngle>,
}

/// `/saen/transitions`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct TransitionSample {
    /// Simulated time (s).
    pub t: f64,
    /// State left (`""` at the start).
    pub from: String,
    /// State entered.
    pub to: String,
    /// Event label.
    pub event: String,
    /// The event's value.
    #[serde(deserialize_with = "nan_if_null")]
    pub value: f64,
}

/// `/saen/metrics`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct MetricSample {
    /// Simulated time (s).
    pub t: f64,
    /// Metric name.
    pub name: String,
    /// Value.
    #[serde(deserialize_with = "nan_if_null")]
    pub value: f64,
}

/// One contact of `/saen/contacts` (base frame).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ContactPointSample {
    /// Robot link touched.
    pub link: String,
    /// Contact point (m), base frame.
    #[serde(deserialize_with = "nan_array")]
    pub point: [f64; 3],
    /// Outward unit normal, base frame.
    #[serde(deserialize_with = "nan_array")]
    pub normal: [f64; 3],
    /// Normal force (N).
    #[serde(deserialize_with = "nan_if_null")]
    pub force: f64,
    /// Whether covered skin sensed it.
    pub sensed: bool,
    /// The nearest taxel when sensed.
    pub taxel: Option<usize>,
    /// The body touching the link.
    pub other: String,
}

/// `/saen/contacts`: the contacts on the hand after one cycle.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ContactsSample {
    /// Simulated time (s).
    pub t: f64,
    /// The contacts.
    pub contacts: Vec<ContactPointSample>,
    /// Contacts beyond the recorder's cap, not listed.
    pub dropped: usize,
}

/// `/saen/operator`: one step of the scripted operator.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct OperatorSample {
    /// Simulated time (s).
    pub t: f64,
    /// `place`, `press`, `fit`, `attach` or `remove`.
    pub action: String,
    /// The object acted on (for `press`: the hand location).
    pub object: String,
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::JointSample;

    #[test]
    fn joint_states_read_in_the_foxglove_and_the_older_saen_form() {
        let foxglove = r#"{"timestamp":{"sec":0,"nsec":5},"t":0.5,
            "joints":[{"name":"a","position":0.1,"velocity":null},{"name":"b","position":0.2,"velocity":1.0}]}"#;
        let saen = r#"{"timestamp":{"sec":0,"nsec":5},"t":0.5,"name":["a","b"],
            "position":[0.1,0.2],"velocity":[null,1.0]}"#;
        let a: JointSample = serde_json::from_str(foxglove).unwrap();
        let b: JointSample = serde_json::from_str(saen).unwrap();
        for s in [&a, &b] {
            assert_eq!(s.t, 0.5);
            assert_eq!(s.names, ["a", "b"]);
            assert_eq!(s.position, [0.1, 0.2]);
            assert!(s.velocity[0].is_nan() && s.velocity[1] == 1.0);
        }
    }
}
