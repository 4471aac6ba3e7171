//! `stress_budget`: against u*, the density ratio ρ_f/ρ_p the fixed profile needs for the
//! fluid to have the stress it hands the grains above the bed (`analyze/stress_budget.rs`
//! defines it), one series per ensemble with the seeds' errors, beside each ensemble's own
//! ratio as a row of points. Where the needed ratio lies above the scenario's, the fixed
//! profile gives the grains more momentum than the fluid has.
//!
//! Owns which numbers go into the figure; the drawing is [`draw::point_sets`].

use super::draw::{self, PointSets};
use super::kit::ErrorPoints;
use crate::store::Summary;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// The figure's file stem in `DIR/plots/`.
pub const STEM: &str = "stress_budget";

/// Writes `<out>/stress_budget.svg` and `.png`; `None` where no ensemble has a budget.
pub fn figure(out: &Path, sm: &Summary) -> anyhow::Result<Option<PathBuf>> {
    let drawn: Vec<_> = sm
        .ensembles
        .iter()
        .zip(&sm.stress_budget)
        .filter_map(|(e, b)| b.as_ref().map(|b| (e, b)))
        .collect();
    if drawn.is_empty() {
        return Ok(None);
    }
    // The needed ratio's error is τ_g's, scaled as the ratio is.
    let errors: Vec<Vec<f64>> = drawn
        .iter()
        .map(|(_, b)| {
            b.ratio_needed
                .iter()
                .zip(b.tau_g_bed.iter().zip(&b.tau_g_bed_sem))
                .map(|(r, (t, s))| (r * s / t).abs())
                .collect()
        })
        .collect();
    let stated: Vec<Vec<f64>> = drawn
        .iter()
        .map(|(e, b)| vec![b.density_ratio; e.u_star.len()])
        .collect();
    let zero: Vec<Vec<f64>> = drawn
        .iter()
        .map(|(e, _)| vec![0.0; e.u_star.len()])
        .collect();
    let mut sets = Vec::new();
    for (k, (e, b)) in drawn.iter().enumerate() {
        sets.push((
            format!("{}: ratio needed", e.label),
            ErrorPoints {
                x: &e.u_star,
                y: &b.ratio_needed,
                err: &errors[k],
            },
        ));
        sets.push((
            format!("{}: its rho_f/rho_p", e.label),
            ErrorPoints {
                x: &e.u_star,
                y: &stated[k],
                err: &zero[k],
            },
        ));
    }
    let stem = out.join(STEM);
    draw::point_sets(
        &stem,
        "stress budget: the rho_f/rho_p the fluid needs for the grains above the bed",
        &PointSets {
            x_label: "u*",
            y_label: "tau_g(y_s) / (rho_p tau_hat(y_s))",
            sets,
            markers: Vec::new(),
            log_x: drawn.iter().all(|(e, _)| e.u_star.iter().all(|&u| u > 0.0)),
            log_y: true,
        },
    )
    .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(Some(stem))
}
