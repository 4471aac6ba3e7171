//! The Regimes section: per ensemble and flux split, the u* where saltation sets in and
//! where nearly all saltates, by flux and by number.

use super::html::{self, esc, pm, Cell};
use super::Page;
use crate::analyze::regimes;
use crate::define::continuation::Branch;
use crate::define::expand::ensemble_label;
use std::fmt::Write;

impl Page<'_> {
    /// Where saltation sets in and where nearly all of it saltates, under each split, by
    /// flux and by number, the lead criterion's split first.
    pub(super) fn regimes(&self, b: &mut String) {
        b.push_str("<h2 id=\"regimes\">Regimes</h2>\n<p class=\"note\">Where saltation sets in and where nearly all saltates, per flux split (crossings of the ensemble means, interpolated in u*; ± the standard error of each seed's own crossing). <em>By flux</em>: q_saltation = q_creep, and 90 % of q. <em>By number</em>: half, and 90 %, of the moving grains saltate. Fast grains carry most of the flux as soon as a few exist, so the onset by flux says where saltation dominates transport, the onset by number where it dominates what one sees (a movie, the PDF's slow peak). Hops: a hop runs from the bed a grain leaves to the bed it lands on (engine docs, <code>sediment_core::hops</code>); contact-free flights end at any contact; the PDF split counts grains faster than the velocity PDF's interior minimum.</p>\n");
        for e in &self.summary.ensembles {
            let splits = regimes::splits(&e.regimes, e.u_star.len());
            if splits.is_empty() {
                continue;
            }
            let lead = &e.regimes.lead_criterion;
            let _ = writeln!(
                b,
                "<h3>{}</h3>\n<p>Lead criterion: <code>{}</code> (<code>observe.regimes.criterion</code>), first row. {}</p>",
                esc(&e.label),
                esc(if lead.is_empty() { "hop" } else { lead }),
                self.saltation_height_note(&e.label)
            );
            let at = |u: f64, err: f64, share: &[f64], level: f64| {
                if u.is_finite() {
                    Cell::number(&pm(u, err))
                } else {
                    Cell::text(&regimes::missing_crossing(&e.u_star, share, level))
                }
            };
            let (half, all) = (
                regimes::ONSET_BY_NUMBER_SHARE,
                regimes::ALL_SALTATING_FRACTION,
            );
            let rows: Vec<Vec<Cell>> = splits
                .iter()
                .map(|(name, t)| {
                    let f = &t.saltation_fraction;
                    let n = &t.share_mean;
                    vec![
                        Cell::text(name),
                        at(
                            t.saltation_onset_u_star,
                            t.saltation_onset_u_star_err,
                            f,
                            0.5,
                        ),
                        at(t.all_saltating_u_star, t.all_saltating_u_star_err, f, all),
                        at(
                            t.onset_by_number_u_star,
                            t.onset_by_number_u_star_err,
                            n,
                            half,
                        ),
                        at(t.all_by_number_u_star, t.all_by_number_u_star_err, n, all),
                    ]
                })
                .collect();
            let header = [
                "split",
                "onset, by flux",
                "90 %, by flux",
                "half, by number",
                "90 %, by number",
            ];
            b.push_str(&html::table("regimes", &header, &rows));
        }
    }

    /// The height the ensemble's hops and flights had to rise to count as saltation, read
    /// from its jobs' scenarios (a quoted onset needs it: docs/notes/onset-saltation-height.md).
    fn saltation_height_note(&self, label: &str) -> String {
        let label = Branch::strip(label);
        let heights: Vec<f64> = self
            .expanded
            .jobs
            .iter()
            .filter(|j| ensemble_label(j.profile, &j.vary) == label)
            .filter_map(|j| j.scenario.observe.regimes.map(|r| r.saltation_height))
            .collect();
        match heights.first() {
            Some(&h) if heights.iter().all(|&x| x == h) => format!(
                "Saltation: a hop (flight) rising more than <b>{h} mean diameters</b> above its take-off (the bed surface): <code>observe.regimes.saltation_height</code> = {h}."
            ),
            Some(_) => "Saltation height: varies between the ensemble's jobs (<code>observe.regimes.saltation_height</code>).".into(),
            None => String::new(),
        }
    }
}
