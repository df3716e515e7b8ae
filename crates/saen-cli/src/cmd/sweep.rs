//! `saen sweep`: N variants of a task's scenario in parallel, judged by the
//! scenario's outcomes (the work is `saen_sim::sweep`; this module wires
//! arguments, output and the JSON file). Also the two hooks `saen run` uses:
//! replaying a variant and recording outcomes.

use std::path::PathBuf;
use std::process::ExitCode;

use miette::{IntoDiagnostic, Result, miette};
use saen_sim::Scenario;
use saen_sim::sweep::{
    Outcomes, SweepError, SweepOptions, VariantRun, check_sweepable, end_text, sweep,
};
use saen_task::TaskError;
use saen_task::file::load_task;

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
            "{}",
            SweepError::NoScenario {
                task: args.task.clone()
            }
        ));
    };
    let scenario = Scenario::load(&path).map_err(|e| miette!("{e}"))?;
    if let Some(warning) = check_sweepable(&scenario, &path).map_err(|e| miette!("{e}"))? {
        eprintln!("{warning}");
    }
    Ok(scenario)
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
    out!("{}", report.text(&args.task));
    if let Some(path) = &args.out {
        let text = serde_json::to_string_pretty(&report.to_json(&args.task)).into_diagnostic()?;
        std::fs::write(path, text + "\n")
            .map_err(|e| miette!("cannot write {}: {e}", path.display()))?;
        outln!("results: {}", path.display());
    }
    Ok(ExitCode::SUCCESS)
}
