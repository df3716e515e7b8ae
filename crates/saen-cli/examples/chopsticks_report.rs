//! Measures a chopsticks run record (issue 7): open/close cycles, the tip gap
//! per cycle, whether a stick left the hand, and how long after the tips
//! closed on the sponge the pick was detected.
//!
//! ```text
//! saen run tasks/chopsticks.toml --until 40 --record /tmp/c.mcap
//! cargo run --release -p saen-cli --example chopsticks_report -- /tmp/c.mcap
//! ```
//!
//! It reads the metrics of `chopsticks.scenario.toml` (`tip_gap_m`,
//! `sponge_picked`, `upper_offset_m`, `lower_offset_m`) and the State
//! transitions (`open`, `close`). Metrics are recorded when they change, so
//! each is a step function of time here. `--dump` also prints every metric
//! change and the object positions every 0.25 s (`CHOPSTICKS_DUMP_DT`);
//! `--contacts T0 T1` every hand contact with a stick between T0 and T1 s.

use std::process::ExitCode;

use saen_record::Record;

/// A stick farther than this from its held pose (relative to the palm) is
/// counted as dropped (m).
const DROP: f64 = 0.02;

fn series(rec: &Record, name: &str) -> Vec<(f64, f64)> {
    rec.metrics
        .iter()
        .filter(|m| m.name == name)
        .map(|m| (m.t, m.value))
        .collect()
}

