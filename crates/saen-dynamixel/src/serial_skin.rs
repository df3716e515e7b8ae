//! [`SerialSkin`]: a real skin's taxel frames from a serial port (a USB CDC device, a UART,
//! or the emulator's pseudo-terminal), as a [`TouchSource`].
//!
//! The port is opened non-blocking and put in raw mode (termios: no echo, no line
//! discipline, 8 data bits, the file's baud rate). Each [`TouchSource::latest`] reads what
//! has arrived (at most [`MAX_READS`] reads into a buffer sized at open: no allocation in the
//! cycle), cuts it into frames with saen-touch's [`StreamFramer`] (resynchronising on the
//! magic after garbage and cut frames) and hands them to the same [`SkinReceiver`] as the
//! UDP source: frames are stamped at receipt, and one older than two scan periods reads as
//! no data, so force events never fire on a skin that went quiet.

use std::fs::File;
use std::io::Read;
use std::os::unix::fs::OpenOptionsExt;
use std::path::{Path, PathBuf};

use nix::fcntl::OFlag;
use nix::sys::termios::{BaudRate, SetArg, SpecialCharacterIndices, cfmakeraw, cfsetspeed};
use nix::sys::termios::{FlushArg, tcflush, tcgetattr, tcsetattr};
use saen_touch::{Scan, SkinReceiver, SkinStats, StreamFramer, TouchSource};

use crate::HardwareError;

/// Reads per [`TouchSource::latest`] call at most (bounded work per cycle).
pub const MAX_READS: usize = 16;

/// The baud rates a serial skin may use (bit/s).
pub const BAUD_RATES: [u32; 10] = [
    9_600, 19_200, 38_400, 57_600, 115_200, 230_400, 460_800, 921_600, 1_000_000, 2_000_000,
];

fn baud_rate(baud: u32) -> Option<BaudRate> {
    Some(match baud {
        9_600 => BaudRate::B9600,
        19_200 => BaudRate::B19200,
        38_400 => BaudRate::B38400,
        57_600 => BaudRate::B57600,
        115_200 => BaudRate::B115200,
        230_400 => BaudRate::B230400,
        460_800 => BaudRate::B460800,
        921_600 => BaudRate::B921600,
        1_000_000 => BaudRate::B1000000,
        2_000_000 => BaudRate::B2000000,
        _ => return None,
    })
}

/// A skin sending taxel frames down a serial line.
#[derive(Debug)]
pub struct SerialSkin {
    port: File,
    path: PathBuf,
    framer: StreamFramer,
    receiver: SkinReceiver,
}

impl SerialSkin {
    /// Opens `path` at `baud` bit/s (one of [`BAUD_RATES`]) for frames of `taxels` taxels
    /// scanned every `scan_period` s.
    pub fn open(
        path: &Path,
        baud: u32,
        taxels: usize,
        scan_period: f64,
    ) -> Result<Self, HardwareError> {
        let skin = |source| HardwareError::Skin { source };
        let receiver = SkinReceiver::new(taxels, scan_period).map_err(skin)?;
        let framer = StreamFramer::new(taxels).map_err(skin)?;
        let port_error = |what: &'static str, source: std::io::Error| HardwareError::SkinPort {
            path: path.to_path_buf(),
            what,
            source,
        };
        let speed = baud_rate(baud).ok_or_else(|| {
            port_error(
                "set its speed",
                std::io::Error::new(
                    std::io::ErrorKind::InvalidInput,
                    format!("{baud} bit/s is not one of {BAUD_RATES:?}"),
                ),
            )
        })?;
        let port = File::options()
            .read(true)
            .write(true)
            .custom_flags((OFlag::O_NOCTTY | OFlag::O_NONBLOCK).bits())
            .open(path)
            .map_err(|e| port_error("open it", e))?;
        let mut t = tcgetattr(&port).map_err(|e| port_error("read its settings", e.into()))?;
        cfmakeraw(&mut t);
        cfsetspeed(&mut t, speed).map_err(|e| port_error("set its speed", e.into()))?;
        // Reads return what is there, at once (the fd is non-blocking as well).
        t.control_chars[SpecialCharacterIndices::VMIN as usize] = 0;
        t.control_chars[SpecialCharacterIndices::VTIME as usize] = 0;
        tcsetattr(&port, SetArg::TCSANOW, &t).map_err(|e| port_error("set raw mode", e.into()))?;
        // Bytes queued before saen opened the port are old scans: stamped at receipt they
        // would pass for fresh ones.
        tcflush(&port, FlushArg::TCIFLUSH).map_err(|e| port_error("flush its input", e.into()))?;
        Ok(Self {
            port,
            path: path.to_path_buf(),
            framer,
            receiver,
        })
    }

    /// The port's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What the source has seen so far.
    pub fn stats(&self) -> SkinStats {
        self.receiver.stats()
    }

    /// Takes every complete frame read so far.
    fn take_frames(&mut self, now: f64) {
        while let Some(frame) = self.framer.next_frame() {
            self.receiver.take(frame, now);
        }
        self.receiver.count_malformed(self.framer.take_cut());
        self.receiver.count_skipped(self.framer.take_skipped());
    }
}

impl TouchSource for SerialSkin {
    fn taxel_count(&self) -> usize {
        self.receiver.taxel_count()
    }

    fn latest(&mut self, now: f64) -> Option<Scan<'_>> {
        for _ in 0..MAX_READS {
            match self.port.read(self.framer.spare()) {
                Ok(0) => break,
                Ok(n) => {
                    self.framer.filled(n);
                    self.take_frames(now);
                }
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                // A pty whose other side closed reads EIO; a USB device unplugged, ENXIO.
                Err(_) => {
                    self.receiver.count_io_error();
                    break;
                }
            }
        }
        self.receiver.latest(now)
    }
}
