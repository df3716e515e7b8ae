//! [`SkinReceiver`]: what a real skin's sources ([`UdpSkin`](crate::UdpSkin) and serial
//! ones) share once a frame's bytes are in hand — checking the frame, ordering by sequence
//! number and sensor time, stamping it at receipt, and the stale-frame rule: a frame older
//! than two scan periods reads as no data.

use crate::wire;
use crate::{Scan, TaxelStatus, TouchError, TouchFrame};

/// What a skin source has seen.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SkinStats {
    /// Frames accepted.
    pub frames: u64,
    /// Datagrams (UDP) or candidate frames (serial) that were not a valid frame (length,
    /// magic, version, count, or a frame cut short by the next one).
    pub malformed: u64,
    /// Valid frames with another taxel count than the layout's.
    pub wrong_size: u64,
    /// Frames whose sequence number or sensor time did not advance (late or repeated).
    pub out_of_order: u64,
    /// Socket or port errors other than "nothing to read".
    pub socket_errors: u64,
    /// Bytes skipped on a serial stream while looking for the next frame's magic.
    pub skipped_bytes: u64,
}

/// The newest valid frame of a skin and how it was received.
#[derive(Debug)]
pub struct SkinReceiver {
    frame: TouchFrame,
    scan_period: f64,
    received: Option<f64>,
    last: Option<(u32, u64)>,
    seq: u64,
    stats: SkinStats,
}

impl SkinReceiver {
    /// A receiver of frames of `taxels` taxels scanned every `scan_period` s.
    pub fn new(taxels: usize, scan_period: f64) -> Result<Self, TouchError> {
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
        Ok(Self {
            frame: TouchFrame::zeros(taxels),
            scan_period,
            received: None,
            last: None,
            seq: 0,
            stats: SkinStats::default(),
        })
    }

    /// Taxels per frame.
    pub fn taxel_count(&self) -> usize {
        self.frame.len()
    }

    /// The skin's scan period (s).
    pub fn scan_period(&self) -> f64 {
        self.scan_period
    }

    /// What was seen so far.
    pub fn stats(&self) -> SkinStats {
        self.stats
    }

    /// Counts a socket or port error.
    pub fn count_io_error(&mut self) {
        self.stats.socket_errors += 1;
    }

    /// Counts candidate frames found broken on a stream (cut short by the next one).
    pub fn count_malformed(&mut self, frames: u64) {
        self.stats.malformed += frames;
    }

    /// Counts bytes skipped while resynchronising a stream.
    pub fn count_skipped(&mut self, bytes: u64) {
        self.stats.skipped_bytes += bytes;
    }

    /// Takes one frame's bytes received at `now` (s); invalid ones are counted and dropped.
    pub fn take(&mut self, bytes: &[u8], now: f64) {
        let frame = match wire::decode(bytes) {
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

    /// The newest frame as of `now`, or `None` before the first one and once it is older
    /// than two scan periods (stale: the readouts then read "no data").
    pub fn latest(&self, now: f64) -> Option<Scan<'_>> {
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
