//! Writing a run record (MCAP) while `saen.run` goes: the same channels as
//! `saen run --record` writes.

use std::path::Path;

use saen_record::{
    BodyPose, Cycle, ObjectJoint, PointKind, PointShare, RecordConfig, RecordSummary, RunInfo,
    RunRecorder, TransitionEvent,
};
use saen_sim::{Scenario, SimPlant};
use saen_task::runner::Runner;
use saen_task::{PointReference, Task};

use crate::run::Watched;

/// A record being written, and how far the transition trace is in it.
pub struct Recording {
    rec: RunRecorder,
    objects_every: u64,
    written: usize,
}

fn err(e: impl std::fmt::Display) -> String {
    format!("run record: {e}")
}

impl Recording {
    pub fn create(
        path: &Path,
        task: &Task,
        scenario: &Scenario,
        plant: &SimPlant,
    ) -> Result<Self, String> {
        let mut info = RunInfo::from_task(task);
        info.base_in_world = plant.sim().base_pose();
        info.scenario = Some(scenario.name.clone());
        let config = RecordConfig::default();
        let objects_every = u64::from(config.transforms_every.max(1));
        let rec = RunRecorder::create(path, &info, config).map_err(err)?;
        Ok(Self {
            rec,
            objects_every,
            written: 0,
        })
    }

    fn objects(&mut self, t: f64, plant: &SimPlant) -> Result<(), String> {
        let sim = plant.sim();
        let poses = sim.object_poses();
        let bodies: Vec<BodyPose<'_>> = poses
            .iter()
            .map(|(name, iso)| BodyPose::from_isometry(name, iso))
            .collect();
        let joints = sim.object_joints();
        let joints: Vec<ObjectJoint<'_>> = joints
            .iter()
            .map(|j| ObjectJoint {
                name: &j.name,
                angle: j.angle,
            })
            .collect();
        self.rec.objects(t, &bodies, &joints).map_err(err)
    }

    /// Records cycle `k` (1-based): objects (decimated), joints, control,
    /// touch, and any new transitions.
    pub fn cycle(
        &mut self,
        runner: &Runner,
        plant: &SimPlant,
        watched: &Watched,
        k: u64,
    ) -> Result<(), String> {
        let task = runner.task();
        let t = runner.time();
        if self.objects_every == 1 || k % self.objects_every == 1 {
            self.objects(t, plant)?;
        }
        let state = task.state(runner.current());
        let report = runner.report();
        let names: Vec<String> = runner
            .report_points()
            .iter()
            .map(|ix| task.location_name(*ix))
            .collect();
        let points: Vec<PointShare<'_>> = state
            .action
            .points
            .iter()
            .zip(&names)
            .zip(&report.error.points)
            .map(|((p, at), e)| PointShare {
                at,
                kind: match p.reference {
                    PointReference::Position { .. } => PointKind::Position,
                    PointReference::Velocity { .. } => PointKind::Velocity,
                    PointReference::Force { .. } => PointKind::Force,
                },
                share: e.share,
            })
            .collect();
        let forces: Vec<(&str, f64)> = watched
            .names
            .iter()
            .enumerate()
            .map(|(k, n)| (n.as_str(), watched.force(runner, k)))
            .collect();
        self.rec
            .cycle(&Cycle {
                t,
                q: runner.q(),
                qd: runner.qdot(),
                state: &state.name,
                e: report.error.total,
                rank: report.rank,
                points: &points,
                forces: &forces,
            })
            .map_err(err)?;
        for tr in &runner.trace()[self.written..] {
            let from = tr.from.map_or("", |s| task.state(s).name.as_str());
            self.rec
                .transition(&TransitionEvent {
                    t: tr.t,
                    from,
                    to: &task.state(tr.to).name,
                    event: &tr.event,
                    value: tr.value,
                })
                .map_err(err)?;
        }
        self.written = runner.trace().len();
        Ok(())
    }

    pub fn metric(&mut self, t: f64, name: &str, value: f64) -> Result<(), String> {
        self.rec.metric(t, name, value).map_err(err)
    }

    pub fn finish(self) -> Result<RecordSummary, String> {
        self.rec.finish().map_err(err)
    }
}
