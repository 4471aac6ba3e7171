//! The bursts' part of a summary (the `burst_*` objects of the root, of `jobs` and of
//! `ensemble/<e>`): its tables and their objects' writing and reading. The bursts are
//! found in [`crate::analyze::bursts`].

use super::optional::{opt_f64s, opt_u64s};
use crate::store::schema::summary as s;
use crate::store::{
    get_attr_f64s, get_f64, get_f64_matrix, get_f64s, get_u64s, put_attr_f64s, put_f64,
    put_f64_matrix, put_f64s, put_u64s,
};
use hdf5::{File, Group};

/// Bursts in the jobs' q(t), found by [`crate::analyze::bursts`] (docs/layout.md:
/// the `burst_*` objects of the root, of `jobs` and of `ensemble/<e>`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstTables {
    /// The rule's k (robust standard deviations above the median).
    pub k: f64,
    /// The rule's floor of the threshold (l0²/t0).
    pub q_floor: f64,
    /// The rule's settle time (t0).
    pub settle: f64,
    /// The rule's merge gap (t0).
    pub merge_gap: f64,
    /// Edges of the waiting-time histogram's bins (t0), shared by every ensemble.
    pub waiting_edges: Vec<f64>,
    /// Per job, in the order of [`SummaryJobs`](super::SummaryJobs).
    pub jobs: BurstJobs,
    /// Per ensemble, in the order of [`Summary::ensembles`](super::Summary::ensembles).
    pub ensembles: Vec<BurstPoints>,
}

/// Per-job burst columns (`jobs/burst_*`), in the order of [`SummaryJobs`](super::SummaryJobs).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstJobs {
    /// Threshold q_b used (NaN: no sample after settle).
    pub threshold: Vec<f64>,
    /// Median of the considered samples.
    pub noise_median: Vec<f64>,
    /// 1.4826 × their median absolute deviation.
    pub noise_sd: Vec<f64>,
    /// Bursts.
    pub count: Vec<u64>,
    /// Bursts per t0 of considered time.
    pub rate: Vec<f64>,
    /// Considered time (t0; empty in a summary that predates it).
    pub time: Vec<f64>,
    /// Mean duration (t0; NaN: none).
    pub mean_duration: Vec<f64>,
    /// The burst flux, Σ q Δt over the bursts per t0 of considered time (l0²/t0; empty in
    /// a summary that predates it).
    pub burst_flux: Vec<f64>,
    /// Share of the considered samples in bursts.
    pub time_fraction: Vec<f64>,
    /// 1: the bed rests (q ≤ q_floor) in at least half the samples (the job enters the
    /// per-u* statistics).
    pub intermittent: Vec<u64>,
    /// 1: the last burst reaches the end of the series.
    pub censored: Vec<u64>,
}

/// One ensemble's bursts per u* (`ensemble/<e>/burst_*`), over its intermittent seeds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstPoints {
    /// Intermittent seeds.
    pub n_intermittent: Vec<u64>,
    /// Their bursts, summed.
    pub count: Vec<u64>,
    /// Their considered time, summed (t0; empty in a summary that predates it).
    pub time: Vec<f64>,
    /// Mean rate (per t0).
    pub rate_mean: Vec<f64>,
    /// Its standard error.
    pub rate_sem: Vec<f64>,
    /// Mean burst flux (l0²/t0) over the seeds whose burst flux is known (empty in a
    /// summary that predates it).
    pub burst_flux_mean: Vec<f64>,
    /// Its standard error.
    pub burst_flux_sem: Vec<f64>,
    /// Seeds in that mean.
    pub burst_flux_n: Vec<u64>,
    /// Mean duration of all their bursts (t0).
    pub duration_mean: Vec<f64>,
    /// Their waiting times pooled: counts, row-major u* × bins.
    pub waiting_hist: Vec<f64>,
}
pub(super) fn write_burst_rule(file: &File, b: &BurstTables) -> hdf5::Result<()> {
    put_f64(file, &s::BURST_K, b.k)?;
    put_f64(file, &s::BURST_Q_FLOOR, b.q_floor)?;
    put_f64(file, &s::BURST_SETTLE, b.settle)?;
    put_f64(file, &s::BURST_MERGE_GAP, b.merge_gap)?;
    put_attr_f64s(file, &s::BURST_WAITING_EDGES, &b.waiting_edges)
}

