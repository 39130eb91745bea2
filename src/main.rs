//! The `jamb` command line: one subcommand per file under `src/cli/`.

use std::process::ExitCode;

use clap::Parser;
use jamb::cli::Cli;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match jamb::cli::dispatch(cli) {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::from(2)
        }
    }
}