/// Minimum and maximum of a step-function series over `[t0, t1)`, including
/// the value holding at `t0`.
fn range(s: &[(f64, f64)], t0: f64, t1: f64) -> Option<(f64, f64)> {
    let before = s.iter().rev().find(|(t, _)| *t <= t0).map(|(_, v)| *v);
    let inside = s
        .iter()
        .filter(|(t, _)| *t > t0 && *t < t1)
        .map(|(_, v)| *v);
    let all: Vec<f64> = before.into_iter().chain(inside).collect();
    if all.is_empty() {
        return None;
    }
    let lo = all.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some((lo, hi))
}

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: chopsticks_report <run.mcap>");
        return ExitCode::FAILURE;
    };
    let rec = match Record::read(&path) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{path}: {e}");
            return ExitCode::FAILURE;
        }
    };
    // `--contacts T0 T1`: every hand contact with a stick between T0 and T1
    // (s), world frame (link, point, normal, force).
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "--contacts") {
        let t0: f64 = args.get(k + 1).and_then(|s| s.parse().ok()).unwrap_or(0.0);
        let t1: f64 = args
            .get(k + 2)
            .and_then(|s| s.parse().ok())
            .unwrap_or(f64::MAX);
        for c in rec.contacts.iter().filter(|c| c.t >= t0 && c.t <= t1) {
            for p in c
                .contacts
                .iter()
                .filter(|p| p.other.starts_with("chopstick"))
            {
                println!(
                    "contact {:8.3} {} {} f {:.3} N p [{:.4}, {:.4}, {:.4}] n [{:.2}, {:.2}, {:.2}]",
                    c.t,
                    p.link,
                    p.other,
                    p.force,
                    p.point[0],
                    p.point[1],
                    p.point[2],
                    p.normal[0],
                    p.normal[1],
                    p.normal[2]
                );
            }
        }
    }
    if std::env::args().any(|a| a == "--dump") {
        // Every metric change and the objects every 0.25 s, for tuning.
        for m in &rec.metrics {
            println!("metric {:8.3} {} {:.4}", m.t, m.name, m.value);
        }
        let dt: f64 = std::env::var("CHOPSTICKS_DUMP_DT")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(0.25);
        let mut next = 0.0;
        for j in &rec.joints {
            if j.t + 1e-9 < next {
                continue;
            }
            next = j.t + 0.5;
            let q: Vec<String> = j.position.iter().map(|x| format!("{x:.4}")).collect();
            println!("q {:8.3} {}", j.t, q.join(","));
        }
        let palm = rec.header.base_in_world.to_isometry();
        let mut next = 0.0;
        for o in &rec.objects {
            if o.t + 1e-9 < next {
                continue;
            }
            next = o.t + dt;
            for b in &o.bodies {
                let p = b.position;
                println!(
                    "body {:8.3} {} [{:.4}, {:.4}, {:.4}]",
                    o.t, b.name, p[0], p[1], p[2]
                );
                // A stick's ends (±0.22 m along body z) in the palm frame.
                if b.name.starts_with("chopstick") {
                    let body = saen_record::PoseRecord {
                        position: b.position,
                        orientation: b.orientation,
                    }
                    .to_isometry();
                    let in_palm = palm.inverse() * body;
                    let end = |z: f64| in_palm * nalgebra::Point3::new(0.0, 0.0, z);
                    let (r, t) = (end(-0.22), end(0.22));
                    println!(
                        "ends {:8.3} {} rear [{:.4}, {:.4}, {:.4}] tip [{:.4}, {:.4}, {:.4}] (palm frame)",
                        o.t, b.name, r.x, r.y, r.z, t.x, t.y, t.z
                    );
                }
            }
        }
    }
    let end = rec
        .transitions
        .iter()
        .map(|t| t.t)
        .chain(rec.metrics.iter().map(|m| m.t))
        .fold(0.0, f64::max);
    let gap = series(&rec, "tip_gap_m");
    let opens: Vec<f64> = rec
        .transitions
        .iter()
        .filter(|t| t.to == "open")
        .map(|t| t.t)
        .collect();
    let closes: Vec<(f64, String, String)> = rec
        .transitions
        .iter()
        .filter(|t| t.from == "close")
        .map(|t| (t.t, t.to.clone(), t.event.clone()))
        .collect();
    let close_starts: Vec<f64> = rec
        .transitions
        .iter()
        .filter(|t| t.to == "close")
        .map(|t| t.t)
        .collect();

    // A cycle: one `open` then the `close` after it, ended by the next open.
    println!("cycle  open at   max gap (open)   min gap (close)   close ended by");
    let mut full = 0;
    for (k, t_open) in opens.iter().enumerate() {
        let Some(t_close) = close_starts.iter().copied().find(|t| t > t_open) else {
            break;
        };
        let t_next = opens.get(k + 1).copied().unwrap_or(end);
        let Some((_, hi)) = range(&gap, *t_open, t_close) else {
            continue;
        };
        let (lo, _) = range(&gap, t_close, t_next).unwrap_or((f64::NAN, f64::NAN));
        let ended = closes
            .iter()
            .find(|(t, _, _)| *t > t_close - 1e-9)
            .map_or("(run ended)".to_string(), |(_, _, e)| e.clone());
        if opens.get(k + 1).is_some() {
            full += 1;
        }
        println!(
            "{:>5}  {:>7.3}  {:>11.1} mm  {:>12.1} mm     {}",
            k + 1,
            t_open,
            hi * 1e3,
            lo * 1e3,
            ended
        );
    }
    println!("complete open/close cycles: {full}");

    let t_hold = rec
        .transitions
        .iter()
        .find(|t| t.to == "hold")
        .map_or(0.0, |t| t.t);
    for name in ["upper_offset_m", "lower_offset_m"] {
        let s = series(&rec, name);
        let worst = s
            .iter()
            .filter(|(t, _)| *t >= t_hold)
            .map(|(_, v)| *v)
            .fold(0.0, f64::max);
        // First time the stick is farther than DROP from where it was put
        // (also before `hold`: the operator lets go during States 2 and 3).
        let first = s.iter().find(|(_, v)| *v > DROP).map(|(t, _)| *t);
        println!(
            "{name}: worst {:.1} mm after `hold`; {}",
            worst * 1e3,
            first.map_or("never dropped".to_string(), |t| format!(
                "dropped (> {:.0} mm) at {t:.3} s",
                DROP * 1e3
            ))
        );
    }

    // Pick: the first time the sponge touches both sticks, and the first
    // close ended by the index-tip force after it.
    let picked = series(&rec, "sponge_picked");
    match picked.iter().find(|(_, v)| *v > 0.5) {
        Some((t_touch, _)) => {
            let det = closes
                .iter()
                .find(|(t, _, e)| *t >= *t_touch && e.starts_with("ReachedToForce"));
            match det {
                Some((t_det, _, e)) => println!(
                    "sponge: both tips on it at {t_touch:.3} s, detected ({e}) at {t_det:.3} s: latency {:.3} s",
                    t_det - t_touch
                ),
                None => println!("sponge: both tips on it at {t_touch:.3} s, never detected"),
            }
        }
        None => println!("sponge: never touched by both sticks"),
    }
    ExitCode::SUCCESS
}
