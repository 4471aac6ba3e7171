//! Command-line types (clap) and dispatch.

use clap::{Parser, Subcommand};

/// Batch runner for sediment-core.
#[derive(Parser, Debug)]
#[command(name = "sweep", version)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Engine benchmarks.
    Bench(crate::bench::BenchArgs),
    /// Submit a sweep as a Slurm job array.
    Slurm(crate::slurm::SlurmArgs),
}

/// Runs the parsed command.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Bench(a) => crate::bench::run(&a),
        Command::Slurm(a) => crate::slurm::run(&a),
    }
}
