//! Issues 7 and 10: the seed's scissors task (`tasks/scissors.toml`) in the simulator.

use crate::common::{run_recorded, saen};

const TASK: &str = "tasks/scissors.toml";

#[test]
fn issue_7_scissors_task_passes_check() {
    let out = saen(&["check", TASK]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("7 states"), "{}", out.stdout);
}

/// Issue 10: the operator threads the scissors on (no joint: contact
/// only), the little fingertip touch ends `wait`, and spreading the
/// forefinger and middle finger inside ring `b` ends `hold` by force on the
/// forefinger's outer side, as in the seed. Then the first close starts.
#[test]
fn issue_10_scissors_threaded_by_contact_hold_ends_on_force() {
    let (_, rec) = run_recorded(TASK, "4", "scissors-first.mcap");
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
    ];
    assert!(
        path_taken.len() >= expected.len() && path_taken[..expected.len()] == expected,
        "{path_taken:?}"
    );
    assert!(
        rec.transitions[3]
            .event
            .starts_with("ReachedToForce(little.tip"),
        "{}",
        rec.transitions[3].event
    );
    assert!(
        rec.transitions[4]
            .event
            .starts_with("ReachedToForce(index.proximal.radial"),
        "{}",
        rec.transitions[4].event
    );
    // The scissors hang on the fingers when `hold` ends: the pivot is within
    // 3 cm of where the operator put it.
    let at = |t: f64| {
        rec.objects
            .iter()
            .filter(|o| o.t <= t)
            .filter_map(|o| o.bodies.iter().find(|b| b.name == "scissors/blade_a"))
            .map(|b| b.position)
            .next_back()
    };
    let placed = at(2.6).expect("the scissors are in the scene after the fit");
    let held = at(rec.transitions[4].t).expect("and when `hold` ends");
    let d = (0..3)
        .map(|i| (held[i] - placed[i]).powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(d < 0.03, "the scissors moved {d:.3} m");
    // Issue 10: the operator's steps are on `/saen/operator`, 0.2 s and 0.9 s
    // after `wait` began, and the probe's press on the little fingertip is a
    // sensed contact on `/saen/contacts`.
    let wait = rec.transitions[2].t;
    let ops: Vec<(&str, &str)> = rec
        .operator
        .iter()
        .map(|o| (o.action.as_str(), o.object.as_str()))
        .collect();
    assert_eq!(ops, [("fit", "scissors"), ("press", "little.tip")]);
    assert!(
        (rec.operator[0].t - wait - 0.2).abs() < 0.011,
        "{:?}",
        rec.operator
    );
    assert!(
        (rec.operator[1].t - wait - 0.9).abs() < 0.011,
        "{:?}",
        rec.operator
    );
    let probe = rec
        .contacts
        .iter()
        .flat_map(|s| &s.contacts)
        .filter(|c| c.link == "little_distal" && c.other.starts_with("operator/probe"));
    assert!(probe.clone().count() > 10);
    assert!(probe.clone().all(|c| c.sensed && c.taxel.is_some()));
}

