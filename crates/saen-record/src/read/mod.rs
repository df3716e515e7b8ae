//! [`Record`]: a run record read back into plain structs, from a whole file or from what a
//! killed process left.
//!
//! The file is read linearly with the `mcap` crate (chunks decompressed, the end magic not
//! required); reading stops at the data end record or at the first record that cannot be
//! read: a cut file yields every complete chunk before the cut and says where it was cut.

mod samples;
mod walk;

pub use walk::MAX_CHUNK_BYTES;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use mcap::records::Record as McapRecord;

pub use samples::{
    BodySample, ContactPointSample, ContactsSample, ControlSample, ForceSample, JointAngle,
    JointSample, MetricSample, ObjectsSample, OperatorSample, PointSample, TouchSample,
    TransitionSample,
};

use crate::schema::{self, META_END, META_ROBOT, META_RUN, URDF_ATTACHMENT};
use crate::{RecordError, RobotSource, RunHeader};

/// How a record's file ends.
#[derive(Debug, Clone, PartialEq)]
pub enum RecordEnd {
    /// Summary and footer are there. `how` is `finish`, `drop` (finalized by `Drop`) or
    /// `unknown` (no `saen.end` metadata).
    Finalized {
        /// How the writer was finalized.
        how: String,
    },
    /// The file stops early (a killed process, a full disk): what was read is every complete
    /// chunk before the cut.
    Cut {
        /// Simulated time of the last message read (s).
        last_t: f64,
        /// Size of the file.
        file_bytes: u64,
        /// What the reader found there.
        reason: String,
    },
}

/// One channel as found in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelStats {
    /// Topic.
    pub topic: String,
    /// Schema name (`foxglove.FrameTransforms`, `saen.Control`, …).
    pub schema_name: String,
    /// Schema encoding (`jsonschema`).
    pub schema_encoding: String,
    /// Message encoding (`json`).
    pub message_encoding: String,
    /// The schema's text.
    pub schema: String,
    /// Messages read.
    pub messages: u64,
}

/// A run record, read back.
#[derive(Debug, Clone)]
pub struct Record {
    /// The file.
    pub path: PathBuf,
    /// The run description.
    pub header: RunHeader,
    /// The robot's URDF, if recorded.
    pub urdf: Option<String>,
    /// Names of attachments.
    pub attachments: Vec<String>,
    /// `/joint_states`.
    pub joints: Vec<JointSample>,
    /// `/saen/control`.
    pub control: Vec<ControlSample>,
    /// `/saen/touch`.
    pub touch: Vec<TouchSample>,
    /// `/saen/objects`.
    pub objects: Vec<ObjectsSample>,
    /// `/saen/transitions`.
    pub transitions: Vec<TransitionSample>,
    /// `/saen/metrics`.
    pub metrics: Vec<MetricSample>,
    /// `/saen/contacts`.
    pub contacts: Vec<ContactsSample>,
    /// `/saen/operator`.
    pub operator: Vec<OperatorSample>,
    /// Channels in id order, with message counts.
    pub channels: Vec<ChannelStats>,
    /// Messages that did not decode (none in a file written by this crate).
    pub undecoded: u64,
    /// How the file ends.
    pub end: RecordEnd,
    /// Parts skipped as corrupt (a chunk whose CRC or contents do not
    /// check), each with its byte offset; the rest of the file was read.
    pub skipped: Vec<String>,
}

/// What is known of a channel while reading.
struct Chan {
    index: usize,
    topic: String,
}

/// Largest record file saen reads: 4 GiB (a 40 s scissors run is ~4 MB).
pub const MAX_RECORD_BYTES: u64 = 4 << 30;

