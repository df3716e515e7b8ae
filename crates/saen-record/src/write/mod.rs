//! [`RunRecorder`]: writes a run record while the run goes on.
//!
//! The runner creates it with a [`RunInfo`], calls [`RunRecorder::cycle`] once per control
//! cycle, [`RunRecorder::objects`] when the plant reports its bodies, and
//! [`RunRecorder::transition`] / [`RunRecorder::metric`] when those happen; then
//! [`RunRecorder::finish`]. Dropping it without `finish` (an error path, a panic unwinding,
//! a Ctrl-C handler that ends the loop) finalizes the file the same way. A killed process
//! leaves every chunk but the last readable (see [`sink`]).
//!
//! A [`MessageTap`] sees every message as it is written (topic, log time, the JSON bytes):
//! the live viewer stream (`saen-live`) taps the recorder so that what it serves is exactly
//! what the file holds. [`RunRecorder::stream`] makes a recorder with a tap and no file.
//!
//! Memory is set up once: messages are serialized into one reused buffer and a chunk is at
//! most `chunk_bytes` before it is compressed and written; what grows with the run is the
//! MCAP summary's chunk index (tens of bytes per chunk).

mod foxglove;
mod json;
mod sample;
pub(crate) mod sink;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use nalgebra::IsometryMatrix3;
use saen_model::Kinematics;
use serde::Serialize;

pub use foxglove::WORLD_FRAME;
#[allow(unused_imports)]
pub(crate) use foxglove::{finger_index, finger_of, hand_links};
pub use sample::{
    BodyPose, ContactSample, Cycle, ObjectJoint, OperatorEvent, PointKind, PointShare,
    TransitionEvent,
};

use crate::info::{PoseRecord, RunHeader};
use crate::schema::{self, META_END, META_ROBOT, META_RUN, URDF_ATTACHMENT};
use crate::{ForceWatch, RecordError, RunInfo};
use foxglove::{FrameTransformsMsg, SceneModel, ScenePoses, SceneUpdateMsg};
use json::{
    ContactsMsg, ControlMsg, JointStateMsg, MetricMsg, ObjectsMsg, SkinMsg, Time, TouchMsg,
};
use sink::Sink;

/// How a record is written.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordConfig {
    /// Uncompressed bytes per chunk; a chunk is written (and survives a kill) when full.
    pub chunk_bytes: usize,
    /// Compress chunks with zstd (in the calling thread).
    pub compress: bool,
    /// Write `/tf` every this many cycles (1: every cycle).
    pub transforms_every: u32,
    /// Write `/scene` every this many cycles.
    pub scene_every: u32,
}

impl Default for RecordConfig {
    /// 256 KiB chunks, zstd, `/tf` every 4 cycles and `/scene` every 20 (50 Hz and 10 Hz at
    /// the seed's 5 ms period).
    fn default() -> Self {
        Self {
            chunk_bytes: 256 * 1024,
            compress: true,
            transforms_every: 4,
            scene_every: 20,
        }
    }
}

/// What a finished record holds.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordSummary {
    /// The file.
    pub path: PathBuf,
    /// Messages written.
    pub messages: u64,
    /// Chunks written.
    pub chunks: u64,
    /// Control cycles recorded.
    pub cycles: u64,
    /// Cycles whose joint positions were not finite (joint states written with `null`, frames
    /// and scene kept at the last finite posture).
    pub non_finite_cycles: u64,
    /// Last simulated time written (s).
    pub sim_end_s: f64,
    /// Wall time from creation to finalization (s).
    pub wall_s: f64,
}

/// Channel ids, in [`schema::channels`] order.
#[derive(Debug, Clone, Copy)]
struct Ids {
    tf: u16,
    scene: u16,
    joints: u16,
    transitions: u16,
    control: u16,
    touch: u16,
    objects: u16,
    metrics: u16,
    contacts: u16,
    operator: u16,
    skin: u16,
}

