//! The Headline section: each ensemble's headline figures (group `headline` of
//! summary.h5) in one table, and the sensitivity figures.

use super::html::{self, num, pm, Cell};
use super::{figure, Page, SENSITIVITY};
use crate::store::{headline_col as col, HeadlineRow};

impl Page<'_> {
    /// Each ensemble's headline figures (`headline` in summary.h5), and the sensitivity
    /// figure of a profile with several ensembles.
    pub(super) fn headline(&self, b: &mut String) {
        let rows = &self.summary.headline;
        if rows.is_empty() {
            return;
        }
        b.push_str("<h2 id=\"headline\">Headline</h2>\n<p class=\"note\">Per ensemble: the grid bracket where the bed starts to move (last u* whose mean flux stays below 0.05, first that reaches it), the thresholds and shape parameters of the shifted quadratic and the free power law (fits below), the mean flux at the profile's two reference u* and their ratio, and the hop split's saltation onsets (Regimes). Group <code>headline</code> of <code>summary.h5</code>.</p>\n");
        let v = |r: &HeadlineRow, k: usize| Cell::number(&pm(r.values[k], r.values[k + 1]));
        let table_rows: Vec<Vec<Cell>> = rows
            .iter()
            .map(|r| {
                let bracket = format!(
                    "{} – {}",
                    num(r.values[col::LAST_RESTING]),
                    num(r.values[col::FIRST_MOVING])
                );
                vec![
                    Cell::text(&r.ensemble),
                    Cell::number(&bracket),
                    v(r, col::U_T_SHIFTED),
                    v(r, col::B_SHIFTED),
                    v(r, col::U_T_POWER),
                    v(r, col::N_POWER),
                    v(r, col::Q_LOW + 1),
                    v(r, col::Q_HIGH + 1),
                    v(r, col::Q_RATIO),
                    v(r, col::HOP_ONSET),
                    v(r, col::HOP_ONSET_BY_NUMBER),
                ]
            })
            .collect();
        let (lo, hi) = rows.first().map_or((f64::NAN, f64::NAN), |r| {
            (r.values[col::Q_LOW], r.values[col::Q_HIGH])
        });
        let q_lo = format!("q at u* = {}", num(lo));
        let q_hi = format!("q at u* = {}", num(hi));
        let ratio = format!("q({}) / q({})", num(hi), num(lo));
        let header = [
            "ensemble",
            "resting – moving u*",
            "u_t, shifted quadratic",
            "b",
            "u_t, power law",
            "n",
            q_lo.as_str(),
            q_hi.as_str(),
            ratio.as_str(),
            "hop onset, by flux",
            "hop onset, by number",
        ];
        b.push_str(&html::table("headline", &header, &table_rows));
        for (stem, svg) in self
            .figures
            .iter()
            .filter(|(s, _)| s.starts_with(SENSITIVITY))
        {
            figure(b, stem, svg);
        }
    }
}
