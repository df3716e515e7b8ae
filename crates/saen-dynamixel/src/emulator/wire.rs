//! Protocol 2.0 on the wire, device side: CRC-16, byte stuffing, instruction packets in,
//! status packets out. Written independently of the `dynamixel2` host code the plant uses,
//! so the two check each other over the pseudo-terminal.

/// Packet header.
pub const HEADER: [u8; 4] = [0xFF, 0xFF, 0xFD, 0x00];
/// Status instruction.
pub const STATUS: u8 = 0x55;
/// Largest packet body accepted (bytes after the length field); longer ones are garbage.
const MAX_BODY: usize = 1024;

/// CRC-16 of Protocol 2.0: polynomial 0x8005, initial value 0, not reflected.
pub fn crc16(data: &[u8]) -> u16 {
    let mut crc: u16 = 0;
    for &b in data {
        crc ^= u16::from(b) << 8;
        for _ in 0..8 {
            crc = if crc & 0x8000 != 0 {
                (crc << 1) ^ 0x8005
            } else {
                crc << 1
            };
        }
    }
    crc
}

/// Appends `data` stuffed: after every `FF FF FD`, an extra `FD`.
pub fn stuff_into(data: &[u8], out: &mut Vec<u8>) {
    let start = out.len();
    for &b in data {
        out.push(b);
        let n = out.len() - start;
        if n >= 3 && out[out.len() - 3..] == [0xFF, 0xFF, 0xFD] {
            out.push(0xFD);
        }
    }
}

/// Removes byte stuffing.
pub fn unstuff(data: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(data.len());
    let mut i = 0;
    while i < data.len() {
        out.push(data[i]);
        if out.len() >= 3
            && out[out.len() - 3..] == [0xFF, 0xFF, 0xFD]
            && data.get(i + 1) == Some(&0xFD)
        {
            i += 1;
        }
        i += 1;
    }
    out
}

/// A status packet: `error` byte (bit 7 the alert), then `params`.
pub fn status_packet(id: u8, error: u8, params: &[u8]) -> Vec<u8> {
    let mut body = Vec::with_capacity(params.len() + 8);
    stuff_into(params, &mut body);
    let len = (body.len() + 4) as u16;
    let mut out = Vec::with_capacity(body.len() + 11);
    out.extend_from_slice(&HEADER);
    out.push(id);
    out.extend_from_slice(&len.to_le_bytes());
    out.push(STATUS);
    out.push(error);
    out.extend_from_slice(&body);
    let crc = crc16(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// An instruction packet, or one whose CRC failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Incoming {
    /// A good packet (parameters unstuffed).
    Instruction {
        /// Target ID (0xFE broadcast).
        id: u8,
        /// Instruction code.
        instruction: u8,
        /// Parameters.
        params: Vec<u8>,
    },
    /// A complete packet with a wrong CRC.
    BadCrc {
        /// Target ID.
        id: u8,
    },
}

/// Splits a byte stream into packets, skipping garbage before a header.
#[derive(Debug, Default)]
pub struct Decoder {
    buf: Vec<u8>,
}

impl Decoder {
    /// Adds received bytes.
    pub fn push(&mut self, bytes: &[u8]) {
        self.buf.extend_from_slice(bytes);
    }

    /// The next complete packet, if one is buffered.
    pub fn next_packet(&mut self) -> Option<Incoming> {
        loop {
            let start = self.buf.windows(4).position(|w| w == HEADER);
            match start {
                None => {
                    // Keep a possible partial header.
                    let keep = self.buf.len().min(3);
                    self.buf.drain(..self.buf.len() - keep);
                    return None;
                }
                Some(s) => {
                    self.buf.drain(..s);
                }
            }
            if self.buf.len() < 7 {
                return None;
            }
            let len = usize::from(u16::from_le_bytes([self.buf[5], self.buf[6]]));
            if !(3..=MAX_BODY).contains(&len) {
                // Not a packet: skip this header and look again.
                self.buf.drain(..4);
                continue;
            }
            if self.buf.len() < 7 + len {
                return None;
            }
            let packet: Vec<u8> = self.buf.drain(..7 + len).collect();
            let id = packet[4];
            let crc = u16::from_le_bytes([packet[5 + len], packet[6 + len]]);
            if crc16(&packet[..5 + len]) != crc {
                return Some(Incoming::BadCrc { id });
            }
            return Some(Incoming::Instruction {
                id,
                instruction: packet[7],
                params: unstuff(&packet[8..5 + len]),
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn crc_matches_the_protocol_example() {
        // ROBOTIS' ping example: FF FF FD 00 01 03 00 01 → CRC 0x4E19 (bytes 19 4E).
        assert_eq!(
            crc16(&[0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01]),
            0x4E19
        );
    }

    #[test]
    fn stuffing_inserts_after_ff_ff_fd() {
        let mut out = Vec::new();
        stuff_into(&[1, 0xFF, 0xFF, 0xFD, 2], &mut out);
        assert_eq!(out, [1, 0xFF, 0xFF, 0xFD, 0xFD, 2]);
        assert_eq!(unstuff(&out), [1, 0xFF, 0xFF, 0xFD, 2]);
    }

    proptest! {
        #[test]
        fn stuffing_round_trips(data in proptest::collection::vec(prop_oneof![Just(0xFFu8), Just(0xFD), any::<u8>()], 0..64)) {
            let mut out = Vec::new();
            stuff_into(&data, &mut out);
            prop_assert_eq!(unstuff(&out), data);
        }

        #[test]
        fn the_decoder_never_panics_and_finds_a_packet_after_garbage(
            garbage in proptest::collection::vec(any::<u8>().prop_filter("no header", |b| *b != 0xFD), 0..64),
        ) {
            let mut d = Decoder::default();
            d.push(&garbage);
            while d.next_packet().is_some() {}
            // A status packet has the same framing; re-label it as an instruction packet.
            let p = status_packet(7, 0, &[1, 2, 3]);
            d.push(&p);
            let mut found = false;
            while let Some(x) = d.next_packet() {
                if let Incoming::Instruction { id: 7, instruction: STATUS, params } = x {
                    prop_assert_eq!(params, vec![0, 1, 2, 3]);
                    found = true;
                }
            }
            prop_assert!(found);
        }
    }
}
