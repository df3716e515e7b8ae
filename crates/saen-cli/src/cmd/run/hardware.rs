//! `saen run --hardware FILE [--port PATH] [--rt-priority N] [--lock-memory]`: the task on a
//! Dynamixel servo hand (or an emulator's link). The session runs on its own thread (under
//! SCHED_FIFO and with locked memory when asked) and paces itself through the plant; the
//! record gets the per-cycle timings as metrics (`cycle.read_ms`, `cycle.control_ms`,
//! `cycle.write_ms`, `cycle.overruns`).

use std::process::ExitCode;

use miette::{Result, miette};
use saen_dynamixel::{DynamixelPlant, HardwareConfig, RealtimeOptions};
use saen_record::RunInfo;
use saen_session::{
    CycleView, Observer, ObserverError, Pacing, Progress, Recording, SessionEnd, run_session,
};
use saen_task::Task;
use saen_task::runner::{Runner, RunnerOptions};

use super::{finish, record_path, session_options};
use crate::args::RunArgs;

const WHO: &str = "run record";

/// The record plus the bus timings of every cycle.
struct HardwareObserver {
    recording: Option<Recording>,
}

impl Observer<DynamixelPlant> for HardwareObserver {
    fn cycle(&mut self, c: &CycleView<'_, DynamixelPlant>) -> Result<(), ObserverError> {
        let Some(rec) = self.recording.as_mut() else {
            return Ok(());
        };
        let err = |e| ObserverError::new(WHO, e);
        rec.record_cycle(c.runner).map_err(err)?;
        let timing = c.plant.timing();
        let control = c.step.as_secs_f64() - timing.read_s - timing.write_s - timing.wait_s;
        let t = c.runner.time();
        if let Some(r) = rec.recorder_mut() {
            r.metric(t, "cycle.read_ms", timing.read_s * 1e3)
                .map_err(err)?;
            r.metric(t, "cycle.control_ms", control.max(0.0) * 1e3)
                .map_err(err)?;
            r.metric(t, "cycle.write_ms", timing.write_s * 1e3)
                .map_err(err)?;
            r.metric(t, "cycle.overruns", timing.overruns as f64)
                .map_err(err)?;
        }
        Ok(())
    }

    fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
        match self.recording.as_mut() {
            Some(r) => r.finalize().map_err(|e| ObserverError::new(WHO, e)),
            None => Ok(()),
        }
    }
}

pub fn run(args: &RunArgs, task: Task) -> Result<ExitCode> {
    let Some(path) = &args.hardware else {
        return Err(miette!("--hardware is required here"));
    };
    let hw = HardwareConfig::load(path).map_err(|e| miette!("{e}"))?;
    if hw.robot.name() != task.robot.name() {
        return Err(miette!(
            "{} is for robot `{}`, the task is for `{}`",
            path.display(),
            hw.robot.name(),
            task.robot.name()
        ));
    }
    let record_path = record_path(args)?;
    let live = super::live::start(args.live, &task)?;
    let servos = hw.servos.len();
    let mut plant = DynamixelPlant::open(hw, args.port.as_deref()).map_err(|e| miette!("{e}"))?;
    eprintln!("saen: {servos} servos answered and hold their present pose; torque on");
    let info = RunInfo::from_task(&task);
    let mut runner = match Runner::new(task, &mut plant, &RunnerOptions::default()) {
        Ok(r) => r,
        Err(e) => {
            let how = plant.close();
            return Err(miette!("{e} (exit: {how})"));
        }
    };
    let recording = super::live::recording(record_path.as_deref(), live.as_ref(), &info, &runner)?;
    let mut observer = HardwareObserver { recording };
    let mut progress = Progress::new(&runner, args.until, args.quiet);
    let realtime = RealtimeOptions {
        fifo_priority: args.rt_priority,
        lock_memory: args.lock_memory,
    };
    let options = session_options(args, Pacing::AsFastAsPossible);
    // The cycle on its own thread, with the real-time settings applied to that thread only
    // (the progress line and the record are observers called from it).
    let result = std::thread::scope(|scope| {
        let cycle = std::thread::Builder::new()
            .name("saen-cycle".into())
            .spawn_scoped(scope, || {
                let set = realtime.apply().map_err(|e| e.to_string())?;
                if realtime != RealtimeOptions::default() {
                    eprintln!("saen: control thread: {set}");
                }
                let observers: &mut [&mut dyn Observer<DynamixelPlant>] =
                    &mut [&mut progress, &mut observer];
                run_session(&mut runner, &mut plant, &options, observers).map_err(|e| e.to_string())
            });
        match cycle {
            Ok(handle) => handle
                .join()
                .unwrap_or_else(|_| Err("the control thread panicked".to_string())),
            Err(e) => Err(format!("cannot start the control thread: {e}")),
        }
    });
    let how = plant.close();
    let end = result.map_err(|e| miette!("{e} (exit: {how})"))?;
    out!(
        "{}",
        saen_session::summary::text(&runner, &end, &[], "", "on the hand")
    );
    let timing = plant.timing();
    outln!("overruns: {} of {} cycles", timing.overruns, end.cycles);
    if let Some(s) = plant.skin_stats() {
        outln!(
            "skin: {} frames, {} malformed, {} of another size, {} out of order, {} bytes skipped",
            s.frames,
            s.malformed,
            s.wrong_size,
            s.out_of_order,
            s.skipped_bytes
        );
    }
    if let Some(trip) = plant.tripped() {
        eprintln!("error: safe hold: {trip}");
    }
    eprintln!("saen: exit: {how}");
    super::live::finish(live);
    let summary = observer
        .recording
        .as_ref()
        .and_then(Recording::summary)
        .filter(|_| record_path.is_some());
    finish(args, &end, summary, record_path.as_deref())
}
