//! Writing the run record while `saen run` goes.

use std::path::Path;

use miette::{Result, miette};
use saen_record::{
    BodyPose, ContactSample, Cycle, ObjectJoint, OperatorEvent, PointKind, PointShare,
    RecordConfig, RecordSummary, RunInfo, RunRecorder, TransitionEvent,
};
use saen_sim::{Scenario, SimPlant};
use saen_task::runner::Runner;
use saen_task::{PointReference, Task};

use super::metrics::Watched;

pub struct Recording {
    rec: RunRecorder,
    objects_every: u64,
    operator_written: usize,
}

fn err(e: impl std::fmt::Display) -> miette::Report {
    miette!("run record: {e}")
}

impl Recording {
    pub fn create(path: &Path, task: &Task, scenario: &Scenario, plant: &SimPlant) -> Result<Self> {
        let mut info = RunInfo::from_task(task);
        info.base_in_world = plant.sim().base_pose();
        info.scenario = Some(scenario.name.clone());
        let config = RecordConfig::default();
        let objects_every = u64::from(config.transforms_every.max(1));
        let rec = RunRecorder::create(path, &info, config).map_err(err)?;
        Ok(Self {
            rec,
            objects_every,
            operator_written: 0,
        })
    }

    /// Records the cycle just run: objects (decimated), joints, control,
    /// touch, and any new transitions.
    pub fn cycle(
        &mut self,
        runner: &Runner,
        plant: &SimPlant,
        watched: &Watched,
        written: &mut usize,
        k: u64,
    ) -> Result<()> {
        let task = runner.task();
        let t = runner.time();
        if k % self.objects_every == 1 || self.objects_every == 1 {
            let sim = plant.sim();
            let poses = sim.object_poses();
            let bodies: Vec<BodyPose<'_>> = poses
                .iter()
                .map(|(name, iso)| {
                    let q = nalgebra::UnitQuaternion::from_rotation_matrix(&iso.rotation);
                    let p = iso.translation.vector;
                    BodyPose {
                        name,
                        position: [p.x, p.y, p.z],
                        orientation: [q.w, q.i, q.j, q.k],
                    }
                })
                .collect();
            let joints = sim.object_joints();
            let joints: Vec<ObjectJoint<'_>> = joints
                .iter()
                .map(|j| ObjectJoint {
                    name: &j.name,
                    angle: j.angle,
                })
                .collect();
            self.rec.objects(t, &bodies, &joints).map_err(err)?;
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
        for tr in &runner.trace()[*written..] {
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
        *written = runner.trace().len();
        self.contacts_and_operator(t, plant)
    }

    /// `/saen/contacts` (every contact on the hand, base frame) and `/saen/operator`.
    fn contacts_and_operator(&mut self, t: f64, plant: &SimPlant) -> Result<()> {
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
        self.rec
            .contacts(t, contacts, plant.hand_contacts_dropped())
            .map_err(err)?;
        for done in &sim.operator_log()[self.operator_written..] {
            if let Some(step) = sim.operator_step(done.step) {
                let event = OperatorEvent {
                    t: done.t,
                    action: step.action.name(),
                    object: step.action.target(),
                };
                self.rec.operator(&event).map_err(err)?;
            }
        }
        self.operator_written = sim.operator_log().len();
        Ok(())
    }

    pub fn metric(&mut self, t: f64, name: &str, value: f64) -> Result<()> {
        self.rec.metric(t, name, value).map_err(err)
    }

    pub fn finish(self) -> Result<RecordSummary> {
        self.rec.finish().map_err(err)
    }
}
