//! `sweep slurm`: a sweep as a Slurm job array plus one aggregation job.
//!
//! Boundary: this module writes batch scripts and calls `sbatch` and `squeue`; it never
//! runs a job itself. Each array task is `sweep run-job DIR --index $SLURM_ARRAY_TASK_ID`
//! (in a continuation sweep, one task per chain: the index of its first unfinished link,
//! and `run-job` runs the chain's links from there in order),
//! the same code path (checkpoints, temporary name and rename) as a local run, and the
//! aggregation job is `sweep aggregate DIR`. So job ids, seeds and files are those of a
//! local run, and a sweep may be run partly here, partly there.
//!
//! Layout written under `DIR/slurm/`: `array.sh`, `aggregate.sh`, `submit.sh` (the sbatch
//! commands, for submitting by hand), `logs/` (Slurm's output files) and
//! `submissions.jsonl` (one line per `--submit`: the job ids and indices; a record for
//! people and tests). A resume is refused while squeue lists a job running this `DIR`'s
//! scripts, so no job runs twice at once.
//!
//! This file takes the arguments and decides which jobs to submit; `plan.rs` validates the
//! options, `scripts.rs` writes the scripts, `client.rs` calls sbatch and squeue, and
//! `sweep_jobs.rs` asks the local job model which jobs are done.

mod client;
mod plan;
mod scripts;
mod sweep_jobs;
#[cfg(test)]
mod tests;

use crate::results::sweep_dir::SweepDir;
use anyhow::{ensure, Result};
use plan::Plan;
use std::path::PathBuf;

/// Arguments of `sweep slurm`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep slurm sweeps/log.json --out /scratch/me/log --time 02:00:00 --max-parallel 50
  sweep slurm sweeps/log.json --out /scratch/me/log --time 02:00:00 --max-parallel 50 --submit
  sweep slurm sweeps/log.json --out /scratch/me/log --resume --submit   # rerun what is not done
Scripts and Slurm logs go to DIR/slurm/; see docs/cluster.md.")]
pub struct SlurmArgs {
    /// The sweep definition (JSON).
    pub sweep: PathBuf,
    /// Output directory (the same as for a local run of this sweep).
    #[arg(long)]
    pub out: PathBuf,
    /// Slurm partition for all jobs (default: the cluster's default partition).
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each array task, `HH:MM:SS` or `D-HH:MM:SS`.
    #[arg(long)]
    pub time: Option<String>,
    /// CPUs per array task.
    #[arg(long, default_value_t = 1)]
    pub cpus_per_task: u32,
    /// At most K array tasks run at once (`--array=...%K`).
    #[arg(long)]
    pub max_parallel: Option<u32>,
    /// Call sbatch and print the job ids (default: print the commands).
    #[arg(long)]
    pub submit: bool,
    /// Submit only the jobs that `sweep status` does not count as done; interrupted jobs
    /// continue from their checkpoints.
    #[arg(long)]
    pub resume: bool,
    /// Add new jobs of an extended definition to an existing DIR (as `sweep prepare --extend`).
    #[arg(long)]
    pub extend: bool,
    /// The `sweep` binary the jobs run (default: this one). Must be reachable from the
    /// compute nodes at the same path.
    #[arg(long)]
    pub sweep_bin: Option<PathBuf>,
    /// Any other sbatch option for both scripts, as one word (repeatable), e.g.
    /// `--sbatch-option=--account=phys --sbatch-option=--mem=2G`.
    #[arg(
        long = "sbatch-option",
        value_name = "OPTION",
        allow_hyphen_values = true
    )]
    pub sbatch_options: Vec<String>,
    /// Wall seconds between checkpoints of each task [default: the definition's, else 180].
    #[arg(long, allow_negative_numbers = true)]
    pub checkpoint_seconds: Option<f64>,
}

/// Prepares the sweep, writes the batch scripts and submits or prints them.
pub fn run(args: &SlurmArgs) -> Result<()> {
    let plan = Plan::from_args(args)?;
    // Held while sweep.json and the scripts are written; the array tasks take it shared
    // when they run, after this command has ended.
    let _held = crate::results::lock::writer(&SweepDir::new(&plan.dir))?;
    let expanded = sweep_jobs::prepare(&args.sweep, &plan.dir, args.extend)?;
    let jobs = expanded.jobs.len();
    let (not_done, states) = sweep_jobs::not_done(&plan.dir, &expanded);
    let to_run = select_indices(&plan, jobs, not_done)?;
    // One array task per chain, from its first unfinished link (every job, without
    // continuation).
    let indices = expanded.chain_heads(&to_run);
    plan.write_scripts(&indices)?;
    if indices.is_empty() {
        crate::output::line(&format!(
            "all {jobs} jobs are done; only the aggregation job is needed"
        ));
    } else {
        let tasks = if indices.len() < to_run.len() {
            format!(", in {} chains (one array task each)", indices.len())
        } else {
            String::new()
        };
        crate::output::line(&format!(
            "{} of {jobs} jobs to run ({states}){tasks}",
            to_run.len()
        ));
    }
    if args.submit {
        let sub = plan.submit(&indices)?;
        crate::output::line(&sub.describe());
    } else {
        crate::output::text(&plan.submit_commands(&indices));
    }
    Ok(())
}

/// The indices to submit: all jobs, or with `--resume` those not done.
fn select_indices(plan: &Plan, jobs: usize, not_done: Vec<usize>) -> Result<Vec<usize>> {
    // Only a submission can make a job run twice; printing commands needs no squeue (and
    // works where Slurm is not installed).
    if plan.submit {
        let live = client::live_jobs(plan)?;
        ensure!(
            live.is_empty(),
            "jobs {live:?} of an earlier submission for {} are still queued or running; \
             wait for them or scancel them, then resume",
            plan.dir.display()
        );
    }
    if plan.resume {
        return Ok(not_done);
    }
    // A plain submission over finished work would silently redo or race it.
    ensure!(
        not_done.len() == jobs,
        "{} already has {} of {jobs} jobs done; use --resume to submit the rest",
        plan.dir.display(),
        jobs - not_done.len()
    );
    Ok((0..jobs).collect())
}
