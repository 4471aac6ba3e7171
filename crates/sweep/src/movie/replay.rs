//! Replaying a stored job: its scenario from the file, the frame instants checked against
//! the run, the engine stepped to each of them, and the replay's q(t) compared with the
//! stored one.
//!
//! Owns the frame schedule (frames at sample instants of the job, so each has a stored q to
//! be checked against) and the snapshot of the engine's state a frame shows. The replay
//! starts at t = 0: a finished job keeps no checkpoint (its `.ckpt.json` is removed when
//! the job file is written), and the engine is deterministic, so the replay is the stored
//! run as long as the engine build is the same. Reads the job file through
//! [`crate::store`]; does not draw ([`super::render`]).

use super::render::{FrameData, FrameGrain, MotionClass};
use super::MovieError;
use crate::store::{self, StoreError};
use sediment_core::scenario::RegimeCriterion;
use sediment_core::{BedState, HopNow, RegimeNow, Scenario, Simulation};
use std::path::{Path, PathBuf};

/// What the replay needs from a job file.
#[derive(Debug, Clone)]
pub struct StoredJob {
    /// The job file.
    pub path: PathBuf,
    /// Its scenario (`scenario_json`), every parameter included.
    pub scenario: Scenario,
    /// The stored sample instants and q(t).
    pub t: Vec<f64>,
    /// q at those instants.
    pub q: Vec<f64>,
    /// Commit of the build that made the job.
    pub git_commit: String,
    /// The bed the run started from: a continuation link's predecessor's final bed
    /// (`None`: the scenario's fresh bed).
    pub start: Option<BedState>,
}

impl StoredJob {
    /// The sample interval of the job (t0).
    pub fn dt_sample(&self) -> f64 {
        self.scenario.run.sample_interval
    }

    /// The last stored sample instant (t0): the end of the run as far as the movie goes.
    pub fn t_last(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }
}

/// Reads and checks a job file: the current layout, a scenario this engine accepts, and a
/// q(t) to check the replay against.
pub fn load(path: &Path) -> Result<StoredJob, MovieError> {
    let older = |reason: String| MovieError::Layout {
        path: path.to_path_buf(),
        reason,
    };
    if !path.is_file() {
        return Err(MovieError::Input(format!(
            "JOB.h5 {}: no such file",
            path.display()
        )));
    }
    let rec = match store::read_job(path) {
        Ok(rec) => rec,
        // Name what is missing: the layout check says which object, a read error only that
        // one failed.
        Err(read_err) => {
            return Err(match store::validate_job(path, "") {
                Err(StoreError::Invalid { reason, .. }) => older(reason),
                _ => older(read_err.to_string()),
            })
        }
    };
    store::validate_job(path, &rec.meta.params_hash).map_err(|e| match e {
        StoreError::Invalid { reason, .. } => older(reason),
        other => older(other.to_string()),
    })?;
    let scenario: Scenario = serde_json::from_str(&rec.meta.scenario_json).map_err(|e| {
        older(format!(
            "its scenario_json does not parse in this build ({e})"
        ))
    })?;
    scenario
        .validate()
        .map_err(|e| older(format!("its scenario_json is refused by this build ({e})")))?;
    if rec.flux.q.is_empty() {
        return Err(MovieError::Input(format!(
            "JOB.h5 {}: the job stored no q(t) (observe.flux off): the replay cannot be checked",
            path.display()
        )));
    }
    let (dt_s, dt_d) = (scenario.run.sample_interval, scenario.drag.interval);
    let ratio = dt_s / dt_d;
    if (ratio - ratio.round()).abs() > 1e-9 * ratio.max(1.0) || ratio.round() < 1.0 {
        return Err(MovieError::Input(format!(
            "JOB.h5 {}: its run.sample_interval {dt_s} is not a whole number of drag.interval {dt_d}; frames are drawn at the engine's sync points",
            path.display()
        )));
    }
    let start = match &rec.meta.after_job {
        None => None,
        Some(id) => Some(predecessor_bed(path, id)?),
    };
    Ok(StoredJob {
        path: path.to_path_buf(),
        scenario,
        t: rec.flux.t,
        q: rec.flux.q,
        git_commit: rec.meta.git_commit,
        start,
    })
}

