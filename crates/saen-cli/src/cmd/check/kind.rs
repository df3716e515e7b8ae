//! Which kind of saen file a path is, so that `saen check` can check each
//! as what it is: from the name first (`*.scenario.toml`, `*.hand.toml`,
//! `*.urdf`), else from the top-level keys of the TOML.

use std::path::Path;

use saen_config::{Collector, Source, TableReader, parse_document};

/// The kinds of file `saen check` knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A task file (`robot = "<name>"`, `[states.*]`).
    Task,
    /// A scenario file (`[robot]` table, `[[environment]]`, `[[objects]]`, …).
    Scenario,
    /// A hand description (`urdf = "…"`, `[[hands]]`).
    Hand,
    /// A URDF robot.
    Urdf,
    /// Touch settings (`[sensor]`, `[readout]`).
    TouchSettings,
}

impl FileKind {
    /// What the kind is called in messages.
    pub fn name(self) -> &'static str {
        match self {
            FileKind::Task => "task file",
            FileKind::Scenario => "scenario",
            FileKind::Hand => "hand description",
            FileKind::Urdf => "URDF",
            FileKind::TouchSettings => "touch settings",
        }
    }
}

/// What `saen check` expects, for the message on a file of no known kind.
pub const EXPECTED: &str = "a task file (`robot = \"…\"` and `[states.<name>]`), a scenario \
(`*.scenario.toml`: a `[robot]` table, `[[environment]]`, `[[objects]]`, `[[operator]]`), a hand \
description (`*.hand.toml`: `urdf = \"…\"`), touch settings (`[sensor]`, `[readout]`) or a `.urdf`";

/// The kind of the file at `path` with text `text`; `None` when neither
/// its name nor its keys say.
pub fn detect(path: &Path, text: &str) -> Option<FileKind> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if name.ends_with(".urdf") {
        return Some(FileKind::Urdf);
    }
    if name.ends_with(".scenario.toml") {
        return Some(FileKind::Scenario);
    }
    if name.ends_with(".hand.toml") {
        return Some(FileKind::Hand);
    }
    from_keys(text)
}

/// Judges a TOML text by its top-level keys. Problems found while looking
/// go to a throw-away collector: the real check reports them.
fn from_keys(text: &str) -> Option<FileKind> {
    // Too deep to read: checked as a task, whose check reports the depth.
    if saen_config::toml_depth(text, saen_config::MAX_TOML_DEPTH).is_some() {
        return Some(FileKind::Task);
    }
    let source = Source::new("", text);
    let diags = Collector::new();
    let doc = parse_document(&source, &diags);
    let root = TableReader::root(&doc, &diags);
    let entries = root.entries();
    let has = |k: &str| entries.iter().any(|(key, _, _)| *key == k);
    let robot_is_table = entries
        .iter()
        .find(|(k, _, _)| *k == "robot")
        .map(|(_, _, v)| v.raw().is_table());
    if has("states") || robot_is_table == Some(false) {
        return Some(FileKind::Task);
    }
    if robot_is_table == Some(true)
        || ["environment", "objects", "operator", "materials", "metrics"]
            .iter()
            .any(|k| has(k))
    {
        return Some(FileKind::Scenario);
    }
    if has("urdf") || has("hands") {
        return Some(FileKind::Hand);
    }
    if has("sensor") || has("readout") {
        return Some(FileKind::TouchSettings);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds_from_keys_and_names() {
        let p = Path::new("x.toml");
        assert_eq!(detect(p, "robot = \"right-hand\""), Some(FileKind::Task));
        assert_eq!(
            detect(p, "[states.a]\nterminal = true"),
            Some(FileKind::Task)
        );
        assert_eq!(
            detect(p, "[robot]\nname = \"right-hand\""),
            Some(FileKind::Scenario)
        );
        assert_eq!(
            detect(p, "[[objects]]\nname = \"a\""),
            Some(FileKind::Scenario)
        );
        assert_eq!(detect(p, "urdf = \"a.urdf\""), Some(FileKind::Hand));
        assert_eq!(
            detect(p, "[sensor]\nperiod = 0.02"),
            Some(FileKind::TouchSettings)
        );
        assert_eq!(detect(p, "answer = 42"), None);
        assert_eq!(detect(p, "not toml ["), None);
        assert_eq!(
            detect(Path::new("a.scenario.toml"), "answer = 42"),
            Some(FileKind::Scenario)
        );
        assert_eq!(
            detect(Path::new("a.urdf"), "<robot/>"),
            Some(FileKind::Urdf)
        );
    }
}
