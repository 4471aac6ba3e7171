//! `sweep single`: one scenario, run to its end, written in the job-file layout.
//!
//! Owns building a scenario from the command line (the `--numerics` preset over the
//! defaults, then the `--scenario` file, the named flags, then every `--set path=value` in
//! order, values parsed as JSON with a fallback to a string) and reading the bed a
//! `--start-from` run starts from ([`start_bed`]). Running and writing reuse
//! [`crate::execute::job`] and [`crate::store`]; the checkpoint lives beside the output
//! (`<out>.ckpt.json`), so an interrupted `single` resumes too.

use crate::define::canonical::{deep_merge, set_path};
use crate::define::identity;
use crate::define::scenario::scenario_from_value;
use crate::define::SweepJob;
use crate::execute::job::{self, JobSpec};
use crate::execute::progress::{Planned, Progress};
use crate::execute::runner;
use crate::store;
use anyhow::{bail, Context};
use sediment_core::{BedState, Numerics, Profile, Scenario};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Validated inputs of `sweep single`.
#[derive(Debug, Clone)]
pub struct SingleConfig {
    /// The scenario to run.
    pub scenario: Scenario,
    /// `--start-from`: the job file and the final bed it holds, checked against the
    /// scenario ([`start_bed`]); `None` starts from the scenario's fresh bed.
    pub start: Option<(PathBuf, BedState)>,
    /// The job file to write.
    pub out: PathBuf,
    /// Wall seconds between checkpoints.
    pub checkpoint_seconds: f64,
    /// Progress bars.
    pub interactive: bool,
}

