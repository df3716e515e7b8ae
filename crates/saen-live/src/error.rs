//! [`LiveError`]: what can go wrong serving or replaying a run.

use std::net::SocketAddr;
use std::path::PathBuf;

/// A live-server or replay failure.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum LiveError {
    /// The WebSocket server could not start (address in use, not a local address, …).
    #[error("live server on {addr}: {source}")]
    Start {
        /// The address asked for.
        addr: SocketAddr,
        /// The SDK's error.
        #[source]
        source: foxglove::FoxgloveError,
    },
    /// A channel could not be created.
    #[error("live channel {topic}: {source}")]
    Channel {
        /// Its topic.
        topic: String,
        /// The SDK's error.
        #[source]
        source: foxglove::FoxgloveError,
    },
    /// The skin picture could not be laid out for this robot.
    #[error("skin picture: {source}")]
    Skin {
        /// saen-touch's error.
        #[source]
        source: saen_touch::TouchError,
    },
    /// A record to replay could not be read.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A record to replay is not a readable MCAP file.
    #[error("{}: not a readable MCAP record: {source}", path.display())]
    Mcap {
        /// The file.
        path: PathBuf,
        /// The mcap crate's error.
        #[source]
        source: mcap::McapError,
    },
    /// A file to replay does not start with the MCAP magic.
    #[error("{}: not an MCAP file (no MCAP magic at the start)", path.display())]
    NotARecord {
        /// The file.
        path: PathBuf,
    },
    /// `--speed` must be a positive finite factor.
    #[error("replay speed {speed} must be a positive number")]
    Speed {
        /// What was given.
        speed: f64,
    },
}
