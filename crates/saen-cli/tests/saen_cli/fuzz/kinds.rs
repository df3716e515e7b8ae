//! Each input kind: its real parser, and for what it accepts, a short run of
//! what saen then does with it (a task's first cycles on the ideal plant, a
//! scenario's world stepped, a request solved, a URDF's kinematics and
//! simulated world, a hand's and a touch setting's readouts, a hardware
//! file's servo conversions and a few cycles on an emulated bus). Nothing may panic and nothing a run produces
//! may be non-finite.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use saen_config::Source;
use saen_dynamixel::HardwareConfig;
use saen_model::{BodyPoint, HandDescription, Kinematics, Model, Robot};
use saen_sim::{Scenario, Sim, SimConfig};
use saen_task::file::load_task_str;
use saen_task::plant::IdealPlant;
use saen_task::request::{Request, solve};
use saen_task::runner::{Runner, RunnerOptions};
use saen_touch::{
    ContactLoad, ReadoutConfig, SensorConfig, SimulatedSensor, TouchConfig, TouchReadouts,
    TouchSource,
};

/// What became of one input.
#[derive(Debug, PartialEq)]
pub enum Outcome {
    /// Refused with this message.
    Rejected(String),
    /// Accepted, and the run went through.
    Ran,
    /// Accepted, and the run stopped with this clear error (not a panic).
    RunError(String),
}

pub fn right_hand() -> &'static Robot {
    static R: OnceLock<Robot> = OnceLock::new();
    R.get_or_init(|| Robot::load("right-hand").unwrap())
}

pub fn left_hand_arm() -> &'static Robot {
    static R: OnceLock<Robot> = OnceLock::new();
    R.get_or_init(|| Robot::load("left-hand-arm").unwrap())
}

fn finite(v: &[f64]) -> Result<(), String> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(format!("entry {i} is {}", v[i])),
        None => Ok(()),
    }
}

/// A neutral posture: every DOF at 0 clamped into its limits.
fn neutral(model: &Model) -> Vec<f64> {
    model.dof_limits().iter().map(|l| l.clamp(0.0)).collect()
}

