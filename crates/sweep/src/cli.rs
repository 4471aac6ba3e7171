//! Command-line types (clap) and dispatch, in two layers: the raw arguments as parsed,
//! then validated configurations built from them before anything is written.
//!
//! Owns the commands' names, flags, help texts and their translation into calls of the
//! library modules. Nothing here computes results.

use crate::analyze::{aggregate, compare, upgrade};
use crate::define::cost;
use crate::define::{self, Expanded};
use crate::execute::runner::{self, RunOptions};
use crate::execute::single::{self, SingleConfig};
use crate::execute::{interrupt, progress};
use crate::figures;
use crate::movie::{self, MovieRequest};
use crate::output;
use crate::results::lock::{self, LockMode};
use crate::results::status;
use crate::results::sweep_dir::{self, Prepared, SweepDir};
use crate::scene_args::SceneArgs;
use anyhow::{bail, Context};
use clap::{Args, Parser, Subcommand};
use sediment_core::Numerics;
use std::path::{Path, PathBuf};

/// The built-in quick sweep (`sweep run` without a file).
pub const QUICK_SWEEP: &str = include_str!("../../../sweeps/quick.json");

/// What `bench` and `diagnose` say in `sweep --help` when the harness is not built in.
#[cfg(not(feature = "harness"))]
const NO_HARNESS: &str =
    "Not in this build: for developers, with `--features harness` (docs/developing.md)";

/// Batch runner for sediment-core: u* sweeps of the grain-transport model, with parallel
/// jobs, HDF5 results, resume after interruption, ensembles and flux-law fits.
#[derive(Parser, Debug)]
#[command(
    name = "sweep",
    version,
    after_help = "Examples:
  sweep run                                  # built-in quick sweep into results/quick
  sweep run sweeps/log.json --threads 2      # a full sweep into results/log
  sweep status results/log                   # where it stands
  sweep aggregate results/log                # summary.h5 and fits
  sweep plot results/log                     # figures in results/log/plots
  sweep report results/log                   # results/log/report.html: the whole sweep on one page
  sweep single --profile log --u-star 20 --seed 1 --t-end 100 --out run.h5
  sweep movie run.h5 --from 10 --to 40 --color regime --out run.gif"
)]
pub struct Cli {
    /// On an error, also print the full text of every cause (HDF5's diagnostics included),
    /// after the one-line message.
    #[arg(long, global = true)]
    pub verbose: bool,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a sweep (resuming whatever is already in the output directory).
    Run(RunArgs),
    /// Run one job of a prepared sweep (what a Slurm array task calls).
    RunJob(RunJobArgs),
    /// Write DIR/sweep.json for a definition without running anything.
    Prepare(PrepareArgs),
    /// Show done / interrupted / failed / pending per job.
    Status(StatusArgs),
    /// Ensemble statistics and flux-law fits into DIR/summary.h5.
    Aggregate(DirArgs),
    /// Bring DIR/summary.h5 of an earlier `sweep` up to date from what it stores (fit
    /// flags, headline, burst flux), without job files; then `sweep plot` and `sweep report`.
    Upgrade(DirArgs),
    /// Figures into DIR/plots/.
    Plot(DirArgs),
    /// One self-contained page, DIR/report.html: definition, jobs, ensembles, fits, figures.
    Report(DirArgs),
    /// Point by point, does a sweep reproduce a reference sweep (the bias test of a shortcut)?
    Compare(CompareArgs),
    /// Run one scenario into one job file.
    Single(SingleArgs),
    /// Replay a job and draw its grains as an animated GIF (and an extended-XYZ file).
    Movie(MovieArgs),
    /// Engine benchmarks.
    #[cfg_attr(not(feature = "harness"), command(about = NO_HARNESS))]
    Bench(crate::harness::BenchArgs),
    /// Diagnostics of single runs: events by height, sleeping and waking, the stop rule, observers.
    #[cfg_attr(not(feature = "harness"), command(about = NO_HARNESS))]
    Diagnose(crate::harness::DiagnoseArgs),
    /// Submit a sweep as a Slurm job array.
    Slurm(crate::slurm::SlurmArgs),
}

