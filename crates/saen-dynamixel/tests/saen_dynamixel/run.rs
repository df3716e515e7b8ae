//! A task's States run on the emulated bus as on the ideal plant.

use saen_dynamixel::DynamixelPlant;
use saen_dynamixel::emulator::Faults;
use saen_session::{SessionOptions, run_session};
use saen_task::plant::IdealPlant;
use saen_task::runner::{RunEnd, Runner, RunnerOptions};
use saen_touch::SensorConfig;

use crate::bus::{Bus, hardware, session, task};

#[test]
fn the_first_move_runs_its_states_as_on_the_ideal_plant() {
    let on_bus = session(Faults::default(), 4.0);
    assert!(on_bus.end.failure.is_none(), "{:?}", on_bus.end.failure);
    assert!(matches!(on_bus.end.end, RunEnd::Terminal(_)));
    let t = task();
    let q0 = t.robot.model.neutral_dofs();
    let mut ideal = IdealPlant::new(
        t.robot.model.clone(),
        &t.robot.hand,
        &q0,
        &SensorConfig::default(),
    )
    .unwrap();
    let mut runner = Runner::new(t, &mut ideal, &RunnerOptions::default()).unwrap();
    let options = SessionOptions {
        until: 4.0,
        ..SessionOptions::default()
    };
    run_session(&mut runner, &mut ideal, &options, &mut []).unwrap();
    let task = runner.task();
    let ideal_states: Vec<String> = runner
        .trace()
        .iter()
        .map(|t| task.state(t.to).name.clone())
        .collect();
    assert_eq!(on_bus.states, ideal_states);
    assert_eq!(on_bus.states.last().map(String::as_str), Some("done"));
    // One sync read and one goal write per cycle (plus Runner::new's read, the start pose's
    // goal write); the emulator saw the same.
    assert_eq!(on_bus.goal_writes, on_bus.end.cycles + 1);
    assert!(on_bus.stats.sync_reads >= on_bus.end.cycles);
    assert_eq!(on_bus.stats.bad_crc, 0);
}

#[test]
fn torque_goes_on_at_the_present_pose_and_off_at_exit() {
    let bus = Bus::start(Faults::default());
    let hw = hardware();
    let mut plant = DynamixelPlant::open(hw.clone(), Some(&bus.link)).unwrap();
    let mut q = vec![0.0; hw.servos.len()];
    let mut qd = q.clone();
    saen_task::plant::Plant::read(&mut plant, &mut q, &mut qd).unwrap();
    // The emulator starts every servo at its DOF's neutral posture: that is what reads back.
    let q0 = hw.robot.model.neutral_dofs();
    let limits = hw.robot.model.dof_limits();
    for k in 0..q.len() {
        assert!(
            (q[k] - limits[k].clamp(q0[k])).abs() < 2e-3,
            "dof {k}: {} vs {}",
            q[k],
            q0[k]
        );
        assert!(qd[k].abs() < 1e-6);
    }
    assert_eq!(plant.close(), "held 0.00 s, then torque off");
    drop(plant);
    let stats = bus.stop();
    assert!(stats.started);
}

#[test]
fn a_servo_missing_from_the_start_is_named_before_anything_moves() {
    let hw = hardware();
    let id = hw.servos[5].id;
    let bus = Bus::start(Faults {
        drop: vec![(id, None)],
        ..Faults::default()
    });
    let e = DynamixelPlant::open(hw, Some(&bus.link))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(&format!(
            "servo {id} (DOF `index_mcp`) does not answer ping"
        )),
        "{e}"
    );
    let stats = bus.stop();
    assert!(!stats.started, "no torque went on");
    assert_eq!(stats.goal_writes, 0, "no goal from an unknown pose at exit");
}

#[test]
fn a_port_that_does_not_exist_is_a_clear_error() {
    let e = DynamixelPlant::open(hardware(), Some(std::path::Path::new("/nonexistent/tty")))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("cannot open serial port /nonexistent/tty"),
        "{e}"
    );
}
