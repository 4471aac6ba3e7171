//! `sweep plot`: which figures exist and what data go into them, all read from
//! `summary.h5` (never a second aggregation, so the figures show what the summary holds).
//! The drawing itself is [`draw`].
//!
//! Figures in `DIR/plots/` (each as .svg and .png): `flux_t_<ensemble>_u<u*>` (q(t) of
//! the first seed and the ensemble mean), `flux_law_<ensemble>_loglog` and `_linear`
//! (mean flux against u* with error bars and every fitted law but those flagged as no
//! result, which the title names instead), `pdf_<ensemble>` and `pdf_<ensemble>_log`
//! (ensemble velocity PDF per u*, on a linear and a logarithmic density axis),
//! `flux_t_all_<ensemble>` (q(t) of the first seed at every u* in one
//! figure, log q axis), `split_<ensemble>` (q, q_creep and q_saltation against u*, log–log),
//! `saltation_fraction_<ensemble>` (q_saltation/q against u*, with the saltation onset and
//! the 90 %-saltation u* marked where the grid reaches them) and `segregation_<ensemble>`
//! (steady segregation index against u*); and, for a profile with several ensembles (a
//! `vary` sweep), `sensitivity_<profile>` (each ensemble's headline figures, a panel per
//! figure: threshold, b, n, q at the two reference u*, their ratio, the hop onsets); and
//! `bursts` (the burst rate and the burst flux, l0²/t0, against u*, every ensemble
//! on one pair of panels; none where the summary has no burst tables or no intermittent
//! job); and, for a continuation sweep, `hysteresis_<profile>` (both branches on one
//! q(u*) axis with the two thresholds marked, [`hysteresis`]). `<ensemble>` is the
//! label's file-name form, [`slug`] (`log`, `log_branch-up`, `log_fluid.kappa-0.921`).
//!
//! A summary that is missing, of an older layout, or stale (another definition, or not
//! the jobs finished now) is refused with a one-line error that says to run
//! `sweep aggregate`. A directory without job files at all (the committed
//! `results/NAME/`) is read from its summary alone, if that holds every job.

pub mod bursts;
pub mod dot_panels;
pub mod draw;
mod grain_stress;
pub mod hysteresis;
pub mod symlog;

use crate::analyze::{aggregate, regimes};
use crate::define::expand::{label_choices, label_profile};
use crate::laws::Law;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::{self, headline_col as col, EnsembleTable, FitRecord, HeadlineRow, Summary};
use anyhow::{bail, Context};
use draw::{ErrorPoints, Series};
use std::path::{Path, PathBuf};

/// Stem prefix of the sensitivity figures (`sensitivity_<profile>`).
pub const SENSITIVITY_PREFIX: &str = "sensitivity_";

/// Points per fitted curve.
const CURVE_POINTS: usize = 200;

/// Writes every figure from `DIR/summary.h5`; returns the stems written.
pub fn run(dir: &SweepDir) -> anyhow::Result<Vec<PathBuf>> {
    let summary = current_summary(dir)?;
    let out = dir.plots();
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut stems = Vec::new();
    for e in &summary.ensembles {
        for i in 0..e.u_star.len() {
            stems.push(flux_time(&out, e, i)?);
        }
    }
    for e in &summary.ensembles {
        stems.extend(flux_laws(&out, e, &summary.fits)?);
        stems.extend(pdf_figures(&out, e)?);
        stems.push(flux_time_all(&out, e)?);
        stems.extend(regime_figures(&out, e)?);
        stems.extend(grain_stress::figure(&out, e)?);
    }
    stems.extend(sensitivity_figures(&out, &summary.headline)?);
    stems.extend(bursts::figure(&out, &summary)?);
    stems.extend(hysteresis::figures(&out, &summary)?);
    Ok(stems)
}

