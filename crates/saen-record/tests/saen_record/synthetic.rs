//! A synthetic scissors-like run on the 22-DOF left hand and arm: six States looping
//! hold → close → open → move, watched forces that ramp up to their thresholds, a pair of
//! scissors blades turning about a pivot. Also used by `examples/synthetic_run.rs`.

#![allow(dead_code)]

use saen_model::{Geometry, Robot, Shape};
use saen_record::{
    BodyPose, Cycle, ForceWatch, ObjectJoint, ObjectShape, PointKind, PointShare, RecordConfig,
    RunInfo, RunRecorder, TransitionEvent,
};

pub const PERIOD: f64 = 0.005;

/// (State, duration s, event label, watched location, threshold N).
pub const STATES: [(&str, f64, &str, f64); 6] = [
    ("setup", 0.25, "", 0.0),
    ("wait", 0.2, "little.tip", 1.0),
    ("hold", 0.2, "index.distal.radial", 0.5),
    ("close", 0.3, "index.distal.front", 2.0),
    ("open", 0.3, "index.distal.back", 1.0),
    ("move", 0.2, "", 0.0),
];

pub fn watches() -> Vec<ForceWatch> {
    let next = |i: usize| {
        if i + 1 < STATES.len() {
            STATES[i + 1].0
        } else {
            "hold"
        }
    };
    let mut out: Vec<ForceWatch> = STATES
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.2.is_empty())
        .map(|(i, s)| ForceWatch {
            state: s.0.to_string(),
            location: s.2.to_string(),
            threshold: s.3,
            kind: "ReachedToForce".to_string(),
            to: next(i).to_string(),
        })
        .collect();
    out.push(ForceWatch {
        state: "close".to_string(),
        location: "thumb.distal.front".to_string(),
        threshold: 2.0,
        kind: "ReachedToForce".to_string(),
        to: "open".to_string(),
    });
    out
}

pub const WATCHED: [&str; 5] = [
    "little.tip",
    "index.distal.radial",
    "index.distal.front",
    "thumb.distal.front",
    "index.distal.back",
];

/// Target posture of a State (DOF order of left-hand-arm), from the neutral one.
fn posture(robot: &Robot, state: &str) -> Vec<f64> {
    let mut q = robot.model.neutral_dofs();
    let names: Vec<String> = robot.model.dof_names().map(str::to_string).collect();
    let mut set = |name: &str, v: f64| {
        if let Some(i) = names.iter().position(|n| n == name) {
            q[i] = v;
        }
    };
    set("arm_l", 0.2);
    set("arm_u", -0.3);
    set("arm_b", 0.3);
    let (thumb, index, middle, rest) = match state {
        "setup" => (0.2, 0.1, 0.1, 0.2),
        "wait" => (0.6, 0.3, 0.3, 0.9),
        "hold" => (0.9, 0.5, 0.5, 1.2),
        "close" => (1.1, 1.1, 1.0, 1.2),
        "open" => (0.9, 0.35, 0.35, 1.2),
        _ => (0.9, 0.5, 0.5, 1.2),
    };
    set("thumb_opp", thumb);
    set("thumb_mcp", 0.5 * thumb);
    set("thumb_ip", 0.4 * thumb);
    set("index_mcp", index);
    set("index_pip", 0.8 * index);
    set(
        "index_abd",
        if state == "hold" || state == "close" {
            -0.2
        } else {
            0.0
        },
    );
    set("middle_mcp", middle);
    set("middle_pip", 0.8 * middle);
    set(
        "middle_abd",
        if state == "hold" || state == "close" {
            0.2
        } else {
            0.0
        },
    );
    for f in ["ring", "little"] {
        set(&format!("{f}_mcp"), rest);
        set(&format!("{f}_pip"), 0.9 * rest);
    }
    if state == "move" {
        set("arm_l", 0.3);
    }
    q
}

/// The State sequence over time: setup, wait, then hold/close/open/move looping.
pub fn schedule(until: f64) -> Vec<(usize, f64)> {
    let mut out = vec![(0, 0.0)];
    let mut t = STATES[0].1;
    let mut i = 1;
    while t < until {
        out.push((i, t));
        t += STATES[i].1;
        i = if i + 1 < STATES.len() { i + 1 } else { 2 };
    }
    out
}

pub fn objects() -> Vec<ObjectShape> {
    let blade = |name: &str| ObjectShape {
        body: format!("scissors/{name}"),
        shapes: vec![
            Geometry {
                origin: nalgebra::IsometryMatrix3::translation(0.05, 0.0, 0.0),
                shape: Shape::Box {
                    size: nalgebra::Vector3::new(0.1, 0.012, 0.003),
                },
            },
            Geometry {
                origin: nalgebra::IsometryMatrix3::translation(-0.04, 0.0, 0.0),
                shape: Shape::Cylinder {
                    radius: 0.012,
                    length: 0.006,
                },
            },
        ],
    };
    vec![blade("blade_upper"), blade("blade_lower")]
}

pub struct Synthetic {
    pub robot: Robot,
    pub info: RunInfo,
    pub cycles: usize,
}

impl Synthetic {
    pub fn new(cycles: usize) -> Self {
        let robot = Robot::load("left-hand-arm").expect("shipped robot");
        let mut info = RunInfo::new("synthetic-scissors", &robot);
        info.period = PERIOD;
        info.states = STATES.iter().map(|s| s.0.to_string()).collect();
        info.watches = watches();
        info.objects = objects();
        info.base_in_world = nalgebra::IsometryMatrix3::translation(0.0, 0.0, 0.1);
        info.scenario = Some("synthetic".to_string());
        Self {
            robot,
            info,
            cycles,
        }
    }

