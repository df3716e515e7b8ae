//! `saen sweep`: N variants of a task's scenario in parallel, judged by the
//! scenario's outcomes (the work is `saen_sim::sweep`; this module wires
//! arguments, output and the JSON file). Also the two hooks `saen run` uses:
//! replaying a variant and recording outcomes.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use miette::{IntoDiagnostic, Result, miette};
use saen_sim::Scenario;
use saen_sim::sweep::{Outcomes, SweepOptions, SweepReport, VariantEnd, VariantRun, sweep};
use saen_task::TaskError;
use saen_task::file::load_task;
use serde_json::json;

use crate::args::SweepArgs;

/// `saen run --variant K --seed S`: the scenario of that variant (printing
/// what was drawn); the scenario as written without `--variant`.
pub fn variant_for_run(scenario: Scenario, variant: Option<u64>, seed: u64) -> Scenario {
    let Some(k) = variant else {
        return scenario;
    };
    let v = scenario.variant(seed, k);
    let drawn: Vec<String> = v
        .samples
        .iter()
        .map(|s| format!("{} {:.4}", s.name, s.value))
        .collect();
    outln!(
        "variant {k} of seed {seed}: {}",
        if drawn.is_empty() {
            "the scenario has no [sweep] ranges".to_string()
        } else {
            drawn.join(", ")
        }
    );
    v.scenario
}

/// Writes each outcome into the run record as two metrics at time `t`:
/// `outcome/<label>` (the statistic) and `outcome/<label>/passed` (1 or 0).
pub fn record_outcomes(
    outcomes: &Outcomes,
    t: f64,
    mut emit: impl FnMut(f64, &str, f64) -> Result<()>,
) -> Result<()> {
    for o in &outcomes.items {
        let name = format!("outcome/{}", o.spec.label());
        emit(t, &name, o.value)?;
        emit(t, &format!("{name}/passed"), f64::from(u8::from(o.passed)))?;
    }
    Ok(())
}

fn load_scenario(args: &SweepArgs) -> Result<Scenario> {
    let loaded = match load_task(&args.task) {
        Ok(l) => l,
        Err(TaskError::File { diagnostics }) => return Err(miette!("{diagnostics}")),
        Err(e) => return Err(miette!("{e}")),
    };
    let path: Option<PathBuf> = args.scenario.clone().or(loaded.task.scenario);
    let Some(path) = path else {
        return Err(miette!(
            "{}: the task names no scenario (and no --scenario was given): a sweep needs the scenario's [sweep] and [[outcomes]]",
            args.task.display()
        ));
    };
    let scenario = Scenario::load(&path).map_err(|e| miette!("{e}"))?;
    if scenario.outcomes.is_empty() {
        return Err(miette!(
            "{}: no [[outcomes]]: a sweep judges each variant by the scenario's outcomes",
            path.display()
        ));
    }
    if scenario.sweep.is_empty() {
        eprintln!(
            "warning: {} has no [sweep] ranges: every variant is the same scenario",
            path.display()
        );
    }
    Ok(scenario)
}

fn end_text(e: &VariantEnd) -> String {
    match e {
        VariantEnd::TimeLimit => "time limit".into(),
        VariantEnd::Terminal(s) => format!("terminal state `{s}`"),
        VariantEnd::Error(e) => format!("error: {e}"),
        _ => "other".into(),
    }
}