/// `sweep run`.
#[derive(Args, Debug)]
#[command(after_help = "Examples:
  sweep run                                   # built-in quick sweep into results/quick
  sweep run sweeps/parabolic.json --threads 2
  sweep run sweeps/log.json --out /data/log   # rerun the same line to resume
  sweep run sweeps/log2.json --out /data/log --extend   # add new points only")]
pub struct RunArgs {
    /// Sweep definition (JSON); without it, the built-in quick sweep.
    pub sweep: Option<PathBuf>,
    /// Output directory [default: results/<name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads, one job each [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Wall seconds between checkpoints [default: the definition's, else 180].
    #[arg(long, allow_negative_numbers = true)]
    pub checkpoint_seconds: Option<f64>,
    /// Accept a changed definition that only adds points; run the new ones.
    #[arg(long)]
    pub extend: bool,
}

/// `sweep run-job`.
#[derive(Args, Debug)]
#[command(
    after_help = "Example:\n  sweep prepare sweeps/log.json --out results/log && sweep run-job results/log --index 3"
)]
pub struct RunJobArgs {
    /// A directory prepared by `sweep prepare` or `sweep run`.
    pub dir: PathBuf,
    /// Job number in DIR/sweep.json (0-based); in a continuation sweep the rest of its
    /// chain runs after it, link by link.
    #[arg(long)]
    pub index: usize,
    /// Wall seconds between checkpoints [default: the definition's, else 180].
    #[arg(long, allow_negative_numbers = true)]
    pub checkpoint_seconds: Option<f64>,
}

/// `sweep prepare`.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  sweep prepare sweeps/log.json --out results/log\n  sweep prepare sweeps/log.json --dry-run --threads 2   # jobs and the cost model's forecast, nothing written"
)]
pub struct PrepareArgs {
    /// Sweep definition (JSON).
    pub sweep: PathBuf,
    /// Output directory.
    #[arg(long, required_unless_present = "dry_run")]
    pub out: Option<PathBuf>,
    /// Accept a changed definition that only adds points.
    #[arg(long)]
    pub extend: bool,
    /// Write nothing: print the jobs and the cost model's forecast (job time in all, and
    /// wall time on --threads workers).
    #[arg(long)]
    pub dry_run: bool,
    /// Workers the forecast assumes [default: all cores, as `sweep run`].
    #[arg(long, requires = "dry_run")]
    pub threads: Option<usize>,
}

/// `sweep status`.
#[derive(Args, Debug)]
#[command(
    after_help = "Examples:\n  sweep status results/quick\n  sweep status results/quick --json | jq .counts"
)]
pub struct StatusArgs {
    /// A sweep results directory.
    pub dir: PathBuf,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// Commands that take only a results directory.
#[derive(Args, Debug)]
#[command(
    after_help = "Example:\n  sweep aggregate results/quick && sweep plot results/quick && sweep report results/quick"
)]
pub struct DirArgs {
    /// A sweep results directory.
    pub dir: PathBuf,
}

/// `sweep compare`.
#[derive(Args, Debug)]
#[command(
    after_help = "At every (ensemble, u*) point both sweeps have: q_sat, q_creep, q_saltation and the \
transient length as z = (test - ref) / combined standard error over seeds (|z| > 2 flagged), the \
velocity PDF by a permutation test on the seeds' PDFs (p < 0.05 flagged), and the cost as events \
and wall seconds per job. The test sweep needs its job files; a reference without any (a committed \
overnight sweep keeps only summary.h5) is read from its summary.h5, which gives every z but no PDF \
test and no event ratio. With --until T every job of both sweeps is read as if its run had ended at T (its steady state found again by the engine's estimator over the samples up to T; the PDF stays the whole run's): runs of different lengths compare on equal windows.