/// The final bed of job `id`, the predecessor of the continuation link at `path`: its job
/// file lies next to the link's, in the sweep's `jobs/`.
fn predecessor_bed(path: &Path, id: &str) -> Result<BedState, MovieError> {
    let before = path.with_file_name(format!("{id}.h5"));
    store::read_job_bed(&before).map_err(|e| {
        MovieError::Input(format!(
            "JOB.h5 {}: a continuation link, it started from the final bed of job {id}, \
             which the replay needs next to it ({e})",
            path.display()
        ))
    })
}

/// The frames to draw: sample indices `first, first + stride, …` (`count` of them).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Schedule {
    /// Sample index of the first frame.
    pub first: usize,
    /// Samples between frames.
    pub stride: usize,
    /// Number of frames.
    pub count: usize,
}

/// Checks `--from`, `--to` and `--every` against the job and returns the frames: each at a
/// stored sample instant, from `from` to `to` inclusive.
pub fn schedule(
    job: &StoredJob,
    from: Option<f64>,
    to: Option<f64>,
    every: Option<f64>,
) -> Result<Schedule, MovieError> {
    let dt = job.dt_sample();
    let t_last = job.t_last();
    let range = format!("0 … {t_last} t0");
    let bad = |opt: &str, v: f64, why: String| MovieError::Input(format!("{opt} {v}: {why}"));
    let from = from.unwrap_or(0.0);
    let to = to.unwrap_or(t_last);
    for (opt, v) in [("--from", from), ("--to", to)] {
        if !v.is_finite() || v < -1e-9 * dt || v > t_last + 1e-9 * dt {
            return Err(bad(opt, v, format!("outside the run ({range})")));
        }
    }
    if from > to {
        return Err(MovieError::Input(format!(
            "--from {from} is after --to {to}; allowed: --from ≤ --to within {range}"
        )));
    }
    let every = every.unwrap_or(dt);
    if !(every.is_finite() && every > 0.0) {
        return Err(bad(
            "--every",
            every,
            format!("must be > 0 (a multiple of the job's sample interval {dt} t0)"),
        ));
    }
    let whole = |v: f64, opt: &str| -> Result<usize, MovieError> {
        let k = (v / dt).round();
        if (k * dt - v).abs() > 1e-6 * dt {
            return Err(bad(
                opt,
                v,
                format!("not a multiple of the job's sample interval {dt} t0 (frames are drawn at samples, whose stored q checks the replay)"),
            ));
        }
        Ok(k as usize)
    };
    let first = whole(from, "--from")?;
    let stride = whole(every, "--every")?;
    if stride == 0 {
        return Err(bad(
            "--every",
            every,
            format!("must be ≥ the job's sample interval {dt} t0"),
        ));
    }
    let last = ((to / dt) + 1e-6).floor() as usize;
    let last = last.min(job.t.len() - 1);
    let count = (last - first) / stride + 1;
    Ok(Schedule {
        first,
        stride,
        count,
    })
}

/// How the replay went.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayCheck {
    /// Frames compared.
    pub frames: usize,
    /// Frames whose replayed q equals the stored one bit for bit.
    pub identical: usize,
    /// Largest |q_replay − q_stored| over the frames (l0²/t0).
    pub max_abs_diff: f64,
    /// The replayed q at the frame instants.
    pub q_replayed: Vec<f64>,
}

