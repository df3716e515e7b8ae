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

use crate::wire::MAX_FRAME_LEN;
use crate::{Scan, SkinReceiver, SkinStats, TouchError, TouchSource};

/// Datagrams read per [`TouchSource::latest`] call at most (bounded work per cycle; a skin
/// sending faster than this per control period falls behind, and its frames go stale).
pub const MAX_DRAIN: usize = 64;

/// A skin sending taxel frames to a UDP port.
#[derive(Debug)]
pub struct UdpSkin {
    socket: UdpSocket,
    buf: Vec<u8>,
    receiver: SkinReceiver,
}

impl UdpSkin {
    /// Binds `addr` (e.g. `0.0.0.0:7400`; port 0 picks one) for frames of `taxels` taxels
    /// sent every `scan_period` s.
    pub fn bind(addr: SocketAddr, taxels: usize, scan_period: f64) -> Result<Self, TouchError> {
        let receiver = SkinReceiver::new(taxels, scan_period)?;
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
            receiver,
        })
    }

    /// The bound address (its port, when bound with port 0).
    pub fn local_addr(&self) -> Option<SocketAddr> {
        self.socket.local_addr().ok()
    }

    /// What the source has seen so far.
    pub fn stats(&self) -> SkinStats {
        self.receiver.stats()
    }

    /// The skin's scan period (s).
    pub fn scan_period(&self) -> f64 {
        self.receiver.scan_period()
    }
}

impl TouchSource for UdpSkin {
    fn taxel_count(&self) -> usize {
        self.receiver.taxel_count()
    }

    fn latest(&mut self, now: f64) -> Option<Scan<'_>> {
        for _ in 0..MAX_DRAIN {
            match self.socket.recv(&mut self.buf) {
                Ok(n) => self.receiver.take(&self.buf[..n], now),
                Err(e) if e.kind() == std::io::ErrorKind::WouldBlock => break,
                Err(_) => {
                    self.receiver.count_io_error();
                    break;
                }
            }
        }
        self.receiver.latest(now)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{TaxelStatus, wire};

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
