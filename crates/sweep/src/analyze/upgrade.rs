//! `sweep upgrade DIR`: brings `DIR/summary.h5`, aggregated by an earlier `sweep`, to what
//! aggregation writes now, from what the summary itself stores. No job file is read: the
//! committed `results/NAME/` have none, so they cannot be aggregated again.
//!
//! Owns which stored numbers each new field is rederived from; the statistics themselves
//! are the modules that define them ([`fit::flags`], [`headline::rows`],
//! [`bursts::detect`], [`bursts::flux_over_seeds`]), so an upgraded field is the same
//! number a fresh aggregation gives wherever the stored data allow it.
//!
//! - **Fit flags** (`fits/<e>/<law>/flag`): from each stored fit's parameters and the u* of
//!   the points it used, which are the ensemble's points inside its requested range with a
//!   finite mean and error ([`aggregate::fit_points`]; checked against the stored
//!   `n_points`, `u_star_min`, `u_star_max`). The fits themselves are not redone.
//! - **Headline** (`headline`), where the summary has one: recomputed from the ensembles
//!   and the flagged fits, so a flagged fit drops out of it. (A summary that predates the
//!   headline gains none: its report keeps the sections it had.)
//! - **Burst flux** (`jobs/burst_flux`, `ensemble/<e>/burst_flux_*`), where the summary has
//!   burst tables but no burst flux: the summary keeps the whole q(t) of one job per u*
//!   (its first seed, `ensemble/<e>/flux_q_first`), so that job's bursts are found again
//!   by the stored rule and its burst flux computed, after checking that the rule
//!   reproduces the job's stored burst count, threshold and considered time. Every other
//!   job's burst flux stays NaN: the old share Σ_bursts q Δt / Σ q Δt does not give the
//!   bursts' Σ q Δt without the job's, which was not stored. Per u*, `burst_flux_n` says
//!   how many seeds the mean holds (at most one). The old `burst_flux_share*` columns are
//!   not carried over.
//!
//! - **Stress budget** (`ensemble/<e>/stress_budget_*`), where the summary has none: from
//!   the ensembles' stored τ_g and density profiles and the scenarios of `DIR/sweep.json`
//!   ([`stress_budget::all`], as aggregation computes it).
//!
//! - **Fingerprint**, where only the fingerprint rule changed since the sweep ran: its
//!   `sweep.json`'s definition, unedited, expands to the same jobs under another fingerprint
//!   ([`sweep_dir::refingerprint`]), and the summary has the fingerprint `sweep.json` had.
//!   Both files take the new one.
//!
//! - **Checksums**: the summary is rewritten, so it gains its `content_sha256`; so does
//!   `DIR/movies.h5`, read and written back unchanged. A file written before checksums
//!   cannot be verified, so its stamp vouches for what it holds now, not for its past.
//!
//! Upgrading an upgraded (or freshly aggregated) summary changes nothing.

use crate::analyze::{aggregate, bursts, fit, headline, stress_budget};
use crate::define::{BurstRule, FitRange};
use crate::laws::Law;
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::summary::BurstTables;
use crate::store::{self, EnsembleTable, FitRecord, Summary};
use anyhow::{bail, Context};

/// What an upgrade changed, for the command's report.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Upgraded {
    /// Fits checked, and of those flagged as no result.
    pub fits: (usize, usize),
    /// Jobs whose burst flux was rederived from their stored q(t) (0: the summary had it
    /// already, or has no burst tables).
    pub burst_jobs: usize,
    /// Movie clips rewritten with their file's checksum (0: no `movies.h5`).
    pub clips: usize,
    /// The fingerprint the summary and `sweep.json` had, where today's rule gives the
    /// unedited definition another one with the same jobs ([`sweep_dir::refingerprint`]).
    pub fingerprint: Option<String>,
    /// Ensembles given the fixed profile's stress budget (0: the summary had it, or no
    /// ensemble measured τ_g).
    pub budgets: usize,
}

