//! `sweep aggregate`: ensemble statistics over seeds per profile and u*, the flux-law fits
//! weighted by the standard errors, the printed table and `DIR/summary.h5`.
//!
//! Owns the statistics (mean, standard error of the mean, transient mean, mean PDF) and
//! which points go to the fitter. The least-squares fitting itself is [`crate::analyze::fit`],
//! the bursts in q(t) [`crate::analyze::bursts`]; the file format is [`crate::store`].
//!
//! Standard error per u*: with n ≥ 2 seeds, the sample standard deviation of the seeds'
//! saturated fluxes over √n (it includes the seed-to-seed spread, which the per-run batch
//! means error does not); with one seed, that run's batch-means standard error. Jobs with
//! no steady state (q_sat NaN) are left out of the means and counted in `n_seeds` only if
//! they contributed.

use crate::analyze::fit::{self, FitResult};
use crate::analyze::stats;
use crate::analyze::{bursts, headline, movies, regimes, stationarity, thresholds};
use crate::define::cost;
use crate::define::{Branch, Expanded, FitRange, SweepJob};
use crate::laws::Law;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::summary::FluxSeriesTable;
use crate::store::{self, EnsembleTable, FitRecord, JobRecord, Summary, SummaryJobs};
use anyhow::{bail, Context};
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
    let summary = Summary {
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

/// Groups records by ensemble, then by u* (ascending).
pub fn grouped(records: &[(SweepJob, JobRecord)]) -> BTreeMap<String, Vec<(f64, Vec<&JobRecord>)>> {
    let mut by: BTreeMap<String, Vec<(f64, Vec<&JobRecord>)>> = BTreeMap::new();
    for (j, r) in records {
        let points = by.entry(j.ensemble()).or_default();
        match points
            .iter_mut()
            .find(|(u, _)| u.to_bits() == j.u_star.to_bits())
        {
            Some((_, rs)) => rs.push(r),
            None => points.push((j.u_star, vec![r])),
        }
    }
    for points in by.values_mut() {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, rs) in points.iter_mut() {
            rs.sort_by_key(|r| r.meta.seed_index);
        }
    }
    by
}

fn ensembles(records: &[(SweepJob, JobRecord)]) -> anyhow::Result<Vec<EnsembleTable>> {
    grouped(records)
        .into_iter()
        .map(|(label, points)| ensemble(label, &points))
        .collect()
}

fn ensemble(label: String, points: &[(f64, Vec<&JobRecord>)]) -> anyhow::Result<EnsembleTable> {
    let edges = points[0].1[0].pdf_edges.clone();
    let mut t = EnsembleTable {
        label,
        u_star: Vec::new(),
        q_mean: Vec::new(),
        q_sem: Vec::new(),
        n_seeds: Vec::new(),
        transient_mean: Vec::new(),
        t_stop_mean: Vec::new(),
        n_converged: Vec::new(),
        n_runs: Vec::new(),
        pdf: Vec::new(),
        pdf_edges: edges,
        pdf_outside: Vec::new(),
        flux: flux_series(points),
        regimes: regimes::table(points),
    };
    for (u, rs) in points {
        if rs.iter().any(|r| r.pdf_edges != t.pdf_edges) {
            bail!(
                "ensemble {}: jobs have different PDF bins; cannot average",
                t.label
            );
        }
        let (mean, sem, n) = mean_sem(rs);
        t.u_star.push(*u);
        t.q_mean.push(mean);
        t.q_sem.push(sem);
        t.n_seeds.push(n as u64);
        t.transient_mean
            .push(stats::mean_finite(rs.iter().map(|r| r.transient_length)));
        t.t_stop_mean
            .push(stats::mean_finite(rs.iter().map(|r| r.stop.t_stop)));
        t.n_converged
            .push(rs.iter().filter(|r| r.stop.converged()).count() as u64);
        t.n_runs.push(rs.len() as u64);
        t.pdf_outside
            .push(stats::mean_finite(rs.iter().map(|r| r.pdf_outside)));
        let pdfs: Vec<&[f64]> = rs.iter().map(|r| r.pdf.as_slice()).collect();
        t.pdf.extend(stats::mean_vectors(
            &pdfs,
            t.pdf_edges.len().saturating_sub(1),
        ));
    }
    Ok(t)
}

