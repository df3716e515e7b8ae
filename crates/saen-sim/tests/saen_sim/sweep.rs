//! Issue 10 (Deliver 6): `[sweep]` and `[[outcomes]]` in scenario files,
//! variants drawn per index, sweeps that do not depend on the thread count.

use std::path::PathBuf;

use saen_config::Source;
use saen_sim::sweep::{SweepOptions, VariantRun, run_indexed, sweep};
use saen_sim::{Scenario, ScenarioError};
use saen_task::file::load_task;

const BASE: &str = r#"
name = "s"
[robot]
name = "right-hand"
[[materials]]
name = "skin"
friction = 1.0
[[objects]]
name = "cube"
kind = "rigid"
mass = 0.1
parts = [{ name = "body", box = [0.04, 0.04, 0.04] }]
pose = { position = [0.3, 0, -0.2] }
[[operator]]
on_enter = "wait"
delay = 0.5
action = "place"
object = "cube"
location = "index.tip"
pose = { position = [0, 0, 0.01] }
[[operator]]
at = 2.0
action = "remove"
object = "cube"
[[metrics]]
name = "lift"
kind = "lifted"
body = "cube/body"
height = 0.05
"#;

fn parse(extra: &str) -> Result<Scenario, ScenarioError> {
    let text = format!("{BASE}{extra}");
    Scenario::from_toml(&Source::new("s.toml", text))
}

fn errors(extra: &str) -> String {
    match parse(extra) {
        Err(ScenarioError::Config { diagnostics }) => diagnostics.to_string(),
        other => panic!("expected diagnostics, got {other:?}"),
    }
}

