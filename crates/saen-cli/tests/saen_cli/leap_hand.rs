//! Issue 11's "Done when", as a user types it: `saen emulate hardware/leap-hand.toml --link …`
//! then `saen run tasks/hardware/leap-hand-close.toml --hardware hardware/leap-hand.toml
//! --port …`; the run goes through its States and records cycle timings, and killing the
//! emulator mid-run gives a safe hold, a clear error and a readable record.
//!
//! The servo map, gains and task are the shipped files'; only the watchdog is relaxed (a
//! copy with a 50 ms reply timeout and no exit hold), because a loaded 2-core CI machine
//! cannot promise the real bus's 4 ms across two processes (docs/hardware.md).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use saen_record::{Record, RecordEnd};

use crate::hardware::Emulator;

const TASK: &str = "tasks/hardware/leap-hand-close.toml";

fn repo() -> PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).to_path_buf()
}

/// hardware/leap-hand.toml with a slack watchdog, in `dir`.
fn slack_leap_hand(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(repo().join("hardware/leap-hand.toml")).unwrap();
    let relaxed: Vec<String> = text
        .lines()
        .map(|l| match l.split('=').next().map(str::trim) {
            Some("reply_timeout_s") => "reply_timeout_s = 0.05".into(),
            Some("missed_replies") => "missed_replies = 3".into(),
            Some("overruns") => "overruns = 1000000".into(),
            Some("hold_s") => "hold_s = 0.0".into(),
            _ => l.to_string(),
        })
        .collect();
    assert!(relaxed.iter().any(|l| l == "reply_timeout_s = 0.05"));
    let path = dir.join("leap-hand.toml");
    std::fs::write(&path, relaxed.join("\n")).unwrap();
    path
}

fn run_args<'a>(hw: &'a str, link: &'a str, record: &'a str) -> Vec<&'a str> {
    vec![
        "run",
        TASK,
        "--hardware",
        hw,
        "--port",
        link,
        "--until",
        "10",
        "--quiet",
        "--record",
        record,
    ]
}

#[test]
fn issue_11_the_leap_task_runs_its_states_on_the_emulated_leap_hand() {
    let dir = tempfile::tempdir().unwrap();
    let hw = slack_leap_hand(dir.path());
    let (link, record) = (dir.path().join("leap"), dir.path().join("leap.mcap"));
    let _emu = Emulator::start_with(&hw, &link, &[]);
    let out = crate::common::saen(&run_args(
        hw.to_str().unwrap(),
        link.to_str().unwrap(),
        record.to_str().unwrap(),
    ));
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    for step in [
        "close → open",
        "open → oppose",
        "oppose → pinch",
        "pinch → hold",
    ] {
        assert!(out.stdout.contains(step), "{step}: {}", out.stdout);
    }
    assert!(
        out.stdout.contains("hold → done       TimeUp"),
        "{}",
        out.stdout
    );
    assert!(out.stderr.contains("16 servos answered"), "{}", out.stderr);
    let rec = Record::read(&record).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    for name in ["cycle.read_ms", "cycle.control_ms", "cycle.write_ms"] {
        let n = rec.metrics.iter().filter(|m| m.name == name).count();
        assert!(n > 300, "{n} samples of {name}");
    }
}

#[test]
fn issue_11_killing_the_leap_emulator_mid_run_gives_a_safe_hold_and_a_readable_record() {
    let dir = tempfile::tempdir().unwrap();
    let hw = slack_leap_hand(dir.path());
    let (link, record) = (dir.path().join("leap"), dir.path().join("leap.mcap"));
    let mut emu = Emulator::start_with(&hw, &link, &[]);
    let mut run = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(run_args(
            hw.to_str().unwrap(),
            link.to_str().unwrap(),
            record.to_str().unwrap(),
        ))
        .current_dir(repo())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Kill the emulator (SIGKILL: no goodbye) 0.8 s into the run (the task takes 2.8 s).
    let mut stderr = BufReader::new(run.stderr.take().unwrap());
    let mut line = String::new();
    while stderr.read_line(&mut line).unwrap() > 0 && !line.contains("torque on") {
        line.clear();
    }
    assert!(line.contains("torque on"), "the run did not start");
    std::thread::sleep(Duration::from_millis(800));
    emu.0.kill().unwrap();
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).unwrap();
    let out = run.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}{rest}");
    // Mid-run: started, not finished (on a loaded machine the plant may lag the wall clock,
    // so which State it was in is not asserted).
    assert!(stdout.contains("→ close      start"), "{stdout}");
    assert!(!stdout.contains("→ done"), "{stdout}");
    assert!(stdout.contains("stopped by an error"), "{stdout}");
    assert!(rest.contains("error: safe hold: "), "{rest}");
    let rec = Record::read(&record).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    assert!(rec.metrics.iter().any(|m| m.name == "cycle.read_ms"));
    assert!(!rec.joints.is_empty());
}

#[test]
fn issue_11_real_time_flags_apply_or_fail_with_a_clear_message() {
    let dir = tempfile::tempdir().unwrap();
    let hw = slack_leap_hand(dir.path());
    let link = dir.path().join("leap");
    let _emu = Emulator::start_with(&hw, &link, &[]);
    let (hw, link) = (hw.to_str().unwrap(), link.to_str().unwrap());
    let base = [
        "run",
        TASK,
        "--hardware",
        hw,
        "--port",
        link,
        "--until",
        "0.3",
        "--quiet",
    ];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        crate::common::saen(&a)
    };
    let out = with(&["--rt-priority", "0"]);
    assert_eq!(out.code, 1, "{}", out.stderr);
    assert!(out.stderr.contains("outside 1..=99"), "{}", out.stderr);
    // Permitted (root, CAP_SYS_NICE, an rtprio limit) or refused, never silently ignored.
    let out = with(&["--rt-priority", "5", "--lock-memory"]);
    if out.code == 0 {
        assert!(
            out.stderr
                .contains("control thread: memory locked, SCHED_FIFO priority 5"),
            "{}",
            out.stderr
        );
    } else {
        assert_eq!(out.code, 1, "{}", out.stderr);
        assert!(out.stderr.contains("not permitted here"), "{}", out.stderr);
    }
}
