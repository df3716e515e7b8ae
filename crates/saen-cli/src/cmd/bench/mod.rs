//! `saen bench`: median time per call of saen's hot paths, as text or JSON.

mod control;

use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

use miette::{IntoDiagnostic, Result, miette};
use nalgebra::DMatrix;
use saen_model::{Kinematics, workload};
use serde_json::json;

use crate::args::{BenchArgs, BenchTarget};
use crate::parse;

/// The number of calls of `f` that take about `seconds` (after 20 ms of
/// warm-up calls).
fn batch_size(seconds: f64, f: &mut impl FnMut()) -> u64 {
    let start = Instant::now();
    let mut calls = 0u64;
    while start.elapsed().as_micros() < 20_000 {
        f();
        calls += 1;
    }
    let per_call = start.elapsed().as_secs_f64() / calls as f64;
    ((seconds / per_call) as u64).max(1)
}

/// Per-call ns of one batch of `batch` calls.
fn time_batch(batch: u64, f: &mut impl FnMut()) -> f64 {
    let t = Instant::now();
    for _ in 0..batch {
        f();
    }
    t.elapsed().as_secs_f64() * 1e9 / batch as f64
}

/// (median, p10, p90) of `xs` (sorted in place; `xs` non-empty).
fn quantiles(xs: &mut [f64]) -> (f64, f64, f64) {
    xs.sort_by(f64::total_cmp);
    let at = |p: f64| xs[((xs.len() - 1) as f64 * p).round() as usize];
    (at(0.5), at(0.1), at(0.9))
}

/// Times `f` in `samples` batches sized to ~2 ms each; returns per-call ns
/// (median, p10, p90) over the batches.
fn time_calls(samples: usize, mut f: impl FnMut()) -> (f64, f64, f64) {
    let batch = batch_size(0.002, &mut f);
    let mut ns: Vec<f64> = (0..samples.max(1))
        .map(|_| time_batch(batch, &mut f))
        .collect();
    quantiles(&mut ns)
}

/// The 1, 5 and 15 minute load averages (Linux), recorded with every
/// measurement: the machine is shared.
fn load_average() -> Option<[f64; 3]> {
    let s = std::fs::read_to_string("/proc/loadavg").ok()?;
    let mut it = s.split_whitespace().map(|v| v.parse::<f64>().ok());
    Some([it.next()??, it.next()??, it.next()??])
}

pub fn run(args: &BenchArgs) -> Result<()> {
    if (args.baseline || args.stages) && !matches!(args.what, BenchTarget::Control) {
        return Err(miette!(
            "--baseline and --stages apply to `saen bench control` only"
        ));
    }
    let robot = parse::robot(&args.robot)?;
    let mut results = Vec::new();
    // A touch scan has no point count: measure it once, reporting the taxels.
    let counts: Vec<usize> = match args.what {
        BenchTarget::Touch => vec![robot.hand.taxels.len()],
        _ => args.points.clone(),
    };
    for &n in &counts {
        let (median, p10, p90) = match args.what {
            BenchTarget::Kinematics => {
                let points = workload::spread_points(&robot, n);
                let mut kin = Kinematics::new(Arc::clone(&robot.model));
                let q: Vec<f64> = robot.model.neutral_dofs().iter().map(|v| v + 0.1).collect();
                let mut jac = DMatrix::zeros(6 * n, robot.model.dof());
                let mut err = None;
                let r = time_calls(args.samples, || {
                    if let Err(e) = kin
                        .update(black_box(&q))
                        .and_then(|()| kin.stacked_jacobian_into(&points, &mut jac))
                    {
                        err = Some(e);
                    }
                    black_box(&jac);
                });
                if let Some(e) = err {
                    return Err(miette!("{e}"));
                }
                r
            }
            BenchTarget::Touch => {
                let mut reads = saen_touch::TouchReadouts::new(
                    &robot.hand,
                    saen_touch::ReadoutConfig::default(),
                )
                .map_err(|e| miette!("{e}"))?;
                let frame = saen_touch::workload::busy_frame(robot.hand.taxels.len());
                let mut err = None;
                let r = time_calls(args.samples, || {
                    if let Err(e) = reads.update(black_box(&frame)) {
                        err = Some(e.to_string());
                    }
                });
                if let Some(e) = err {
                    return Err(miette!("{e}"));
                }
                r
            }
            BenchTarget::Control => {
                let (entry, text) = control::control(args, &robot, n)?;
                results.push(entry);
                if !args.json {
                    out!("{text}");
                }
                continue;
            }
        };
        let key = if matches!(args.what, BenchTarget::Touch) {
            "taxels"
        } else {
            "points"
        };
        results.push(json!({ key: n, "median_ns": median, "p10_ns": p10, "p90_ns": p90 }));
        if !args.json {
            outln!(
                "{:?} on {} ({} DOF), {} = {n:>3}: median {:>8.0} ns  (p10 {:.0}, p90 {:.0})",
                args.what,
                robot.name(),
                robot.model.dof(),
                if key == "taxels" { "taxels" } else { "N" },
                median,
                p10,
                p90
            );
        }
    }
    let report = json!({
        "bench": format!("{:?}", args.what).to_lowercase(),
        "robot": robot.name(),
        "dof": robot.model.dof(),
        "samples": args.samples,
        "load_average": load_average(),
        "results": results,
    });
    if !args.json
        && let Some([a, b, c]) = load_average()
    {
        outln!("load average {a:.2} {b:.2} {c:.2}");
    }
    if let Some(path) = &args.out {
        std::fs::write(
            path,
            serde_json::to_string_pretty(&report).into_diagnostic()?,
        )
        .into_diagnostic()?;
    }
    if args.json {
        parse::print_json(&report)?;
    }
    Ok(())
}
