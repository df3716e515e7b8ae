//! Checks of what the runner would trip on (issue 15): magnitudes no robot
//! of this size could follow, and States that switch every cycle without
//! time passing. The limits are in docs/limits.md.

use saen_config::{Collector, Diagnostic};
use saen_model::Robot;

use super::events::EventKindIr;
use super::load::StateIr;
use crate::action::{PointReference, PositionGoal};
use crate::{StateId, Task};

/// How far past what the robot can do a reference may ask before it is an
/// error: a margin for estimates that are upper bounds already.
pub(crate) const MAGNITUDE_FACTOR: f64 = 10.0;

/// The robot's size and speed, as upper bounds from its joints.
struct Reach {
    /// Sum of the joint origins' offsets plus 0.1 m (the last link): no
    /// point of the robot is farther than this from the base (m).
    length: f64,
    /// Fastest linear speed of any point: `length` × the sum of rotational
    /// joint speed limits plus the prismatic ones (m/s).
    speed: f64,
    /// Sum of the rotational joint speed limits (rad/s).
    turn: f64,
}

fn reach(robot: &Robot) -> Reach {
    let m = &robot.model;
    let length: f64 = m
        .joints()
        .iter()
        .map(|j| j.origin.translation.vector.norm())
        .sum::<f64>()
        + 0.1;
    let (mut turn, mut slide) = (0.0, 0.0);
    for j in m.joints().iter().filter(|j| j.is_actuated()) {
        let v = j.limits.velocity.abs();
        if j.kind.is_rotational() {
            turn += v;
        } else {
            slide += v;
        }
    }
    Reach {
        length,
        speed: length * turn + slide,
        turn,
    }
}

fn too_big(diags: &Collector, span: &std::ops::Range<usize>, what: &str, value: f64, limit: f64) {
    if value.is_finite() && limit.is_finite() && value > limit {
        diags.push(
            Diagnostic::error(
                format!("{what} {value:.3e} is more than this robot can do (limit {limit:.3e}, docs/limits.md)"),
                Some(span.clone()),
            )
            .with_help(format!(
                "the limit is {MAGNITUDE_FACTOR}× the robot's reach or speed, estimated from its joints"
            )),
        );
    }
}

/// Reference magnitudes against the robot.
pub(crate) fn check_magnitudes(task: &Task, states: &[StateIr], diags: &Collector) {
    let r = reach(&task.robot);
    let (far, fast, spin) = (
        MAGNITUDE_FACTOR * r.length,
        MAGNITUDE_FACTOR * r.speed,
        MAGNITUDE_FACTOR * r.turn,
    );
    for (i, ir) in states.iter().enumerate() {
        let state = task.state(StateId(i));
        for (p, pir) in state.action.points.iter().zip(&ir.points) {
            let s = &pir.span;
            match &p.reference {
                PointReference::Position {
                    goal, end_velocity, ..
                } => {
                    let d = match goal {
                        PositionGoal::To(p) => p.coords.amax(),
                        PositionGoal::By(b) => b.amax(),
                    };
                    too_big(
                        diags,
                        s,
                        "position target (largest coordinate, m from the base)",
                        d,
                        far,
                    );
                    too_big(diags, s, "end_velocity (m/s)", end_velocity.amax(), fast);
                }
                PointReference::Velocity {
                    linear, angular, ..
                } => {
                    if let Some(v) = linear {
                        too_big(diags, s, "velocity (m/s)", v.amax(), fast);
                    }
                    if let Some(w) = angular {
                        too_big(diags, s, "angular velocity (rad/s)", w.amax(), spin);
                    }
                }
                PointReference::Force { .. } => {}
            }
        }
    }
}

/// The least time an event needs in its State before it can fire.
fn least_time(k: &EventKindIr) -> f64 {
    match k {
        EventKindIr::TimeUp { after } => *after,
        EventKindIr::Held { inner, duration } => duration.max(least_time(inner)),
        EventKindIr::All { of } => of.iter().map(least_time).fold(0.0, f64::max),
        _ => 0.0,
    }
}

/// Whether an event fires whatever the sensors say (only time matters).
fn unconditional(k: &EventKindIr) -> bool {
    match k {
        EventKindIr::TimeUp { .. } => true,
        EventKindIr::Held { inner, .. } => unconditional(inner),
        EventKindIr::All { of } => of.iter().all(unconditional),
        _ => false,
    }
}

/// Zero-time loops: a State whose own event can send it back to itself in
/// its first cycle restarts its Action from the actual state every cycle
/// (the references jump; seen blowing up the simulation), and a ring of
/// States joined by time-only events shorter than a period switches every
/// cycle forever.
pub(crate) fn check_zero_time_loops(task: &Task, states: &[StateIr], diags: &Collector) {
    let dt = task.settings.period;
    // A map, not a search per event: `saen check` stays linear in States.
    let by_name = super::index::StateIndex::new(states);
    let index = |name: &str| by_name.get(name);
    // Edges that fire in the first cycle and need nothing but time.
    let mut next: Vec<Option<usize>> = vec![None; states.len()];
    for (i, ir) in states.iter().enumerate() {
        for e in &ir.events {
            let Some(j) = index(&e.to) else { continue };
            let instant = least_time(&e.kind) < dt;
            if instant && j == i {
                diags.push(
                    Diagnostic::error(
                        format!(
                            "state `{}`: this event can send it back to itself in its first cycle, restarting its Action every cycle",
                            ir.name
                        ),
                        Some(e.span.clone()),
                    )
                    .with_help("give it a `for = <s>` or a TimeUp of at least one period, or another destination"),
                );
            } else if instant && unconditional(&e.kind) && next[i].is_none() {
                next[i] = Some(j);
            }
        }
    }
    // Each State keeps at most one such edge (the first listed wins when
    // several fire): a functional graph, whose rings one linear walk finds
    // (0: not seen, 1: on the current walk, 2: done).
    let mut mark = vec![0u8; states.len()];
    for start in 0..states.len() {
        let mut path = Vec::new();
        let mut at = start;
        while mark[at] == 0 {
            mark[at] = 1;
            path.push(at);
            match next[at] {
                Some(j) if j != at => at = j,
                _ => break,
            }
        }
        if mark[at] == 1 && next[at].is_some_and(|j| j != at) {
            let from = path.iter().position(|&x| x == at).unwrap_or(0);
            let mut ring: Vec<&str> = path[from..]
                .iter()
                .map(|&x| states[x].name.as_str())
                .collect();
            ring.push(states[at].name.as_str());
            diags.push(Diagnostic::error(
                format!(
                    "states {} switch every cycle forever: time-only events shorter than the period ({dt} s)",
                    ring.join(" → ")
                ),
                Some(states[at].name_span.clone()),
            ));
        }
        for x in path {
            mark[x] = 2;
        }
    }
}
