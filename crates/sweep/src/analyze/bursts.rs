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

use crate::analyze::stats;
use crate::define::{BurstRule, SweepJob};
use crate::store::summary::{BurstJobs, BurstPoints, BurstTables};
use crate::store::{EnsembleTable, JobRecord};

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
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => s[n / 2],
        n => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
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
        .map(|(j, r)| detect(&r.flux_t, &r.flux_q, j.scenario.run.sample_interval, rule))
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

#[cfg(test)]
mod tests {
    use super::*;

    const DT: f64 = 0.5;

    /// Instants 0, 0.5, …, (n − 1) × 0.5 (exact in binary) and q = 0 at each.
    fn sleeping(n: usize) -> (Vec<f64>, Vec<f64>) {
        ((0..n).map(|i| i as f64 * DT).collect(), vec![0.0; n])
    }

    /// The rule with its defaults (k 5, floor 0.02, settle 5 t0).
    fn rule() -> BurstRule {
        BurstRule::default()
    }

    /// A sleeping bed over 30 t0: the settling collapse (q = 10 up to t = 5, the settle
    /// time itself included), three bursts of known length and height, the last reaching
    /// the end, and one excursion below the floor.
    fn three_blocks() -> (Vec<f64>, Vec<f64>) {
        let (t, mut q) = sleeping(61);
        for (range, h) in [
            (2..=10, 10.0),
            (14..=16, 2.0),
            (30..=34, 1.0),
            (57..=60, 4.0),
        ] {
            for i in range {
                q[i] = h;
            }
        }
        q[40] = 0.015;
        (t, q)
    }

    #[test]
    fn known_blocks_on_a_sleeping_bed_are_found_exactly() {
        let (t, q) = three_blocks();
        let b = detect(&t, &q, DT, &rule());
        // Samples at t = 5.5 … 30: 50, 25 t0.
        assert_eq!((b.samples, b.time), (50, 25.0));
        // No noise: the floor decides.
        assert_eq!((b.median, b.sd, b.threshold), (0.0, 0.0, 0.02));
        let got: Vec<(f64, usize, f64, f64, bool)> = b
            .bursts
            .iter()
            .map(|x| (x.start, x.samples, x.duration, x.flux, x.censored))
            .collect();
        assert_eq!(
            got,
            [
                (6.5, 3, 1.5, 3.0, false),
                (14.5, 5, 2.5, 2.5, false),
                (28.0, 4, 2.0, 8.0, true),
            ]
        );
        assert_eq!(b.waiting_times(), [8.0, 13.5]);
        assert_eq!(b.rate(), 3.0 / 25.0);
        assert_eq!(b.mean_duration(), 2.0);
        assert_eq!(b.time_fraction(), 12.0 / 50.0);
        // 3 + 2.5 + 8 l0² in bursts over 25 t0; the sub-floor sample is not a burst's.
        assert_eq!(b.burst_flux(), 13.5 / 25.0);
        assert!(b.intermittent() && b.censored());
    }

