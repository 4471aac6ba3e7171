//! `bursts`: the bursts in q(t) against u*, in two panels, the burst rate (per t0) and the
//! burst flux (the transport the bursts carry per t0, l0²/t0: `analyze/bursts.rs`, which
//! has the rule and defines both), one series per ensemble with the seeds' standard
//! errors as bars. Drawn from the summary's burst tables.
//!
//! Owns which numbers go into the figure and when there is none; the drawing is
//! [`draw::point_panels`].

use super::draw::{self, PointSets};
use super::kit::ErrorPoints;
use crate::store::summary::BurstTables;
use crate::store::Summary;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// The figure's file stem in `DIR/plots/`.
pub const STEM: &str = "bursts";

/// The burst tables of `sm` if they can be drawn, else why not (for the report's note).
pub fn drawable(sm: &Summary) -> Result<&BurstTables, &'static str> {
    let b = sm.bursts.as_ref().ok_or(
        "this summary was aggregated before bursts were found (run `sweep aggregate` to add them)",
    )?;
    if !b.jobs.intermittent.contains(&1) {
        return Err("no job is intermittent (no job has a sample after the settle time)");
    }
    Ok(b)
}

/// Writes `<out>/bursts.svg` and `.png`; `None` where [`drawable`] says there is nothing.
pub fn figure(out: &Path, sm: &Summary) -> anyhow::Result<Option<PathBuf>> {
    let Ok(b) = drawable(sm) else {
        return Ok(None);
    };
    // A log u* axis as on the other figures against u*, unless the grid reaches 0.
    let log_x = sm
        .ensembles
        .iter()
        .all(|e| e.u_star.iter().all(|&u| u > 0.0));
    // A summary aggregated before the burst flux has none: its points are NaN (not drawn).
    let nan: Vec<Vec<f64>> = sm
        .ensembles
        .iter()
        .map(|e| vec![f64::NAN; e.u_star.len()])
        .collect();
    let sets = |pick: fn(&crate::store::summary::BurstPoints) -> (&[f64], &[f64])| {
        sm.ensembles
            .iter()
            .zip(&b.ensembles)
            .enumerate()
            .map(|(i, (e, p))| {
                let (y, err) = pick(p);
                (
                    e.label.clone(),
                    ErrorPoints {
                        x: &e.u_star,
                        y: or_nan(y, &nan[i]),
                        err: or_nan(err, &nan[i]),
                    },
                )
            })
            .collect::<Vec<_>>()
    };
    let panel = |y_label, sets| PointSets {
        x_label: "u*",
        y_label,
        sets,
        markers: Vec::new(),
        log_x,
        log_y: false,
    };
    // An upgraded summary knows the burst flux of each u*'s first seed alone.
    let partial = b.ensembles.iter().any(|p| {
        p.burst_flux_n
            .iter()
            .zip(&p.n_intermittent)
            .any(|(n, i)| n < i)
    });
    let flux_caption = if partial {
        "flux carried by bursts (first seed only)"
    } else {
        "flux carried by bursts"
    };
    let panels = [
        (
            "burst rate",
            panel("bursts per t0", sets(|p| (&p.rate_mean, &p.rate_sem))),
        ),
        (
            flux_caption,
            panel(
                "Σ q Δt in bursts / time (l0²/t0)",
                sets(|p| (&p.burst_flux_mean, &p.burst_flux_sem)),
            ),
        ),
    ];
    let stem = out.join(STEM);
    let title = format!(
        "bursts in q(t): {}, intermittent seeds",
        crate::analyze::bursts::rule_text(b)
    );
    draw::point_panels(&stem, &title, &panels)
        .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(Some(stem))
}

/// `v`, or `nan` where `v` is empty (a column the summary predates).
fn or_nan<'a>(v: &'a [f64], nan: &'a [f64]) -> &'a [f64] {
    if v.is_empty() {
        nan
    } else {
        v
    }
}
