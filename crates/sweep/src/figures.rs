//! `sweep plot`: which figures exist and what data go into them. The drawing itself is
//! [`crate::plot`].
//!
//! Figures in `DIR/plots/` (each as .svg and .png): `flux_t_<ensemble>_u<u*>` (q(t) of
//! the first seed and the ensemble mean), `flux_law_<ensemble>_loglog` and `_linear`
//! (mean flux against u* with error bars and every fitted law), `pdf_<ensemble>`
//! (ensemble velocity PDF per u*).

use crate::aggregate::{self, Aggregate};
use crate::layout::SweepDir;
use crate::plot::{self, ErrorPoints, Series};
use crate::store::{EnsembleTable, JobRecord};
use anyhow::Context;
use std::path::{Path, PathBuf};

/// Points per fitted curve.
const CURVE_POINTS: usize = 200;

/// Writes every figure; returns the stems written.
pub fn run(dir: &SweepDir) -> anyhow::Result<Vec<PathBuf>> {
    let agg = aggregate::compute(dir)?;
    let out = dir.plots();
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut stems = Vec::new();
    for (label, points) in aggregate::grouped(&agg.records) {
        for (u, rs) in &points {
            stems.push(flux_time(&out, &label, *u, rs)?);
        }
    }
    for e in &agg.summary.ensembles {
        stems.extend(flux_laws(&out, e, &agg)?);
        stems.push(pdf_figure(&out, e)?);
    }
    Ok(stems)
}

/// A file-name-safe form of a label.
fn safe(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._=-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn flux_time(out: &Path, label: &str, u: f64, rs: &[&JobRecord]) -> anyhow::Result<PathBuf> {
    let stem = out.join(format!("flux_t_{}_u{u}", safe(label)));
    let first = rs[0];
    let n = rs.iter().map(|r| r.flux_q.len()).min().unwrap_or(0);
    let mean: Vec<f64> = (0..n)
        .map(|i| rs.iter().map(|r| r.flux_q[i]).sum::<f64>() / rs.len() as f64)
        .collect();
    let series = [
        Series {
            label: format!("seed #{}", first.meta.seed_index),
            x: &first.flux_t,
            y: &first.flux_q,
        },
        Series {
            label: format!("mean of {} seeds", rs.len()),
            x: &first.flux_t[..n],
            y: &mean,
        },
    ];
    let title = format!("q(t), {label}, u* = {u}");
    plot::time_series(&stem, &title, "t (t0)", "q", &series)
        .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(stem)
}

fn flux_laws(out: &Path, e: &EnsembleTable, agg: &Aggregate) -> anyhow::Result<Vec<PathBuf>> {
    let fits: Vec<_> = agg
        .fits
        .iter()
        .filter(|a| a.ensemble == e.label)
        .filter_map(|a| a.result.as_ref().ok().map(|f| (a.law, f)))
        .collect();
    let mut stems = Vec::new();
    for log_log in [true, false] {
        let curves: Vec<(String, Vec<f64>, Vec<f64>)> = fits
            .iter()
            .map(|(law, f)| {
                let x = grid(f.u_star_min, f.u_star_max, log_log);
                let y = x.iter().map(|&u| law.eval(&f.values, u)).collect();
                (law.name().to_string(), x, y)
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
        let stem = out.join(format!("flux_law_{}_{kind}", safe(&e.label)));
        let title = format!("saturated flux against u*, {}", e.label);
        plot::flux_law(&stem, &title, &points, &series, log_log)
            .with_context(|| format!("plotting {}", stem.display()))?;
        stems.push(stem);
    }
    Ok(stems)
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

fn pdf_figure(out: &Path, e: &EnsembleTable) -> anyhow::Result<PathBuf> {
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
    let stem = out.join(format!("pdf_{}", safe(&e.label)));
    let title = format!("horizontal velocity PDF, {}", e.label);
    plot::pdfs(&stem, &title, &e.pdf_edges, &pdfs)
        .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(stem)
}
