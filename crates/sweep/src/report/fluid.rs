//! The Fluid feedback section, only where the summary holds the fluid under feedback
//! (`ensemble/<e>/fluid_*`): per ensemble the coupling's parameters, the fluid profile
//! figure (u_f(y) beside the fixed profile), the surface figure (the fluid speed and the
//! grains' share of τ at the bed surface against u*) and their numbers per u*. The
//! overview's first facts say whether feedback was on ([`feedback_fact`]).

use super::html::{self, esc, num, pm, Cell};
use super::{figure, Page};
use crate::analyze::fluid::parameters;
use crate::figures::{self, fluid};
use sediment_core::Scenario;
use std::fmt::Write;

impl Page<'_> {
    /// Whether any ensemble of the summary holds the fluid under feedback.
    pub(super) fn has_fluid(&self) -> bool {
        self.summary.ensembles.iter().any(|e| e.fluid.measured())
    }

    /// The section (nothing where no ensemble holds the fluid under feedback).
    pub(super) fn fluid(&self, b: &mut String) {
        if !self.has_fluid() {
            return;
        }
        b.push_str("<h2 id=\"fluid\">Fluid feedback</h2>\n<p class=\"note\">With <code>fluid.feedback</code> the grains' drag slows the fluid: the fluid carries τ_f = τ − τ_g of the stress τ that drives it, τ_g the drag on the grains above each height averaged over T_f (docs/model.md, <em>Fluid feedback</em>). Over q's steady part, mean ± standard error over the seeds: the fluid speed u_f against height beside the fixed profile, and at the bed surface y_s (where the area fraction falls to half its interior value, the regimes' surface) the fluid speed, the fixed profile's at the same height, and the share τ_g(y_s)/τ of the driving stress the grains carry there, in [0, 1]. Owen's hypothesis: the fed-back speed at the surface stays near its threshold value as u* grows (<code>fluid</code> of the job files, <code>fluid_*</code> of <code>summary.h5</code>).</p>\n");
        for e in &self.summary.ensembles {
            let f = &e.fluid;
            if !f.measured() {
                continue;
            }
            let _ = writeln!(
                b,
                "<h3>{}</h3>\n<p>{}</p>",
                esc(&e.label),
                esc(&parameters(f))
            );
            let key = figures::slug(&e.label);
            for prefix in [fluid::PROFILE_PREFIX, fluid::SURFACE_PREFIX] {
                let stem = format!("{prefix}{key}");
                if let Some((_, svg)) = self.figures.iter().find(|(s, _)| *s == stem) {
                    figure(b, &stem, svg);
                }
            }
            let rows: Vec<Vec<Cell>> = (0..e.u_star.len())
                .map(|i| {
                    vec![
                        Cell::number(&num(e.u_star[i])),
                        Cell::number(&pm(f.surface_height[i], f.surface_height_sem[i])),
                        Cell::number(&pm(f.surface_u[i], f.surface_u_sem[i])),
                        Cell::number(&num(f.surface_u_fixed[i])),
                        Cell::number(&pm(f.grain_share[i], f.grain_share_sem[i])),
                    ]
                })
                .collect();
            b.push_str(&html::table(
                "fluid",
                &[
                    "u*",
                    "y_s",
                    "u_f(y_s)",
                    "fixed profile at y_s",
                    "τ_g(y_s)/τ",
                ],
                &rows,
            ));
        }
    }
}

/// The overview's fact on fluid feedback for a job's scenario: "off (the fixed profile)",
/// or on with ρ_f/ρ_p, C_D where the drag law has one, T_f and Δy.
pub(super) fn feedback_fact(s: &Scenario) -> String {
    let Some(f) = &s.fluid.feedback else {
        return "off (the fixed profile of the source)".to_string();
    };
    let mut p = vec![format!(
        "ρ_f/ρ_p = {}",
        num(s.feedback_density_ratio().unwrap_or(f64::NAN))
    )];
    if let Some(cd) = s.feedback_drag_coefficient() {
        p.push(format!("C_D = {}", num(cd)));
    }
    p.push(format!("T_f = {} t0", num(f.response_time)));
    p.push(format!("Δy = {} l0", num(f.resolution)));
    format!("on: {}", p.join(", "))
}