/// Sees every message a [`RunRecorder`] writes, in the order written.
///
/// Called in the recording thread, once per message: an implementation must not block (copy
/// the bytes into a bounded queue and return).
pub trait MessageTap: Send {
    /// One message: its topic (one of [`schema::channels`]), log time (simulated ns) and
    /// JSON bytes.
    fn message(&mut self, topic: &'static str, log_time_ns: u64, data: &[u8]);
}

/// Where messages go: the file (if any) and the tap (if any).
struct Out {
    sink: Option<Sink>,
    tap: Option<Box<dyn MessageTap>>,
    messages: u64,
}

impl Out {
    fn write(
        &mut self,
        id: u16,
        topic: &'static str,
        ns: u64,
        data: &[u8],
    ) -> Result<(), RecordError> {
        if let Some(tap) = self.tap.as_mut() {
            tap.message(topic, ns, data);
        }
        self.messages += 1;
        match self.sink.as_mut() {
            Some(sink) => sink.write(id, ns, data),
            None => Ok(()),
        }
    }
}

/// Writes one run into an MCAP file.
pub struct RunRecorder {
    out: Out,
    ids: Ids,
    buf: Vec<u8>,
    kin: Kinematics,
    scene: SceneModel,
    base_in_world: IsometryMatrix3<f64>,
    bodies: Vec<Option<IsometryMatrix3<f64>>>,
    dof_names: Vec<String>,
    watches: Vec<ForceWatch>,
    config: RecordConfig,
    cycles: u64,
    non_finite_cycles: u64,
    last_ns: u64,
    started: Instant,
    /// Whether the last `/saen/contacts` message listed any contact.
    contacts_open: bool,
}

/// Simulated seconds as MCAP log time (ns). A non-finite or negative time, or one before the
/// last, is written at the last time so that log times never go back.
fn to_ns(t: f64, last: u64) -> u64 {
    if t.is_finite() && t >= 0.0 {
        let ns = (t * 1e9).round();
        if ns < u64::MAX as f64 {
            return (ns as u64).max(last);
        }
    }
    last
}

fn emit<T: Serialize>(
    buf: &mut Vec<u8>,
    out: &mut Out,
    id: u16,
    topic: &'static str,
    ns: u64,
    msg: &T,
) -> Result<(), RecordError> {
    buf.clear();
    serde_json::to_writer(&mut *buf, msg).map_err(|source| RecordError::Json {
        topic: topic.to_string(),
        source,
    })?;
    out.write(id, topic, ns, buf)
}

impl RunRecorder {
    /// Creates (truncates) the record at `path` and writes its header: the run description
    /// (metadata `saen.run`), the URDF (metadata `saen.robot` and attachment `robot.urdf`) and
    /// the channels. The header is flushed to the file before this returns.
    pub fn create(
        path: impl AsRef<Path>,
        info: &RunInfo,
        config: RecordConfig,
    ) -> Result<Self, RecordError> {
        let path = path.as_ref();
        let sink = Sink::create(path, config.chunk_bytes, config.compress)?;
        Self::open(Some(sink), info, config)
    }

    /// A recorder without a file: every message goes to `tap` only (same channels, times and
    /// bytes as a file would get). `finish` then reports an empty path and no chunks.
    pub fn stream(
        info: &RunInfo,
        config: RecordConfig,
        tap: Box<dyn MessageTap>,
    ) -> Result<Self, RecordError> {
        let mut rec = Self::open(None, info, config)?;
        rec.out.tap = Some(tap);
        Ok(rec)
    }

    /// Adds a tap that sees every message written from now on.
    pub fn with_tap(mut self, tap: Box<dyn MessageTap>) -> Self {
        self.out.tap = Some(tap);
        self
    }

