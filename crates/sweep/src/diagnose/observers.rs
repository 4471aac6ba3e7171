//! `sweep diagnose observers`: what the regimes and segregation observers read, what they
//! cost, and how fast a mixed bed segregates (BENCHMARKS.md, *Regimes and segregation*;
//! docs/notes/regimes.md).
//!
//! - `summary`: one run; the steady flux and its split into creep and saltation (and the
//!   largest |q_creep + q_saltation − q| over the samples, which must be round-off), the
//!   grains' steady fractions per regime, the bed surface, the velocity-PDF split, flights
//!   and top-wall hits, the segregation index.
//! - `cost`: runs with the two observers on and off alternated (`--repeats` of each) and
//!   the median thread CPU seconds per t0 over a window after a warm-up.
//! - `segregation`: `--seeds` runs; per seed the index at t = 0, at t = 10, at the end, its
//!   steady value and the half-way time (the first instant the 1-t0 running mean of the
//!   index passes the midpoint between its start and its steady value); the means over
//!   seeds with their standard errors.

use super::scene::{self, non_negative, positive, SceneArgs};
use crate::analyze::stats::{self, MeanSem};
use crate::bench::accuracy::measure::thread_cpu_seconds;
use crate::output;
use anyhow::{anyhow, Context, Result};
use sediment_core::{RegimeSeries, RunOutput, Scenario, SegregationSeries, Simulation};
use serde::Serialize;

/// Arguments of `sweep diagnose observers`.
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples (BENCHMARKS.md, Regimes and segregation: log profile, t_c = 1e-5):
  sweep diagnose observers summary --u-star 10 --t-end 30
  sweep diagnose observers cost --u-star 2 --warmup 2 --window 2 --repeats 3
  sweep diagnose observers segregation --u-star 2 --t-end 100 --seeds 5"
)]
pub struct ObserversArgs {
    /// What to measure.
    #[command(subcommand)]
    pub which: ObserversCommand,
}

/// The three measurements.
#[derive(clap::Subcommand, Debug)]
pub enum ObserversCommand {
    /// One run: the flux split, the regime fractions, the bed surface, the segregation index.
    Summary(SummaryArgs),
    /// CPU seconds per t0 with the two observers on and off.
    Cost(CostArgs),
    /// How fast a mixed bed segregates, over seeds.
    Segregation(SegregationArgs),
}

/// `sweep diagnose observers summary`.
#[derive(clap::Args, Debug)]
pub struct SummaryArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated duration (run.t_end).
    #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
    pub t_end: f64,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// `sweep diagnose observers cost`.
#[derive(clap::Args, Debug)]
pub struct CostArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated t0 run before the timed window.
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    pub warmup: f64,
    /// Simulated t0 timed.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    pub window: f64,
    /// Runs with the observers on, and as many off.
    #[arg(long, default_value_t = 5)]
    pub repeats: usize,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// `sweep diagnose observers segregation`.
#[derive(clap::Args, Debug)]
pub struct SegregationArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated duration of each run (run.t_end).
    #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
    pub t_end: f64,
    /// Seeds, from --seed on.
    #[arg(long, default_value_t = 4)]
    pub seeds: u64,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// Runs the chosen measurement.
pub fn run(a: &ObserversArgs) -> Result<()> {
    match &a.which {
        ObserversCommand::Summary(a) => summary(a),
        ObserversCommand::Cost(a) => cost(a),
        ObserversCommand::Segregation(a) => segregation(a),
    }
}

fn run_out(s: &Scenario) -> Result<RunOutput> {
    let mut sim = Simulation::new(s)?;
    sim.run_to_end()?;
    Ok(sim.finish())
}

fn observed(out: &RunOutput) -> Result<(&RegimeSeries, &SegregationSeries)> {
    let r = out
        .regimes
        .as_ref()
        .ok_or_else(|| anyhow!("the scene has observe.regimes off"))?;
    let g = out
        .segregation
        .as_ref()
        .ok_or_else(|| anyhow!("the scene has observe.segregation off"))?;
    Ok((r, g))
}

/// What `summary` reads.
#[derive(Debug, Serialize)]
pub struct SummaryReport {
    pub scene: String,
    pub n_grains: usize,
    pub t_end: f64,
    pub q_sat: MeanSem,
    pub q_creep_sat: MeanSem,
    pub q_saltation_sat: MeanSem,
    /// max over samples of |q_creep + q_saltation − q|.
    pub split_residual: f64,
    /// Steady means of the fractions of grains at rest, creeping, saltating.
    pub fractions: [f64; 3],
    pub bed_surface: f64,
    pub bed_surface_start: f64,
    pub pdf_min_velocity: f64,
    pub q_pdf_fast_sat: f64,
    pub top_hits_per_t0: f64,
    pub flights_saltation: u64,
    pub flights_creep: u64,
    pub flights_open_at_end: u64,
    pub segregation_start: f64,
    pub segregation_sat: MeanSem,
    pub segregation_transient: f64,
}

/// A value and its standard error as [`MeanSem`] (one run: n = 1).
fn one(mean: f64, sem: f64) -> MeanSem {
    MeanSem { n: 1, mean, sem }
}

