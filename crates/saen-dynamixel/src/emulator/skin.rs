//! [`SkinSender`]: the emulator's touch skin — one taxel frame ([`saen_touch::wire`] format)
//! per scan period, to a UDP address or down a pseudo-terminal linked at a path (a serial
//! skin), so saen's [`UdpSkin`](saen_touch::UdpSkin) and
//! [`SerialSkin`](crate::SerialSkin) paths are tested end to end without a skin. It sends
//! from its start until `stop_after` s after the run start (the first torque on, shared with
//! the bus emulator), then goes quiet like a skin whose cable came loose (a serial link stays
//! open, silent). With `noise`, a serial line also carries garbage between frames and some
//! frames cut short, as a noisy cable would.

use std::net::{SocketAddr, UdpSocket};
use std::path::Path;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use saen_touch::wire;

use super::{EmulatorError, LinkedPty};

/// Where the frames go.
enum Out {
    Udp { socket: UdpSocket, to: SocketAddr },
    Serial { pty: LinkedPty, noise: bool },
}

impl std::fmt::Debug for Out {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Out::Udp { to, .. } => write!(f, "udp {to}"),
            Out::Serial { noise, .. } => write!(f, "serial (noise: {noise})"),
        }
    }
}

/// A pretend skin sending the same pressures every scan.
#[derive(Debug)]
pub struct SkinSender {
    out: Out,
    pressures: Vec<f32>,
    period: Duration,
    stop_after: Option<f64>,
}

/// What a sender did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SkinSent {
    /// Frames sent (whole, or cut short on purpose with `noise`).
    pub frames: u64,
    /// Sends that failed (UDP: nobody listening yet; serial: the reader's queue full).
    pub failed: u64,
}

/// Garbage sent before every 5th frame with `noise`: bytes, a stray magic with a bad header.
const GARBAGE: &[u8] = b"\x00\xff\x13SKIN\x09\x07noise";

fn checked(pressures: &[f32]) -> Result<(), EmulatorError> {
    let mut probe = Vec::new();
    wire::encode(0, 0, pressures, &mut probe)
        .map(|_| ())
        .map_err(|e| EmulatorError::Skin {
            reason: e.to_string(),
        })
}

impl SkinSender {
    /// A sender of `pressures` (Pa, layout order) to `to` every `period`, going quiet
    /// `stop_after` s after the run start (never, with `None`).
    pub fn new(
        to: SocketAddr,
        pressures: Vec<f32>,
        period: Duration,
        stop_after: Option<f64>,
    ) -> Result<Self, EmulatorError> {
        checked(&pressures)?;
        let local: SocketAddr = if to.is_ipv4() {
            ([0, 0, 0, 0], 0).into()
        } else {
            (std::net::Ipv6Addr::UNSPECIFIED, 0).into()
        };
        let socket = UdpSocket::bind(local).map_err(|e| EmulatorError::Skin {
            reason: format!("cannot open a UDP socket: {e}"),
        })?;
        Ok(Self {
            out: Out::Udp { socket, to },
            pressures,
            period: period.max(Duration::from_micros(100)),
            stop_after,
        })
    }

    /// A serial skin: a pseudo-terminal linked at `link` (what a hardware file's
    /// `[skin] serial` names), frames written down it; with `noise`, garbage before every
    /// 5th frame and every 7th frame cut short.
    pub fn serial(
        link: &Path,
        pressures: Vec<f32>,
        period: Duration,
        stop_after: Option<f64>,
        noise: bool,
    ) -> Result<Self, EmulatorError> {
        checked(&pressures)?;
        let pty = LinkedPty::open(link)?;
        pty.set_nonblocking()?;
        Ok(Self {
            out: Out::Serial { pty, noise },
            pressures,
            period: period.max(Duration::from_micros(100)),
            stop_after,
        })
    }

    /// Sends one encoded frame (number `seq`).
    fn send(&mut self, frame: &[u8], seq: u32, sent: &mut SkinSent) {
        let ok = match &mut self.out {
            Out::Udp { socket, to } => socket.send_to(frame, *to).is_ok(),
            Out::Serial { pty, noise } => {
                if *noise && seq % 5 == 4 {
                    pty.try_send(GARBAGE);
                }
                let bytes = if *noise && seq % 7 == 6 {
                    &frame[..frame.len() / 2]
                } else {
                    frame
                };
                pty.try_send(bytes) == bytes.len()
            }
        };
        if ok {
            sent.frames += 1;
        } else {
            sent.failed += 1;
        }
    }

    /// Sends until `stop` is raised or the stop time passes (a serial link then stays
    /// open, silent, until `stop`).
    pub fn run(mut self, run_start: &OnceLock<Instant>, stop: &dyn Fn() -> bool) -> SkinSent {
        let started = Instant::now();
        let mut sent = SkinSent::default();
        let mut buf = Vec::with_capacity(wire::HEADER_LEN + 4 * self.pressures.len());
        let mut next = started;
        let mut seq: u32 = 0;
        while !stop() {
            let quiet = match (self.stop_after, run_start.get()) {
                (Some(after), Some(t0)) => t0.elapsed().as_secs_f64() >= after,
                _ => false,
            };
            if quiet {
                if matches!(self.out, Out::Serial { .. }) {
                    while !stop() {
                        std::thread::sleep(self.period);
                    }
                }
                break;
            }
            let us = u64::try_from(started.elapsed().as_micros()).unwrap_or(u64::MAX);
            if wire::encode(seq, us, &self.pressures, &mut buf).is_ok() {
                self.send(&buf, seq, &mut sent);
            }
            seq = seq.wrapping_add(1);
            next += self.period;
            let now = Instant::now();
            if next > now {
                std::thread::sleep(next - now);
            } else {
                next = now;
            }
        }
        sent
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_sends_frames_and_goes_quiet_after_the_stop_time() {
        let rx = UdpSocket::bind("127.0.0.1:0").unwrap();
        let to = rx.local_addr().unwrap();
        let sender =
            SkinSender::new(to, vec![1.0, 2.0], Duration::from_millis(2), Some(0.0)).unwrap();
        let start = OnceLock::new();
        start.set(Instant::now()).unwrap();
        // Stop time 0 after a run start already passed: nothing is sent.
        assert_eq!(sender.run(&start, &|| false).frames, 0);
        let sender = SkinSender::new(to, vec![1.0, 2.0], Duration::from_millis(2), None).unwrap();
        let t0 = Instant::now();
        let sent = sender.run(&OnceLock::new(), &|| {
            t0.elapsed() > Duration::from_millis(30)
        });
        assert!(sent.frames >= 2, "{sent:?}");
        let mut buf = [0u8; 64];
        let n = rx.recv(&mut buf).unwrap();
        let f = wire::decode(&buf[..n]).unwrap();
        assert_eq!(f.pressures().collect::<Vec<_>>(), vec![1.0, 2.0]);
        assert!(SkinSender::new(to, vec![], Duration::from_millis(2), None).is_err());
    }
}
