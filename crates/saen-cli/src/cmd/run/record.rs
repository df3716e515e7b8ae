//! Writing the run record while `saen run` goes, to the file and/or the live stream.

use std::net::SocketAddr;
use std::path::Path;

use miette::{Result, miette};
use saen_live::{Live, LiveConfig};
use saen_record::{
    BodyPose, Cycle, ObjectJoint, PointKind, PointShare, RecordConfig, RecordSummary, RunInfo,
    RunRecorder, TransitionEvent,
};
use saen_sim::{Scenario, SimPlant};
use saen_task::runner::Runner;
use saen_task::{PointReference, Task};

use super::metrics::Watched;
use super::scan::Seen;

pub struct Recording {
    rec: RunRecorder,
    objects_every: u64,
    last_scan: Option<u64>,
}

/// Starts the live server (`--live`) and says where on stderr.
pub fn start_live(addr: SocketAddr, task: &Task) -> Result<Live> {
    let live = Live::start(addr, Some(&task.robot), &LiveConfig::default())
        .map_err(|e| miette!("--live: {e}"))?;
    eprintln!(
        "live: ws://{} (Foxglove: open connection, Foxglove WebSocket)",
        live.addr()
    );
    Ok(live)
}

fn err(e: impl std::fmt::Display) -> miette::Report {
    miette!("run record: {e}")
}

impl Recording {
    /// A record in the file at `path`, the live stream `live`, or both (at least one).
    pub fn create(
        path: Option<&Path>,
        live: Option<&Live>,
        task: &Task,
        scenario: &Scenario,
        plant: &SimPlant,
    ) -> Result<Self> {
        let mut info = RunInfo::from_task(task);
        info.base_in_world = plant.sim().base_pose();
        info.scenario = Some(scenario.name.clone());
        let config = RecordConfig::default();
        let objects_every = u64::from(config.transforms_every.max(1));
        let rec = match (path, live) {
            (Some(p), None) => RunRecorder::create(p, &info, config),
            (Some(p), Some(l)) => {
                RunRecorder::create(p, &info, config).map(|r| r.with_tap(Box::new(l.tap())))
            }
            (None, Some(l)) => RunRecorder::stream(&info, config, Box::new(l.tap())),
            (None, None) => return Err(miette!("nothing to record to")),
        }
        .map_err(err)?;
        Ok(Self {
            rec,
            objects_every,
            last_scan: None,
        })
    }

    /// Records the scan the runner read on `/saen/skin` when it is a new one.
    pub fn skin(&mut self, t: f64, seen: &Seen) -> Result<()> {
        let Some(seq) = seen.seq else {
            return Ok(());
        };
        if self.last_scan == Some(seq) {
            return Ok(());
        }
        self.last_scan = Some(seq);
        self.rec
            .skin(t, seq, seen.stamp, &seen.pressure)
            .map_err(err)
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
        Ok(())
    }

    pub fn metric(&mut self, t: f64, name: &str, value: f64) -> Result<()> {
        self.rec.metric(t, name, value).map_err(err)
    }

    pub fn finish(self) -> Result<RecordSummary> {
        self.rec.finish().map_err(err)
    }
}
