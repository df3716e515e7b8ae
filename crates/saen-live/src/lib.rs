//! # saen-live: watch a run in Foxglove while it runs, and again from its record
//!
//! [`Live::start`] serves the Foxglove WebSocket protocol (through Foxglove's own SDK, the
//! `foxglove` crate) on an address, loopback `127.0.0.1:8765` by default. What it serves are
//! the run record's channels, byte for byte as saen-record writes them into the MCAP file
//! (`/tf`, `/scene`, `/joint_states`, `/saen/control`, `/saen/touch`, `/saen/skin`, …: see
//! saen-record's `schema`), because the live stream is a [`LiveTap`] on the run's
//! `RunRecorder`. From each touch scan on `/saen/skin` it draws two more channels: the
//! unfolded taxel heat map as an image (`/saen/skin/image`, `foxglove.RawImage`) and the
//! taxels as tiles coloured by pressure on the hand in the 3-D scene (`/saen/skin/scene`,
//! `foxglove.SceneUpdate`, in the links' frames).
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use saen_live::{Live, LiveConfig};
//! use saen_record::{RecordConfig, RunInfo, RunRecorder};
//! let robot = saen_model::Robot::load("right-hand")?;
//! let live = Live::start("127.0.0.1:8765".parse()?, Some(&robot), &LiveConfig::default())?;
//! let info = RunInfo::new("demo", &robot);
//! let mut rec = RunRecorder::stream(&info, RecordConfig::default(), Box::new(live.tap()))?;
//! // … rec.cycle(…), rec.skin(…) every control cycle / touch scan …
//! rec.finish()?;
//! let summary = live.finish(); // queued, dropped, published
//! # Ok(()) }
//! ```
//!
//! **The producer never waits.** A tap only copies a message into a bounded queue; when the
//! publisher thread is behind, the oldest queued message is dropped and counted
//! ([`LiveSummary::dropped`]). The SDK then gives every client its own bounded queue
//! ([`LiveConfig::client_backlog`]) and drops a slow client's oldest messages there, so a
//! client that never reads costs the control loop nothing. A client that subscribes late to
//! `/scene` or a skin channel is sent the latest message at once.
//!
//! [`replay`] streams a record file to the same server at its recorded pace (or faster).
//!
//! ## What it is not
//!
//! No recording (saen-record writes the file; the stream mirrors it), no control, no
//! simulation; only saen-cli and this crate compile the network stack (tokio, tungstenite,
//! through the SDK) — saen-record and the core crates do not.

mod error;
mod queue;
mod replay;
mod server;
pub mod skin;

pub use error::LiveError;
pub use replay::{ReplayOptions, ReplaySummary, read_bytes, replay};
pub use server::{DEFAULT_ADDR, Live, LiveConfig, LiveSummary, LiveTap, SKIN_IMAGE, SKIN_SCENE};
