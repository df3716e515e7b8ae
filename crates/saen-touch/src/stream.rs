//! [`StreamFramer`]: taxel frames ([`wire`](crate::wire) format) out of a byte stream such
//! as a serial port, where nothing marks where a frame begins.
//!
//! The framer looks for the magic `SKIN`, checks the header (version 1, flags 0, the
//! layout's taxel count) and hands out `20 + 4·n` bytes as one frame. It resynchronises
//! after garbage (bytes before a magic are skipped), after a header that is not one (a
//! stray `SKIN` in noise: one byte is skipped and the search goes on) and after a frame cut
//! short (the magic of the next frame inside a frame's bytes: the cut frame is dropped and
//! reading goes on at that magic). The format has no checksum, so a frame whose own bytes
//! happen to hold `SKIN` after its start is dropped as cut too (for pressures that means a
//! value near 8.4·10⁸ Pa straddling two taxels: rare, and one scan is lost, never misread).
//!
//! The buffer is sized once for two frames; the framer never allocates after
//! [`StreamFramer::new`] and never panics on any byte sequence.

use crate::TouchError;
use crate::wire::{HEADER_LEN, MAGIC, MAX_TAXELS, VERSION};

/// Bytes → frames of one layout's size.
#[derive(Debug)]
pub struct StreamFramer {
    buf: Box<[u8]>,
    start: usize,
    end: usize,
    taxels: u16,
    frame_len: usize,
    skipped: u64,
    cut: u64,
}

fn find_magic(bytes: &[u8]) -> Option<usize> {
    bytes.windows(MAGIC.len()).position(|w| w == MAGIC)
}

impl StreamFramer {
    /// A framer for frames of `taxels` taxels.
    pub fn new(taxels: usize) -> Result<Self, TouchError> {
        let Some(n) = u16::try_from(taxels)
            .ok()
            .filter(|_| (1..=MAX_TAXELS).contains(&taxels))
        else {
            return Err(TouchError::BadSetting {
                name: "skin taxels",
                value: taxels as f64,
                reason: "a skin frame carries 1 to 8192 taxels (the robot's layout has none, or too many)",
            });
        };
        let frame_len = HEADER_LEN + 4 * taxels;
        Ok(Self {
            buf: vec![0; 2 * frame_len + 64].into_boxed_slice(),
            start: 0,
            end: 0,
            taxels: n,
            frame_len,
            skipped: 0,
            cut: 0,
        })
    }

    /// The bytes of one frame.
    pub fn frame_len(&self) -> usize {
        self.frame_len
    }

    /// Free space to read the stream into; then [`filled`](Self::filled) says how much was.
    pub fn spare(&mut self) -> &mut [u8] {
        if self.start > 0 {
            self.buf.copy_within(self.start..self.end, 0);
            self.end -= self.start;
            self.start = 0;
        }
        if self.end == self.buf.len() {
            // Cannot happen while frames are taken after each read (a full buffer always
            // holds a frame); dropped rather than stuck if it does.
            self.skipped += self.end as u64;
            self.end = 0;
        }
        &mut self.buf[self.end..]
    }

    /// Marks `n` bytes of [`spare`](Self::spare) as read.
    pub fn filled(&mut self, n: usize) {
        self.end = (self.end + n).min(self.buf.len());
    }

    /// Bytes skipped since the last call (garbage, stray magics, cut frames).
    pub fn take_skipped(&mut self) -> u64 {
        std::mem::take(&mut self.skipped)
    }

    /// Frames found cut short since the last call.
    pub fn take_cut(&mut self) -> u64 {
        std::mem::take(&mut self.cut)
    }

    fn skip(&mut self, n: usize) {
        let n = n.min(self.end - self.start);
        self.start += n;
        self.skipped += n as u64;
    }

    /// Whether the (possibly partial) header at the start can begin a frame of our size.
    fn header_fits(&self) -> bool {
        let h = &self.buf[self.start..self.end.min(self.start + HEADER_LEN)];
        let count = [self.taxels.to_le_bytes()[0], self.taxels.to_le_bytes()[1]];
        h.get(4).is_none_or(|v| *v == VERSION)
            && h.get(5).is_none_or(|f| *f == 0)
            && h.get(6).is_none_or(|c| *c == count[0])
            && h.get(7).is_none_or(|c| *c == count[1])
    }