/// `sensitivity_<profile>`: the headline figures of every ensemble of a profile that has
/// more than one, a panel per figure, the base (or first) ensemble on top with a guide
/// at its value.
fn sensitivity_figures(out: &Path, rows: &[HeadlineRow]) -> anyhow::Result<Vec<PathBuf>> {
    let mut profiles: Vec<&str> = rows.iter().map(|r| label_profile(&r.ensemble)).collect();
    profiles.dedup();
    let mut stems = Vec::new();
    for profile in profiles {
        let mut mine: Vec<&HeadlineRow> = rows
            .iter()
            .filter(|r| label_profile(&r.ensemble) == profile)
            .collect();
        if mine.len() < 2 {
            continue;
        }
        // The base ensemble first: the guide of every panel is its value.
        mine.sort_by_key(|r| r.ensemble != profile);
        let labels: Vec<String> = mine.iter().map(|r| choice_label(&r.ensemble)).collect();
        let stem = out.join(format!("{SENSITIVITY_PREFIX}{profile}"));
        let title = format!("What each choice does: {profile} profile, one change at a time");
        dot_panels::dot_panels(&stem, &title, &labels, &sensitivity_panels(&mine), 4)?;
        stems.push(stem);
    }
    Ok(stems)
}

/// An ensemble's label without its profile, JSON punctuation dropped: `drag.cd_rho=0.2`,
/// `drag=law:empirical,density_ratio:0.377`; the profile alone reads `base`.
pub fn choice_label(ensemble: &str) -> String {
    match label_choices(ensemble) {
        None => "base".into(),
        Some(rest) => rest.replace(['"', '{', '}'], "").replace(';', ", "),
    }
}

fn sensitivity_panels(rows: &[&HeadlineRow]) -> Vec<dot_panels::Panel> {
    let series = |label: &str, at: usize| dot_panels::DotSeries {
        label: label.into(),
        value: rows.iter().map(|r| r.values[at]).collect(),
        err: rows.iter().map(|r| r.values[at + 1]).collect(),
    };
    let (middle, half): (Vec<f64>, Vec<f64>) = rows
        .iter()
        .map(|r| bracket(r.values[col::LAST_RESTING], r.values[col::FIRST_MOVING]))
        .unzip();
    let bracket = dot_panels::DotSeries {
        label: "grid: last resting to first moving".into(),
        value: middle,
        err: half,
    };
    let at = |k: usize| rows.first().map_or(f64::NAN, |r| r.values[k]);
    let panel = |title: String, series| dot_panels::Panel { title, series };
    vec![
        panel(
            "threshold u*".into(),
            vec![
                bracket,
                series("shifted quadratic u_t", col::U_T_SHIFTED),
                series("power law u_t", col::U_T_POWER),
            ],
        ),
        panel(
            "shifted quadratic b".into(),
            vec![series("b", col::B_SHIFTED)],
        ),
        panel(
            "power-law exponent n".into(),
            vec![series("n", col::N_POWER)],
        ),
        panel(
            format!("q_sat at u* = {}", at(col::Q_LOW)),
            vec![series("q", col::Q_LOW + 1)],
        ),
        panel(
            format!("q_sat at u* = {}", at(col::Q_HIGH)),
            vec![series("q", col::Q_HIGH + 1)],
        ),
        panel(
            format!("q({}) / q({})", at(col::Q_HIGH), at(col::Q_LOW)),
            vec![series("ratio", col::Q_RATIO)],
        ),
        panel(
            "hop saltation onset u*".into(),
            vec![
                series("by flux", col::HOP_ONSET),
                series("by number", col::HOP_ONSET_BY_NUMBER),
            ],
        ),
    ]
}

/// Middle and half-width of the grid bracket [last resting, first moving]; the first
/// moving u* alone when nothing below it rests.
fn bracket(resting: f64, moving: f64) -> (f64, f64) {
    if resting.is_finite() {
        ((resting + moving) / 2.0, (moving - resting) / 2.0)
    } else {
        (moving, f64::NAN)
    }
}

