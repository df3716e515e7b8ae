//! Integration tests of saen-control (one binary; modules mirror `src/`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod baseline;
mod common;
mod controller;
mod finite;
mod joint;
mod limits;
mod lsq;
mod plant;
