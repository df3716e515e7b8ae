//! Integration tests of saen-model (one binary; modules mirror `src/`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, missing_docs)]

mod common;
mod hand;
mod kinematics;
mod reference_k;
mod shipped;
mod taxels;
mod thumb;
mod tree;
mod urdf_errors;
