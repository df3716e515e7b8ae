//! [`Recording`]: the Runner → run-record mapping, as an [`Observer`] of any plant.

use std::path::Path;

use saen_record::{
    Cycle, PointKind, PointShare, RecordConfig, RecordError, RecordSummary, RunInfo, RunRecorder,
    TransitionEvent,
};
use saen_task::PointReference;
use saen_task::runner::Runner;

use crate::{CycleView, Observer, ObserverError, SessionEnd, Watched};

const WHO: &str = "run record";

/// Writes each cycle (joints, control shares, watched forces) and each new transition to a
/// [`RunRecorder`]. Plant-specific channels (a simulator's bodies, a bus's timings) are added
/// by a caller through [`recorder_mut`](Self::recorder_mut) around
/// [`record_cycle`](Self::record_cycle). Location names are borrowed from the task and the
/// point and force lists reuse one buffer each across cycles (no per-cycle `Vec` or `String`
/// here; what the recorder's encoder does is its own business, and neither is measured with
/// an allocation counter yet).
pub struct Recording {
    rec: Option<RunRecorder>,
    watched: Watched,
    written: usize,
    points: Vec<PointShare<'static>>,
    forces: Vec<(&'static str, f64)>,
    summary: Option<RecordSummary>,
}

/// Reuses a vector's allocation for borrowed items of a shorter lifetime (std collects an
/// emptied `into_iter` in place, so no allocation happens).
fn recycle<'a, T: 'a, U: 'a>(mut v: Vec<T>) -> Vec<U> {
    v.clear();
    v.into_iter().filter_map(|_| None).collect()
}

impl Recording {
    /// Creates the record file at `path` for the runner's task.
    pub fn create(
        path: &Path,
        info: &RunInfo,
        config: RecordConfig,
        runner: &Runner,
    ) -> Result<Self, RecordError> {
        let rec = RunRecorder::create(path, info, config)?;
        Ok(Self::new(rec, runner))
    }

    /// Records to a recorder the caller opened: a file, a file with a
    /// [`MessageTap`](saen_record::MessageTap) (a live stream), or a stream alone
    /// ([`RunRecorder::stream`]).
    pub fn new(rec: RunRecorder, runner: &Runner) -> Self {
        Self {
            rec: Some(rec),
            watched: Watched::new(runner),
            written: 0,
            points: Vec::new(),
            forces: Vec::new(),
            summary: None,
        }
    }

    /// The recorder, for plant-specific channels (`None` once finished).
    pub fn recorder_mut(&mut self) -> Option<&mut RunRecorder> {
        self.rec.as_mut()
    }

    /// The summary, once [`Observer::finish`] has run.
    pub fn summary(&self) -> Option<&RecordSummary> {
        self.summary.as_ref()
    }

    /// Records the cycle just run: joints, control, touch, and any new transitions.
    pub fn record_cycle(&mut self, runner: &Runner) -> Result<(), RecordError> {
        let Some(rec) = self.rec.as_mut() else {
            return Ok(());
        };
        let task = runner.task();
        let t = runner.time();
        let state = task.state(runner.current());
        let report = runner.report();
        let mut points: Vec<PointShare<'_>> = recycle(std::mem::take(&mut self.points));
        points.extend(
            state
                .action
                .points
                .iter()
                .zip(runner.report_points())
                .zip(&report.error.points)
                .map(|((p, ix), e)| PointShare {
                    at: &task.locations.get(*ix).name,
                    kind: match p.reference {
                        PointReference::Position { .. } => PointKind::Position,
                        PointReference::Velocity { .. } => PointKind::Velocity,
                        PointReference::Force { .. } => PointKind::Force,
                    },
                    share: e.share,
                }),
        );
        let mut forces: Vec<(&str, f64)> = recycle(std::mem::take(&mut self.forces));
        forces.extend(
            self.watched
                .names
                .iter()
                .enumerate()
                .map(|(k, n)| (n.as_str(), self.watched.force(runner, k))),
        );
        let result = rec.cycle(&Cycle {
            t,
            q: runner.q(),
            qd: runner.qdot(),
            state: &state.name,
            e: report.error.total,
            rank: report.rank,
            points: &points,
            forces: &forces,
        });
        self.points = recycle(points);
        self.forces = recycle(forces);
        result?;
        for tr in &runner.trace()[self.written..] {
            let from = tr.from.map_or("", |s| task.state(s).name.as_str());
            rec.transition(&TransitionEvent {
                t: tr.t,
                from,
                to: &task.state(tr.to).name,
                event: &tr.event,
                value: tr.value,
            })?;
        }
        self.written = runner.trace().len();
        Ok(())
    }

    /// Writes the summary and footer (once).
    pub fn finalize(&mut self) -> Result<(), RecordError> {
        if let Some(rec) = self.rec.take() {
            self.summary = Some(rec.finish()?);
        }
        Ok(())
    }
}

impl<P: ?Sized> Observer<P> for Recording {
    fn cycle(&mut self, c: &CycleView<'_, P>) -> Result<(), ObserverError> {
        self.record_cycle(c.runner)
            .map_err(|e| ObserverError::new(WHO, e))
    }

    fn finish(&mut self, _end: &SessionEnd) -> Result<(), ObserverError> {
        self.finalize().map_err(|e| ObserverError::new(WHO, e))
    }
}