Examples:
  sweep run sweeps/bench/sleeping-floor-v01-log.json && sweep compare results/log results/sleeping-floor-v01-log
  sweep compare results/reference-moving results/fast-default-front-v01 --until 60"
)]
pub struct CompareArgs {
    /// The reference sweep's results directory.
    pub reference: PathBuf,
    /// The sweep to test against it.
    pub test: PathBuf,
    /// Read both sweeps' jobs as if every run had ended at this time (t0), > 0: equal
    /// windows for runs of different lengths (needs both sweeps' job files).
    #[arg(long, value_name = "T")]
    pub until: Option<f64>,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// `sweep single`.
#[derive(Args, Debug)]
#[command(after_help = "Examples:
  sweep single --profile log --u-star 20 --seed 1 --t-end 100 --out run.h5
  sweep single --scenario my.json --set box.width=16 --set drag.scheme=lie --out run.h5
  sweep single --u-star 2 --t-end 50 --start-from run.h5 --out next.h5   # continue run.h5's bed at u* = 2")]
pub struct SingleArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated duration (run.t_end).
    #[arg(long, allow_negative_numbers = true)]
    pub t_end: Option<f64>,
    /// Job file to write.
    #[arg(long)]
    pub out: PathBuf,
    /// Start from the final bed of this job file (of `sweep single` or a sweep) instead of
    /// a fresh one: the grains' positions, velocities and radii carry over, everything else
    /// is this command's scenario from t = 0 (its u*, t_end, observers). The bed must fit
    /// the scenario: the same box, grain count and sizes.
    #[arg(long, value_name = "JOB.h5")]
    pub start_from: Option<PathBuf>,
    /// Wall seconds between checkpoints (kept in <out>.ckpt.json).
    #[arg(long, default_value_t = define::DEFAULT_CHECKPOINT_SECONDS)]
    pub checkpoint_seconds: f64,
    /// Also draw the run as an animated GIF (the job file replayed: `sweep movie OUT
    /// --out FILE.gif`, whole run, a frame per sample, coloured by size).
    #[arg(long, value_name = "FILE.gif")]
    pub movie: Option<PathBuf>,
}

/// `sweep movie`.
#[derive(Args, Debug)]
#[command(
    after_help = "The job is replayed from its stored scenario (from t = 0: the engine is deterministic, \
and a finished job keeps no checkpoint) and every frame is drawn at a sample instant; the \
replay's q there is compared with the stored q(t) and the largest difference printed. \
Frames: the grains as disks in the box (x periodic), the fluid profile u_f(y) beside it, \
the bed surface (dashed, with the regimes observer) and the time.

Examples:
  sweep movie run.h5 --out run.gif                             # whole run, a frame per sample
  sweep movie run.h5 --from 10 --to 40 --color regime --out run.gif --xyz run.xyz
  sweep movie results/quick --job 3f2a9c0e1b7d4a56 --every 0.2 --fps 25 --color speed --out j.gif"
)]
pub struct MovieArgs {
    /// A job file (JOB.h5), or a sweep results directory with --job.
    #[arg(value_name = "JOB.h5|DIR")]
    pub input: PathBuf,
    /// Job id within the results directory DIR (its jobs/<ID>.h5).
    #[arg(long, value_name = "ID")]
    pub job: Option<String>,
    /// First frame (t0, a sample instant) [default: 0].
    #[arg(long, value_name = "T1", allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Last frame (t0) [default: the end of the run].
    #[arg(long, value_name = "T2", allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Simulated time between frames (t0, a multiple of the job's sample interval) [default:
    /// the sample interval].
    #[arg(long, value_name = "DT", allow_negative_numbers = true)]
    pub every: Option<f64>,
    /// Frames per second of the GIF (1 … 100; GIF delays are whole hundredths of a second).
    #[arg(long, default_value_t = 10, value_name = "N")]
    pub fps: u32,
    /// Grain colours: size (small/large), regime (rest/creep/flight/saltation, needs the
    /// regimes observer), speed (|v| from 0 to u_f at the top).
    #[arg(long, default_value = "size", value_name = "MODE")]
    pub color: String,
    /// The GIF to write.
    #[arg(long, value_name = "FILE.gif")]
    pub out: PathBuf,
    /// Also write the frames as an extended-XYZ trajectory (OVITO, ASE).
    #[arg(long, value_name = "FILE.xyz")]
    pub xyz: Option<PathBuf>,
}

