//! Integration tests of saen-sim (one binary; run in release:
//! `cargo test -p saen-sim --release`). `support` does crudely what the
//! controller will do (arm PI loop), `grasp` finds pinch postures by IK.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;
mod determinism;
mod errors;
mod grasp;
mod hold_spring;
mod pinch;
mod plant;
mod press;
mod scenario;
mod support;
mod sweep;
mod touch;
