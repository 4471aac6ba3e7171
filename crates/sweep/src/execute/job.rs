//! One job: scenario → simulation → `RunOutput`, with checkpoints every N wall seconds and
//! resume from the last one.
//!
//! Owns the checkpoint file (`<id>.ckpt.json`: a small header, then the engine's
//! `Checkpoint`, serialised with serde_json whose `float_roundtrip` keeps every f64
//! bit-exact). It does not write job files (the writer thread does, through
//! [`crate::store`]) and knows nothing of terminals: progress goes to a callback.

use crate::atomic;
use crate::execute::interrupt;
use sediment_core::{Checkpoint, RunOutput, Scenario, SimError, Simulation};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use thiserror::Error;

/// How often the progress callback is called (wall time).
const PROGRESS_EVERY: Duration = Duration::from_millis(200);

/// What one job needs to know to run.
#[derive(Debug, Clone)]
pub struct JobSpec<'a> {
    /// Job id (stored in the checkpoint header).
    pub id: &'a str,
    /// sha256 of the full scenario; a checkpoint of other parameters is never resumed.
    pub params_hash: &'a str,
    /// The scenario.
    pub scenario: &'a Scenario,
    /// Where the checkpoint lives.
    pub ckpt_path: PathBuf,
    /// Wall seconds between checkpoints (0: after every engine step).
    pub checkpoint_seconds: f64,
}

/// A finished run.
#[derive(Debug, Clone)]
pub struct JobRun {
    /// The engine's output.
    pub output: RunOutput,
    /// Wall seconds, summed over every session that worked on the job.
    pub wall_seconds: f64,
    /// Events executed.
    pub events: u64,
    /// Simulated time at which this session started (0 unless resumed).
    pub resumed_from: f64,
    /// Wall seconds of the earlier sessions (0 unless resumed).
    pub prior_wall_seconds: f64,
}

/// Why a job did not finish.
#[derive(Debug, Error)]
pub enum JobError {
    /// The engine refused or broke.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// A stop signal arrived ([`interrupt`]); the run is checkpointed at `sim_time`.
    #[error("interrupted by a signal at t = {sim_time:.3}; checkpoint written")]
    Interrupted {
        /// Simulated time of the checkpoint (t0).
        sim_time: f64,
    },
    /// The checkpoint could not be written.
    #[error("cannot write checkpoint {path}: {error}")]
    Checkpoint {
        /// Its path.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
}

/// Where a running job stands, for progress display.
#[derive(Debug, Clone, Copy)]
pub struct Tick {
    /// Simulated time (t0).
    pub sim_time: f64,
    /// `run.t_end` (t0): the run's length, or its maximum if the adaptive stop rule is on
    /// (the job may then finish before reaching it).
    pub t_end: f64,
    /// Events executed so far (including earlier sessions).
    pub events: u64,
}

#[derive(Serialize, Deserialize)]
struct CheckpointFile {
    job_id: String,
    params_hash: String,
    sim_time: f64,
    t_end: f64,
    wall_seconds: f64,
    checkpoint: Checkpoint,
}

/// Runs a job to its end, resuming from its checkpoint if one of the same parameters
/// exists; a stop signal checkpoints it and returns [`JobError::Interrupted`]. A checkpoint that does not parse, is of other parameters, or that the engine
/// rejects is moved aside (`.rejected-N`) and the job starts from t = 0.
pub fn run(spec: &JobSpec, on_tick: &mut dyn FnMut(Tick)) -> Result<JobRun, JobError> {
    let (mut sim, prior_wall) = match resume(spec) {
        Some(r) => r,
        None => (Simulation::new(spec.scenario)?, 0.0),
    };
    let resumed_from = sim.time();
    let t_end = spec.scenario.run.t_end;
    let start = Instant::now();
    let mut last_ckpt = start;
    let mut last_tick = start;
    let interval = Duration::from_secs_f64(spec.checkpoint_seconds);
    while !sim.is_finished() {
        sim.step()?;
        let now = Instant::now();
        if interrupt::requested() && !sim.is_finished() {
            write_checkpoint(spec, &sim, prior_wall + (now - start).as_secs_f64())?;
            on_tick(tick(&sim, t_end));
            return Err(JobError::Interrupted {
                sim_time: sim.time(),
            });
        }
        if now - last_ckpt >= interval && !sim.is_finished() {
            let wall = prior_wall + (now - start).as_secs_f64();
            write_checkpoint(spec, &sim, wall)?;
            last_ckpt = now;
        }
        if now - last_tick >= PROGRESS_EVERY {
            on_tick(tick(&sim, t_end));
            last_tick = now;
        }
    }
    on_tick(tick(&sim, t_end));
    let events = sim.counters().events();
    let output = sim.finish();
    Ok(JobRun {
        output,
        wall_seconds: prior_wall + start.elapsed().as_secs_f64(),
        events,
        resumed_from,
        prior_wall_seconds: prior_wall,
    })
}

fn tick(sim: &Simulation, t_end: f64) -> Tick {
    Tick {
        sim_time: sim.time(),
        t_end,
        events: sim.counters().events(),
    }
}

fn write_checkpoint(spec: &JobSpec, sim: &Simulation, wall_seconds: f64) -> Result<(), JobError> {
    let file = CheckpointFile {
        job_id: spec.id.to_string(),
        params_hash: spec.params_hash.to_string(),
        sim_time: sim.time(),
        t_end: spec.scenario.run.t_end,
        wall_seconds,
        checkpoint: sim.checkpoint(),
    };
    let text = serde_json::to_vec(&file).expect("checkpoint serialises");
    atomic::write_bytes(&spec.ckpt_path, &text).map_err(|error| JobError::Checkpoint {
        path: spec.ckpt_path.clone(),
        error,
    })
}

fn resume(spec: &JobSpec) -> Option<(Simulation, f64)> {
    let text = std::fs::read(&spec.ckpt_path).ok()?;
    let restored = serde_json::from_slice::<CheckpointFile>(&text)
        .ok()
        .filter(|f| f.params_hash == spec.params_hash)
        .and_then(|f| Some((Simulation::restore(f.checkpoint).ok()?, f.wall_seconds)));
    if restored.is_none() {
        reject(&spec.ckpt_path);
    }
    restored
}

fn reject(path: &Path) {
    // Keep the evidence, but never resume it; failing to move it would only mean the next
    // run rejects it again.
    let _ = atomic::move_aside(path, "rejected");
}
