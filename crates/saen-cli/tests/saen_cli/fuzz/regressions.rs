//! Inputs the campaign and issue 15 found, kept as regression tests.

use std::process::{Command, Stdio};

use saen_model::Robot;
use saen_task::file::load_task_str;

fn task_errors(text: &str) -> String {
    let base = super::root().join("tasks");
    match load_task_str("fuzz/task.toml", "task", text, &base) {
        Ok(_) => panic!("the task loaded"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn issue_15_one_nan_in_a_point_hides_no_other_error() {
    let text = r#"robot = "right-hand"
start = "a"
[states.a]
points = [{ at = "index.tip", position = [nan, 0, 0], rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]], duration = -1 }]
events = [{ event = "TimeUp", after = 1.0, to = "bb" }]
"#;
    let e = task_errors(text);
    assert!(
        e.contains(
            "fuzz/task.toml:4:43: error: `states.a.points[0].position[0]` must be a finite number"
        ),
        "{e}"
    );
    assert!(e.contains("`states.a.points[0].duration`"), "{e}");
    assert!(e.contains("unknown state `bb`"), "{e}");
    // The point's other keys were read, not taken for unknown ones.
    assert!(!e.contains("unknown key"), "{e}");
}

#[test]
fn issue_15_one_nan_in_an_event_hides_no_other_error() {
    let text = r#"robot = "right-hand"
start = "a"
[states.a]
points = [{ at = "index.tip", velocity = [0, 0, 0], ramp = nan }, { at = "index.tipp", force = nan }]
events = [{ event = "ReachedToForce", at = "index.tip", force = nan, for = -1, to = "b" },
          { event = "DistanceWatch", between = ["index.tip", "thumb.tip"], distance = nan, for = 0.1, to = "a" }]
"#;
    let e = task_errors(text);
    for expected in [
        "`states.a.points[0].ramp`",
        "unknown state `b`",
        "unknown location `index.tipp`",
        "`states.a.events[0].force` must be a finite number",
        "`states.a.events[0].for`",
        "`states.a.events[1].distance` must be a finite number",
    ] {
        assert!(e.contains(expected), "missing {expected:?} in\n{e}");
    }
    assert!(!e.contains("unknown key"), "{e}");
}

/// `(line, col)` of the first `needle` in `text`, 1-based.
fn line_col(text: &str, needle: &str) -> (usize, usize) {
    let at = text.find(needle).unwrap();
    let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    (1 + text[..at].matches('\n').count(), 1 + at - line_start)
}

#[test]
fn issue_15_urdf_values_of_1e308_are_refused_at_load_with_line_and_column() {
    let base = std::fs::read_to_string(super::root().join("models/right-hand.urdf")).unwrap();
    let text = base
        .replacen("<mass value=\"0.02\"/>", "<mass value=\"1e308\"/>", 1)
        .replacen("effort=\"2\"", "effort=\"1e308\"", 1)
        .replacen("multiplier=\"0.8\"", "multiplier=\"1e308\"", 1);
    assert_ne!(text, base);
    let e = Robot::from_urdf_str(&text, "fuzz/robot.urdf")
        .unwrap_err()
        .to_string();
    for (needle, what) in [
        (
            "value=\"1e308\"",
            "mass (kg) 1e308 is beyond the limit of 1e4",
        ),
        (
            "effort=\"1e308\"",
            "effort limit 1e308 is beyond the limit of 1e6",
        ),
        (
            "multiplier=\"1e308\"",
            "mimic multiplier 1e308 is beyond the limit of 1e3",
        ),
    ] {
        let (l, c) = line_col(&text, needle);
        let prefix = format!("fuzz/robot.urdf:{l}:{c}: ");
        assert!(
            e.lines()
                .any(|x| x.trim_start().starts_with(&prefix) && x.contains(what)),
            "expected {prefix}…{what} in\n{e}"
        );
    }
    assert!(!e.contains("not finite"), "{e}");
}

/// `saen … | head`: the reader closes the pipe before saen writes.
fn closed_pipe(args: &[&str]) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_saen"))
        .args(args)
        .current_dir(super::root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "saen {args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "saen {args:?}: {stderr}");
}

#[test]
fn issue_15_a_closed_stdout_pipe_ends_saen_quietly() {
    closed_pipe(&["jacobian", "right-hand", "--at", "index.tip", "--json"]);
    closed_pipe(&["model", "dual-arm", "--json"]);
    closed_pipe(&["check", "tasks/scissors.toml"]);
}
