//! `sweep report DIR`: one self-contained page, `DIR/report.html`, with everything a
//! reader needs about a finished (or partly finished) sweep: the definition and its
//! fingerprint, provenance (engine version, git commit), every job's state and wall time,
//! the ensemble table, the regime splits' onsets, the bursts in q(t), every fitted law, every figure of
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
//! The page has no script, no link and no `src` but `data:` URIs (the GIFs): it opens from
//! a USB stick, offline.
//! It is written atomically (temporary name, rename), so a failure leaves no half page.

pub mod html;

use crate::analyze::aggregate::{self, range_text};
use crate::analyze::{headline, regimes, stationarity};
use crate::atomic;
use crate::define::Expanded;
use crate::figures;
use crate::laws::Law;
use crate::movie;
use crate::results::status::{self, JobState, JobStatus};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::columns::{self, Column, ColumnValues};
use crate::store::movies::MovieClip;
use crate::store::schema::summary as s;
use crate::store::{self, headline_col as col, FitRecord, HeadlineRow, Summary};
use anyhow::Context;
use html::{esc, num, pm, Cell};
use sediment_core::scenario::{DragLaw, Profile};
use sediment_core::Scenario;
use std::collections::BTreeSet;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Stems of the sensitivity figures, shown in the Headline section.
const SENSITIVITY: &str = figures::SENSITIVITY_PREFIX;