/// Reads `DIR/summary.h5` and checks that it describes the directory as it is now.
pub fn current_summary(dir: &SweepDir) -> anyhow::Result<Summary> {
    let expanded = sweep_dir::load(dir)?;
    let path = dir.summary();
    let root = dir.root.display();
    if !path.exists() {
        bail!(
            "{}: no summary yet; run `sweep aggregate {root}` first",
            path.display()
        );
    }
    let summary = store::read_summary(&path)
        .map_err(|e| anyhow::anyhow!("{e}; run `sweep aggregate {root}` to rewrite it"))?;
    if summary.fingerprint != expanded.fingerprint {
        bail!(
            "{} is stale: it was aggregated from another definition (fingerprint {:.12}, sweep.json has {:.12}); run `sweep aggregate {root}`",
            path.display(),
            summary.fingerprint,
            expanded.fingerprint
        );
    }
    if !dir.jobs_dir().exists() {
        // A published directory (the committed results/NAME/: summary.h5 and sweep.json,
        // no job files): the summary is the record, if it holds every job of the sweep.
        if summary.jobs.job_id.len() as u64 != summary.jobs_total {
            bail!(
                "{} holds {} of {} jobs and {root} has no job files to aggregate again",
                path.display(),
                summary.jobs.job_id.len(),
                summary.jobs_total
            );
        }
        return Ok(summary);
    }
    let mut done: Vec<String> = status::scan(dir, &expanded.jobs)
        .into_iter()
        .filter(|s| s.state == JobState::Done)
        .map(|s| s.id)
        .collect();
    let mut held = summary.jobs.job_id.clone();
    done.sort();
    held.sort();
    if done != held || summary.jobs_total != expanded.jobs.len() as u64 {
        bail!(
            "{} is stale: it holds {} of {} jobs, the directory has {} of {} finished; run `sweep aggregate {root}`",
            path.display(),
            held.len(),
            summary.jobs_total,
            done.len(),
            expanded.jobs.len()
        );
    }
    Ok(summary)
}

/// The file-name form of an ensemble label, used in every figure stem made from an
/// ensemble (and by the report to tell which ensemble a figure belongs to): the profile
/// as it is, then each `vary` choice or branch after a `_`, its key and value in words
/// joined by `-` (`log` → `log`; `log;branch=up` → `log_branch-up`;
/// `log;drag={"density_ratio":0.377,"law":"empirical"}` →
/// `log_drag-density-ratio-0.377-law-empirical`). Within a choice, letters, digits and
/// `.` are kept, a minus sign before a number too, and every other run of characters
/// becomes one `-`; so `_` only ever separates the profile, the choices and what a stem
/// appends (`_u2`, `_linear`).
pub fn slug(label: &str) -> String {
    let mut parts = label.split(';');
    let mut out = words(parts.next().unwrap_or(""));
    for choice in parts {
        out.push('_');
        out.push_str(&words(choice));
    }
    out
}

/// `s` with letters, digits and `.` kept, a minus sign before a digit kept, and every
/// other run of characters turned into one `-` (none at either end).
fn words(s: &str) -> String {
    let chars: Vec<char> = s.chars().collect();
    let mut out = String::new();
    let mut gap = false;
    for (i, &c) in chars.iter().enumerate() {
        let minus = c == '-'
            && chars
                .get(i + 1)
                .is_some_and(|n| n.is_ascii_digit() || *n == '.');
        if c.is_ascii_alphanumeric() || c == '.' || minus {
            if gap && !out.is_empty() {
                out.push('-');
            }
            gap = false;
            out.push(c);
        } else {
            gap = true;
        }
    }
    out
}

fn flux_time(out: &Path, e: &EnsembleTable, i: usize) -> anyhow::Result<PathBuf> {
    let u = e.u_star[i];
    let label = &e.label;
    let stem = out.join(format!("flux_t_{}_u{u}", slug(label)));
    let (t, q_first, q_mean) = e.flux.row(i);
    let series = [
        Series {
            label: format!("seed #{}", e.flux.first_seed[i]),
            x: t,
            y: q_first,
        },
        Series {
            label: format!("mean of {} seeds", e.n_runs[i]),
            x: &t[..q_mean.len()],
            y: q_mean,
        },
    ];
    let title = format!("q(t), {label}, u* = {u}");
    draw::time_series(&stem, &title, "t (t0)", "q", &series)
        .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(stem)
}

