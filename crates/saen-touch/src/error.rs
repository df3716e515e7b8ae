//! Errors of the touch sensor layer.

use saen_config::Diagnostics;

/// Errors from setting up or feeding the touch sensor.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TouchError {
    /// A frame's taxel count does not match the layout.
    #[error("touch frame has {found} taxels, the layout has {expected}")]
    FrameSize {
        /// Taxels in the layout.
        expected: usize,
        /// Taxels in the frame.
        found: usize,
    },
    /// A location name that the hand description does not have.
    #[error("unknown location `{name}`{}", suggest(suggestion))]
    UnknownLocation {
        /// What was asked for.
        name: String,
        /// A close name.
        suggestion: Option<String>,
    },
    /// A location name given twice.
    #[error("location `{name}` exists already")]
    DuplicateLocation {
        /// The name.
        name: String,
    },
    /// A taxel index beyond the layout.
    #[error("taxel {index} does not exist (the layout has {count})")]
    UnknownTaxel {
        /// The index given.
        index: usize,
        /// Taxels in the layout.
        count: usize,
    },
    /// A sensor or readout setting out of range.
    #[error("touch setting `{name}` = {value}: {reason}")]
    BadSetting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// A skin's socket could not be opened.
    #[error("skin socket {address}: {source}")]
    Socket {
        /// The address.
        address: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A touch configuration file has problems.
    #[error("{diagnostics}")]
    Config {
        /// Every problem found, with positions.
        diagnostics: Box<Diagnostics>,
    },
    /// A frame file (JSON) could not be read.
    #[error("frame file {file}: {message}")]
    FrameFile {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
}

fn suggest(s: &Option<String>) -> String {
    s.as_ref()
        .map(|s| format!(" (did you mean `{s}`?)"))
        .unwrap_or_default()
}
