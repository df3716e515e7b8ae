//! [`HardwareError`]: what can go wrong before a run starts (the file, the port, the
//! servos' first answers). Failures during a run are watchdog [`Trip`](crate::Trip)s.

use std::path::PathBuf;

use saen_config::Diagnostics;

/// Errors of the hardware file, opening the bus and preparing the servos.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HardwareError {
    /// The hardware file could not be read.
    #[error("cannot read {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The hardware file has problems (all of them listed, `file:line:col`).
    #[error("{diagnostics}")]
    File {
        /// The problems.
        diagnostics: Box<Diagnostics>,
    },
    /// No port given, neither in the file's `[bus]` nor with `--port`.
    #[error("no serial port: set `[bus] port` in the hardware file or pass --port")]
    NoPort,
    /// The serial port could not be opened.
    #[error("cannot open serial port {}: {source}", port.display())]
    Open {
        /// The port.
        port: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A servo did not answer (or answered wrongly) while being prepared.
    #[error("servo {id} (DOF `{dof}`) {during}: {source}")]
    Servo {
        /// Bus ID.
        id: u8,
        /// DOF it drives.
        dof: String,
        /// What saen was doing (`does not answer ping`, `refused its operating mode` …).
        during: &'static str,
        /// The bus error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
    /// A servo reports a hardware error (overload, overheating …) before the run.
    #[error(
        "servo {id} (DOF `{dof}`) reports hardware error status {status:#04x} ({}); \
         power-cycle or reboot it before running",
        crate::watchdog::hardware_error_text(*status)
    )]
    ServoFault {
        /// Bus ID.
        id: u8,
        /// DOF.
        dof: String,
        /// Hardware error status (address 70).
        status: u8,
    },
    /// A joint starts outside its model limits: the zero offset or direction is wrong, or
    /// the hand was moved by hand.
    #[error(
        "DOF `{dof}` (servo {id}) reads {q:.3} outside its limits [{lower:.3}, {upper:.3}]; \
         check `zero_offset` and `direction` in the hardware file"
    )]
    OutOfLimits {
        /// DOF.
        dof: String,
        /// Bus ID.
        id: u8,
        /// Measured joint position.
        q: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
    /// The touch skin's socket could not be opened.
    #[error("the touch skin ([skin] in the hardware file): {source}")]
    Skin {
        /// The touch error.
        #[source]
        source: saen_touch::TouchError,
    },
    /// The touch skin's serial port could not be opened or set up.
    #[error("the touch skin ([skin] serial = {}): cannot {what}: {source}", path.display())]
    SkinPort {
        /// The port.
        path: std::path::PathBuf,
        /// What failed.
        what: &'static str,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The bus failed while preparing.
    #[error("the servo bus failed while {during}: {source}")]
    Bus {
        /// What saen was doing.
        during: &'static str,
        /// The bus error.
        #[source]
        source: Box<dyn std::error::Error + Send + Sync>,
    },
}
