//! Issue 15, Deliver 5: `saen check` and `saen solve` at 100,000 States and
//! points complete and give the right answer (no timing asserted: the
//! structural tests that the old quadratic code cannot pass are
//! `saen-task`'s `issue_15_state_lookups_go_through_a_map` and
//! `issue_15_setting_up_many_points_is_linear`). 100,000 in release builds
//! (how CI runs the tests); a debug build checks 10,000.

use std::fmt::Write as _;

use crate::common::{TempPath, saen};

const N: usize = if cfg!(debug_assertions) {
    10_000
} else {
    100_000
};

#[test]
fn issue_15_check_of_a_100000_state_ring_completes_and_counts_every_state() {
    let mut t = String::from("robot = \"right-hand\"\nstart = \"s0\"\n");
    for i in 0..N {
        let _ = writeln!(
            t,
            "[states.s{i}]\npoints = [{{ at = \"index.tip\", velocity = [0.0, 0.0, 0.001] }}]\n\
             events = [{{ event = \"TimeUp\", after = 0.5, to = \"s{}\" }}]",
            (i + 1) % N
        );
    }
    let path = TempPath::new("ring.toml");
    std::fs::write(&path, t).unwrap();
    let out = saen(&["check", path.to_str().unwrap()]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        out.stdout
            .contains(&format!("ok — {N} states, {N} control points, {N} events")),
        "{}",
        out.stdout
    );
    // One State's `to` wrong among them all is found, by name.
    let text = std::fs::read_to_string(&path).unwrap();
    let wrong = text.replacen("to = \"s77\"", "to = \"s_77\"", 1);
    std::fs::write(&path, wrong).unwrap();
    let out = saen(&["check", path.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(
        out.stderr.contains("unknown state `s_77`"),
        "{}",
        out.stderr
    );
    assert!(out.stderr.contains("1 error(s)"), "{}", out.stderr);
}

/// A request on `left-hand-arm` (the pinch posture) of `n` velocity points
/// on the middle distal, at 100 heights repeated.
fn request(n: usize) -> String {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/solve-pinch.json");
    let base: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root).unwrap()).unwrap();
    let points: Vec<serde_json::Value> = (0..n)
        .map(|i| {
            serde_json::json!({
                "at": {"link": "middle_distal", "point": [0.02, 0.0, 0.0001 * (i % 100) as f64]},
                "velocity": [0.0, 0.0, -0.01, 0.0, 0.0, 0.0],
                "weight": [1, 1, 1, 0, 0, 0],
            })
        })
        .collect();
    serde_json::json!({"q": base["q"], "points": points}).to_string()
}

fn solve(n: usize) -> serde_json::Value {
    let path = TempPath::new("solve.json");
    std::fs::write(&path, request(n)).unwrap();
    let out = saen(&[
        "solve",
        "left-hand-arm",
        "--request",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    serde_json::from_str(&out.stdout).unwrap()
}

#[test]
fn issue_15_solve_of_100000_points_completes_with_the_answer_of_its_100_distinct_points() {
    // N points are the 100 distinct ones, each N/100 times: the weighted
    // least-squares answer (eq. 12) is the same, E is N/100 times as large.
    let many = solve(N);
    let few = solve(100);
    assert_eq!(many["points"].as_array().unwrap().len(), N);
    assert_eq!(many["rank"], few["rank"]);
    let (a, b) = (
        many["qdot"].as_array().unwrap(),
        few["qdot"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    let scale = b
        .iter()
        .map(|x| x.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    assert!(scale > 1e-6, "the answer moves something: {b:?}");
    for (x, y) in a.iter().zip(b) {
        let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
        assert!((x - y).abs() <= 1e-6 * scale, "{x} vs {y}");
    }
}
