//! Issue 7: the seed's scissors task (`tasks/scissors.toml`) in the simulator.

use saen_record::Record;

use crate::common::{run_recorded, saen};

const TASK: &str = "tasks/scissors.toml";

#[test]
fn issue_7_scissors_task_passes_check() {
    let out = saen(&["check", TASK]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("7 states"), "{}", out.stdout);
}

/// 7 simulated seconds: setup, the operator fits the scissors and touches
/// the little fingertip, then the first close and open strokes.
#[test]
fn issue_7_scissors_first_transitions_and_first_stroke() {
    let (_, rec) = run_recorded(TASK, "7", "scissors-first.mcap");
    let path_taken: Vec<(&str, &str)> = rec
        .transitions
        .iter()
        .map(|t| (t.from.as_str(), t.to.as_str()))
        .collect();
    let expected = [
        ("", "initial"),
        ("initial", "setup"),
        ("setup", "wait"),
        ("wait", "hold"),
        ("hold", "close"),
        ("close", "open"),
    ];
    assert!(
        path_taken.len() >= expected.len() && path_taken[..expected.len()] == expected,
        "{path_taken:?}"
    );
    // The little fingertip touch (not the time-out) ended `wait`, and the
    // pads meeting (not the time-out) ended the first close.
    assert!(rec.transitions[3].event.starts_with("ReachedToForce"));
    assert!(rec.transitions[5].event.starts_with("ReachedToForce"));
    // The pivot swung during that stroke: from open (> 25°) to closed (≤ 5°).
    let (min, max) = pivot_range(&rec, rec.transitions[4].t, rec.transitions[5].t);
    assert!(max >= 25.0 && min <= 5.0, "pivot {min:.1}°..{max:.1}°");
}

/// Pivot angle range (degrees) between two times.
fn pivot_range(rec: &Record, t0: f64, t1: f64) -> (f64, f64) {
    let angles: Vec<f64> = rec
        .objects
        .iter()
        .filter(|o| o.t >= t0 && o.t <= t1 + 0.05)
        .filter_map(|o| o.joints.iter().find(|j| j.name == "scissors/pivot"))
        .map(|j| j.angle.to_degrees())
        .collect();
    let max = angles.iter().copied().fold(f64::MIN, f64::max);
    let min = angles.iter().copied().fold(f64::MAX, f64::min);
    (min, max)
}

/// The issue's measured outcomes over 40 simulated seconds (≈ 7 s wall in
/// release): ≥ 5 close/open strokes, each swinging the pivot from ≥ 25° to
/// ≤ 5° and back, and ≥ 5 cm of paper cut. (The scissors cannot leave the
/// hand: the operator's fit joins the rings to the fingers.)
#[test]
fn issue_7_scissors_40_s_outcomes() {
    let (_, rec) = run_recorded(TASK, "40", "scissors-full.mcap");
    let tr = &rec.transitions;
    let mut strokes = 0;
    for (i, t) in tr.iter().enumerate() {
        // A stroke: close → open → move, all within the run.
        if t.to == "close"
            && tr.get(i + 1).is_some_and(|n| n.to == "open")
            && tr.get(i + 2).is_some_and(|n| n.to == "move")
        {
            let (min, max) = pivot_range(&rec, t.t, tr[i + 2].t);
            assert!(
                min <= 5.0 && max >= 25.0,
                "stroke {strokes} at {:.2} s: pivot {min:.1}°..{max:.1}°",
                t.t
            );
            strokes += 1;
        }
    }
    assert!(strokes >= 5, "{strokes} strokes");
    let cut = rec
        .metrics
        .iter()
        .filter(|m| m.name == "cut_length_m")
        .map(|m| m.value)
        .fold(0.0, f64::max);
    assert!(cut >= 0.05, "cut {cut} m");
    // The scenario's own [[outcomes]], as `saen run` judged and recorded them.
    for label in ["pivot_angle_rad.cycles", "cut_length_m.final"] {
        let (value, passed) = crate::sweep::recorded_outcome(&rec, label);
        assert!(passed, "{label}: {value}");
    }
}
