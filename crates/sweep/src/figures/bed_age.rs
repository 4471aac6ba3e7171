//! `bed_age_<e>`: q by bed age, the window means ± their standard error over the fresh
//! seeds at each window's mean age, one colour per u*, with the curve of the u*'s
//! preferred decay form (lowest χ²/dof) over the windows' span. None where the summary
//! has no windows of bed age (the definition has no `bed_age`).

use super::draw::{self, FittedSet};
use super::kit::{ErrorPoints, Series};
use super::{slug, CURVE_POINTS};
use crate::decay::DecayForm;
use crate::store::{BedAgeFit, BedAgeTables, BedAgeWindow, Summary};
use anyhow::Context;
use std::path::{Path, PathBuf};

/// Stem prefix of the figures, for the report.
pub const PREFIX: &str = "bed_age_";

/// One figure per ensemble that has windows of bed age.
pub(super) fn figures(out: &Path, summary: &Summary) -> anyhow::Result<Vec<PathBuf>> {
    let Some(t) = &summary.bed_age else {
        return Ok(Vec::new());
    };
    let mut stems = Vec::new();
    for e in &summary.ensembles {
        if let Some(stem) = figure(out, t, &e.label)? {
            stems.push(stem);
        }
    }
    Ok(stems)
}

/// A u*'s columns: ages, q, errors, and its preferred curve (ages, q, the form's name).
struct Point {
    u_star: f64,
    age: Vec<f64>,
    q: Vec<f64>,
    err: Vec<f64>,
    curve: Option<(Vec<f64>, Vec<f64>, &'static str)>,
}

fn figure(out: &Path, t: &BedAgeTables, label: &str) -> anyhow::Result<Option<PathBuf>> {
    let rows: Vec<&BedAgeWindow> = t.windows.iter().filter(|w| w.ensemble == label).collect();
    if rows.is_empty() {
        return Ok(None);
    }
    let mut u_stars: Vec<f64> = rows.iter().map(|w| w.u_star).collect();
    u_stars.dedup();
    let points: Vec<Point> = u_stars
        .into_iter()
        .map(|u| point(t, label, u, &rows))
        .collect();
    let sets: Vec<FittedSet> = points
        .iter()
        .map(|p| FittedSet {
            label: match &p.curve {
                Some((_, _, form)) => format!("u* = {}, line: {form}", p.u_star),
                None => format!("u* = {}", p.u_star),
            },
            points: ErrorPoints {
                x: &p.age,
                y: &p.q,
                err: &p.err,
            },
            curve: p.curve.as_ref().map(|(x, y, _)| Series {
                label: String::new(),
                x,
                y,
            }),
        })
        .collect();
    let stem = out.join(format!("{PREFIX}{}", slug(label)));
    let title = format!("q by bed age, {label}: window means ± sem, preferred decay form");
    draw::fitted_sets(
        &stem,
        &title,
        "bed age t (t0), the windows' mean",
        "q",
        &sets,
    )
    .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(Some(stem))
}

fn point(t: &BedAgeTables, label: &str, u: f64, rows: &[&BedAgeWindow]) -> Point {
    let mine: Vec<&&BedAgeWindow> = rows
        .iter()
        .filter(|w| w.u_star.to_bits() == u.to_bits())
        .collect();
    let preferred = t
        .fits
        .iter()
        .find(|f| f.ensemble == label && f.u_star.to_bits() == u.to_bits() && f.preferred);
    let span = (
        mine.iter()
            .map(|w| w.age_mean)
            .fold(f64::INFINITY, f64::min),
        mine.iter()
            .map(|w| w.age_hi)
            .fold(f64::NEG_INFINITY, f64::max),
    );
    Point {
        u_star: u,
        age: mine.iter().map(|w| w.age_mean).collect(),
        q: mine.iter().map(|w| w.q_mean).collect(),
        err: mine.iter().map(|w| w.q_sem).collect(),
        curve: preferred.and_then(|f| curve(f, span)),
    }
}

/// The form of `f` over `(from, to)`, [`CURVE_POINTS`] points.
fn curve(f: &BedAgeFit, (from, to): (f64, f64)) -> Option<(Vec<f64>, Vec<f64>, &'static str)> {
    let form = DecayForm::from_name(&f.form)?;
    if !(from.is_finite() && to > from) {
        return None;
    }
    let x: Vec<f64> = (0..CURVE_POINTS)
        .map(|i| from + (to - from) * i as f64 / (CURVE_POINTS - 1) as f64)
        .collect();
    let y = x.iter().map(|&t| form.eval(&f.values, t)).collect();
    Some((x, y, form.name()))
}
