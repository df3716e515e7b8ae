//! Loading a task file: read everything into a spanned intermediate form,
//! resolve robot, locations and States through the [`TaskBuilder`], then
//! check the network. Every problem of every phase is reported together.

use std::ops::Range;
use std::path::{Path, PathBuf};

use saen_config::{Collector, Diagnostic, Source, TableReader, did_you_mean, parse_document};
use saen_model::{ModelError, Robot};

use super::check::check_network;
use super::events::{EventIr, EventKindIr, read_event};
use super::index::StateIndex;
use super::points::{AtIr, PointIr, read_point};
use crate::event::PositionTarget;
use crate::point_reader::gain;
use crate::{
    All, DistanceWatch, Event, ForceBelow, Held, LocationIx, ReachedToForce, ReachedToPosition,
    Signal, StateId, Task, TaskBuilder, TaskError, TaskSettings, TimeUp, WatchIntegratedError,
};

/// A State as written.
#[derive(Debug)]
pub(crate) struct StateIr {
    pub name: String,
    pub name_span: Range<usize>,
    pub description: String,
    pub terminal: bool,
    pub points: Vec<PointIr>,
    pub events: Vec<EventIr>,
    /// How many events the file lists (some may have failed to read).
    pub events_written: usize,
    /// The `at` of points that failed to read, and the `to` of such events:
    /// still checked, so that one bad value hides no unknown name.
    pub unread_at: Vec<AtIr>,
    pub unread_to: Vec<(String, Range<usize>)>,
}

/// A loaded task with what `saen check` and the CLI need besides the task.
#[derive(Debug)]
pub struct LoadedTask {
    /// The task.
    pub task: Task,
    /// The file it came from.
    pub source: Source,
    /// Warnings (the task loaded; these deserve a look).
    pub warnings: Vec<Diagnostic>,
    pub(crate) states: Vec<StateIr>,
}

impl LoadedTask {
    /// Byte span of a State's name in the file.
    pub fn state_span(&self, id: StateId) -> Range<usize> {
        self.states[id.index()].name_span.clone()
    }
}

fn robot_from(value: &str, base: &Path) -> Result<Robot, ModelError> {
    let rel = base.join(value);
    if rel.is_file() {
        return Robot::from_path(&rel);
    }
    Robot::load(value)
}

/// The control periods a task file may ask for (s).
pub const PERIOD_RANGE: (f64, f64) = (1e-4, 0.1);

fn read_settings(root: &TableReader<'_>) -> TaskSettings {
    let mut s = TaskSettings::default();
    if let Some(v) = root.get("period")
        && let Some(p) = v.positive()
    {
        // Outside this range a run never ends (1e-300 s) or the controller
        // sees the hand move centimetres between cycles (docs/limits.md).
        if (PERIOD_RANGE.0..=PERIOD_RANGE.1).contains(&p) {
            s.period = p;
        } else {
            v.error(format!(
                "`period` must be between {} s and {} s, found {p:.3e} s (docs/limits.md)",
                PERIOD_RANGE.0, PERIOD_RANGE.1
            ));
        }
    }
    if let Some(g) = root.get("gains").and_then(|v| v.table()) {
        if let Some(k) = g.get("kp").and_then(|v| gain(&v)) {
            s.kp = k;
        }
        if let Some(k) = g.get("kf").and_then(|v| gain(&v)) {
            s.kf = k;
        }
    }
    if let Some(sol) = root.get("solver").and_then(|v| v.table()) {
        s.conflict_threshold = sol.get("conflict_threshold").and_then(|v| v.non_negative());
        s.damping = sol.get("damping").and_then(|v| v.non_negative());
        if let Some(k) = sol.get("skin_stiffness").and_then(|v| v.positive()) {
            s.skin_stiffness = k;
        }
    }
    s
}

