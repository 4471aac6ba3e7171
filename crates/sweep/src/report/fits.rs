//! The Fitted laws section: per ensemble, every fitted law with its parameters, χ², range
//! and points; a fit that is no result greyed with the reason.

use super::html::{self, esc, num, pm, Cell};
use super::Page;
use crate::analyze::aggregate::range_text;
use crate::laws::Law;
use crate::store::FitRecord;
use std::fmt::Write;

impl Page<'_> {
    pub(super) fn fits(&self, b: &mut String) {
        b.push_str("<h2 id=\"fits\">Fitted laws</h2>\n<p class=\"note\">Weighted least squares on the ensemble means (weights 1/sem²); errors are the unscaled standard errors, and χ²<sub>red</sub> says whether the law and those errors are believable (docs/fits-and-plots.md). <em>Range</em> is what the definition's <code>fits</code> asked for; <em>points</em> the u* that entered. A law whose parameters leave its physical domain, or with no more points above u_t than parameters, is no result: greyed, with the reason in the last column, not drawn in the figures and left out of the headline (docs/fits-and-plots.md, <em>Flagged fits</em>).</p>\n");
        for e in &self.summary.ensembles {
            let _ = writeln!(b, "<h3>{}</h3>", esc(&e.label));
            let mine: Vec<&FitRecord> = Law::ALL
                .iter()
                .filter_map(|l| {
                    self.summary
                        .fits
                        .iter()
                        .find(|f| f.ensemble == e.label && f.law == l.name())
                })
                .collect();
            let rows: Vec<Vec<Cell>> = mine.iter().map(|f| fit_row(f)).collect();
            if !rows.is_empty() {
                b.push_str(&html::table(
                    "fits",
                    &[
                        "law",
                        "formula",
                        "parameters",
                        "χ²_red",
                        "dof",
                        "range",
                        "points",
                        "no result because",
                    ],
                    &rows,
                ));
            }
            if mine.iter().any(|f| f.flag.is_none()) {
                b.push_str("<p class=\"note\">Not checked against the laws' domains: this summary predates the check (<code>sweep upgrade DIR</code> adds it).</p>\n");
            }
            // A law no ensemble has was not in the code that aggregated this summary (a
            // summary committed before the law existed); only the others failed to fit.
            let absent: Vec<&str> = Law::ALL
                .iter()
                .map(|l| l.name())
                .filter(|n| self.summary.fits.iter().any(|f| f.law == *n))
                .filter(|n| !mine.iter().any(|f| f.law == *n))
                .collect();
            if !absent.is_empty() {
                let _ = writeln!(
                    b,
                    "<p class=\"note\">Not fitted: {} (<code>sweep aggregate</code> prints why).</p>",
                    esc(&absent.join(", "))
                );
            }
        }
    }
}

fn fit_row(f: &FitRecord) -> Vec<Cell> {
    let params = f
        .params
        .iter()
        .zip(f.values.iter().zip(&f.stderr))
        .map(|(p, (v, e))| format!("{} = {}", esc(p), esc(&pm(*v, *e))))
        .collect::<Vec<_>>()
        .join("<br>");
    let mut row = vec![
        Cell::text(&f.law),
        Cell::code(&f.formula),
        Cell {
            html: params,
            numeric: true,
        },
        Cell::number(&num(f.chi2_red)),
        Cell::number(&f.dof.to_string()),
        Cell::text(&range_text(f.requested_u_star_min, f.requested_u_star_max)),
        Cell::number(&format!(
            "{} (u* {} … {})",
            f.n_points,
            num(f.u_star_min),
            num(f.u_star_max)
        )),
        Cell::text(f.flag.as_deref().unwrap_or("not checked")),
    ];
    // A fit that is no result is shown, greyed, so that a reader sees what was tried.
    if f.flagged() {
        for c in &mut row {
            c.html = format!("<span class=\"flagged\">{}</span>", c.html);
        }
    }
    row
}
