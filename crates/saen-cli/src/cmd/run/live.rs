//! `saen run --live`: the Foxglove server, and the session's [`Recording`] opened to the file,
//! the live stream, or both.
//!
//! The live stream is a [`MessageTap`](saen_record::MessageTap) on the recorder: every message
//! the record gets is also handed to saen-live's bounded drop-oldest queue, so the control
//! loop never waits on a client.

use std::net::SocketAddr;
use std::path::Path;

use miette::{Result, miette};
use saen_live::{Live, LiveConfig, LiveSummary};
use saen_record::{RecordConfig, RunInfo, RunRecorder};
use saen_session::Recording;
use saen_task::Task;
use saen_task::runner::Runner;

/// Starts the live server (`--live`) and says where on stderr.
pub fn start(addr: Option<SocketAddr>, task: &Task) -> Result<Option<Live>> {
    let Some(addr) = addr else {
        return Ok(None);
    };
    let live = Live::start(addr, Some(&task.robot), &LiveConfig::default())
        .map_err(|e| miette!("--live: {e}"))?;
    eprintln!(
        "live: ws://{} (Foxglove: open connection, Foxglove WebSocket)",
        live.addr()
    );
    Ok(Some(live))
}

/// The session's recording: to the file at `path`, to `live`, to both, or none.
pub fn recording(
    path: Option<&Path>,
    live: Option<&Live>,
    info: &RunInfo,
    runner: &Runner,
) -> Result<Option<Recording>> {
    let config = RecordConfig::default();
    let rec = match (path, live) {
        (None, None) => return Ok(None),
        (Some(p), None) => RunRecorder::create(p, info, config),
        (Some(p), Some(l)) => {
            RunRecorder::create(p, info, config).map(|r| r.with_tap(Box::new(l.tap())))
        }
        (None, Some(l)) => RunRecorder::stream(info, config, Box::new(l.tap())),
    }
    .map_err(|e| miette!("run record: {e}"))?;
    Ok(Some(Recording::new(rec, runner)))
}

/// Stops the live server (after the recording is finalized) and prints its counts.
pub fn finish(live: Option<Live>) {
    if let Some(s) = live.map(Live::finish) {
        print_summary(&s);
    }
}

fn print_summary(s: &LiveSummary) {
    outln!(
        "live: {} messages queued, {} dropped (oldest first, publisher behind), {} published, {} skin images, {} subscriptions",
        s.queued,
        s.dropped,
        s.published,
        s.skin_images,
        s.subscriptions
    );
}