/// The q(t) series the figures show per u*: the run of the lowest seed index, and the
/// mean over every run at that u* of q at the samples all of them have.
fn flux_series(points: &[(f64, Vec<&JobRecord>)]) -> FluxSeriesTable {
    let cols = points
        .iter()
        .map(|(_, rs)| rs[0].flux_t.len())
        .max()
        .unwrap_or(0);
    let mut f = FluxSeriesTable {
        cols,
        ..FluxSeriesTable::default()
    };
    let padded = |v: &[f64]| {
        let mut row = v.to_vec();
        row.resize(cols, f64::NAN);
        row
    };
    for (_, rs) in points {
        let first = rs[0];
        let n = rs.iter().map(|r| r.flux_q.len()).min().unwrap_or(0);
        let mean: Vec<f64> = (0..n)
            .map(|i| stats::mean(&rs.iter().map(|r| r.flux_q[i]).collect::<Vec<_>>()))
            .collect();
        f.first_seed.push(u64::from(first.meta.seed_index));
        f.t.extend(padded(&first.flux_t));
        f.q_first.extend(padded(&first.flux_q));
        f.n_first.push(first.flux_q.len() as u64);
        f.q_mean.extend(padded(&mean));
        f.n_mean.push(n as u64);
    }
    f
}

/// Mean, standard error and count of the finite saturated fluxes; with one seed, its
/// own batch-means error (see the module docs).
fn mean_sem(rs: &[&JobRecord]) -> (f64, f64, usize) {
    let finite: Vec<&JobRecord> = rs.iter().copied().filter(|r| r.q_sat.is_finite()).collect();
    let qs: Vec<f64> = finite.iter().map(|r| r.q_sat).collect();
    match qs.len() {
        0 => (f64::NAN, f64::NAN, 0),
        1 => (qs[0], finite[0].q_sat_stderr, 1),
        n => {
            let m = stats::mean_sem(&qs);
            (m.mean, m.sem, n)
        }
    }
}

/// Every law on every ensemble, each over the u* range the definition gives it for the
/// ensemble's profile (the whole grid by default).
fn fit_all(
    ensembles: &[EnsembleTable],
    expanded: &Expanded,
    records: &[(SweepJob, JobRecord)],
) -> Vec<FitAttempt> {
    let mut out = Vec::new();
    for e in ensembles {
        let profile = records
            .iter()
            .find(|(j, _)| j.ensemble() == e.label)
            .map(|(j, _)| j.profile.name())
            .expect("every ensemble comes from at least one record");
        for law in Law::ALL {
            let range = expanded.fit_range(profile, law);
            let keep = fit_points(e, &range);
            let u: Vec<f64> = keep.iter().map(|&i| e.u_star[i]).collect();
            let q: Vec<f64> = keep.iter().map(|&i| e.q_mean[i]).collect();
            let s: Vec<f64> = keep.iter().map(|&i| e.q_sem[i]).collect();
            let result = fit_guarded(law, &u, &q, &s);
            out.push(FitAttempt {
                ensemble: e.label.clone(),
                law,
                range,
                result,
            });
        }
    }
    out
}

/// The points of `e` a law fitted over `range` uses (indices into its u*): those inside
/// the range with a finite mean flux and standard error.
pub fn fit_points(e: &EnsembleTable, range: &FitRange) -> Vec<usize> {
    (0..e.u_star.len())
        .filter(|&i| e.q_mean[i].is_finite() && e.q_sem[i].is_finite())
        .filter(|&i| range.contains(e.u_star[i]))
        .collect()
}

/// `u* <= 1`, `u* >= 0.2`, `0.2 <= u* <= 1`, or `all u*`: a range in words.
pub fn range_text(lo: f64, hi: f64) -> String {
    match (lo.is_finite(), hi.is_finite()) {
        (false, false) => "all u*".to_string(),
        (true, false) => format!("u* >= {lo}"),
        (false, true) => format!("u* <= {hi}"),
        (true, true) => format!("{lo} <= u* <= {hi}"),
    }
}

