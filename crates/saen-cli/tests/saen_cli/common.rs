//! Running the binary.

use std::process::Command;

pub struct Output {
    pub stdout: String,
    pub stderr: String,
    pub code: i32,
}

pub fn saen(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .output()
        .expect("run saen");
    Output {
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        code: out.status.code().unwrap_or(-1),
    }
}

pub fn json(args: &[&str]) -> serde_json::Value {
    let out = saen(args);
    assert_eq!(out.code, 0, "saen {args:?} failed: {}", out.stderr);
    serde_json::from_str(&out.stdout).expect("valid JSON")
}

/// `saen run <task> --until <until> --quiet --record <tmp>/<name>`: asserts
/// that it succeeded and returns its output and the record read back.
/// `<tmp>` is a fresh directory of this call (two checkouts running the
/// suite at once on one machine wrote the same file, and one test read the
/// other's record), removed with the record once read.
pub fn run_recorded(task: &str, until: &str, name: &str) -> (Output, saen_record::Record) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join(name);
    let out = saen(&[
        "run",
        task,
        "--until",
        until,
        "--quiet",
        "--record",
        path.to_str().expect("UTF-8 temp path"),
    ]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    let rec = saen_record::Record::read(&path).expect("the record reads back");
    // `dir` is dropped here: the record and its directory are removed.
    (out, rec)
}

/// A file path `name` in a fresh temp directory; the directory and what is
/// in it are removed when this is dropped (tests leave nothing in `/tmp`).
pub struct TempPath {
    _dir: tempfile::TempDir,
    path: std::path::PathBuf,
}

impl TempPath {
    pub fn new(name: &str) -> Self {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join(name);
        Self { _dir: dir, path }
    }
}

impl std::ops::Deref for TempPath {
    type Target = std::path::Path;
    fn deref(&self) -> &std::path::Path {
        &self.path
    }
}

impl AsRef<std::path::Path> for TempPath {
    fn as_ref(&self) -> &std::path::Path {
        &self.path
    }
}