    /// The next complete frame in the bytes read so far (`None`: more bytes are needed).
    pub fn next_frame(&mut self) -> Option<&[u8]> {
        loop {
            let data = &self.buf[self.start..self.end];
            match find_magic(data) {
                Some(p) => self.skip(p),
                None => {
                    // Keep a tail that may be the start of a magic.
                    let keep = data.len().min(MAGIC.len() - 1);
                    self.skip(data.len() - keep);
                    return None;
                }
            }
            if !self.header_fits() {
                self.skip(1);
                continue;
            }
            let have = self.end - self.start;
            let body = &self.buf[self.start + 1..self.start + have.min(self.frame_len)];
            if let Some(q) = find_magic(body) {
                self.cut += 1;
                self.skip(q + 1);
                continue;
            }
            if have < self.frame_len {
                return None;
            }
            let at = self.start;
            self.start += self.frame_len;
            return Some(&self.buf[at..at + self.frame_len]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire;
    use proptest::prelude::*;

    fn frame(seq: u32, p: &[f32]) -> Vec<u8> {
        let mut out = Vec::new();
        wire::encode(seq, u64::from(seq) * 1000, p, &mut out).unwrap();
        out
    }

    /// Feeds `bytes` in chunks of `chunk`, collecting the sequence numbers of frames found.
    fn feed(f: &mut StreamFramer, bytes: &[u8], chunk: usize) -> Vec<u32> {
        let mut seqs = Vec::new();
        for piece in bytes.chunks(chunk.max(1)) {
            let mut rest = piece;
            while !rest.is_empty() {
                let spare = f.spare();
                let n = spare.len().min(rest.len());
                spare[..n].copy_from_slice(&rest[..n]);
                f.filled(n);
                rest = &rest[n..];
                while let Some(fr) = f.next_frame() {
                    seqs.push(wire::decode(fr).unwrap().seq);
                }
            }
        }
        seqs
    }

    #[test]
    fn frames_are_found_after_garbage_a_stray_magic_and_a_cut_frame() {
        let mut f = StreamFramer::new(3).unwrap();
        let mut s = b"\x00\xffnoiseSKIN\x07garbage".to_vec();
        s.extend(frame(1, &[1.0, 2.0, 3.0]));
        let cut = frame(2, &[4.0, 5.0, 6.0]);
        s.extend(&cut[..cut.len() - 5]);
        s.extend(frame(3, &[7.0, 8.0, 9.0]));
        s.extend(frame(4, &[1.0, 2.0])); // another size: skipped
        s.extend(frame(5, &[1.0, 1.0, 1.0]));
        assert_eq!(feed(&mut f, &s, 7), vec![1, 3, 5]);
        assert_eq!(f.take_cut(), 1);
        assert!(f.take_skipped() > 0);
    }

    #[test]
    fn a_frame_split_over_reads_is_whole() {
        let mut f = StreamFramer::new(2).unwrap();
        let mut s = frame(9, &[1.0, 2.0]);
        s.extend(frame(10, &[3.0, 4.0]));
        assert_eq!(feed(&mut f, &s, 1), vec![9, 10]);
        assert_eq!(f.take_skipped(), 0);
    }

    #[test]
    fn a_layout_without_taxels_is_refused() {
        assert!(StreamFramer::new(0).is_err());
        assert!(StreamFramer::new(MAX_TAXELS + 1).is_err());
    }

    proptest! {
        /// Any bytes, in any chunks: no panic, and the frames after the noise are all found.
        #[test]
        fn any_bytes_never_panic_and_good_frames_after_noise_are_found(
            noise in proptest::collection::vec(any::<u8>(), 0..300),
            chunk in 1usize..80,
        ) {
            let mut f = StreamFramer::new(4).unwrap();
            let mut s = noise.clone();
            for seq in 100..105 {
                s.extend(frame(seq, &[0.5, 1.5, 2.5, 3.5]));
            }
            // A header begun in the noise is cut by the first frame's magic: none is lost.
            prop_assert_eq!(feed(&mut f, &s, chunk), (100..105).collect::<Vec<u32>>());
        }
    }
}
