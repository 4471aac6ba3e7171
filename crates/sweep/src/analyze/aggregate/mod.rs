//! `sweep aggregate`: ensemble statistics over seeds per profile and u*, the flux-law fits
//! weighted by the standard errors, the printed table and `DIR/summary.h5`.
//!
//! Owns the statistics (mean, standard error of the mean, transient mean, mean PDF) and
//! which points go to the fitter. The least-squares fitting itself is [`crate::analyze::fit`],
//! the bursts in q(t) [`crate::analyze::bursts`], the windows of bed age
//! [`crate::analyze::bed_age`]; the file format is [`crate::store`].
//!
//! Standard error per u*: with n ≥ 2 seeds, the sample standard deviation of the seeds'
//! saturated fluxes over √n (it includes the seed-to-seed spread, which the per-run batch
//! means error does not); with one seed, that run's batch-means standard error. Jobs with
//! no steady state (q_sat NaN) are left out of the means and counted in `n_seeds` only if
//! they contributed.
//!
//! This file reads the finished jobs and puts the summary together; the statistics per
//! ensemble are `ensembles.rs`, which points go to the fitter and the fit records
//! `fits.rs`, the printed table `table.rs`.

mod ensembles;
mod fits;
mod table;
#[cfg(test)]
mod tests;

pub use ensembles::grouped;
pub use fits::{fit_points, range_text};
pub use table::{pdf_range_warning, table, PDF_OUTSIDE_WARN};

use crate::analyze::fit::FitResult;
use crate::analyze::{bed_age, bursts, headline, movies, stationarity, stress_budget, thresholds};
use crate::define::cost;
use crate::define::{Expanded, FitRange, SweepJob};
use crate::laws::Law;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::{self, FitRecord, JobRecord, Summary, SummaryJobs};
use anyhow::{bail, Context};
use ensembles::ensembles;
use fits::{fit_all, fit_record};
use std::collections::BTreeMap;

/// A fit attempt for one ensemble and law.
#[derive(Debug, Clone)]
pub struct FitAttempt {
    /// Ensemble label.
    pub ensemble: String,
    /// The law.
    pub law: Law,
    /// The u* range the definition asks this law to be fitted over.
    pub range: FitRange,
    /// The result, or why there is none.
    pub result: Result<FitResult, String>,
}

/// Everything aggregation computed.
#[derive(Debug, Clone)]
pub struct Aggregate {
    /// What goes into summary.h5.
    pub summary: Summary,
    /// Every fit attempted.
    pub fits: Vec<FitAttempt>,
    /// The finished jobs and their records, in expansion order.
    pub records: Vec<(SweepJob, JobRecord)>,
    /// Jobs of the sweep not done (left out), by state.
    pub not_done: BTreeMap<&'static str, usize>,
}

/// Reads every finished job of `dir` and computes ensembles and fits.
pub fn compute(dir: &SweepDir) -> anyhow::Result<Aggregate> {
    let Finished {
        expanded,
        mut records,
        not_done,
    } = finished_records(dir)?;
    stationarity::fill(&mut records);
    let ensembles = ensembles(&records)?;
    let fits = fit_all(&ensembles, &expanded, &records);
    let fit_records: Vec<FitRecord> = fits.iter().filter_map(fit_record).collect();
    let bursts = bursts::tables(&expanded.def.bursts, &records, &ensembles);
    let jobs = job_columns(&records);
    let stationarity = stationarity::tables(&records, &ensembles);
    let bed_age = match &expanded.def.bed_age {
        Some(def) => Some(bed_age::tables(dir, def, &records)?),
        None => None,
    };
    let stress_budget = stress_budget::all(&ensembles, &expanded.jobs);
    let summary = Summary {
        stress_budget,
        stationarity: Some(stationarity),
        thresholds: thresholds::rows(&jobs, expanded.def.bursts.q_floor),
        headline: headline::rows(&ensembles, &fit_records),
        sweep_name: expanded.def.name.clone(),
        fingerprint: expanded.fingerprint.clone(),
        jobs_total: expanded.jobs.len() as u64,
        jobs,
        ensembles,
        fits: fit_records,
        bursts: Some(bursts),
        bed_age,
    };
    Ok(Aggregate {
        summary,
        fits,
        not_done,
        records,
    })
}