    fn open(
        mut sink: Option<Sink>,
        info: &RunInfo,
        config: RecordConfig,
    ) -> Result<Self, RecordError> {
        let started_unix_s = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map_or(0.0, |d| d.as_secs_f64());
        let header = RunHeader::from_info(info, started_unix_s);
        let header_json = serde_json::to_string(&header).map_err(|source| RecordError::Json {
            topic: META_RUN.to_string(),
            source,
        })?;
        let mut run = BTreeMap::new();
        run.insert("header".to_string(), header_json);
        run.insert("format".to_string(), header.format.to_string());
        run.insert("task".to_string(), header.task.clone());
        run.insert("robot".to_string(), header.robot.clone());
        run.insert("period_s".to_string(), header.period.to_string());
        run.insert("started_unix_s".to_string(), format!("{started_unix_s:.3}"));
        run.insert(
            "time".to_string(),
            "log_time = simulated time (ns)".to_string(),
        );
        let mut ids = Vec::new();
        if let Some(sink) = sink.as_mut() {
            sink.metadata(META_RUN, run)?;
            if let Some(urdf) = &info.urdf {
                let mut robot = BTreeMap::new();
                robot.insert("name".to_string(), header.robot.clone());
                robot.insert("urdf".to_string(), urdf.clone());
                sink.metadata(META_ROBOT, robot)?;
                sink.attach(URDF_ATTACHMENT, "application/xml", urdf.as_bytes())?;
            }
            for spec in schema::channels() {
                let text = spec.schema.to_string();
                ids.push(sink.channel(spec.topic, spec.schema_name, text.as_bytes())?);
            }
            sink.flush_chunk()?;
        } else {
            ids.extend((0u16..).take(schema::channels().len()));
        }
        let [
            tf,
            scene,
            joints,
            transitions,
            control,
            touch,
            objects,
            metrics,
            contacts,
            operator,
            skin,
        ] = ids[..]
        else {
            unreachable!("schema::channels lists eleven channels")
        };
        let scene_model = SceneModel::new(&info.robot, &info.objects);
        Ok(Self {
            bodies: vec![None; scene_model.body_count()],
            out: Out {
                sink,
                tap: None,
                messages: 0,
            },
            ids: Ids {
                tf,
                scene,
                joints,
                transitions,
                control,
                touch,
                objects,
                metrics,
                contacts,
                operator,
                skin,
            },
            buf: Vec::with_capacity(64 * 1024),
            kin: Kinematics::new(Arc::clone(&info.robot.model)),
            scene: scene_model,
            base_in_world: PoseRecord::from_isometry(&info.base_in_world).to_isometry(),
            dof_names: header.dof_names,
            watches: info.watches.clone(),
            config,
            cycles: 0,
            non_finite_cycles: 0,
            last_ns: 0,
            started: Instant::now(),
            contacts_open: false,
        })
    }

    /// The file being written (empty for a [`stream`](Self::stream)).
    pub fn path(&self) -> &Path {
        self.out.sink.as_ref().map_or(Path::new(""), |s| s.path())
    }

    /// Control cycles recorded so far.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    /// Records one control cycle: `/joint_states`, `/saen/control`, `/saen/touch` (when
    /// `forces` is not empty), and every `transforms_every` / `scene_every` cycles `/tf` and
    /// `/scene`. Non-finite values are written as `null`; non-finite joint positions keep the
    /// frames and scene at the last finite posture. Errors only on a `q`/`qd` of the wrong
    /// length or a failed write.
    pub fn cycle(&mut self, c: &Cycle<'_>) -> Result<(), RecordError> {
        let dof = self.dof_names.len();
        for (what, got) in [("q", c.q.len()), ("qd", c.qd.len())] {
            if got != dof {
                return Err(RecordError::WrongLength {
                    what,
                    expected: dof,
                    got,
                });
            }
        }
        let ns = to_ns(c.t, self.last_ns);
        self.last_ns = ns;
        if self.kin.update(c.q).is_err() {
            self.non_finite_cycles += 1;
        }
        let Self { buf, out, ids, .. } = self;
        let joints = JointStateMsg {
            timestamp: Time::from_ns(ns),
            t: c.t,
            name: &self.dof_names,
            position: c.q,
            velocity: c.qd,
        };
        emit(buf, out, ids.joints, schema::JOINT_STATES, ns, &joints)?;
        let control = ControlMsg {
            t: c.t,
            state: c.state,
            e: c.e,
            rank: c.rank,
            points: c.points,
        };
        emit(buf, out, ids.control, schema::CONTROL, ns, &control)?;
        if !c.forces.is_empty() {
            let touch = TouchMsg {
                t: c.t,
                state: c.state,
                forces: c.forces,
                watches: &self.watches,
            };
            emit(buf, out, ids.touch, schema::TOUCH, ns, &touch)?;
        }
        let every = |n: u32| self.cycles.is_multiple_of(u64::from(n.max(1)));
        let (write_tf, write_scene) = (
            every(self.config.transforms_every),
            every(self.config.scene_every),
        );
        if write_tf || write_scene {
            self.write_poses(ns, write_tf, write_scene)?;
        }
        self.cycles += 1;
        Ok(())
    }

