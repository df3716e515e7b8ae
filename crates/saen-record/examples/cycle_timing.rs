//! Per-cycle timing of a hardware run from its record (docs/hardware.md, "Cycle timing"):
//! `cargo run --release -p saen-record --example cycle_timing -- run.mcap` prints, for
//! `cycle.read_ms`, `cycle.control_ms` and `cycle.write_ms`, the sample count, median, p99
//! and max, and the final `cycle.overruns`.

/// The `q`-quantile of sorted values (nearest rank).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    let rank = (q * sorted.len() as f64).ceil() as usize;
    sorted[rank.clamp(1, sorted.len()) - 1]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let Some(path) = std::env::args().nth(1) else {
        return Err("usage: cycle_timing <record.mcap>".into());
    };
    let rec = saen_record::Record::read(&path)?;
    for name in ["cycle.read_ms", "cycle.control_ms", "cycle.write_ms"] {
        let mut v: Vec<f64> = rec
            .metrics
            .iter()
            .filter(|m| m.name == name && m.value.is_finite())
            .map(|m| m.value)
            .collect();
        if v.is_empty() {
            println!("{name}: no samples");
            continue;
        }
        v.sort_by(f64::total_cmp);
        println!(
            "{name}: n {} median {:.3} ms p99 {:.3} ms max {:.3} ms",
            v.len(),
            quantile(&v, 0.5),
            quantile(&v, 0.99),
            v[v.len() - 1]
        );
    }
    let overruns = rec
        .metrics
        .iter()
        .rev()
        .find(|m| m.name == "cycle.overruns")
        .map(|m| m.value);
    match overruns {
        Some(n) => println!("cycle.overruns: {n}"),
        None => println!("cycle.overruns: no samples"),
    }
    Ok(())
}