/// A fitter that panics must not cost the user the whole summary.
fn fit_guarded(law: Law, u: &[f64], q: &[f64], s: &[f64]) -> Result<FitResult, String> {
    std::panic::catch_unwind(|| fit::fit(law, u, q, s))
        .map_err(|_| "the fitter panicked".to_string())?
        .map_err(|e| e.to_string())
}

fn fit_record(a: &FitAttempt) -> Option<FitRecord> {
    let f = a.result.as_ref().ok()?;
    Some(FitRecord {
        ensemble: a.ensemble.clone(),
        law: a.law.name().to_string(),
        formula: a.law.formula().to_string(),
        params: a.law.param_names().iter().map(|s| s.to_string()).collect(),
        values: f.values.clone(),
        stderr: f.stderr.clone(),
        chi2_red: f.chi2_red,
        dof: f.dof as u64,
        n_points: f.n_points as u64,
        u_star_min: f.u_star_min,
        u_star_max: f.u_star_max,
        requested_u_star_min: a.range.lo(),
        requested_u_star_max: a.range.hi(),
        flag: Some(f.flags.join("; ")),
    })
}

/// The printed table: per ensemble and u*, then the fits.
pub fn table(agg: &Aggregate) -> String {
    let mut out = String::new();
    let missing: usize = agg.not_done.values().sum();
    if missing > 0 {
        let states: Vec<String> = agg
            .not_done
            .iter()
            .map(|(s, n)| format!("{n} {s}"))
            .collect();
        out.push_str(&format!(
            "note: {missing} of {} jobs are not done ({}) and are left out (`sweep status` says why)\n",
            agg.summary.jobs_total,
            states.join(", ")
        ));
    }
    for e in &agg.summary.ensembles {
        // Run lengths only say something when the adaptive rule could shorten them.
        let adaptive = agg
            .records
            .iter()
            .any(|(j, r)| j.ensemble() == e.label && r.stop.adaptive);
        out.push_str(&format!("\n{}\n", e.label));
        out.push_str(&format!(
            "{:>8}  {:>12}  {:>10}  {:>5}  {:>10}  {:>10}  {:>9}",
            "u*", "q_mean", "q_sem", "seeds", "transient", "pdf peak v", "pdf out %"
        ));
        if adaptive {
            out.push_str(&format!("  {:>8}  {:>9}", "t_stop", "converged"));
        }
        out.push_str(&format!("  {:>12}", "steady"));
        out.push('\n');
        let bins = e.pdf_edges.len().saturating_sub(1);
        for i in 0..e.u_star.len() {
            let peak = pdf_peak(&e.pdf_edges, &e.pdf[i * bins..(i + 1) * bins]);
            out.push_str(&format!(
                "{:>8}  {:>12.5e}  {:>10.3e}  {:>5}  {:>10.2}  {:>10.2}  {:>9.2}",
                e.u_star[i],
                e.q_mean[i],
                e.q_sem[i],
                e.n_seeds[i],
                e.transient_mean[i],
                peak,
                100.0 * e.pdf_outside[i]
            ));
            if adaptive {
                let runs = agg.records.iter().filter(|(j, _)| {
                    j.ensemble() == e.label && j.u_star.to_bits() == e.u_star[i].to_bits()
                });
                out.push_str(&format!(
                    "  {:>8.1}  {:>9}",
                    e.t_stop_mean[i],
                    format!("{}/{}", e.n_converged[i], runs.count())
                ));
            }
            let ei = agg
                .summary
                .ensembles
                .iter()
                .position(|x| x.label == e.label)
                .unwrap_or(0);
            out.push_str(&format!(
                "  {:>12}",
                stationarity::cell(agg.summary.stationarity.as_ref(), ei, i, e.n_runs[i])
            ));
            out.push('\n');
        }
        if let Some(st) = &agg.summary.stationarity {
            out.push_str(&stationarity::legend(st));
        }
        out.push_str(&pdf_range_warning(e));
        out.push_str(&regimes_lines(e));
        out.push_str(&burst_line(&agg.summary, e));
        out.push_str(&threshold_line(&agg.summary, e));
        out.push_str("fits (weighted by q_sem):\n");
        for a in agg.fits.iter().filter(|a| a.ensemble == e.label) {
            out.push_str(&fit_line(a));
            out.push_str(&fit_drift_line(agg, e, a));
        }
    }
    if agg.summary.ensembles.len() > 1 {
        out.push_str(&headline_lines(&agg.summary.headline));
    }
    out
}