/// Upgrades `DIR/summary.h5` in place (atomically) and says what changed.
pub fn run(dir: &SweepDir) -> anyhow::Result<Upgraded> {
    let path = dir.summary();
    let mut sm = store::read_summary(&path)?;
    let mut done = Upgraded::default();
    if let Some(new) = sweep_dir::refingerprint(dir, &sm.fingerprint)? {
        done.fingerprint = Some(std::mem::replace(&mut sm.fingerprint, new));
    }
    let mut upgraded = upgrade(&mut sm).with_context(|| format!("upgrading {}", path.display()))?;
    upgraded.fingerprint = done.fingerprint.take();
    let mut done = upgraded;
    if sm.stress_budget.is_empty() {
        let expanded = sweep_dir::load(dir)?;
        sm.stress_budget = stress_budget::all(&sm.ensembles, &expanded.jobs);
        done.budgets = sm.stress_budget.iter().flatten().count();
    }
    store::write_summary(&path, &sm).with_context(|| format!("writing {}", path.display()))?;
    let movies = dir.movies();
    if movies.exists() {
        let clips = store::movies::read_movies(&movies)?;
        store::movies::write_movies(&movies, &clips)
            .with_context(|| format!("writing {}", movies.display()))?;
        done.clips = clips.len();
    }
    Ok(done)
}

/// Upgrades a summary read whole (module docs).
pub fn upgrade(sm: &mut Summary) -> anyhow::Result<Upgraded> {
    let mut done = Upgraded::default();
    for f in &mut sm.fits {
        let e = sm
            .ensembles
            .iter()
            .find(|e| e.label == f.ensemble)
            .with_context(|| format!("fit {} of {}: no such ensemble", f.law, f.ensemble))?;
        let flags = fit_flags(f, e)?;
        done.fits.0 += 1;
        done.fits.1 += usize::from(!flags.is_empty());
        f.flag = Some(flags.join("; "));
    }
    if !sm.headline.is_empty() {
        sm.headline = headline::rows(&sm.ensembles, &sm.fits);
    }
    if let Some(b) = sm.bursts.as_mut() {
        if b.jobs.burst_flux.is_empty() {
            done.burst_jobs = burst_flux(b, &sm.jobs, &sm.ensembles)?;
        }
    }
    Ok(done)
}

/// The u* of the points a stored fit used: those of its ensemble in the range its
/// definition asked for (infinite ends: none asked).
pub fn fit_u_stars(f: &FitRecord, e: &EnsembleTable) -> Vec<f64> {
    let asked = |v: f64| v.is_finite().then_some(v);
    let range = FitRange {
        u_star_min: asked(f.requested_u_star_min),
        u_star_max: asked(f.requested_u_star_max),
    };
    aggregate::fit_points(e, &range)
        .into_iter()
        .map(|i| e.u_star[i])
        .collect()
}

/// The flags of a stored fit, from the points it used.
fn fit_flags(f: &FitRecord, e: &EnsembleTable) -> anyhow::Result<Vec<String>> {
    let Some(law) = Law::ALL.into_iter().find(|l| l.name() == f.law) else {
        bail!("fit {} of {}: no such law", f.law, f.ensemble);
    };
    if f.values.len() != law.param_names().len() {
        bail!(
            "fit {} of {}: {} values for the law's {} parameters",
            f.law,
            f.ensemble,
            f.values.len(),
            law.param_names().len()
        );
    }
    let u = fit_u_stars(f, e);
    let (lo, hi) = (u.first().copied(), u.last().copied());
    if u.len() as u64 != f.n_points || lo != Some(f.u_star_min) || hi != Some(f.u_star_max) {
        bail!(
            "fit {} of {}: the ensemble's points in {} are {} from {lo:?} to {hi:?}, the fit stored {} from {} to {}",
            f.law,
            f.ensemble,
            aggregate::range_text(f.requested_u_star_min, f.requested_u_star_max),
            u.len(),
            f.n_points,
            f.u_star_min,
            f.u_star_max
        );
    }
    Ok(fit::flags(law, &f.values, &u))
}

