//! Scenario files: the shipped scissors scene loads and runs; a bad file
//! reports every problem at once.

use saen_config::Source;
use saen_sim::{Scenario, ScenarioError, Sim, SimConfig};

use crate::common;

pub const SCISSORS: &str = include_str!("../../scenarios/scissors.toml");

pub fn scissors_sim() -> (saen_model::Robot, Sim) {
    let scenario = Scenario::from_toml(&Source::new("scissors.toml", SCISSORS)).unwrap();
    let robot = common::robot(&scenario.robot.name);
    let sim = Sim::new(&robot, &scenario, SimConfig::default()).unwrap();
    (robot, sim)
}

#[test]
fn the_scissors_scene_loads_and_runs() {
    let (robot, mut sim) = scissors_sim();
    assert_eq!(sim.dof(), 22);
    let mut arm = crate::support::ArmHold::new(&robot, &sim);
    for _ in 0..200 {
        arm.command(&mut sim, 0.005);
        sim.step(0.005).unwrap();
    }
    let names: Vec<&str> = sim.object_poses().iter().map(|(n, _)| *n).collect();
    assert_eq!(names, ["scissors/blade_a", "scissors/blade_b"]);
    let joints = sim.object_joints();
    assert_eq!(joints[0].name, "scissors/pivot");
    println!("pivot angle after 1 s: {:.3} rad", joints[0].angle);
    assert!((joints[0].angle - 0.5).abs() < 0.05);
    // The little fingertip was pressed from 0.5 s to 0.7 s.
    let blade = sim
        .body_pose(sim.body_id("scissors/blade_a").unwrap())
        .unwrap();
    assert!(
        blade.translation.z > 0.56,
        "scissors fell through the table"
    );
    assert_eq!(sim.paper("paper").unwrap().cut_length(), 0.0);
}

#[test]
fn a_bad_file_reports_every_problem_at_once() {
    let text = r#"
name = "bad"
[robot]
name = "right-hand"
bsae = { position = [0, 0, 0] }

[[objects]]
name = "cube"
kind = "rigid"
mass = -1.0
parts = [{ name = "body", box = [0.1, 0.1] }]

[[objects]]
name = "blob"
kind = "jelly"

[[operator]]
action = "press"
location = "index.tip"
force = 2.0
duration = 0.5
"#;
    let err = Scenario::from_toml(&Source::new("bad.toml", text)).unwrap_err();
    let ScenarioError::Config { diagnostics } = err else {
        panic!("not a config error");
    };
    let shown = diagnostics.to_string();
    println!("{shown}");
    assert!(diagnostics.error_count() >= 5, "{shown}");
    assert!(shown.contains("bad.toml:5:1"), "{shown}");
    assert!(shown.contains("did you mean `base`?"), "{shown}");
}

/// The bench's motion: every hand DOF on its own sine (0.1–0.9 rad), so
/// that neighbouring fingers are driven into each other by their abduction
/// servos and into the scissors and the table, the arm holding the wrist.
/// Welded finger chains pushing on each other once went unstable (see
/// `docs/sim.md`, weld softness): the run must stay bounded.
#[test]
fn issue_6_fingers_driven_into_each_other_stay_bounded() {
    let mut worst: f64 = 0.0;
    for phase in [0.3, 0.9] {
        let (robot, mut sim) = scissors_sim();
        let mut arm = crate::support::ArmHold::new(&robot, &sim);
        for k in 0..600 {
            let t = k as f64 * 0.005;
            for (i, h) in arm.hand.iter_mut().enumerate().skip(6) {
                *h = 0.5 + 0.4 * (t * 2.0 + i as f64 * phase).sin();
            }
            arm.command(&mut sim, 0.005);
            sim.step(0.005).unwrap();
            for c in sim.link_contacts() {
                worst = worst.max(c.total_force());
            }
        }
    }
    println!("jammed fingers: worst contact force on a link {worst:.1} N");
    assert!(worst < 500.0, "contact force {worst} N");
}

#[test]
fn scenario_metrics_measure_distance_lift_contact_and_cut() {
    let text = r#"
name = "metrics"
[robot]
name = "right-hand"
base = { position = [0.0, 0.0, 0.5] }

[[environment]]
name = "table"
pose = { position = [0.0, 0.6, 0.2] }
parts = [{ name = "top", box = [0.3, 0.3, 0.04] }]

[[objects]]
name = "cube"
kind = "rigid"
mass = 0.1
pose = { position = [0.0, 0.6, 0.245] }
parts = [{ name = "body", box = [0.05, 0.05, 0.05] }]

[[objects]]
name = "ball"
kind = "rigid"
mass = 0.1
pose = { position = [0.3, 0.6, 0.5] }
parts = [{ name = "body", sphere = 0.02 }]

[[metrics]]
name = "gap_m"
kind = "distance"
a = { body = "cube/body", point = [0.0, 0.0, 0.025] }
b = { body = "table" }

[[metrics]]
name = "ball_lifted"
kind = "lifted"
body = "ball/body"
height = 0.01

[[metrics]]
name = "cube_on_table"
kind = "touching"
body = "cube/body"
with = ["table"]
"#;
    let scenario = Scenario::from_toml(&Source::new("m.toml", text)).unwrap();
    let robot = common::robot("right-hand");
    let mut sim = Sim::new(&robot, &scenario, SimConfig::default()).unwrap();
    for _ in 0..100 {
        sim.step(0.005).unwrap();
    }
    let m: Vec<(String, f64)> = sim
        .metrics()
        .into_iter()
        .map(|(n, v)| (n.to_string(), v))
        .collect();
    assert_eq!(m[0].0, "gap_m");
    // The cube's top face centre to the table frame centre: 0.025 + 0.025 + half the top.
    assert!((m[0].1 - 0.07).abs() < 2e-3, "{m:?}");
    assert_eq!(
        m[1],
        ("ball_lifted".to_string(), 0.0),
        "the ball fell: not lifted"
    );
    assert_eq!(m[2], ("cube_on_table".to_string(), 1.0));

    let bad = text.replace("cube/body\", point", "cub/body\", point");
    let scenario = Scenario::from_toml(&Source::new("m.toml", bad.as_str())).unwrap();
    let e = Sim::new(&robot, &scenario, SimConfig::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown body `cub/body`") && e.contains("did you mean `cube/body`"),
        "{e}"
    );
}

