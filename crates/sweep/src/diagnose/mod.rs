//! `sweep diagnose`: diagnostics of single runs, what the engine does inside a bed. They
//! were sediment-core examples until issue 25; each backs a measurement in the docs.
//!
//! - [`events`]: where a bed spends its events and which grains move (docs/notes/sleeping.md);
//! - [`awake`]: which grains keep a sleeping bed awake, and what they touch;
//! - [`churn`]: the sleep/wake churn of the stillness policy in a moving bed;
//! - [`stop`]: what the adaptive stop rule saves and moves (BENCHMARKS.md, *Adaptive run
//!   length*);
//! - [`observers`]: what the regimes and segregation observers read and cost (BENCHMARKS.md,
//!   *Regimes and segregation*).
//!
//! This module owns the command's shape and the dispatch; [`scene`] the scene flags they
//! share (built as `sweep single` builds its scenario), [`tally`] the per-grain contact count
//! of the sleeping diagnostics. Nothing here writes a file, and nothing here is a
//! benchmark with a plan and a target (`sweep bench`) or a check (the tests): a
//! diagnostic prints what it measured, as text or as one JSON object (`--json`).

pub mod awake;
pub mod churn;
pub mod events;
pub mod observers;
pub mod scene;
pub mod stop;
mod tally;

use anyhow::Result;

/// Arguments of `sweep diagnose`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Every diagnostic runs docs/model.md's standard scene (log profile, u* = 10) under the \
bare numerics (t_c = 1e-5, no shortcut) unless its scene flags say otherwise: --numerics, \
--scenario FILE, --profile, --u-star, --seed, --set PATH=VALUE, applied as `sweep single` applies them.

Examples:
  sweep diagnose events --profile log --u-star 1.25 --warmup 8 --window 4
  sweep diagnose awake --scenario job.json --t-end 13
  sweep diagnose churn --profile parabolic --u-star 0.1 --seed 2 --t-end 8
  sweep diagnose stop --u-star 10 --t-max 100 --seeds 8 --set collision.t_c=1e-4
  sweep diagnose observers summary --u-star 10 --t-end 30"
)]
pub struct DiagnoseArgs {
    /// Which diagnostic.
    #[command(subcommand)]
    pub which: DiagnoseCommand,
}

/// The diagnostics.
#[derive(clap::Subcommand, Debug)]
pub enum DiagnoseCommand {
    /// Where a bed spends its events by height, which grains stay still, q four ways.
    Events(events::EventsArgs),
    /// Which grains keep a sleeping bed awake, and what they touch.
    Awake(awake::AwakeArgs),
    /// Sleep/wake churn of the stillness policy: sleeps, wakes, contacts by band and age.
    Churn(churn::ChurnArgs),
    /// Time saved and q_sat moved by the adaptive stop rule, against fixed-length runs.
    Stop(stop::StopArgs),
    /// What the regimes and segregation observers read and cost.
    Observers(observers::ObserversArgs),
}

/// Runs the chosen diagnostic.
pub fn run(args: &DiagnoseArgs) -> Result<()> {
    match &args.which {
        DiagnoseCommand::Events(a) => events::run(a),
        DiagnoseCommand::Awake(a) => awake::run(a),
        DiagnoseCommand::Churn(a) => churn::run(a),
        DiagnoseCommand::Stop(a) => stop::run(a),
        DiagnoseCommand::Observers(a) => observers::run(a),
    }
}
