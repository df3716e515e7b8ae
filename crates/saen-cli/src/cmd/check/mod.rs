//! `saen check`: validate a file without running it — a task file (and the
//! scenario it names), a scenario, a hand description, a URDF or touch
//! settings, recognised by [`kind::detect`] — or every such file in a folder.
//! Every problem at once; exit 1 when any file has an error.

mod kind;
mod other;
mod scenario;
mod task;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use miette::{IntoDiagnostic, Result};

use crate::args::CheckArgs;
use kind::FileKind;

/// What checking one file found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// No errors (warnings may have been printed).
    Ok,
    /// At least one error was printed.
    Errors,
}

pub fn run(args: &CheckArgs) -> Result<ExitCode> {
    if !args.task.is_dir() {
        return Ok(exit(check_file(&args.task)));
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(&args.task)
        .into_diagnostic()?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    let (mut ok, mut bad, mut skipped) = (0, 0, 0);
    for f in &files {
        let is_saen_file = f.extension().is_some_and(|e| e == "toml" || e == "urdf");
        if !is_saen_file {
            eprintln!("{}: skipped (not a .toml or .urdf file)", f.display());
            skipped += 1;
            continue;
        }
        match check_file(f) {
            Verdict::Ok => ok += 1,
            Verdict::Errors => bad += 1,
        }
    }
    outln!(
        "{}: {} file(s) checked: {ok} ok, {bad} with errors; {skipped} skipped",
        args.task.display(),
        ok + bad
    );
    Ok(exit(if bad > 0 {
        Verdict::Errors
    } else {
        Verdict::Ok
    }))
}

fn exit(v: Verdict) -> ExitCode {
    match v {
        Verdict::Errors => ExitCode::FAILURE,
        Verdict::Ok => ExitCode::SUCCESS,
    }
}

/// Checks one file as the kind it is; prints its verdict.
pub fn check_file(path: &Path) -> Verdict {
    let text = match saen_config::read_text(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: cannot read `{}`: {e}", path.display());
            return Verdict::Errors;
        }
    };
    match kind::detect(path, &text) {
        Some(FileKind::Task) => task::check(path),
        Some(FileKind::Scenario) => scenario::check(path),
        Some(k @ (FileKind::Hand | FileKind::Urdf)) => other::robot(path, k),
        Some(FileKind::TouchSettings) => other::touch_settings(path, text),
        None => {
            eprintln!(
                "error: {}: not a file saen knows; expected {}",
                path.display(),
                kind::EXPECTED
            );
            Verdict::Errors
        }
    }
}
