//! Issue 10: the operator's hold by a spring (`action = "place"` with
//! `hold_stiffness`) yields to what presses on the held object, so that
//! nothing is stored to be released at let-go; a kinematic hold cannot.

use saen_config::Source;
use saen_sim::{Scenario, Sim, SimConfig};

use crate::common;

/// A 100 g cube placed 3 mm into the side of a fixed wall (far from the
/// hand), held 0.3 s from 0.1 s, then let go.
fn scene(stiffness: &str) -> String {
    format!(
        r#"
name = "hold"
[robot]
name = "right-hand"
[[materials]]
name = "wood"
friction = 0.6
[[environment]]
name = "wall"
material = "wood"
pose = {{ position = [0.0, 0.6, 0.5] }}
parts = [{{ name = "block", box = [0.2, 0.2, 0.2] }}]
[[objects]]
name = "cube"
kind = "rigid"
mass = 0.1
material = "wood"
present = false
parts = [{{ name = "body", box = [0.04, 0.04, 0.04] }}]
[[operator]]
at = 0.1
action = "place"
object = "cube"
pose = {{ position = [0.117, 0.6, 0.5] }}
hold = 0.3
{stiffness}
"#
    )
}

/// Runs the scene to 0.5 s: (x of the cube at let-go, fastest speed in the
/// 0.1 s after let-go).
fn run(stiffness: &str) -> (f64, f64) {
    let text = scene(stiffness);
    let scenario = Scenario::from_toml(&Source::new("hold.toml", text.as_str())).unwrap();
    let robot = common::robot("right-hand");
    let mut sim = Sim::new(&robot, &scenario, SimConfig::default()).unwrap();
    let cube = sim.body_id("cube/body").unwrap();
    while sim.time() < 0.4 - 1e-9 {
        sim.step(0.005).unwrap();
    }
    let x = sim.body_pose(cube).unwrap().translation.x;
    let mut fastest: f64 = 0.0;
    while sim.time() < 0.5 - 1e-9 {
        sim.step(0.005).unwrap();
        fastest = fastest.max(sim.body_velocity(cube).unwrap().x.abs());
    }
    (x, fastest)
}

#[test]
fn issue_10_a_spring_hold_yields_and_lets_go_gently() {
    // Kinematic: the cube stays 3 mm inside the wall until let-go, then the
    // contact throws it out.
    let (x_kin, v_kin) = run("");
    // Spring: the contact pushes it out while it is held.
    let (x_spring, v_spring) = run("hold_stiffness = [300.0, 1.0]");
    println!(
        "kinematic: x {x_kin:.4} m, {v_kin:.3} m/s; spring: x {x_spring:.4} m, {v_spring:.3} m/s"
    );
    assert!(
        (x_kin - 0.117).abs() < 1e-6,
        "kinematic hold moved: {x_kin}"
    );
    // The wall's face is at x = 0.1, the cube's half side 0.02.
    assert!(
        x_spring > 0.119,
        "the spring held it inside the wall: {x_spring}"
    );
    assert!(
        v_spring < 0.2 * v_kin,
        "let-go speed: spring {v_spring} m/s, kinematic {v_kin} m/s"
    );
}

#[test]
fn issue_10_hold_stiffness_must_be_two_positive_numbers() {
    for bad in ["hold_stiffness = [300.0]", "hold_stiffness = [300.0, -1.0]"] {
        let text = scene(bad);
        let e = Scenario::from_toml(&Source::new("hold.toml", text.as_str()))
            .unwrap_err()
            .to_string();
        assert!(e.contains("hold_stiffness"), "{bad}: {e}");
    }
}
