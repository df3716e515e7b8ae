//! `saen run`: a task in the simulator, its record, and Ctrl-C.

use std::process::{Command, Stdio};
use std::time::Duration;

use saen_record::{Record, RecordEnd};

use crate::common::saen;

const TASK: &str = "crates/saen-task/tests/data/all_events.toml";

fn tmp(name: &str) -> crate::common::TempPath {
    crate::common::TempPath::new(name)
}

#[test]
fn a_run_prints_its_trace_and_writes_a_record_that_reads_back() {
    let path = tmp("short.mcap");
    let out = saen(&[
        "run",
        TASK,
        "--until",
        "1",
        "--quiet",
        "--record",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout.contains("transitions:") && out.stdout.contains("reach → press"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("end: time limit"), "{}", out.stdout);
    let rec = Record::read(&path).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    assert_eq!(rec.transitions[0].to, "reach");
    assert_eq!(rec.transitions[1].from, "reach");
    assert_eq!(rec.transitions[1].to, "press");
    // One control sample per 5 ms cycle, every point with a kind and share.
    assert!(
        (195..=201).contains(&rec.control.len()),
        "{}",
        rec.control.len()
    );
    assert!(rec.control.iter().all(|c| {
        c.points
            .iter()
            .all(|p| p.share.is_finite() || p.share.is_nan())
    }));
    assert_eq!(rec.joints[0].position.len(), 17);
    assert!(
        rec.urdf
            .as_deref()
            .is_some_and(|u| u.contains("<robot name=\"right-hand\">"))
    );
}

#[test]
fn ctrl_c_ends_the_run_and_finalizes_the_record() {
    let path = tmp("interrupted.mcap");
    let _ = std::fs::remove_file(&path);
    let child = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args([
            "run",
            TASK,
            "--until",
            "600",
            "--realtime",
            "--quiet",
            "--record",
            path.to_str().unwrap(),
        ])
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the run is under way (the record exists), then interrupt.
    for _ in 0..100 {
        if path.exists() {
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    std::thread::sleep(Duration::from_millis(500));
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("end: interrupted"), "{stdout}");
    let rec = Record::read(&path).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    assert!(!rec.control.is_empty());
}
