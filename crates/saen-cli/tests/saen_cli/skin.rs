//! Touch from a skin over UDP or a serial line, end to end: `saen emulate --skin-press`
//! sends taxel frames (`--skin-serial`: down a pty, `--skin-noise`: with garbage and cut
//! frames), `saen run --hardware` with a `[skin]` reads them; a force event fires on them,
//! and does not fire once they stop (stale frames read as no data).

use std::net::UdpSocket;
use std::path::{Path, PathBuf};

use crate::common::saen;
use crate::hardware::Emulator;

const SLACK: &str = "crates/saen-dynamixel/tests/data/right-hand-slack.toml";

/// Waits half a second, then watches the forefinger's pad for 1 N for up to a second.
const TASK: &str = r#"
robot = "right-hand"
start = "wait"
period = 0.005

[states.wait]
points = [ { at = "index.tip", by = [0.0, 0.0, 0.0] } ]
events = [ { event = "TimeUp", after = 0.5, to = "feel" } ]

[states.feel]
points = [ { at = "index.tip", by = [0.0, 0.0, 0.0] } ]
events = [
  { event = "ReachedToForce", at = "index.distal.front", force = 1.0, to = "touched" },
  { event = "TimeUp", after = 1.0, to = "no_touch" },
]

[states.touched]
terminal = true

[states.no_touch]
terminal = true
"#;

/// The slack right-hand file with a `[skin]` (on a free loopback port, or on the serial
/// link `serial`), and the task.
fn files(dir: &Path, serial: Option<&Path>) -> (PathBuf, PathBuf) {
    let repo = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let port = UdpSocket::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let text = std::fs::read_to_string(repo.join(SLACK)).unwrap();
    let (head, servos) = text.split_at(text.find("[[servo]]").unwrap());
    let hw = dir.join("skin-hand.toml");
    let link = match serial {
        Some(path) => format!("serial = \"{}\"\nbaud = 1000000", path.display()),
        None => format!("udp = \"127.0.0.1:{port}\""),
    };
    let skin = format!("[skin]\n{link}\nscan_period_s = 0.02\n\n");
    std::fs::write(&hw, format!("{head}{skin}{servos}")).unwrap();
    let task = dir.join("feel.toml");
    std::fs::write(&task, TASK).unwrap();
    (hw, task)
}

fn run(skin_args: &[&str]) -> crate::common::Output {
    run_on(false, skin_args)
}

/// A run with the skin on UDP, or on a serial link (`serial`, with garbage and cut frames).
fn run_on(serial: bool, skin_args: &[&str]) -> crate::common::Output {
    let dir = tempfile::tempdir().unwrap();
    let skin_link = dir.path().join("skin");
    let (hw, task) = files(dir.path(), serial.then_some(skin_link.as_path()));
    let link = dir.path().join("rh");
    let mut args = vec!["--skin-press", "index.distal.front=2"];
    let skin_link = skin_link.to_str().unwrap();
    if serial {
        args.extend_from_slice(&["--skin-serial", skin_link, "--skin-noise"]);
    }
    args.extend_from_slice(skin_args);
    let _emu = Emulator::start_with(&hw, &link, &args);
    saen(&[
        "run",
        task.to_str().unwrap(),
        "--hardware",
        hw.to_str().unwrap(),
        "--port",
        link.to_str().unwrap(),
        "--until",
        "3",
        "--quiet",
    ])
}

#[test]
fn issue_11_a_force_event_fires_on_emulated_skin_frames() {
    let out = run(&[]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("feel → touched"), "{}", out.stdout);
    assert!(out.stdout.contains("skin: "), "{}", out.stdout);
    assert!(out.stdout.contains(" 0 malformed"), "{}", out.stdout);
}

#[test]
fn issue_11_a_force_event_does_not_fire_once_the_frames_stop() {
    // Frames (pressing 2 N) until 0.2 s into the run; the event is watched from 0.5 s on.
    let out = run(&["--skin-stop-after", "0.2"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("feel → no_touch"), "{}", out.stdout);
    assert!(!out.stdout.contains("touched"), "{}", out.stdout);
}

#[test]
fn issue_11_a_force_event_fires_on_a_noisy_serial_skin() {
    let out = run_on(true, &[]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("feel → touched"), "{}", out.stdout);
    // Garbage is skipped and cut frames are dropped, never read as pressure.
    assert!(!out.stdout.contains(" 0 malformed"), "{}", out.stdout);
    assert!(!out.stdout.contains(" 0 bytes skipped"), "{}", out.stdout);
}

#[test]
fn issue_11_a_force_event_does_not_fire_once_a_serial_skin_stops() {
    let out = run_on(true, &["--skin-stop-after", "0.2"]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("feel → no_touch"), "{}", out.stdout);
    assert!(!out.stdout.contains("touched"), "{}", out.stdout);
}