/// Runs the parsed command; returns what to print on stdout.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Run(a) => cmd_run(&a),
        Command::RunJob(a) => cmd_run_job(&a),
        Command::Prepare(a) => cmd_prepare(&a),
        Command::Status(a) => cmd_status(&a),
        Command::Aggregate(a) => {
            let dir = SweepDir::new(&a.dir);
            let _held = lock::writer(&dir)?;
            output::text(&aggregate::run(&dir)?);
            Ok(())
        }
        Command::Upgrade(a) => cmd_upgrade(&a),
        Command::Plot(a) => cmd_plot(&a),
        Command::Report(a) => {
            let dir = SweepDir::new(&a.dir);
            let _held = lock::writer(&dir)?;
            let path = crate::report::run(&dir)?;
            output::line(&format!("wrote {}", path.display()));
            Ok(())
        }
        Command::Compare(a) => {
            if let Some(t) = a.until {
                anyhow::ensure!(t.is_finite() && t > 0.0, "--until must be > 0 (got {t})");
            }
            let c = compare::run(
                &SweepDir::new(&a.reference),
                &SweepDir::new(&a.test),
                a.until,
            )?;
            if a.json {
                output::json(&c);
            } else {
                output::text(&compare::table(&c));
            }
            Ok(())
        }
        Command::Single(a) => cmd_single(&a),
        Command::Movie(a) => cmd_movie(&a),
        Command::Bench(a) => crate::harness::bench(&a),
        Command::Diagnose(a) => crate::harness::diagnose(&a),
        Command::Slurm(a) => crate::slurm::run(&a),
    }
}

fn check_seconds(s: f64) -> anyhow::Result<f64> {
    if !(s.is_finite() && s >= 0.0) {
        bail!("--checkpoint-seconds {s}: must be finite and >= 0");
    }
    Ok(s)
}

fn threads(n: Option<usize>) -> anyhow::Result<usize> {
    match n {
        Some(0) => bail!("--threads 0: must be >= 1"),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}

/// Validated `sweep run`.
struct RunRequest {
    expanded: Expanded,
    dir: SweepDir,
    opts: RunOptions,
    extend: bool,
}

fn run_request(a: &RunArgs) -> anyhow::Result<RunRequest> {
    let expanded = match &a.sweep {
        Some(p) => define::read_definition(p)?,
        None => define::parse(QUICK_SWEEP).context("built-in quick sweep")?,
    };
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| Path::new("results").join(&expanded.def.name));
    let seconds = a
        .checkpoint_seconds
        .unwrap_or(expanded.checkpoint_seconds());
    Ok(RunRequest {
        opts: RunOptions {
            threads: threads(a.threads)?,
            checkpoint_seconds: check_seconds(seconds)?,
            interactive: progress::interactive(),
        },
        dir: SweepDir::new(dir),
        expanded,
        extend: a.extend,
    })
}

fn prepare(dir: &SweepDir, e: &Expanded, extend: bool) -> anyhow::Result<()> {
    let what = sweep_dir::prepare(dir, e, extend)?;
    let how = match what {
        Prepared::Created => "new".to_string(),
        Prepared::Unchanged => "same definition: resuming".to_string(),
        Prepared::Extended(n) => format!("extended by {n} jobs"),
    };
    output::line(&format!(
        "sweep {}: {} jobs in {} ({how}; fingerprint {:.12})",
        e.def.name,
        e.jobs.len(),
        dir.root.display(),
        e.fingerprint
    ));
    Ok(())
}

fn cmd_run(a: &RunArgs) -> anyhow::Result<()> {
    let cfg = run_request(a)?;
    // Locked before sweep.json is written, so two runs cannot both prepare.
    std::fs::create_dir_all(&cfg.dir.root)
        .with_context(|| format!("creating {}", cfg.dir.root.display()))?;
    let held = lock::lock(&cfg.dir, LockMode::Exclusive)?;
    interrupt::install().context("installing the SIGINT/SIGTERM handler")?;
    prepare(&cfg.dir, &cfg.expanded, cfg.extend)?;
    let report = runner::run_jobs(&cfg.dir, &cfg.expanded.jobs, &cfg.opts, &held)?;
    finish_run(&cfg.dir, &report)?;
    output::line(&format!(
        "next: sweep aggregate {d} && sweep plot {d}",
        d = cfg.dir.root.display()
    ));
    Ok(())
}

