//! One job: scenario (and, for a continued run, the bed it starts from) → simulation →
//! `RunOutput` and the final bed, with checkpoints every N wall seconds and resume from the
//! last one.
//!
//! Decides when a checkpoint is written and whether one is resumed; its format
//! ([`checkpoint_file`]: a header, the engine's `Checkpoint` and their digest) is not
//! this module's. It does not write job files (the writer thread does, through
//! [`crate::store`]) and knows nothing of terminals: progress goes to a callback.

use crate::atomic;
use crate::define::canonical::sha256_hex;
use crate::execute::checkpoint_file::{self, CheckpointFile};
use crate::execute::interrupt;
use sediment_core::{BedState, RunOutput, Scenario, SimError, Simulation};
use std::path::PathBuf;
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
    /// The bed to start from instead of the scenario's fresh one (a continued run: another
    /// job's final bed); a checkpoint of a run from another start is never resumed.
    pub start: Option<&'a BedState>,
}

/// A finished job: its run and the bed it ended with (what the job file keeps so that a
/// run can be continued from it).
#[derive(Debug, Clone)]
pub struct FinishedJob {
    /// The run.
    pub run: JobRun,
    /// The grains at the end of the run ([`Simulation::bed_state`]).
    pub final_bed: BedState,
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

/// Runs a job to its end, from the scenario's fresh bed or from `spec.start`, resuming
/// from its checkpoint if one of the same parameters and start exists; a stop signal
/// checkpoints it and returns [`JobError::Interrupted`]. A checkpoint that does not parse,
/// is of other parameters or another start, or that the engine rejects is moved aside
/// (`.rejected-N`) and the job starts from t = 0; `on_note` is told so in one line.
pub fn run(
    spec: &JobSpec,
    on_tick: &mut dyn FnMut(Tick),
    on_note: &mut dyn FnMut(String),
) -> Result<FinishedJob, JobError> {
    let (mut sim, prior_wall) = match resume(spec, on_note) {
        Some(r) => r,
        None => match spec.start {
            Some(bed) => (Simulation::from_bed(spec.scenario, bed)?, 0.0),
            None => (Simulation::new(spec.scenario)?, 0.0),
        },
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
    let final_bed = sim.bed_state();
    let output = sim.finish();
    let run = JobRun {
        output,
        wall_seconds: prior_wall + start.elapsed().as_secs_f64(),
        events,
        resumed_from,
        prior_wall_seconds: prior_wall,
    };
    Ok(FinishedJob { run, final_bed })
}

/// What identifies the bed a run started from in its checkpoint: sha256 of its JSON
/// (every f64 exact), `None` for the scenario's fresh bed.
fn start_digest(spec: &JobSpec) -> Option<String> {
    spec.start.map(|bed| {
        let text = serde_json::to_string(bed).expect("a bed state serialises");
        sha256_hex(&text)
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
        start: start_digest(spec),
        sim_time: sim.time(),
        t_end: spec.scenario.run.t_end,
        wall_seconds,
        checkpoint: sim.checkpoint(),
    };
    atomic::write_bytes(&spec.ckpt_path, &checkpoint_file::encode(&file)).map_err(|error| {
        JobError::Checkpoint {
            path: spec.ckpt_path.clone(),
            error,
        }
    })
}

fn resume(spec: &JobSpec, on_note: &mut dyn FnMut(String)) -> Option<(Simulation, f64)> {
    let bytes = std::fs::read(&spec.ckpt_path).ok()?;
    match restore(spec, &bytes) {
        Ok(r) => Some(r),
        Err(why) => {
            // Keep the evidence, but never resume it; failing to move it would only mean
            // the next run rejects it again.
            let aside = atomic::move_aside(&spec.ckpt_path, "rejected")
                .map(|p| format!("moved to {}", p.display()))
                .unwrap_or_else(|e| format!("could not be moved aside: {e}"));
            on_note(format!(
                "job {}: checkpoint {} rejected ({why}); {aside}; the job restarts from t = 0",
                spec.id,
                spec.ckpt_path.display()
            ));
            None
        }
    }
}

/// The simulation and prior wall seconds a checkpoint holds, or why it cannot be resumed.
fn restore(spec: &JobSpec, bytes: &[u8]) -> Result<(Simulation, f64), String> {
    let f = checkpoint_file::decode(bytes)?;
    if f.params_hash != spec.params_hash {
        return Err("a checkpoint of other parameters".into());
    }
    if f.start != start_digest(spec) {
        return Err("a checkpoint of a run from another start".into());
    }
    let sim = Simulation::restore(f.checkpoint)
        .map_err(|e| format!("the engine refuses its state: {e}"))?;
    Ok((sim, f.wall_seconds))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("sweep-job-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// The engine's small bed (L = 8, three layers, log u* = 6) for 1 t0.
    fn scenario() -> Scenario {
        sediment_core::stress::small_bed(1.0)
    }

    fn spec<'a>(s: &'a Scenario, ckpt: PathBuf, start: Option<&'a BedState>) -> JobSpec<'a> {
        JobSpec {
            id: "0123456789abcdef",
            params_hash: "abc",
            scenario: s,
            ckpt_path: ckpt,
            checkpoint_seconds: 1e9,
            start,
        }
    }

    fn finished(spec: &JobSpec) -> (BedState, String) {
        let f = run(spec, &mut |_| {}, &mut |_| {}).unwrap();
        (f.final_bed, serde_json::to_string(&f.run.output).unwrap())
    }

    /// A checkpoint of `spec`'s run (or of a run from `from`, when given) after `steps`.
    fn checkpoint_after(spec: &JobSpec, from: Option<Option<&BedState>>, steps: usize) {
        let start = from.unwrap_or(spec.start);
        let mut sim = match start {
            Some(bed) => Simulation::from_bed(spec.scenario, bed).unwrap(),
            None => Simulation::new(spec.scenario).unwrap(),
        };
        for _ in 0..steps {
            sim.step().unwrap();
        }
        let as_written = JobSpec {
            start,
            ..spec.clone()
        };
        write_checkpoint(&as_written, &sim, 0.5).unwrap();
    }

    #[test]
    fn a_resumed_job_ends_on_the_same_bed_and_output_as_an_uninterrupted_one() {
        let d = scratch("resume");
        let s = scenario();
        let spec = spec(&s, d.join("j.ckpt.json"), None);
        let reference = finished(&spec);
        assert_eq!(reference.0.t, 1.0);
        // A checkpoint after every step, and a resume from one in the middle.
        let every_step = JobSpec {
            checkpoint_seconds: 0.0,
            ..spec.clone()
        };
        assert_eq!(finished(&every_step), reference);
        checkpoint_after(&spec, None, 37);
        let resumed = run(&spec, &mut |_| {}, &mut |_| {}).unwrap();
        assert_eq!(resumed.run.resumed_from, 37.0 * s.drag.interval);
        assert_eq!(resumed.run.prior_wall_seconds, 0.5);
        let output = serde_json::to_string(&resumed.run.output).unwrap();
        assert_eq!((resumed.final_bed, output), reference);
    }

    #[test]
    fn a_job_from_a_bed_resumes_bit_identically_and_never_from_another_starts_checkpoint() {
        let d = scratch("resume-bed");
        let s = scenario();
        let first = finished(&spec(&s, d.join("a.ckpt.json"), None)).0;
        let mut next = s.clone();
        next.fluid.u_star = 3.0;
        let spec = spec(&next, d.join("b.ckpt.json"), Some(&first));
        let reference = finished(&spec);
        assert_ne!(reference.0, first);
        // Its checkpoints name the start; a resume from one is bit-identical.
        checkpoint_after(&spec, None, 50);
        let header = || -> serde_json::Value {
            let v: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&spec.ckpt_path).unwrap()).unwrap();
            v["body"].clone()
        };
        assert_eq!(header()["start"], start_digest(&spec).unwrap());
        let resumed = run(&spec, &mut |_| {}, &mut |_| {}).unwrap();
        assert_eq!(resumed.run.resumed_from, 50.0 * next.drag.interval);
        assert_eq!(resumed.final_bed, reference.0);
        // A checkpoint of the same scenario run from the fresh bed is set aside, not resumed.
        checkpoint_after(&spec, Some(None), 50);
        let fresh = run(&spec, &mut |_| {}, &mut |_| {}).unwrap();
        assert_eq!(fresh.run.resumed_from, 0.0);
        assert_eq!(fresh.final_bed, reference.0);
        assert!(d.join("b.ckpt.json.rejected-1").exists());
        // A fresh run's checkpoint has no start field: as they were before.
        let fresh_spec = JobSpec {
            start: None,
            ..spec.clone()
        };
        checkpoint_after(&fresh_spec, None, 1);
        assert!(header().get("start").is_none(), "{}", header());
    }
}
