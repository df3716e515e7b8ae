//! `saen run`: a task in the embedded simulator (or, with `--hardware`, on a servo bus), with
//! a progress line, an optional run record and plots, and a summary at the end. The loop
//! itself is `saen_session::run_session`; this module loads files and wires observers.

mod hardware;
mod live;
mod metrics;
mod scan;

use std::path::PathBuf;
use std::process::ExitCode;

use miette::{IntoDiagnostic, Result, miette};
use saen_config::Diagnostics;
use saen_record::RunInfo;
use saen_session::{
    Observer, Pacing, Progress, Recording, SessionEnd, SessionOptions, StopFlag, run_session,
};
use saen_sim::sweep::OutcomeJudge;
use saen_sim::{Scenario, Sim, SimConfig, SimPlant};
use saen_task::TaskError;
use saen_task::file::load_task;
use saen_task::runner::{Runner, RunnerOptions};
use saen_touch::SensorConfig;

use crate::args::RunArgs;
use metrics::SimObserver;
use scan::SeenScan;

fn load_task_file(args: &RunArgs) -> Result<saen_task::Task> {
    let loaded = match load_task(&args.task) {
        Ok(l) => l,
        Err(TaskError::File { diagnostics }) => return Err(miette!("{diagnostics}")),
        Err(e) => return Err(miette!("{e}")),
    };
    if !loaded.warnings.is_empty() {
        let w = Diagnostics {
            source: loaded.source.clone(),
            items: loaded.warnings.clone(),
        };
        eprintln!("{w}");
    }
    Ok(loaded.task)
}

fn load_scenario(args: &RunArgs, task: &saen_task::Task) -> Result<Scenario> {
    let scenario_path = args.scenario.clone().or_else(|| task.scenario.clone());
    let scenario = match &scenario_path {
        Some(p) => Scenario::load(p).map_err(|e| miette!("{e}"))?,
        None => Scenario::robot_only(task.robot.name()),
    };
    let names: Vec<&str> = task.states.iter().map(|s| s.name.as_str()).collect();
    if let Some(u) = scenario.unknown_states(&names).first() {
        return Err(miette!(
            "{}: {u}",
            scenario_path.unwrap_or_default().display()
        ));
    }
    Ok(scenario)
}

/// Where the record goes: `--record`, else `<plots>/run.mcap` with `--plots`.
fn record_path(args: &RunArgs) -> Result<Option<PathBuf>> {
    if let Some(dir) = &args.plots {
        std::fs::create_dir_all(dir).into_diagnostic()?;
    }
    Ok(args
        .record
        .clone()
        .or_else(|| args.plots.as_ref().map(|d| d.join("run.mcap"))))
}

fn session_options(args: &RunArgs, pacing: Pacing) -> SessionOptions {
    SessionOptions {
        until: args.until,
        pacing,
        stop: StopFlag::ctrl_c(),
    }
}

pub fn run(args: &RunArgs) -> Result<ExitCode> {
    if !(args.until.is_finite() && args.until > 0.0) {
        return Err(miette!("--until must be a positive number of seconds"));
    }
    let task = load_task_file(args)?;
    if args.hardware.is_some() {
        return hardware::run(args, task);
    }
    let scenario = load_scenario(args, &task)?;
    let scenario = super::sweep::variant_for_run(scenario, args.variant, args.seed);
    let judge = OutcomeJudge::new(&scenario).map_err(|e| miette!("{e}"))?;
    let sim = Sim::new(&task.robot, &scenario, SimConfig::default()).map_err(|e| miette!("{e}"))?;
    let plant = SimPlant::new(sim, &SensorConfig::default()).map_err(|e| miette!("{e}"))?;
    // The session runs on the plant wrapped so that the scan the runner reads is kept for
    // `/saen/skin` (asking the sensor again would advance its clock).
    let mut plant = SeenScan::new(plant);
    let record_path = record_path(args)?;
    let mut info = RunInfo::from_task(&task);
    info.base_in_world = plant.plant.sim().base_pose();
    info.scenario = Some(scenario.name.clone());
    let live = live::start(args.live, &task)?;
    let mut runner =
        Runner::new(task, &mut plant, &RunnerOptions::default()).map_err(|e| miette!("{e}"))?;
    let recording = live::recording(record_path.as_deref(), live.as_ref(), &info, &runner)?;
    let mut sim_observer = SimObserver::new(recording, judge);
    let mut progress = Progress::new(&runner, args.until, args.quiet);
    let pacing = if args.realtime {
        Pacing::RealTime
    } else {
        Pacing::AsFastAsPossible
    };
    let observers: &mut [&mut dyn Observer<SeenScan<SimPlant>>] =
        &mut [&mut progress, &mut sim_observer];
    let end = run_session(
        &mut runner,
        &mut plant,
        &session_options(args, pacing),
        observers,
    )
    .map_err(|e| miette!("{e}"))?;
    out!(
        "{}",
        saen_session::summary::text(
            &runner,
            &end,
            sim_observer.metrics.last(),
            &saen_sim::contact_summary(&plant.plant),
            "simulated"
        )
    );
    if let Some(outcomes) = sim_observer
        .outcomes
        .as_ref()
        .filter(|o| !o.items.is_empty())
    {
        out!("{outcomes}");
    }
    live::finish(live);
    let summary = sim_observer
        .recording
        .as_ref()
        .and_then(Recording::summary)
        .filter(|_| record_path.is_some());
    finish(args, &end, summary, record_path.as_deref())
}

/// Prints the record line, draws plots, and turns the end into an exit code.
fn finish(
    args: &RunArgs,
    end: &SessionEnd,
    summary: Option<&saen_record::RecordSummary>,
    record_path: Option<&std::path::Path>,
) -> Result<ExitCode> {
    if let Some(s) = summary {
        outln!(
            "record: {} ({} messages, {} chunks)",
            s.path.display(),
            s.messages,
            s.chunks
        );
    }
    if let (Some(dir), Some(path)) = (&args.plots, record_path) {
        let files = saen_record::plot_record(path, dir).map_err(|e| miette!("{e}"))?;
        outln!("plots: {} files in {}", files.len(), dir.display());
    }
    Ok(if let Some(e) = &end.failure {
        // The summary (stdout) says how the run ended; the error is an error.
        eprintln!("error: the run stopped: {e}");
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}
