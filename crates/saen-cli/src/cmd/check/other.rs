//! `saen check` on robot files (URDF, hand description) and touch settings.

use std::path::Path;

use saen_config::Source;
use saen_model::{ModelError, Robot};
use saen_touch::{TouchConfig, TouchError};

use super::Verdict;
use super::kind::FileKind;

/// A URDF (with its `<stem>.hand.toml` if there) or a hand description.
pub fn robot(path: &Path, kind: FileKind) -> Verdict {
    match Robot::from_path(path) {
        Ok(r) => {
            outln!(
                "{}: ok — {} `{}`: {} DOF, {} links, {} locations, {} taxels",
                path.display(),
                kind.name(),
                r.name(),
                r.model.dof(),
                r.model.links().len(),
                r.hand.locations().len(),
                r.hand.taxels.len()
            );
            Verdict::Ok
        }
        Err(ModelError::Config { diagnostics }) => {
            eprintln!("{diagnostics}");
            eprintln!("{}: {} error(s)", path.display(), diagnostics.error_count());
            Verdict::Errors
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            Verdict::Errors
        }
    }
}

/// Touch settings (`[sensor]`, `[readout]`).
pub fn touch_settings(path: &Path, text: String) -> Verdict {
    match TouchConfig::from_toml(&Source::new(path.display().to_string(), text)) {
        Ok(_) => {
            outln!("{}: ok — touch settings", path.display());
            Verdict::Ok
        }
        Err(TouchError::Config { diagnostics }) => {
            eprintln!("{diagnostics}");
            eprintln!("{}: {} error(s)", path.display(), diagnostics.error_count());
            Verdict::Errors
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            Verdict::Errors
        }
    }
}
