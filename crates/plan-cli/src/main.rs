//! `plan`: PLAN models from CSV files on the command line.
//!
//! ```text
//! plan fit --data train.csv --target label --out model.plan
//! plan evaluate --model model.plan --data test.csv --target label
//! plan explain --model model.plan --png weights.png
//! ```
//!
//! Every failure is one line on stderr (`plan: error: …`, naming the file,
//! line and column or the option at fault) and a non-zero exit code.

mod cli;
mod commands;
mod error;
mod paths;
mod progress;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = cli::Cli::parse();
    match commands::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.is_broken_pipe() => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("plan: error: {e}");
            ExitCode::FAILURE
        }
    }
}