/// Issue 10: `drift` says how far a body moved in a link's frame since the
/// operator let go of it ("never dropped" as a metric), and has no value
/// before; a body nobody holds is measured from the start.
#[test]
fn issue_10_drift_metric_starts_when_the_operator_lets_go() {
    let text = r#"
name = "drift"
[robot]
name = "right-hand"
base = { position = [0.0, 0.0, 0.5] }

[[environment]]
name = "table"
pose = { position = [0.0, 0.6, 0.2] }
parts = [{ name = "top", box = [0.3, 0.3, 0.04] }]

[[objects]]
name = "cube"
kind = "rigid"
mass = 0.1
pose = { position = [0.0, 0.6, 0.245] }
parts = [{ name = "body", box = [0.05, 0.05, 0.05] }]

[[objects]]
name = "ball"
kind = "rigid"
mass = 0.1
present = false
pose = { position = [0.3, 0.6, 0.9] }
parts = [{ name = "body", sphere = 0.02 }]

[[operator]]
at = 0.1
action = "place"
object = "ball"
pose = { position = [0.3, 0.6, 0.9] }
hold = 0.2

[[metrics]]
name = "ball_drift_m"
kind = "drift"
body = "ball/body"
frame = "palm"

[[metrics]]
name = "cube_drift_m"
kind = "drift"
body = "cube/body"
point = [0.0, 0.0, 0.025]
frame = "palm"
"#;
    let scenario = Scenario::from_toml(&Source::new("d.toml", text)).unwrap();
    let robot = common::robot("right-hand");
    let mut sim = Sim::new(&robot, &scenario, SimConfig::default()).unwrap();
    let value = |sim: &Sim, i: usize| sim.metrics()[i].1;
    for _ in 0..50 {
        sim.step(0.005).unwrap();
    }
    assert!(value(&sim, 0).is_nan(), "held: no value yet");
    assert!(value(&sim, 1) < 1e-3, "the cube rests: {}", value(&sim, 1));
    // Let go at 0.3 s; 0.2 s of free fall later it has dropped g t² / 2.
    while sim.time() < 0.5 - 1e-9 {
        sim.step(0.005).unwrap();
    }
    let fall = 0.5 * 9.81 * 0.2_f64.powi(2);
    let d = value(&sim, 0);
    assert!(
        (d - fall).abs() < 0.02,
        "ball drift {d} m, free fall {fall} m"
    );
    assert!(value(&sim, 1) < 1e-3);

    let bad = text.replace(
        "frame = \"palm\"\n\n[[metrics]]",
        "frame = \"plam\"\n\n[[metrics]]",
    );
    let scenario = Scenario::from_toml(&Source::new("d.toml", bad.as_str())).unwrap();
    let e = Sim::new(&robot, &scenario, SimConfig::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("plam"), "{e}");
}

/// Issue 10: a scene's `[physics]` table overrides the simulator's solver
/// settings; bad counts are reported with their place in the file.
#[test]
fn issue_10_physics_keys_override_the_solver_settings() {
    let text = "name = \"p\"\n[physics]\nsubsteps = 8\nfriction_iterations = 3\nfriction_in_bias_pass = true\n";
    let scenario = Scenario::from_toml(&Source::new("p.toml", text)).unwrap();
    let robot = common::robot(&scenario.robot.name);
    let sim = Sim::new(&robot, &scenario, SimConfig::default()).unwrap();
    let c = sim.config();
    assert_eq!(c.solver_iterations, 8);
    assert_eq!(c.friction_iterations, 3);
    assert!(c.friction_in_bias_pass);
    assert_eq!(c.pgs_iterations, SimConfig::default().pgs_iterations);

    let bad =
        "name = \"p\"\n[physics]\nsubstep = 8\npgs_iterations = 0\nfriction_in_bias_pass = 1\n";
    let Err(ScenarioError::Config { diagnostics }) =
        Scenario::from_toml(&Source::new("bad.toml", bad))
    else {
        panic!("bad [physics] accepted");
    };
    let text = diagnostics.to_string();
    assert!(text.contains("unknown key `substep`"), "{text}");
    assert!(text.contains("1 to 64"), "{text}");
    assert!(text.contains("bad.toml:4"), "{text}");
    assert_eq!(diagnostics.error_count(), 3, "{text}");
}
