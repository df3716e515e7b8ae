//! An emulator on a pty in a thread, and a session of the first-move task on it.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;

use saen_dynamixel::emulator::{Emulator, EmulatorStats, Faults, LinkedPty};
use saen_dynamixel::{DynamixelPlant, HardwareConfig, Trip};
use saen_session::{SessionEnd, SessionOptions, run_session};
use saen_task::runner::{Runner, RunnerOptions};

pub const SLACK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/right-hand-slack.toml"
);
pub const TASK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../tasks/hardware/right-hand-first-move.toml"
);

pub fn hardware() -> HardwareConfig {
    HardwareConfig::load(Path::new(SLACK)).unwrap()
}

pub fn task() -> saen_task::Task {
    saen_task::file::load_task(Path::new(TASK)).unwrap().task
}

/// An emulated bus; stops (and removes its link) when stopped or dropped.
pub struct Bus {
    pub link: PathBuf,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<EmulatorStats>>,
    _dir: tempfile::TempDir,
}

impl Bus {
    pub fn start(faults: Faults) -> Self {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("bus");
        let mut emulator = Emulator::new(&hardware(), faults).unwrap();
        let mut pty = LinkedPty::open(&link).unwrap();
        let stop = Arc::new(AtomicBool::new(false));
        let flag = Arc::clone(&stop);
        let thread = std::thread::spawn(move || {
            let stats = emulator
                .serve_on(&mut pty, &|| flag.load(Ordering::SeqCst))
                .unwrap();
            drop(pty);
            stats
        });
        Self {
            link,
            stop,
            thread: Some(thread),
            _dir: dir,
        }
    }

    pub fn stop(mut self) -> EmulatorStats {
        self.stop.store(true, Ordering::SeqCst);
        self.thread.take().unwrap().join().unwrap()
    }
}

impl Drop for Bus {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// What a session on the emulated bus did.
pub struct Outcome {
    pub end: SessionEnd,
    pub trip: Option<Trip>,
    /// Goal sync writes before the exit hold (the start pose counts as one).
    pub goal_writes: u64,
    pub states: Vec<String>,
    pub stats: EmulatorStats,
}

/// Runs the first-move task on a bus with `faults` for at most `until` s.
pub fn session(faults: Faults, until: f64) -> Outcome {
    let bus = Bus::start(faults);
    let mut plant = DynamixelPlant::open(hardware(), Some(&bus.link)).unwrap();
    let mut runner = Runner::new(task(), &mut plant, &RunnerOptions::default()).unwrap();
    let options = SessionOptions {
        until,
        ..SessionOptions::default()
    };
    let end = run_session(&mut runner, &mut plant, &options, &mut []).unwrap();
    let goal_writes = plant.goal_writes();
    let trip = plant.tripped().cloned();
    plant.close();
    drop(plant);
    let task = runner.task();
    let states = runner
        .trace()
        .iter()
        .map(|t| task.state(t.to).name.clone())
        .collect();
    Outcome {
        end,
        trip,
        goal_writes,
        states,
        stats: bus.stop(),
    }
}
