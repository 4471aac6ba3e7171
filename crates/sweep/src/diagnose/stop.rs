//! `sweep diagnose stop`: simulated time and wall time saved by the adaptive stop rule,
//! and the saturated flux it gives, against fixed-length runs of the same seeds
//! (BENCHMARKS.md, *Adaptive run length*; docs/notes/adaptive-stop.md).
//!
//! Per seed it runs the scene twice: to `--t-max`, and with the rule on
//! (`stop.target_rel_err`, `stop.min_steady` from the flags, the rest of `stop` from the
//! scene) and `--t-max` as its maximum. The rule only reads, so a stopped run must be a
//! prefix of the fixed one: checked bit for bit, an error otherwise. Reported: per seed
//! both q_sat with their errors and wall seconds, the stop time and reason; over the seeds,
//! the mean stop time, the share of simulated and wall time saved, both ensemble means of
//! q_sat with their standard errors from the seed scatter, the paired difference, and the
//! stopped runs' seed scatter against the rms of the errors they report.

use super::scene::{self, positive, SceneArgs};
use crate::analyze::stats::{self, MeanSem};
use crate::output;
use anyhow::{anyhow, Context, Result};
use sediment_core::{RunOutput, Scenario, Simulation};
use serde::Serialize;
use std::time::Instant;

/// Arguments of `sweep diagnose stop`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples (BENCHMARKS.md, Adaptive run length; t_c = 1e-4 as measured there):
  sweep diagnose stop --u-star 10 --t-max 100 --seeds 8 --set collision.t_c=1e-4            # about 30 s
  sweep diagnose stop --u-star 10 --t-max 100 --seeds 8 --min-steady 20 --set collision.t_c=1e-4
  sweep diagnose stop --profile parabolic --u-star 1.5 --t-max 40 --seeds 4 --json"
)]
pub struct StopArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Length of the fixed runs and maximum of the stopped ones (t0).
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub t_max: f64,
    /// Seeds, from --seed on.
    #[arg(long, default_value_t = 8)]
    pub seeds: u64,
    /// The rule's target relative error of q_sat (stop.target_rel_err).
    #[arg(long, default_value_t = 0.02, allow_negative_numbers = true)]
    pub target_rel_err: f64,
    /// Least steady time (t0) before the rule may stop (stop.min_steady) [default: the
    /// scene's, 50].
    #[arg(long, allow_negative_numbers = true)]
    pub min_steady: Option<f64>,
    /// One JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// The report: the rule's settings, every seed, the summary.
#[derive(Debug, Serialize)]
pub struct StopReport {
    pub scene: String,
    pub t_max: f64,
    pub target_rel_err: f64,
    pub abs_err: f64,
    pub min_steady: f64,
    pub check_interval: f64,
    pub runs: Vec<SeedRun>,
    pub summary: Summary,
}

/// One seed, fixed and stopped.
#[derive(Debug, Serialize)]
pub struct SeedRun {
    pub seed: u64,
    pub q_fixed: f64,
    pub se_fixed: f64,
    pub wall_fixed: f64,
    pub t_stop: f64,
    pub reason: String,
    pub transient: f64,
    pub q_stop: f64,
    pub se_stop: f64,
    pub wall_stop: f64,
}

/// Over the seeds.
#[derive(Debug, Serialize)]
pub struct Summary {
    pub mean_t_stop: f64,
    /// Share of the fixed runs' simulated time the stopped runs saved.
    pub simulated_saved: f64,
    /// Share of their wall time saved.
    pub wall_saved: f64,
    pub q_fixed: MeanSem,
    pub q_stop: MeanSem,
    /// q_stop − q_fixed, seed by seed; and its mean relative to q_fixed's.
    pub difference: MeanSem,
    pub relative_difference: f64,
    /// Standard deviation of the stopped runs' q_sat over seeds, and the rms of their errors.
    pub scatter_stop: f64,
    pub rms_stderr_stop: f64,
}

/// Runs the diagnostic and prints the table (or the JSON).
pub fn run(a: &StopArgs) -> Result<()> {
    let t_max = positive("t-max", a.t_max)?;
    let target = positive("target-rel-err", a.target_rel_err)?;
    anyhow::ensure!(a.seeds >= 1, "--seeds {}: must be >= 1", a.seeds);
    let mut fixed = scene::scenario(&a.scene, t_max, &[])?;
    fixed.stop.enabled = false;
    let mut adaptive = fixed.clone();
    adaptive.stop.enabled = true;
    adaptive.stop.target_rel_err = target;
    if let Some(m) = a.min_steady {
        adaptive.stop.min_steady = m;
    }
    adaptive
        .validate()
        .context("--target-rel-err / --min-steady")?;
    let first = a.scene.first_seed();
    let mut runs = Vec::new();
    for seed in first..first + a.seeds {
        let r =
            seed_run(&mut fixed, &mut adaptive, seed).with_context(|| format!("seed {seed}"))?;
        if !a.json {
            output::line(&row(&r));
        }
        runs.push(r);
    }
    let d = &adaptive.stop;
    let report = StopReport {
        scene: scene::label_seeds(&fixed, &scene::seed_range(first, a.seeds)),
        t_max,
        target_rel_err: d.target_rel_err,
        abs_err: d.abs_err,
        min_steady: d.min_steady,
        check_interval: d.check_interval,
        summary: summary(&runs, t_max),
        runs,
    };
    if a.json {
        output::json(&report);
    } else {
        output::line(&summary_text(&report));
    }
    Ok(())
}

