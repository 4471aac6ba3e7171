//! Bursts in a job's q(t): the excursions of the flux above a threshold set from the
//! resting bed's own noise, what they carry, and their statistics over the seeds of a u*.
//!
//! Owns the rule below and the numbers it gives: pure functions of a series. Does not own
//! the rule's parameters (the definition's `bursts` section, [`BurstRule`]), reading job
//! files or writing `summary.h5` ([`crate::analyze::aggregate`], [`crate::store`]).
//!
//! The rule, for one job. Its q(t) is the job file's `flux/q` at the instants `flux/t`:
//! t_i = i Δt (Δt = `run.sample_interval`), sample i the mean flux over the interval
//! (t_i − Δt, t_i] that ends at t_i (the sample at t = 0 is an instant reading).
//! 1. Samples after settling: those with t_i > `settle` (the fresh bed's collapse is not
//!    a burst; the model's later creep transient is part of the job).
//! 2. Noise of the resting bed: the median m of those samples and the robust standard
//!    deviation s = 1.4826 · MAD (median absolute deviation about m). The quiet stretches
//!    set both as long as the bed rests in at least half the samples (the flag in 5).
//! 3. Threshold q_b = max(`q_floor`, m + `k` · s). A sleeping bed reads exactly 0 between
//!    bursts, so s = 0 there and the floor decides.
//!    Samples considered: from the first sample after settling at or below q_b on. A bed
//!    still moving when `settle` ends is the end of its transient, not a burst out of rest:
//!    a burst is an excursion of a bed that has rested. (Under the first rule, which
//!    counted from `settle` itself, most bursts of the committed fresh-bed sweeps started
//!    at t = 5 exactly: docs/results.md, *Are the bursts the model's?*.) As q_b ≥ m, at
//!    least half the samples after settling lie at or below q_b: the cut never takes more
//!    than half of them.
//! 4. A burst is a maximal run of consecutive samples with q > q_b, where runs separated
//!    by fewer than `merge_gap` / Δt samples at or below q_b are one run (an event whose
//!    flux dips for a sample is one burst; the dip's samples belong to it). It starts at
//!    the start of its first sample interval, lasts its samples × Δt and carries Σ q Δt
//!    over its samples. A run that reaches the last sample is counted and flagged censored
//!    (its true end is not known).
//! 5. Per job: the rate (bursts per t0 of considered time, the considered samples × Δt),
//!    the mean duration (NaN without bursts), the waiting times (start to start of
//!    consecutive bursts), the share of the considered samples in bursts, and the
//!    **burst flux**: the transport the bursts carry per unit of considered time,
//!    q_burst = Σ_bursts q Δt / (considered samples × Δt), in l0²/t0 like q (a 2-D flux:
//!    grain area through a vertical line per t0). It is the part of the job's mean flux
//!    over the considered time that its bursts deliver, 0 without bursts, and defined
//!    wherever a sample is considered. (Not a share of that mean flux: a resting bed's net
//!    flux is zero within its noise, and between bursts it can drift backwards, so the
//!    ratio was undefined or outside [0, 1] at rest: −4.95 for one job at log u* = 1 in
//!    the committed log sweep.)
//!    The job is **intermittent** if it rests, q ≤ `q_floor`, in at least half its
//!    considered samples: then the median and the noise are the resting bed's. A bed that
//!    moves most of the time is not intermittent; its numbers are kept but flagged. (A
//!    flag from the bursts' own share of the samples would never trip: for k ≥ 1/1.4826
//!    the threshold lies at or above the upper middle sample, so the samples above it are
//!    always fewer than half; only the dips that joined runs take with them add to that.)
//! 6. Per u*: the jobs that are not intermittent are left out. Over the rest, the mean and
//!    standard error over seeds of the rate and of the burst flux ([`flux_over_seeds`]:
//!    the seeds whose burst flux is known, all of them in a fresh aggregation), the mean
//!    duration of all their bursts, and all their waiting times pooled in a histogram on
//!    fixed log-spaced bins ([`waiting_edges`]).
//!
//! A job without a considered sample (a run no longer than `settle`) has no threshold (NaN),
//! no burst, a NaN rate and is not intermittent.
//!
//! This file holds the rule for one job (points 1 to 5); `per_u_star.rs` the statistics
//! over seeds (point 6) and the summary's tables, re-exported here.

mod per_u_star;
#[cfg(test)]
mod tests;

pub use per_u_star::{flux_over_seeds, histogram, point, tables, waiting_edges, PointStats};

use crate::analyze::stats;
use crate::define::BurstRule;
use crate::store::summary::BurstTables;

/// MAD → standard deviation of a normal distribution.
pub const MAD_TO_SD: f64 = 1.4826;

/// One burst of a job.
#[derive(Debug, Clone, PartialEq)]
pub struct Burst {
    /// Start of its first sample interval (t0).
    pub start: f64,
    /// Samples in it.
    pub samples: usize,
    /// Its samples × the sample interval (t0).
    pub duration: f64,
    /// Σ q Δt over its samples (l0²).
    pub flux: f64,
    /// Whether it reaches the series' last sample (its end is not seen).
    pub censored: bool,
}