fn finish_run(dir: &SweepDir, r: &runner::RunReport) -> anyhow::Result<()> {
    output::line(&format!(
        "{} jobs: {} finished now ({} resumed from a checkpoint), {} already done, {} failed; results in {}",
        r.total,
        r.finished,
        r.resumed,
        r.skipped,
        r.failed.len(),
        dir.root.display()
    ));
    if r.finished > 0 {
        output::line(&format!(
            "time: {} wall (projected {}); {} finished now took {} of job time (projected {})",
            cost::human(r.wall_seconds),
            cost::human(r.projected_wall),
            cost::count(r.finished, "job"),
            cost::human(r.measured_seconds),
            cost::human(r.projected_finished)
        ));
    }
    if !r.interrupted.is_empty() || r.not_started > 0 {
        bail!(
            "interrupted by a signal: {} running jobs checkpointed, {} not started; the same `sweep run` resumes them (`sweep status {}` shows where each stands)",
            r.interrupted.len(),
            r.not_started,
            dir.root.display()
        );
    }
    if let Some((label, reason)) = r.failed.first() {
        let waiting = match r.chain_stopped {
            0 => String::new(),
            n => format!(
                ", and {} of their chains wait for them",
                cost::count(n, "later link")
            ),
        };
        bail!(
            "{} of {} jobs failed (first: {label}: {reason}){waiting}; `sweep status {}` lists them, `sweep run` again retries them",
            r.failed.len(),
            r.total,
            dir.root.display()
        );
    }
    Ok(())
}

fn cmd_run_job(a: &RunJobArgs) -> anyhow::Result<()> {
    let dir = SweepDir::new(&a.dir);
    let e = sweep_dir::load(&dir)?;
    let Some(job) = e.jobs.get(a.index) else {
        bail!(
            "--index {}: the sweep in {} has {} jobs (0..{})",
            a.index,
            a.dir.display(),
            e.jobs.len(),
            e.jobs.len()
        );
    };
    let opts = RunOptions {
        threads: 1,
        checkpoint_seconds: check_seconds(a.checkpoint_seconds.unwrap_or(e.checkpoint_seconds()))?,
        interactive: progress::interactive(),
    };
    let held = lock::lock(&dir, LockMode::Shared)?;
    interrupt::install().context("installing the SIGINT/SIGTERM handler")?;
    // In a continuation sweep the task runs the job's chain from this link on.
    let chain: Vec<_> = e.chain_from(job.index).into_iter().cloned().collect();
    let report = runner::run_jobs(&dir, &chain, &opts, &held)?;
    finish_run(&dir, &report)
}

fn cmd_upgrade(a: &DirArgs) -> anyhow::Result<()> {
    let dir = SweepDir::new(&a.dir);
    let _held = lock::writer(&dir)?;
    let u = upgrade::run(&dir)?;
    if let Some(old) = &u.fingerprint {
        output::line(&format!(
            "fingerprint {} -> {} (today's rule, same jobs)",
            &old[..12.min(old.len())],
            &sweep_dir::load(&dir)?.fingerprint[..12]
        ));
    }
    output::line(&format!(
        "upgraded {}: {} checked against their laws' domains, {} flagged as no result; burst flux rederived for {} from their stored q(t); stress budget added to {}; {} rewritten with their checksum",
        dir.summary().display(),
        cost::count(u.fits.0, "fit"),
        u.fits.1,
        cost::count(u.burst_jobs, "job"),
        cost::count(u.budgets, "ensemble"),
        cost::count(u.clips, "movie clip")
    ));
    Ok(())
}

fn cmd_prepare(a: &PrepareArgs) -> anyhow::Result<()> {
    let e = define::read_definition(&a.sweep)?;
    match (&a.out, a.dry_run) {
        (Some(out), false) => {
            let dir = SweepDir::new(out);
            std::fs::create_dir_all(&dir.root)
                .with_context(|| format!("creating {}", dir.root.display()))?;
            let _held = lock::writer(&dir)?;
            prepare(&dir, &e, a.extend)
        }
        _ => dry_run(&e, threads(a.threads)?),
    }
}

