//! `saen check` on a task file: load and validate it (every problem at
//! once), then the scenario it names, checked against the task.

use std::path::{Path, PathBuf};

use saen_config::{Collector, Severity, Source, TableReader, parse_document};
use saen_task::TaskError;
use saen_task::file::load_task;

use super::{Verdict, scenario};

pub fn check(path: &Path) -> Verdict {
    match load_task(path) {
        Ok(loaded) => {
            let warnings = saen_config::Diagnostics {
                source: loaded.source.clone(),
                items: loaded.warnings.clone(),
            };
            if !warnings.items.is_empty() {
                eprintln!("{warnings}");
            }
            let t = &loaded.task;
            let events: usize = t.states.iter().map(|s| s.events.entries.len()).sum();
            let points: usize = t.states.iter().map(|s| s.action.points.len()).sum();
            outln!(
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
            out!("{}", bare_skin_listing(&t.robot));
            match scenario_named(&loaded.source, path) {
                Some(named) => match scenario::check_for_task(&named.path, t) {
                    Ok(v) => v,
                    Err(scenario::Unreadable(e)) => named.unreadable(&loaded.source, &e),
                },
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
            // Every problem at once across the files: the scenario the task
            // names is checked on its own even though the task failed.
            if let Some(named) = scenario_named(&diagnostics.source, path)
                && let Err(scenario::Unreadable(e)) = scenario::check_alone(&named.path)
            {
                named.unreadable(&diagnostics.source, &e);
            }
            Verdict::Errors
        }
        Err(e) => {
            eprintln!("error: {}: {e}", path.display());
            Verdict::Errors
        }
    }
}

/// The scenario a task's text names: where it is named, and its path.
struct Named {
    name: String,
    span: std::ops::Range<usize>,
    path: PathBuf,
}

impl Named {
    /// Reports, at the task's `scenario = …`, that the file cannot be read.
    fn unreadable(&self, task: &Source, why: &str) -> Verdict {
        let d = saen_config::Diagnostic::error(
            format!(
                "scenario `{}` cannot be read ({}): {why}",
                self.name,
                self.path.display()
            ),
            Some(self.span.clone()),
        );
        let diags = saen_config::Diagnostics {
            source: task.clone(),
            items: vec![d],
        };
        eprintln!("{diags}");
        Verdict::Errors
    }
}

/// The scenario file a task's text names (`scenario = "…"`, relative to the
/// task), read without the rest of the task.
fn scenario_named(source: &Source, task: &Path) -> Option<Named> {
    let diags = Collector::new();
    let doc = parse_document(source, &diags);
    let root = TableReader::root(&doc, &diags);
    let v = root.get("scenario")?;
    let name = v.str()?.to_string();
    let path = task.parent().unwrap_or(Path::new(".")).join(&name);
    Some(Named {
        name,
        span: v.span(),
        path,
    })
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
