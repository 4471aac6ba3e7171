//! `sweep plot`: which figures exist and what data go into them, all read from
//! `summary.h5` (never a second aggregation, so the figures show what the summary holds).
//!
//! Three layers: this module and its siblings say which figures there are and what goes
//! into each (here the per-ensemble q(t), flux-law and PDF figures; [`regimes`],
//! [`sensitivity`], [`bursts`], [`stress_budget`], [`hysteresis`], [`bed_age`]); [`draw`] has the figure kinds (lines,
//! points, the flux law, dot panels), one module each; [`kit`] is the plotting kit they
//! are drawn with (axes, scales, colours, legend, the one drawing path, SVG and PNG).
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
//! (steady segregation index against u*), [`regimes`]; and, for a profile with several ensembles (a
//! `vary` sweep), `sensitivity_<profile>` (each ensemble's headline figures, a panel per
//! figure: threshold, b, n, q at the two reference u*, their ratio, the hop onsets,
//! [`sensitivity`]); and `bursts` (the burst rate and the burst flux, l0²/t0, against u*, every ensemble
//! on one pair of panels; none where the summary has no burst tables or no intermittent
//! job, [`bursts`]); `stress_budget` (the density ratio the fixed profile needs for the fluid
//! to have the stress the grains above the bed take, against u*, beside each ensemble's own
//! ratio; none where no ensemble measured τ_g and the densities, [`stress_budget`]); and, for a continuation sweep, `hysteresis_<profile>` (both branches on one
//! q(u*) axis with the two thresholds marked, [`hysteresis`]); and, for a definition with
//! `bed_age`, `bed_age_<ensemble>` (the window means of q by bed age per u*, with each
//! u*'s preferred decay form, [`bed_age`]); and, with fluid feedback on,
//! `fluid_profile_<ensemble>` and `fluid_surface_<ensemble>` (u_f(y) beside the fixed
//! profile per u*; the fluid speed and the grains' share of τ at the bed surface against
//! u*, [`fluid`]). `<ensemble>` is the
//! label's file-name form, [`slug`] (`log`, `log_branch-up`, `log_fluid.kappa-0.921`).
//!
//! A summary that is missing, of an older layout, or stale (another definition, or not
//! the jobs finished now) is refused with a one-line error that says to run
//! `sweep aggregate`. A directory without job files at all (the committed
//! `results/NAME/`) is read from its summary alone, if that holds every job.

pub mod bed_age;
pub mod bursts;
pub mod draw;
pub mod fluid;
mod grain_stress;
pub mod hysteresis;
pub mod kit;
pub mod regimes;
pub mod sensitivity;
pub mod stress_budget;

use crate::analyze::aggregate;
use crate::laws::Law;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::{self, SweepDir};
use crate::store::{self, EnsembleTable, FitRecord, Summary};
use anyhow::{bail, Context};
use kit::{ErrorPoints, Series};
use std::path::{Path, PathBuf};

/// Stem prefix of the sensitivity figures, for the report.
pub use sensitivity::PREFIX as SENSITIVITY_PREFIX;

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
        stems.extend(regimes::figures(&out, e)?);
        stems.extend(grain_stress::figure(&out, e)?);
        stems.extend(fluid::figures(&out, e)?);
    }
    stems.extend(sensitivity::figures(&out, &summary.headline)?);
    stems.extend(bursts::figure(&out, &summary)?);
    stems.extend(stress_budget::figure(&out, &summary)?);
    stems.extend(hysteresis::figures(&out, &summary)?);
    stems.extend(bed_age::figures(&out, &summary)?);
    Ok(stems)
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
    draw::pdfs(&stem, &title, &e.pdf_edges, &pdfs, false)
        .with_context(|| format!("plotting {}", stem.display()))?;
    let log_stem = out.join(format!("pdf_{}_log", slug(&e.label)));
    draw::pdfs(&log_stem, &title, &e.pdf_edges, &pdfs, true)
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