fn flux_laws(out: &Path, e: &EnsembleTable, fits: &[FitRecord]) -> anyhow::Result<Vec<PathBuf>> {
    // In the order of docs/model.md's laws, as aggregation reports them. A fit flagged as no
    // result (outside its law's domain) is not drawn; the title names it.
    type LawFits<'a> = Vec<(Law, &'a FitRecord)>;
    let (flagged, fits): (LawFits, LawFits) = Law::ALL
        .into_iter()
        .filter_map(|law| {
            fits.iter()
                .find(|f| f.ensemble == e.label && f.law == law.name())
                .map(|f| (law, f))
        })
        .partition(|(_, f)| f.flagged());
    let not_drawn = if flagged.is_empty() {
        String::new()
    } else {
        let names: Vec<&str> = flagged.iter().map(|(l, _)| l.name()).collect();
        format!("; no result (not drawn): {}", names.join(", "))
    };
    let mut stems = Vec::new();
    for log_log in [true, false] {
        let curves: Vec<(String, Vec<f64>, Vec<f64>)> = fits
            .iter()
            .map(|(law, f)| {
                // Over the points the law was fitted to, never beyond (a law holds
                // over its range, not the whole grid).
                let x = grid(f.u_star_min, f.u_star_max, log_log);
                let y = x.iter().map(|&u| law.eval(&f.values, u)).collect();
                (curve_label(*law, f), x, y)
            })
            .collect();
        let series: Vec<Series> = curves
            .iter()
            .map(|(l, x, y)| Series {
                label: l.clone(),
                x,
                y,
            })
            .collect();
        let points = ErrorPoints {
            x: &e.u_star,
            y: &e.q_mean,
            err: &e.q_sem,
        };
        let kind = if log_log { "loglog" } else { "linear" };
        let stem = out.join(format!("flux_law_{}_{kind}", slug(&e.label)));
        let title = format!("saturated flux against u*, {}{not_drawn}", e.label);
        draw::flux_law(&stem, &title, &points, &series, log_log)
            .with_context(|| format!("plotting {}", stem.display()))?;
        stems.push(stem);
    }
    Ok(stems)
}

/// `cubic (u* <= 1)`: the law, with its range when the definition restricted it.
fn curve_label(law: Law, f: &FitRecord) -> String {
    let (lo, hi) = (f.requested_u_star_min, f.requested_u_star_max);
    if lo.is_finite() || hi.is_finite() {
        format!("{} ({})", law.name(), aggregate::range_text(lo, hi))
    } else {
        law.name().to_string()
    }
}

/// `CURVE_POINTS` abscissae over [lo, hi], geometric on log axes.
fn grid(lo: f64, hi: f64, log: bool) -> Vec<f64> {
    let n = CURVE_POINTS;
    (0..n)
        .map(|i| {
            let f = i as f64 / (n - 1) as f64;
            if log && lo > 0.0 {
                lo * (hi / lo).powf(f)
            } else {
                lo + (hi - lo) * f
            }
        })
        .collect()
}

fn pdf_figures(out: &Path, e: &EnsembleTable) -> anyhow::Result<Vec<PathBuf>> {
    let bins = e.pdf_edges.len().saturating_sub(1);
    let pdfs: Vec<(String, Vec<f64>)> = e
        .u_star
        .iter()
        .enumerate()
        .map(|(i, u)| {
            (
                format!("u* = {u}"),
                e.pdf[i * bins..(i + 1) * bins].to_vec(),
            )
        })
        .collect();
    let stem = out.join(format!("pdf_{}", slug(&e.label)));
    let title = format!("horizontal velocity PDF, {}", e.label);
    draw::pdfs(&stem, &title, &e.pdf_edges, &pdfs)
        .with_context(|| format!("plotting {}", stem.display()))?;
    let log_stem = out.join(format!("pdf_{}_log", slug(&e.label)));
    draw::pdfs_log(&log_stem, &title, &e.pdf_edges, &pdfs)
        .with_context(|| format!("plotting {}", log_stem.display()))?;
    Ok(vec![stem, log_stem])
}

