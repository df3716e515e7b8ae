//! `saen check`: load and validate a task file; every problem at once.

use std::process::ExitCode;

use miette::{Result, miette};
use saen_model::config::Severity;
use saen_task::TaskError;
use saen_task::file::load_task;

use crate::args::CheckArgs;

pub fn run(args: &CheckArgs) -> Result<ExitCode> {
    match load_task(&args.task) {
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
                args.task.display(),
                t.states.len(),
                points,
                events,
                t.locations.len(),
                t.robot.name(),
                t.robot.model.dof(),
                warnings.items.len()
            );
            print!("{}", bare_skin_listing(&t.robot));
            Ok(ExitCode::SUCCESS)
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
                args.task.display()
            );
            Ok(ExitCode::FAILURE)
        }
        Err(e) => Err(miette!("{e}")),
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
