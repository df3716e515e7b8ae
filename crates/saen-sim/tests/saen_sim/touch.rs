//! Issue 10: a press that reads nothing, explained by the hand's contacts;
//! force control (eq. 7–8) in a task reads its commanded force back.

use nalgebra::{IsometryMatrix3, Translation3, Vector3};
use saen_model::Shape;
use saen_sim::scenario::{Part, StaticBody};
use saen_sim::{Scenario, Sim, SimConfig, SimPlant};
use saen_task::file::load_task_str;
use saen_task::runner::{Runner, RunnerOptions};
use saen_task::{ForceReading, Task};
use saen_touch::{ReadoutConfig, SensorConfig, TouchReadouts};

const TASK: &str = include_str!("../data/press_pad.toml");

/// `index.distal.front` of the straight right hand at the world origin:
/// the middle of the distal segment's palmar side (x along the finger,
/// z dorsal, so palm-down).
const PAD: [f64; 3] = [0.3625, 0.06, -0.013];

fn task() -> Task {
    load_task_str(
        "press_pad.toml",
        "press_pad",
        TASK,
        std::path::Path::new("."),
    )
    .unwrap()
    .task
}

/// A fixed block whose top is `depth` below the pad, from `x0` (world, along
/// the finger) to beyond the fingertip, 4 cm wide.
fn block_scene(depth: f64, x0: f64) -> Scenario {
    let x1 = 0.40;
    let top = PAD[2] - depth;
    let mut sc = Scenario::robot_only("right-hand");
    sc.environment.push(StaticBody {
        name: "block".into(),
        parts: vec![Part {
            name: "top".into(),
            shape: Shape::Box {
                size: Vector3::new(x1 - x0, 0.04, 0.04),
            },
            pose: IsometryMatrix3::identity(),
        }],
        pose: IsometryMatrix3::from_parts(
            Translation3::new(0.5 * (x0 + x1), PAD[1], top - 0.02),
            Default::default(),
        ),
        material: None,
    });
    sc
}

struct Pressed {
    plant: SimPlant,
    runner: Runner,
    /// Force read at `index.distal.front`, last 0.5 s of `press` (N).
    pad_force: Vec<f64>,
}

fn run(scene: &Scenario, seconds: f64) -> Pressed {
    let task = task();
    let sim = Sim::new(&task.robot, scene, SimConfig::default()).unwrap();
    let mut plant = SimPlant::new(sim, &SensorConfig::default()).unwrap();
    let mut runner = Runner::new(task, &mut plant, &RunnerOptions::default()).unwrap();
    let pad = runner.task().locations.find("index.distal.front").unwrap();
    let mut pad_force = Vec::new();
    while runner.time() < seconds && !runner.is_finished() {
        runner.step(&mut plant).unwrap();
        let state = &runner.task().state(runner.current()).name;
        if state == "press"
            && runner.time_in_state() > 1.5
            && let ForceReading::Force(f) = runner.forces()[pad.index()]
        {
            pad_force.push(f);
        }
    }
    Pressed {
        plant,
        runner,
        pad_force,
    }
}

fn ended_in(p: &Pressed) -> &str {
    &p.runner.task().state(p.runner.current()).name
}

#[test]
fn issue_10_a_straight_finger_lands_on_its_middle_segment_where_no_location_reads() {
    // The block's near edge 36.6 mm along the middle segment (13.4 mm
    // before the DIP joint), its top 4 mm under the pad.
    let p = run(&block_scene(0.004, 0.3266), 3.2);
    assert_eq!(ended_in(&p), "give_up", "ReachedToForce must not fire");
    let robot = p.plant.sim().robot().clone();
    let link = |name: &str| robot.model.link_id(name).unwrap();
    let (middle, distal) = (link("index_middle"), link("index_distal"));
    // Why: the finger rests on the end of its middle segment (radius 15 mm,
    // 2 mm below the 13 mm pad); every flexion presses that end harder into
    // the block (the DIP joint follows the PIP), so the pad never comes down.
    let contacts = p.plant.hand_contacts();
    assert!(!contacts.is_empty());
    assert!(contacts.iter().all(|c| c.link == middle), "{contacts:?}");
    assert!(
        contacts
            .iter()
            .all(|c| c.other != saen_sim::BodyId(usize::MAX))
    );
    // It lands on covered skin: the sensor takes the force...
    assert!(contacts.iter().all(|c| c.sensed()), "{contacts:?}");
    let tally = p.plant.contact_tally().links();
    assert!(tally[middle.index()].cycles > 500);
    assert_eq!(tally[middle.index()].bare_cycles, 0);
    assert!(
        tally[distal.index()].cycles < 10,
        "{:?}",
        tally[distal.index()]
    );
    // ...but on taxels outside every named location's footprint (each
    // generated location reads 10 mm around the middle of its segment side;
    // this end is 12–13 mm away): no location can read it.
    let readouts = TouchReadouts::new(&robot.hand, ReadoutConfig::default()).unwrap();
    for c in contacts {
        let taxel = c.taxel.unwrap() as u32;
        for (id, name) in readouts.locations() {
            assert!(
                !readouts.footprint(id).contains(&taxel),
                "taxel {taxel} is read by {name}"
            );
        }
    }
    println!("{}", saen_sim::contact_summary(&p.plant));
}

#[test]
fn issue_10_three_mm_lower_or_a_fifth_of_a_mm_toward_the_tip_the_pad_presses() {
    for (depth, x0) in [(0.007, 0.3266), (0.004, 0.3268)] {
        let p = run(&block_scene(depth, x0), 3.2);
        assert_eq!(ended_in(&p), "done", "depth {depth}, edge {x0}");
    }
}

#[test]
fn a_fingertip_pad_pressed_on_a_fixed_table_with_a_force_reference_reads_it_within_5_percent() {
    // A table under the whole straight finger, 7 mm below the pad: the
    // approach flexes the finger enough for the distal pad to land first.
    let p = run(&block_scene(0.007, 0.20), 3.0);
    assert_eq!(ended_in(&p), "done");
    assert!(p.pad_force.len() > 50);
    let mean = p.pad_force.iter().sum::<f64>() / p.pad_force.len() as f64;
    let worst = p
        .pad_force
        .iter()
        .fold(0.0f64, |w, f| w.max((f - 2.0).abs()));
    println!("commanded 2 N: read {mean:.4} N mean, worst deviation {worst:.4} N");
    assert!(worst <= 0.1, "read {mean} N, worst deviation {worst} N");
}
