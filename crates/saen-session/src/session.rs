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