fn timed(s: &Scenario) -> Result<(RunOutput, f64)> {
    let start = Instant::now();
    let mut sim = Simulation::new(s)?;
    sim.run_to_end()?;
    Ok((sim.finish(), start.elapsed().as_secs_f64()))
}

fn seed_run(fixed: &mut Scenario, adaptive: &mut Scenario, seed: u64) -> Result<SeedRun> {
    fixed.run.seed = seed;
    adaptive.run.seed = seed;
    let (of, wall_fixed) = timed(fixed)?;
    let (oa, wall_stop) = timed(adaptive)?;
    let no_flux = || anyhow!("the scene observes no flux (observe.flux)");
    let (qf, qa) = (
        &of.flux.as_ref().ok_or_else(no_flux)?.q,
        &oa.flux.as_ref().ok_or_else(no_flux)?.q,
    );
    let prefix = qf.len() >= qa.len() && qf.iter().zip(qa).all(|(a, b)| a.to_bits() == b.to_bits());
    anyhow::ensure!(
        prefix,
        "the stopped run's q(t) is not a prefix of the fixed run's"
    );
    let short = || anyhow!("no steady state: the runs are too short to analyse (--t-max)");
    let (sf, sa) = (of.steady.ok_or_else(short)?, oa.steady.ok_or_else(short)?);
    Ok(SeedRun {
        seed,
        q_fixed: sf.q_sat,
        se_fixed: sf.q_sat_stderr,
        wall_fixed,
        t_stop: oa.stop.t_stop,
        reason: oa.stop.reason.name().to_string(),
        transient: sa.transient_length,
        q_stop: sa.q_sat,
        se_stop: sa.q_sat_stderr,
        wall_stop,
    })
}

fn summary(runs: &[SeedRun], t_max: f64) -> Summary {
    let col = |f: fn(&SeedRun) -> f64| runs.iter().map(f).collect::<Vec<f64>>();
    let n = runs.len() as f64;
    let (q_fixed, q_stop) = (
        stats::mean_sem(&col(|r| r.q_fixed)),
        stats::mean_sem(&col(|r| r.q_stop)),
    );
    let difference = stats::mean_sem(&col(|r| r.q_stop - r.q_fixed));
    let mean_t_stop = stats::mean(&col(|r| r.t_stop));
    let rms = (col(|r| r.se_stop * r.se_stop).iter().sum::<f64>() / n).sqrt();
    Summary {
        mean_t_stop,
        simulated_saved: 1.0 - mean_t_stop / t_max,
        wall_saved: 1.0
            - col(|r| r.wall_stop).iter().sum::<f64>() / col(|r| r.wall_fixed).iter().sum::<f64>(),
        relative_difference: difference.mean / q_fixed.mean,
        scatter_stop: stats::sample_variance(&col(|r| r.q_stop), q_stop.mean).sqrt(),
        rms_stderr_stop: rms,
        q_fixed,
        q_stop,
        difference,
    }
}

fn row(r: &SeedRun) -> String {
    format!(
        "seed {} fixed: q_sat {:.5e} ± {:.2e}, {:.2} s wall; stopped at t = {:.1} ({}), transient {:.1}: q_sat {:.5e} ± {:.2e}, {:.2} s wall",
        r.seed, r.q_fixed, r.se_fixed, r.wall_fixed, r.t_stop, r.reason, r.transient, r.q_stop, r.se_stop, r.wall_stop
    )
}

fn summary_text(r: &StopReport) -> String {
    let s = &r.summary;
    format!(
        "{} (target_rel_err {}, abs_err {}, min_steady {}, check_interval {}), {} seeds: mean t_stop {:.1} of {} \
         (simulated time saved {:.0} %, wall {:.0} %); q_fixed {:.4e} ± {:.2e}, q_stop {:.4e} ± {:.2e}, paired \
         difference {:+.2e} ± {:.2e} ({:+.2} %); stopped runs: seed scatter {:.2e} vs reported stderr (rms) {:.2e}",
        r.scene, r.target_rel_err, r.abs_err, r.min_steady, r.check_interval, r.runs.len(), s.mean_t_stop, r.t_max,
        100.0 * s.simulated_saved, 100.0 * s.wall_saved, s.q_fixed.mean, s.q_fixed.sem, s.q_stop.mean, s.q_stop.sem,
        s.difference.mean, s.difference.sem, 100.0 * s.relative_difference, s.scatter_stop, s.rms_stderr_stop
    )
}