/// q(t) of the first seed at every u* of the ensemble, in one figure.
fn flux_time_all(out: &Path, e: &EnsembleTable) -> anyhow::Result<PathBuf> {
    let rows: Vec<(&[f64], &[f64])> = (0..e.u_star.len())
        .map(|i| {
            let (t, q, _) = e.flux.row(i);
            (t, q)
        })
        .collect();
    let series: Vec<Series> = rows
        .iter()
        .zip(&e.u_star)
        .map(|((t, q), u)| Series {
            label: format!("u* = {u}"),
            x: t,
            y: q,
        })
        .collect();
    let stem = out.join(format!("flux_t_all_{}", slug(&e.label)));
    let title = format!("q(t) at every u*, first seed, {}", e.label);
    draw::time_series_by_parameter(&stem, &title, "t (t0)", "q", &series, true)
        .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(stem)
}

/// With its error, or "not reached" where the grid does not reach it.
fn marker_label(name: &str, u: f64, err: f64) -> String {
    if !u.is_finite() {
        format!("{name}: not reached")
    } else if err.is_finite() && err >= 0.01 {
        format!("{name}: u* = {u:.3} ± {err:.2}")
    } else if err.is_finite() {
        // Two decimals would print a small error as 0.00.
        format!("{name}: u* = {u:.4} ± {err:.1e}")
    } else {
        format!("{name}: u* = {u:.3}")
    }
}

/// The flux split, the saltation share by flux and by number (every split on one axis),
/// the segregation index against u*, and the hop classes' height densities.
fn regime_figures(out: &Path, e: &EnsembleTable) -> anyhow::Result<Vec<PathBuf>> {
    let seg = &e.regimes;
    let label = slug(&e.label);
    let zeros = vec![0.0; e.u_star.len()];
    let mut stems = Vec::new();
    let mut draw_one = |name: &str, title: String, p: draw::PointSets| -> anyhow::Result<()> {
        let stem = out.join(format!("{name}_{label}"));
        draw::point_sets(&stem, &title, &p)
            .with_context(|| format!("plotting {}", stem.display()))?;
        stems.push(stem);
        Ok(())
    };
    let splits = regimes::splits(&e.regimes, e.u_star.len());
    let mut flux_sets = vec![(
        "q (all)".into(),
        ErrorPoints {
            x: &e.u_star,
            y: &e.q_mean,
            err: &e.q_sem,
        },
    )];
    for (name, split) in &splits {
        flux_sets.push((
            format!("q_creep, {name}"),
            ErrorPoints {
                x: &e.u_star,
                y: &split.q_creep_mean,
                err: &split.q_creep_sem,
            },
        ));
        flux_sets.push((
            format!("q_saltation, {name}"),
            ErrorPoints {
                x: &e.u_star,
                y: &split.q_saltation_mean,
                err: &split.q_saltation_sem,
            },
        ));
    }
    draw_one(
        "split",
        format!("flux split: creep and saltation, {}", e.label),
        draw::PointSets {
            x_label: "u*",
            y_label: "mean saturated flux",
            sets: flux_sets,
            markers: Vec::new(),
            log_x: true,
            log_y: true,
        },
    )?;
    for by in [ShareBy::Flux, ShareBy::Number] {
        let (sets, markers) = share_sets(e, &splits, by, &zeros);
        if sets.is_empty() {
            continue; // a summary aggregated before shares by number existed
        }
        let missing: Vec<String> = markers
            .iter()
            .filter(|m| !m.1.is_finite())
            .map(|m| m.0.split(':').next().unwrap_or("").to_string())
            .collect();
        let note = if missing.is_empty() {
            String::new()
        } else {
            format!(" (not reached: {})", missing.join("; "))
        };
        draw_one(
            by.stem(),
            format!("{}, {}{note}", by.title(), e.label),
            draw::PointSets {
                x_label: "u*",
                y_label: by.y_label(),
                sets,
                markers,
                log_x: true,
                log_y: false,
            },
        )?;
    }
    draw_one(
        "segregation",
        format!("steady segregation index, {}", e.label),
        draw::PointSets {
            x_label: "u*",
            y_label: "(mean height large - small) / mean d",
            sets: vec![(
                "ensemble mean ± standard error".into(),
                ErrorPoints {
                    x: &e.u_star,
                    y: &seg.segregation_mean,
                    err: &seg.segregation_sem,
                },
            )],
            markers: Vec::new(),
            log_x: true,
            log_y: false,
        },
    )?;
    stems.extend(class_density_figure(out, e)?);
    stems.extend(pdf_height_figures(out, e)?);
    Ok(stems)
}

