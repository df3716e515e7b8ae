//! Borrowed JSON views of messages, serialized straight into the recorder's reused buffer.
//!
//! serde_json writes a non-finite `f64` as `null`; that is the recorded form of a NaN or
//! infinite value on every channel.

use nalgebra::{IsometryMatrix3, UnitQuaternion};
use serde::ser::{Serialize, SerializeMap, Serializer};

use super::sample::{BodyPose, ContactSample, ObjectJoint, PointShare};
use crate::ForceWatch;

/// A sequence produced on demand by a closure, so that no `Vec` is built to serialize it.
pub(crate) struct Seq<F>(pub F);

impl<F, I> Serialize for Seq<F>
where
    F: Fn() -> I,
    I: Iterator,
    I::Item: Serialize,
{
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq((self.0)())
    }
}

/// An empty JSON array.
pub(crate) const NONE: [u8; 0] = [];

/// `{sec, nsec}` of a time in ns.
#[derive(serde::Serialize, Clone, Copy)]
pub(crate) struct Time {
    sec: u64,
    nsec: u64,
}

impl Time {
    pub(crate) fn from_ns(ns: u64) -> Self {
        Self {
            sec: ns / 1_000_000_000,
            nsec: ns % 1_000_000_000,
        }
    }

    pub(crate) const ZERO: Time = Time { sec: 0, nsec: 0 };
}

/// `{x, y, z}`.
#[derive(serde::Serialize, Clone, Copy)]
pub(crate) struct V3 {
    x: f64,
    y: f64,
    z: f64,
}

impl V3 {
    pub(crate) fn new(x: f64, y: f64, z: f64) -> Self {
        Self { x, y, z }
    }
}

/// `{x, y, z, w}`.
#[derive(serde::Serialize, Clone, Copy)]
pub(crate) struct Quat {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

/// `{position, orientation}`.
#[derive(serde::Serialize, Clone, Copy)]
pub(crate) struct Pose {
    pub(crate) position: V3,
    pub(crate) orientation: Quat,
}

impl Pose {
    pub(crate) fn from_isometry(iso: &IsometryMatrix3<f64>) -> Self {
        let t = iso.translation.vector;
        let q = UnitQuaternion::from_rotation_matrix(&iso.rotation);
        Self {
            position: V3::new(t.x, t.y, t.z),
            orientation: Quat {
                x: q.i,
                y: q.j,
                z: q.k,
                w: q.w,
            },
        }
    }
}

/// `/joint_states` (`foxglove.JointStates`): `{timestamp, t, joints: [{name, position,
/// velocity}]}`.
pub(crate) struct JointStateMsg<'a> {
    pub(crate) timestamp: Time,
    pub(crate) t: f64,
    pub(crate) name: &'a [String],
    pub(crate) position: &'a [f64],
    pub(crate) velocity: &'a [f64],
}

#[derive(serde::Serialize)]
struct JointMsg<'a> {
    name: &'a str,
    position: f64,
    velocity: f64,
}

impl Serialize for JointStateMsg<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let joints = Seq(|| {
            self.name
                .iter()
                .zip(self.position.iter().zip(self.velocity))
                .map(|(name, (p, v))| JointMsg {
                    name,
                    position: *p,
                    velocity: *v,
                })
        });
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("timestamp", &self.timestamp)?;
        m.serialize_entry("t", &self.t)?;
        m.serialize_entry("joints", &joints)?;
        m.end()
    }
}

/// `/saen/control`.
#[derive(serde::Serialize)]
pub(crate) struct ControlMsg<'a> {
    pub(crate) t: f64,
    pub(crate) state: &'a str,
    #[serde(rename = "E")]
    pub(crate) e: f64,
    pub(crate) rank: usize,
    pub(crate) points: &'a [PointShare<'a>],
}

/// `/saen/touch`: forces as a map and as readings with the active thresholds.
pub(crate) struct TouchMsg<'a> {
    pub(crate) t: f64,
    pub(crate) state: &'a str,
    pub(crate) forces: &'a [(&'a str, f64)],
    pub(crate) watches: &'a [ForceWatch],
}

struct ForceMap<'a>(&'a [(&'a str, f64)]);

impl Serialize for ForceMap<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

#[derive(serde::Serialize)]
struct Reading<'a> {
    at: &'a str,
    force: f64,
    threshold: Option<f64>,
}

impl Serialize for TouchMsg<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let readings = Seq(|| {
            self.forces.iter().map(|(at, force)| Reading {
                at,
                force: *force,
                threshold: self
                    .watches
                    .iter()
                    .find(|w| w.state == self.state && w.location == *at)
                    .map(|w| w.threshold),
            })
        });
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("t", &self.t)?;
        m.serialize_entry("forces", &ForceMap(self.forces))?;
        m.serialize_entry("readings", &readings)?;
        m.end()
    }
}

/// `/saen/objects`.
#[derive(serde::Serialize)]
pub(crate) struct ObjectsMsg<'a> {
    pub(crate) t: f64,
    pub(crate) bodies: &'a [BodyPose<'a>],
    pub(crate) joints: &'a [ObjectJoint<'a>],
}

/// `/saen/metrics`.
#[derive(serde::Serialize)]
pub(crate) struct MetricMsg<'a> {
    pub(crate) t: f64,
    pub(crate) name: &'a str,
    pub(crate) value: f64,
}

/// `/saen/contacts`: the contacts come from a closure, so that the caller
/// builds no list of them.
pub(crate) struct ContactsMsg<F> {
    pub(crate) t: f64,
    pub(crate) contacts: Seq<F>,
    pub(crate) dropped: usize,
}

impl<'a, F, I> Serialize for ContactsMsg<F>
where
    F: Fn() -> I,
    I: Iterator<Item = ContactSample<'a>>,
{
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(3))?;
        m.serialize_entry("t", &self.t)?;
        m.serialize_entry("contacts", &self.contacts)?;
        m.serialize_entry("dropped", &self.dropped)?;
        m.end()
    }
}

/// `/saen/skin`: a scan's non-zero taxels as parallel `index` / `pressure` arrays.
pub(crate) struct SkinMsg<'a> {
    pub(crate) t: f64,
    pub(crate) seq: u64,
    pub(crate) stamp: f64,
    pub(crate) pressure: &'a [f64],
}

impl Serialize for SkinMsg<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // A NaN is "not zero": it is written (as null) so that a broken taxel shows.
        let pressed = || self.pressure.iter().enumerate().filter(|(_, p)| **p != 0.0);
        let mut m = s.serialize_map(Some(6))?;
        m.serialize_entry("t", &self.t)?;
        m.serialize_entry("seq", &self.seq)?;
        m.serialize_entry("stamp", &self.stamp)?;
        m.serialize_entry("taxels", &self.pressure.len())?;
        m.serialize_entry("index", &Seq(|| pressed().map(|(i, _)| i)))?;
        m.serialize_entry("pressure", &Seq(|| pressed().map(|(_, p)| *p)))?;
        m.end()
    }
}
