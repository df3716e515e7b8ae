//! # saen-record: run records
//!
//! Every saen run can leave a record: one [MCAP](https://mcap.dev) file that a robotics person
//! opens in Foxglove to see the hand move and plot what it felt, and that `saen plot` turns
//! into pictures. This crate writes it ([`RunRecorder`]), reads it back into plain structs
//! ([`Record`]), and draws the plots ([`plot_record`]).
//!
//! ## What the runner calls
//!
//! ```no_run
//! # fn main() -> Result<(), saen_record::RecordError> {
//! use saen_record::{Cycle, RecordConfig, RunInfo, RunRecorder, TransitionEvent};
//! let robot = saen_model::Robot::load("left-hand-arm").unwrap();
//! let info = RunInfo::new("scissors", &robot); // or RunInfo::from_task(&task)
//! let mut rec = RunRecorder::create("run.mcap", &info, RecordConfig::default())?;
//! let q = robot.model.neutral_dofs();
//! let qd = vec![0.0; q.len()];
//! rec.transition(&TransitionEvent { t: 0.0, from: "", to: "setup", event: "start", value: 0.0 })?;
//! for k in 0..1000 {
//!     let t = k as f64 * 0.005;
//!     // rec.objects(t, &bodies, &joints)?;  when the plant reports its bodies, before `cycle`
//!     rec.cycle(&Cycle { t, q: &q, qd: &qd, state: "setup", e: 0.0, rank: 22,
//!                        points: &[], forces: &[("little.tip", 0.0)] })?;
//! }
//! rec.metric(5.0, "cut_length_m", 0.0)?;
//! rec.finish()?; // or drop it: the file is finalized either way
//! # Ok(()) }
//! ```
//!
//! ## The file
//!
//! Every channel is JSON (message encoding `json`) with a JSON Schema (schema encoding
//! `jsonschema`); message log time is **simulated** time in ns (the wall-clock start is in the
//! `saen.run` metadata). Foxglove's channels use its schema names, so its 3D panel shows the
//! robot and the scenario: `/tf` (`foxglove.FrameTransforms`: `world` → `base_link` → every
//! link by the URDF tree, `world` → every scenario body) and `/scene` (`foxglove.SceneUpdate`:
//! every collision shape as cube/sphere/cylinder primitives posed in the `world` frame, z up; a
//! capsule is a cylinder and two spheres), both decimated ([`RecordConfig`]). saen's own
//! channels are `/joint_states`, `/saen/transitions`, `/saen/control`, `/saen/touch`,
//! `/saen/objects`, `/saen/metrics`, `/saen/contacts` (every contact on the hand, base frame,
//! and whether covered skin sensed it), `/saen/operator` and `/saen/skin` (each touch scan's
//! pressed taxels) ([`schema`] lists topics, fields and units). The URDF is
//! stored as metadata `saen.robot` and attachment `robot.urdf`; the run's States, DOF names,
//! force thresholds and scenario shapes as metadata `saen.run` ([`RunHeader`]).
//!
//! **Why JSON and not the `foxglove` crate's protobuf messages**: one encoding for every
//! channel, schemas written here and fully under our control, files any MCAP tool can print
//! (`mcap cat --json`), a reader that decodes Foxglove and saen channels with the same
//! serde_json, and no protobuf code generation or `prost` in the build. The price is size,
//! which zstd chunk compression (level 1) mostly takes back (about 370 kB per simulated second
//! of the scissors task with its skin and contacts channels, at the default decimation).
//!
//! **Non-finite numbers** (a NaN sensor value, an infinite E) are written as JSON `null`, on
//! every channel; the reader turns them back into NaN. A non-finite joint vector keeps `/tf`
//! and `/scene` at the last finite posture. Nothing here panics on sample data.
//!
//! **Chunks and crashes**: chunks are built in memory and written whole when they hold
//! [`RecordConfig::chunk_bytes`] (256 KiB by default), then the file buffer is flushed to the
//! operating system, so a killed process leaves a file whose complete chunks a standard linear
//! MCAP reader reads; [`Record::read`] reads them and reports [`RecordEnd::Cut`].
//! [`RunRecorder::finish`] writes the summary and footer; dropping an unfinished recorder does
//! the same (`saen.end` metadata says which). Memory is bounded by one chunk and one message
//! buffer; the only growth is the summary's chunk index.
//!
//! **Taps**: a [`MessageTap`] sees every message as it is written, and
//! [`RunRecorder::stream`] writes to a tap alone; the live viewer stream (crate `saen-live`)
//! is such a tap, so it serves exactly what the file holds without this crate knowing about
//! networks.
//!
//! ## What it is not
//!
//! No physics and no control: it records what the runner and the plant report, and knows
//! saen-task only to read a task's State names and force thresholds ([`RunInfo::from_task`]).
//! It does not catch Ctrl-C itself: the runner ends its loop on the signal and the record is
//! finalized by `finish` or `Drop`.

#![warn(missing_docs)]

mod error;
mod info;
mod plot;
mod read;
pub mod schema;
pub mod watch;
mod write;

pub use error::RecordError;
pub use info::{
    FORMAT_VERSION, ObjectRecord, ObjectShape, PlacedShape, PoseRecord, RobotSource, RunHeader,
    RunInfo, ShapeRecord, urdf_text,
};
pub use plot::{plot, plot_record};
pub use read::{
    BodySample, ChannelStats, ContactPointSample, ContactsSample, ControlSample, ForceSample,
    JointAngle, JointSample, MAX_CHUNK_BYTES, MAX_RECORD_BYTES, MetricSample, ObjectsSample,
    OperatorSample, PointSample, Record, RecordEnd, TouchSample, TransitionSample,
};
pub use watch::ForceWatch;
pub use write::{
    BodyPose, ContactSample, Cycle, MessageTap, ObjectJoint, OperatorEvent, PointKind, PointShare,
    RecordConfig, RecordSummary, RunRecorder, TransitionEvent, WORLD_FRAME,
};