/// One line on a branch ensemble's threshold (empty for any other ensemble): the mean
/// crossing over seeds with its error, the grid's half step, and the censored seeds.
fn threshold_line(sm: &Summary, e: &EnsembleTable) -> String {
    let Some(t) = sm.thresholds.iter().find(|t| t.ensemble == e.label) else {
        return String::new();
    };
    let what = match Branch::of_label(&e.label) {
        Some(Branch::Down) => "transport stops (down branch reaches q <= q_floor)",
        _ => "transport starts (up branch leaves q <= q_floor)",
    };
    format!(
        "threshold, {what}: u* = {:.4} +- {:.4} over {} seeds (grid half step {:.4}); \
         censored: {} across at the first point, {} never\n",
        t.u_star, t.u_star_err, t.crossed, t.half_step, t.censored_start, t.censored_end
    )
}

/// One line on the ensemble's bursts (empty without any): how many, in how many jobs,
/// the rule, and at each u* that has some the mean rate per t0 and the mean burst flux
/// (l0²/t0, [`bursts`]' module docs).
fn burst_line(sm: &Summary, e: &EnsembleTable) -> String {
    let Some(b) = &sm.bursts else {
        return String::new();
    };
    let mine: Vec<usize> = (0..sm.jobs.ensemble.len())
        .filter(|&k| sm.jobs.ensemble[k] == e.label)
        .collect();
    let count: u64 = mine.iter().map(|&k| b.jobs.count[k]).sum();
    if count == 0 {
        return String::new();
    }
    let with = mine.iter().filter(|&&k| b.jobs.count[k] > 0).count();
    let flagged = mine
        .iter()
        .filter(|&&k| b.jobs.intermittent[k] == 0)
        .count();
    let p = sm
        .ensembles
        .iter()
        .position(|x| x.label == e.label)
        .map(|i| &b.ensembles[i]);
    let rates: Vec<String> = p.map_or(Vec::new(), |p| {
        (0..e.u_star.len())
            .filter(|&i| p.count[i] > 0)
            .map(|i| {
                // The pooled count and time: for rare bursts the honest error is √count.
                let pooled = p
                    .time
                    .get(i)
                    .map_or(String::new(), |t| format!(" ({} in {t:.0} t0)", p.count[i]));
                let flux = p.burst_flux_mean.get(i).map_or(String::new(), |&m| {
                    format!(", flux {}", crate::quote::pm(m, p.burst_flux_sem[i]))
                });
                format!(
                    "{}: {}{pooled}{flux}",
                    e.u_star[i],
                    crate::quote::pm(p.rate_mean[i], p.rate_sem[i])
                )
            })
            .collect()
    });
    let left_out = if flagged > 0 {
        format!(", {flagged} not intermittent and left out")
    } else {
        String::new()
    };
    format!(
        "bursts ({}): {count} in {with} of {} jobs{left_out}; rate per t0 and burst flux (l0²/t0) at u* {}\n",
        bursts::rule_text(b),
        mine.len(),
        rates.join(", ")
    )
}

/// The headline figures of every ensemble, a line each (`headline` of summary.h5).
fn headline_lines(rows: &[store::HeadlineRow]) -> String {
    use crate::store::headline_col as col;
    let pm = |v: &[f64; 22], k: usize| crate::quote::pm(v[k], v[k + 1]);
    let mut out = String::from(
        "\nheadline (resting–moving grid u*; u_t, b shifted quadratic; u_t, n power law; q at the reference u*; ratio; hop onset by flux, by number):\n",
    );
    for r in rows {
        let v = &r.values;
        out.push_str(&format!(
            "{}\n  {}–{} | u_t {} b {} | u_t {} n {} | q({}) = {}, q({}) = {}, ratio {} | {} {}\n",
            r.ensemble,
            v[col::LAST_RESTING],
            v[col::FIRST_MOVING],
            pm(v, col::U_T_SHIFTED),
            pm(v, col::B_SHIFTED),
            pm(v, col::U_T_POWER),
            pm(v, col::N_POWER),
            v[col::Q_LOW],
            pm(v, col::Q_LOW + 1),
            v[col::Q_HIGH],
            pm(v, col::Q_HIGH + 1),
            pm(v, col::Q_RATIO),
            pm(v, col::HOP_ONSET),
            pm(v, col::HOP_ONSET_BY_NUMBER),
        ));
    }
    out
}

