//! Which points of an ensemble each law is fitted over, the fit itself guarded against a
//! panicking fitter, and the record summary.h5 keeps of it. The least-squares fitting is
//! [`crate::analyze::fit`].

use super::FitAttempt;
use crate::analyze::fit::{self, FitResult};
use crate::define::{Expanded, FitRange, SweepJob};
use crate::laws::Law;
use crate::store::{EnsembleTable, FitRecord, JobRecord};

/// Every law on every ensemble, each over the u* range the definition gives it for the
/// ensemble's profile (the whole grid by default); an opt-in law ([`Law::opt_in`]) only
/// where the definition's `fits` names it.
pub(super) fn fit_all(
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
        for law in Law::ALL
            .into_iter()
            .filter(|&l| expanded.fits_law(profile, l))
        {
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
pub(super) fn fit_guarded(law: Law, u: &[f64], q: &[f64], s: &[f64]) -> Result<FitResult, String> {
    std::panic::catch_unwind(|| fit::fit(law, u, q, s))
        .map_err(|_| "the fitter panicked".to_string())?
        .map_err(|e| e.to_string())
}

pub(super) fn fit_record(a: &FitAttempt) -> Option<FitRecord> {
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
