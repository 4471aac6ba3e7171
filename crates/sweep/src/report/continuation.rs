//! The Continuation section: a continuation sweep's branches (the hysteresis figures)
//! and the thresholds of its branches, or a note that the sweep is none.

use super::html::{esc, num};
use super::{figure, Page};
use crate::figures;
use std::fmt::Write;

impl Page<'_> {
    /// A continuation sweep's branches on one axis and its thresholds, or a note that the
    /// sweep has none.
    pub(super) fn continuation(&self, b: &mut String) {
        b.push_str("<h2 id=\"continuation\">Continuation</h2>\n");
        let Some(c) = &self.expanded.def.continuation else {
            b.push_str("<p class=\"note\">Not a continuation sweep: every job starts from the fresh bed (docs/sweep.md, <em>Continuation</em>).</p>\n");
            return;
        };
        let prefix = figures::hysteresis::PREFIX;
        for (stem, svg) in self.figures.iter().filter(|(s, _)| s.starts_with(prefix)) {
            figure(b, stem, svg);
        }
        b.push_str("<table><tr><th>branch</th><th>threshold u*</th><th>± (seeds)</th><th>grid half step</th><th>seeds crossing</th><th>across at the first point</th><th>never across</th></tr>\n");
        for t in &self.summary.thresholds {
            let _ = writeln!(
                b,
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&t.ensemble),
                num(t.u_star),
                num(t.u_star_err),
                num(t.half_step),
                t.crossed,
                t.censored_start,
                t.censored_end
            );
        }
        b.push_str("</table>\n");
        let _ = writeln!(
            b,
            "<p class=\"note\">Direction <code>{:?}</code>, start <code>{:?}</code>: each seed's links run in order, each from the final bed of the one before. A seed's up branch crosses midway between its last point at q_sat ≤ q_floor and its first above ({} l0²/t0, the burst rule's floor), its down branch midway between its last point above and its first at or below; the threshold is the mean over the seeds that cross, ± their standard error (docs/sweep.md, <em>Continuation</em>).</p>",
            c.direction,
            c.start,
            num(self.expanded.def.bursts.q_floor)
        );
    }
}
