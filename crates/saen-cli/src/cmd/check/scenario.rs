//! `saen check` on a scenario: the file itself and the names in it only the
//! robot can tell (DOFs, locations, links) and — when a task names it — the
//! operator's `on_enter` States, every problem at once with its
//! `file:line:col`; then, when those pass, the simulator is built once and
//! dropped (shapes, metrics, what only the world can tell).

use std::path::Path;

use saen_config::{Collector, Diagnostics, Source, TableReader, parse_document};
use saen_model::Robot;
use saen_sim::{Scenario, ScenarioError, Sim, SimConfig};
use saen_task::Task;

use super::Verdict;

/// A scenario that could not be read at all (missing, unreadable, too big).
pub struct Unreadable(pub String);

/// A scenario file on its own, with the robot it names.
pub fn check(path: &Path) -> Verdict {
    match check_alone(path) {
        Ok(v) => v,
        Err(Unreadable(e)) => {
            eprintln!("error: cannot read `{}`: {e}", path.display());
            Verdict::Errors
        }
    }
}

/// A scenario file on its own; `Err` when it cannot be read.
pub fn check_alone(path: &Path) -> Result<Verdict, Unreadable> {
    check_with(path, None)
}

/// The scenario a task names, checked against the task (its robot and
/// States); `Err` when the file cannot be read (the task's check says where
/// it is named).
pub fn check_for_task(path: &Path, task: &Task) -> Result<Verdict, Unreadable> {
    let names: Vec<&str> = task.states.iter().map(|st| st.name.as_str()).collect();
    check_with(path, Some((&task.robot, &names)))
}

/// Checks the file, against `task` (robot and States) when given, else
/// against the robot the file names.
fn check_with(path: &Path, task: Option<(&Robot, &[&str])>) -> Result<Verdict, Unreadable> {
    let text = saen_config::read_text(path).map_err(|e| Unreadable(e.to_string()))?;
    let source = Source::new(path.display().to_string(), text);
    let parsed = Scenario::from_toml(&source);
    let own;
    let (robot, states) = match task {
        Some((r, s)) => (Some(r), s),
        None => {
            own = robot_of(&robot_name(&source), path);
            match &own {
                Ok(r) => (Some(r), &[][..]),
                Err(e) => {
                    eprintln!(
                        "error: {}: robot `{}`: {e}",
                        path.display(),
                        robot_name(&source)
                    );
                    (None, &[][..])
                }
            }
        }
    };
    let mut errors = usize::from(robot.is_none());
    let mut diags = Diagnostics {
        source: source.clone(),
        items: Vec::new(),
    };
    let scenario = match parsed {
        Ok(s) => Some(s),
        Err(ScenarioError::Config { diagnostics }) => {
            diags.items = diagnostics.items;
            None
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            errors += 1;
            None
        }
    };
    if let Some(r) = robot {
        diags
            .items
            .extend(Scenario::name_errors(&source, r, states).items);
    }
    diags
        .items
        .sort_by_key(|d| d.span.as_ref().map_or(usize::MAX, |s| s.start));
    if !diags.items.is_empty() {
        eprintln!("{diags}");
    }
    errors += diags.error_count();
    if let (Some(s), Some(r), 0) = (&scenario, robot, errors) {
        // Only the world can tell the rest (shapes, metrics' bodies).
        if let Err(e) = Sim::new(r, s, SimConfig::default()) {
            eprintln!("error: {}: {e}", path.display());
            errors += 1;
        }
    }
    let (Some(s), Some(r), 0) = (scenario, robot, errors) else {
        eprintln!("{}: {} error(s)", path.display(), errors.max(1));
        return Ok(Verdict::Errors);
    };
    outln!(
        "{}: ok — scenario `{}`: robot {}, {} environment bodies, {} objects, {} operator steps, {} metrics",
        path.display(),
        s.name,
        r.name(),
        s.environment.len(),
        s.objects.len(),
        s.operator.len(),
        s.metrics.len()
    );
    Ok(Verdict::Ok)
}

/// `[robot] name` of a scenario's text, read without the rest of the file
/// (`right-hand` when absent, as [`Scenario::from_toml`] takes it).
fn robot_name(source: &Source) -> String {
    let scratch = Collector::new();
    let doc = parse_document(source, &scratch);
    let root = TableReader::root(&doc, &scratch);
    root.get("robot")
        .and_then(|v| v.table())
        .and_then(|t| t.get("name"))
        .and_then(|v| v.str().map(str::to_string))
        .unwrap_or_else(|| saen_sim::scenario::RobotSetup::default().name)
}

/// The scenario's robot: a file beside the scenario, else as `Robot::load`.
fn robot_of(name: &str, path: &Path) -> Result<Robot, saen_model::ModelError> {
    let beside = path.parent().unwrap_or(Path::new(".")).join(name);
    if beside.is_file() {
        return Robot::from_path(&beside);
    }
    Robot::load(name)
}
