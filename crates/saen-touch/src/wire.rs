//! The taxel-frame wire format: one scan of a real skin in one datagram (UDP) or one
//! length-delimited packet, as documented in docs/hardware.md ("Touch from a skin").
//!
//! All fields little-endian:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 4 | magic `SKIN` (`53 4B 49 4E`) |
//! | 4 | 1 | version, 1 |
//! | 5 | 1 | flags, 0 (reserved) |
//! | 6 | 2 | taxel count `n`, 1 … [`MAX_TAXELS`] |
//! | 8 | 4 | sequence number (scan number, wraps) |
//! | 12 | 8 | sensor timestamp (µs on the sensor's clock) |
//! | 20 | 4·n | pressure per taxel (f32, Pa), layout order; NaN = taxel faulty |
//!
//! A frame is exactly `20 + 4·n` bytes; anything else is malformed. Decoding never panics
//! and never allocates: it checks the header and hands out the values in place.

/// The magic bytes at the start of every frame.
pub const MAGIC: [u8; 4] = *b"SKIN";
/// The format version this module reads and writes.
pub const VERSION: u8 = 1;
/// Bytes before the values.
pub const HEADER_LEN: usize = 20;
/// The largest taxel count a frame may carry (the frame then fits one UDP datagram).
pub const MAX_TAXELS: usize = 8192;
/// The largest frame (bytes).
pub const MAX_FRAME_LEN: usize = HEADER_LEN + 4 * MAX_TAXELS;

/// Why a frame was refused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum WireError {
    /// Shorter than the header, or not `20 + 4·n` bytes long.
    #[error("frame of {len} bytes, expected {expected}")]
    Length {
        /// Bytes received.
        len: usize,
        /// Bytes the header implies (or the header's length).
        expected: usize,
    },
    /// The magic bytes are wrong.
    #[error("not a taxel frame (bad magic)")]
    Magic,
    /// A version or flags this reader does not know.
    #[error("frame version {version} flags {flags:#04x}, this reader knows version 1 flags 0")]
    Version {
        /// The frame's version byte.
        version: u8,
        /// The frame's flags byte.
        flags: u8,
    },
    /// A taxel count of 0 or above [`MAX_TAXELS`].
    #[error("taxel count {count} outside 1..={MAX_TAXELS}")]
    Count {
        /// The count in the header.
        count: usize,
    },
}

/// A decoded frame, borrowing the datagram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WireFrame<'a> {
    /// Sequence number.
    pub seq: u32,
    /// Sensor timestamp (µs, the sensor's clock).
    pub sensor_us: u64,
    values: &'a [u8],
}

impl WireFrame<'_> {
    /// Number of taxels.
    pub fn taxel_count(&self) -> usize {
        self.values.len() / 4
    }

    /// The pressures (Pa), in layout order.
    pub fn pressures(&self) -> impl ExactSizeIterator<Item = f32> + '_ {
        self.values
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
    }
}

fn u16_at(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}

/// Decodes one frame (the whole datagram).
pub fn decode(bytes: &[u8]) -> Result<WireFrame<'_>, WireError> {
    let Some(header) = bytes.get(..HEADER_LEN) else {
        return Err(WireError::Length {
            len: bytes.len(),
            expected: HEADER_LEN,
        });
    };
    if header[..4] != MAGIC {
        return Err(WireError::Magic);
    }
    if header[4] != VERSION || header[5] != 0 {
        return Err(WireError::Version {
            version: header[4],
            flags: header[5],
        });
    }
    let count = usize::from(u16_at(header, 6));
    if count == 0 || count > MAX_TAXELS {
        return Err(WireError::Count { count });
    }
    let expected = HEADER_LEN + 4 * count;
    if bytes.len() != expected {
        return Err(WireError::Length {
            len: bytes.len(),
            expected,
        });
    }
    let seq = u32::from_le_bytes([header[8], header[9], header[10], header[11]]);
    let mut ts = [0u8; 8];
    ts.copy_from_slice(&header[12..20]);
    Ok(WireFrame {
        seq,
        sensor_us: u64::from_le_bytes(ts),
        values: &bytes[HEADER_LEN..],
    })
}

/// Encodes a frame into `out` (cleared first). Fails on a taxel count outside
/// `1..=MAX_TAXELS`.
pub fn encode(
    seq: u32,
    sensor_us: u64,
    pressures: &[f32],
    out: &mut Vec<u8>,
) -> Result<(), WireError> {
    let count = pressures.len();
    let n = u16::try_from(count)
        .ok()
        .filter(|_| (1..=MAX_TAXELS).contains(&count))
        .ok_or(WireError::Count { count })?;
    out.clear();
    out.extend_from_slice(&MAGIC);
    out.push(VERSION);
    out.push(0);
    out.extend_from_slice(&n.to_le_bytes());
    out.extend_from_slice(&seq.to_le_bytes());
    out.extend_from_slice(&sensor_us.to_le_bytes());
    for p in pressures {
        out.extend_from_slice(&p.to_le_bytes());
    }
    Ok(())
}

/// Whether sequence number `seq` comes after `last` (wrapping: within half the range).
pub fn seq_after(seq: u32, last: u32) -> bool {
    let d = seq.wrapping_sub(last);
    d != 0 && d < 1 << 31
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_frame_round_trips() {
        let mut out = Vec::new();
        encode(7, 123_456, &[0.0, 1500.5, f32::NAN], &mut out).unwrap();
        assert_eq!(out.len(), HEADER_LEN + 12);
        assert_eq!(&out[..4], b"SKIN");
        let f = decode(&out).unwrap();
        assert_eq!((f.seq, f.sensor_us, f.taxel_count()), (7, 123_456, 3));
        let p: Vec<f32> = f.pressures().collect();
        assert_eq!(p[1], 1500.5);
        assert!(p[2].is_nan());
    }

    #[test]
    fn malformed_frames_are_refused() {
        let mut out = Vec::new();
        encode(1, 0, &[1.0; 4], &mut out).unwrap();
        assert!(matches!(decode(&out[..10]), Err(WireError::Length { .. })));
        assert!(matches!(
            decode(&out[..out.len() - 1]),
            Err(WireError::Length { .. })
        ));
        let mut bad = out.clone();
        bad[0] = b'X';
        assert_eq!(decode(&bad), Err(WireError::Magic));
        let mut bad = out.clone();
        bad[4] = 2;
        assert!(matches!(decode(&bad), Err(WireError::Version { .. })));
        let mut bad = out.clone();
        bad[6] = 0;
        bad[7] = 0;
        assert_eq!(decode(&bad), Err(WireError::Count { count: 0 }));
        assert!(encode(0, 0, &[], &mut out).is_err());
    }

    #[test]
    fn sequence_numbers_wrap() {
        assert!(seq_after(1, 0));
        assert!(seq_after(0, u32::MAX));
        assert!(!seq_after(5, 5));
        assert!(!seq_after(4, 5));
    }
}
