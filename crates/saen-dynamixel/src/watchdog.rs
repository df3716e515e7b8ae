//! The watchdog: judges each cycle's bus traffic and decides when the run must stop with a
//! safe hold. Pure bookkeeping (no I/O), so every rule is unit-tested.

use crate::config::WatchdogConfig;

/// Why the watchdog stopped the run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Trip {
    /// The serial port failed (unplugged adapter, closed pseudo-terminal …).
    #[error("lost the servo bus: {reason}")]
    BusLost {
        /// The I/O error.
        reason: String,
    },
    /// A servo stopped answering (or answers too late to be used).
    #[error("servo {id} (DOF `{dof}`) missed {missed} of the last {cycles} sync reads")]
    Silent {
        /// Bus ID.
        id: u8,
        /// DOF.
        dof: String,
        /// Replies missed within the window.
        missed: u32,
        /// The window (cycles).
        cycles: u32,
    },
    /// No servo answered: the bus (or the emulator behind it) is silent or too slow.
    #[error(
        "no servo answered {missed} of the last {cycles} sync reads (bus silent or too slow for the reply timeout)"
    )]
    BusSilent {
        /// Replies missed within the window (by every servo).
        missed: u32,
        /// The window (cycles).
        cycles: u32,
    },
    /// Too many corrupted packets.
    #[error("{errors} corrupted status packets (bad CRC or framing) within {cycles} cycles")]
    CrcBurst {
        /// Errors counted.
        errors: u32,
        /// Window (cycles).
        cycles: u32,
    },
    /// A servo set its hardware-error (alert) bit.
    #[error("servo {id} (DOF `{dof}`) raised its hardware-error bit (status {status:#04x}: {})", hardware_error_text(*status))]
    HardwareError {
        /// Bus ID.
        id: u8,
        /// DOF.
        dof: String,
        /// Hardware error status (address 70), 0 when it could not be read.
        status: u8,
    },
    /// The control cycle overran its period too often in a row.
    #[error("{count} control cycles in a row overran the {period_ms:.1} ms period")]
    Overruns {
        /// Overruns in a row.
        count: u32,
        /// The period (ms).
        period_ms: f64,
    },
}

/// The X series' hardware error status bits in words.
pub fn hardware_error_text(status: u8) -> String {
    const BITS: [(u8, &str); 5] = [
        (0x01, "input voltage"),
        (0x04, "overheating"),
        (0x08, "motor encoder"),
        (0x10, "electrical shock"),
        (0x20, "overload"),
    ];
    let names: Vec<&str> = BITS
        .iter()
        .filter(|(b, _)| status & b != 0)
        .map(|(_, n)| *n)
        .collect();
    if names.is_empty() {
        "unknown".to_string()
    } else {
        names.join(", ")
    }
}

/// What one servo did in one sync read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reply {
    /// A good status packet.
    Ok,
    /// A good packet with the alert bit set.
    Alert,
    /// Nothing in time.
    Missing,
}

/// What tripped the watchdog in a sync read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Servo `k` (DOF order) missed too many replies within the window.
    Silent(usize),
    /// Servo `k` raised its alert bit.
    Alert(usize),
    /// Too many corrupted packets within the window.
    CrcBurst,
}

/// Counters over the last `window` cycles. Missed replies are counted within the window,
/// not only in a row: a servo whose late answers land in the *next* cycle's read (and so
/// alternate between missing and stale) trips as surely as a silent one.
#[derive(Debug, Clone)]
pub struct Watchdog {
    config: WatchdogConfig,
    /// Per servo, bit `i` set: missed the read `i` cycles ago.
    missed: Vec<u64>,
    /// Corrupted packets per cycle, a ring over the window.
    crc_ring: Vec<u32>,
    ring_at: usize,
    overruns: u32,
}

impl Watchdog {
    /// A watchdog over `servos` servos.
    pub fn new(config: &WatchdogConfig, servos: usize) -> Self {
        Self {
            missed: vec![0; servos],
            crc_ring: vec![0; config.window.clamp(1, 64) as usize],
            ring_at: 0,
            overruns: 0,
            config: config.clone(),
        }
    }

