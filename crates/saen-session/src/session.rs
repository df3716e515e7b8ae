//! The cycle loop: [`run_session`].

use std::time::{Duration, Instant};

use saen_task::plant::Plant;
use saen_task::runner::{CycleOutcome, RunEnd, Runner};

use crate::{CycleView, Observer, ObserverError, StopFlag};

/// How the loop relates plant time to wall-clock time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Pacing {
    /// No waiting: a simulator runs as fast as it can; hardware paces itself in
    /// [`Plant::advance`].
    #[default]
    AsFastAsPossible,
    /// Sleep so that plant time does not run ahead of wall-clock time (a simulator shown live).
    RealTime,
}

/// When and how a session runs.
#[derive(Debug, Clone)]
pub struct SessionOptions {
    /// Stop once plant time reaches this (s, plant time since the runner started).
    pub until: f64,
    /// Pacing.
    pub pacing: Pacing,
    /// Checked before each cycle; raised → the session ends as [`RunEnd::Interrupted`].
    pub stop: StopFlag,
}

impl Default for SessionOptions {
    fn default() -> Self {
        Self {
            until: 40.0,
            pacing: Pacing::AsFastAsPossible,
            stop: StopFlag::new(),
        }
    }
}

/// A session could not run, or an observer failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SessionError {
    /// The options make no sense.
    #[error("bad session options: {reason}")]
    Options {
        /// Why.
        reason: String,
    },
    /// An observer failed; the session stopped there.
    #[error(transparent)]
    Observer(#[from] ObserverError),
}

/// How a session ended.
#[derive(Debug, Clone)]
pub struct SessionEnd {
    /// Time limit, terminal State or interruption.
    pub end: RunEnd,
    /// The runner's or plant's error that stopped it, if one did (then `end` is the time limit
    /// and the exit should be non-zero).
    pub failure: Option<String>,
    /// Plant time at the end (s).
    pub plant_time: f64,
    /// Wall-clock duration of the loop (s).
    pub wall_s: f64,
    /// CPU time the loop's thread used (s), where the platform reports it:
    /// the run's own cost, whatever else the machine was doing.
    pub cpu_s: Option<f64>,
    /// Cycles run.
    pub cycles: u64,
}

impl SessionEnd {
    /// Whether the run failed (a plant or runner error).
    pub fn failed(&self) -> bool {
        self.failure.is_some()
    }
}