    fn write_poses(&mut self, ns: u64, tf: bool, scene: bool) -> Result<(), RecordError> {
        let Self { buf, out, ids, .. } = self;
        let poses = || ScenePoses {
            kin: &self.kin,
            base_in_world: &self.base_in_world,
            bodies: &self.bodies,
            stamp: Time::from_ns(ns),
        };
        if tf {
            let msg = FrameTransformsMsg {
                model: &self.scene,
                poses: poses(),
            };
            emit(buf, out, ids.tf, schema::TF, ns, &msg)?;
        }
        if scene {
            let msg = SceneUpdateMsg {
                model: &self.scene,
                poses: poses(),
            };
            emit(buf, out, ids.scene, schema::SCENE, ns, &msg)?;
        }
        Ok(())
    }

    /// [`objects`](Self::objects) from what a simulator reports: each body's world pose and
    /// each joint as `(name, angle)`.
    pub fn objects_at<'n>(
        &mut self,
        t: f64,
        poses: &[(&'n str, nalgebra::IsometryMatrix3<f64>)],
        joints: impl IntoIterator<Item = (&'n str, f64)>,
    ) -> Result<(), RecordError> {
        let bodies: Vec<BodyPose<'_>> = poses
            .iter()
            .map(|(name, iso)| BodyPose::from_isometry(name, iso))
            .collect();
        let joints: Vec<ObjectJoint<'_>> = joints
            .into_iter()
            .map(|(name, angle)| ObjectJoint { name, angle })
            .collect();
        self.objects(t, &bodies, &joints)
    }

    /// Records the scenario's bodies (world frame) and joints on `/saen/objects`, and keeps
    /// the poses of bodies named in [`RunInfo::objects`] for `/tf` and `/scene`. A body with a
    /// non-finite pose keeps its last pose there (and is written with `null`s here).
    pub fn objects(
        &mut self,
        t: f64,
        bodies: &[BodyPose<'_>],
        joints: &[ObjectJoint<'_>],
    ) -> Result<(), RecordError> {
        let ns = to_ns(t, self.last_ns);
        self.last_ns = ns;
        for (i, body) in bodies.iter().enumerate() {
            let fast = (self.bodies.len() > i).then_some(i);
            let slot = fast
                .filter(|&i| self.scene.body_index(body.name) == Some(i))
                .or_else(|| self.scene.body_index(body.name));
            let finite = body
                .position
                .iter()
                .chain(&body.orientation)
                .all(|v| v.is_finite());
            if let (Some(slot), true) = (slot, finite) {
                let pose = PoseRecord {
                    position: body.position,
                    orientation: body.orientation,
                };
                self.bodies[slot] = Some(pose.to_isometry());
            }
        }
        let msg = ObjectsMsg { t, bodies, joints };
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.objects,
            schema::OBJECTS,
            ns,
            &msg,
        )
    }

    /// Records a State switch on `/saen/transitions`.
    pub fn transition(&mut self, event: &TransitionEvent<'_>) -> Result<(), RecordError> {
        let ns = to_ns(event.t, self.last_ns);
        self.last_ns = ns;
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.transitions,
            schema::TRANSITIONS,
            ns,
            event,
        )
    }

    /// Records a scenario metric (`cut_length_m`, `tip_gap_m`, `sponge_picked`, …) on
    /// `/saen/metrics`.
    pub fn metric(&mut self, t: f64, name: &str, value: f64) -> Result<(), RecordError> {
        let ns = to_ns(t, self.last_ns);
        self.last_ns = ns;
        let msg = MetricMsg { t, name, value };
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.metrics,
            schema::METRICS,
            ns,
            &msg,
        )
    }

    /// Records the contacts on the hand on `/saen/contacts` (base frame): written when there
    /// are any, and once with an empty list when they end, so a viewer never shows a stale
    /// contact. `contacts` yields them (called once to look and once to write, so that
    /// nothing is collected: allocation-free); `dropped` counts contacts beyond the caller's
    /// cap that are not listed.
    pub fn contacts<'a, F, I>(
        &mut self,
        t: f64,
        contacts: F,
        dropped: usize,
    ) -> Result<(), RecordError>
    where
        F: Fn() -> I,
        I: Iterator<Item = ContactSample<'a>>,
    {
        let any = contacts().next().is_some() || dropped > 0;
        if !any && !self.contacts_open {
            return Ok(());
        }
        self.contacts_open = any;
        let ns = to_ns(t, self.last_ns);
        self.last_ns = ns;
        let msg = ContactsMsg {
            t,
            contacts: json::Seq(contacts),
            dropped,
        };
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.contacts,
            schema::CONTACTS,
            ns,
            &msg,
        )
    }

