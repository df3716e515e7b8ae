//! The names a scenario file gives that only its robot (and task) can
//! resolve — DOFs, hand locations, links, `on_enter` States — checked
//! against them with the `file:line:col` of each name (issue 15). Building
//! the world ([`Sim::new`](crate::Sim::new)) checks the same names but stops
//! at the first and cannot say where it is; `saen check` runs this first, so
//! that every unknown name of a file is reported at once, where it is written.

use std::ops::Range;

use saen_config::{Collector, Diagnostic, Diagnostics, Source, TableReader, Value, parse_document};
use saen_model::Robot;

use super::Scenario;

/// What a name must be, and the candidates it may be.
struct Kind<'r> {
    what: &'static str,
    known: Vec<&'r str>,
}

impl Kind<'_> {
    /// Records an error at `v` when it names none of the candidates.
    fn check(&self, v: &Value<'_>, out: &Collector) {
        if let Some(name) = v.str() {
            self.check_name(name, v.path(), v.span(), out);
        }
    }

    /// Records an error at `span` when `name` (at `path`) is none of the
    /// candidates.
    fn check_name(&self, name: &str, path: &str, span: Range<usize>, out: &Collector) {
        if self.known.contains(&name) {
            return;
        }
        let mut d = Diagnostic::error(
            format!("`{path}`: unknown {} `{name}`", self.what),
            Some(span),
        );
        if let Some(s) = saen_config::did_you_mean(name, self.known.iter().copied()) {
            d = d.with_help(format!("did you mean `{s}`?"));
        }
        out.push(d);
    }
}

impl Scenario {
    /// Every DOF (`robot.initial`), hand location (`objects[].at`, the
    /// operator's `location`, `ring_a`, `ring_b`) and link (`attach`'s
    /// `link`) of the scenario in `source` that `robot` does not have, and
    /// — when `states` is not empty — every operator `on_enter` that is not
    /// one of the task's `states`; each an error at its `file:line:col`.
    /// Problems of the file itself are left to [`Scenario::from_toml`].
    pub fn name_errors(source: &Source, robot: &Robot, states: &[&str]) -> Diagnostics {
        let scratch = Collector::new();
        let out = Collector::new();
        let doc = parse_document(source, &scratch);
        let root = TableReader::root(&doc, &scratch);
        let model = &robot.model;
        let dof = Kind {
            what: "DOF",
            known: model.dof_names().collect(),
        };
        let location = Kind {
            what: "location",
            known: robot
                .hand
                .locations()
                .iter()
                .map(|l| l.name.as_str())
                .collect(),
        };
        let link = Kind {
            what: "link",
            known: model.links().iter().map(|l| l.name.as_str()).collect(),
        };
        if let Some(initial) = root
            .get("robot")
            .and_then(|v| v.table())
            .and_then(|t| t.get("initial"))
            .and_then(|v| v.table())
        {
            for (name, span, _) in initial.entries() {
                dof.check_name(name, "robot.initial", span, &out);
            }
        }
        for o in root.tables("objects") {
            if let Some(v) = o.get("at") {
                location.check(&v, &out);
            }
        }
        for (i, step) in root.tables("operator").iter().enumerate() {
            for key in ["location", "ring_a", "ring_b"] {
                if let Some(v) = step.get(key) {
                    location.check(&v, &out);
                }
            }
            if let Some(v) = step.get("link") {
                link.check(&v, &out);
            }
            if let (false, Some(v)) = (states.is_empty(), step.get("on_enter"))
                && let Some(name) = v.str()
                && !states.contains(&name)
            {
                // The words of [`super::UnknownState`], which `saen run` prints.
                let u = super::UnknownState {
                    step: i + 1,
                    state: name.to_string(),
                    suggestion: saen_config::did_you_mean(name, states.iter().copied())
                        .map(str::to_string),
                };
                out.push(Diagnostic::error(u.to_string(), Some(v.span())));
            }
        }
        out.finish(source)
    }
}