/// What the rule finds in one job's q(t).
#[derive(Debug, Clone, PartialEq)]
pub struct JobBursts {
    /// Median of the samples after settling (NaN: none).
    pub median: f64,
    /// 1.4826 × their median absolute deviation.
    pub sd: f64,
    /// The threshold q_b used.
    pub threshold: f64,
    /// Considered samples.
    pub samples: usize,
    /// Of those, samples above `q_floor` (the bed not at rest).
    pub above_floor: usize,
    /// Considered time: samples × the sample interval (t0).
    pub time: f64,
    /// The bursts, in time order.
    pub bursts: Vec<Burst>,
}

impl JobBursts {
    /// Bursts per t0 of considered time (NaN: none considered).
    pub fn rate(&self) -> f64 {
        if self.samples == 0 {
            return f64::NAN;
        }
        self.bursts.len() as f64 / self.time
    }

    /// Mean burst duration (t0; NaN without bursts).
    pub fn mean_duration(&self) -> f64 {
        stats::mean(&self.bursts.iter().map(|b| b.duration).collect::<Vec<_>>())
    }

    /// Start-to-start intervals of consecutive bursts (t0).
    pub fn waiting_times(&self) -> Vec<f64> {
        self.bursts
            .windows(2)
            .map(|w| w[1].start - w[0].start)
            .collect()
    }

    fn burst_samples(&self) -> usize {
        self.bursts.iter().map(|b| b.samples).sum()
    }

    /// Share of the considered samples inside bursts (NaN: none considered).
    pub fn time_fraction(&self) -> f64 {
        self.burst_samples() as f64 / self.samples as f64
    }

    /// The burst flux (module docs, 5): Σ_bursts q Δt per t0 of considered time
    /// (l0²/t0; NaN: none considered).
    pub fn burst_flux(&self) -> f64 {
        if self.samples == 0 {
            return f64::NAN;
        }
        // From +0, not `sum`'s −0, so that no burst reads 0, not −0.
        self.bursts.iter().fold(0.0, |a, b| a + b.flux) / self.time
    }

    /// The bed rests (q ≤ `q_floor`) in at least half the considered samples, so the
    /// median and the noise are the resting bed's.
    pub fn intermittent(&self) -> bool {
        self.samples > 0 && 2 * self.above_floor <= self.samples
    }

    /// Whether the last burst reaches the end of the series.
    pub fn censored(&self) -> bool {
        self.bursts.last().is_some_and(|b| b.censored)
    }
}

/// The median of `v` (NaN for none).
fn median(v: &[f64]) -> f64 {
    stats::median(v)
}

/// The bursts of the series `t`, `q` (instants and interval means, `dt` the sample
/// interval) under `rule` (module docs).
pub fn detect(t: &[f64], q: &[f64], dt: f64, rule: &BurstRule) -> JobBursts {
    let n = t.len().min(q.len());
    let first = t[..n].iter().position(|&x| x > rule.settle).unwrap_or(n);
    let (t, q) = (&t[first..n], &q[first..n]);
    let m = median(q);
    let sd = MAD_TO_SD * median(&q.iter().map(|x| (x - m).abs()).collect::<Vec<_>>());
    let threshold = if q.is_empty() {
        f64::NAN
    } else {
        rule.q_floor.max(m + rule.k * sd)
    };
    // A run above q_b at the first samples is the bed still settling, not a burst out of
    // rest: the considered samples start where the bed first rests.
    let rest = q.iter().position(|&x| x <= threshold).unwrap_or(q.len());
    let (t, q) = (&t[rest..], &q[rest..]);
    JobBursts {
        median: m,
        sd,
        threshold,
        samples: q.len(),
        above_floor: q.iter().filter(|&&x| x > rule.q_floor).count(),
        time: q.len() as f64 * dt,
        bursts: runs_above(t, q, dt, threshold, gap_samples(rule.merge_gap, dt)),
    }
}

/// Fewest quiet samples that separate two bursts: a dip of `merge_gap` t0 or longer.
fn gap_samples(merge_gap: f64, dt: f64) -> usize {
    // The small slack keeps a gap of exactly merge_gap / Δt samples a gap despite
    // round-off in the division (0.3 / 0.1 = 2.9999999999999996).
    ((merge_gap / dt) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// Maximal runs of samples above `threshold`, runs less than `min_gap` quiet samples apart
/// joined, as bursts.
fn runs_above(t: &[f64], q: &[f64], dt: f64, threshold: f64, min_gap: usize) -> Vec<Burst> {
    let above = |j: usize| q[j] > threshold;
    let mut out = Vec::new();
    let mut i = 0;
    while i < q.len() {
        if !above(i) {
            i += 1;
            continue;
        }
        let mut end = (i..q.len()).find(|&j| !above(j)).unwrap_or(q.len());
        // Join the next run while the quiet stretch before it is shorter than the gap.
        while let Some(next) = (end..q.len().min(end + min_gap)).find(|&j| above(j)) {
            end = (next..q.len()).find(|&j| !above(j)).unwrap_or(q.len());
        }
        out.push(Burst {
            start: t[i] - dt,
            samples: end - i,
            duration: (end - i) as f64 * dt,
            flux: q[i..end].iter().map(|x| x * dt).sum(),
            censored: end == q.len(),
        });
        i = end;
    }
    out
}

/// The rule a summary's bursts were found by, in one line (what `sweep aggregate` and the
/// burst figure print): `q > max(0.02, median + 5 s) after t = 5 t0 from rest, gaps < 1 t0
/// joined`.
pub fn rule_text(b: &BurstTables) -> String {
    format!(
        "q > max({}, median + {} s) after t = {} t0 from rest, gaps < {} t0 joined",
        b.q_floor, b.k, b.settle, b.merge_gap
    )
}
