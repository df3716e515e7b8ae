//! Integration tests of saen-task (one binary; modules mirror `src/`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod builder;
mod common;
mod events;
mod file;
mod request;
mod runner;