pub(super) fn write_burst_jobs(g: &Group, j: &BurstJobs) -> hdf5::Result<()> {
    put_f64s(g, &s::JOB_BURST_THRESHOLD, &j.threshold)?;
    put_f64s(g, &s::JOB_BURST_NOISE_MEDIAN, &j.noise_median)?;
    put_f64s(g, &s::JOB_BURST_NOISE_SD, &j.noise_sd)?;
    put_u64s(g, &s::JOB_BURST_COUNT, &j.count)?;
    put_f64s(g, &s::JOB_BURST_RATE, &j.rate)?;
    put_f64s(g, &s::JOB_BURST_TIME, &j.time)?;
    put_f64s(g, &s::JOB_BURST_MEAN_DURATION, &j.mean_duration)?;
    put_f64s(g, &s::JOB_BURST_FLUX, &j.burst_flux)?;
    put_f64s(g, &s::JOB_BURST_TIME_FRACTION, &j.time_fraction)?;
    put_u64s(g, &s::JOB_BURST_INTERMITTENT, &j.intermittent)?;
    put_u64s(g, &s::JOB_BURST_CENSORED, &j.censored)
}

pub(super) fn write_burst_points(g: &Group, p: &BurstPoints, bins: usize) -> hdf5::Result<()> {
    put_u64s(g, &s::ENS_BURST_N_INTERMITTENT, &p.n_intermittent)?;
    put_u64s(g, &s::ENS_BURST_COUNT, &p.count)?;
    put_f64s(g, &s::ENS_BURST_TIME, &p.time)?;
    put_f64s(g, &s::ENS_BURST_RATE_MEAN, &p.rate_mean)?;
    put_f64s(g, &s::ENS_BURST_RATE_SEM, &p.rate_sem)?;
    put_f64s(g, &s::ENS_BURST_FLUX_MEAN, &p.burst_flux_mean)?;
    put_f64s(g, &s::ENS_BURST_FLUX_SEM, &p.burst_flux_sem)?;
    put_u64s(g, &s::ENS_BURST_FLUX_N, &p.burst_flux_n)?;
    put_f64s(g, &s::ENS_BURST_DURATION_MEAN, &p.duration_mean)?;
    let rows = p.n_intermittent.len();
    put_f64_matrix(g, &s::ENS_BURST_WAITING_HIST, rows, bins, &p.waiting_hist)
}

/// The burst objects of a summary; `None` where it predates them (no `burst_k`).
pub(super) fn read_bursts(file: &File, ensembles: &[Group]) -> hdf5::Result<Option<BurstTables>> {
    if file.attr(s::BURST_K.name).is_err() {
        return Ok(None);
    }
    let g = file.group(s::JOBS.path)?;
    let jobs = BurstJobs {
        threshold: get_f64s(&g, &s::JOB_BURST_THRESHOLD)?,
        noise_median: get_f64s(&g, &s::JOB_BURST_NOISE_MEDIAN)?,
        noise_sd: get_f64s(&g, &s::JOB_BURST_NOISE_SD)?,
        count: get_u64s(&g, &s::JOB_BURST_COUNT)?,
        rate: get_f64s(&g, &s::JOB_BURST_RATE)?,
        time: opt_f64s(&g, &s::JOB_BURST_TIME)?,
        mean_duration: get_f64s(&g, &s::JOB_BURST_MEAN_DURATION)?,
        burst_flux: opt_f64s(&g, &s::JOB_BURST_FLUX)?,
        time_fraction: get_f64s(&g, &s::JOB_BURST_TIME_FRACTION)?,
        intermittent: get_u64s(&g, &s::JOB_BURST_INTERMITTENT)?,
        censored: get_u64s(&g, &s::JOB_BURST_CENSORED)?,
    };
    let mut points = Vec::new();
    for e in ensembles {
        points.push(BurstPoints {
            n_intermittent: get_u64s(e, &s::ENS_BURST_N_INTERMITTENT)?,
            count: get_u64s(e, &s::ENS_BURST_COUNT)?,
            time: opt_f64s(e, &s::ENS_BURST_TIME)?,
            rate_mean: get_f64s(e, &s::ENS_BURST_RATE_MEAN)?,
            rate_sem: get_f64s(e, &s::ENS_BURST_RATE_SEM)?,
            burst_flux_mean: opt_f64s(e, &s::ENS_BURST_FLUX_MEAN)?,
            burst_flux_sem: opt_f64s(e, &s::ENS_BURST_FLUX_SEM)?,
            burst_flux_n: opt_u64s(e, &s::ENS_BURST_FLUX_N)?,
            duration_mean: get_f64s(e, &s::ENS_BURST_DURATION_MEAN)?,
            waiting_hist: get_f64_matrix(e, &s::ENS_BURST_WAITING_HIST)?.0,
        });
    }
    Ok(Some(BurstTables {
        k: get_f64(file, &s::BURST_K)?,
        q_floor: get_f64(file, &s::BURST_Q_FLOOR)?,
        settle: get_f64(file, &s::BURST_SETTLE)?,
        merge_gap: get_f64(file, &s::BURST_MERGE_GAP)?,
        waiting_edges: get_attr_f64s(file, &s::BURST_WAITING_EDGES)?,
        jobs,
        ensembles: points,
    }))
}