/// The sweep of `dir` and the records of its finished jobs, in expansion order; an error
/// if none has finished, or if a job file exists that does not validate (a corrupt or
/// altered result is never summarised, nor silently left out).
pub fn finished_records(dir: &SweepDir) -> anyhow::Result<Finished> {
    let expanded = sweep_dir::load(dir)?;
    let statuses = status::scan(dir, &expanded.jobs);
    let bad: Vec<_> = expanded
        .jobs
        .iter()
        .zip(&statuses)
        .filter(|(j, s)| s.state == JobState::Failed && dir.job_h5(&j.id).exists())
        .collect();
    if let Some((j, s)) = bad.first() {
        bail!(
            "{} do not validate, so nothing is summarised; first, job {}: {}",
            cost::count(bad.len(), "job file"),
            j.id,
            s.reason.as_deref().unwrap_or("invalid job file")
        );
    }
    let mut records = Vec::new();
    for (j, s) in expanded.jobs.iter().zip(&statuses) {
        if s.state == JobState::Done {
            let r = store::read_job(&dir.job_h5(&j.id))?;
            records.push((j.clone(), r));
        }
    }
    if records.is_empty() {
        bail!(
            "{}: no finished jobs (see `sweep status {}`)",
            dir.root.display(),
            dir.root.display()
        );
    }
    let mut not_done = status::counts(&statuses);
    not_done.retain(|state, n| *n > 0 && !matches!(*state, "done" | "total"));
    Ok(Finished {
        expanded,
        records,
        not_done,
    })
}

/// What [`finished_records`] found.
pub struct Finished {
    /// The sweep.
    pub expanded: Expanded,
    /// The finished jobs and their records, in expansion order.
    pub records: Vec<(SweepJob, JobRecord)>,
    /// How many jobs are in each state other than done (`pending`, `interrupted`, ...).
    pub not_done: BTreeMap<&'static str, usize>,
}

/// Computes, writes `DIR/summary.h5` and returns the printed table.
pub fn run(dir: &SweepDir) -> anyhow::Result<String> {
    let agg = compute(dir)?;
    store::write_summary(&dir.summary(), &agg.summary).context("writing summary.h5")?;
    let clips = movies::clips(dir, &agg.summary, &agg.records)?;
    store::movies::write_movies(&dir.movies(), &clips).context("writing movies.h5")?;
    let mut text = table(&agg);
    text.push_str(&format!("wrote {}\n", dir.summary().display()));
    if !clips.is_empty() {
        text.push_str(&format!(
            "wrote {} ({} movie clips)\n",
            dir.movies().display(),
            clips.len()
        ));
    }
    Ok(text)
}

fn job_columns(records: &[(SweepJob, JobRecord)]) -> SummaryJobs {
    let mut c = SummaryJobs::default();
    for (j, r) in records {
        c.job_id.push(j.id.clone());
        c.profile.push(j.profile.name().to_string());
        c.ensemble.push(j.ensemble());
        c.u_star.push(j.u_star);
        c.seed.push(j.engine_seed);
        c.seed_index.push(u64::from(j.seed_index));
        c.q_sat.push(r.q_sat);
        c.q_sat_stderr.push(r.q_sat_stderr);
        c.transient_length.push(r.transient_length);
        c.t_stop.push(r.stop.t_stop);
        c.stop_reason.push(r.stop.reason.name().to_string());
        c.wall_seconds.push(r.meta.wall_seconds);
        c.engine_version.push(r.meta.engine_version.clone());
        c.git_commit.push(r.meta.git_commit.clone());
    }
    c
}