fn read_states(root: &TableReader<'_>) -> Vec<StateIr> {
    let Some(states) = root.require("states").and_then(|v| v.table()) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (name, name_span, value) in states.entries() {
        let Some(t) = value.table() else { continue };
        let description = t
            .get("description")
            .and_then(|v| v.str())
            .unwrap_or("")
            .to_string();
        let terminal = t.get("terminal").and_then(|v| v.bool()).unwrap_or(false);
        let (mut points, mut unread_at) = (Vec::new(), Vec::new());
        for p in t.tables("points").iter().map(read_point) {
            match p {
                Ok(p) => points.push(p),
                Err(at) => unread_at.extend(at),
            }
        }
        let tables = t.tables("events");
        let (mut events, mut unread_to) = (Vec::new(), Vec::new());
        for e in tables.iter().map(read_event) {
            match e {
                Ok(e) => events.push(e),
                Err(to) => unread_to.extend(to),
            }
        }
        out.push(StateIr {
            name: name.to_string(),
            name_span,
            description,
            terminal,
            points,
            events,
            events_written: tables.len(),
            unread_at,
            unread_to,
        });
    }
    if out.is_empty() {
        states
            .diags()
            .error("the task has no states", Some(states.span()));
    }
    out
}

/// Resolves where-on-the-hand, recording an error at its span.
fn resolve_at(b: &mut TaskBuilder, at: &AtIr, diags: &Collector) -> Option<LocationIx> {
    let r = match at {
        AtIr::Location { name, .. } => b.location(name),
        AtIr::Link { link, point, .. } => b.link_point(link, *point),
    };
    r.map_err(|e| {
        let (msg, hint) = match &e {
            TaskError::UnknownLocation { name, suggestion } => (
                format!("unknown location `{name}` on robot `{}`", b.robot().name()),
                suggestion.as_ref().map(|s| format!("did you mean `{s}`?")),
            ),
            _ => (e.to_string(), None),
        };
        let mut d = Diagnostic::error(msg, Some(at.span()));
        if let Some(h) = hint {
            d = d.with_help(h);
        }
        diags.push(d);
    })
    .ok()
}

fn build_event(b: &mut TaskBuilder, k: &EventKindIr, diags: &Collector) -> Option<Box<dyn Event>> {
    let mut at = |a: &AtIr| resolve_at(b, a, diags);
    Some(match k {
        EventKindIr::Held { inner, duration } => {
            let inner = build_event(b, inner, diags)?;
            Box::new(Held::new(inner, *duration))
        }
        EventKindIr::ReachedToForce { at: a, force } => Box::new(ReachedToForce {
            at: at(a)?,
            threshold: *force,
        }),
        EventKindIr::ForceBelow { at: a, force } => Box::new(ForceBelow {
            at: at(a)?,
            threshold: *force,
        }),
        EventKindIr::ReachedToPosition {
            at: a,
            to,
            by,
            tolerance,
        } => {
            let target = match (to, by) {
                (Some(p), _) => PositionTarget::Absolute(*p),
                (None, Some(d)) => PositionTarget::FromEntry(*d),
                (None, None) => return None,
            };
            Box::new(ReachedToPosition::new(at(a)?, target, *tolerance))
        }
        EventKindIr::TimeUp { after } => Box::new(TimeUp { duration: *after }),
        EventKindIr::DistanceWatch { a, b: bb, distance } => {
            let (ia, ib) = (at(a), at(bb));
            Box::new(DistanceWatch {
                a: ia?,
                b: ib?,
                distance: *distance,
            })
        }
        EventKindIr::WatchIntegratedError { above } => {
            Box::new(WatchIntegratedError { threshold: *above })
        }
        EventKindIr::Signal { name } => Box::new(Signal { name: name.clone() }),
        EventKindIr::All { of } => {
            let subs: Vec<Option<Box<dyn Event>>> =
                of.iter().map(|e| build_event(b, e, diags)).collect();
            Box::new(All {
                events: subs.into_iter().collect::<Option<Vec<_>>>()?,
            })
        }
    })
}

