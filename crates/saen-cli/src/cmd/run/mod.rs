//! `saen run`: a task in the embedded simulator, with a progress line, an
//! optional run record and plots, and a summary at the end.

mod metrics;
mod record;
mod scan;
mod summary;

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};
use miette::{IntoDiagnostic, Result, miette};
use saen_model::config::Diagnostics;
use saen_sim::{Scenario, Sim, SimConfig, SimPlant};
use saen_task::TaskError;
use saen_task::file::load_task;
use saen_task::plant::Plant;
use saen_task::runner::{CycleOutcome, RunEnd, Runner, RunnerOptions};
use saen_touch::SensorConfig;

use crate::args::RunArgs;
use record::Recording;

fn load(args: &RunArgs) -> Result<(saen_task::Task, Scenario)> {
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
    let task = loaded.task;
    let scenario_path = args.scenario.clone().or_else(|| task.scenario.clone());
    let scenario = match &scenario_path {
        Some(p) => Scenario::load(p).map_err(|e| miette!("{e}"))?,
        None => Scenario::robot_only(task.robot.name()),
    };
    Ok((task, scenario))
}

/// Shows sim time, State, E, watched forces and the real-time factor.
fn progress(quiet: bool, until: f64) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new((until * 1000.0) as u64);
    let style = ProgressStyle::with_template("{bar:24} {msg}")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar
}

pub fn run(args: &RunArgs) -> Result<ExitCode> {
    if !(args.until.is_finite() && args.until > 0.0) {
        return Err(miette!("--until must be a positive number of seconds"));
    }
    let (task, scenario) = load(args)?;
    let sim = Sim::new(&task.robot, &scenario, SimConfig::default()).map_err(|e| miette!("{e}"))?;
    let mut plant = SimPlant::new(sim, &SensorConfig::default()).map_err(|e| miette!("{e}"))?;
    let record_path: Option<PathBuf> = args
        .record
        .clone()
        .or_else(|| args.plots.as_ref().map(|d| d.join("run.mcap")));
    if let Some(dir) = &args.plots {
        std::fs::create_dir_all(dir).into_diagnostic()?;
    }
    let live = match args.live {
        Some(addr) => Some(record::start_live(addr, &task)?),
        None => None,
    };
    let mut recording = match (&record_path, &live) {
        (None, None) => None,
        (p, l) => Some(Recording::create(
            p.as_deref(),
            l.as_ref(),
            &task,
            &scenario,
            &plant,
        )?),
    };
    let mut runner =
        Runner::new(task, &mut plant, &RunnerOptions::default()).map_err(|e| miette!("{e}"))?;
    let watched = metrics::Watched::new(&runner);

    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = Arc::clone(&stop);
        // A second handler cannot be installed (tests call this twice): then
        // Ctrl-C simply kills the process, and the record keeps its chunks.
        let _ = ctrlc::set_handler(move || stop.store(true, Ordering::SeqCst));
    }
    let bar = progress(args.quiet, args.until);
    let wall = Instant::now();
    let mut end = RunEnd::TimeLimit;
    let mut failure = None;
    let mut written = 0;
    let mut metrics = metrics::Metrics::default();
    let mut k: u64 = 0;
    let mut seen = scan::Seen::default();
    loop {
        if stop.load(Ordering::SeqCst) {
            end = RunEnd::Interrupted;
            break;
        }
        if runner.time() >= args.until - 1e-9 {
            break;
        }
        let outcome = runner.step(&mut scan::SeenScan {
            plant: &mut plant,
            seen: &mut seen,
        });
        k += 1;
        if let Some(rec) = recording.as_mut() {
            rec.cycle(&runner, &plant, &watched, &mut written, k)?;
            rec.skin(runner.time(), &seen)?;
            metrics.update(plant.time(), plant.sim(), |t, n, v| rec.metric(t, n, v))?;
        } else {
            metrics.update(plant.time(), plant.sim(), |_, _, _| Ok(()))?;
        }
        match outcome {
            Ok(CycleOutcome::Finished) => {
                end = RunEnd::Terminal(runner.current());
                break;
            }
            Ok(CycleOutcome::Running) => {}
            Err(e) => {
                failure = Some(e.to_string());
                break;
            }
        }
        if k.is_multiple_of(20) {
            let rtf = plant.time() / wall.elapsed().as_secs_f64().max(1e-9);
            bar.set_position((plant.time() * 1000.0) as u64);
            bar.set_message(watched.progress_line(&runner, rtf));
        }
        if args.realtime {
            let ahead = plant.time() - wall.elapsed().as_secs_f64();
            if ahead > 0.0 {
                std::thread::sleep(Duration::from_secs_f64(ahead));
            }
        }
    }
    bar.finish_and_clear();
    let wall_s = wall.elapsed().as_secs_f64();
    let record_summary = match recording {
        Some(rec) => Some(rec.finish()?),
        None => None,
    };
    let live_summary = live.map(saen_live::Live::finish);
    print!(
        "{}",
        summary::text(
            &runner,
            &end,
            failure.as_deref(),
            plant.time(),
            wall_s,
            &metrics
        )
    );
    if let Some(s) = &live_summary {
        println!(
            "live: {} messages queued, {} dropped (oldest first, publisher behind), {} published, {} skin images, {} subscriptions",
            s.queued, s.dropped, s.published, s.skin_images, s.subscriptions
        );
    }
    if let Some(s) = record_summary.as_ref().filter(|_| record_path.is_some()) {
        println!(
            "record: {} ({} messages, {} chunks)",
            s.path.display(),
            s.messages,
            s.chunks
        );
    }
    if let (Some(dir), Some(path)) = (&args.plots, &record_path) {
        let files = saen_record::plot_record(path, dir).map_err(|e| miette!("{e}"))?;
        println!("plots: {} files in {}", files.len(), dir.display());
    }
    Ok(if failure.is_some() {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}