fn summary(a: &SummaryArgs) -> Result<()> {
    let s = scene::scenario(&a.scene, positive("t-end", a.t_end)?, &[])?;
    let out = run_out(&s)?;
    let (r, g) = observed(&out)?;
    let st = out
        .steady
        .as_ref()
        .ok_or_else(|| anyhow!("no steady state: the run is too short to analyse (--t-end)"))?;
    let q = &out
        .flux
        .as_ref()
        .ok_or_else(|| anyhow!("the scene has observe.flux off"))?
        .q;
    let k = st.first_steady_sample;
    let mean = |x: &[f64]| x[k..].iter().sum::<f64>() / (x.len() - k) as f64;
    let f = &r.free_flight;
    let split_residual = (0..q.len())
        .map(|i| (f.q_creep[i] + f.q_saltation[i] - q[i]).abs())
        .fold(0.0, f64::max);
    let report = SummaryReport {
        scene: scene::label(&s),
        n_grains: out.n_grains,
        t_end: out.t_end,
        q_sat: one(st.q_sat, st.q_sat_stderr),
        q_creep_sat: one(f.q_creep_sat, f.q_creep_sat_stderr),
        q_saltation_sat: one(f.q_saltation_sat, f.q_saltation_sat_stderr),
        split_residual,
        fractions: [
            mean(&f.frac_rest),
            mean(&f.frac_creep),
            mean(&f.frac_saltation),
        ],
        bed_surface: mean(&r.bed_surface),
        bed_surface_start: r.bed_surface[0],
        pdf_min_velocity: r.pdf.split_velocity,
        q_pdf_fast_sat: r.pdf.q_saltation_sat,
        top_hits_per_t0: r.top_hits_per_t0,
        flights_saltation: f.flights_saltation,
        flights_creep: f.flights_creep,
        flights_open_at_end: f.flights_open_at_end,
        segregation_start: g.index[0],
        segregation_sat: one(g.index_sat, g.index_sat_stderr),
        segregation_transient: g.index_transient_length,
    };
    if a.json {
        output::json(&report);
    } else {
        output::text(&summary_text(&report));
    }
    Ok(())
}

fn summary_text(r: &SummaryReport) -> String {
    let pm = |m: &MeanSem| format!("{:.4} ± {:.4}", m.mean, m.sem);
    format!(
        "{}, N = {}, t_end = {}\n\
         q_sat {}; q_creep_sat {}; q_saltation_sat {}; max |q_c + q_s − q| {:.2e}\n\
         steady fractions: rest {:.3}, creep {:.3}, saltation {:.3}; bed surface {:.3} l0 (t = 0: {:.3})\n\
         PDF split: minimum at {:.3} l0/t0, fast flux {:.4}; top-wall hits {:.3}/t0; flights: {} saltation, {} creep, {} open at the end\n\
         segregation index: t = 0 {:.4}, steady {} (transient {:.1} t0)\n",
        r.scene, r.n_grains, r.t_end, pm(&r.q_sat), pm(&r.q_creep_sat), pm(&r.q_saltation_sat), r.split_residual,
        r.fractions[0], r.fractions[1], r.fractions[2], r.bed_surface, r.bed_surface_start,
        r.pdf_min_velocity, r.q_pdf_fast_sat, r.top_hits_per_t0, r.flights_saltation, r.flights_creep,
        r.flights_open_at_end, r.segregation_start, pm(&r.segregation_sat), r.segregation_transient
    )
}

/// What `cost` measured: CPU s per t0 of every run, and the medians.
#[derive(Debug, Serialize)]
pub struct CostReport {
    pub scene: String,
    pub on: Vec<f64>,
    pub off: Vec<f64>,
    pub median_on: f64,
    pub median_off: f64,
    pub ratio: f64,
}

fn cost(a: &CostArgs) -> Result<()> {
    let warmup = non_negative("warmup", a.warmup)?;
    let window = positive("window", a.window)?;
    anyhow::ensure!(a.repeats >= 1, "--repeats {}: must be >= 1", a.repeats);
    let with = scene::scenario(&a.scene, warmup + window, &[])?;
    let mut without = with.clone();
    without.observe.regimes = None;
    without.observe.segregation = false;
    let (mut on, mut off) = (Vec::new(), Vec::new());
    for rep in 0..a.repeats {
        // Alternate which goes first, so a drift of the machine's load hits both alike.
        for observers in [rep % 2 == 0, rep % 2 != 0] {
            let s = if observers { &with } else { &without };
            let per_t0 = timed_window(s, warmup)?;
            if observers { &mut on } else { &mut off }.push(per_t0);
        }
    }
    let (median_on, median_off) = (median(&on), median(&off));
    let report = CostReport {
        scene: scene::label(&with),
        ratio: median_on / median_off,
        on,
        off,
        median_on,
        median_off,
    };
    if a.json {
        output::json(&report);
    } else {
        output::line(&format!(
            "{}: CPU s/t0 with the observers {:.5} (runs {:.5?}), without {:.5} (runs {:.5?}); ratio {:.3}",
            report.scene, report.median_on, report.on, report.median_off, report.off, report.ratio
        ));
    }
    Ok(())
}