    /// Judges one sync read: `replies[k]` for servo `k`, `corrupted` packets seen.
    pub fn judge_read(&mut self, replies: &[Reply], corrupted: u32) -> Option<Verdict> {
        self.ring_at = (self.ring_at + 1) % self.crc_ring.len();
        self.crc_ring[self.ring_at] = corrupted;
        let mut verdict = None;
        let mask = if self.crc_ring.len() >= 64 {
            u64::MAX
        } else {
            (1u64 << self.crc_ring.len()) - 1
        };
        for (k, (r, m)) in replies.iter().zip(&mut self.missed).enumerate() {
            *m = ((*m << 1) | u64::from(*r == Reply::Missing)) & mask;
            if *r == Reply::Alert {
                verdict = verdict.or(Some(Verdict::Alert(k)));
            }
            if m.count_ones() >= self.config.missed_replies {
                verdict = verdict.or(Some(Verdict::Silent(k)));
            }
        }
        if verdict.is_none() && self.crc_errors() >= self.config.crc_errors {
            verdict = Some(Verdict::CrcBurst);
        }
        verdict
    }

    /// Corrupted packets within the window.
    pub fn crc_errors(&self) -> u32 {
        self.crc_ring.iter().sum()
    }

    /// The window (cycles).
    pub fn window(&self) -> u32 {
        self.crc_ring.len() as u32
    }

    /// Whether every servo has missed at least `n` replies within the window.
    pub fn all_missed(&self, n: u32) -> bool {
        self.missed.iter().all(|m| m.count_ones() >= n)
    }

    /// Replies servo `k` has missed within the window.
    pub fn missed(&self, k: usize) -> u32 {
        self.missed.get(k).map_or(0, |m| m.count_ones())
    }

    /// Records whether a cycle overran; `Some(count)` when too many did in a row.
    pub fn judge_timing(&mut self, overran: bool) -> Option<u32> {
        if overran {
            self.overruns += 1;
        } else {
            self.overruns = 0;
        }
        (self.overruns >= self.config.overruns).then_some(self.overruns)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn config() -> WatchdogConfig {
        WatchdogConfig {
            reply_timeout: Duration::from_millis(3),
            missed_replies: 2,
            crc_errors: 3,
            window: 4,
            overruns: 3,
        }
    }

    #[test]
    fn a_servo_trips_after_missing_replies_within_the_window() {
        let mut w = Watchdog::new(&config(), 2);
        let (miss, ok) = ([Reply::Ok, Reply::Missing], [Reply::Ok, Reply::Ok]);
        assert_eq!(w.judge_read(&miss, 0), None);
        for _ in 0..4 {
            assert_eq!(w.judge_read(&ok, 0), None);
        }
        // The old miss has left the 4-cycle window; two new ones in it trip.
        assert_eq!(w.judge_read(&miss, 0), None);
        assert_eq!(w.judge_read(&ok, 0), None);
        assert_eq!(w.judge_read(&miss, 0), Some(Verdict::Silent(1)));
        assert_eq!(w.missed(1), 2);
    }

    #[test]
    fn an_alert_trips_at_once() {
        let mut w = Watchdog::new(&config(), 2);
        assert_eq!(
            w.judge_read(&[Reply::Alert, Reply::Ok], 0),
            Some(Verdict::Alert(0))
        );
    }

    #[test]
    fn crc_errors_count_within_the_window() {
        let mut w = Watchdog::new(&config(), 1);
        let ok = [Reply::Ok];
        assert_eq!(w.judge_read(&ok, 1), None);
        assert_eq!(w.judge_read(&ok, 1), None);
        for _ in 0..4 {
            assert_eq!(w.judge_read(&ok, 0), None);
        }
        // The two old ones have left the 4-cycle window.
        assert_eq!(w.judge_read(&ok, 2), None);
        assert_eq!(w.judge_read(&ok, 1), Some(Verdict::CrcBurst));
    }

    #[test]
    fn overruns_trip_only_in_a_row() {
        let mut w = Watchdog::new(&config(), 1);
        assert_eq!(w.judge_timing(true), None);
        assert_eq!(w.judge_timing(true), None);
        assert_eq!(w.judge_timing(false), None);
        assert_eq!(w.judge_timing(true), None);
        assert_eq!(w.judge_timing(true), None);
        assert_eq!(w.judge_timing(true), Some(3));
    }

    #[test]
    fn hardware_error_bits_are_named() {
        assert_eq!(hardware_error_text(0x24), "overheating, overload");
        assert_eq!(hardware_error_text(0), "unknown");
    }
}