/// `sweep prepare --dry-run`: the jobs and their forecast, nothing written.
fn dry_run(e: &Expanded, threads: usize) -> anyhow::Result<()> {
    let jobs: Vec<&define::SweepJob> = e.jobs.iter().collect();
    let chains: Vec<Vec<f64>> = crate::execute::chains::group(&jobs)
        .iter()
        .map(|c| c.iter().map(|&k| cost::projected(jobs[k])).collect())
        .collect();
    let f = cost::forecast(&chains, threads);
    output::line(&format!(
        "sweep {}: {} (dry run, nothing written; fingerprint {:.12})",
        e.def.name,
        cost::count(e.jobs.len(), "job"),
        e.fingerprint
    ));
    output::line(&format!(
        "projected: {} of job time, about {} wall on {} (cost model: define/cost.rs, from the committed production sweeps)",
        cost::human(f.job_seconds),
        cost::human(f.wall_seconds),
        cost::count(threads, "thread")
    ));
    Ok(())
}

fn cmd_status(a: &StatusArgs) -> anyhow::Result<()> {
    let dir = SweepDir::new(&a.dir);
    let e = sweep_dir::load(&dir)?;
    let statuses = status::scan(&dir, &e.jobs);
    if a.json {
        output::line(&status::to_json(&statuses));
    } else {
        output::line(&format!("sweep {} in {}", e.def.name, a.dir.display()));
        output::text(&status::to_table(&statuses));
    }
    Ok(())
}

fn cmd_plot(a: &DirArgs) -> anyhow::Result<()> {
    let dir = SweepDir::new(&a.dir);
    let _held = lock::writer(&dir)?;
    let stems = figures::run(&dir)?;
    output::line(&format!(
        "wrote {} figures (.svg and .png) in {}",
        stems.len(),
        dir.plots().display()
    ));
    Ok(())
}

fn cmd_single(a: &SingleArgs) -> anyhow::Result<()> {
    let overrides = a.scene.overrides(Numerics::Production, a.t_end, &[]);
    let scenario = single::build_scenario(&overrides)?;
    let start = match &a.start_from {
        Some(path) if a.movie.is_some() => bail!(
            "--movie replays the run from the scenario's fresh bed, which a --start-from run \
             ({}) did not start from: leave one of them out",
            path.display()
        ),
        Some(path) => Some((path.clone(), single::start_bed(path, &scenario)?)),
        None => None,
    };
    let cfg = SingleConfig {
        scenario,
        start,
        out: a.out.clone(),
        checkpoint_seconds: check_seconds(a.checkpoint_seconds)?,
        interactive: progress::interactive(),
    };
    interrupt::install().context("installing the SIGINT/SIGTERM handler")?;
    output::text(&single::run(&cfg)?);
    if let Some(gif) = &a.movie {
        let req = MovieRequest::new(
            cfg.out.clone(),
            None,
            None,
            None,
            10,
            "size",
            gif.clone(),
            None,
        )?;
        output::text(&movie::run(&req)?.to_string());
    }
    Ok(())
}

fn cmd_movie(a: &MovieArgs) -> anyhow::Result<()> {
    let job = match (&a.job, a.input.is_dir()) {
        (Some(id), true) => SweepDir::new(&a.input).job_h5(id),
        (None, true) => bail!(
            "--job: required when the input {} is a results directory (its ids: `sweep status {}`)",
            a.input.display(),
            a.input.display()
        ),
        (Some(_), false) => bail!(
            "--job: only with a results directory; {} is not one",
            a.input.display()
        ),
        (None, false) => a.input.clone(),
    };
    let req = MovieRequest::new(
        job,
        a.from,
        a.to,
        a.every,
        a.fps,
        &a.color,
        a.out.clone(),
        a.xyz.clone(),
    )?;
    output::text(&movie::run(&req)?.to_string());
    Ok(())
}