pub fn task(text: &str) -> Result<Outcome, String> {
    let base = super::root().join("tasks");
    let loaded = match load_task_str("fuzz/task.toml", "task", text, &base) {
        Ok(l) => l,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    let task = loaded.task;
    let model = task.robot.model.clone();
    let q0 = neutral(&model);
    let mut plant = IdealPlant::new(model, &task.robot.hand, &q0, &SensorConfig::default())
        .map_err(|e| format!("ideal plant: {e}"))?;
    let mut r = match Runner::new(task, &mut plant, &RunnerOptions::default()) {
        Ok(r) => r,
        Err(e) => return Ok(Outcome::RunError(e.to_string())),
    };
    for cycle in 0..40 {
        if let Err(e) = r.step(&mut plant) {
            return Ok(Outcome::RunError(e.to_string()));
        }
        finite(r.command()).map_err(|e| format!("cycle {cycle}: command {e}"))?;
        finite(r.q()).map_err(|e| format!("cycle {cycle}: q {e}"))?;
        let e = r.report().error.total;
        if !e.is_finite() {
            return Err(format!("cycle {cycle}: E = {e}"));
        }
        if r.is_finished() {
            break;
        }
    }
    Ok(Outcome::Ran)
}

fn step_world(sim: &mut Sim, steps: usize) -> Result<Option<String>, String> {
    let hold = sim.joint_positions().to_vec();
    for i in 0..steps {
        if let Err(e) = sim.set_commands(&hold).and_then(|()| sim.step(0.005)) {
            return Ok(Some(e.to_string()));
        }
        finite(sim.joint_positions()).map_err(|e| format!("step {i}: q {e}"))?;
        for (name, pose) in sim.object_poses() {
            finite(pose.translation.vector.as_slice())
                .map_err(|e| format!("step {i}: {name} {e}"))?;
        }
    }
    Ok(None)
}

pub fn scenario(text: &str) -> Result<Outcome, String> {
    let s = match Scenario::from_toml(&Source::new("fuzz/scenario.toml", text)) {
        Ok(s) => s,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    // `saen check` builds the world too: a scenario it cannot build is
    // rejected there.
    let robot = match s.robot.name.as_str() {
        "right-hand" => right_hand().clone(),
        "left-hand-arm" => left_hand_arm().clone(),
        other => match Robot::load(other) {
            Ok(r) => r,
            Err(e) => return Ok(Outcome::Rejected(format!("fuzz/scenario.toml: {e}"))),
        },
    };
    let mut sim = match Sim::new(&robot, &s, SimConfig::default()) {
        Ok(sim) => sim,
        Err(e) => return Ok(Outcome::Rejected(format!("fuzz/scenario.toml: {e}"))),
    };
    Ok(match step_world(&mut sim, 10)? {
        Some(e) => Outcome::RunError(e),
        None => Outcome::Ran,
    })
}

fn no_null(v: &serde_json::Value, path: &str) -> Result<(), String> {
    match v {
        serde_json::Value::Null if path != "/conflict" => Err(format!("{path} is not finite")),
        serde_json::Value::Array(a) => a
            .iter()
            .enumerate()
            .try_for_each(|(i, v)| no_null(v, &format!("{path}/{i}"))),
        serde_json::Value::Object(o) => o
            .iter()
            .try_for_each(|(k, v)| no_null(v, &format!("{path}/{k}"))),
        _ => Ok(()),
    }
}

pub fn request(text: &str) -> Result<Outcome, String> {
    let robot = left_hand_arm();
    let req: Request = match serde_json::from_str(text) {
        Ok(r) => r,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    let s = match solve(robot, &req) {
        Ok(s) => s,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    let names: Vec<&str> = robot.model.dof_names().collect();
    finite(&s.qdot).map_err(|e| format!("qdot {e}"))?;
    if !s.error.is_finite() {
        return Err(format!("E = {}", s.error));
    }
    no_null(&s.to_json(&names), "")?;
    Ok(Outcome::Ran)
}

/// Forward kinematics and every link origin's Jacobian at the neutral
/// posture, then the simulated world with this robot alone.
fn kinematics(model: &Arc<Model>) -> Result<(), String> {
    let mut kin = Kinematics::new(model.clone());
    kin.update(&neutral(model))
        .map_err(|e| format!("kinematics: {e}"))?;
    for link in model.link_ids() {
        let p = BodyPoint::origin(link);
        finite(kin.point_position(&p).coords.as_slice())
            .map_err(|e| format!("link {}: position {e}", link.index()))?;
        let j = kin
            .point_jacobian(&p)
            .map_err(|e| format!("jacobian: {e}"))?;
        finite(j.as_slice()).map_err(|e| format!("link {}: Jacobian {e}", link.index()))?;
    }
    Ok(())
}

pub fn urdf(text: &str) -> Result<Outcome, String> {
    let robot = match Robot::from_urdf_str(text, "fuzz/robot.urdf") {
        Ok(r) => r,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    kinematics(&robot.model)?;
    let mut sim = match Sim::new(&robot, &Scenario::robot_only("fuzz"), SimConfig::default()) {
        Ok(sim) => sim,
        Err(e) => return Ok(Outcome::RunError(e.to_string())),
    };
    Ok(match step_world(&mut sim, 5)? {
        Some(e) => Outcome::RunError(e),
        None => Outcome::Ran,
    })
}

/// Presses each of the first few locations with 1 N through a simulated
/// sensor and reads every location back.
fn press_and_read(
    hand: &HandDescription,
    sensor: &SensorConfig,
    readout: ReadoutConfig,
) -> Result<Option<String>, String> {
    let mut s = match SimulatedSensor::new(&hand.taxels, sensor) {
        Ok(s) => s,
        Err(e) => return Ok(Some(e.to_string())),
    };
    let mut r = match TouchReadouts::new(hand, readout) {
        Ok(r) => r,
        Err(e) => return Ok(Some(e.to_string())),
    };
    let contacts: Vec<ContactLoad> = hand
        .locations()
        .iter()
        .take(4)
        .map(|l| ContactLoad::push(l.link, l.point, l.normal, 1.0))
        .collect();
    let t0 = sensor.phase;
    let sensed = s.set_contacts(t0, &contacts);
    if !sensed.is_finite() {
        return Err(format!("sensed force {sensed}"));
    }
    let Some(scan) = s.latest(t0 + sensor.delay + 1e-9) else {
        return Ok(None);
    };
    let frame = scan.frame.clone();
    if let Err(e) = r.update(&frame) {
        return Ok(Some(e.to_string()));
    }
    let ids: Vec<_> = r.locations().map(|(id, _)| id).collect();
    for id in ids {
        if let Some(f) = r.force(id).force()
            && !f.is_finite()
        {
            return Err(format!("location {id:?} reads {f}"));
        }
    }
    Ok(None)
}

pub fn hand(base: usize, text: &str) -> Result<Outcome, String> {
    let robot = [right_hand(), left_hand_arm()][base];
    let hand = match HandDescription::from_toml(&Source::new("fuzz/hand.toml", text), &robot.model)
    {
        Ok(h) => h,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    let mut kin = Kinematics::new(robot.model.clone());
    kin.update(&neutral(&robot.model))
        .map_err(|e| format!("kinematics: {e}"))?;
    for l in hand.locations() {
        finite(kin.point_position(&l.body_point()).coords.as_slice())
            .map_err(|e| format!("location {}: {e}", l.name))?;
        finite(l.normal.as_slice()).map_err(|e| format!("location {} normal: {e}", l.name))?;
    }
    let config = SensorConfig::default();
    Ok(
        match press_and_read(&hand, &config, ReadoutConfig::default())? {
            Some(e) => Outcome::RunError(e),
            None => Outcome::Ran,
        },
    )
}

pub fn touch(text: &str) -> Result<Outcome, String> {
    let c = match TouchConfig::from_toml(&Source::new("fuzz/touch.toml", text)) {
        Ok(c) => c,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    Ok(
        match press_and_read(&right_hand().hand, &c.sensor, c.readout)? {
            Some(e) => Outcome::RunError(e),
            None => Outcome::Ran,
        },
    )
}

pub fn hardware(text: &str) -> Result<Outcome, String> {
    let path = Path::new("fuzz/hardware.toml");
    let hw = match HardwareConfig::from_source(&Source::new("fuzz/hardware.toml", text), path) {
        Ok(h) => h,
        Err(e) => return Ok(Outcome::Rejected(e.to_string())),
    };
    let limits = hw.robot.model.dof_limits();
    for s in &hw.servos {
        let l = &limits[s.dof];
        for q in [l.clamp(-1e9), 0.0, l.clamp(1e9)] {
            let raw = s.goal_for(q);
            let back = s.joint_position(raw);
            let v = s.joint_velocity(100);
            finite(&[back, v]).map_err(|e| format!("servo {}: {e}", s.id))?;
        }
    }
    on_emulated_bus(hw)
}

/// Cycles of [`on_emulated_bus`]: enough for the read, goal and watchdog
/// paths, few enough that a CI case stays near 50 ms.
const BUS_CYCLES: usize = 3;

/// Opens the plant of an accepted hardware file on an emulated bus of its
/// servos (a pseudo-terminal served in a thread) and runs a few cycles:
/// every DOF read, a goal a little off the present pose sent. What the
/// plant reads must be finite; the bus may stop the run with a clear error
/// (a watchdog trip), never a panic.
#[cfg(unix)]
fn on_emulated_bus(mut hw: HardwareConfig) -> Result<Outcome, String> {
    use saen_dynamixel::DynamixelPlant;
    use saen_dynamixel::emulator::{Emulator, Faults, LinkedPty};
    use saen_task::plant::Plant;
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, Ordering};

    // The exit hold is a wait, not a path to fuzz; a skin would bind a UDP port.
    hw.exit.hold = std::time::Duration::ZERO;
    hw.skin = None;
    // A reply deadline judges the machine's load, not the file (the load
    // checks its range): at least the 50 ms a loaded CI machine needs.
    hw.watchdog.reply_timeout = hw
        .watchdog
        .reply_timeout
        .max(std::time::Duration::from_millis(50));
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let link = dir.path().join("bus");
    let mut emulator = Emulator::new(&hw, Faults::default()).map_err(|e| e.to_string())?;
    let mut pty = LinkedPty::open(&link).map_err(|e| e.to_string())?;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let server = std::thread::spawn(move || {
        let served = emulator.serve_on(&mut pty, &|| flag.load(Ordering::SeqCst));
        served.map(|_| ()).map_err(|e| e.to_string())
    });
    let run = || -> Result<Option<String>, String> {
        let mut plant = match DynamixelPlant::open(hw.clone(), Some(&link)) {
            Ok(p) => p,
            Err(e) => return Ok(Some(e.to_string())),
        };
        let n = hw.servos.len();
        let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
        for cycle in 0..BUS_CYCLES {
            if let Err(e) = plant.read(&mut q, &mut qd) {
                return Ok(Some(e.to_string()));
            }
            finite(&q).map_err(|e| format!("cycle {cycle}: q {e}"))?;
            finite(&qd).map_err(|e| format!("cycle {cycle}: qdot {e}"))?;
            if cycle == 0 {
                starts_where_the_servos_are(&hw, &q)?;
            }
            let goal: Vec<f64> = q.iter().map(|x| x + 0.001).collect();
            if let Err(e) = plant.command(&goal).and_then(|()| plant.advance(0.005)) {
                return Ok(Some(e.to_string()));
            }
        }
        let _ = plant.close();
        Ok(None)
    };
    let result = run();
    stop.store(true, Ordering::SeqCst);
    let served = server
        .join()
        .map_err(|_| "the emulator panicked".to_string())?;
    served.map_err(|e| format!("emulator: {e}"))?;
    Ok(match result? {
        Some(e) => Outcome::RunError(e),
        None => Outcome::Ran,
    })
}

/// The emulator puts every servo at the raw position of its DOF's neutral
/// posture through the file's conversion; the plant's first read must give
/// that posture back through the inverse (within two raw steps).
#[cfg(unix)]
fn starts_where_the_servos_are(hw: &HardwareConfig, q: &[f64]) -> Result<(), String> {
    let q0 = hw.robot.model.neutral_dofs();
    let limits = hw.robot.model.dof_limits();
    for s in &hw.servos {
        let expected = limits[s.dof].clamp(q0[s.dof]);
        let step = 2.0 * std::f64::consts::TAU / 4096.0 / s.gear_ratio.abs();
        if (q[s.dof] - expected).abs() > step {
            return Err(format!(
                "servo {} (DOF {}): reads {} at the start, its neutral posture is {expected}",
                s.id, s.dof_name, q[s.dof]
            ));
        }
    }
    Ok(())
}

#[cfg(not(unix))]
fn on_emulated_bus(_hw: HardwareConfig) -> Result<Outcome, String> {
    Ok(Outcome::Ran)
}