fn state_ref(
    name: &str,
    span: &Range<usize>,
    index: &StateIndex<'_>,
    diags: &Collector,
) -> Option<StateId> {
    if let Some(i) = index.get(name) {
        return Some(StateId(i));
    }
    let mut d = Diagnostic::error(format!("unknown state `{name}`"), Some(span.clone()));
    if let Some(s) = did_you_mean(name, index.states.iter().map(|s| s.name.as_str())) {
        d = d.with_help(format!("did you mean `{s}`?"));
    }
    diags.push(d);
    None
}

/// Builds the task from the spanned form (robot known).
fn assemble(
    name: &str,
    robot: Robot,
    settings: TaskSettings,
    scenario: Option<PathBuf>,
    states: &[StateIr],
    start: StateId,
    diags: &Collector,
) -> Option<Task> {
    let mut b = TaskBuilder::new(name, robot);
    b.settings(settings);
    if let Some(s) = scenario {
        b.scenario(s);
    }
    for s in states {
        let id = if s.terminal {
            b.terminal(&s.name)
        } else {
            b.state(&s.name)
        };
        b.describe(id, &s.description);
    }
    let index = StateIndex::new(states);
    for (i, s) in states.iter().enumerate() {
        for p in &s.points {
            if let Some(ix) = resolve_at(&mut b, &p.at, diags) {
                b.point(StateId(i), ix, p.reference.clone()).weight = p.weight;
            }
        }
        for at in &s.unread_at {
            resolve_at(&mut b, at, diags);
        }
        for (to, span) in &s.unread_to {
            state_ref(to, span, &index, diags);
        }
        for e in &s.events {
            let to = state_ref(&e.to, &e.to_span, &index, diags);
            let ev = build_event(&mut b, &e.kind, diags);
            if let (Some(to), Some(ev)) = (to, ev) {
                b.on_boxed(StateId(i), ev, to);
            }
        }
    }
    b.build(start).ok()
}

/// Loads and checks a task file. Errors carry every problem found.
pub fn load_task(path: &Path) -> Result<LoadedTask, TaskError> {
    let text = saen_config::read_text(path).map_err(|e| TaskError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    let base = path.parent().unwrap_or(Path::new("."));
    let name = path.file_stem().and_then(|s| s.to_str()).unwrap_or("task");
    load_task_str(&path.display().to_string(), name, &text, base)
}

/// Loads and checks task text; `file` names it in messages, `base` is the
/// directory relative paths (robot, scenario) start from.
pub fn load_task_str(
    file: &str,
    name: &str,
    text: &str,
    base: &Path,
) -> Result<LoadedTask, TaskError> {
    let source = Source::new(file, text);
    let diags = Collector::new();
    let doc = parse_document(&source, &diags);
    let (robot, settings, scenario, states, start_ref) = {
        let root = TableReader::root(&doc, &diags);
        let robot = root.require("robot").and_then(|v| {
            let name = v.str()?;
            robot_from(name, base)
                .map_err(|e| v.error(e.to_string()))
                .ok()
        });
        let scenario = root
            .get("scenario")
            .and_then(|v| v.str())
            .map(|s| base.join(s));
        let settings = read_settings(&root);
        let states = read_states(&root);
        let start_ref = root
            .get("start")
            .and_then(|v| v.str().map(|s| (s.to_string(), v.span())));
        (robot, settings, scenario, states, start_ref)
    };
    // An unknown start is reported; the first State stands in so that the
    // rest of the file is still checked.
    let start = match &start_ref {
        Some((n, span)) => state_ref(n, span, &StateIndex::new(&states), &diags),
        None => None,
    }
    .or((!states.is_empty()).then_some(StateId(0)));
    let task = match (robot, start) {
        (Some(robot), Some(start)) => {
            assemble(name, robot, settings, scenario, &states, start, &diags)
        }
        _ => None,
    };
    if let Some(t) = &task {
        check_network(t, &states, &diags);
    }
    let has_errors = diags.has_errors();
    let diagnostics = diags.finish(&source);
    match task {
        Some(task) if !has_errors => Ok(LoadedTask {
            task,
            source,
            warnings: diagnostics.items,
            states,
        }),
        _ => Err(TaskError::File {
            diagnostics: Box::new(diagnostics),
        }),
    }
}
