//! Issue 15: structure-aware mutation of run records. A real record (the
//! synthetic run) is walked record by record; each input changes one
//! length field, chunk header field or data byte, or cuts the file, and
//! must read back without a panic or a huge allocation: either an error, or
//! a record that says what it skipped or where it was cut. A flipped byte
//! inside a chunk must never go unnoticed (CRCs are checked).
//!
//! Seeded, so a failure reproduces; `SAEN_FUZZ_CASES` sets the number of
//! inputs (default 600, a few seconds; the nightly mode uses 100,000).

use saen_record::{Record, RecordConfig, RecordEnd};

use crate::{tmp, written};

/// xorshift64*: deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Top-level records: (offset of the opcode, opcode, body length).
fn records(bytes: &[u8]) -> Vec<(usize, u8, usize)> {
    let mut out = Vec::new();
    let mut at = 8;
    while at + 9 <= bytes.len() {
        let len = u64::from_le_bytes(bytes[at + 1..at + 9].try_into().unwrap()) as usize;
        out.push((at, bytes[at], len));
        if bytes[at] == 0x0f {
            break;
        }
        at += 9 + len;
    }
    out
}

const HUGE: [u64; 5] = [u64::MAX, 1 << 63, 1 << 40, 0xffff_ffff, 0];

/// One mutation; returns what it did and whether it flipped a byte of a
/// chunk's compressed data (which the CRC or the decompressor must catch).
fn mutate(
    base: &[u8],
    recs: &[(usize, u8, usize)],
    rng: &mut Rng,
) -> (Vec<u8>, &'static str, bool) {
    let mut b = base.to_vec();
    let (at, op, len) = recs[rng.below(recs.len())];
    match rng.below(5) {
        0 => {
            let v = HUGE[rng.below(HUGE.len())].wrapping_add(rng.below(3) as u64);
            b[at + 1..at + 9].copy_from_slice(&v.to_le_bytes());
            (b, "record length", false)
        }
        1 if op == 0x06 && len > 40 => {
            // A chunk header field: start, end, uncompressed size (u64s).
            let field = at + 9 + 8 * rng.below(3);
            let v = HUGE[rng.below(HUGE.len())];
            b[field..field + 8].copy_from_slice(&v.to_le_bytes());
            (b, "chunk header", false)
        }
        2 if op == 0x06 && len > 64 => {
            // A byte of the compressed records, past the header (the
            // compression string is "zstd": header is 8+8+8+4+4+4+8 = 44 bytes).
            let data = at + 9 + 44;
            let i = data + rng.below(len - 44);
            b[i] ^= 1 << rng.below(8);
            (b, "chunk data byte", true)
        }
        3 => {
            let i = 8 + rng.below(b.len() - 8);
            b[i] = rng.next() as u8;
            (b, "any byte", false)
        }
        _ => {
            b.truncate(8 + rng.below(b.len() - 8));
            (b, "cut", false)
        }
    }
}

#[test]
fn issue_15_mutated_records_never_panic_and_corrupt_chunks_are_reported() {
    let dir = tmp();
    let config = RecordConfig {
        chunk_bytes: 16 * 1024,
        ..RecordConfig::default()
    };
    let path = written(&dir, 400, config);
    let base = std::fs::read(&path).unwrap();
    let recs = records(&base);
    assert!(recs.iter().filter(|r| r.1 == 0x06).count() >= 3, "{recs:?}");
    let clean = Record::from_bytes(&path, &base).unwrap();
    assert!(clean.skipped.is_empty());

    let cases: usize = std::env::var("SAEN_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(600);
    let mut rng = Rng(0x5eed_0015);
    let (mut rejected, mut skipped, mut cut, mut unchanged_read) = (0, 0, 0, 0);
    for case in 0..cases {
        let (bytes, what, in_chunk_data) = mutate(&base, &recs, &mut rng);
        match Record::from_bytes(&path, &bytes) {
            Err(e) => {
                assert!(!e.to_string().is_empty());
                rejected += 1;
            }
            Ok(r) => {
                if !r.skipped.is_empty() {
                    skipped += 1;
                } else if matches!(r.end, RecordEnd::Cut { .. }) {
                    cut += 1;
                } else {
                    unchanged_read += 1;
                }
                if in_chunk_data {
                    assert!(
                        !r.skipped.is_empty(),
                        "case {case}: a flipped {what} went unnoticed"
                    );
                    // The other chunks are still read.
                    assert!(r.control.len() > clean.control.len() / 2, "case {case}");
                }
            }
        }
    }
    // The campaign's counts (run with --nocapture to see them).
    println!(
        "record fuzz: {cases} inputs: {rejected} rejected with an error, {skipped} read with a corrupt part skipped, {cut} read as cut, {unchanged_read} read whole (the change was in a field the reader does not use); 0 panics"
    );
    assert_eq!(rejected + skipped + cut + unchanged_read, cases);
}
