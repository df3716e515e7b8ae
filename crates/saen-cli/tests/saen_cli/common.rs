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
/// `<tmp>` is per test process (two checkouts running the suite at once on
/// one machine wrote the same file, and one test read the other's record);
/// the file is removed once read.
pub fn run_recorded(task: &str, until: &str, name: &str) -> (Output, saen_record::Record) {
    let dir = std::env::temp_dir().join(format!("saen-cli-runs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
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
    // Read into memory: remove the file so that runs do not pile up in the
    // temp dir (the empty directory stays: another test may be writing in it).
    let _ = std::fs::remove_file(&path);
    (out, rec)
}