/// Scenario overrides from the command line.
#[derive(Debug, Clone, Default)]
pub struct Overrides {
    /// `--numerics`: the preset applied over the defaults, before everything else.
    pub numerics: Numerics,
    /// `--scenario FILE` contents.
    pub file: Option<PathBuf>,
    /// `--profile`.
    pub profile: Option<Profile>,
    /// `--u-star`.
    pub u_star: Option<f64>,
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--t-end`.
    pub t_end: Option<f64>,
    /// `--set path=value`, in order.
    pub sets: Vec<String>,
}

/// Builds and validates the scenario. Every error is one line naming the field (and for
/// a number, the engine's allowed range).
pub fn build_scenario(o: &Overrides) -> anyhow::Result<Scenario> {
    let mut v = serde_json::to_value(o.numerics.scenario()).expect("a scenario serialises");
    if let Some(path) = &o.file {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        let patch: Value = serde_json::from_str(&text)
            .map_err(|e| anyhow::anyhow!("{} is not JSON: {e}", path.display()))?;
        if !patch.is_object() {
            bail!(
                "{}: a scenario file holds one JSON object (any subset of the fields)",
                path.display()
            );
        }
        deep_merge(&mut v, &patch);
    }
    // JSON has no NaN or infinity: a non-finite flag value is put into the scenario after
    // deserialising, so that the engine's validation names the field and its range.
    let mut non_finite: Vec<(&str, f64)> = Vec::new();
    let named = [
        ("fluid.profile", o.profile.map(|p| Value::from(p.name()))),
        (
            "fluid.u_star",
            o.u_star
                .and_then(|u| finite_or(u, "fluid.u_star", &mut non_finite)),
        ),
        ("run.seed", o.seed.map(Value::from)),
        (
            "run.t_end",
            o.t_end
                .and_then(|t| finite_or(t, "run.t_end", &mut non_finite)),
        ),
    ];
    for (path, value) in named {
        if let Some(value) = value {
            set_path(&mut v, path, value).map_err(anyhow::Error::msg)?;
        }
    }
    for s in &o.sets {
        let (path, text) = s
            .split_once('=')
            .with_context(|| format!("--set {s:?}: expected path.to.field=value"))?;
        let value = serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.to_string()));
        set_path(&mut v, path, value).map_err(|e| anyhow::anyhow!("--set {s:?}: {e}"))?;
    }
    let mut scenario = scenario_from_value(&v)?;
    for (path, x) in non_finite {
        match path {
            "fluid.u_star" => scenario.fluid.u_star = x,
            _ => scenario.run.t_end = x,
        }
    }
    scenario.validate()?;
    Ok(scenario)
}

/// `Some(value)` for a finite number; a non-finite one is set aside for after
/// deserialising (see [`build_scenario`]).
fn finite_or(x: f64, path: &'static str, later: &mut Vec<(&'static str, f64)>) -> Option<Value> {
    if x.is_finite() {
        Some(Value::from(x))
    } else {
        later.push((path, x));
        None
    }
}

/// The final bed of the job file `path` (`--start-from`), checked against the scenario the
/// run will have. Each error is one line naming `--start-from` and the file: the file has no
/// final bed (or is no job file), or the bed does not fit the scenario (another box, grain
/// count or sizes: the engine's [`sediment_core::BedMismatch`]).
pub fn start_bed(path: &Path, scenario: &Scenario) -> anyhow::Result<BedState> {
    let bed = store::read_job_bed(path).map_err(|e| anyhow::anyhow!("--start-from {e}"))?;
    bed.check_fits(scenario).map_err(|e| {
        anyhow::anyhow!(
            "--start-from {}: its final bed does not fit this scenario: {e}",
            path.display()
        )
    })?;
    Ok(bed)
}

/// The checkpoint path of a `single` output.
pub fn ckpt_path(out: &Path) -> PathBuf {
    let mut name = out.file_name().unwrap_or_default().to_os_string();
    name.push(".ckpt.json");
    out.with_file_name(name)
}

/// Runs the scenario and writes the job file.
pub fn run(cfg: &SingleConfig) -> anyhow::Result<String> {
    let s = &cfg.scenario;
    let id = identity::job_id(s, 0);
    let job = SweepJob {
        index: 0,
        params_hash: identity::params_hash(s),
        id,
        profile: s.fluid.profile,
        u_star: s.fluid.u_star,
        seed_index: 0,
        engine_seed: s.run.seed,
        vary: BTreeMap::new(),
        scenario: s.clone(),
        branch: None,
        after: None,
    };
    if let Some(parent) = cfg.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create {}", parent.display()))?;
    }
    if cfg.out.is_dir() {
        bail!(
            "{} is a directory; --out names the job file to write",
            cfg.out.display()
        );
    }
    let spec = JobSpec {
        id: &job.id,
        params_hash: &job.params_hash,
        scenario: s,
        ckpt_path: ckpt_path(&cfg.out),
        checkpoint_seconds: cfg.checkpoint_seconds,
        start: cfg.start.as_ref().map(|(_, bed)| bed),
    };
    let plan = Planned {
        projected: crate::define::cost::projected(&job),
        t_end: job.scenario.run.t_end,
        t_start: 0.0,
    };
    let progress = Progress::new(vec![plan], 1, cfg.interactive);
    progress.job_started(0, &job.label());
    let finished = job::run(&spec, &mut |t| progress.job_tick(0, t), &mut |note| {
        progress.println(&note)
    })?;
    let run = &finished.run;
    let meta = runner::job_meta(&job, run);
    store::write_job_with_bed(&cfg.out, &meta, &run.output, &finished.final_bed)?;
    let _ = std::fs::remove_file(&spec.ckpt_path);
    let note = runner::stop_note(run);
    progress.job_done(
        0,
        &job.label(),
        run.wall_seconds,
        run.events,
        note.as_deref(),
    );
    progress.finish();
    let q = run
        .output
        .steady
        .as_ref()
        .map_or("no steady state".to_string(), |st| {
            format!("q_sat = {:.5e} ± {:.2e}", st.q_sat, st.q_sat_stderr)
        });
    let stop = note.map(|n| format!(" ({n})")).unwrap_or_default();
    let from = cfg.start.as_ref().map_or(String::new(), |(p, _)| {
        format!(" from the final bed of {}", p.display())
    });
    Ok(format!(
        "{}: {} grains{from}, t_end = {}{stop}, {q}; wrote {}\n",
        job.label(),
        run.output.n_grains,
        run.output.t_end,
        cfg.out.display()
    ))
}
