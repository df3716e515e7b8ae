//! `saen`: the command-line front end. Thin: parses arguments (all in
//! [`args`]), calls the library crates, prints text or JSON.

mod args;
#[macro_use]
mod out;
mod cmd;
mod parse;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    // Unwrapped lines keep `file:line:col: …` messages whole for editors and grep.
    let _ = miette::set_hook(Box::new(|_| {
        Box::new(miette::MietteHandlerOpts::new().wrap_lines(false).build())
    }));
    let cli = args::Cli::parse();
    match cmd::run(cli.command) {
        Ok(code) => code,
        Err(report) => {
            eprintln!("{report:?}");
            ExitCode::FAILURE
        }
    }
}
