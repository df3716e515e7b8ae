//! [`UdpSkin`]: a real skin's taxel frames from a UDP socket ([`wire`](crate::wire) format),
//! as a [`TouchSource`].
//!
//! The skin scans at its own period and sends one datagram per scan. [`TouchSource::latest`]
//! drains the socket without blocking (at most [`MAX_DRAIN`] datagrams per call, into buffers
//! sized at bind time: no allocation in the cycle), keeps the newest well-formed frame and
//! stamps it with the caller's `now` at receipt (the skin's clock is not the host's; the
//! sensor timestamp only orders frames). A frame older than two scan periods is **stale**:
//! `latest` returns `None`, and the runner reads "no data" at every location, so force
//! events never fire on old pressure. Malformed, mis-sized and out-of-order datagrams are
//! counted ([`SkinStats`]) and dropped.

use std::net::{SocketAddr, UdpSocket};

use crate::wire::{self, MAX_FRAME_LEN};
use crate::{Scan, TaxelStatus, TouchError, TouchFrame, TouchSource};

/// Datagrams read per [`TouchSource::latest`] call at most (bounded work per cycle; a skin
/// sending faster than this per control period falls behind, and its frames go stale).
pub const MAX_DRAIN: usize = 64;

/// What the source has seen.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SkinStats {
    /// Frames accepted.
    pub frames: u64,
    /// Datagrams that were not a valid frame (length, magic, version, count).
    pub malformed: u64,
    /// Valid frames with another taxel count than the layout's.
    pub wrong_size: u64,
    /// Frames whose sequence number or sensor time did not advance (late or repeated).
    pub out_of_order: u64,
    /// Socket errors other than "nothing to read".
    pub socket_errors: u64,
}

/// A skin sending taxel frames to a UDP port.
#[derive(Debug)]
pub struct UdpSkin {
    socket: UdpSocket,
    buf: Vec<u8>,
    frame: TouchFrame,
    scan_period: f64,
    received: Option<f64>,
    last: Option<(u32, u64)>,
    seq: u64,
    stats: SkinStats,
}

impl UdpSkin {
    /// Binds `addr` (e.g. `0.0.0.0:7400`; port 0 picks one) for frames of `taxels` taxels
    /// sent every `scan_period` s.
    pub fn bind(addr: SocketAddr, taxels: usize, scan_period: f64) -> Result<Self, TouchError> {
        if !(1..=wire::MAX_TAXELS).contains(&taxels) {
            return Err(TouchError::BadSetting {
                name: "skin taxels",
                value: taxels as f64,
                reason: "a skin frame carries 1 to 8192 taxels (the robot's layout has none, or too many)",
            });
        }
        if !(scan_period.is_finite() && (1e-4..=1.0).contains(&scan_period)) {
            return Err(TouchError::BadSetting {
                name: "scan_period_s",
                value: scan_period,
                reason: "must be in 0.0001..=1 s",
            });
        }
        let socket = UdpSocket::bind(addr)
            .and_then(|s| s.set_nonblocking(true).map(|()| s))
            .map_err(|source| TouchError::Socket {
                address: addr.to_string(),
                source,
            })?;
        Ok(Self {
            socket,
            // One byte more than the largest frame: a longer datagram is cut there and
            // refused for its length.
            buf: vec![0; MAX_FRAME_LEN + 1],
            frame: TouchFrame::zeros(taxels),
            scan_period,
            received: None,
            last: None,
            seq: 0,
            stats: SkinStats::default(),
        })
    }

    /// The bound address (its port, when bound with port 0).
    pub fn local_addr(&self) -> Option<SocketAddr> {
        self.socket.local_addr().ok()
    }

    /// What the source has seen so far.
    pub fn stats(&self) -> SkinStats {
        self.stats
    }

    /// The skin's scan period (s).
    pub fn scan_period(&self) -> f64 {
        self.scan_period
    }

