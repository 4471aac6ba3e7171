//! The Bed age section, only where the summary has windows of bed age (the definition's
//! `bed_age`): per ensemble the figure, the windows (age, q, seeds moving, segregation,
//! φ) and the decay forms fitted to each u*'s window means, the preferred one marked.

use super::html::{self, esc, num, pm, Cell};
use super::{figure, Page};
use crate::analyze::bed_age::table::{params_text, stopped};
use crate::decay::DecayForm;
use crate::figures::{self, bed_age::PREFIX};
use crate::store::{BedAgeFit, BedAgeTables, BedAgeWindow};
use std::fmt::Write;

impl Page<'_> {
    /// The section (nothing where the summary has no windows of bed age).
    pub(super) fn bed_age(&self, b: &mut String) {
        let Some(t) = &self.summary.bed_age else {
            return;
        };
        let _ = writeln!(
            b,
            "<h2 id=\"bed-age\">Bed age</h2>\n<p class=\"note\">A fresh run's time is its bed's age. Per window (a, b] of it: the mean ± standard error over the seeds of each seed's mean over its samples a &lt; t ≤ b of q (<code>flux/q</code>), of the segregation index and of the packing fraction φ = grain area / (width × bed surface), a bulk proxy that counts the moving grains too; a seed moves in a window where its mean q exceeds {} l0²/t0. The decay forms are fitted to the window means of q at the windows' mean ages, weighted by 1/sem², their nonlinear parameter (T, p) scanned then refined; the errors are the unscaled standard errors of every parameter at the optimum, the windows taken as independent (which each seed's persistent state makes optimistic). The preferred form has the lowest χ²/dof (<code>bed_age</code> and <code>bed_age_fits</code> of <code>summary.h5</code>; docs/definitions.md, <em>Windows of bed age</em>).</p>",
            num(t.moving_q)
        );
        for e in &self.summary.ensembles {
            let windows: Vec<&BedAgeWindow> =
                t.windows.iter().filter(|w| w.ensemble == e.label).collect();
            if windows.is_empty() {
                continue;
            }
            let _ = writeln!(b, "<h3>{}</h3>", esc(&e.label));
            let stem = format!("{PREFIX}{}", figures::slug(&e.label));
            if let Some((_, svg)) = self.figures.iter().find(|(s, _)| *s == stem) {
                figure(b, &stem, svg);
            }
            b.push_str(&windows_table(&windows));
            b.push_str(&fits_table(t, &e.label));
            stop_notes(b, &windows);
        }
    }
}

fn windows_table(windows: &[&BedAgeWindow]) -> String {
    let rows: Vec<Vec<Cell>> = windows
        .iter()
        .map(|w| {
            vec![
                Cell::number(&num(w.u_star)),
                Cell::number(&format!("({}, {}]", num(w.age_lo), num(w.age_hi))),
                Cell::number(&num(w.age_mean)),
                Cell::number(&format!("{}/{}", w.n_moving, w.n_seeds)),
                Cell::number(&pm(w.q_mean, w.q_sem)),
                Cell::number(&pm(w.segregation_mean, w.segregation_sem)),
                Cell::number(&pm(w.phi_mean, w.phi_sem)),
            ]
        })
        .collect();
    html::table(
        "bed-age",
        &[
            "u*",
            "bed age (t0)",
            "mean age",
            "seeds moving",
            "q",
            "segregation",
            "φ",
        ],
        &rows,
    )
}

fn fits_table(t: &BedAgeTables, label: &str) -> String {
    let rows: Vec<Vec<Cell>> = t
        .fits
        .iter()
        .filter(|f| f.ensemble == label)
        .map(fit_row)
        .collect();
    html::table(
        "bed-age-fits",
        &[
            "u*",
            "form",
            "formula",
            "parameters",
            "χ²/dof",
            "preferred",
            "note",
        ],
        &rows,
    )
}

fn fit_row(f: &BedAgeFit) -> Vec<Cell> {
    let formula = DecayForm::from_name(&f.form).map_or("", |d| d.formula());
    let chi2 = if f.fitted() {
        format!("{:.2} / {}", f.chi2, f.dof)
    } else {
        "—".into()
    };
    vec![
        Cell::number(&num(f.u_star)),
        Cell::text(&f.form),
        Cell::code(formula),
        Cell::number(&params_text(f)),
        Cell::number(&chi2),
        Cell::text(if f.preferred { "preferred" } else { "" }),
        Cell::text(&f.note),
    ]
}

/// A note per u* whose beds stop by the last window.
fn stop_notes(b: &mut String, windows: &[&BedAgeWindow]) {
    let mut u_stars: Vec<f64> = windows.iter().map(|w| w.u_star).collect();
    u_stars.dedup();
    for u in u_stars {
        let mine: Vec<&BedAgeWindow> = windows
            .iter()
            .copied()
            .filter(|w| w.u_star.to_bits() == u.to_bits())
            .collect();
        if let Some(note) = stopped(&mine) {
            let _ = writeln!(b, "<p class=\"note\">u* = {}: {}.</p>", num(u), esc(&note));
        }
    }
}
