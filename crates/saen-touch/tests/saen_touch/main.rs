//! Integration tests of saen-touch (one binary; modules mirror `src/`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;
mod config;
mod contact;
mod effects;
mod frame_file;
mod picture;
mod readout;
mod simulated;
mod wire;