    #[test]
    fn samples_up_to_the_settle_time_are_left_out() {
        let (t, q) = three_blocks();
        // The collapse ends at t = 5 exactly: with settle 5 not one of its samples counts.
        let all = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                settle: 0.0,
                ..rule()
            },
        );
        assert_eq!(all.samples, 60);
        assert_eq!(all.bursts.len(), 4);
        assert_eq!((all.bursts[0].start, all.bursts[0].samples), (0.5, 9));
        let cut = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                settle: 4.9,
                ..rule()
            },
        );
        // The collapse's last sample, at t = 5, is now after settle; the bed has not rested
        // yet there, so it is the collapse's tail, not a burst: counting starts at 5.5.
        assert_eq!((cut.samples, cut.bursts.len()), (50, 3));
        assert_eq!((cut.bursts[0].start, cut.bursts[0].samples), (6.5, 3));
        // A run no longer than settle has nothing to say.
        let none = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                settle: 30.0,
                ..rule()
            },
        );
        assert_eq!((none.samples, none.bursts.len()), (0, 0));
        assert!(none.threshold.is_nan() && none.rate().is_nan() && none.time_fraction().is_nan());
        assert!(none.burst_flux().is_nan());
        assert!(!none.intermittent());
    }

    #[test]
    fn the_floor_decides_until_the_noise_lifts_the_threshold_above_it() {
        let (t, mut q) = sleeping(61);
        // Quiet samples ±0.001 around 0.002: m + 5 s < 0.02.
        for (i, x) in q.iter_mut().enumerate() {
            *x = 0.002 + if i % 2 == 0 { 0.001 } else { -0.001 };
        }
        q[30] = 0.019; // below the floor: no burst
        q[40] = 0.021; // above it: a burst of one sample
        let b = detect(&t, &q, DT, &rule());
        assert_eq!(b.threshold, 0.02);
        assert_eq!(b.bursts.len(), 1);
        assert_eq!(b.bursts[0].start, 19.5);
        // Without the floor, m + k s decides, and both stand out.
        let bare = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                q_floor: 0.0,
                ..rule()
            },
        );
        assert_eq!(bare.threshold, bare.median + 5.0 * bare.sd);
        assert!(bare.threshold < 0.019, "{}", bare.threshold);
        assert_eq!(bare.bursts.len(), 2);
    }

    /// Irwin–Hall noise (twelve uniforms of an xorshift generator, less six): unit
    /// variance, bounded by ±6, deterministic.
    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut x = seed;
        let mut uniform = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| (0..12).map(|_| uniform()).sum::<f64>() - 6.0)
            .collect()
    }

    #[test]
    fn bursts_over_a_noisy_creeping_bed_are_found_exactly() {
        // 200 t0 at Δt = 0.1 around q = 0.3 ± 0.1, bursts of +3 at known samples.
        let n = 2002;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
        let mut q: Vec<f64> = noise(n, 0x9e37_79b9_7f4a_7c15)
            .iter()
            .map(|z| 0.3 + 0.1 * z)
            .collect();
        let blocks = [(300, 3), (800, 7), (1500, 2)];
        for &(i, len) in &blocks {
            for x in &mut q[i..i + len] {
                *x += 3.0;
            }
        }
        let b = detect(&t, &q, 0.1, &rule());
        // The threshold is m + 5 s of the samples after t = 5, computed here afresh.
        let kept: Vec<f64> = (0..n).filter(|&i| t[i] > 5.0).map(|i| q[i]).collect();
        let mut sorted = kept.clone();
        sorted.sort_by(f64::total_cmp);
        let m = sorted[sorted.len() / 2];
        let mut dev: Vec<f64> = kept.iter().map(|x| (x - m).abs()).collect();
        dev.sort_by(f64::total_cmp);
        let s = 1.4826 * dev[dev.len() / 2];
        assert_eq!(kept.len() % 2, 1);
        assert_eq!((b.median, b.threshold), (m, m + 5.0 * s));
        assert!((0.7..0.9).contains(&b.threshold), "{}", b.threshold);
        let got: Vec<(f64, usize)> = b.bursts.iter().map(|x| (x.start, x.samples)).collect();
        let want: Vec<(f64, usize)> = blocks.iter().map(|&(i, len)| (t[i] - 0.1, len)).collect();
        assert_eq!(got, want);
        let waits = b.waiting_times();
        assert!(
            (waits[0] - 50.0).abs() < 1e-9 && (waits[1] - 70.0).abs() < 1e-9,
            "{waits:?}"
        );
        let in_bursts: f64 = blocks
            .iter()
            .flat_map(|&(i, len)| q[i..i + len].iter().map(|x| x * 0.1))
            .sum();
        assert!((b.burst_flux() - in_bursts / b.time).abs() < 1e-12);
        assert_eq!(b.time, b.samples as f64 * 0.1);
        // Creeping above the floor throughout: found exactly, but not a resting bed.
        assert!(!b.intermittent() && !b.censored());
    }

    #[test]
    fn a_bed_moving_most_of_the_time_is_not_intermittent() {
        // Considered: t = 5.5 … 30, 50 samples. Moving (q = 1) from t = 15: 31 of them.
        let (t, mut q) = sleeping(61);
        for x in &mut q[30..] {
            *x = 1.0;
        }
        let moving = detect(&t, &q, DT, &rule());
        assert_eq!((moving.samples, moving.above_floor), (50, 31));
        assert!(!moving.intermittent(), "at rest in 19 of 50 samples");
        // The median is the moving bed's: no burst above it, a burst flux of +0 (not −0,
        // NaN).
        assert_eq!(moving.median, 1.0);
        assert!(moving.bursts.is_empty());
        assert_eq!(moving.burst_flux().to_bits(), 0f64.to_bits());
        // At rest in exactly half the samples: still intermittent.
        let (t, mut q) = sleeping(61);
        for x in &mut q[36..] {
            *x = 1.0;
        }
        let half = detect(&t, &q, DT, &rule());
        assert_eq!(half.above_floor, 25);
        assert!(half.intermittent());
    }

    #[test]
    fn runs_closer_than_the_merge_gap_are_one_burst() {
        // Two runs at t = 10–11 and 11.5–12.5 (a dip of one 0.5 t0 sample between, q = 0.01
        // at rest), a third 1.5 t0 after the second.
        let (t, mut q) = sleeping(61);
        for i in [21, 22, 24, 25, 26, 29] {
            q[i] = 2.0;
        }
        q[23] = 0.01;
        let joined = detect(&t, &q, DT, &rule());
        let got: Vec<(f64, usize, f64)> = joined
            .bursts
            .iter()
            .map(|b| (b.start, b.samples, b.flux))
            .collect();
        // The dip's sample belongs to the joined burst, its flux included.
        assert_eq!(got, [(10.0, 6, 5.0 + 0.005), (14.0, 1, 1.0)]);
        // A gap of exactly merge_gap (the third run: 1 t0 = two samples) separates.
        let exact = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                merge_gap: 1.0,
                ..rule()
            },
        );
        assert_eq!(exact.bursts.len(), 2);
        let wider = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                merge_gap: 1.5,
                ..rule()
            },
        );
        assert_eq!((wider.bursts.len(), wider.bursts[0].samples), (1, 9));
        let apart = detect(
            &t,
            &q,
            DT,
            &BurstRule {
                merge_gap: 0.0,
                ..rule()
            },
        );
        assert_eq!(apart.bursts.len(), 3);
        assert_eq!(apart.waiting_times(), [1.5, 2.5]);
        // Round-off in merge_gap / Δt does not shrink the gap: 0.3 / 0.1 is three samples.
        assert_eq!(gap_samples(0.3, 0.1), 3);
        assert_eq!(gap_samples(0.0, 0.1), 1);
    }

    #[test]
    fn waiting_times_fall_in_fixed_log_bins() {
        let e = waiting_edges();
        assert_eq!((e.len(), e[0], e[12], e[24]), (25, 1e-3, 1.0, 1e3));
        assert!(e.windows(2).all(|w| w[1] > w[0]));
        assert!((e[13] - 10f64.powf(0.25)).abs() < 1e-15);
        let h = histogram(&[1.0, 1.5, 8.0, 13.5, 1e-5, 5e3, f64::NAN], &e);
        let at = |v: f64| e.partition_point(|&x| x <= v) - 1;
        assert_eq!(h.iter().sum::<f64>(), 6.0);
        assert_eq!(h[at(1.0)], 2.0, "1 and 1.5 share [1, 1.78)");
        assert_eq!((h[0], h[23]), (1.0, 1.0), "outside: the end bins");
        assert_eq!(h[at(8.0)] + h[at(13.5)], 2.0);
    }

    #[test]
    fn a_bed_still_settling_after_settle_counts_from_its_first_rest() {
        // Moving (q = 1) up to t = 12, at rest after, one burst of 1 t0 at t = 20–21.
        let (t, mut q) = sleeping(61);
        for x in &mut q[..=24] {
            *x = 1.0;
        }
        for x in &mut q[41..=42] {
            *x = 3.0;
        }
        let b = detect(&t, &q, DT, &rule());
        // The noise is that of the 50 samples after t = 5 (14 moving, 36 resting).
        assert_eq!((b.median, b.threshold), (0.0, 0.02));
        // Considered from t = 12.5, the first sample at rest: 36 samples, 18 t0.
        assert_eq!((b.samples, b.time, b.above_floor), (36, 18.0, 2));
        let got: Vec<(f64, usize)> = b.bursts.iter().map(|x| (x.start, x.samples)).collect();
        assert_eq!(got, [(20.0, 2)]);
        assert_eq!(b.rate(), 1.0 / 18.0);
        assert!(b.intermittent() && !b.censored());
        // A bed moving throughout sits at its own median, below q_b: nothing is cut, no
        // burst, and it is not intermittent.
        let (t, q) = (t.clone(), vec![1.0; t.len()]);
        let moving = detect(&t, &q, DT, &rule());
        assert_eq!((moving.samples, moving.bursts.len()), (50, 0));
        assert!(!moving.intermittent());
    }

    #[test]
    fn a_u_star_pools_its_intermittent_seeds_only() {
        let (t, q) = three_blocks();
        let a = detect(&t, &q, DT, &rule());
        let (t2, mut q2) = sleeping(61);
        q2[20] = 1.0;
        let b = detect(&t2, &q2, DT, &rule());
        let (t3, q3) = sleeping(61);
        let quiet = detect(&t3, &q3, DT, &rule());
        let mut flagged = a.clone();
        flagged.samples = 2; // not intermittent: left out
        let p = point(&[&a, &b, &quiet, &flagged], &waiting_edges());
        assert_eq!((p.n_intermittent, p.count), (3, 4));
        let rates = [3.0 / 25.0, 1.0 / 25.0, 0.0];
        assert_eq!(p.rate, stats::mean_sem(&rates));
        // Pooled: every intermittent seed's 25 considered t0.
        assert_eq!(p.time, 75.0);
        // Every intermittent seed has a burst flux, the quiet bed's 0 included.
        assert_eq!(p.burst_flux.n, 3);
        assert_eq!(
            p.burst_flux.mean,
            stats::mean(&[13.5 / 25.0, 0.5 / 25.0, 0.0])
        );
        // Seeds whose burst flux is not known are left out, and counted out.
        let partial = flux_over_seeds([0.2, f64::NAN, 0.4]);
        assert_eq!((partial.n, partial.mean), (2, stats::mean(&[0.2, 0.4])));
        assert_eq!(p.duration_mean, (1.5 + 2.5 + 2.0 + 0.5) / 4.0);
        assert_eq!(p.waiting_hist.iter().sum::<f64>(), 2.0);
    }
}
