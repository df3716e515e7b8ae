//! `saen bench control`: the full control cycle, optionally beside the
//! textbook baseline (`--baseline`) and stage by stage (`--stages`).
//!
//! The baseline runs in the same process on the same workload. Its batches
//! alternate with saen's, so that both see the same machine: on a shared,
//! loaded machine only such side-by-side ratios mean anything.

use std::fmt::Write as _;
use std::hint::black_box;

use miette::{Result, miette};
use saen_control::baseline::Textbook;
use saen_control::stages::Stage;
use saen_control::workload::{ControlWorkload, control_workload};
use saen_model::Robot;
use serde_json::{Value, json};

use super::{batch_size, quantiles, time_batch, time_calls};
use crate::args::BenchArgs;

/// Medians and spreads of saen's cycle and the baseline's, timed in
/// alternating batches, and of the per-pair ratio baseline / saen.
struct Paired {
    saen: (f64, f64, f64),
    baseline: (f64, f64, f64),
    ratio: (f64, f64, f64),
}

/// Times `a` and `b` in `samples` pairs of ~2 ms batches, `a` then `b`.
fn time_pairs(samples: usize, mut a: impl FnMut(), mut b: impl FnMut()) -> Paired {
    let (ba, bb) = (batch_size(0.002, &mut a), batch_size(0.002, &mut b));
    let (mut ta, mut tb, mut r) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..samples.max(1) {
        let x = time_batch(ba, &mut a);
        let y = time_batch(bb, &mut b);
        ta.push(x);
        tb.push(y);
        r.push(y / x);
    }
    Paired {
        saen: quantiles(&mut ta),
        baseline: quantiles(&mut tb),
        ratio: quantiles(&mut r),
    }
}

fn stats(s: (f64, f64, f64)) -> Value {
    json!({ "median_ns": s.0, "p10_ns": s.1, "p90_ns": s.2 })
}

/// One point count: the JSON entry and the text lines.
pub(super) fn control(args: &BenchArgs, robot: &Robot, n: usize) -> Result<(Value, String)> {
    let mut w = control_workload(robot, n).map_err(|e| miette!("{e}"))?;
    let mut err: Option<String> = None;
    let mut text = String::new();
    let head = format!(
        "Control on {} ({} DOF), N = {n:>3}",
        robot.name(),
        robot.model.dof()
    );
    let mut entry = if args.baseline {
        let mut base = Textbook::new(&w.controller);
        let ControlWorkload {
            controller,
            q,
            forces,
        } = &mut w;
        let mut base_err: Option<String> = None;
        let p = time_pairs(
            args.samples,
            || {
                if let Err(e) = controller.cycle(black_box(q), forces.as_slice()) {
                    err = Some(e.to_string());
                }
            },
            || {
                if let Err(e) = base.cycle(black_box(q), forces.as_slice()) {
                    base_err = Some(e.to_string());
                }
            },
        );
        if let Some(e) = base_err {
            return Err(miette!("baseline: {e}"));
        }
        let _ = writeln!(
            text,
            "{head}: saen median {:>8.0} ns (p10 {:.0}, p90 {:.0}) | textbook {:>8.0} ns (p10 {:.0}, p90 {:.0}) | textbook/saen {:.2}x (p10 {:.2}, p90 {:.2})",
            p.saen.0,
            p.saen.1,
            p.saen.2,
            p.baseline.0,
            p.baseline.1,
            p.baseline.2,
            p.ratio.0,
            p.ratio.1,
            p.ratio.2
        );
        json!({
            "points": n,
            "median_ns": p.saen.0, "p10_ns": p.saen.1, "p90_ns": p.saen.2,
            "baseline": stats(p.baseline),
            "ratio": p.ratio.0, "ratio_p10": p.ratio.1, "ratio_p90": p.ratio.2,
        })
    } else {
        let (median, p10, p90) = time_calls(args.samples, || {
            if let Err(e) = w.controller.cycle(black_box(&w.q), w.forces.as_slice()) {
                err = Some(e.to_string());
            }
        });
        let _ = writeln!(
            text,
            "{head}: median {median:>8.0} ns  (p10 {p10:.0}, p90 {p90:.0})"
        );
        json!({ "points": n, "median_ns": median, "p10_ns": p10, "p90_ns": p90 })
    };
    if let Some(e) = err {
        return Err(miette!("{e}"));
    }
    if args.stages {
        let stages = stage_times(args.samples, &mut w)?;
        for s in &stages {
            let _ = writeln!(
                text,
                "    {:<12} {:>8.0} ns  {:>7.0} flop  {:>6.2} GFLOP/s",
                s["stage"].as_str().unwrap_or(""),
                s["median_ns"].as_f64().unwrap_or(0.0),
                s["flops"].as_f64().unwrap_or(0.0),
                s["gflops"].as_f64().unwrap_or(0.0),
            );
        }
        entry["stages"] = Value::Array(stages);
    }
    Ok((entry, text))
}

/// Median time of each stage run alone (the tree QR as reduction + QR
/// minus reduction), with its flop count.
fn stage_times(samples: usize, w: &mut ControlWorkload) -> Result<Vec<Value>> {
    let ControlWorkload {
        controller,
        q,
        forces,
    } = w;
    controller
        .cycle(q, forces.as_slice())
        .map_err(|e| miette!("{e}"))?;
    let flops = controller.stage_flops();
    let mut times = Vec::new();
    for stage in Stage::ALL {
        let mut err = None;
        let (median, _, _) = time_calls(samples, || {
            if let Err(e) = controller.run_stage(stage, black_box(q), forces.as_slice()) {
                err = Some(e.to_string());
            }
        });
        if let Some(e) = err {
            return Err(miette!("{e}"));
        }
        times.push(median);
    }
    // Leave the controller as a whole cycle leaves it.
    controller
        .cycle(q, forces.as_slice())
        .map_err(|e| miette!("{e}"))?;
    let mut out = Vec::new();
    for (k, (stage, f)) in flops.iter().enumerate() {
        let (name, t) = match stage {
            Stage::ReductionAndTreeQr => ("tree_qr", (times[k] - times[k - 1]).max(0.0)),
            _ => (stage.as_str(), times[k]),
        };
        let gflops = if t > 0.0 { f / t } else { 0.0 };
        out.push(json!({ "stage": name, "median_ns": t, "flops": f, "gflops": gflops }));
    }
    Ok(out)
}