/// Share of the samples outside the PDF range above which the table warns (1 %).
pub const PDF_OUTSIDE_WARN: f64 = 0.01;

/// A line naming the u* whose PDFs miss more than [`PDF_OUTSIDE_WARN`] of the samples
/// (empty if none do).
pub fn pdf_range_warning(e: &EnsembleTable) -> String {
    let cut: Vec<String> = e
        .u_star
        .iter()
        .zip(&e.pdf_outside)
        .filter(|(_, &f)| f > PDF_OUTSIDE_WARN)
        .map(|(u, f)| format!("{u} ({:.1} %)", 100.0 * f))
        .collect();
    if cut.is_empty() {
        return String::new();
    }
    let (lo, hi) = (e.pdf_edges[0], e.pdf_edges[e.pdf_edges.len() - 1]);
    format!(
        "warning: the PDF range [{lo}, {hi}] l0/t0 misses more than 1 % of the samples at u* = {}: widen observe.pdf (v_min, v_max) to see them\n",
        cut.join(", ")
    )
}

/// The flux splits per u* (the lead criterion's first), each split's saltation share by
/// flux and by number, and the four u* each split defines.
fn regimes_lines(e: &EnsembleTable) -> String {
    let r = &e.regimes;
    let splits = regimes::splits(r, e.u_star.len());
    let Some((_, lead)) = splits.first() else {
        return String::new();
    };
    let mut out = format!(
        "regime split: {} (observe.regimes.criterion); saltation share by flux (q) and by number of moving grains (n):\n",
        if r.lead_criterion.is_empty() { "hop" } else { &r.lead_criterion }
    );
    out.push_str(&format!(
        "{:>8}  {:>12}  {:>12}",
        "u*", "q_creep", "q_saltation"
    ));
    for (name, _) in &splits {
        let short = name.split(':').next().unwrap_or(name);
        out.push_str(&format!(
            "  {:>10}  {:>10}",
            format!("{short:.6} q"),
            format!("{short:.6} n")
        ));
    }
    out.push_str(&format!("  {:>11}  {:>9}\n", "segregation", "top hits"));
    for i in 0..e.u_star.len() {
        out.push_str(&format!(
            "{:>8}  {:>12.4e}  {:>12.4e}",
            e.u_star[i], lead.q_creep_mean[i], lead.q_saltation_mean[i]
        ));
        for (_, t) in &splits {
            let n = t.share_mean.get(i).copied().unwrap_or(f64::NAN);
            out.push_str(&format!("  {:>10.3}  {:>10.3}", t.saltation_fraction[i], n));
        }
        out.push_str(&format!(
            "  {:>11.3}  {:>9.3}\n",
            r.segregation_mean[i], r.top_hits_mean[i]
        ));
    }
    for (name, t) in &splits {
        let at = |u: f64, err: f64, share: &[f64], level: f64| {
            if u.is_finite() {
                format!("u* = {u:.4} ± {err:.2}")
            } else {
                regimes::missing_crossing(&e.u_star, share, level)
            }
        };
        let (half, all) = (
            regimes::ONSET_BY_NUMBER_SHARE,
            regimes::ALL_SALTATING_FRACTION,
        );
        let f = &t.saltation_fraction;
        out.push_str(&format!(
            "{name}: by flux, onset {} and 90 % {}; by number, half {} and 90 % {}\n",
            at(
                t.saltation_onset_u_star,
                t.saltation_onset_u_star_err,
                f,
                0.5
            ),
            at(t.all_saltating_u_star, t.all_saltating_u_star_err, f, all),
            at(
                t.onset_by_number_u_star,
                t.onset_by_number_u_star_err,
                &t.share_mean,
                half
            ),
            at(
                t.all_by_number_u_star,
                t.all_by_number_u_star_err,
                &t.share_mean,
                all
            ),
        ));
    }
    out
}

