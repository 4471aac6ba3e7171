//! The Bursts section: the burst figure and the rule that found the bursts, or why there
//! is no figure.

use super::html::{esc, num};
use super::{figure, Page};
use crate::figures;
use std::fmt::Write;

impl Page<'_> {
    /// The burst figure with the rule under it, or why there is none.
    pub(super) fn bursts(&self, b: &mut String) {
        b.push_str("<h2 id=\"bursts\">Bursts</h2>\n");
        let tables = match figures::bursts::drawable(self.summary) {
            Ok(t) => t,
            Err(why) => {
                let _ = writeln!(b, "<p class=\"note\">No burst figure: {}.</p>", esc(why));
                return;
            }
        };
        let stem = figures::bursts::STEM;
        if let Some((_, svg)) = self.figures.iter().find(|(s, _)| s == stem) {
            figure(b, stem, svg);
        }
        let j = &tables.jobs;
        let with = j.count.iter().filter(|&&c| c > 0).count();
        let used = j.intermittent.iter().filter(|&&i| i == 1).count();
        let in_flux: u64 = tables
            .ensembles
            .iter()
            .flat_map(|p| p.burst_flux_n.iter())
            .sum();
        let partial = if in_flux < used as u64 {
            format!(" The burst flux is known for {in_flux} of the {used} intermittent jobs only (<code>burst_flux_n</code> per u*): this summary was upgraded from what it stored (<code>sweep upgrade</code>), which keeps the q(t) of each u*'s first seed alone.")
        } else {
            String::new()
        };
        let _ = writeln!(
            b,
            "<p class=\"note\">A burst is a maximal run of q(t) samples above q_b = max(q_floor, m + k·s) with k = {}, q_floor = {} l0²/t0, over the samples after t = {} t0 (settle) from the first at or below q_b on (a bed still moving then is settling, not bursting), m and s the median and 1.4826 × the median absolute deviation of each job's samples after settle, runs closer than {} t0 joined into one burst; {with} of {} jobs have bursts ({} in all). Per u*: mean ± standard error over the {used} intermittent jobs (at rest, q ≤ q_floor, in at least half the samples) of the rate per t0 and of the burst flux, the transport the bursts carry per t0 of considered time (Σ q Δt over the bursts / considered time, l0²/t0: the part of the mean flux the bursts deliver; no share of the mean flux is given, since at rest that is zero within its noise); the <code>burst_*</code> columns of the ensemble tables, <code>jobs/burst_*</code> per job (docs/sweep.md, <em>Bursts</em>).{partial}</p>",
            num(tables.k),
            num(tables.q_floor),
            num(tables.settle),
            num(tables.merge_gap),
            j.count.len(),
            j.count.iter().sum::<u64>(),
        );
    }
}