/// Fills the burst flux of every job whose q(t) the summary keeps (NaN for the others)
/// and its per-u* statistics; returns how many jobs got one.
fn burst_flux(
    b: &mut BurstTables,
    jobs: &store::SummaryJobs,
    ensembles: &[EnsembleTable],
) -> anyhow::Result<usize> {
    let rule = BurstRule {
        k: b.k,
        q_floor: b.q_floor,
        settle: b.settle,
        merge_gap: b.merge_gap,
    };
    let mut flux = vec![f64::NAN; jobs.job_id.len()];
    let mut found = 0;
    for e in ensembles {
        for (i, u) in e.u_star.iter().enumerate() {
            let Some(k) = (0..jobs.job_id.len()).find(|&k| {
                jobs.ensemble[k] == e.label
                    && jobs.u_star[k].to_bits() == u.to_bits()
                    && jobs.seed_index[k] == e.flux.first_seed[i]
            }) else {
                bail!("{} u* = {u}: no job of its first seed", e.label);
            };
            let (t, q, _) = e.flux.row(i);
            if t.len() < 2 {
                continue;
            }
            let found_now = bursts::detect(t, q, t[1] - t[0], &rule);
            check_reproduced(b, k, &found_now, &jobs.job_id[k])?;
            flux[k] = found_now.burst_flux();
            found += 1;
        }
    }
    for (e, p) in ensembles.iter().zip(b.ensembles.iter_mut()) {
        let points: Vec<_> = e
            .u_star
            .iter()
            .map(|u| {
                bursts::flux_over_seeds((0..jobs.job_id.len()).filter_map(|k| {
                    (jobs.ensemble[k] == e.label
                        && jobs.u_star[k].to_bits() == u.to_bits()
                        && b.jobs.intermittent[k] == 1)
                        .then_some(flux[k])
                }))
            })
            .collect();
        p.burst_flux_mean = points.iter().map(|m| m.mean).collect();
        p.burst_flux_sem = points.iter().map(|m| m.sem).collect();
        p.burst_flux_n = points.iter().map(|m| m.n as u64).collect();
    }
    b.jobs.burst_flux = flux;
    Ok(found)
}

