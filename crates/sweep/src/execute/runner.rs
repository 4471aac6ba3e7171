//! Running a set of jobs: triage of what is already there (skip validated job files, move
//! invalid ones aside, retry failures, resume checkpoints), a rayon pool with one chain per
//! worker (a job without continuation is a chain of one, see [`super::chains`]), and a single writer thread that receives finished runs over a channel and is
//! the only thread writing job files (HDF5 serialises all calls anyway).
//!
//! Owns the order of those steps and the failure record (`<id>.failed.json`). It does
//! not parse definitions or draw progress itself.

use crate::atomic;
use crate::define::cost::{self, Eta, Standing};
use crate::define::SweepJob;
use crate::execute::job::{self, FinishedJob, JobError, JobRun, JobSpec};
use crate::execute::progress::{Planned, Progress};
use crate::execute::{chains, interrupt};
use crate::results::lock::DirLock;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::SweepDir;
use crate::store::{self, JobMeta};
use rayon::prelude::*;
use std::panic::{self, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// Commit of the sources this binary was built from (or `unknown`).
pub const GIT_COMMIT: &str = env!("SWEEP_GIT_COMMIT");

/// How to run.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// Worker threads (one job each).
    pub threads: usize,
    /// Wall seconds between checkpoints.
    pub checkpoint_seconds: f64,
    /// Bars on a terminal, plain lines otherwise.
    pub interactive: bool,
}

/// What a run did.
#[derive(Debug, Clone, Default)]
pub struct RunReport {
    /// Jobs considered.
    pub total: usize,
    /// Already done (validated) and skipped.
    pub skipped: usize,
    /// Finished now.
    pub finished: usize,
    /// Of those run now, how many continued from a checkpoint.
    pub resumed: usize,
    /// Failed now: label and reason.
    pub failed: Vec<(String, String)>,
    /// Invalid job files moved aside, to be rerun.
    pub moved_aside: Vec<PathBuf>,
    /// Stopped by a signal and checkpointed: label and simulated time.
    pub interrupted: Vec<(String, f64)>,
    /// Not started because a signal came first.
    pub not_started: usize,
    /// Links of continuation chains not started because an earlier link of their chain
    /// failed (they need its bed; the next run retries the chain from the failed link).
    pub chain_stopped: usize,
    /// The cost model's projection of the jobs to run now (job seconds, the part left of
    /// resumed ones).
    pub projected_seconds: f64,
    /// Its wall time on the run's threads.
    pub projected_wall: f64,
    /// Job seconds the jobs finished now took in this run.
    pub measured_seconds: f64,
    /// The projection of those same jobs.
    pub projected_finished: f64,
    /// Wall seconds of this run.
    pub wall_seconds: f64,
}

enum Message {
    Finished(usize, Box<FinishedJob>),
    Failed(usize, String),
    Interrupted(usize, f64),
}