    /// The joint positions at cycle `k` (DOF order).
    pub fn q(&self, k: usize) -> Vec<f64> {
        let t = k as f64 * PERIOD;
        let sched = schedule(t + 1.0);
        let cur = sched.iter().rposition(|(_, t0)| *t0 <= t).unwrap_or(0);
        let (si, t0) = sched[cur];
        let from = if cur == 0 {
            self.robot.model.neutral_dofs()
        } else {
            posture(&self.robot, STATES[sched[cur - 1].0].0)
        };
        let to = posture(&self.robot, STATES[si].0);
        let s = ((t - t0) / STATES[si].1).clamp(0.0, 1.0);
        let s = s * s * (3.0 - 2.0 * s);
        from.iter().zip(&to).map(|(a, b)| a + (b - a) * s).collect()
    }

    /// Writes the run; `finish` false drops the recorder instead.
    pub fn write(&self, path: &std::path::Path, config: RecordConfig, finish: bool) {
        let mut rec = RunRecorder::create(path, &self.info, config).expect("create");
        self.drive(&mut rec, self.cycles);
        if finish {
            rec.finish().expect("finish");
        }
    }

    /// Runs `cycles` cycles into `rec`.
    pub fn drive(&self, rec: &mut RunRecorder, cycles: usize) {
        let sched = schedule(cycles as f64 * PERIOD + 1.0);
        let mut current = usize::MAX;
        let mut prev_q = self.q(0);
        rec.transition(&TransitionEvent {
            t: 0.0,
            from: "",
            to: STATES[0].0,
            event: "start",
            value: 0.0,
        })
        .expect("start");
        for k in 0..cycles {
            let t = k as f64 * PERIOD;
            let cur = sched
                .iter()
                .rposition(|(_, t0)| *t0 <= t + 1e-12)
                .unwrap_or(0);
            let (si, t0) = sched[cur];
            if current != usize::MAX && cur != current {
                let (prev, _) = sched[current];
                let (label, value) = if STATES[prev].2.is_empty() {
                    (
                        format!("TimeUp({} s)", STATES[prev].1),
                        t - sched[current].1,
                    )
                } else {
                    (
                        format!("ReachedToForce({} ≥ {} N)", STATES[prev].2, STATES[prev].3),
                        STATES[prev].3 * 1.02,
                    )
                };
                rec.transition(&TransitionEvent {
                    t,
                    from: STATES[prev].0,
                    to: STATES[si].0,
                    event: &label,
                    value,
                })
                .expect("transition");
            }
            current = cur;
            let q = self.q(k);
            let qd: Vec<f64> = q
                .iter()
                .zip(&prev_q)
                .map(|(a, b)| (a - b) / PERIOD)
                .collect();
            prev_q = q.clone();
            let progress = ((t - t0) / STATES[si].1).clamp(0.0, 1.0);
            let forces: Vec<(&str, f64)> = WATCHED
                .iter()
                .map(|loc| {
                    let watched_here = STATES[si].2 == *loc
                        || (STATES[si].0 == "close" && *loc == "thumb.distal.front");
                    let thr = if *loc == "thumb.distal.front" {
                        2.0
                    } else {
                        STATES.iter().find(|s| s.2 == *loc).map_or(1.0, |s| s.3)
                    };
                    let f = if watched_here {
                        thr * 1.02
                            * progress.powi(2)
                            * if *loc == "thumb.distal.front" {
                                0.7
                            } else {
                                1.0
                            }
                    } else {
                        0.05 * thr * (1.0 + (t * 7.0 + loc.len() as f64).sin())
                    };
                    (*loc, f)
                })
                .collect();
            let mut forces = forces;
            let mut q_in = q.clone();
            let mut e = 1e-4 * (1.0 + 30.0 * progress * (1.0 - progress)) * (si as f64 + 1.0);
            if k == 37 {
                // a dead sensor, a conflicting Action, a broken encoder: all must be recorded safely
                forces[0].1 = f64::NAN;
                e = f64::INFINITY;
                q_in[3] = f64::NAN;
            }
            let points = [
                PointShare {
                    at: "index.tip",
                    kind: PointKind::Position,
                    share: 0.6,
                },
                PointShare {
                    at: "thumb.tip",
                    kind: if STATES[si].0 == "close" {
                        PointKind::Velocity
                    } else {
                        PointKind::Force
                    },
                    share: 0.4,
                },
            ];
            let angle = 0.05 + 0.4 * (t * 3.0).sin().abs();
            let half = 0.5 * angle;
            let blade = |name: &'static str, sign: f64| BodyPose {
                name,
                position: [0.62, 0.0, 0.72],
                orientation: [
                    (half * sign * 0.5).cos(),
                    0.0,
                    0.0,
                    (half * sign * 0.5).sin(),
                ],
            };
            rec.objects(
                t,
                &[
                    blade("scissors/blade_upper", 1.0),
                    blade("scissors/blade_lower", -1.0),
                ],
                &[ObjectJoint {
                    name: "scissors/pivot",
                    angle,
                }],
            )
            .expect("objects");
            rec.cycle(&Cycle {
                t,
                q: &q_in,
                qd: &qd,
                state: STATES[si].0,
                e,
                rank: 18,
                points: &points,
                forces: &forces,
            })
            .expect("cycle");
            if k % 4 == 0 {
                // a touch scan every 20 ms: one taxel pressed, walking over the skin
                let mut pressure = vec![0.0; self.robot.hand.taxels.len()];
                if let Some(p) = pressure.get_mut(k / 4 % self.robot.hand.taxels.len().max(1)) {
                    *p = 1500.0;
                }
                rec.skin(t, (k / 4) as u64, t, &pressure).expect("skin");
            }
            if k % 100 == 99 {
                rec.metric(t, "cut_length_m", 0.001 * k as f64)
                    .expect("metric");
            }
        }
    }
}