impl Record {
    /// Reads a record file; a cut file is read up to its last complete chunk.
    pub fn read(path: impl AsRef<Path>) -> Result<Self, RecordError> {
        let path = path.as_ref();
        let io = |source| RecordError::Io {
            path: path.to_path_buf(),
            source,
        };
        // The magic first: a file that is no record (`/dev/zero`) is refused
        // before anything else is read, not after the size limit's 4 GiB.
        let mut file = std::fs::File::open(path).map_err(io)?;
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(
            &mut std::io::Read::take(&mut file, mcap::MAGIC.len() as u64),
            &mut bytes,
        )
        .map_err(io)?;
        if !bytes.starts_with(mcap::MAGIC) {
            return Err(RecordError::NotARecord {
                path: path.to_path_buf(),
                reason: "no MCAP magic at the start".to_string(),
            });
        }
        // Then at most MAX_RECORD_BYTES + 1 in all: an endless file stops
        // there instead of filling memory.
        std::io::Read::read_to_end(
            &mut std::io::Read::take(&mut file, MAX_RECORD_BYTES + 1 - bytes.len() as u64),
            &mut bytes,
        )
        .map_err(io)?;
        if bytes.len() as u64 > MAX_RECORD_BYTES {
            return Err(RecordError::NotARecord {
                path: path.to_path_buf(),
                reason: format!(
                    "larger than the limit of {MAX_RECORD_BYTES} bytes (docs/limits.md)"
                ),
            });
        }
        Self::from_bytes(path, &bytes)
    }

    /// Reads a record from bytes (`path` is for messages).
    pub fn from_bytes(path: &Path, bytes: &[u8]) -> Result<Self, RecordError> {
        let not_a_record = |reason: &str| RecordError::NotARecord {
            path: path.to_path_buf(),
            reason: reason.to_string(),
        };
        if bytes.len() < mcap::MAGIC.len() || !bytes.starts_with(mcap::MAGIC) {
            return Err(not_a_record("no MCAP magic at the start"));
        }
        let walked = walk::walk(bytes);
        let mut r = Reading::default();
        for record in walked.records {
            r.take(record);
        }
        let (data_end, cut_reason) = (walked.data_end, walked.stopped);
        let header = r
            .header
            .take()
            .ok_or_else(|| not_a_record("no `saen.run` metadata"))?;
        let end = match (data_end, cut_reason) {
            (true, _) if mcap::read::footer(bytes).is_ok() => RecordEnd::Finalized {
                how: r.how.take().unwrap_or_else(|| "unknown".to_string()),
            },
            (true, _) => cut(bytes, r.last_ns, "the summary is incomplete".to_string()),
            (false, reason) => cut(
                bytes,
                r.last_ns,
                reason.unwrap_or_else(|| "the file ends before its data end record".to_string()),
            ),
        };
        Ok(Self {
            path: path.to_path_buf(),
            header,
            urdf: r.urdf,
            attachments: r.attachments,
            joints: r.joints,
            control: r.control,
            touch: r.touch,
            objects: r.objects,
            transitions: r.transitions,
            metrics: r.metrics,
            contacts: r.contacts,
            operator: r.operator,
            channels: r.channels,
            undecoded: r.undecoded,
            end,
            skipped: walked.skipped,
        })
    }

    /// Whether the file was cut (killed writer).
    pub fn is_cut(&self) -> bool {
        matches!(self.end, RecordEnd::Cut { .. })
    }

    /// The channel with this topic.
    pub fn channel(&self, topic: &str) -> Option<&ChannelStats> {
        self.channels.iter().find(|c| c.topic == topic)
    }

    /// The recorded robot, loaded again: by name if shipped, else from its files, else from
    /// the URDF stored in the record (without a hand description).
    pub fn robot(&self) -> Result<saen_model::Robot, RecordError> {
        let err = |name: &str, e: saen_model::ModelError| RecordError::Robot {
            name: name.to_string(),
            source: Box::new(e),
        };
        match &self.header.robot_source {
            RobotSource::Shipped { name } => {
                saen_model::Robot::load(name).map_err(|e| err(name, e))
            }
            RobotSource::Files { urdf, hand } => {
                let file = hand.as_deref().unwrap_or(urdf);
                match (saen_model::Robot::from_path(Path::new(file)), &self.urdf) {
                    (Ok(robot), _) => Ok(robot),
                    (Err(_), Some(text)) => {
                        saen_model::Robot::from_urdf_str(text, urdf).map_err(|e| err(urdf, e))
                    }
                    (Err(e), None) => Err(err(file, e)),
                }
            }
        }
    }
}