#[test]
fn issue_10_sweep_and_outcomes_are_read() {
    let s = parse(
        r#"
[[outcomes]]
metric = "lift"
of = "max"
at_least = 1
[[outcomes]]
metric = "lift"
of = "cycles"
low = 0.0
high = 1.0
at_least = 2
at_most = 5
after = 1.5
[sweep]
friction = { skin = [0.8, 1.2] }
mass = { cube = [0.05, 0.15] }
timing_s = { cube = [-1.0, 0.25] }
[sweep.placement.cube]
position_mm = [[-1, 1], [-2, 2], [0, 0]]
rotation_deg = [-3, 3]
"#,
    )
    .unwrap();
    assert_eq!(s.outcomes.len(), 2);
    assert_eq!(s.outcomes[1].label(), "lift.cycles");
    assert_eq!(s.outcomes[1].after, 1.5);
    assert_eq!(s.sweep.placement[0].position_mm[1].hi, 2.0);
    assert_eq!(s.sweep.placement[0].rotation_deg[2].lo, -3.0);

    let v = s.variant(7, 3);
    let w = s.variant(7, 3);
    assert_eq!(v.samples, w.samples, "variant k of seed S is reproducible");
    assert_ne!(v.samples, s.variant(7, 4).samples);
    assert_ne!(v.samples, s.variant(8, 3).samples);
    let get = |n: &str| v.samples.iter().find(|x| x.name == n).unwrap().value;
    let mu = get("friction/skin");
    assert!((0.8..=1.2).contains(&mu));
    assert_eq!(v.scenario.materials[0].friction, mu);
    let dt = get("timing/cube");
    // Both steps on the cube shift together; `at` and `delay` stay ≥ 0.
    match (
        &v.scenario.operator[0].trigger,
        &v.scenario.operator[1].trigger,
    ) {
        (
            saen_sim::scenario::Trigger::OnEnterState { delay, .. },
            saen_sim::scenario::Trigger::At(at),
        ) => {
            assert!((delay - (0.5 + dt).max(0.0)).abs() < 1e-12);
            assert!((at - (2.0 + dt)).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(get("placement/cube/z"), 0.0);
    let dx = get("placement/cube/x");
    let saen_sim::scenario::Placement::World(p) = &v.scenario.objects[0].placement else {
        panic!("world placement");
    };
    assert!((p.translation.vector.x - (0.3 + dx * 1e-3)).abs() < 1e-12);
    // Draws are uniform over their range: the mean of many variants.
    let n = 4000;
    let mean = (0..n)
        .map(|k| s.variant(1, k).samples[0].value)
        .sum::<f64>()
        / n as f64;
    assert!((mean - 1.0).abs() < 0.01, "mean friction {mean}");
}

#[test]
fn issue_10_bad_sweep_and_outcomes_report_every_problem_at_once() {
    let shown = errors(
        r#"
[[outcomes]]
metric = "lfit"
at_least = 1
[[outcomes]]
metric = "lift"
of = "maxx"
at_most = 1
[[outcomes]]
metric = "lift"
of = "cycles"
low = 1.0
high = 0.5
at_least = 1
[[outcomes]]
metric = "lift"
[sweep]
friction = { skni = [0.8, 1.2] }
mass = { cube = [0.2, 0.1] }
timings = { cube = [0, 1] }
[sweep.placement.cube]
position_mm = [1, 2, 3]
"#,
    );
    println!("{shown}");
    for needle in [
        "unknown metric `lfit`",
        "did you mean `lift`?",
        "unknown statistic `maxx`",
        "did you mean `max`?",
        "must be below `high`",
        "needs `at_least` and/or `at_most`",
        "unknown material `skni`",
        "did you mean `skin`?",
        "the range [0.2, 0.1] is empty",
        "unknown key `timings`",
        "did you mean `timing_s`?",
        "must have 2 numbers",
        "s.toml:",
    ] {
        assert!(shown.contains(needle), "missing {needle:?} in\n{shown}");
    }
}

fn chopsticks() -> (PathBuf, Scenario) {
    let root = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
    let task = root.join("tasks/chopsticks.toml");
    let scenario = Scenario::load(&root.join("tasks/chopsticks.scenario.toml")).unwrap();
    assert!(!scenario.sweep.is_empty() && !scenario.outcomes.is_empty());
    (task, scenario)
}

/// The runs without their wall times, as exact text (`Debug` prints the
/// shortest string that reads back to the same f64; NaN ≠ NaN for `==`).
fn without_wall(mut runs: Vec<VariantRun>) -> String {
    for r in &mut runs {
        r.wall_s = 0.0;
    }
    format!("{runs:?}")
}

/// 4 variants of the chopsticks scene, 2 s each (the lower stick is in the
/// hand at 1.2 s, so its offset differs between variants): the same runs
/// with 1 and with 2 worker threads, and variant 2 alone the same again.
#[test]
fn issue_10_a_sweep_is_the_same_whatever_the_number_of_jobs() {
    let (task, scenario) = chopsticks();
    let make = || load_task(&task).map(|l| l.task).map_err(|e| e.to_string());
    let options = |jobs| SweepOptions {
        variants: 4,
        seed: 11,
        jobs,
        until: 2.0,
    };
    let one = sweep(&make, &scenario, options(1), &|_| {});
    let two = sweep(&make, &scenario, options(2), &|_| {});
    assert_eq!(one.runs.len(), 4);
    let offsets: Vec<f64> = one.runs.iter().map(|r| r.outcomes.items[2].value).collect();
    let third = one.runs[2].clone();
    let a = without_wall(one.runs);
    let b = without_wall(two.runs);
    assert!(a == b, "1 job and 2 jobs differ:\n{a}\n{b}");
    assert!(offsets.iter().all(|v| v.is_finite()), "{offsets:?}");
    assert!(
        offsets.windows(2).any(|w| w[0] != w[1]),
        "variants should differ: {offsets:?}"
    );
    let alone = run_indexed(&make, &scenario, 11, 2, 2.0);
    assert_eq!(without_wall(vec![alone]), without_wall(vec![third]));
}