/// Runs every job of `jobs` that is not done yet. `lock` is the caller's hold on the
/// directory (see [`crate::results::lock`]); the jobs running are recorded in it.
pub fn run_jobs(
    dir: &SweepDir,
    jobs: &[SweepJob],
    opts: &RunOptions,
    lock: &DirLock,
) -> anyhow::Result<RunReport> {
    let mut report = RunReport {
        total: jobs.len(),
        ..RunReport::default()
    };
    let (todo, plan) = triage(dir, jobs, &mut report)?;
    report.projected_seconds = plan.iter().map(Planned::share).sum();
    report.projected_wall = projected_wall(&plan, opts.threads);
    let plan_copy = plan.clone();
    let progress = Progress::new(plan, opts.threads, opts.interactive);
    if !todo.is_empty() {
        progress.println(&format!(
            "projected: {} of job time for {} to run, about {} wall on {} (cost model, \
             docs/sweep.md)",
            cost::human(report.projected_seconds),
            cost::count(todo.len(), "job"),
            cost::human(report.projected_wall),
            cost::count(opts.threads, "thread")
        ));
    }
    let started = std::time::Instant::now();
    for p in &report.moved_aside {
        progress.println(&format!(
            "invalid job file moved aside to {}; rerunning it",
            p.display()
        ));
    }
    if report.skipped > 0 {
        progress.println(&format!(
            "{} of {} jobs already done",
            report.skipped, report.total
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads)
        .build()?;
    let (tx, rx) = mpsc::channel::<Message>();
    std::thread::scope(|scope| {
        let writer = scope.spawn(|| write_results(dir, &todo, &plan_copy, rx, &progress, lock));
        let chains = chains::group(&todo);
        let stopped = AtomicUsize::new(0);
        pool.install(|| {
            chains
                .par_iter()
                .with_max_len(1)
                .for_each_with(tx, |tx, chain| {
                    let left = run_chain(dir, &todo, chain, opts, &progress, lock, tx);
                    stopped.fetch_add(left, Ordering::Relaxed);
                });
        });
        report.chain_stopped = stopped.into_inner();
        let ended = writer.join().expect("writer thread panicked");
        report.finished = ended.finished;
        report.measured_seconds = ended.measured_seconds;
        report.projected_finished = ended.projected_finished;
        report.resumed = ended.resumed;
        report.failed = ended.failed;
        report.interrupted = ended.interrupted;
    });
    report.not_started = todo.len()
        - report.finished
        - report.failed.len()
        - report.interrupted.len()
        - report.chain_stopped;
    report.wall_seconds = started.elapsed().as_secs_f64();
    progress.finish();
    Ok(report)
}

/// Wall seconds the cost model projects for `plan` on `threads` workers, before anything
/// is measured.
fn projected_wall(plan: &[Planned], threads: usize) -> f64 {
    let pending: Vec<_> = plan
        .iter()
        .map(|p| (p.share(), p.t_end - p.t_start, Standing::Pending))
        .collect();
    Eta::new(&pending).wall_seconds(threads)
}

/// Decides what to run; removes leftovers of killed processes (of these jobs only).
/// Also returns each job's cost plan (projection, `t_end`, the time it resumes from).
fn triage<'a>(
    dir: &SweepDir,
    jobs: &'a [SweepJob],
    report: &mut RunReport,
) -> anyhow::Result<(Vec<&'a SweepJob>, Vec<Planned>)> {
    std::fs::create_dir_all(dir.jobs_dir())?;
    let ids: std::collections::BTreeSet<&str> = jobs.iter().map(|j| j.id.as_str()).collect();
    let owned = |name: &str| name.split_once('.').is_some_and(|(id, _)| ids.contains(id));
    atomic::cleanup_temps(&dir.jobs_dir(), owned)?;
    let (mut todo, mut plan) = (Vec::new(), Vec::new());
    for j in jobs {
        let st = status::job_status(dir, j);
        let h5 = dir.job_h5(&j.id);
        match st.state {
            JobState::Done => {
                report.skipped += 1;
                remove_if_exists(&dir.job_ckpt(&j.id))?;
                remove_if_exists(&dir.job_failed(&j.id))?;
                continue;
            }
            JobState::Failed if h5.exists() => {
                report.moved_aside.push(atomic::move_aside(&h5, "invalid")?);
            }
            _ => {}
        }
        plan.push(Planned {
            projected: st.projected_seconds,
            t_end: st.t_end,
            t_start: if st.state == JobState::Interrupted {
                st.t_reached
            } else {
                0.0
            },
        });
        todo.push(j);
    }
    Ok((todo, plan))
}

fn remove_if_exists(p: &std::path::Path) -> std::io::Result<()> {
    match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

/// Runs the links of one chain in order (a job without continuation is a chain of one);
/// a link that does not finish ends its chain, the rest waiting for the next run. Returns
/// how many links a failed link left unstarted (0 if the chain ended or was interrupted).
fn run_chain(
    dir: &SweepDir,
    todo: &[&SweepJob],
    chain: &[usize],
    opts: &RunOptions,
    progress: &Progress,
    lock: &DirLock,
    tx: &mut mpsc::Sender<Message>,
) -> usize {
    let mut last: Option<(&str, sediment_core::BedState)> = None;
    for (pos, &k) in chain.iter().enumerate() {
        if interrupt::requested() {
            return 0;
        }
        let j = todo[k];
        lock.job_started(&j.id);
        let start = chains::start_bed(dir, j, last.as_ref().map(|(id, b)| (*id, b)));
        let msg = match start {
            Ok(start) => run_one(dir, j, k, start.as_ref(), opts, progress),
            Err(reason) => Message::Failed(k, reason),
        };
        let finished = matches!(msg, Message::Finished(..));
        let failed = matches!(msg, Message::Failed(..));
        // Only a link with a successor needs its bed kept (a plain job is a chain of one).
        last = match &msg {
            Message::Finished(_, f) if pos + 1 < chain.len() => {
                Some((j.id.as_str(), f.final_bed.clone()))
            }
            _ => None,
        };
        let _ = tx.send(msg);
        if !finished {
            return if failed { chain.len() - pos - 1 } else { 0 };
        }
    }
    0
}

fn run_one(
    dir: &SweepDir,
    j: &SweepJob,
    k: usize,
    start: Option<&sediment_core::BedState>,
    opts: &RunOptions,
    progress: &Progress,
) -> Message {
    let label = j.label();
    progress.job_started(k, &label);
    let spec = JobSpec {
        id: &j.id,
        params_hash: &j.params_hash,
        scenario: &j.scenario,
        ckpt_path: dir.job_ckpt(&j.id),
        checkpoint_seconds: opts.checkpoint_seconds,
        start,
    };
    // An engine panic is a failed job, not a lost sweep.
    let result = panic::catch_unwind(AssertUnwindSafe(|| {
        job::run(&spec, &mut |t| progress.job_tick(k, t), &mut |note| {
            progress.println(&note)
        })
    }));
    match result {
        Ok(Ok(run)) => Message::Finished(k, Box::new(run)),
        Ok(Err(JobError::Interrupted { sim_time })) => Message::Interrupted(k, sim_time),
        Ok(Err(e)) => Message::Failed(k, e.to_string()),
        Err(p) => Message::Failed(k, format!("engine panicked: {}", panic_text(&p))),
    }
}

fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "(no message)".into())
}