fn cut(bytes: &[u8], last_ns: u64, reason: String) -> RecordEnd {
    RecordEnd::Cut {
        last_t: last_ns as f64 * 1e-9,
        file_bytes: bytes.len() as u64,
        reason,
    }
}

/// State of a linear read.
#[derive(Default)]
struct Reading {
    header: Option<RunHeader>,
    urdf: Option<String>,
    how: Option<String>,
    attachments: Vec<String>,
    schemas: HashMap<u16, (String, String, String)>,
    chans: HashMap<u16, Chan>,
    channels: Vec<ChannelStats>,
    joints: Vec<JointSample>,
    control: Vec<ControlSample>,
    touch: Vec<TouchSample>,
    objects: Vec<ObjectsSample>,
    transitions: Vec<TransitionSample>,
    metrics: Vec<MetricSample>,
    contacts: Vec<ContactsSample>,
    operator: Vec<OperatorSample>,
    undecoded: u64,
    last_ns: u64,
}

impl Reading {
    fn take(&mut self, record: McapRecord<'_>) {
        match record {
            McapRecord::Schema { header, data } => {
                let text = String::from_utf8_lossy(&data).into_owned();
                self.schemas
                    .insert(header.id, (header.name, header.encoding, text));
            }
            McapRecord::Channel(c) => {
                if self.chans.contains_key(&c.id) {
                    return;
                }
                let (schema_name, schema_encoding, schema) =
                    self.schemas.get(&c.schema_id).cloned().unwrap_or_default();
                self.chans.insert(
                    c.id,
                    Chan {
                        index: self.channels.len(),
                        topic: c.topic.clone(),
                    },
                );
                self.channels.push(ChannelStats {
                    topic: c.topic,
                    schema_name,
                    schema_encoding,
                    message_encoding: c.message_encoding,
                    schema,
                    messages: 0,
                });
            }
            McapRecord::Message { header, data } => {
                self.last_ns = self.last_ns.max(header.log_time);
                self.message(header.channel_id, &data);
            }
            McapRecord::Metadata(m) => self.metadata(m),
            McapRecord::Attachment { header, data, .. } => {
                if header.name == URDF_ATTACHMENT && self.urdf.is_none() {
                    self.urdf = Some(String::from_utf8_lossy(&data).into_owned());
                }
                self.attachments.push(header.name);
            }
            _ => {}
        }
    }

    fn metadata(&mut self, m: mcap::records::Metadata) {
        let mut entries = m.metadata;
        match m.name.as_str() {
            META_RUN => {
                self.header = entries
                    .remove("header")
                    .and_then(|h| serde_json::from_str(&h).ok());
            }
            META_ROBOT => self.urdf = entries.remove("urdf"),
            META_END => self.how = entries.remove("how"),
            _ => {}
        }
    }

    fn message(&mut self, channel: u16, data: &[u8]) {
        let Some(chan) = self.chans.get(&channel) else {
            self.undecoded += 1;
            return;
        };
        if let Some(stats) = self.channels.get_mut(chan.index) {
            stats.messages += 1;
        }
        fn push<T: serde::de::DeserializeOwned>(v: &mut Vec<T>, data: &[u8]) -> bool {
            serde_json::from_slice(data).map(|x| v.push(x)).is_ok()
        }
        let ok = match chan.topic.as_str() {
            schema::JOINT_STATES => push(&mut self.joints, data),
            schema::CONTROL => push(&mut self.control, data),
            schema::TOUCH => push(&mut self.touch, data),
            schema::OBJECTS => push(&mut self.objects, data),
            schema::TRANSITIONS => push(&mut self.transitions, data),
            schema::METRICS => push(&mut self.metrics, data),
            schema::CONTACTS => push(&mut self.contacts, data),
            schema::OPERATOR => push(&mut self.operator, data),
            _ => true,
        };
        if !ok {
            self.undecoded += 1;
        }
    }
}
