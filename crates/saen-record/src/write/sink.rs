//! [`Sink`]: the MCAP writer under a run record, with saen's chunking rule.
//!
//! Chunks are buffered in memory (`disable_seeking`: a chunk reaches the file whole, never a
//! placeholder header followed by a half-written body) and end only when this module says so:
//! when a chunk holds `chunk_bytes` of uncompressed records, it is closed, compressed and the
//! file buffer flushed to the operating system. A process killed at any moment therefore leaves
//! every chunk but the last complete in the file, which is what a linear MCAP reader needs.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use mcap::records::{MessageHeader, Metadata};
use mcap::{Attachment, WriteOptions};

use crate::RecordError;

/// Bytes of a message record besides its data: opcode, length, channel, sequence, two times.
const MESSAGE_OVERHEAD: usize = 1 + 8 + 2 + 4 + 8 + 8;

/// The open MCAP file.
pub(crate) struct Sink {
    path: PathBuf,
    mcap: Option<mcap::Writer<BufWriter<File>>>,
    closed: Option<String>,
    chunk_fill: usize,
    chunk_bytes: usize,
    sequence: u32,
    pub(crate) messages: u64,
    pub(crate) chunks: u64,
}

impl Sink {
    /// Creates (truncates) `path`.
    pub(crate) fn create(
        path: &Path,
        chunk_bytes: usize,
        compress: bool,
    ) -> Result<Self, RecordError> {
        let file = File::create(path).map_err(|source| RecordError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let options = WriteOptions::new()
            .profile("")
            .library(concat!("saen-record ", env!("CARGO_PKG_VERSION")))
            .compression(compress.then_some(mcap::Compression::Zstd))
            .compression_threads(0)
            // Level 1, zstd's fastest: on the 40 s scissors record it was both
            // faster and smaller than the crate's default (docs/run-records.md).
            .compression_level(1)
            .chunk_size(None)
            .disable_seeking(true);
        let mcap = options
            .create(BufWriter::with_capacity(1 << 16, file))
            .map_err(|source| RecordError::Mcap {
                path: path.to_path_buf(),
                source,
            })?;
        Ok(Self {
            path: path.to_path_buf(),
            mcap: Some(mcap),
            closed: None,
            chunk_fill: 0,
            chunk_bytes: chunk_bytes.max(1024),
            sequence: 0,
            messages: 0,
            chunks: 0,
        })
    }

    pub(crate) fn path(&self) -> &Path {
        &self.path
    }

    pub(crate) fn is_open(&self) -> bool {
        self.closed.is_none()
    }

    /// The writer, or the reason there is none.
    fn open(&mut self) -> Result<&mut mcap::Writer<BufWriter<File>>, RecordError> {
        match (&mut self.mcap, &self.closed) {
            (Some(w), None) => Ok(w),
            (_, why) => Err(RecordError::Closed {
                path: self.path.clone(),
                why: why.clone().unwrap_or_else(|| "finished".to_string()),
            }),
        }
    }

    /// Records the first failure; every later call reports it.
    fn fail(&mut self, source: mcap::McapError) -> RecordError {
        self.closed = Some(source.to_string());
        RecordError::Mcap {
            path: self.path.clone(),
            source,
        }
    }

    /// Adds a schema and its channel, returning the channel id.
    pub(crate) fn channel(
        &mut self,
        topic: &str,
        schema_name: &str,
        schema: &[u8],
    ) -> Result<u16, RecordError> {
        let w = self.open()?;
        let r = w
            .add_schema(schema_name, super::super::schema::SCHEMA_ENCODING, schema)
            .and_then(|sid| {
                w.add_channel(
                    sid,
                    topic,
                    super::super::schema::MESSAGE_ENCODING,
                    &BTreeMap::new(),
                )
            });
        r.map_err(|e| self.fail(e))
    }

    /// Writes one message; closes the chunk when it is full.
    pub(crate) fn write(
        &mut self,
        channel_id: u16,
        log_time: u64,
        data: &[u8],
    ) -> Result<(), RecordError> {
        let sequence = self.sequence;
        let w = self.open()?;
        let header = MessageHeader {
            channel_id,
            sequence,
            log_time,
            publish_time: log_time,
        };
        if let Err(e) = w.write_to_known_channel(&header, data) {
            return Err(self.fail(e));
        }
        self.sequence = self.sequence.wrapping_add(1);
        self.messages += 1;
        self.chunk_fill += data.len() + MESSAGE_OVERHEAD;
        if self.chunk_fill >= self.chunk_bytes {
            self.flush_chunk()?;
        }
        Ok(())
    }

    /// Closes the open chunk (if any) and hands the file buffer to the operating system.
    pub(crate) fn flush_chunk(&mut self) -> Result<(), RecordError> {
        let had_data = self.chunk_fill > 0;
        let w = self.open()?;
        if let Err(e) = w.flush() {
            return Err(self.fail(e));
        }
        if had_data {
            self.chunks += 1;
        }
        self.chunk_fill = 0;
        Ok(())
    }

    /// Writes a metadata record (outside chunks; closes the open chunk first).
    pub(crate) fn metadata(
        &mut self,
        name: &str,
        entries: BTreeMap<String, String>,
    ) -> Result<(), RecordError> {
        if self.chunk_fill > 0 {
            self.chunks += 1;
            self.chunk_fill = 0;
        }
        let w = self.open()?;
        let record = Metadata {
            name: name.to_string(),
            metadata: entries,
        };
        w.write_metadata(&record).map_err(|e| self.fail(e))
    }

    /// Writes an attachment.
    pub(crate) fn attach(
        &mut self,
        name: &str,
        media_type: &str,
        data: &[u8],
    ) -> Result<(), RecordError> {
        if self.chunk_fill > 0 {
            self.chunks += 1;
            self.chunk_fill = 0;
        }
        let w = self.open()?;
        let attachment = Attachment {
            log_time: 0,
            create_time: 0,
            name: name.to_string(),
            media_type: media_type.to_string(),
            data: std::borrow::Cow::Borrowed(data),
        };
        w.attach(&attachment).map_err(|e| self.fail(e))
    }

    /// Writes the summary and footer, flushes and syncs the file. Later calls report `Closed`.
    pub(crate) fn finish(&mut self) -> Result<(), RecordError> {
        if self.chunk_fill > 0 {
            self.chunks += 1;
            self.chunk_fill = 0;
        }
        let w = self.open()?;
        if let Err(e) = w.finish() {
            return Err(self.fail(e));
        }
        self.closed = Some("finished".to_string());
        let Some(w) = self.mcap.take() else {
            return Ok(());
        };
        let path = self.path.clone();
        let io = |source| RecordError::Io {
            path: path.clone(),
            source,
        };
        let file = w
            .into_inner()
            .into_inner()
            .map_err(|e| io(e.into_error()))?;
        file.sync_data().map_err(io)
    }
}