fn replay(task: &Path, r: &VariantRun) -> String {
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

/// `label k/n` for each outcome: in how many variants it passed.
fn per_outcome(report: &SweepReport) -> Vec<String> {
    let n = report.runs.len();
    let Some(first) = report.runs.first() else {
        return Vec::new();
    };
    (0..first.outcomes.items.len())
        .map(|i| {
            let k = report
                .runs
                .iter()
                .filter(|r| r.outcomes.items.get(i).is_some_and(|o| o.passed))
                .count();
            format!("{} {k}/{n}", first.outcomes.items[i].spec.label())
        })
        .collect()
}

fn summary(args: &SweepArgs, report: &SweepReport) -> String {
    let n = report.runs.len();
    let (lo, hi) = report.interval();
    let mut out = table(report);
    let _ = writeln!(
        out,
        "success: {} of {n} ({:.1} %), Wilson 95 % interval {:.1}–{:.1} %",
        report.successes(),
        100.0 * report.rate(),
        100.0 * lo,
        100.0 * hi
    );
    let _ = writeln!(out, "per outcome: {}", per_outcome(report).join(", "));
    if let Some(w) = report.worst() {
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
        let why = match (&w.end, failed.is_empty()) {
            (VariantEnd::Error(e), _) => format!("error: {e}"),
            (_, true) => format!("passed, smallest margin {:.3}", w.margin()),
            (_, false) => failed.join(", "),
        };
        let _ = writeln!(out, "worst: variant {} of seed {}: {why}", w.index, w.seed);
        let _ = writeln!(out, "replay: {}", replay(&args.task, w));
    }
    let _ = writeln!(
        out,
        "wall: {:.1} s for {n} variants of {} s on {} jobs",
        report.wall_s, report.options.until, report.options.jobs
    );
    out
}

fn to_json(args: &SweepArgs, report: &SweepReport) -> serde_json::Value {
    let (lo, hi) = report.interval();
    let runs: Vec<serde_json::Value> = report
        .runs
        .iter()
        .map(|r| {
            let samples: serde_json::Map<String, serde_json::Value> = r
                .samples
                .iter()
                .map(|s| (s.name.clone(), json!(s.value)))
                .collect();
            let outcomes: Vec<serde_json::Value> = r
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
                "index": r.index,
                "seed": r.seed,
                "success": r.success(),
                "end": end_text(&r.end),
                "sim_s": r.sim_s,
                "wall_s": r.wall_s,
                "samples": samples,
                "outcomes": outcomes,
            })
        })
        .collect();
    json!({
        "task": args.task.display().to_string(),
        "seed": report.options.seed,
        "variants": report.options.variants,
        "jobs": report.options.jobs,
        "until_s": report.options.until,
        "wall_s": report.wall_s,
        "successes": report.successes(),
        "rate": report.rate(),
        "wilson95": [lo, hi],
        "per_outcome": per_outcome(report),
        "worst": report.worst().map(|w| json!({
            "index": w.index,
            "seed": w.seed,
            "replay": replay(&args.task, w),
        })),
        "runs": runs,
    })
}

pub fn run(args: &SweepArgs) -> Result<ExitCode> {
    if !(args.until.is_finite() && args.until > 0.0) {
        return Err(miette!("--until must be a positive number of seconds"));
    }
    if args.variants == 0 {
        return Err(miette!("--variants must be at least 1"));
    }
    if args.jobs == Some(0) {
        return Err(miette!("--jobs must be at least 1"));
    }
    let scenario = load_scenario(args)?;
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    let options = SweepOptions {
        variants: args.variants,
        seed: args.seed,
        jobs,
        until: args.until,
    };
    let task_path = args.task.clone();
    let make_task = move || {
        load_task(&task_path)
            .map(|l| l.task)
            .map_err(|e| e.to_string())
    };
    let quiet = args.quiet;
    let on_done = move |r: &VariantRun| {
        if !quiet {
            eprintln!(
                "variant {:>4}: {} ({}, {:.1} s wall)",
                r.index,
                if r.success() { "pass" } else { "FAIL" },
                end_text(&r.end),
                r.wall_s
            );
        }
    };
    let report = sweep(&make_task, &scenario, options, &on_done);
    out!("{}", summary(args, &report));
    if let Some(path) = &args.out {
        let text = serde_json::to_string_pretty(&to_json(args, &report)).into_diagnostic()?;
        std::fs::write(path, text + "\n")
            .map_err(|e| miette!("cannot write {}: {e}", path.display()))?;
        outln!("results: {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
