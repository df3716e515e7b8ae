//! Reading events of an EventList from a task file.

use std::ops::Range;

use nalgebra::{Point3, Vector3};
use saen_config::{TableReader, did_you_mean};

use super::points::{AtIr, read_at};

/// Event kinds a file may name, in the order they are documented.
pub(crate) const EVENT_KINDS: [&str; 8] = [
    "ReachedToForce",
    "ReachedToPosition",
    "TimeUp",
    "DistanceWatch",
    "WatchIntegratedError",
    "All",
    "ForceBelow",
    "Signal",
];

/// An event as written, before locations and states are resolved.
#[derive(Debug, Clone)]
pub(crate) enum EventKindIr {
    /// Any event with `for = <s>`: it must hold that long.
    Held {
        inner: Box<EventKindIr>,
        duration: f64,
    },
    ReachedToForce {
        at: AtIr,
        force: f64,
    },
    ForceBelow {
        at: AtIr,
        force: f64,
    },
    ReachedToPosition {
        at: AtIr,
        to: Option<Point3<f64>>,
        by: Option<Vector3<f64>>,
        tolerance: f64,
    },
    TimeUp {
        after: f64,
    },
    DistanceWatch {
        a: AtIr,
        b: AtIr,
        distance: f64,
    },
    WatchIntegratedError {
        above: f64,
    },
    Signal {
        name: String,
    },
    All {
        of: Vec<EventKindIr>,
    },
}

/// An EventList entry as written.
#[derive(Debug, Clone)]
pub(crate) struct EventIr {
    pub kind: EventKindIr,
    pub to: String,
    pub to_span: Range<usize>,
    pub span: Range<usize>,
}

fn between(t: &TableReader<'_>) -> Option<(AtIr, AtIr)> {
    let v = t.require("between")?;
    let items = v.array()?;
    if items.len() != 2 {
        v.error(format!("`{}` must name two locations", v.path()));
        return None;
    }
    let name = |i: usize| {
        items[i].str().map(|s| AtIr::Location {
            name: s.to_string(),
            span: Some(items[i].span()),
        })
    };
    let (a, b) = (name(0), name(1));
    Some((a?, b?))
}

/// Reads the condition part of an event table (without `to`).
pub(crate) fn read_kind(t: &TableReader<'_>) -> Option<EventKindIr> {
    let kind_v = t.require("event")?;
    let kind = kind_v.str()?;
    let num = |key: &'static str| t.require(key).and_then(|v| v.f64());
    // Every key is read before a bad one returns: one NaN must neither hide
    // the event's other errors nor make its other keys look unknown.
    let held = t.get("for").map(|v| v.non_negative());
    let out = match kind {
        "ReachedToForce" => {
            let (at, force) = (read_at(t), num("force"));
            EventKindIr::ReachedToForce {
                at: at?,
                force: force?,
            }
        }
        "ForceBelow" => {
            let (at, force) = (read_at(t), num("force"));
            EventKindIr::ForceBelow {
                at: at?,
                force: force?,
            }
        }
        "ReachedToPosition" => {
            let at = read_at(t);
            let position = t.get("position");
            let by_v = t.get("by");
            let tolerance = t.require("tolerance").and_then(|v| v.positive());
            if position.is_some() == by_v.is_some() {
                t.diags().error(
                    format!(
                        "`{}`: ReachedToPosition needs `position` or `by` (one of them)",
                        t.path()
                    ),
                    Some(t.span()),
                );
                return None;
            }
            let to = position.and_then(|v| v.vec3()).map(Point3::from);
            let by = by_v.and_then(|v| v.vec3());
            if to.is_none() && by.is_none() {
                // The value's own error is reported.
                return None;
            }
            EventKindIr::ReachedToPosition {
                at: at?,
                to,
                by,
                tolerance: tolerance?,
            }
        }
        "TimeUp" => EventKindIr::TimeUp {
            after: t.require("after")?.non_negative()?,
        },
        "DistanceWatch" => {
            let ab = between(t);
            let distance = t.require("distance").and_then(|v| v.positive());
            let (a, b) = ab?;
            EventKindIr::DistanceWatch {
                a,
                b,
                distance: distance?,
            }
        }
        "WatchIntegratedError" => EventKindIr::WatchIntegratedError {
            above: t.require("above")?.non_negative()?,
        },
        "Signal" => EventKindIr::Signal {
            name: t.require("name")?.str()?.to_string(),
        },
        "All" => {
            let subs = t.require("of")?.tables();
            if subs.is_empty() {
                t.diags().error(
                    format!("`{}`: `All` needs at least one event in `of`", t.path()),
                    Some(t.span()),
                );
                return None;
            }
            let of: Vec<Option<EventKindIr>> = subs.iter().map(read_kind).collect();
            EventKindIr::All {
                of: of.into_iter().collect::<Option<Vec<_>>>()?,
            }
        }
        other => {
            // The other keys cannot be judged without a known kind.
            t.entries();
            let msg = format!("unknown event `{other}`");
            match did_you_mean(other, EVENT_KINDS) {
                Some(s) => kind_v.error_with_help(msg, format!("did you mean `{s}`?")),
                None => {
                    kind_v.error_with_help(msg, format!("events are {}", EVENT_KINDS.join(", ")))
                }
            }
            return None;
        }
    };
    match held {
        None => Some(out),
        Some(d) => d.map(|duration| EventKindIr::Held {
            inner: Box::new(out),
            duration,
        }),
    }
}

/// Reads one entry of `events = [...]`. An event that does not read still
/// gives its `to` (the error side), so that an unknown State is reported
/// beside the event's other errors.
pub(crate) fn read_event(t: &TableReader<'_>) -> Result<EventIr, Option<(String, Range<usize>)>> {
    let kind = read_kind(t);
    let to = t
        .require("to")
        .and_then(|v| v.str().map(|s| (s.to_string(), v.span())));
    match (kind, to) {
        (Some(kind), Some((to, to_span))) => Ok(EventIr {
            kind,
            to,
            to_span,
            span: t.span(),
        }),
        (_, to) => Err(to),
    }
}