/// Runs `runner` on `plant` until a stop condition, calling every observer after each cycle
/// and [`Observer::finish`] on all of them at the end (in order; the first finish error is
/// returned after all have been called).
pub fn run_session<P: Plant>(
    runner: &mut Runner,
    plant: &mut P,
    options: &SessionOptions,
    observers: &mut [&mut dyn Observer<P>],
) -> Result<SessionEnd, SessionError> {
    if !(options.until.is_finite() && options.until > 0.0) {
        return Err(SessionError::Options {
            reason: format!(
                "the time limit must be a positive number of seconds, found {}",
                options.until
            ),
        });
    }
    let wall = Instant::now();
    let cpu = crate::cpu::thread_cpu_s();
    let mut end = RunEnd::TimeLimit;
    let mut failure = None;
    let mut k: u64 = 0;
    let mut observer_error = None;
    loop {
        if options.stop.is_raised() {
            end = RunEnd::Interrupted;
            break;
        }
        if runner.time() >= options.until - 1e-9 {
            break;
        }
        let started = Instant::now();
        let outcome = runner.step(plant);
        k += 1;
        let view = CycleView {
            runner,
            plant: &*plant,
            k,
            step: started.elapsed(),
        };
        if let Some(e) = observers.iter_mut().find_map(|o| o.cycle(&view).err()) {
            observer_error = Some(e);
            break;
        }
        match outcome {
            Ok(CycleOutcome::Finished) => {
                end = RunEnd::Terminal(runner.current());
                break;
            }
            Ok(CycleOutcome::Running) => {}
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
        if options.pacing == Pacing::RealTime {
            let ahead = plant.time() - wall.elapsed().as_secs_f64();
            if ahead > 0.0 {
                std::thread::sleep(Duration::from_secs_f64(ahead));
            }
        }
    }
    let session_end = SessionEnd {
        end,
        failure,
        plant_time: plant.time(),
        wall_s: wall.elapsed().as_secs_f64(),
        cpu_s: cpu.zip(crate::cpu::thread_cpu_s()).map(|(a, b)| b - a),
        cycles: k,
    };
    let mut first = observer_error;
    for o in observers.iter_mut() {
        if let Err(e) = o.finish(&session_end)
            && first.is_none()
        {
            first = Some(e);
        }
    }
    match first {
        Some(e) => Err(e.into()),
        None => Ok(session_end),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Recording;
    use saen_record::{Record, RecordConfig, RunInfo};
    use saen_task::plant::IdealPlant;
    use saen_task::runner::RunnerOptions;
    use saen_touch::SensorConfig;

    const TASK: &str = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../tasks/hardware/right-hand-first-move.toml"
    );

    fn setup() -> (Runner, IdealPlant) {
        let task = saen_task::file::load_task(std::path::Path::new(TASK))
            .unwrap()
            .task;
        let q0 = task.robot.model.neutral_dofs();
        let mut plant = IdealPlant::new(
            task.robot.model.clone(),
            &task.robot.hand,
            &q0,
            &SensorConfig::default(),
        )
        .unwrap();
        let runner = Runner::new(task, &mut plant, &RunnerOptions::default()).unwrap();
        (runner, plant)
    }

    /// Counts cycles and finishes; fails at cycle `fail_at` if set.
    #[derive(Default)]
    struct Counter {
        ks: Vec<u64>,
        finished: u32,
        fail_at: Option<u64>,
    }

    impl<P: ?Sized> Observer<P> for Counter {
        fn cycle(&mut self, c: &CycleView<'_, P>) -> Result<(), ObserverError> {
            self.ks.push(c.k);
            match self.fail_at {
                Some(k) if k == c.k => Err(ObserverError::new("counter", "full")),
                _ => Ok(()),
            }
        }

        fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
            self.finished += 1;
            Ok(())
        }
    }

    fn options(until: f64) -> SessionOptions {
        SessionOptions {
            until,
            ..SessionOptions::default()
        }
    }

    #[test]
    fn a_session_runs_to_the_terminal_state_and_observers_see_every_cycle() {
        let (mut runner, mut plant) = setup();
        let mut c = Counter::default();
        let end = run_session(&mut runner, &mut plant, &options(10.0), &mut [&mut c]).unwrap();
        assert!(matches!(end.end, RunEnd::Terminal(_)), "{:?}", end.end);
        assert!(end.failure.is_none());
        assert_eq!(c.ks, (1..=end.cycles).collect::<Vec<_>>());
        assert_eq!(c.finished, 1);
        assert!((end.plant_time - end.cycles as f64 * 0.005).abs() < 1e-9);
    }

    #[test]
    fn the_time_limit_and_the_stop_flag_end_a_session() {
        let (mut runner, mut plant) = setup();
        let end = run_session(&mut runner, &mut plant, &options(0.1), &mut []).unwrap();
        assert!(matches!(end.end, RunEnd::TimeLimit));
        // The runner's time is the start of its last cycle: 0 … 0.1 s is 21 cycles.
        assert_eq!(end.cycles, 21);
        let (mut runner, mut plant) = setup();
        let o = options(10.0);
        o.stop.raise();
        let mut c = Counter::default();
        let end = run_session(&mut runner, &mut plant, &o, &mut [&mut c]).unwrap();
        assert!(matches!(end.end, RunEnd::Interrupted));
        assert_eq!((end.cycles, c.finished), (0, 1));
    }

    #[test]
    fn a_failing_observer_stops_the_session_and_every_observer_finishes() {
        let (mut runner, mut plant) = setup();
        let mut a = Counter {
            fail_at: Some(3),
            ..Counter::default()
        };
        let mut b = Counter::default();
        let e = run_session(
            &mut runner,
            &mut plant,
            &options(10.0),
            &mut [&mut a, &mut b],
        )
        .unwrap_err();
        assert_eq!(e.to_string(), "counter: full");
        assert_eq!((a.finished, b.finished), (1, 1));
        assert_eq!(b.ks, [1, 2]);
    }

    #[test]
    fn bad_options_are_refused() {
        let (mut runner, mut plant) = setup();
        for until in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = run_session(&mut runner, &mut plant, &options(until), &mut []);
            assert!(matches!(e, Err(SessionError::Options { .. })));
        }
    }

    #[test]
    fn the_recording_observer_writes_a_record_that_reads_back() {
        let (mut runner, mut plant) = setup();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("s.mcap");
        let info = RunInfo::from_task(runner.task());
        let mut rec = Recording::create(&path, &info, RecordConfig::default(), &runner).unwrap();
        let end = run_session(&mut runner, &mut plant, &options(10.0), &mut [&mut rec]).unwrap();
        assert!(rec.summary().is_some());
        let back = Record::read(&path).unwrap();
        assert_eq!(back.control.len() as u64, end.cycles);
        let names: Vec<&str> = back.transitions.iter().map(|t| t.to.as_str()).collect();
        assert_eq!(names, ["down", "up", "done"]);
        // Two points in `down` and `up`, none in the terminal `done` (the last cycle).
        let (last, moving) = back.control.split_last().unwrap();
        assert!(moving.iter().all(|c| c.points.len() == 2));
        assert!(last.points.is_empty());
    }
}