/// What the writer thread saw end.
#[derive(Default)]
struct Ended {
    finished: usize,
    measured_seconds: f64,
    projected_finished: f64,
    resumed: usize,
    failed: Vec<(String, String)>,
    interrupted: Vec<(String, f64)>,
}

/// The writer thread: the only writer of job files.
fn write_results(
    dir: &SweepDir,
    todo: &[&SweepJob],
    plan: &[Planned],
    rx: mpsc::Receiver<Message>,
    progress: &Progress,
    lock: &DirLock,
) -> Ended {
    let mut ended = Ended::default();
    for msg in rx {
        let (k, outcome) = match msg {
            Message::Finished(k, f) => (k, write_job_file(dir, todo[k], &f).map(|()| f.run)),
            Message::Failed(k, reason) => (k, Err(reason)),
            Message::Interrupted(k, t) => {
                let j = todo[k];
                lock.job_ended(&j.id);
                progress.println(&format!(
                    "stopped {} at t = {t:.3} (checkpointed)",
                    j.label()
                ));
                ended.interrupted.push((j.label(), t));
                continue;
            }
        };
        let j = todo[k];
        lock.job_ended(&j.id);
        match outcome {
            Ok(run) => {
                ended.finished += 1;
                ended.measured_seconds += run.wall_seconds - run.prior_wall_seconds;
                ended.projected_finished += plan[k].share();
                ended.resumed += usize::from(run.resumed_from > 0.0);
                let note = stop_note(&run);
                progress.job_done(k, &j.label(), run.wall_seconds, run.events, note.as_deref());
            }
            Err(reason) => {
                if let Err(e) = record_failure(dir, j, &reason) {
                    progress.println(&format!("cannot record failure of {}: {e}", j.label()));
                }
                progress.job_failed(k, &j.label(), &reason);
                ended.failed.push((j.label(), reason));
            }
        }
    }
    ended
}

/// How the adaptive stop rule ended a run, for the progress line (`None` if it was off).
pub fn stop_note(run: &JobRun) -> Option<String> {
    let stop = &run.output.stop;
    stop.adaptive.then(|| stop.summary())
}

/// The root attributes of a job file.
pub fn job_meta(j: &SweepJob, run: &JobRun) -> JobMeta {
    JobMeta {
        job_id: j.id.clone(),
        profile: j.profile.name().to_string(),
        u_star: j.u_star,
        seed: j.engine_seed,
        seed_index: j.seed_index,
        scenario_json: j.scenario_json(),
        params_hash: j.params_hash.clone(),
        engine_version: sediment_core::ENGINE_VERSION.to_string(),
        git_commit: GIT_COMMIT.to_string(),
        wall_seconds: run.wall_seconds,
        events: run.events,
        n_grains: run.output.n_grains as u64,
        ensemble: j.ensemble(),
        after_job: j.after.clone(),
    }
}

/// The job file of a finished job, with the bed it ended with (so any finished job can be
/// continued).
fn write_job_file(dir: &SweepDir, j: &SweepJob, f: &FinishedJob) -> Result<(), String> {
    let meta = job_meta(j, &f.run);
    store::write_job_with_bed(&dir.job_h5(&j.id), &meta, &f.run.output, &f.final_bed)
        .map_err(|e| format!("cannot write job file: {e}"))?;
    // The job file is safely in place; the checkpoint and any old failure are obsolete.
    let _ = remove_if_exists(&dir.job_ckpt(&j.id));
    let _ = remove_if_exists(&dir.job_failed(&j.id));
    Ok(())
}

fn record_failure(dir: &SweepDir, j: &SweepJob, reason: &str) -> std::io::Result<()> {
    let record = serde_json::json!({
        "job_id": j.id,
        "label": j.label(),
        "params_hash": j.params_hash,
        "reason": crate::one_line::flatten(reason),
    });
    atomic::write_bytes(&dir.job_failed(&j.id), record.to_string().as_bytes())
}