    /// Takes one datagram of `n` bytes received at `now`.
    fn take(&mut self, n: usize, now: f64) {
        let frame = match wire::decode(&self.buf[..n]) {
            Ok(f) => f,
            Err(_) => {
                self.stats.malformed += 1;
                return;
            }
        };
        if frame.taxel_count() != self.frame.len() {
            self.stats.wrong_size += 1;
            return;
        }
        if let Some((seq, us)) = self.last
            && (!wire::seq_after(frame.seq, seq) || frame.sensor_us < us)
        {
            self.stats.out_of_order += 1;
            return;
        }
        let step = self.last.map_or(0, |(seq, _)| frame.seq.wrapping_sub(seq));
        self.last = Some((frame.seq, frame.sensor_us));
        self.seq += u64::from(step);
        let values = self.frame.pressure.iter_mut().zip(&mut self.frame.status);
        for ((p, s), v) in values.zip(frame.pressures()) {
            *p = f64::from(v);
            *s = if v.is_finite() {
                TaxelStatus::Ok
            } else {
                TaxelStatus::Faulty
            };
        }
        self.frame.seq = self.seq;
        self.frame.stamp = now;
        self.received = Some(now);
        self.stats.frames += 1;
    }
}

impl TouchSource for UdpSkin {
    fn taxel_count(&self) -> usize {
        self.frame.len()
    }

    fn latest(&mut self, now: f64) -> Option<Scan<'_>> {
        for _ in 0..MAX_DRAIN {
            match self.socket.recv(&mut self.buf) {
                Ok(n) => self.take(n, now),
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
                Err(_) => {
                    self.stats.socket_errors += 1;
                    break;
                }
            }
        }
        let received = self.received?;
        if now - received > 2.0 * self.scan_period {
            return None;
        }
        Some(Scan {
            frame: &self.frame,
            age: self.frame.age(now),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair(taxels: usize) -> (UdpSkin, UdpSocket, SocketAddr) {
        let skin = UdpSkin::bind("127.0.0.1:0".parse().unwrap(), taxels, 0.02).unwrap();
        let to = skin.local_addr().unwrap();
        let tx = UdpSocket::bind("127.0.0.1:0").unwrap();
        (skin, tx, to)
    }

    fn send(tx: &UdpSocket, to: SocketAddr, seq: u32, us: u64, p: &[f32]) {
        let mut out = Vec::new();
        wire::encode(seq, us, p, &mut out).unwrap();
        tx.send_to(&out, to).unwrap();
    }

    /// Reads until the source has taken `frames + malformed + …` datagrams (UDP on the
    /// loopback is delivered, but not necessarily before the next `recv`).
    fn settle(skin: &mut UdpSkin, now: f64, seen: u64) {
        for _ in 0..1000 {
            let s = skin.stats();
            if s.frames + s.malformed + s.wrong_size + s.out_of_order >= seen {
                return;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
            let _ = skin.latest(now);
        }
        panic!("datagrams did not arrive: {:?}", skin.stats());
    }

    #[test]
    fn frames_arrive_and_go_stale_after_two_scan_periods() {
        let (mut skin, tx, to) = pair(3);
        assert!(skin.latest(0.0).is_none());
        send(&tx, to, 10, 1000, &[0.0, 2000.0, f32::NAN]);
        settle(&mut skin, 0.1, 1);
        let scan = skin.latest(0.1).unwrap();
        assert_eq!(scan.frame.pressure[1], 2000.0);
        assert_eq!(scan.frame.status[2], TaxelStatus::Faulty);
        assert!(skin.latest(0.1 + 0.039).is_some());
        assert!(skin.latest(0.1 + 0.041).is_none(), "stale after 2 periods");
    }

    #[test]
    fn malformed_wrong_size_and_old_frames_are_counted_and_dropped() {
        let (mut skin, tx, to) = pair(2);
        send(&tx, to, 5, 100, &[1.0, 2.0]);
        tx.send_to(b"SKIN\x01\x00", to).unwrap();
        send(&tx, to, 6, 200, &[1.0, 2.0, 3.0]);
        send(&tx, to, 4, 300, &[9.0, 9.0]);
        send(&tx, to, 8, 400, &[3.0, 4.0]);
        settle(&mut skin, 1.0, 5);
        let s = skin.stats();
        assert_eq!(
            (s.frames, s.malformed, s.wrong_size, s.out_of_order),
            (2, 1, 1, 1)
        );
        let scan = skin.latest(1.0).unwrap();
        assert_eq!(scan.frame.pressure, vec![3.0, 4.0]);
        assert_eq!(scan.frame.seq, 3, "sequence gaps are kept");
    }

    #[test]
    fn a_skin_without_taxels_or_with_a_bad_period_is_refused() {
        let addr = "127.0.0.1:0".parse().unwrap();
        assert!(UdpSkin::bind(addr, 0, 0.02).is_err());
        assert!(UdpSkin::bind(addr, 4, 0.0).is_err());
        assert!(UdpSkin::bind(addr, 4, f64::NAN).is_err());
    }
}
