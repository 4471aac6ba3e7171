//! The state of every job in a results directory, from the files and the directory's
//! lock: done (a job file that validates), running (a live `sweep run` holding the
//! directory runs it now), interrupted (a checkpoint and no live run on it; resumable, or
//! a Slurm task running it), failed (a `.failed.json`, or a job file that does not
//! validate), pending (nothing yet).
//!
//! Owns the scan and its two renderings (table, JSON), with the sweep's remaining time from
//! the cost model ([`crate::define::cost`]). It does not change any file.

use crate::define::cost::{self, Eta, Standing};
use crate::define::SweepJob;
use crate::execute::checkpoint_file::{self, CheckpointHead};
use crate::results::sweep_dir::SweepDir;
use crate::store;
use serde::Serialize;
use std::collections::BTreeMap;

/// The state of one job.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum JobState {
    /// Its job file exists and validates.
    Done,
    /// A live `sweep run` on this directory is running it now.
    Running,
    /// A checkpoint exists and no live `sweep run` holds the job: interrupted (resumable),
    /// or running in a `sweep run-job` (Slurm) task.
    Interrupted,
    /// It failed, or its job file is invalid; `sweep run` retries it.
    Failed,
    /// Not started.
    Pending,
}

impl JobState {
    /// Name as printed.
    pub fn name(self) -> &'static str {
        match self {
            JobState::Done => "done",
            JobState::Running => "running",
            JobState::Interrupted => "interrupted",
            JobState::Failed => "failed",
            JobState::Pending => "pending",
        }
    }
}

/// One line of `sweep status`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JobStatus {
    /// Index in the expansion.
    pub index: usize,
    /// Job id.
    pub id: String,
    /// Profile name.
    pub profile: String,
    /// A continuation link's branch (`up`, `down`, `lead`); absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub branch: Option<&'static str>,
    /// Shear velocity.
    pub u_star: f64,
    /// Replica index.
    pub seed_index: u32,
    /// The state.
    pub state: JobState,
    /// Why it failed, where an interrupted job stands, or how a done job with the adaptive
    /// stop rule ended (`None` for a done fixed-length job).
    pub reason: Option<String>,
    /// Simulated time reached (t0): `t_end` when done, the checkpoint's when running or
    /// interrupted, 0 otherwise.
    pub t_reached: f64,
    /// The job's `run.t_end` (t0).
    pub t_end: f64,
    /// Job seconds spent so far: the job file's when done, the checkpoint's when running
    /// or interrupted, 0 otherwise.
    pub job_seconds: f64,
    /// The cost model's projection of the whole job (job seconds, [`cost::projected`]).
    pub projected_seconds: f64,
}

/// Header of a checkpoint file that status reads (the checkpoint itself is skipped).
#[derive(serde::Deserialize)]
struct FailedFile {
    reason: String,
}

/// The states of a published directory (no job files; see
/// [`crate::figures::current_summary`]): a job is done if the summary holds it.
pub fn from_summary(jobs: &[SweepJob], done_ids: &[String]) -> Vec<JobStatus> {
    jobs.iter()
        .map(|j| JobStatus {
            index: j.index,
            id: j.id.clone(),
            profile: j.profile.name().to_string(),
            branch: j.branch.map(|b| b.name()),
            u_star: j.u_star,
            seed_index: j.seed_index,
            state: if done_ids.contains(&j.id) {
                JobState::Done
            } else {
                JobState::Pending
            },
            reason: None,
            t_reached: 0.0,
            t_end: j.scenario.run.t_end,
            job_seconds: 0.0,
            projected_seconds: cost::projected(j),
        })
        .collect()
}

/// Scans the files of every job; jobs a live `sweep run` holds are `running`.
pub fn scan(dir: &SweepDir, jobs: &[SweepJob]) -> Vec<JobStatus> {
    let running = crate::results::lock::live_running(dir).unwrap_or_default();
    jobs.iter()
        .map(|j| {
            let mut s = job_status(dir, j);
            if running.contains(&j.id) && s.state != JobState::Done {
                s.state = JobState::Running;
            }
            s
        })
        .collect()
}

/// The state of one job.
pub fn job_status(dir: &SweepDir, job: &SweepJob) -> JobStatus {
    let found = state_of(dir, job);
    JobStatus {
        index: job.index,
        id: job.id.clone(),
        profile: job.profile.name().to_string(),
        branch: job.branch.map(|b| b.name()),
        u_star: job.u_star,
        seed_index: job.seed_index,
        state: found.state,
        reason: found.reason,
        t_reached: found.t_reached,
        t_end: job.scenario.run.t_end,
        job_seconds: found.job_seconds,
        projected_seconds: cost::projected(job),
    }
}

/// What the files say of one job.
struct Found {
    state: JobState,
    reason: Option<String>,
    t_reached: f64,
    job_seconds: f64,
}

impl Found {
    fn new(state: JobState, reason: Option<String>) -> Found {
        Found {
            state,
            reason,
            t_reached: 0.0,
            job_seconds: 0.0,
        }
    }
}

