//! `saen check` on a task file: load and validate it (every problem at
//! once), then the scenario it names, checked against the task.

use std::path::Path;

use saen_model::config::Severity;
use saen_task::TaskError;
use saen_task::file::load_task;

use super::{Verdict, scenario};

pub fn check(path: &Path) -> Verdict {
    match load_task(path) {
        Ok(loaded) => {
            let warnings = saen_model::config::Diagnostics {
                source: loaded.source.clone(),
                items: loaded.warnings.clone(),
            };
            if !warnings.items.is_empty() {
                eprintln!("{warnings}");
            }
            let t = &loaded.task;
            let events: usize = t.states.iter().map(|s| s.events.entries.len()).sum();
            let points: usize = t.states.iter().map(|s| s.action.points.len()).sum();
            println!(
                "{}: ok — {} states, {} control points, {} events, {} locations on {} ({} DOF); {} warning(s)",
                path.display(),
                t.states.len(),
                points,
                events,
                t.locations.len(),
                t.robot.name(),
                t.robot.model.dof(),
                warnings.items.len()
            );
            print!("{}", bare_skin_listing(&t.robot));
            match &t.scenario {
                Some(s) => scenario::check_for_task(s, t),
                None => Verdict::Ok,
            }
        }
        Err(TaskError::File { diagnostics }) => {
            eprintln!("{diagnostics}");
            let errors = diagnostics.error_count();
            let warnings = diagnostics
                .items
                .iter()
                .filter(|d| d.severity == Severity::Warning)
                .count();
            eprintln!(
                "{}: {errors} error(s), {warnings} warning(s)",
                path.display()
            );
            Verdict::Errors
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            Verdict::Errors
        }
    }
}

/// Where the task's robot has no taxels: contacts there are not sensed, and
/// a force event can never see them.
fn bare_skin_listing(robot: &saen_model::Robot) -> String {
    let bare = saen_touch::bare_skin(robot);
    if bare.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "bare skin on {} (no taxels: contacts there are not sensed):\n",
        robot.name()
    );
    let whole: Vec<&str> = bare
        .iter()
        .filter(|b| b.whole())
        .map(|b| b.part.as_str())
        .collect();
    if !whole.is_empty() {
        out.push_str(&format!("  whole links: {}\n", whole.join(", ")));
    }
    for b in bare.iter().filter(|b| !b.whole()) {
        out.push_str(&format!("  {}\n", b.describe()));
    }
    out
}
