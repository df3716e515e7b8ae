//! `saen plot`: every plot of a run record, as PNG and SVG.

use miette::{Result, miette};
use saen_record::{Record, RecordEnd};

use crate::args::PlotArgs;

pub fn run(args: &PlotArgs) -> Result<()> {
    let record = Record::read(&args.record).map_err(|e| miette!("{e}"))?;
    if let RecordEnd::Cut { last_t, reason, .. } = &record.end {
        eprintln!(
            "{}: the file was cut after t = {last_t:.3} s ({reason}); plotting what is there",
            args.record.display()
        );
    }
    for s in &record.skipped {
        eprintln!(
            "{}: skipped a corrupt part: {s}; plotting the rest",
            args.record.display()
        );
    }
    let files = saen_record::plot(&record, &args.out).map_err(|e| miette!("{e}"))?;
    for file in files {
        outln!("{}", file.display());
    }
    // Plots drawn without the messages that did not decode would look
    // like a run that did nothing: say so, and fail (issue 15).
    if record.undecoded > 0 {
        return Err(miette!(
            "{}: {} message(s) did not decode (wrong types or empty payloads); the plots miss them",
            args.record.display(),
            record.undecoded
        ));
    }
    Ok(())
}