/// Thread CPU seconds per t0 from `warmup` to the end of the run.
fn timed_window(s: &Scenario, warmup: f64) -> Result<f64> {
    let mut sim = Simulation::new(s)?;
    while sim.time() < warmup - 1e-9 && !sim.is_finished() {
        sim.step()?;
    }
    let (t0, c0) = (sim.time(), thread_cpu_seconds());
    sim.run_to_end()?;
    Ok((thread_cpu_seconds() - c0) / (sim.time() - t0))
}

fn median(x: &[f64]) -> f64 {
    let mut x = x.to_vec();
    x.sort_by(f64::total_cmp);
    let n = x.len();
    if n % 2 == 1 {
        x[n / 2]
    } else {
        0.5 * (x[n / 2 - 1] + x[n / 2])
    }
}

/// One seed of `segregation` (`at_10` NaN in a run shorter than 10 t0).
#[derive(Debug, Serialize)]
pub struct SeedIndex {
    pub seed: u64,
    pub start: f64,
    pub at_10: f64,
    pub end: f64,
    pub steady: MeanSem,
    pub transient: f64,
    pub half_way: f64,
    pub q_sat: f64,
}

/// Every seed, and the means over them.
#[derive(Debug, Serialize)]
pub struct SegregationReport {
    pub scene: String,
    pub t_end: f64,
    pub seeds: Vec<SeedIndex>,
    pub start: MeanSem,
    pub at_10: MeanSem,
    pub steady: MeanSem,
    pub steady_minus_start: MeanSem,
    pub half_way: MeanSem,
}

fn segregation(a: &SegregationArgs) -> Result<()> {
    let t_end = positive("t-end", a.t_end)?;
    anyhow::ensure!(a.seeds >= 1, "--seeds {}: must be >= 1", a.seeds);
    let mut s = scene::scenario(&a.scene, t_end, &[])?;
    let first = a.scene.first_seed();
    let mut seeds = Vec::new();
    for seed in first..first + a.seeds {
        s.run.seed = seed;
        let out = run_out(&s)?;
        let i = seed_index(seed, &out).with_context(|| format!("seed {seed}"))?;
        if !a.json {
            output::line(&format!(
                "seed {seed}: index t=0 {:.4}, t=10 {:.4}, end {:.4}, steady {:.4} ± {:.4}, transient {:.1} t0, half-way at {:.1} t0; q_sat {:.3}",
                i.start, i.at_10, i.end, i.steady.mean, i.steady.sem, i.transient, i.half_way, i.q_sat
            ));
        }
        seeds.push(i);
    }
    let col = |f: fn(&SeedIndex) -> f64| stats::mean_sem(&seeds.iter().map(f).collect::<Vec<_>>());
    let report = SegregationReport {
        scene: scene::label_seeds(&s, &scene::seed_range(first, a.seeds)),
        t_end,
        start: col(|i| i.start),
        at_10: col(|i| i.at_10),
        steady: col(|i| i.steady.mean),
        steady_minus_start: col(|i| i.steady.mean - i.start),
        half_way: col(|i| i.half_way),
        seeds,
    };
    if a.json {
        output::json(&report);
    } else {
        let pm = |m: &MeanSem| format!("{:.4} ± {:.4}", m.mean, m.sem);
        output::line(&format!(
            "{}, {} seeds, t_end {t_end}: index t=0 {}; t=10 {}; steady {}; steady − start {}; half-way time {:.1} ± {:.1} t0 (mean ± sem over seeds)",
            report.scene, report.seeds.len(), pm(&report.start), pm(&report.at_10), pm(&report.steady),
            pm(&report.steady_minus_start), report.half_way.mean, report.half_way.sem
        ));
    }
    Ok(())
}

fn seed_index(seed: u64, out: &RunOutput) -> Result<SeedIndex> {
    let (_, g) = observed(out)?;
    let n = g.index.len();
    anyhow::ensure!(n > 0, "no segregation samples");
    let k10 = g.t.iter().position(|&t| t >= 10.0 - 1e-9);
    Ok(SeedIndex {
        seed,
        start: g.index[0],
        at_10: k10.map_or(f64::NAN, |k| g.index[k]),
        end: g.index[n - 1],
        steady: one(g.index_sat, g.index_sat_stderr),
        transient: g.index_transient_length,
        half_way: half_way(g),
        q_sat: out.steady.as_ref().map_or(f64::NAN, |s| s.q_sat),
    })
}

/// The first instant the running mean of the index over 10 samples (1 t0 at the default
/// sample interval) passes the midpoint between its start and its steady value; NaN if
/// it never does.
fn half_way(g: &SegregationSeries) -> f64 {
    let mid = 0.5 * (g.index[0] + g.index_sat);
    let up = g.index_sat > g.index[0];
    let w = 10.min(g.index.len());
    (w..=g.index.len())
        .find(|&k| {
            let m = g.index[k - w..k].iter().sum::<f64>() / w as f64;
            if up {
                m >= mid
            } else {
                m <= mid
            }
        })
        .map_or(f64::NAN, |k| g.t[k - 1])
}
