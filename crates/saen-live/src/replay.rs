//! [`replay`]: a run record streamed to a [`Live`] server at its recorded pace.
//!
//! Messages go out in file order (log time order, as the recorder wrote them) on the record
//! channels whose topics the server has; the skin picture and tiles are drawn from
//! `/saen/skin` as in a live run. A cut record (killed writer) replays up to its last
//! complete chunk. Pacing sleeps in the replay thread only; the server's publisher and the
//! clients' queues behave as in a live run.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use mcap::read::{ChunkFlattener, Options};
use mcap::records::Record as McapRecord;
use saen_record::schema;

use crate::{Live, LiveError};

/// How a record is replayed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReplayOptions {
    /// Simulated seconds per wall second (1: recorded pace; 2: twice as fast).
    pub speed: f64,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        Self { speed: 1.0 }
    }
}

/// What a replay sent.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplaySummary {
    /// The record.
    pub path: PathBuf,
    /// Messages handed to the server.
    pub messages: u64,
    /// Messages on topics the server does not have (skipped).
    pub skipped: u64,
    /// Simulated time covered (s): last log time minus first.
    pub sim_s: f64,
    /// Whether `stop` ended it early.
    pub interrupted: bool,
    /// Why reading stopped before the data end, for a cut record.
    pub cut: Option<String>,
}

/// Reads `path` whole (a record is a few MB per simulated minute).
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, LiveError> {
    std::fs::read(path).map_err(|source| LiveError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Streams the record in `bytes` (read from `path`) to `live`, sleeping between messages so
/// that log times advance at `options.speed` × wall time; returns early when `stop` is set.
pub fn replay(
    path: &Path,
    bytes: &[u8],
    live: &Live,
    options: ReplayOptions,
    stop: &AtomicBool,
) -> Result<ReplaySummary, LiveError> {
    let speed = options.speed;
    if !(speed.is_finite() && speed > 0.0) {
        return Err(LiveError::Speed { speed });
    }
    if !bytes.starts_with(mcap::MAGIC) {
        return Err(LiveError::NotARecord {
            path: path.to_path_buf(),
        });
    }
    let mcap_err = |source| LiveError::Mcap {
        path: path.to_path_buf(),
        source,
    };
    let reader = ChunkFlattener::new_with_options(bytes, Options::IgnoreEndMagic.into())
        .map_err(mcap_err)?;
    let topics: Vec<&'static str> = schema::channels().iter().map(|c| c.topic).collect();
    let mut channels: BTreeMap<u16, Option<&'static str>> = BTreeMap::new();
    let mut summary = ReplaySummary {
        path: path.to_path_buf(),
        messages: 0,
        skipped: 0,
        sim_s: 0.0,
        interrupted: false,
        cut: None,
    };
    let mut start: Option<(u64, Instant)> = None;
    for item in reader {
        if stop.load(Ordering::SeqCst) {
            summary.interrupted = true;
            break;
        }
        let record = match item {
            Ok(McapRecord::DataEnd(_)) => break,
            Ok(r) => r,
            Err(e) => {
                summary.cut = Some(e.to_string());
                break;
            }
        };
        match record {
            McapRecord::Channel(c) => {
                let known = topics.iter().copied().find(|t| *t == c.topic);
                channels.insert(c.id, known);
            }
            McapRecord::Message { header, data } => {
                let Some(Some(topic)) = channels.get(&header.channel_id).copied() else {
                    summary.skipped += 1;
                    continue;
                };
                let (t0, wall0) = *start.get_or_insert((header.log_time, Instant::now()));
                let sim = header.log_time.saturating_sub(t0) as f64 * 1e-9;
                summary.sim_s = summary.sim_s.max(sim);
                pace(wall0 + Duration::from_secs_f64(sim / speed), stop);
                live.publish(topic, header.log_time, &data);
                summary.messages += 1;
            }
            _ => {}
        }
    }
    Ok(summary)
}

/// Sleeps until `due`, in short steps so that `stop` is seen.
fn pace(due: Instant, stop: &AtomicBool) {
    loop {
        let now = Instant::now();
        if now >= due || stop.load(Ordering::SeqCst) {
            return;
        }
        std::thread::sleep((due - now).min(Duration::from_millis(50)));
    }
}
