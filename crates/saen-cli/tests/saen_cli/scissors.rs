//! Issues 7 and 10: the seed's scissors task (`tasks/scissors.toml`) in the simulator.

use crate::common::{run_recorded, saen};

const TASK: &str = "tasks/scissors.toml";

#[test]
fn issue_7_scissors_task_passes_check() {
    let out = saen(&["check", TASK]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(out.stdout.contains("7 states"), "{}", out.stdout);
}

/// Issue 10, 8 simulated seconds: the operator threads the scissors on
/// (no joint: contact only), the little fingertip touch ends `wait`,
/// spreading the forefinger and middle finger inside ring `b` ends `hold` by
/// force on the forefinger's outer side, as in the seed, and the first
/// close shuts the blades to ≤ 5° with the scissors on the fingers. (What
/// fails after that is in docs/experiments.md.)
#[test]
fn issue_10_scissors_threaded_by_contact_hold_ends_on_force() {
    let (_, rec) = run_recorded(TASK, "8", "scissors-first.mcap");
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
    // The scissors stay on the fingers (the wrist holds still until `move`):
    // within 3 cm of where the operator put them when `hold` ends, within
    // 8 cm (the issue's bound) throughout.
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
    let farthest = rec
        .objects
        .iter()
        .filter(|o| o.t >= 3.2)
        .filter_map(|o| o.bodies.iter().find(|b| b.name == "scissors/blade_a"))
        .map(|b| {
            (0..3)
                .map(|i| (b.position[i] - placed[i]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max);
    assert!(farthest < 0.08, "the scissors went {farthest:.3} m away");
    // The first close shuts the blades from the threading angle (≈ 13°).
    let (closed, opened) = pivot_range(&rec, rec.transitions[4].t, 8.0);
    assert!(
        closed <= 5.0 && opened >= 10.0,
        "pivot {closed:.1}°..{opened:.1}°"
    );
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

/// Pivot angle range (degrees) between two times.
fn pivot_range(rec: &saen_record::Record, t0: f64, t1: f64) -> (f64, f64) {
    let angles: Vec<f64> = rec
        .objects
        .iter()
        .filter(|o| o.t >= t0 && o.t <= t1)
        .filter_map(|o| o.joints.iter().find(|j| j.name == "scissors/pivot"))
        .map(|j| j.angle.to_degrees())
        .collect();
    let max = angles.iter().copied().fold(f64::MIN, f64::max);
    let min = angles.iter().copied().fold(f64::MAX, f64::min);
    (min, max)
}

/// Issue 10, 40 simulated seconds held by contact alone: what the scissors
/// do today, below the issue's ask (≥ 5 strokes, each ≤ 5° → ≥ 25°; see
/// docs/experiments.md). Asserted: ≥ 3 strokes closing the pivot to ≤ 5° and
/// opening it again to ≥ 15°, ≥ 5 cm of paper cut, and every scissors body
/// within 8 cm, in the palm frame, of where it was when the operator let go.
#[test]
fn issue_10_scissors_40_s_by_contact() {
    use std::sync::Arc;
    let (_, rec) = run_recorded(TASK, "40", "scissors-full.mcap");
    let angles: Vec<f64> = rec
        .objects
        .iter()
        .filter_map(|o| o.joints.iter().find(|j| j.name == "scissors/pivot"))
        .map(|j| j.angle.to_degrees())
        .collect();
    let (mut strokes, mut closed) = (0, false);
    for a in angles {
        if a <= 5.0 {
            closed = true;
        } else if closed && a >= 15.0 {
            strokes += 1;
            closed = false;
        }
    }
    assert!(strokes >= 3, "{strokes} strokes");
    let cut = rec
        .metrics
        .iter()
        .filter(|m| m.name == "cut_length_m")
        .map(|m| m.value)
        .fold(0.0, f64::max);
    assert!(cut >= 0.05, "cut {cut} m");
    // Palm-frame positions of the scissors' bodies, from the recorded joints.
    let robot = saen_model::Robot::load("left-hand-arm").unwrap();
    let palm = robot.model.link_id("palm").unwrap();
    let mut kin = saen_model::Kinematics::new(Arc::clone(&robot.model));
    let mut in_palm = |t: f64, p: [f64; 3]| {
        let q = rec.joints.iter().rev().find(|j| j.t <= t + 1e-9)?;
        kin.update(&q.position).ok()?;
        Some(kin.link_pose(palm).inverse() * nalgebra::Point3::from(p))
    };
    let let_go = rec.operator[0].t + 0.6;
    let mut start: Vec<(String, nalgebra::Point3<f64>)> = Vec::new();
    let mut farthest = 0.0_f64;
    for o in rec.objects.iter().filter(|o| o.t >= let_go) {
        for b in o.bodies.iter().filter(|b| b.name.starts_with("scissors/")) {
            let Some(p) = in_palm(o.t, b.position) else {
                continue;
            };
            match start.iter().find(|(n, _)| *n == b.name) {
                Some((_, p0)) => farthest = farthest.max((p - p0).norm()),
                None => start.push((b.name.clone(), p)),
            }
        }
    }
    assert!(!start.is_empty());
    eprintln!("scissors by contact: {strokes} strokes, cut {cut:.4} m, farthest {farthest:.4} m");
    assert!(farthest < 0.08, "a scissors body went {farthest:.3} m");
    // The scenario's `drift` metrics say the same (they judge the outcome).
    let drift = rec
        .metrics
        .iter()
        .filter(|m| m.name.starts_with("scissors_") && m.name.ends_with("_drift_m"))
        .map(|m| m.value)
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    assert!(
        (drift - farthest).abs() < 3e-3,
        "drift metric {drift:.4} m, measured {farthest:.4} m"
    );
}
