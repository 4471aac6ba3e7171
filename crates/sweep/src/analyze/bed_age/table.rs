//! The lines `sweep aggregate` prints on an ensemble's windows of bed age: per u*, a line
//! per window (to the digits `scripts/bed-age.py` prints, so the two can be held side by
//! side) and a line per decay form, then the preferred form. Computes nothing.

use crate::decay::DecayForm;
use crate::quote::pm;
use crate::store::{BedAgeFit, BedAgeTables, BedAgeWindow};

/// The lines of ensemble `label` (empty: no windows of bed age for it).
pub fn lines(tables: Option<&BedAgeTables>, label: &str) -> String {
    let Some(t) = tables else {
        return String::new();
    };
    let windows: Vec<&BedAgeWindow> = t.windows.iter().filter(|w| w.ensemble == label).collect();
    if windows.is_empty() {
        return String::new();
    }
    let mut out = format!(
        "bed age (fresh runs; mean ± standard error over the seeds of each seed's mean in the window; a seed moves where that q > {}):\n",
        t.moving_q
    );
    let mut u_stars: Vec<f64> = windows.iter().map(|w| w.u_star).collect();
    u_stars.dedup();
    for u in u_stars {
        let at = |w: &&BedAgeWindow| w.u_star.to_bits() == u.to_bits();
        out.push_str(&format!("  u* = {u}\n"));
        let mine: Vec<&BedAgeWindow> = windows.iter().copied().filter(at).collect();
        for w in &mine {
            out.push_str(&window_line(w));
        }
        let fits: Vec<&BedAgeFit> = t
            .fits
            .iter()
            .filter(|f| f.ensemble == label && f.u_star.to_bits() == u.to_bits())
            .collect();
        for f in &fits {
            out.push_str(&format!("    {}\n", fit_text(f)));
        }
        out.push_str(&verdict(&mine, &fits));
    }
    out
}

fn window_line(w: &BedAgeWindow) -> String {
    format!(
        "    ({}, {}] t0: {}/{} moving, q = {:.3} ± {:.3}, segregation {:.3} ± {:.3}, phi {:.4} ± {:.4}\n",
        w.age_lo,
        w.age_hi,
        w.n_moving,
        w.n_seeds,
        w.q_mean,
        w.q_sem,
        w.segregation_mean,
        w.segregation_sem,
        w.phi_mean,
        w.phi_sem
    )
}

/// `form formula: p = v ± e, …; chi2 = c for d dof`, or the form and why it was not
/// fitted. Shared by the report.
pub fn fit_text(f: &BedAgeFit) -> String {
    let formula = DecayForm::from_name(&f.form).map_or("", |d| d.formula());
    if !f.fitted() {
        return format!("{} {formula}: not fitted ({})", f.form, f.note);
    }
    let note = if f.note.is_empty() {
        String::new()
    } else {
        format!(" ({})", f.note)
    };
    format!(
        "{} {formula}: {}; chi2 = {:.2} for {} dof{note}",
        f.form,
        params_text(f),
        f.chi2,
        f.dof
    )
}

/// `name = value ± error, …` in the form's parameter order.
pub fn params_text(f: &BedAgeFit) -> String {
    let names = DecayForm::from_name(&f.form).map_or(&[][..], |d| d.param_names());
    names
        .iter()
        .zip(f.values.iter().zip(&f.stderr))
        .map(|(n, (v, e))| format!("{n} = {}", pm(*v, *e)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The preferred form, and whether the bed has stopped by the last window.
fn verdict(windows: &[&BedAgeWindow], fits: &[&BedAgeFit]) -> String {
    let mut parts = Vec::new();
    if let Some(f) = fits.iter().find(|f| f.preferred) {
        parts.push(format!("preferred: {} (lowest chi2/dof)", f.form));
    }
    if let Some(note) = stopped(windows) {
        parts.push(note);
    }
    if parts.is_empty() {
        return String::new();
    }
    format!("    {}\n", parts.join("; "))
}

/// A note where no seed moves in the last window but some moved before: the ensemble's
/// mean is then that of beds stopping one by one, which no decay form of one bed
/// describes. Shared by the report.
pub fn stopped(windows: &[&BedAgeWindow]) -> Option<String> {
    let last = windows.last()?;
    let moved = windows.iter().any(|w| w.n_moving > 0);
    (moved && last.n_moving == 0 && last.n_seeds > 0).then(|| {
        format!(
            "no seed moves over ({}, {}]: the beds stop one by one, and the fits describe their mean, not one bed's decay",
            last.age_lo, last.age_hi
        )
    })
}