fn state_of(dir: &SweepDir, job: &SweepJob) -> Found {
    let h5 = dir.job_h5(&job.id);
    if h5.exists() {
        return match store::validate_job(&h5, &job.params_hash) {
            Ok(()) => Found {
                t_reached: job.scenario.run.t_end,
                job_seconds: store::read_job_seconds(&h5).unwrap_or(0.0),
                ..Found::new(JobState::Done, done_reason(&h5))
            },
            Err(e) => Found::new(
                JobState::Failed,
                Some(format!(
                    "invalid job file ({e}); `sweep run` moves it aside and reruns it"
                )),
            ),
        };
    }
    if let Ok(text) = std::fs::read_to_string(dir.job_failed(&job.id)) {
        let reason = serde_json::from_str::<FailedFile>(&text)
            .map(|f| f.reason)
            .unwrap_or_else(|e| format!("unreadable failure record: {e}"));
        return Found::new(JobState::Failed, Some(reason));
    }
    let ckpt = dir.job_ckpt(&job.id);
    if let Ok(bytes) = std::fs::read(&ckpt) {
        let head = checkpoint_file::decode_head(&bytes);
        let usable = head
            .as_ref()
            .ok()
            .filter(|h| h.params_hash == job.params_hash);
        return Found {
            t_reached: usable.map_or(0.0, |h| h.sim_time),
            job_seconds: usable.map_or(0.0, |h| h.wall_seconds),
            ..Found::new(
                JobState::Interrupted,
                Some(checkpoint_reason(&ckpt, &head, job)),
            )
        };
    }
    Found::new(JobState::Pending, None)
}

/// How a done job ended, if the adaptive rule could have shortened it.
fn done_reason(h5: &std::path::Path) -> Option<String> {
    match store::read_job_stop(h5) {
        Ok(stop) if stop.adaptive => Some(stop.summary()),
        Ok(_) => None,
        Err(e) => Some(format!("stop record unreadable: {e}")),
    }
}

fn checkpoint_reason(
    path: &std::path::Path,
    head: &Result<CheckpointHead, String>,
    job: &SweepJob,
) -> String {
    let age = std::fs::metadata(path)
        .and_then(|m| m.modified())
        .ok()
        .and_then(|t| t.elapsed().ok())
        .map(|d| format!(", written {:.0} s ago", d.as_secs_f64()))
        .unwrap_or_default();
    match head {
        Ok(h) if h.params_hash == job.params_hash => {
            let of = if job.scenario.stop.enabled {
                "of at most"
            } else {
                "of"
            };
            format!("checkpoint at t = {:.2} {of} {}{age}", h.sim_time, h.t_end)
        }
        Ok(_) => "checkpoint of other parameters (stale); `sweep run` sets it aside".into(),
        Err(why) => format!(
            "checkpoint unreadable ({why}); `sweep run` sets it aside and restarts the job \
             from t = 0"
        ),
    }
}

/// Counts per state (`done`, `running`, `interrupted`, `failed`, `pending`, `total`).
pub fn counts(statuses: &[JobStatus]) -> BTreeMap<&'static str, usize> {
    let mut c: BTreeMap<&'static str, usize> =
        ["done", "running", "interrupted", "failed", "pending"]
            .into_iter()
            .map(|k| (k, 0))
            .collect();
    for s in statuses {
        *c.entry(s.state.name()).or_default() += 1;
    }
    c.insert("total", statuses.len());
    c
}

/// The sweep's remaining time from the cost model, corrected by what its jobs measured.
pub fn eta(statuses: &[JobStatus]) -> Eta {
    let jobs: Vec<(f64, f64, Standing)> = statuses
        .iter()
        .map(|s| {
            let standing = match s.state {
                JobState::Done => Standing::Done {
                    seconds: s.job_seconds,
                },
                _ if s.t_reached > 0.0 => Standing::Partial {
                    t: s.t_reached,
                    seconds: s.job_seconds,
                },
                _ => Standing::Pending,
            };
            (s.projected_seconds, s.t_end, standing)
        })
        .collect();
    Eta::new(&jobs)
}

/// Threads a sweep would run on here: every core, as `sweep run` defaults to.
fn threads_here() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The `--json` rendering: `{"jobs": [...], "counts": {...}, "eta": {...}}`.
pub fn to_json(statuses: &[JobStatus]) -> String {
    let e = eta(statuses);
    serde_json::json!({
        "jobs": statuses,
        "counts": counts(statuses),
        "eta": {
            "projected_job_seconds": e.projected_total,
            "correction": e.correction,
            "remaining_job_seconds": e.remaining,
            "threads": threads_here(),
            "remaining_wall_seconds": e.wall_seconds(threads_here()),
        },
    })
    .to_string()
}

/// One line: projected, spent and remaining time of the sweep.
pub fn eta_line(statuses: &[JobStatus]) -> String {
    let e = eta(statuses);
    let spent: f64 = statuses.iter().map(|s| s.job_seconds).sum();
    let threads = threads_here();
    format!(
        "time: projected {} of job time in all (cost model); spent {}; left about {} \
         of job time, {} wall on {} (projections × {:.2} on average, measured per decade of cost)",
        cost::human(e.projected_total),
        cost::human(spent),
        cost::human(e.remaining),
        cost::human(e.wall_seconds(threads)),
        cost::count(threads, "thread"),
        e.correction
    )
}

/// The table rendering.
pub fn to_table(statuses: &[JobStatus]) -> String {
    let mut out = format!(
        "{:>5}  {:16}  {:9}  {:>8}  {:>4}  {:11}  reason\n",
        "index", "id", "profile", "u*", "seed", "state"
    );
    for s in statuses {
        out.push_str(&format!(
            "{:>5}  {:16}  {:9}  {:>8}  {:>4}  {:11}  {}\n",
            s.index,
            s.id,
            match s.branch {
                Some(b) => format!("{} {b}", s.profile),
                None => s.profile.clone(),
            },
            s.u_star,
            s.seed_index,
            s.state.name(),
            crate::one_line::flatten(s.reason.as_deref().unwrap_or(""))
        ));
    }
    let c = counts(statuses);
    out.push_str(&format!(
        "{} jobs: {} done, {} running, {} interrupted, {} failed, {} pending\n",
        c["total"], c["done"], c["running"], c["interrupted"], c["failed"], c["pending"]
    ));
    out.push_str(&eta_line(statuses));
    out.push('\n');
    out
}
