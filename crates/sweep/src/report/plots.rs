//! The Figures section: the figures of `sweep plot` (`plots/`), each under the ensemble
//! it belongs to, q(t) of drifting points marked, and the figures of other kinds after
//! them.

use super::html::esc;
use super::{figure, figure_noted, Page, DRIFTING, SENSITIVITY};
use crate::analyze::headline;
use crate::figures;
use std::fmt::Write;

impl Page<'_> {
    pub(super) fn figures(&self, b: &mut String) {
        b.push_str("<h2 id=\"figures\">Figures</h2>\n<p class=\"note\">The figures of <code>sweep plot</code> (also in <code>plots/</code> as SVG and PNG), drawn from the same <code>summary.h5</code>. On the log–log flux figure the q axis is logarithmic over four decades and linear below them, so the resting and sub-threshold points (q ≈ 0) are drawn too; each fitted curve spans only the points it was fitted to.</p>\n");
        let leads = headline::lead_ensembles(&self.summary.ensembles);
        for e in &self.summary.ensembles {
            let _ = writeln!(b, "<h3>{}</h3>", esc(&e.label));
            let keys: Vec<String> = self
                .summary
                .ensembles
                .iter()
                .map(|e| figures::slug(&e.label))
                .collect();
            let key = figures::slug(&e.label);
            let mine = |prefix: &str| -> Vec<&(String, String)> {
                self.figures
                    .iter()
                    .filter(|(stem, _)| owner(stem, prefix, &keys) == Some(key.as_str()))
                    .collect()
            };
            for (stem, svg) in mine("flux_law_").into_iter().chain(mine("pdf_")) {
                figure(b, stem, svg);
            }
            // A profile's other ensembles show q(t) in `flux_t_all_<e>` only: a per-u*
            // figure of each would make a sensitivity study's page tens of megabytes.
            let series = if leads.iter().any(|l| l.label == e.label) {
                mine("flux_t_")
            } else {
                Vec::new()
            };
            if !series.is_empty() {
                let ei = self
                    .summary
                    .ensembles
                    .iter()
                    .position(|x| x.label == e.label)
                    .unwrap_or(0);
                let drifting: Vec<String> = (0..e.u_star.len())
                    .filter(|&i| self.drifting(ei, i))
                    .map(|i| format!("flux_t_{key}_u{}", e.u_star[i]))
                    .collect();
                b.push_str("<div class=\"grid\">\n");
                for (stem, svg) in series {
                    if drifting.contains(stem) {
                        figure_noted(b, stem, svg, &format!("{DRIFTING} drifting"));
                    } else {
                        figure(b, stem, svg);
                    }
                }
                b.push_str("</div>\n");
            }
        }
        // Whatever else `sweep plot` draws (figures of other kinds, added later).
        let known = ["flux_law_", "pdf_", "flux_t_"];
        let others: Vec<_> = self
            .figures
            .iter()
            .filter(|(stem, _)| !stem.starts_with(SENSITIVITY))
            .filter(|(stem, _)| stem != figures::bursts::STEM)
            .filter(|(stem, _)| stem != figures::stress_budget::STEM)
            .filter(|(stem, _)| !stem.starts_with(figures::hysteresis::PREFIX))
            .filter(|(stem, _)| !stem.starts_with(figures::bed_age::PREFIX))
            .filter(|(stem, _)| !stem.starts_with(figures::fluid::PROFILE_PREFIX))
            .filter(|(stem, _)| !stem.starts_with(figures::fluid::SURFACE_PREFIX))
            .filter(|(stem, _)| {
                !known.iter().any(|k| stem.starts_with(k))
                    || !self.summary.ensembles.iter().any(|e| {
                        known
                            .iter()
                            .any(|k| belongs_to(stem, k, &figures::slug(&e.label)))
                    })
            })
            .collect();
        if !others.is_empty() {
            b.push_str("<h3>More figures</h3>\n");
            for (stem, svg) in others {
                figure(b, stem, svg);
            }
        }
    }
}

/// The ensemble key ([`figures::slug`]) a figure stem belongs to under `prefix`: of the
/// keys it matches, the longest (`flux_t_log_drag.cd-rho-0.2_u1` is
/// `log_drag.cd-rho-0.2`'s, not `log`'s).
pub(super) fn owner<'a>(stem: &str, prefix: &str, keys: &'a [String]) -> Option<&'a str> {
    keys.iter()
        .filter(|k| belongs_to(stem, prefix, k))
        .max_by_key(|k| k.len())
        .map(String::as_str)
}

/// Whether `stem` (`<prefix><key>` or `<prefix><key>_…`) is a figure of the ensemble whose
/// file-name form ([`figures::slug`]) is `key`.
pub(super) fn belongs_to(stem: &str, prefix: &str, key: &str) -> bool {
    let Some(rest) = stem.strip_prefix(prefix) else {
        return false;
    };
    rest == key || rest.strip_prefix(key).is_some_and(|r| r.starts_with('_'))
}