/// Job tables longer than this start folded (a `<details>` element: no script needed).
const JOBS_SHOWN_OPEN: usize = 60;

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
        b.push_str(
            "<nav><a href=\"#overview\">Overview</a><a href=\"#headline\">Headline</a>\
             <a href=\"#regimes\">Regimes</a><a href=\"#bursts\">Bursts</a>\
             <a href=\"#continuation\">Continuation</a>\
             <a href=\"#ensembles\">Ensembles</a><a href=\"#fits\">Fitted laws</a>\
             <a href=\"#movies\">Movies</a><a href=\"#figures\">Figures</a>\
             <a href=\"#jobs\">Jobs</a><a href=\"#definition\">Definition</a></nav>\n",
        );
        self.overview(&mut b);
        self.headline(&mut b);
        self.regimes(&mut b);
        self.bursts(&mut b);
        self.continuation(&mut b);
        self.ensembles(&mut b);
        self.fits(&mut b);
        self.movies(&mut b);
        self.figures(&mut b);
        self.jobs(&mut b);
        self.definition(&mut b);
        html::page(&format!("sweep {name}: report"), &b)
    }

    fn overview(&self, b: &mut String) {
        let s = self.summary;
        let count = |st: JobState| self.statuses.iter().filter(|j| j.state == st).count();
        let states = [
            JobState::Done,
            JobState::Interrupted,
            JobState::Failed,
            JobState::Pending,
        ]
        .iter()
        .filter(|&&st| count(st) > 0)
        .map(|&st| format!("{} {}", count(st), st.name()))
        .collect::<Vec<_>>()
        .join(", ");
        let wall: f64 = s.jobs.wall_seconds.iter().filter(|w| w.is_finite()).sum();
        let distinct = |v: &[String]| {
            let set: BTreeSet<&str> = v.iter().map(String::as_str).collect();
            set.into_iter().collect::<Vec<_>>().join(", ")
        };
        b.push_str("<h2 id=\"overview\">Overview</h2>\n<dl class=\"facts\">\n");
        let mut fact = |k: &str, v: String| {
            let _ = writeln!(b, "<dt>{}</dt><dd>{v}</dd>", esc(k));
        };
        let readings: BTreeSet<String> = self
            .expanded
            .jobs
            .iter()
            .map(|j| reading(&j.scenario))
            .collect();
        fact(
            "reading",
            readings
                .iter()
                .map(|r| esc(r))
                .collect::<Vec<_>>()
                .join("<br>"),
        );
        fact(
            "jobs",
            format!("{} in the sweep: {}", s.jobs_total, esc(&states)),
        );
        fact(
            "wall time",
            format!(
                "{} s summed over the {} finished jobs ({} h of one core)",
                num(wall),
                s.jobs.job_id.len(),
                num(wall / 3600.0)
            ),
        );
        fact(
            "fingerprint",
            format!("<code>{}</code>", esc(&s.fingerprint)),
        );
        fact(
            "engine version",
            format!("<code>{}</code>", esc(&distinct(&s.jobs.engine_version))),
        );
        fact(
            "git commit",
            format!(
                "<code>{}</code> (of the jobs' runs)",
                esc(&distinct(&s.jobs.git_commit))
            ),
        );
        fact(
            "report written by",
            format!(
                "<code>sweep {}</code>, git commit <code>{}</code>, from <code>summary.h5</code>",
                esc(env!("CARGO_PKG_VERSION")),
                esc(crate::execute::runner::GIT_COMMIT)
            ),
        );
        b.push_str("</dl>\n");
        let missing = s.jobs_total as usize - s.jobs.job_id.len();
        if missing > 0 {
            let _ = writeln!(
                b,
                "<p class=\"note\">{missing} of {} jobs are not finished and are left out of every table and figure below.</p>",
                s.jobs_total
            );
        }
    }

    /// Where saltation sets in and where nearly all of it saltates, under each split, by
    /// flux and by number, the lead criterion's split first.
    /// Each ensemble's headline figures (`headline` in summary.h5), and the sensitivity
    /// figure of a profile with several ensembles.
    fn headline(&self, b: &mut String) {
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

    fn regimes(&self, b: &mut String) {
        b.push_str("<h2 id=\"regimes\">Regimes</h2>\n<p class=\"note\">Where saltation sets in and where nearly all saltates, per flux split (crossings of the ensemble means, interpolated in u*; ± the standard error of each seed's own crossing). <em>By flux</em>: q_saltation = q_creep, and 90 % of q. <em>By number</em>: half, and 90 %, of the moving grains saltate. Fast grains carry most of the flux as soon as a few exist, so the onset by flux says where saltation dominates transport, the onset by number where it dominates what one sees (a movie, the PDF's slow peak). Hops: a hop runs from the bed a grain leaves to the bed it lands on (engine docs, <code>sediment_core::hops</code>); contact-free flights end at any contact; the PDF split counts grains faster than the velocity PDF's interior minimum.</p>\n");
        for e in &self.summary.ensembles {
            let splits = regimes::splits(&e.regimes, e.u_star.len());
            if splits.is_empty() {
                continue;
            }
            let lead = &e.regimes.lead_criterion;
            let _ = writeln!(
                b,
                "<h3>{}</h3>\n<p>Lead criterion: <code>{}</code> (<code>observe.regimes.criterion</code>), first row.</p>",
                esc(&e.label),
                esc(if lead.is_empty() { "hop" } else { lead })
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

    /// The burst figure with the rule under it, or why there is none.
    fn bursts(&self, b: &mut String) {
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

    /// A continuation sweep's branches on one axis and its thresholds, or a note that the
    /// sweep has none.
    fn continuation(&self, b: &mut String) {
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

    /// The clips of `movies.h5`, each a looping GIF inlined as a `data:` URI.
    fn movies(&self, b: &mut String) {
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

    fn ensembles(&self, b: &mut String) {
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

    fn fits(&self, b: &mut String) {
        b.push_str("<h2 id=\"fits\">Fitted laws</h2>\n<p class=\"note\">Weighted least squares on the ensemble means (weights 1/sem²); errors are the unscaled standard errors, and χ²<sub>red</sub> says whether the law and those errors are believable (docs/fits-and-plots.md). <em>Range</em> is what the definition's <code>fits</code> asked for; <em>points</em> the u* that entered. A law whose parameters leave its physical domain, or with no more points above u_t than parameters, is no result: greyed, with the reason in the last column, not drawn in the figures and left out of the headline (docs/fits-and-plots.md, <em>Flagged fits</em>).</p>\n");
        for e in &self.summary.ensembles {
            let _ = writeln!(b, "<h3>{}</h3>", esc(&e.label));
            let mine: Vec<&FitRecord> = Law::ALL
                .iter()
                .filter_map(|l| {
                    self.summary
                        .fits
                        .iter()
                        .find(|f| f.ensemble == e.label && f.law == l.name())
                })
                .collect();
            let rows: Vec<Vec<Cell>> = mine.iter().map(|f| fit_row(f)).collect();
            if !rows.is_empty() {
                b.push_str(&html::table(
                    "fits",
                    &[
                        "law",
                        "formula",
                        "parameters",
                        "χ²_red",
                        "dof",
                        "range",
                        "points",
                        "no result because",
                    ],
                    &rows,
                ));
            }
            if mine.iter().any(|f| f.flag.is_none()) {
                b.push_str("<p class=\"note\">Not checked against the laws' domains: this summary predates the check (<code>sweep upgrade DIR</code> adds it).</p>\n");
            }
            // A law no ensemble has was not in the code that aggregated this summary (a
            // summary committed before the law existed); only the others failed to fit.
            let absent: Vec<&str> = Law::ALL
                .iter()
                .map(|l| l.name())
                .filter(|n| self.summary.fits.iter().any(|f| f.law == *n))
                .filter(|n| !mine.iter().any(|f| f.law == *n))
                .collect();
            if !absent.is_empty() {
                let _ = writeln!(
                    b,
                    "<p class=\"note\">Not fitted: {} (<code>sweep aggregate</code> prints why).</p>",
                    esc(&absent.join(", "))
                );
            }
        }
    }

    fn figures(&self, b: &mut String) {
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
            .filter(|(stem, _)| !stem.starts_with(figures::hysteresis::PREFIX))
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

    fn jobs(&self, b: &mut String) {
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

    fn definition(&self, b: &mut String) {
        let json = serde_json::to_string_pretty(&self.expanded.def)
            .expect("a definition always serialises");
        let _ = writeln!(
            b,
            "<h2 id=\"definition\">Definition</h2>\n<p class=\"note\">As stored in <code>sweep.json</code>; its fingerprint is <code>{}</code>.</p>\n<pre>{}</pre>",
            esc(&self.expanded.fingerprint),
            esc(&json)
        );
    }
}

/// The reading of docs/model.md's open choices a job's scenario makes, in words: the profile
/// with κ and y0 (the logarithm's base) and the drag law with its magnitude, so that two
/// reports of one profile under two readings are never confused.
pub fn reading(s: &Scenario) -> String {
    let f = &s.fluid;
    let profile = match f.profile {
        Profile::Log => {
            let base = if (f.kappa - 0.4).abs() < 1e-9 {
                "the natural log"
            } else if (f.kappa - 0.4 * std::f64::consts::LN_10).abs() < 1e-3 {
                "the base-10 reading, 0.4 ln 10"
            } else {
                "set by the sweep"
            };
            format!(
                "log profile, κ = {} ({base}), y0 = {}",
                num(f.kappa),
                num(f.y0)
            )
        }
        Profile::Parabolic => format!("parabolic profile, y0 = {}", num(f.y0)),
    };
    let d = &s.drag;
    let drag = match s.drag_law() {
        DragLaw::Quadratic => format!("quadratic drag, C_D ρ_f/ρ_p = {}", num(d.cd_rho)),
        DragLaw::Linear => format!("linear drag, γ = {}", num(d.gamma)),
        DragLaw::Empirical => format!(
            "empirical drag ({}), ρ_f/ρ_p = {}, ν = {}",
            d.resolved_cd_model().map_or("?", |m| m.name()),
            num(d.resolved_density_ratio()),
            num(d.resolved_viscosity())
        ),
        DragLaw::None => "no drag".to_string(),
    };
    format!("{profile}; {drag}")
}

/// The ensemble key ([`figures::slug`]) a figure stem belongs to under `prefix`: of the
/// keys it matches, the longest (`flux_t_log_drag.cd-rho-0.2_u1` is
/// `log_drag.cd-rho-0.2`'s, not `log`'s).
fn owner<'a>(stem: &str, prefix: &str, keys: &'a [String]) -> Option<&'a str> {
    keys.iter()
        .filter(|k| belongs_to(stem, prefix, k))
        .max_by_key(|k| k.len())
        .map(String::as_str)
}

/// Whether `stem` (`<prefix><key>` or `<prefix><key>_…`) is a figure of the ensemble whose
/// file-name form ([`figures::slug`]) is `key`.
fn belongs_to(stem: &str, prefix: &str, key: &str) -> bool {
    let Some(rest) = stem.strip_prefix(prefix) else {
        return false;
    };
    rest == key || rest.strip_prefix(key).is_some_and(|r| r.starts_with('_'))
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

fn fit_row(f: &FitRecord) -> Vec<Cell> {
    let params = f
        .params
        .iter()
        .zip(f.values.iter().zip(&f.stderr))
        .map(|(p, (v, e))| format!("{} = {}", esc(p), esc(&pm(*v, *e))))
        .collect::<Vec<_>>()
        .join("<br>");
    let mut row = vec![
        Cell::text(&f.law),
        Cell::code(&f.formula),
        Cell {
            html: params,
            numeric: true,
        },
        Cell::number(&num(f.chi2_red)),
        Cell::number(&f.dof.to_string()),
        Cell::text(&range_text(f.requested_u_star_min, f.requested_u_star_max)),
        Cell::number(&format!(
            "{} (u* {} … {})",
            f.n_points,
            num(f.u_star_min),
            num(f.u_star_max)
        )),
        Cell::text(f.flag.as_deref().unwrap_or("not checked")),
    ];
    // A fit that is no result is shown, greyed, so that a reader sees what was tried.
    if f.flagged() {
        for c in &mut row {
            c.html = format!("<span class=\"flagged\">{}</span>", c.html);
        }
    }
    row
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reading_names_the_base_and_the_drag_magnitude() {
        let mut s = Scenario::default();
        assert_eq!(
            reading(&s),
            "log profile, κ = 0.4 (the natural log), y0 = 0.5; quadratic drag, C_D ρ_f/ρ_p = 0.0667"
        );
        s.fluid.kappa = 0.921;
        s.drag.cd_rho = 0.65;
        assert!(reading(&s).contains("κ = 0.921 (the base-10 reading, 0.4 ln 10)"));
        assert!(reading(&s).ends_with("C_D ρ_f/ρ_p = 0.65"));
        s.fluid.profile = Profile::Parabolic;
        assert_eq!(
            reading(&s),
            "parabolic profile, y0 = 0.5; linear drag, γ = 1"
        );
    }

    #[test]
    fn an_inlined_svg_has_no_prolog_and_no_url() {
        let file = "<?xml version=\"1.0\"?>\n<svg width=\"960\" height=\"640\" viewBox=\"0 0 960 640\" xmlns=\"http://www.w3.org/2000/svg\">\n<text>q</text>\n</svg>\n";
        let s = inline_svg(file);
        assert!(s.starts_with("<svg width=\"960\""), "{s}");
        assert!(!s.contains("http"), "{s}");
        assert!(s.contains("<text>q</text>"));
    }

    #[test]
    fn figures_are_matched_to_their_ensemble_not_to_a_longer_label() {
        assert!(belongs_to("flux_law_log_loglog", "flux_law_", "log"));
        assert!(belongs_to("pdf_log", "pdf_", "log"));
        assert!(!belongs_to("pdf_log_box.width-16", "pdf_", "log_box"));
        assert!(belongs_to(
            "pdf_log_box.width-16",
            "pdf_",
            "log_box.width-16"
        ));
        assert!(!belongs_to("flux_law_logx_linear", "flux_law_", "log"));
        let keys = ["log".to_string(), figures::slug("log;drag.cd_rho=0.2")];
        assert_eq!(
            owner("flux_t_log_drag.cd-rho-0.2_u1", "flux_t_", &keys),
            Some("log_drag.cd-rho-0.2")
        );
        assert_eq!(owner("flux_t_log_u1", "flux_t_", &keys), Some("log"));
        assert_eq!(owner("pdf_parabolic", "pdf_", &keys), None);
    }
}
