//! A u*'s burst statistics over its seeds (point 6 of the rule in the parent module) and
//! the tables `summary.h5` keeps: every job's numbers as columns, and per ensemble and u*
//! the means over the intermittent seeds and the pooled waiting-time histogram. Finds no
//! burst itself ([`super::detect`] does).

use super::{detect, JobBursts};
use crate::analyze::stats;
use crate::define::{BurstRule, SweepJob};
use crate::store::summary::{BurstJobs, BurstPoints, BurstTables};
use crate::store::{EnsembleTable, JobRecord};

/// Edges (t0) of the waiting-time histogram: four log-spaced bins a decade from 10⁻³ to
/// 10³ t0, the same for every sweep so that histograms compare. A waiting time is at least
/// two sample intervals and at most a run long, so every one of a run shorter than 1000 t0
/// sampled at least every 5 × 10⁻⁴ t0 falls inside; one outside counts in the end bin.
pub fn waiting_edges() -> Vec<f64> {
    // 10^(j/4) written out, so the edges are the same bits on every platform's libm.
    const STEPS: [f64; 4] = [
        1.0,
        1.778_279_410_038_923,
        3.162_277_660_168_379_5,
        5.623_413_251_903_491,
    ];
    let decades = [1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2];
    let mut edges: Vec<f64> = decades
        .iter()
        .flat_map(|d| STEPS.iter().map(move |s| d * s))
        .collect();
    edges.push(1e3);
    edges
}

/// Counts of `values` per bin of `edges` ([lo, hi), the end bins taking what lies
/// outside).
pub fn histogram(values: &[f64], edges: &[f64]) -> Vec<f64> {
    let bins = edges.len().saturating_sub(1);
    let mut counts = vec![0.0; bins];
    for &v in values.iter().filter(|v| v.is_finite()) {
        let k = edges.partition_point(|&e| e <= v).saturating_sub(1);
        counts[k.min(bins - 1)] += 1.0;
    }
    counts
}

/// One u*'s statistics over its jobs (module docs, point 6).
#[derive(Debug, Clone, PartialEq)]
pub struct PointStats {
    /// Intermittent jobs (those that enter).
    pub n_intermittent: u64,
    /// Their bursts.
    pub count: u64,
    /// Their considered time, summed (t0).
    pub time: f64,
    /// Their burst rates.
    pub rate: stats::MeanSem,
    /// Their burst fluxes ([`flux_over_seeds`]).
    pub burst_flux: stats::MeanSem,
    /// Mean duration of all their bursts (NaN: none).
    pub duration_mean: f64,
    /// Their waiting times pooled, per bin of [`waiting_edges`].
    pub waiting_hist: Vec<f64>,
}

/// The statistics of one u* over its jobs' bursts.
pub fn point(jobs: &[&JobBursts], edges: &[f64]) -> PointStats {
    let used: Vec<&JobBursts> = jobs.iter().copied().filter(|j| j.intermittent()).collect();
    let rates: Vec<f64> = used.iter().map(|j| j.rate()).collect();
    let durations: Vec<f64> = used
        .iter()
        .flat_map(|j| j.bursts.iter().map(|b| b.duration))
        .collect();
    let waits: Vec<f64> = used.iter().flat_map(|j| j.waiting_times()).collect();
    PointStats {
        n_intermittent: used.len() as u64,
        count: durations.len() as u64,
        time: used.iter().map(|j| j.time).sum(),
        rate: stats::mean_sem(&rates),
        burst_flux: flux_over_seeds(used.iter().map(|j| j.burst_flux())),
        duration_mean: stats::mean(&durations),
        waiting_hist: histogram(&waits, edges),
    }
}

/// The burst flux of one u* over its intermittent seeds: mean and standard error of the
/// finite values (a NaN is a seed whose burst flux is not known: in a summary upgraded
/// from what it stores, every seed but the one whose q(t) it keeps).
pub fn flux_over_seeds(values: impl IntoIterator<Item = f64>) -> stats::MeanSem {
    let known: Vec<f64> = values.into_iter().filter(|v| v.is_finite()).collect();
    stats::mean_sem(&known)
}

/// The bursts of every job of `records` (aggregation's order) and their statistics per u*
/// of every ensemble, as `summary.h5` keeps them.
pub fn tables(
    rule: &BurstRule,
    records: &[(SweepJob, JobRecord)],
    ensembles: &[EnsembleTable],
) -> BurstTables {
    let found: Vec<JobBursts> = records
        .iter()
        .map(|(j, r)| detect(&r.flux.t, &r.flux.q, j.scenario.run.sample_interval, rule))
        .collect();
    let edges = waiting_edges();
    let ensembles = ensembles
        .iter()
        .map(|e| ensemble_points(e, records, &found, &edges))
        .collect();
    BurstTables {
        k: rule.k,
        q_floor: rule.q_floor,
        settle: rule.settle,
        merge_gap: rule.merge_gap,
        waiting_edges: edges,
        jobs: job_columns(&found),
        ensembles,
    }
}

fn job_columns(found: &[JobBursts]) -> BurstJobs {
    let col = |f: fn(&JobBursts) -> f64| found.iter().map(f).collect();
    let flag = |f: fn(&JobBursts) -> bool| found.iter().map(|b| u64::from(f(b))).collect();
    BurstJobs {
        threshold: col(|b| b.threshold),
        noise_median: col(|b| b.median),
        noise_sd: col(|b| b.sd),
        count: found.iter().map(|b| b.bursts.len() as u64).collect(),
        rate: col(JobBursts::rate),
        time: col(|b| b.time),
        mean_duration: col(JobBursts::mean_duration),
        burst_flux: col(JobBursts::burst_flux),
        time_fraction: col(JobBursts::time_fraction),
        intermittent: flag(JobBursts::intermittent),
        censored: flag(JobBursts::censored),
    }
}

/// Every u* of ensemble `e` over its jobs of `records` (whose bursts are `found`).
fn ensemble_points(
    e: &EnsembleTable,
    records: &[(SweepJob, JobRecord)],
    found: &[JobBursts],
    edges: &[f64],
) -> BurstPoints {
    let points: Vec<PointStats> = e
        .u_star
        .iter()
        .map(|u| {
            let at: Vec<&JobBursts> = records
                .iter()
                .zip(found)
                .filter(|((j, _), _)| j.ensemble() == e.label && j.u_star.to_bits() == u.to_bits())
                .map(|(_, b)| b)
                .collect();
            point(&at, edges)
        })
        .collect();
    columns(&points)
}

/// Per-u* statistics as the summary's columns.
fn columns(points: &[PointStats]) -> BurstPoints {
    let col = |f: fn(&PointStats) -> f64| points.iter().map(f).collect();
    BurstPoints {
        n_intermittent: points.iter().map(|p| p.n_intermittent).collect(),
        count: points.iter().map(|p| p.count).collect(),
        time: col(|p| p.time),
        rate_mean: col(|p| p.rate.mean),
        rate_sem: col(|p| p.rate.sem),
        burst_flux_mean: col(|p| p.burst_flux.mean),
        burst_flux_sem: col(|p| p.burst_flux.sem),
        burst_flux_n: points.iter().map(|p| p.burst_flux.n as u64).collect(),
        duration_mean: col(|p| p.duration_mean),
        waiting_hist: points.iter().flat_map(|p| p.waiting_hist.clone()).collect(),
    }
}
