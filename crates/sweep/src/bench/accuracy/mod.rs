//! `sweep bench accuracy`: run time against error for every numerical knob of the engine.
//!
//! For a few representative scenes ([`plan::SCENES`]) it runs a converged reference
//! ensemble ([`plan::REFERENCE`]) and, from the defaults under test ([`plan::DEFAULTS`],
//! the one place to edit after measuring), varies one knob at a time: the drag interval
//! with either kick scheme, the TC time, the quiescent-bed shortcut, the run length and the
//! number of seeds. Each row reports its single-core wall time, the bias of the ensemble's
//! saturated flux against the reference with the statistical error of that difference, and
//! the L1 distance between the velocity PDFs. Output: Pareto tables (or one JSON object)
//! on stdout; the JSON, the tables and one error-against-cost figure per scene in `--out`.
//!
//! Split: [`plan`] (what runs), [`measure`] (running it), [`stats`] (the statistics),
//! [`report`] (the report and its JSON schema), [`render`] (tables, figures, files),
//! [`pareto`] (the error-against-cost figure). This module owns the command line.

pub mod measure;
pub mod pareto;
pub mod plan;
pub mod render;
pub mod report;
pub mod stats;

use anyhow::{bail, Context, Result};
use plan::{Budget, Mode};
use std::path::PathBuf;

/// Arguments of `sweep bench accuracy`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep bench accuracy --quick                 # about 2 minutes on 2 cores; figures labelled QUICK
  sweep bench accuracy --medium                # about an hour: the figures in BENCHMARKS.md
  sweep bench accuracy --json > accuracy.json  # the full benchmark: hours (see BENCHMARKS.md)
  sweep bench accuracy --out /tmp/acc --threads 1")]
pub struct AccuracyArgs {
    /// Print one JSON object instead of the tables.
    #[arg(long)]
    pub json: bool,
    /// Short budgets (4 t0 runs, 2 seeds, t_c >= 1e-5): checks the benchmark, not the engine.
    #[arg(long)]
    pub quick: bool,
    /// Converged reference, every knob, 25 t0 runs of 5 seeds: about an hour on 2 cores
    /// (the figures in BENCHMARKS.md).
    #[arg(long, conflicts_with_all = ["quick", "tiny"])]
    pub medium: bool,
    /// Seconds-long budgets on a small box, for the test suite.
    #[arg(long, hide = true, conflicts_with = "quick")]
    pub tiny: bool,
    /// Directory for accuracy.json, accuracy.txt and the figures.
    #[arg(long, default_value = "results/bench-accuracy")]
    pub out: PathBuf,
    /// Worker threads, one run each [default: all cores]. Times are per run: CPU times do
    /// not depend on this; wall times do only through contention for the cores.
    #[arg(long)]
    pub threads: Option<usize>,
}

/// Validated arguments.
struct Config {
    budget: Budget,
    threads: usize,
}

fn config(a: &AccuracyArgs) -> Result<Config> {
    let mode = match (a.quick, a.medium, a.tiny) {
        (_, _, true) => Mode::Tiny,
        (true, _, false) => Mode::Quick,
        (false, true, false) => Mode::Medium,
        (false, false, false) => Mode::Full,
    };
    let threads = match a.threads {
        Some(0) => bail!("--threads 0: must be >= 1"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let budget = Budget::new(mode);
    for (what, s) in [
        ("DEFAULTS", budget.defaults()),
        ("REFERENCE", budget.reference()),
    ] {
        if s.seeds < 2 {
            bail!(
                "plan.rs {what}.seeds = {}: the statistical error needs at least 2 seeds",
                s.seeds
            );
        }
    }
    Ok(Config { budget, threads })
}

/// Runs the benchmark, prints it and writes its files.
pub fn run(a: &AccuracyArgs) -> Result<()> {
    let cfg = config(a)?;
    let specs = plan::rows(&cfg.budget);
    let jobs = plan::jobs(&specs);
    eprintln!(
        "accuracy benchmark ({:?}): {} rows, {} runs on {} threads",
        cfg.budget.mode,
        specs.len(),
        jobs.len(),
        cfg.threads
    );
    let m = measure::run_all(&cfg.budget, &jobs, cfg.threads)?;
    let r = report::build(&cfg.budget, &specs, &jobs, &m, cfg.threads)?;
    let json = serde_json::to_string_pretty(&r).context("serialising the report")?;
    let text = render::tables(&r);
    let written = render::write(&r, &json, &text, &a.out)?;
    if a.json {
        crate::output::line(&json);
    } else {
        crate::output::text(&text);
    }
    eprintln!("wrote {}", written.join(", "));
    Ok(())
}
