//! The Stress budget section: per ensemble and u*, how much of the fluid's driving stress
//! the fixed profile hands the grains above the bed surface, and the height below which it
//! hands out more than the fluid has (`analyze/stress_budget.rs` defines the numbers), with
//! the figure; or why there is none.

use super::html::{esc, num, pm, table, Cell};
use super::{figure, Page};
use crate::figures;
use std::fmt::Write;

impl Page<'_> {
    /// The budget tables and figure, or a note on why there are none.
    pub(super) fn stress_budget(&self, b: &mut String) {
        b.push_str("<h2 id=\"stress-budget\">Stress budget</h2>\n");
        let sm = self.summary;
        if sm.stress_budget.iter().all(Option::is_none) {
            b.push_str("<p class=\"note\">No stress budget: no ensemble has both the grain-borne stress τ_g and the steady bed surface (an observer was off, or the summary was aggregated before the surface was kept; <code>sweep aggregate</code> adds it where the job files exist).</p>\n");
            return;
        }
        let stem = figures::stress_budget::STEM;
        if let Some((_, svg)) = self.figures.iter().find(|(s, _)| s == stem) {
            figure(b, stem, svg);
        }
        for (e, p) in sm.ensembles.iter().zip(&sm.stress_budget) {
            let Some(p) = p else { continue };
            let rows: Vec<Vec<Cell>> = (0..e.u_star.len())
                .map(|i| {
                    let over = p.share[i] > 1.0;
                    vec![
                        Cell::number(&num(e.u_star[i])),
                        Cell::number(&pm(
                            e.regimes.bed_surface_mean[i],
                            e.regimes.bed_surface_sem[i],
                        )),
                        Cell::number(&pm(p.tau_g_bed[i], p.tau_g_bed_sem[i])),
                        Cell::number(&format!("{:.3e}", p.ratio_needed[i])),
                        Cell::number(&format!(
                            "{:.3}{}",
                            p.share[i],
                            if over { " ⚠" } else { "" }
                        )),
                        Cell::number(&num(p.y_spent[i])),
                    ]
                })
                .collect();
            let _ = writeln!(
                b,
                "<h3>{}</h3>\n{}",
                esc(&e.label),
                table(
                    "budget",
                    &[
                        "u*",
                        "y_s (l0)",
                        "τ_g(y_s)",
                        "ρ_f/ρ_p needed",
                        &format!("τ_g/τ at ρ_f/ρ_p = {}", num(p.density_ratio)),
                        "fluid spent below y (l0)",
                    ],
                    &rows,
                )
            );
        }
        b.push_str("<p class=\"note\">The fluid can hand the grains above a height y at most the stress that drives it there, τ = ρ_f u*² (log) or ρ_f ν_f u* (h − y) (parabolic); the fixed profile ignores that bound. y_s: the mean steady bed surface over the seeds; τ_g(y_s): the drag on the grains above it per unit width (l0/t0², unit mass); ρ_f/ρ_p needed: the least density ratio at which the fluid has that stress (ρ_p the small grain's 2-D density); τ_g/τ: at the scenario's own ratio (⚠ above 1: the fixed profile gives the grains above the bed more momentum than the fluid has); fluid spent below: the highest height where τ_g reaches τ (— nowhere: the whole bed takes less than τ). The <code>stress_budget_*</code> and <code>bed_surface_*</code> columns of <code>ensemble/&lt;e&gt;</code> (docs/layout.md).</p>\n");
    }
}
