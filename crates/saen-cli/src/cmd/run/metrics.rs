//! What `saen run` adds on the simulator: the scenario's task metrics (cut length …) and the
//! scenario bodies, in the record and the summary, and the scans the runner read on
//! `/saen/skin` — a session [`Observer`] of [`SimPlant`] (wrapped in a [`SeenScan`]).

use saen_record::{ContactSample, OperatorEvent, RecordConfig};
use saen_session::{CycleView, Observer, ObserverError, Plant, Recording, SessionEnd};
use saen_sim::sweep::{OutcomeJudge, Outcomes};
use saen_sim::{MetricChanges, Sim, SimPlant};

use super::scan::{Seen, SeenScan};

const WHO: &str = "run record";

/// The simulator's observer: per cycle, the scenario bodies (decimated) before the
/// [`Recording`]'s cycle, then the metrics that changed.
pub struct SimObserver {
    pub recording: Option<Recording>,
    /// The scenario's metrics, each recorded when it changes.
    pub metrics: MetricChanges,
    objects_every: u64,
    /// Operator steps already written to `/saen/operator`.
    operator_written: usize,
    /// Judges the scenario's `[[outcomes]]` from the metrics, every cycle.
    judge: OutcomeJudge,
    /// The verdicts, once the session has ended.
    pub outcomes: Option<Outcomes>,
    /// The last scan written to `/saen/skin`.
    last_scan: Option<u64>,
}

impl SimObserver {
    pub fn new(recording: Option<Recording>, judge: OutcomeJudge) -> Self {
        Self {
            recording,
            metrics: MetricChanges::default(),
            objects_every: u64::from(RecordConfig::default().transforms_every.max(1)),
            operator_written: 0,
            judge,
            outcomes: None,
            last_scan: None,
        }
    }

    /// `/saen/skin`: the scan the runner read this cycle, when it is a new one.
    fn skin(&mut self, t: f64, seen: &Seen) -> Result<(), saen_record::RecordError> {
        let Some(seq) = seen.seq.filter(|s| self.last_scan != Some(*s)) else {
            return Ok(());
        };
        let Some(rec) = self.recording.as_mut().and_then(Recording::recorder_mut) else {
            return Ok(());
        };
        self.last_scan = Some(seq);
        rec.skin(t, seq, seen.stamp, &seen.pressure)
    }

    /// `/saen/contacts` (every contact on the hand, base frame) and `/saen/operator`.
    fn contacts_and_operator(
        &mut self,
        t: f64,
        plant: &SimPlant,
    ) -> Result<(), saen_record::RecordError> {
        let Some(rec) = self.recording.as_mut().and_then(Recording::recorder_mut) else {
            return Ok(());
        };
        let sim = plant.sim();
        let (links, bodies) = (sim.robot().model.links(), sim.bodies());
        let contacts = || {
            plant.hand_contacts().iter().map(|c| ContactSample {
                link: links.get(c.link.index()).map_or("", |l| l.name.as_str()),
                point: c.point.coords.into(),
                normal: c.normal.into_inner().into(),
                force: c.force,
                sensed: c.sensed(),
                taxel: c.taxel,
                other: bodies.get(c.other.0).map_or("", |b| b.name.as_str()),
            })
        };
        rec.contacts(t, contacts, plant.hand_contacts_dropped())?;
        for done in &sim.operator_log()[self.operator_written..] {
            if let Some(step) = sim.operator_step(done.step) {
                let event = OperatorEvent {
                    t: done.t,
                    action: step.action.name(),
                    object: step.action.target(),
                };
                rec.operator(&event)?;
            }
        }
        self.operator_written = sim.operator_log().len();
        Ok(())
    }

    fn objects(&mut self, t: f64, sim: &Sim) -> Result<(), saen_record::RecordError> {
        let Some(rec) = self.recording.as_mut().and_then(Recording::recorder_mut) else {
            return Ok(());
        };
        let joints = sim.object_joints();
        rec.objects_at(
            t,
            &sim.object_poses(),
            joints.iter().map(|j| (j.name.as_str(), j.angle)),
        )
    }
}

impl Observer<SeenScan<SimPlant>> for SimObserver {
    fn cycle(&mut self, c: &CycleView<'_, SeenScan<SimPlant>>) -> Result<(), ObserverError> {
        let err = |e| ObserverError::new(WHO, e);
        let (plant, seen) = (&c.plant.plant, &c.plant.seen);
        let sim = plant.sim();
        if c.k % self.objects_every == 1 || self.objects_every == 1 {
            self.objects(c.runner.time(), sim).map_err(err)?;
        }
        if let Some(rec) = self.recording.as_mut() {
            rec.record_cycle(c.runner).map_err(err)?;
        }
        self.skin(c.runner.time(), seen).map_err(err)?;
        self.contacts_and_operator(c.runner.time(), plant)
            .map_err(err)?;
        self.judge.observe(plant.time(), &sim.metrics());
        let mut rec = self.recording.as_mut().and_then(Recording::recorder_mut);
        self.metrics
            .update(plant.time(), sim, |t, n, v| match rec.as_mut() {
                Some(r) => r.metric(t, n, v),
                None => Ok(()),
            })
            .map_err(err)
    }

    fn finish(&mut self, end: &SessionEnd) -> Result<(), ObserverError> {
        let outcomes = self.judge.finish();
        // The verdicts go on `/saen/metrics` before the record is finalized.
        if let Some(rec) = self.recording.as_mut().and_then(Recording::recorder_mut) {
            crate::cmd::sweep::record_outcomes(&outcomes, end.plant_time, |t, n, v| {
                rec.metric(t, n, v).map_err(|e| miette::miette!("{e}"))
            })
            .map_err(|e| ObserverError::new(WHO, e.to_string()))?;
        }
        self.outcomes = Some(outcomes);
        match self.recording.as_mut() {
            Some(r) => r.finalize().map_err(|e| ObserverError::new(WHO, e)),
            None => Ok(()),
        }
    }
}
