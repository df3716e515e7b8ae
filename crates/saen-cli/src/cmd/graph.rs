//! `saen graph`: the State network as DOT, Mermaid or SVG.

use miette::{IntoDiagnostic, Result, miette};
use saen_task::file::load_task;
use saen_task::graph::{GraphFormat, render};

use crate::args::{GraphArgs, GraphFormatArg};

pub fn run(args: &GraphArgs) -> Result<()> {
    let loaded = load_task(&args.task).map_err(|e| miette!("{e}"))?;
    let format = match args.format {
        GraphFormatArg::Dot => GraphFormat::Dot,
        GraphFormatArg::Mermaid => GraphFormat::Mermaid,
        GraphFormatArg::Svg => GraphFormat::Svg,
    };
    let text = render(&loaded.task, format);
    match &args.out {
        Some(path) => std::fs::write(path, text).into_diagnostic()?,
        None => out!("{text}"),
    }
    Ok(())
}