/// Which count a saltation share is of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ShareBy {
    Flux,
    Number,
}

impl ShareBy {
    fn stem(self) -> &'static str {
        match self {
            ShareBy::Flux => "saltation_fraction",
            ShareBy::Number => "saltating_share",
        }
    }
    fn title(self) -> &'static str {
        match self {
            ShareBy::Flux => "saltation share of the flux, q_saltation / q",
            ShareBy::Number => "saltation share of the moving grains, by number",
        }
    }
    fn y_label(self) -> &'static str {
        match self {
            ShareBy::Flux => "q_saltation / q",
            ShareBy::Number => "saltating / moving grains",
        }
    }
}

/// Labelled point sets, as [`draw::PointSets`] takes them.
type LabelledSets<'a> = Vec<(String, ErrorPoints<'a>)>;

/// Each split's share curve and its two marked u* (onset, 90 %), by flux or by number.
fn share_sets<'a>(
    e: &'a EnsembleTable,
    splits: &[(&'static str, &'a store::SplitTable)],
    by: ShareBy,
    zeros: &'a [f64],
) -> (LabelledSets<'a>, Vec<(String, f64)>) {
    let mut sets = Vec::new();
    let mut markers = Vec::new();
    for (name, t) in splits {
        let (y, err, onset, all, first) = match by {
            ShareBy::Flux => (
                &t.saltation_fraction,
                zeros,
                (t.saltation_onset_u_star, t.saltation_onset_u_star_err),
                (t.all_saltating_u_star, t.all_saltating_u_star_err),
                "onset",
            ),
            ShareBy::Number => (
                &t.share_mean,
                t.share_sem.as_slice(),
                (t.onset_by_number_u_star, t.onset_by_number_u_star_err),
                (t.all_by_number_u_star, t.all_by_number_u_star_err),
                "half",
            ),
        };
        if y.len() != e.u_star.len() {
            continue;
        }
        let err = if err.len() == y.len() { err } else { zeros };
        sets.push((
            name.to_string(),
            ErrorPoints {
                x: &e.u_star,
                y,
                err,
            },
        ));
        for (what, (u, du)) in [(first, onset), ("90 %", all)] {
            markers.push((marker_label(&format!("{what}, {name}"), u, du), u));
        }
    }
    (sets, markers)
}

/// Number density of creeping and of saltating grains (hop split) against height, one
/// curve per u* (at most six, spread over the grid): where the saltons are.
fn class_density_figure(out: &Path, e: &EnsembleTable) -> anyhow::Result<Option<PathBuf>> {
    let r = &e.regimes;
    let bins = r.density_y_edges.len().saturating_sub(1);
    if bins == 0 || r.hop_density[1].len() != bins * e.u_star.len() {
        return Ok(None);
    }
    let y: Vec<f64> = r
        .density_y_edges
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .collect();
    let zeros = vec![0.0; bins];
    let mut sets = Vec::new();
    for i in spread(e.u_star.len(), 6) {
        for (class, c) in [("creep", 1), ("saltation", 2)] {
            sets.push((
                format!("{class}, u* = {}", e.u_star[i]),
                ErrorPoints {
                    x: &y,
                    y: &r.hop_density[c][i * bins..(i + 1) * bins],
                    err: &zeros,
                },
            ));
        }
    }
    let stem = out.join(format!("class_density_{}", slug(&e.label)));
    draw::point_sets(
        &stem,
        &format!(
            "number density of creeping and saltating grains (hops) against height, {}",
            e.label
        ),
        &draw::PointSets {
            x_label: "height y (l0)",
            y_label: "grains per l0^2",
            sets,
            markers: Vec::new(),
            log_x: false,
            log_y: true,
        },
    )
    .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(Some(stem))
}

