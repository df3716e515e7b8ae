//! One module per subcommand.

mod bench;
mod check;
mod emulate;
mod graph;
mod jacobian;
mod model;
mod plot;
mod replay;
mod run;
mod solve;
mod sweep;
mod touch;

use std::process::ExitCode;

use miette::Result;

use crate::args::Command;

/// Runs a subcommand; the exit code is the command's verdict.
pub fn run(command: Command) -> Result<ExitCode> {
    match command {
        Command::Run(a) => run::run(&a),
        Command::Model(a) => model::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Jacobian(a) => jacobian::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Bench(a) => bench::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Check(a) => check::run(&a),
        Command::Graph(a) => graph::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Touch(a) => touch::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Solve(a) => solve::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Plot(a) => plot::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Emulate(a) => emulate::run(&a).map(|()| ExitCode::SUCCESS),
        Command::Sweep(a) => sweep::run(&a),
        Command::Replay(a) => replay::run(&a),
    }
}
