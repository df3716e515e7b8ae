//! Integration tests of saen-live: a Foxglove WebSocket protocol client against the live
//! server fed by a run recorder, and against a replay.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod client;
mod live;
mod replay;
