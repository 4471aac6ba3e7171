//! The Jobs section: every job of the definition with its state, its numbers from
//! summary.h5 and a note why it is not done, folded when long.

use super::html::{self, esc, num, pm, Cell};
use super::{Page, DRIFTING};
use std::fmt::Write;

/// Job tables longer than this start folded (a `<details>` element: no script needed).
const JOBS_SHOWN_OPEN: usize = 60;

impl Page<'_> {
    pub(super) fn jobs(&self, b: &mut String) {
        let s = &self.summary.jobs;
        let rows: Vec<Vec<Cell>> = self
            .statuses
            .iter()
            .zip(&self.expanded.jobs)
            .map(|(st, job)| {
                let k = s.job_id.iter().position(|id| *id == st.id);
                let f = |v: &[f64]| k.map_or("—".to_string(), |k| num(v[k]));
                let state = Cell {
                    html: format!("<span class=\"state-{0}\">{0}</span>", esc(st.state.name())),
                    numeric: false,
                };
                vec![
                    Cell::number(&st.index.to_string()),
                    Cell::code(&st.id),
                    Cell::text(&job.ensemble()),
                    Cell::number(&num(st.u_star)),
                    Cell::number(&st.seed_index.to_string()),
                    state,
                    {
                        let mut c = Cell::number(
                            &k.map_or("—".into(), |k| pm(s.q_sat[k], s.q_sat_stderr[k])),
                        );
                        let drifting =
                            self.summary
                                .stationarity
                                .as_ref()
                                .zip(k)
                                .is_some_and(|(st, k)| {
                                    st.jobs.steady[k] == 0 && st.jobs.z[k].is_finite()
                                });
                        if drifting {
                            c.html.push_str(&format!(" {DRIFTING}"));
                        }
                        c
                    },
                    Cell::number(&f(&s.transient_length)),
                    Cell::number(&f(&s.t_stop)),
                    Cell::number(&f(&s.wall_seconds)),
                    Cell::text(st.reason.as_deref().unwrap_or("")),
                ]
            })
            .collect();
        let _ = writeln!(
            b,
            "<h2 id=\"jobs\">Jobs</h2>\n<p class=\"note\">Every job of the definition, in expansion order, with its state from the files now in the directory (from <code>summary.h5</code> in a directory without job files, such as a committed <code>results/NAME/</code>); the numbers of finished jobs from <code>summary.h5</code> (transient and t_stop in t0, wall time in s).</p>"
        );
        let open = if rows.len() <= JOBS_SHOWN_OPEN {
            " open"
        } else {
            ""
        };
        let _ = writeln!(b, "<details{open}><summary>{} jobs</summary>", rows.len());
        b.push_str(&html::table(
            "jobs",
            &[
                "#",
                "id",
                "ensemble",
                "u*",
                "seed",
                "state",
                "q_sat ± err",
                "transient",
                "t_stop",
                "wall s",
                "note",
            ],
            &rows,
        ));
        b.push_str("</details>\n");
    }
}
