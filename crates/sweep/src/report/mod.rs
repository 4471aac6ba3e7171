//! `sweep report DIR`: one self-contained page, `DIR/report.html`, with everything a
//! reader needs about a finished (or partly finished) sweep: the definition and its
//! fingerprint, provenance (engine version, git commit), every job's state and wall time,
//! the ensemble table, the regime splits' onsets, the fixed profile's stress budget, the bursts in q(t), the aging bed (where
//! asked for), every fitted law, every figure of
//! `sweep plot` inlined as SVG, and the movie clips of `movies.h5` as looping GIFs.
//!
//! Owns what the page says and in which order. Reads what the pipeline stored and
//! computes nothing new: the numbers come from `summary.h5` (checked to describe the
//! directory as it is, as `sweep plot` does), the job states from the job files' presence
//! ([`crate::results::status`]), the figures from [`crate::figures::run`] (the same files
//! `sweep plot` writes, so the report and `DIR/plots/` agree). The ensemble table is driven
//! by the summary's schema ([`crate::store::columns`]): a per-u* column added there
//! appears here unedited. How the page looks is [`html`].
//!
//! Each section of the page is a module of its own, a method of `Page` in
//! it: the overview and the reading of the model (`overview.rs`), the headline figures
//! (`headline.rs`), the regime splits (`regimes.rs`), the fixed profile's stress budget
//! (`stress_budget.rs`), the fluid under feedback where the jobs measured it (`fluid.rs`),
//! the bursts (`bursts.rs`), a
//! continuation's thresholds (`continuation.rs`), the windows of bed age where the
//! definition asks for them (`bed_age.rs`), the ensemble tables (`ensembles.rs`),
//! the fitted laws (`fits.rs`), the movie clips (`movies.rs`), the figures (`plots.rs`),
//! the jobs (`jobs.rs`) and the definition (`definition.rs`). This file gathers what the
//! page shows, puts the sections in order and writes the page.
//!
//! The page has no script, no link and no `src` but `data:` URIs (the GIFs): it opens from
//! a USB stick, offline.
//! It is written atomically (temporary name, rename), so a failure leaves no half page.

pub mod html;

mod bed_age;
mod bursts;
mod continuation;
mod definition;
mod ensembles;
mod fits;
mod fluid;
mod headline;
mod jobs;
mod movies;
mod overview;
mod plots;
mod regimes;
mod stress_budget;
#[cfg(test)]
mod tests;

pub use overview::reading;

use crate::analyze::stationarity;
use crate::atomic;
use crate::define::Expanded;
use crate::figures;
use crate::movie;
use crate::results::status::{self, JobStatus};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::columns::{self, Column};
use crate::store::movies::MovieClip;
use crate::store::{self, Summary};
use anyhow::Context;
use html::esc;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Stems of the sensitivity figures, shown in the Headline section.
const SENSITIVITY: &str = figures::SENSITIVITY_PREFIX;

/// Writes `DIR/report.html` (and refreshes `DIR/plots/`, whose SVGs it inlines); returns
/// the report's path.
pub fn run(dir: &SweepDir) -> anyhow::Result<PathBuf> {
    let summary = figures::current_summary(dir)?;
    let expanded = sweep_dir::load(dir)?;
    let statuses = if dir.jobs_dir().exists() {
        status::scan(dir, &expanded.jobs)
    } else {
        status::from_summary(&expanded.jobs, &summary.jobs.job_id)
    };
    let mut ensemble_columns = Vec::new();
    for e in &summary.ensembles {
        let cols = columns::ensemble_columns(&dir.summary(), &e.label, e.u_star.len())?;
        ensemble_columns.push(cols);
    }
    let clips = store::movies::read_movies(&dir.movies())?;
    let mut movies = Vec::new();
    for c in &clips {
        let (gif, size) = movie::clip::gif_bytes(c)?;
        movies.push((c, html::base64(&gif), size));
    }
    let stems = figures::run(dir)?;
    let mut svgs = Vec::new();
    for stem in &stems {
        let path = PathBuf::from(format!("{}.svg", stem.display()));
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("reading {}", path.display()))?;
        svgs.push((file_name(stem), inline_svg(&text)));
    }
    let page = Page {
        expanded: &expanded,
        summary: &summary,
        statuses: &statuses,
        ensemble_columns: &ensemble_columns,
        figures: &svgs,
        movies: &movies,
    }
    .render();
    let out = dir.report();
    atomic::write_bytes(&out, page.as_bytes())
        .with_context(|| format!("writing {}", out.display()))?;
    Ok(out)
}

