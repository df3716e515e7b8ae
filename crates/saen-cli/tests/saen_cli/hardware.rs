//! `saen emulate` and `saen run --hardware` over a pseudo-terminal, as a user runs them.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use saen_record::{Record, RecordEnd};

use crate::common::saen;

const TASK: &str = "tasks/hardware/right-hand-first-move.toml";
const SLACK: &str = "crates/saen-dynamixel/tests/data/right-hand-slack.toml";

/// A `saen emulate` process; killed when dropped.
pub struct Emulator(pub Child);

impl Emulator {
    fn start(link: &Path, faults: &[&str]) -> Self {
        Self::start_with(Path::new(SLACK), link, faults)
    }

    /// `saen emulate <hardware> --link <link> <args…>`, once the link exists.
    pub fn start_with(hardware: &Path, link: &Path, faults: &[&str]) -> Self {
        let child = Command::new(env!("CARGO_BIN_EXE_saen"))
            .arg("emulate")
            .arg(hardware)
            .arg("--link")
            .arg(link)
            .args(faults)
            .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start saen emulate");
        let t0 = Instant::now();
        while std::fs::symlink_metadata(link).is_err() {
            assert!(t0.elapsed() < Duration::from_secs(20), "no link appeared");
            std::thread::sleep(Duration::from_millis(20));
        }
        Self(child)
    }
}

impl Drop for Emulator {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn paths(name: &str) -> (tempfile::TempDir, PathBuf, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let link = dir.path().join(format!("{name}.tty"));
    let record = dir.path().join(format!("{name}.mcap"));
    (dir, link, record)
}

fn run_on(link: &Path, record: &Path) -> crate::common::Output {
    saen(&[
        "run",
        TASK,
        "--hardware",
        SLACK,
        "--port",
        link.to_str().unwrap(),
        "--until",
        "4",
        "--quiet",
        "--record",
        record.to_str().unwrap(),
    ])
}

#[test]
fn a_task_runs_on_the_emulated_hand_and_records_cycle_timings() {
    let (_dir, link, record) = paths("ok");
    let _emu = Emulator::start(&link, &[]);
    let out = run_on(&link, &record);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("down → up"), "{}", out.stdout);
    assert!(
        out.stdout.contains("end: reached terminal state `done`"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("on the hand"), "{}", out.stdout);
    assert!(out.stderr.contains("then torque off"), "{}", out.stderr);
    let rec = Record::read(&record).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    let reads = rec
        .metrics
        .iter()
        .filter(|m| m.name == "cycle.read_ms")
        .count();
    assert!(reads > 100, "{reads} read timings");
    assert!(rec.metrics.iter().any(|m| m.name == "cycle.write_ms"));
    assert!(rec.metrics.iter().any(|m| m.name == "cycle.control_ms"));
}

#[test]
fn issue_11_killing_the_emulator_mid_run_gives_a_safe_hold_and_a_readable_record() {
    let (_dir, link, record) = paths("vanish");
    let _emu = Emulator::start(&link, &["--vanish-after", "0.2"]);
    let out = run_on(&link, &record);
    assert_eq!(out.code, 1, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("stopped by an error"), "{}", out.stdout);
    assert!(out.stderr.contains("error: safe hold:"), "{}", out.stderr);
    let rec = Record::read(&record).unwrap();
    assert!(
        matches!(rec.end, RecordEnd::Finalized { .. }),
        "{:?}",
        rec.end
    );
    assert!(!rec.joints.is_empty());
}

#[test]
fn a_hardware_file_for_another_robot_or_with_typos_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "robot = \"right-hand\"\nbuss = 1\n[[servo]]\ndof = \"index_mpc\"\nid = 1\n",
    )
    .unwrap();
    let out = saen(&[
        "run",
        TASK,
        "--hardware",
        bad.to_str().unwrap(),
        "--port",
        "/nonexistent",
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("bad.toml:2:1") && out.stderr.contains("did you mean `bus`"),
        "{}",
        out.stderr
    );
    assert!(
        out.stderr.contains("did you mean `index_mcp`"),
        "{}",
        out.stderr
    );
    let out = saen(&[
        "emulate",
        SLACK,
        "--link",
        "/nonexistent/x",
        "--drop",
        "x@1",
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("`x` is not a servo ID"),
        "{}",
        out.stderr
    );
}
