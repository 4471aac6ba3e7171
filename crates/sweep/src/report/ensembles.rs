//! The Ensembles section: per ensemble, a table of every per-u* column of summary.h5
//! (driven by its schema, [`crate::store::columns`]), drifting points marked, and the
//! PDF range warning.

use super::html::{self, esc, num, pm, Cell};
use super::{Page, DRIFTING};
use crate::analyze::aggregate;
use crate::store::columns::{Column, ColumnValues};
use crate::store::schema::summary as s;
use std::fmt::Write;

/// Ensemble columns left out of the table: the u* key itself, the mean and its error
/// (shown together as `q_mean ± sem`), and the plumbing of the q(t) figures.
const HIDDEN_COLUMNS: [&str; 6] = [
    s::ENS_U_STAR.name,
    s::ENS_Q_MEAN.name,
    s::ENS_Q_SEM.name,
    s::ENS_FLUX_FIRST_SEED.name,
    s::ENS_FLUX_N_FIRST.name,
    s::ENS_FLUX_N_MEAN.name,
];

impl Page<'_> {
    pub(super) fn ensembles(&self, b: &mut String) {
        b.push_str("<h2 id=\"ensembles\">Ensembles</h2>\n<p class=\"note\">Per u*: the mean saturated flux over the seeds with a steady state ± its standard error, then every per-u* column of <code>summary.h5</code> (group <code>ensemble/&lt;e&gt;</code> and any other <code>&lt;group&gt;/&lt;e&gt;</code>; docs/layout.md).</p>\n");
        if let Some(st) = &self.summary.stationarity {
            let _ = writeln!(
                b,
                "<p class=\"note\">{DRIFTING} marks a drifting point: its seeds' stationarity tests (mean q over the last third of the steady part against the first third, over its error from q's integrated autocorrelation time) combine to |Z| = |Σ z| / √seeds &gt; {} (<code>n_steady</code>: seeds that pass alone; <code>stationarity_z_combined</code>: Z). Its q_sat is the mean over a bed still changing; the fits keep it (docs/fits-and-plots.md).</p>",
                num(st.z_threshold)
            );
        }
        for (ei, (e, cols)) in self
            .summary
            .ensembles
            .iter()
            .zip(self.ensemble_columns)
            .enumerate()
        {
            let shown: Vec<&Column> = cols
                .iter()
                .filter(|c| {
                    !(c.group == s::ENSEMBLE_GROUP.top()
                        && HIDDEN_COLUMNS.contains(&c.name.as_str()))
                })
                .collect();
            let titles: Vec<String> = shown.iter().map(|c| column_title(c)).collect();
            let mut header = vec!["u*", "q_mean ± sem"];
            header.extend(titles.iter().map(String::as_str));
            let rows: Vec<Vec<Cell>> = (0..e.u_star.len())
                .map(|i| {
                    let mut q = Cell::number(&pm(e.q_mean[i], e.q_sem[i]));
                    if self.drifting(ei, i) {
                        q.html.push_str(&format!(" {DRIFTING}"));
                    }
                    let mut row = vec![Cell::number(&num(e.u_star[i])), q];
                    row.extend(shown.iter().map(|c| column_cell(&c.values, i)));
                    row
                })
                .collect();
            let _ = writeln!(b, "<h3>{}</h3>", esc(&e.label));
            b.push_str(&html::table("ensemble", &header, &rows));
            let warning = aggregate::pdf_range_warning(e);
            if !warning.is_empty() {
                let _ = writeln!(
                    b,
                    "<p class=\"note\"><strong>{}</strong></p>",
                    esc(warning.trim())
                );
            }
        }
    }
}

/// `transient_mean`, or `regimes/fraction` for a column outside `ensemble/<e>`.
fn column_title(c: &Column) -> String {
    if c.group == s::ENSEMBLE_GROUP.top() {
        c.name.clone()
    } else {
        format!("{}/{}", c.group, c.name)
    }
}

fn column_cell(v: &ColumnValues, i: usize) -> Cell {
    match v {
        ColumnValues::F64(v) => Cell::number(&num(v[i])),
        ColumnValues::U64(v) => Cell::number(&v[i].to_string()),
        ColumnValues::Str(v) => Cell::text(&v[i]),
    }
}