fn file_name(stem: &Path) -> String {
    stem.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// An SVG file as an element of an HTML page: without an XML prolog, and without the
/// namespace declaration (HTML puts `<svg>` in the SVG namespace itself; the declaration
/// is the only URL in the file, and the page is to name none).
pub fn inline_svg(text: &str) -> String {
    let body = match text.find("<svg") {
        Some(i) => &text[i..],
        None => text,
    };
    body.replacen(" xmlns=\"http://www.w3.org/2000/svg\"", "", 1)
        .replace(" xmlns:xlink=\"http://www.w3.org/1999/xlink\"", "")
}

/// Everything the page shows.
struct Page<'a> {
    expanded: &'a Expanded,
    summary: &'a Summary,
    statuses: &'a [JobStatus],
    ensemble_columns: &'a [Vec<Column>],
    /// (file stem, inline SVG), in the order `sweep plot` wrote them.
    figures: &'a [(String, String)],
    /// (clip, its GIF in base64, its size in pixels).
    movies: &'a [(&'a MovieClip, String, (usize, usize))],
}

impl Page<'_> {
    fn render(&self) -> String {
        let name = &self.summary.sweep_name;
        let mut b = String::new();
        let _ = writeln!(b, "<h1>Sweep <code>{}</code></h1>", esc(name));
        if let Some(d) = &self.expanded.def.description {
            let _ = writeln!(b, "<p class=\"lead\">{}</p>", esc(d));
        }
        let bed_age = if self.summary.bed_age.is_some() {
            "<a href=\"#bed-age\">Bed age</a>"
        } else {
            ""
        };
        let fluid = if self.has_fluid() {
            "<a href=\"#fluid\">Fluid feedback</a>"
        } else {
            ""
        };
        let _ = writeln!(
            b,
            "<nav><a href=\"#overview\">Overview</a><a href=\"#headline\">Headline</a>\
             <a href=\"#regimes\">Regimes</a><a href=\"#stress-budget\">Stress budget</a>{fluid}<a href=\"#bursts\">Bursts</a>\
             <a href=\"#continuation\">Continuation</a>{bed_age}\
             <a href=\"#ensembles\">Ensembles</a><a href=\"#fits\">Fitted laws</a>\
             <a href=\"#movies\">Movies</a><a href=\"#figures\">Figures</a>\
             <a href=\"#jobs\">Jobs</a><a href=\"#definition\">Definition</a></nav>"
        );
        self.overview(&mut b);
        self.headline(&mut b);
        self.regimes(&mut b);
        self.stress_budget(&mut b);
        self.fluid(&mut b);
        self.bursts(&mut b);
        self.continuation(&mut b);
        self.bed_age(&mut b);
        self.ensembles(&mut b);
        self.fits(&mut b);
        self.movies(&mut b);
        self.figures(&mut b);
        self.jobs(&mut b);
        self.definition(&mut b);
        html::page(&format!("sweep {name}: report"), &b)
    }
}

/// The mark of a drifting point or job in the report's tables and q(t) captions.
const DRIFTING: &str = "<span class=\"drifting\" title=\"the stationarity test calls the steady part drifting\">⚠</span>";

impl Page<'_> {
    /// Whether point `i` of ensemble number `e` is drifting (false in a summary without
    /// the test).
    fn drifting(&self, e: usize, i: usize) -> bool {
        self.summary
            .stationarity
            .as_ref()
            .is_some_and(|st| stationarity::drifting(&st.ensembles[e], i, st.z_threshold))
    }
}

/// A figure whose caption carries `note` (HTML) after its file name.
fn figure_noted(b: &mut String, stem: &str, svg: &str, note: &str) {
    let _ = writeln!(
        b,
        "<figure id=\"fig-{0}\">\n{svg}\n<figcaption><code>plots/{0}.svg</code> {note}</figcaption>\n</figure>",
        esc(stem)
    );
}

fn figure(b: &mut String, stem: &str, svg: &str) {
    let _ = writeln!(
        b,
        "<figure id=\"fig-{0}\">\n{svg}\n<figcaption><code>plots/{0}.svg</code></figcaption>\n</figure>",
        esc(stem)
    );
}
