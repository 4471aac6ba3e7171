//! The `sweep` binary: parses the command line and maps the one `Result` to an exit code.

use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = sweep::cli::Cli::parse();
    match sweep::cli::dispatch(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
