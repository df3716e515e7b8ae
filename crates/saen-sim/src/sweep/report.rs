//! A sweep's report as text and JSON: what `saen sweep` prints and writes
//! with `--out`, and what `python -m saen.sweep` prints for variants run on
//! Ray — one implementation, so the two front-ends agree line for line.

use std::fmt::Write as _;
use std::path::Path;

use serde_json::json;

use super::{SweepReport, VariantEnd, VariantRun};
use crate::scenario::Scenario;

/// A scenario a sweep cannot judge.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SweepError {
    /// The task names no scenario file (and none was given).
    #[error(
        "{}: the task names no scenario (and no --scenario was given): a sweep needs the scenario's [sweep] and [[outcomes]]",
        task.display()
    )]
    NoScenario {
        /// The task file.
        task: std::path::PathBuf,
    },
    /// The scenario has no `[[outcomes]]`.
    #[error(
        "{}: no [[outcomes]]: a sweep judges each variant by the scenario's outcomes",
        scenario.display()
    )]
    NoOutcomes {
        /// The scenario file.
        scenario: std::path::PathBuf,
    },
}

/// Checks that `scenario` (read from `path`) can be swept: an error without
/// outcomes, a warning (the text) without `[sweep]` ranges.
pub fn check_sweepable(scenario: &Scenario, path: &Path) -> Result<Option<String>, SweepError> {
    if scenario.outcomes.is_empty() {
        return Err(SweepError::NoOutcomes {
            scenario: path.to_path_buf(),
        });
    }
    Ok(scenario.sweep.is_empty().then(|| {
        format!(
            "warning: {} has no [sweep] ranges: every variant is the same scenario",
            path.display()
        )
    }))
}

/// How a variant ended, as text: `time limit`, `terminal state `done``, `error: …`.
pub fn end_text(e: &VariantEnd) -> String {
    match e {
        VariantEnd::TimeLimit => "time limit".into(),
        VariantEnd::Terminal(s) => format!("terminal state `{s}`"),
        VariantEnd::Error(e) => format!("error: {e}"),
    }
}

/// The command that replays variant `r` of the task file `task`.
pub fn replay(task: &Path, r: &VariantRun) -> String {
    format!(
        "saen run {} --variant {} --seed {}",
        task.display(),
        r.index,
        r.seed
    )
}

fn table(report: &SweepReport) -> String {
    let labels: Vec<String> = report
        .runs
        .first()
        .map(|r| r.outcomes.items.iter().map(|o| o.spec.label()).collect())
        .unwrap_or_default();
    let mut out = String::from("variant  result");
    for l in &labels {
        let _ = write!(out, "  {l:>w$}", w = l.len().max(10));
    }
    out.push('\n');
    for r in &report.runs {
        let result = if r.success() { "pass" } else { "FAIL" };
        let _ = write!(out, "{:>7}  {result:<6}", r.index);
        for (o, l) in r.outcomes.items.iter().zip(&labels) {
            let v = format!("{}{}", o.value_text(), if o.passed { " " } else { "!" });
            let _ = write!(out, "  {v:>w$}", w = l.len().max(10) + 1);
        }
        if let VariantEnd::Error(e) = &r.end {
            let _ = write!(out, "  error: {e}");
        }
        out.push('\n');
    }
    out
}

impl SweepReport {
    /// `label k/n` for each outcome: in how many variants it passed.
    pub fn per_outcome(&self) -> Vec<String> {
        let n = self.runs.len();
        let Some(first) = self.runs.first() else {
            return Vec::new();
        };
        (0..first.outcomes.items.len())
            .map(|i| {
                let k = self
                    .runs
                    .iter()
                    .filter(|r| r.outcomes.items.get(i).is_some_and(|o| o.passed))
                    .count();
                format!("{} {k}/{n}", first.outcomes.items[i].spec.label())
            })
            .collect()
    }

    /// The table of variants, the success rate with its Wilson interval, the
    /// per-outcome counts, the worst variant with its replay command, and
    /// the wall time; `task` is the task file as the user named it.
    pub fn text(&self, task: &Path) -> String {
        let n = self.runs.len();
        let (lo, hi) = self.interval();
        let mut out = table(self);
        let _ = writeln!(
            out,
            "success: {} of {n} ({:.1} %), Wilson 95 % interval {:.1}–{:.1} %",
            self.successes(),
            100.0 * self.rate(),
            100.0 * lo,
            100.0 * hi
        );
        let _ = writeln!(out, "per outcome: {}", self.per_outcome().join(", "));
        if let Some(w) = self.worst() {
            let _ = writeln!(
                out,
                "worst: variant {} of seed {}: {}",
                w.index,
                w.seed,
                worst_why(w)
            );
            let _ = writeln!(out, "replay: {}", replay(task, w));
        }
        let _ = writeln!(
            out,
            "wall: {:.1} s for {n} variants of {} s on {} jobs",
            self.wall_s, self.options.until, self.options.jobs
        );
        out
    }

    /// The report as the JSON `saen sweep --out` writes.
    pub fn to_json(&self, task: &Path) -> serde_json::Value {
        let (lo, hi) = self.interval();
        let runs: Vec<serde_json::Value> = self.runs.iter().map(VariantRun::to_json).collect();
        json!({
            "task": task.display().to_string(),
            "seed": self.options.seed,
            "variants": self.options.variants,
            "jobs": self.options.jobs,
            "until_s": self.options.until,
            "wall_s": self.wall_s,
            "successes": self.successes(),
            "rate": self.rate(),
            "wilson95": [lo, hi],
            "per_outcome": self.per_outcome(),
            "worst": self.worst().map(|w| json!({
                "index": w.index,
                "seed": w.seed,
                "replay": replay(task, w),
            })),
            "runs": runs,
        })
    }
}

/// Why the worst variant is the worst: its error, its failed outcomes, or
/// its smallest margin.
fn worst_why(w: &VariantRun) -> String {
    let failed: Vec<String> = w
        .outcomes
        .items
        .iter()
        .filter(|o| !o.passed)
        .map(|o| {
            format!(
                "{} {} (asks {})",
                o.spec.label(),
                o.value_text(),
                o.spec.threshold_text()
            )
        })
        .collect();
    match (&w.end, failed.is_empty()) {
        (VariantEnd::Error(e), _) => format!("error: {e}"),
        (_, true) => format!("passed, smallest margin {:.3}", w.margin()),
        (_, false) => failed.join(", "),
    }
}

impl VariantRun {
    /// One variant as in the report's `runs`: index, seed, success, end,
    /// simulated and wall time, what was drawn and each outcome's verdict.
    pub fn to_json(&self) -> serde_json::Value {
        let samples: serde_json::Map<String, serde_json::Value> = self
            .samples
            .iter()
            .map(|s| (s.name.clone(), json!(s.value)))
            .collect();
        let outcomes: Vec<serde_json::Value> = self
            .outcomes
            .items
            .iter()
            .map(|o| {
                json!({
                    "outcome": o.spec.label(),
                    "value": o.value,
                    "passed": o.passed,
                    "at_least": o.spec.at_least,
                    "at_most": o.spec.at_most,
                })
            })
            .collect();
        json!({
            "index": self.index,
            "seed": self.seed,
            "success": self.success(),
            "end": end_text(&self.end),
            "sim_s": self.sim_s,
            "wall_s": self.wall_s,
            "samples": samples,
            "outcomes": outcomes,
        })
    }
}
