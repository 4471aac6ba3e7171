//! The Movies section: the clips of `movies.h5`, each a looping GIF inlined as a
//! `data:` URI.

use super::html::{esc, num};
use super::Page;
use crate::figures;
use std::fmt::Write;

impl Page<'_> {
    /// The clips of `movies.h5`, each a looping GIF inlined as a `data:` URI.
    pub(super) fn movies(&self, b: &mut String) {
        b.push_str("<h2 id=\"movies\">Movies</h2>\n");
        if self.movies.is_empty() {
            b.push_str("<p class=\"note\">No clips: the jobs kept no frames (<code>observe.frames</code>), or the sweep was aggregated before frames existed.</p>\n");
            return;
        }
        b.push_str("<p class=\"note\">The last frames each run kept (<code>observe.frames</code>, copied into <code>movies.h5</code> by <code>sweep aggregate</code>), one per sample, for the lowest moving u*, the saltation onset and the largest u* of each ensemble. Grains are coloured by the lead criterion: grey rest, blue creep (in the bed), orange flight (airborne, not yet above the saltation level), red saltation; the red line is the bed surface y_s.</p>\n<div class=\"grid\">\n");
        for (c, data, (w, h)) in self.movies {
            let m = &c.frames;
            let span = match (m.t.first(), m.t.last()) {
                (Some(a), Some(z)) => format!("t = {} … {} t0", num(*a), num(*z)),
                _ => String::new(),
            };
            let _ = writeln!(
                b,
                "<figure class=\"movie\" id=\"movie-{id}\"><img src=\"data:image/gif;base64,{data}\" width=\"{w}\" height=\"{h}\" alt=\"{alt}\"><figcaption>{label}, u* = {u} ({reason}): job <code>{job}</code>, {span}, {n} frames, classes by <code>{crit}</code></figcaption></figure>",
                id = esc(&format!("{}_u{}", figures::slug(&c.ensemble), c.u_star)),
                alt = esc(&format!("{} at u* = {}", c.ensemble, c.u_star)),
                label = esc(&c.ensemble),
                u = num(c.u_star),
                reason = esc(&c.reason),
                job = esc(&c.job_id),
                n = m.len(),
                crit = esc(&m.criterion),
            );
        }
        b.push_str("</div>\n");
    }
}