/// The rule, rerun on a job's stored q(t), must find what aggregation stored for it.
fn check_reproduced(
    b: &BurstTables,
    k: usize,
    now: &bursts::JobBursts,
    id: &str,
) -> anyhow::Result<()> {
    let j = &b.jobs;
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    let time_ok = j.time.get(k).is_none_or(|&t| same(t, now.time));
    if j.count[k] != now.bursts.len() as u64 || !same(j.threshold[k], now.threshold) || !time_ok {
        bail!(
            "job {id}: its stored q(t) gives {} bursts above {} over {} t0 where the summary stored {} above {}; not upgraded",
            now.bursts.len(),
            now.threshold,
            now.time,
            j.count[k],
            j.threshold[k]
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::summary::{BurstJobs, BurstPoints};

    /// The schema's test summary with one ensemble at two u*, one job each (their first
    /// seeds), the first resting with a burst in its stored q(t), and burst tables as an
    /// aggregation before the burst flux wrote them.
    fn older() -> Summary {
        let mut sm = store::schema_tests::summary();
        let e = &mut sm.ensembles[0];
        // q(t) at Δt = 0.5 over 30 t0: 0 but a burst of 2 l0²/t0 for 1 t0 at t = 10.
        let t: Vec<f64> = (0..61).map(|i| i as f64 * 0.5).collect();
        let q: Vec<f64> = t
            .iter()
            .map(|&t| if t > 10.0 && t <= 11.0 { 2.0 } else { 0.0 })
            .collect();
        e.flux.cols = 61;
        e.flux.first_seed = vec![0, 0];
        e.flux.t = [t.clone(), t].concat();
        e.flux.q_first = [q.clone(), vec![1.0; 61]].concat();
        e.flux.n_first = vec![61, 61];
        e.flux.q_mean = e.flux.q_first.clone();
        e.flux.n_mean = vec![61, 61];
        sm.jobs.seed_index = vec![0, 0];
        sm.jobs.ensemble = vec![e.label.clone(); 2];
        sm.jobs.u_star = e.u_star.clone();
        sm.fits.clear();
        sm.bursts = Some(BurstTables {
            k: 5.0,
            q_floor: 0.02,
            settle: 5.0,
            merge_gap: 1.0,
            waiting_edges: bursts::waiting_edges(),
            jobs: BurstJobs {
                threshold: vec![0.02, 1.0],
                noise_median: vec![0.0, 1.0],
                noise_sd: vec![0.0, 0.0],
                count: vec![1, 0],
                rate: vec![1.0 / 25.0, 0.0],
                time: vec![25.0, 25.0],
                mean_duration: vec![1.0, f64::NAN],
                burst_flux: Vec::new(),
                time_fraction: vec![0.04, 0.0],
                intermittent: vec![1, 0],
                censored: vec![0, 0],
            },
            ensembles: vec![BurstPoints {
                n_intermittent: vec![1, 0],
                count: vec![1, 0],
                time: vec![25.0, 0.0],
                rate_mean: vec![0.04, f64::NAN],
                rate_sem: vec![f64::NAN; 2],
                duration_mean: vec![1.0, f64::NAN],
                waiting_hist: vec![0.0; 48],
                ..BurstPoints::default()
            }],
        });
        sm
    }

    #[test]
    fn an_older_summary_gains_the_burst_flux_of_the_jobs_whose_q_it_keeps() {
        let mut sm = older();
        let done = upgrade(&mut sm).unwrap();
        assert_eq!(done.burst_jobs, 2);
        let b = sm.bursts.as_ref().unwrap();
        // 2 l0²/t0 for 1 t0 over 25 t0 considered; the moving bed's q sits at its median.
        assert_eq!(b.jobs.burst_flux, [2.0 / 25.0, 0.0]);
        let p = &b.ensembles[0];
        assert_eq!(p.burst_flux_n, [1, 0], "only intermittent seeds enter");
        assert_eq!(p.burst_flux_mean[0], 2.0 / 25.0);
        assert!(p.burst_flux_mean[1].is_nan() && p.burst_flux_sem[0].is_nan());
        // Again: nothing changes.
        let once = format!("{sm:?}");
        upgrade(&mut sm).unwrap();
        assert_eq!(format!("{sm:?}"), once);
    }

    #[test]
    fn a_rule_that_does_not_reproduce_the_stored_bursts_upgrades_nothing() {
        let mut sm = older();
        sm.bursts.as_mut().unwrap().jobs.count[0] = 2;
        let e = upgrade(&mut sm).unwrap_err().to_string();
        assert!(
            e.contains("gives 1 bursts above 0.02 over 25 t0 where the summary stored 2"),
            "{e}"
        );
    }

    #[test]
    fn stored_fits_are_flagged_from_their_parameters_and_points_and_leave_the_headline() {
        let mut sm = older();
        let e = &mut sm.ensembles[0];
        e.u_star = vec![1.0, 2.0];
        e.q_mean = vec![0.0, 1.0];
        e.q_sem = vec![0.01, 0.1];
        sm.jobs.u_star = e.u_star.clone();
        let label = e.label.clone();
        let fit = |law: Law, values: Vec<f64>| FitRecord {
            ensemble: label.clone(),
            law: law.name().into(),
            formula: law.formula().into(),
            params: law.param_names().iter().map(|p| p.to_string()).collect(),
            stderr: values.iter().map(|v| v.abs() / 10.0).collect(),
            values,
            chi2_red: 0.5,
            dof: 1,
            n_points: 2,
            u_star_min: 1.0,
            u_star_max: 2.0,
            requested_u_star_min: f64::NEG_INFINITY,
            requested_u_star_max: f64::INFINITY,
            flag: None,
        };
        sm.fits = vec![
            fit(Law::Bagnold, vec![0.125]),
            fit(Law::Power, vec![1.0, -0.1, 2.0]),
        ];
        let done = upgrade(&mut sm).unwrap();
        assert_eq!(done.fits, (2, 1));
        assert_eq!(sm.fits[0].flag.as_deref(), Some(""));
        // Its threshold below 0, and three parameters through the two points.
        assert_eq!(
            sm.fits[1].flag.as_deref(),
            Some("u_t = -0.1 < 0; 2 points above u_t for 3 parameters (dof -1 <= 0: the law passes through them)")
        );
        assert!(sm.headline[0].values[store::headline_col::U_T_POWER].is_nan());
        // A fit whose stored points the ensemble does not hold is refused, not guessed.
        sm.fits[0].n_points = 3;
        let err = upgrade(&mut sm).unwrap_err().to_string();
        assert!(err.contains("the fit stored 3 from 1 to 2"), "{err}");
    }
}