    /// Records one touch scan on `/saen/skin`: the taxels whose pressure (Pa) is not zero.
    /// Call it when the sensor delivers a new scan (`seq` changed). Non-finite pressures are
    /// written as `null`.
    pub fn skin(
        &mut self,
        t: f64,
        seq: u64,
        stamp: f64,
        pressure: &[f64],
    ) -> Result<(), RecordError> {
        let ns = to_ns(t, self.last_ns);
        self.last_ns = ns;
        let msg = SkinMsg {
            t,
            seq,
            stamp,
            pressure,
        };
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.skin,
            schema::SKIN,
            ns,
            &msg,
        )
    }

    /// Records a step of the scripted operator on `/saen/operator`.
    pub fn operator(&mut self, event: &OperatorEvent<'_>) -> Result<(), RecordError> {
        let ns = to_ns(event.t, self.last_ns);
        self.last_ns = ns;
        emit(
            &mut self.buf,
            &mut self.out,
            self.ids.operator,
            schema::OPERATOR,
            ns,
            event,
        )
    }

    /// Closes the open chunk and hands it to the operating system now (normally chunks close
    /// when full). Useful before a step that might not come back.
    pub fn flush(&mut self) -> Result<(), RecordError> {
        match self.out.sink.as_mut() {
            Some(sink) => sink.flush_chunk(),
            None => Ok(()),
        }
    }

    /// Finalizes the record: metadata `saen.end` (`how = finish`), the summary and footer.
    pub fn finish(mut self) -> Result<RecordSummary, RecordError> {
        self.finalize("finish")
    }

    fn finalize(&mut self, how: &str) -> Result<RecordSummary, RecordError> {
        let (path, chunks) = match &self.out.sink {
            Some(s) => (s.path().to_path_buf(), s.chunks + u64::from(s.messages > 0)),
            None => (PathBuf::new(), 0),
        };
        let summary = RecordSummary {
            path,
            messages: self.out.messages,
            chunks,
            cycles: self.cycles,
            non_finite_cycles: self.non_finite_cycles,
            sim_end_s: self.last_ns as f64 * 1e-9,
            wall_s: self.started.elapsed().as_secs_f64(),
        };
        let mut end = BTreeMap::new();
        end.insert("how".to_string(), how.to_string());
        end.insert("wall_s".to_string(), format!("{:.3}", summary.wall_s));
        end.insert("sim_end_s".to_string(), format!("{:.6}", summary.sim_end_s));
        end.insert("cycles".to_string(), summary.cycles.to_string());
        end.insert("messages".to_string(), summary.messages.to_string());
        end.insert(
            "non_finite_cycles".to_string(),
            summary.non_finite_cycles.to_string(),
        );
        if let Some(sink) = self.out.sink.as_mut() {
            sink.metadata(META_END, end)?;
            sink.finish()?;
        }
        self.out.sink = None;
        self.out.tap = None;
        Ok(summary)
    }
}

impl Drop for RunRecorder {
    /// Finalizes a record that was not finished (`saen.end` says `how = drop`). Errors are
    /// dropped too: the chunks already written stay readable either way.
    fn drop(&mut self) {
        let open = self.out.sink.as_ref().is_some_and(Sink::is_open) || self.out.tap.is_some();
        if open {
            let _ = self.finalize("drop");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::to_ns;

    #[test]
    fn log_times_never_go_back() {
        assert_eq!(to_ns(0.005, 0), 5_000_000);
        assert_eq!(to_ns(f64::NAN, 7), 7);
        assert_eq!(to_ns(-1.0, 7), 7);
        assert_eq!(to_ns(f64::INFINITY, 7), 7);
        assert_eq!(to_ns(1e-9, 9), 9);
    }
}