/// Replays the job from t = 0, calls `on_frame` at each frame of `sched`, then compares the
/// replay's q at the frame instants with the stored q(t).
pub fn run(
    job: &StoredJob,
    sched: Schedule,
    mut on_frame: impl FnMut(&FrameData) -> Result<(), MovieError>,
) -> Result<ReplayCheck, MovieError> {
    let mut sim = match &job.start {
        Some(bed) => Simulation::from_bed(&job.scenario, bed)?,
        None => Simulation::new(&job.scenario)?,
    };
    let dt = job.dt_sample();
    let tol = 1e-9 * job.scenario.drag.interval;
    let indices: Vec<usize> = (0..sched.count)
        .map(|k| sched.first + k * sched.stride)
        .collect();
    for &i in &indices {
        let t_frame = i as f64 * dt;
        while sim.time() < t_frame - tol && !sim.is_finished() {
            sim.step()?;
        }
        if (sim.time() - t_frame).abs() > tol {
            return Err(MovieError::Input(format!(
                "JOB.h5 {}: the replay reached t = {} but no sync point at the frame t = {t_frame} (the run ended or the engine build differs)",
                job.path.display(),
                sim.time()
            )));
        }
        on_frame(&snapshot(&sim, criterion(&job.scenario)))?;
    }
    let out = sim.finish();
    let q = out.flux.map(|f| f.q).unwrap_or_default();
    let mut check = ReplayCheck {
        frames: indices.len(),
        identical: 0,
        max_abs_diff: 0.0,
        q_replayed: Vec::with_capacity(indices.len()),
    };
    for &i in &indices {
        let replayed = q.get(i).copied().unwrap_or(f64::NAN);
        let stored = job.q[i];
        if replayed.to_bits() == stored.to_bits() {
            check.identical += 1;
        }
        let d = (replayed - stored).abs();
        check.max_abs_diff = if d.is_nan() {
            f64::NAN
        } else {
            check.max_abs_diff.max(d)
        };
        check.q_replayed.push(replayed);
    }
    Ok(check)
}

/// The state at the current sync point: positions (every grain's clock is the simulation's
/// between steps), velocities after the sync point's drag kick, and the regimes.
fn snapshot(sim: &Simulation, criterion: RegimeCriterion) -> FrameData {
    let (classes, bed_surface) = regimes(sim, criterion);
    let grains = sim
        .grains()
        .grains
        .iter()
        .enumerate()
        .map(|(i, g)| FrameGrain {
            x: g.x,
            y: g.y,
            vx: g.vx,
            vy: g.vy,
            radius: g.radius,
            class: classes.as_ref().map(|c| c[i]),
        })
        .collect();
    FrameData {
        t: sim.time(),
        grains,
        bed_surface,
    }
}

/// The criterion the job's regime readings lead with (the movie colours by it).
fn criterion(s: &Scenario) -> RegimeCriterion {
    s.observe.regimes.map(|r| r.criterion).unwrap_or_default()
}

/// Each grain's class under `criterion` and the bed surface now, from the engine's regimes
/// observer (`None` when the scenario switched it off). Under the hop criterion a grain in
/// the bed is creep and an airborne one flight until it rises above the saltation level.
fn regimes(
    sim: &Simulation,
    criterion: RegimeCriterion,
) -> (Option<Vec<MotionClass>>, Option<f64>) {
    let Some(now) = sim.regimes_now() else {
        return (None, None);
    };
    let classes = now
        .grains
        .iter()
        .zip(now.hops.iter().map(Some).chain(std::iter::repeat(None)))
        .map(|(c, h)| match (c, criterion, h) {
            (RegimeNow::Rest, _, _) => MotionClass::Rest,
            (_, RegimeCriterion::Hop, Some(HopNow::Bed)) => MotionClass::Creep,
            (_, RegimeCriterion::Hop, Some(HopNow::Hop)) => MotionClass::Flight,
            (_, RegimeCriterion::Hop, Some(HopNow::Saltation)) => MotionClass::Saltation,
            (RegimeNow::Creep, _, _) => MotionClass::Creep,
            (RegimeNow::Saltation, _, _) => MotionClass::Saltation,
            (RegimeNow::InFlight { .. }, _, _) => MotionClass::Flight,
        })
        .collect();
    (Some(classes), Some(now.bed_surface))
}

/// True if the scenario runs the regimes observer (classes and bed surface).
pub fn has_regimes(s: &Scenario) -> bool {
    s.observe.regimes.is_some()
}