/// The velocity PDF per height bin at three u* (the lowest, the middle and the largest of
/// the grid), one figure each, on a logarithmic density axis.
fn pdf_height_figures(out: &Path, e: &EnsembleTable) -> anyhow::Result<Vec<PathBuf>> {
    let r = &e.regimes;
    let heights = r.pdf_height_edges.len().saturating_sub(1);
    let bins = e.pdf_edges.len().saturating_sub(1);
    if heights < 2 || r.pdf_by_height.len() != e.u_star.len() * heights * bins {
        return Ok(Vec::new());
    }
    let v: Vec<f64> = e
        .pdf_edges
        .windows(2)
        .map(|w| 0.5 * (w[0] + w[1]))
        .collect();
    let zeros = vec![0.0; bins];
    let mut stems = Vec::new();
    for i in spread(e.u_star.len(), 3) {
        let block = &r.pdf_by_height[i * heights * bins..(i + 1) * heights * bins];
        let sets = (0..heights)
            .filter(|h| block[h * bins..(h + 1) * bins].iter().any(|&p| p > 0.0))
            .map(|h| {
                (
                    format!(
                        "y in [{}, {})",
                        r.pdf_height_edges[h],
                        r.pdf_height_edges[h + 1]
                    ),
                    ErrorPoints {
                        x: &v,
                        y: &block[h * bins..(h + 1) * bins],
                        err: &zeros,
                    },
                )
            })
            .collect();
        let stem = out.join(format!("pdf_height_{}_u{}", slug(&e.label), e.u_star[i]));
        draw::point_sets(
            &stem,
            &format!(
                "velocity PDF by height (share of all samples), {} at u* = {}",
                e.label, e.u_star[i]
            ),
            &draw::PointSets {
                x_label: "v_x (l0/t0)",
                y_label: "density",
                sets,
                markers: Vec::new(),
                log_x: false,
                log_y: true,
            },
        )
        .with_context(|| format!("plotting {}", stem.display()))?;
        stems.push(stem);
    }
    Ok(stems)
}

/// At most `k` indices of `0..n`, spread evenly, first and last included.
fn spread(n: usize, k: usize) -> Vec<usize> {
    if n <= k {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..k).map(|j| j * (n - 1) / (k - 1)).collect();
    v.dedup();
    v
}

#[cfg(test)]
mod tests {
    use super::slug;

    #[test]
    fn an_ensemble_label_becomes_a_slug_that_reads_as_words() {
        // A profile alone is its own name: the simple stems stay as they were.
        assert_eq!(slug("log"), "log");
        assert_eq!(slug("parabolic"), "parabolic");
        assert_eq!(slug("log;branch=up"), "log_branch-up");
        assert_eq!(slug("log;drag.cd_rho=0.2"), "log_drag.cd-rho-0.2");
        assert_eq!(
            slug(r#"log;drag={"density_ratio":0.377,"law":"empirical"}"#),
            "log_drag-density-ratio-0.377-law-empirical"
        );
        // Two choices, a negative value and a list.
        assert_eq!(
            slug("log;fluid.y0=-0.5;grains.init.layers=12"),
            "log_fluid.y0--0.5_grains.init.layers-12"
        );
        assert_eq!(slug("log;box.width=[16,32]"), "log_box.width-16-32");
        // Nothing a file system or a shell treats specially survives.
        let s = slug(r#"log;a/b="c d"*?"#);
        assert!(
            s.chars()
                .all(|c| c.is_ascii_alphanumeric() || "._-".contains(c)),
            "{s}"
        );
    }
}
