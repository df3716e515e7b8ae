//! Writes the synthetic scissors-like run of the tests to a record and plots it:
//! `cargo run -p saen-record --example synthetic_run -- out/run.mcap out/plots [cycles]`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../tests/saen_record/synthetic.rs"]
mod synthetic;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    // Output paths are explicit: a default would drop generated files into the work tree.
    let (Some(record), Some(plots)) = (args.next(), args.next()) else {
        return Err("usage: synthetic_run <record.mcap> <plots-dir> [cycles]".into());
    };
    let cycles = match args.next() {
        Some(c) => c.parse().map_err(|e| format!("cycles `{c}`: {e}"))?,
        None => 800,
    };
    synthetic::Synthetic::new(cycles).write(
        record.as_ref(),
        saen_record::RecordConfig::default(),
        true,
    );
    for file in saen_record::plot_record(&record, &plots)? {
        println!("{}", file.display());
    }
    Ok(())
}