fn pdf_peak(edges: &[f64], pdf: &[f64]) -> f64 {
    let best = pdf
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i);
    match best {
        Some(i) if pdf[i] > 0.0 => 0.5 * (edges[i] + edges[i + 1]),
        _ => f64::NAN,
    }
}

/// Under a fit, how many of its points are drifting (empty when none is).
fn fit_drift_line(agg: &Aggregate, e: &EnsembleTable, a: &FitAttempt) -> String {
    let (Some(st), Ok(_)) = (&agg.summary.stationarity, &a.result) else {
        return String::new();
    };
    let Some(ei) = agg
        .summary
        .ensembles
        .iter()
        .position(|x| x.label == e.label)
    else {
        return String::new();
    };
    let u: Vec<f64> = (0..e.u_star.len())
        .filter(|&i| e.q_mean[i].is_finite() && e.q_sem[i].is_finite())
        .filter(|&i| a.range.contains(e.u_star[i]))
        .map(|i| e.u_star[i])
        .collect();
    let n = stationarity::drifting_in(st, e, ei, &u);
    if n == 0 {
        return String::new();
    }
    format!(
        "      {n} of its {} points drifting (kept in the fit; their q_sat is the mean over a bed still changing)\n",
        u.len()
    )
}

fn fit_line(a: &FitAttempt) -> String {
    let name = a.law.name();
    match &a.result {
        Ok(f) => {
            let params: Vec<String> = a
                .law
                .param_names()
                .iter()
                .zip(f.values.iter().zip(&f.stderr))
                .map(|(p, (v, s))| format!("{p} = {v:.4} ± {s:.2e}"))
                .collect();
            let mut line = format!(
                "  {name:18} {}: {}; chi2_red = {:.3}; fitted {} (u* in [{}, {}], {} points)\n",
                a.law.formula(),
                params.join(", "),
                f.chi2_red,
                range_text(a.range.lo(), a.range.hi()),
                f.u_star_min,
                f.u_star_max,
                f.n_points
            );
            if !f.flags.is_empty() {
                line.push_str(&format!(
                    "  {:18} FLAGGED, not a result: {}\n",
                    "",
                    f.flags.join("; ")
                ));
            }
            line
        }
        Err(e) => format!(
            "  {name:18} not fitted ({}): {e}\n",
            range_text(a.range.lo(), a.range.hi())
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_marks_a_fit_that_is_no_result_and_says_why() {
        // The quick sweep's grid, at rest at u* = 1: the cubic passes through the four
        // moving points, the power law reaches below still fluid.
        let u = [1.0, 2.0, 4.0, 8.0, 16.0];
        let truth = [0.05, 1.2, 1.0, 2.0];
        let q: Vec<f64> = u.iter().map(|&u| Law::Cubic.eval(&truth, u)).collect();
        let s: Vec<f64> = q.iter().map(|q| 0.05 * q + 1e-3).collect();
        let attempt = |law: Law, q: &[f64], s: &[f64]| FitAttempt {
            ensemble: "log".into(),
            law,
            range: FitRange::default(),
            result: fit_guarded(law, &u, q, s),
        };
        let cubic = fit_line(&attempt(Law::Cubic, &q, &s));
        let lines: Vec<&str> = cubic.lines().collect();
        assert_eq!(lines.len(), 2, "{cubic}");
        assert!(lines[0].trim_start().starts_with("cubic"), "{cubic}");
        assert!(
            lines[1].contains("FLAGGED, not a result: 4 points above u_t for 4 parameters"),
            "{cubic}"
        );
        let quadratic = fit_line(&attempt(Law::Quadratic, &q, &s));
        assert!(!quadratic.contains("FLAGGED"), "{quadratic}");
        // And the record keeps the reason, an empty one for a result.
        let rec = fit_record(&attempt(Law::Cubic, &q, &s)).unwrap();
        assert!(rec.flagged() && rec.flag.unwrap().starts_with("4 points above u_t"));
        let rec = fit_record(&attempt(Law::Quadratic, &q, &s)).unwrap();
        assert_eq!(rec.flag.as_deref(), Some(""));
    }
}
