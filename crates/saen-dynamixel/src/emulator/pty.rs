//! The pseudo-terminal the emulator answers on, and the link (symlink) to its slave side.

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::time::Duration;

use nix::fcntl::OFlag;
use nix::poll::{PollFd, PollFlags, PollTimeout, poll};
use nix::pty::{PtyMaster, grantpt, posix_openpt, ptsname_r, unlockpt};
use nix::sys::termios::{SetArg, cfmakeraw, tcgetattr, tcsetattr};

use super::EmulatorError;

/// A pty whose slave is linked at a path. Dropping it closes both sides and removes the
/// link: a client on the slave then sees its port fail (the "vanish" fault).
pub struct LinkedPty {
    master: PtyMaster,
    /// Kept open so the master never reads EIO while no client is connected.
    _slave: File,
    link: PathBuf,
}

fn sys(what: &'static str) -> impl Fn(nix::Error) -> EmulatorError {
    move |e| EmulatorError::Pty {
        what,
        source: std::io::Error::from(e),
    }
}

impl LinkedPty {
    /// Opens a pty in raw mode and links its slave at `link` (replacing an existing symlink,
    /// never another kind of file).
    pub fn open(link: &Path) -> Result<Self, EmulatorError> {
        let master = posix_openpt(OFlag::O_RDWR | OFlag::O_NOCTTY).map_err(sys("posix_openpt"))?;
        grantpt(&master).map_err(sys("grantpt"))?;
        unlockpt(&master).map_err(sys("unlockpt"))?;
        let slave_path = ptsname_r(&master).map_err(sys("ptsname_r"))?;
        let slave = File::options()
            .read(true)
            .write(true)
            .open(&slave_path)
            .map_err(|source| EmulatorError::Pty {
                what: "open the slave side",
                source,
            })?;
        let mut t = tcgetattr(&slave).map_err(sys("tcgetattr"))?;
        cfmakeraw(&mut t);
        tcsetattr(&slave, SetArg::TCSANOW, &t).map_err(sys("tcsetattr"))?;
        match std::fs::symlink_metadata(link) {
            Ok(m) if m.file_type().is_symlink() => {
                std::fs::remove_file(link).map_err(|source| EmulatorError::Link {
                    link: link.to_path_buf(),
                    source,
                })?;
            }
            Ok(_) => {
                return Err(EmulatorError::Link {
                    link: link.to_path_buf(),
                    source: std::io::Error::new(
                        std::io::ErrorKind::AlreadyExists,
                        "exists and is not a symlink; not replacing it",
                    ),
                });
            }
            Err(_) => {}
        }
        std::os::unix::fs::symlink(&slave_path, link).map_err(|source| EmulatorError::Link {
            link: link.to_path_buf(),
            source,
        })?;
        Ok(Self {
            master,
            _slave: slave,
            link: link.to_path_buf(),
        })
    }

    /// Waits up to `timeout` for bytes; returns how many were read into `buf` (0: none).
    pub fn read_some(&mut self, buf: &mut [u8], timeout: Duration) -> Result<usize, EmulatorError> {
        let ms = u16::try_from(timeout.as_millis()).unwrap_or(u16::MAX);
        let ready = {
            let mut fds = [PollFd::new(self.master_fd(), PollFlags::POLLIN)];
            match poll(&mut fds, PollTimeout::from(ms)) {
                Ok(n) => n,
                // A signal (Ctrl-C) woke us: the caller checks its stop flag.
                Err(nix::Error::EINTR) => return Ok(0),
                Err(e) => return Err(sys("poll")(e)),
            }
        };
        if ready == 0 {
            return Ok(0);
        }
        match self.master.read(buf) {
            Ok(n) => Ok(n),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => Ok(0),
            Err(source) => Err(EmulatorError::Pty {
                what: "read",
                source,
            }),
        }
    }

    fn master_fd(&self) -> std::os::fd::BorrowedFd<'_> {
        use std::os::fd::AsFd;
        self.master.as_fd()
    }

    /// Makes [`try_send`](Self::try_send) give up instead of waiting when the client's
    /// input queue is full (a skin on a cable does not wait for its reader either).
    pub fn set_nonblocking(&self) -> Result<(), EmulatorError> {
        use nix::fcntl::{FcntlArg, fcntl};
        let flags = fcntl(self.master_fd(), FcntlArg::F_GETFL).map_err(sys("fcntl"))?;
        let flags = OFlag::from_bits_truncate(flags) | OFlag::O_NONBLOCK;
        fcntl(self.master_fd(), FcntlArg::F_SETFL(flags)).map_err(sys("fcntl"))?;
        Ok(())
    }

    /// Writes what fits of `bytes` without waiting (after
    /// [`set_nonblocking`](Self::set_nonblocking)); returns how many were written.
    pub fn try_send(&mut self, bytes: &[u8]) -> usize {
        // "Would block" (the queue is full) and any other failure: nothing written.
        self.master.write(bytes).unwrap_or(0)
    }

    /// Sends bytes to the client.
    pub fn send(&mut self, bytes: &[u8]) -> Result<(), EmulatorError> {
        self.master
            .write_all(bytes)
            .map_err(|source| EmulatorError::Pty {
                what: "write",
                source,
            })
    }
}

impl Drop for LinkedPty {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.link);
    }
}
