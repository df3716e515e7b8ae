//! Integration tests of saen-record: round trip through the `mcap` crate, truncated and killed
//! files, finalization on drop, plots.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod contacts;
mod finalize;
mod fuzz;
mod info;
mod plot;
mod read;
mod synthetic;
mod write;

use std::path::PathBuf;

/// A fresh temporary directory kept for the test's lifetime.
pub fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

/// A record of the synthetic run with `cycles` cycles, finished.
pub fn written(
    dir: &tempfile::TempDir,
    cycles: usize,
    config: saen_record::RecordConfig,
) -> PathBuf {
    let path = dir.path().join("run.mcap");
    synthetic::Synthetic::new(cycles).write(&path, config, true);
    path
}
