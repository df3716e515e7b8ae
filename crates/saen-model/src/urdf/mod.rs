//! URDF import (via `urdf-rs`) into a [`Model`](crate::Model).
//!
//! Supported joint types: revolute, continuous, prismatic, fixed (floating,
//! planar and spherical are refused). `mimic` becomes a coupling. A
//! `<limit>` velocity or effort of 0 (or absent) means "no limit". Geometry
//! is kept (meshes by file name only). Problems are reported with the line of
//! the offending element, found by [`elements::scan`] since `urdf-rs` does
//! not give positions. Absurd magnitudes (a 1e308 kg mass, effort or mimic
//! multiplier) are refused at their attribute's line and column
//! ([`magnitude`]).

mod convert;
mod elements;
pub mod magnitude;

pub use convert::model_from_urdf_str;
