//! `sweep bench`: the engine benchmarks, two of them.
//!
//! - [`speed`] (`sweep bench`, or `sweep bench speed`): how fast the engine runs: the
//!   elastic gas, the standard scenes, cost against N.
//! - [`accuracy`] (`sweep bench accuracy`): run time against error of every numerical knob,
//!   measured against a converged reference.
//! - [`stress`] (`sweep bench stress`): extreme scenes with every invariant checked.
//! - [`sleep`] (`sweep bench sleep`): what skipping the bed's idle work saves and moves,
//!   against the committed converged [`reference`].
//! - [`checksum`] (`sweep bench checksum DIR`): what verifying the files' digests costs.
//!
//! This module owns only the command's shape (a subcommand, or the speed benchmark's own
//! flags when there is none) and the dispatch.

pub mod accuracy;
pub mod checksum;
pub mod feedback;
mod points;
pub mod reference;
pub mod sleep;
pub mod sleep_speed;
pub mod speed;
pub mod speed_target;
pub mod stress;

use anyhow::Result;

/// Arguments of `sweep bench`: a benchmark, or the speed benchmark's flags directly.
#[derive(clap::Args, Debug)]
#[command(
    args_conflicts_with_subcommands = true,
    after_help = "Examples:
  sweep bench --quick                      # speed figures (same as `sweep bench speed --quick`)
  sweep bench accuracy --quick             # run time against error, about 2 minutes
  sweep bench accuracy --json > acc.json   # the full accuracy benchmark (hours)
  sweep bench stress --long                # extreme scenes, invariants checked (minutes)
  sweep bench sleep --quick                # idle-work scheme off and on near threshold
  sweep bench checksum results/quick       # what verifying the files' checksums costs"
)]
pub struct BenchArgs {
    /// Which benchmark [default: speed].
    #[command(subcommand)]
    pub which: Option<BenchCommand>,
    /// The speed benchmark's flags, when no benchmark is named.
    #[command(flatten)]
    pub speed: speed::SpeedArgs,
}

/// The benchmarks.
#[derive(clap::Subcommand, Debug)]
pub enum BenchCommand {
    /// Engine speed: elastic gas, standard scenes, cost against N (the default).
    Speed(speed::SpeedArgs),
    /// Run time against the error of q_sat and of the velocity PDF, per numerical knob.
    Accuracy(accuracy::AccuracyArgs),
    /// Extreme scenes with overlaps, momentum and energy balances and event rates checked.
    Stress(stress::StressArgs),
    /// Cost and flux with the quiescent-bed scheme off and on, at the near-threshold points.
    Sleep(sleep::SleepArgs),
    /// What the content checksums of a results directory's files cost to verify.
    Checksum(checksum::ChecksumArgs),
    /// Fluid feedback: cost per t0 off and on, and run time against error of its knobs.
    Feedback(feedback::FeedbackArgs),
}

/// Runs the chosen benchmark.
pub fn run(args: &BenchArgs) -> Result<()> {
    match &args.which {
        None => speed::run(&args.speed),
        Some(BenchCommand::Speed(a)) => speed::run(a),
        Some(BenchCommand::Accuracy(a)) => accuracy::run(a),
        Some(BenchCommand::Stress(a)) => stress::run(a),
        Some(BenchCommand::Sleep(a)) => sleep::run(a),
        Some(BenchCommand::Checksum(a)) => checksum::run(a),
        Some(BenchCommand::Feedback(a)) => feedback::run(a),
    }
}
