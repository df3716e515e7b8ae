//! saen-config: reading saen's TOML configuration files with every problem
//! reported at once.
//!
//! It is the one diagnostics layer under hand descriptions (saen-model), task
//! files (saen-task), scenarios (saen-sim), touch settings (saen-touch) and
//! hardware files (saen-dynamixel), so that they all report the same way. It is
//! not a schema library: each reader asks for its keys through a
//! [`TableReader`] and decides what they mean. It knows nothing of robots.
//!
//! saen's configuration files (hand descriptions, task files, scenarios) are
//! read through [`TableReader`], which records each problem — a missing key, a
//! wrong type, a non-finite number, an unknown key with a "did you mean" —
//! into a shared [`Collector`] instead of stopping at the first one. The
//! result is a [`Diagnostics`] list whose entries carry byte spans, rendered
//! as `file:line:col` by [`Diagnostics`]'s `Display` (and as labelled source
//! snippets by the CLI).

mod diagnostic;
mod limits;
mod reader;
mod source;
mod suggest;

pub use diagnostic::{Collector, Diagnostic, Diagnostics, Severity};
pub use limits::{
    MAX_FILE_BYTES, MAX_TOML_DEPTH, MAX_XML_DEPTH, read_text, read_text_limited, toml_depth,
    xml_depth,
};
pub use reader::{TableReader, Value, parse_document};
pub use source::Source;
pub use suggest::{did_you_mean, edit_distance};
