//! Walking an MCAP file's top-level records with every length checked
//! against the bytes that are there (issue 15): a corrupt length field ends
//! the walk (the file is read as cut there) instead of reaching the mcap
//! reader, which panicked on some and tried to allocate 8 EB for others. A
//! chunk whose CRC or contents do not check is skipped whole and reported;
//! the chunks after it are still read.

use mcap::read::parse_record;
use mcap::records::{Record as McapRecord, op};

/// Largest chunk saen reads, uncompressed (the writer closes chunks far
/// below this; docs/limits.md).
pub const MAX_CHUNK_BYTES: u64 = 256 << 20;

/// What a walk found.
pub(crate) struct Walk<'a> {
    /// Records in file order, chunks unpacked.
    pub records: Vec<McapRecord<'a>>,
    /// Whether the data end record was reached.
    pub data_end: bool,
    /// Why the walk stopped before the data end, if it did.
    pub stopped: Option<String>,
    /// Chunks skipped as corrupt: what was wrong, at which byte.
    pub skipped: Vec<String>,
}

fn u64_at(b: &[u8], at: usize) -> Option<u64> {
    let bytes: [u8; 8] = b.get(at..at.checked_add(8)?)?.try_into().ok()?;
    Some(u64::from_le_bytes(bytes))
}

/// Walks `bytes` (which start with the MCAP magic).
pub(crate) fn walk(bytes: &[u8]) -> Walk<'_> {
    let mut w = Walk {
        records: Vec::new(),
        data_end: false,
        stopped: None,
        skipped: Vec::new(),
    };
    let mut at = mcap::MAGIC.len();
    while at < bytes.len() {
        let (Some(&opcode), Some(len)) = (bytes.get(at), u64_at(bytes, at + 1)) else {
            w.stopped = Some(format!("a record header at byte {at} is cut short"));
            break;
        };
        let start = at + 9;
        let left = (bytes.len() - start.min(bytes.len())) as u64;
        if len > left {
            w.stopped = Some(format!(
                "the record at byte {at} claims {len} bytes, the file has {left} after it"
            ));
            break;
        }
        let body = &bytes[start..start + len as usize];
        at = start + len as usize;
        match opcode {
            op::DATA_END => {
                w.data_end = true;
                break;
            }
            op::CHUNK => match chunk(body) {
                Ok(records) => w.records.extend(records),
                Err(why) => w
                    .skipped
                    .push(format!("chunk at byte {}: {why}", start - 9)),
            },
            _ => match parse_record(opcode, body) {
                Ok(r) => w.records.push(r),
                Err(e) => w.skipped.push(format!("record at byte {}: {e}", start - 9)),
            },
        }
    }
    w
}

/// A chunk's records, or why it cannot be trusted. Nothing from a chunk is
/// kept unless all of it reads and its CRC matches. The chunk is
/// decompressed here, into at most its (checked) uncompressed size, and its
/// records are walked with the same length checks as the file's: the mcap
/// crate's chunk reader reserves whatever an inner length field says.
fn chunk(body: &[u8]) -> Result<Vec<McapRecord<'static>>, String> {
    let McapRecord::Chunk { header, data } =
        parse_record(op::CHUNK, body).map_err(|e| e.to_string())?
    else {
        return Err("not a chunk".into());
    };
    if header.uncompressed_size > MAX_CHUNK_BYTES {
        return Err(format!(
            "uncompressed size {} bytes is above the limit of {MAX_CHUNK_BYTES}",
            header.uncompressed_size
        ));
    }
    let size = header.uncompressed_size as usize;
    let plain: Vec<u8> = match header.compression.as_str() {
        "" => data.to_vec(),
        "zstd" => zstd::bulk::decompress(&data, size).map_err(|e| format!("zstd: {e}"))?,
        other => return Err(format!("compression `{other}` is not supported")),
    };
    if plain.len() != size {
        return Err(format!(
            "{} bytes uncompressed, the header says {size}",
            plain.len()
        ));
    }
    if header.uncompressed_crc != 0 && crc32fast::hash(&plain) != header.uncompressed_crc {
        return Err("CRC mismatch".into());
    }
    let mut out = Vec::new();
    let mut at = 0;
    while at < plain.len() {
        let (Some(&opcode), Some(len)) = (plain.get(at), u64_at(&plain, at + 1)) else {
            return Err(format!(
                "a record header at byte {at} of the chunk is cut short"
            ));
        };
        let start = at + 9;
        if len > (plain.len() - start.min(plain.len())) as u64 {
            return Err(format!(
                "a record at byte {at} of the chunk claims {len} bytes"
            ));
        }
        let end = start + len as usize;
        let r = parse_record(opcode, &plain[start..end]).map_err(|e| e.to_string())?;
        out.push(r.into_owned());
        at = end;
    }
    Ok(out)
}
