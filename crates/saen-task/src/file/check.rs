//! Checks of the State network beyond what reading finds: unreachable
//! States, States that would hang, gains unstable for the period, the same
//! location twice in one Action.

use saen_config::{Collector, Diagnostic};

use super::load::StateIr;
use crate::action::{Gain, PointReference};
use crate::{StateId, Task};

/// Largest `|1 − λ·dt|`-relevant factor of a gain: the largest |λ|·dt
/// over its eigenvalues (diagonal: entries).
fn loop_gain(g: &Gain, dt: f64, rows: std::ops::Range<usize>) -> f64 {
    match g {
        Gain::Diagonal(d) => d[rows].iter().fold(0.0f64, |m, k| m.max(k.abs())) * dt,
        Gain::Full(m) => {
            let mat = nalgebra::Matrix6::from_fn(|r, c| m[r][c]);
            let block = mat
                .view((rows.start, rows.start), (rows.len(), rows.len()))
                .into_owned();
            block
                .complex_eigenvalues()
                .iter()
                .fold(0.0f64, |m, l| m.max(l.norm()))
                * dt
        }
    }
}

fn judge(diags: &Collector, span: &std::ops::Range<usize>, what: &str, g: f64) {
    if g >= 2.0 {
        diags.push(
            Diagnostic::error(
                format!("{what}: gain × period = {g:.2} ≥ 2, the loop is unstable"),
                Some(span.clone()),
            )
            .with_help("lower the gain or the period (stable below 2, without overshoot below 1)"),
        );
    } else if g >= 1.0 {
        diags.push(Diagnostic::warning(
            format!("{what}: gain × period = {g:.2} ≥ 1, the loop overshoots each cycle"),
            Some(span.clone()),
        ));
    }
}

/// Task locations whose touch footprint (default readout settings) holds no
/// taxel: force events there can never fire.
fn bare_locations(task: &Task) -> Vec<bool> {
    let hand = &task.robot.hand;
    let n = task.locations.len();
    let Ok(mut readouts) =
        saen_touch::TouchReadouts::new(hand, saen_touch::ReadoutConfig::default())
    else {
        return vec![true; n];
    };
    task.locations
        .items()
        .iter()
        .map(|loc| {
            let id = readouts.location(&loc.name).or_else(|_| {
                let l = saen_model::Location {
                    name: loc.name.clone(),
                    link: loc.point.link,
                    point: loc.point.point,
                    normal: loc.normal,
                    generated: false,
                };
                readouts.add_location(&hand.taxels, &l)
            });
            id.map_or(true, |id| readouts.footprint(id).is_empty())
        })
        .collect()
}

/// Runs the network checks on a built task, reporting at the file's spans.
pub(crate) fn check_network(task: &Task, states: &[StateIr], diags: &Collector) {
    let bare = bare_locations(task);
    let reachable = task.reachable();
    // With events that failed to read, reachability would be misjudged.
    let complete = states
        .iter()
        .enumerate()
        .all(|(i, ir)| task.state(StateId(i)).events.entries.len() == ir.events_written);
    let dt = task.settings.period;
    super::sanity::check_magnitudes(task, states, diags);
    super::sanity::check_zero_time_loops(task, states, diags);
    for (i, ir) in states.iter().enumerate() {
        let state = task.state(StateId(i));
        if complete && !reachable[i] {
            diags.push(Diagnostic::warning(
                format!(
                    "state `{}` cannot be reached from the start state `{}`",
                    ir.name,
                    task.state(task.start).name
                ),
                Some(ir.name_span.clone()),
            ));
        }
        if !state.terminal && ir.events_written == 0 {
            diags.push(
                Diagnostic::error(
                    format!(
                        "state `{}` has no events and is not terminal: the task would hang there",
                        ir.name
                    ),
                    Some(ir.name_span.clone()),
                )
                .with_help("add an event, or `terminal = true`"),
            );
        }
        for (p, pir) in state.action.points.iter().zip(&ir.points) {
            match &p.reference {
                PointReference::Position { kp, .. } => {
                    let g = kp.as_ref().unwrap_or(&task.settings.kp);
                    judge(diags, &pir.span, "position gain kp", loop_gain(g, dt, 0..6));
                }
                PointReference::Force { kf, .. } => {
                    let g = kf.as_ref().unwrap_or(&task.settings.kf);
                    let lg = loop_gain(g, dt, 0..3) * task.settings.skin_stiffness;
                    judge(
                        diags,
                        &pir.span,
                        "force gain kf (with the skin stiffness)",
                        lg,
                    );
                }
                PointReference::Velocity { .. } => {}
            }
        }
        // Spans pair with built events only when every written one was built.
        let events = if state.events.entries.len() == ir.events.len() {
            &state.events.entries[..]
        } else {
            &[]
        };
        for (e, eir) in events.iter().zip(&ir.events) {
            for ix in e.event.force_locations() {
                if bare[ix.index()] {
                    diags.push(
                        Diagnostic::error(
                            format!(
                                "{} can never fire: location `{}` has no taxel within its touch footprint",
                                e.event.kind(),
                                task.location_name(ix)
                            ),
                            Some(eir.span.clone()),
                        )
                        .with_help("watch a location on skin that has taxels (see `saen touch <robot>`)"),
                    );
                }
            }
        }
        let pts = &state.action.points;
        for (a, pa) in pts.iter().enumerate() {
            if pts[..a].iter().any(|pb| pb.at == pa.at) {
                diags.push(Diagnostic::warning(
                    format!("location `{}` has two control points in state `{}`; their references compete", task.location_name(pa.at), ir.name),
                    Some(ir.points[a].span.clone()),
                ));
            }
        }
    }
}
