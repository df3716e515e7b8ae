//! Parsing command-line values (comma-separated numbers) and loading robots.

use miette::{IntoDiagnostic, Result, miette};
use saen_model::Robot;

/// Parses `a,b,c` into numbers, rejecting non-finite ones.
pub fn numbers(text: &str, what: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .enumerate()
        .map(|(i, s)| {
            let v: f64 = s
                .parse()
                .map_err(|_| miette!("{what}: entry {} (`{s}`) is not a number", i + 1))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(miette!("{what}: entry {} (`{s}`) is not finite", i + 1))
            }
        })
        .collect()
}

/// Loads a robot by name or path, errors as diagnostics.
pub fn robot(name: &str) -> Result<Robot> {
    Robot::load(name).map_err(|e| miette!("{e}"))
}

/// Pretty JSON to stdout.
pub fn print_json(value: &serde_json::Value) -> Result<()> {
    let s = serde_json::to_string_pretty(value).into_diagnostic()?;
    outln!("{s}");
    Ok(())
}
