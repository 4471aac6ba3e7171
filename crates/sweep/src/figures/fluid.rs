//! The fluid under feedback, per ensemble where the summary holds it (`ensemble/<e>/fluid_*`):
//! `fluid_profile_<e>`, the fed-back fluid speed u_f against height (points with the seeds'
//! standard errors) beside the fixed profile at the same heights (a line in the same
//! colour), one colour per u* (at most six, spread over the grid); and `fluid_surface_<e>`,
//! two panels against u*: the fluid speed at the bed surface beside the fixed profile's at
//! the same height (Owen's hypothesis: the fed-back one stays near its threshold value as u*
//! grows), and the share of the driving stress the grains carry there.

use super::draw::{self, FittedSet, PointSets};
use super::kit::{ErrorPoints, Series};
use super::regimes::spread;
use super::slug;
use crate::store::EnsembleTable;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// Stem prefix of the fluid profile figure.
pub const PROFILE_PREFIX: &str = "fluid_profile_";
/// Stem prefix of the surface figure.
pub const SURFACE_PREFIX: &str = "fluid_surface_";

/// The figures of ensemble `e` (none: the fluid under feedback was not measured).
pub(super) fn figures(out: &Path, e: &EnsembleTable) -> anyhow::Result<Vec<PathBuf>> {
    let f = &e.fluid;
    let n = f.y.len();
    let rows = e.u_star.len();
    if n == 0 || f.u.len() != n * rows || f.surface_u.len() != rows {
        return Ok(Vec::new());
    }
    let picked = spread(rows, 6);
    let labels: Vec<String> = picked
        .iter()
        .map(|&i| format!("u* = {}", e.u_star[i]))
        .collect();
    let sets: Vec<FittedSet> = picked
        .iter()
        .zip(&labels)
        .enumerate()
        .map(|(k, (&i, label))| FittedSet {
            label: format!("{label}, fed back"),
            points: ErrorPoints {
                x: &f.y,
                y: f.row(&f.u, i),
                err: f.row(&f.u_sem, i),
            },
            curve: Some(Series {
                // One legend entry says what the lines are.
                label: if k == 0 {
                    "lines: the fixed profile".into()
                } else {
                    String::new()
                },
                x: &f.y,
                y: f.row(&f.u_fixed, i),
            }),
        })
        .collect();
    let profile = out.join(format!("{PROFILE_PREFIX}{}", slug(&e.label)));
    draw::fitted_sets(
        &profile,
        &format!(
            "fluid speed under feedback (dots) and fixed (lines), {}",
            e.label
        ),
        "height y (l0)",
        "u_f (l0/t0)",
        &sets,
    )
    .with_context(|| format!("plotting {}", profile.display()))?;
    let zeros = vec![0.0; rows];
    let speeds = PointSets {
        x_label: "u* (l0/t0)",
        y_label: "fluid speed at the bed surface (l0/t0)",
        sets: vec![
            (
                "u_f(y_s), fed back".into(),
                ErrorPoints {
                    x: &e.u_star,
                    y: &f.surface_u,
                    err: &f.surface_u_sem,
                },
            ),
            (
                "fixed profile at y_s".into(),
                ErrorPoints {
                    x: &e.u_star,
                    y: &f.surface_u_fixed,
                    err: &zeros,
                },
            ),
        ],
        markers: Vec::new(),
        log_x: false,
        log_y: false,
    };
    let share = PointSets {
        x_label: "u* (l0/t0)",
        y_label: "tau_g(y_s) / tau",
        sets: vec![(
            "grains' share of tau at y_s".into(),
            ErrorPoints {
                x: &e.u_star,
                y: &f.grain_share,
                err: &f.grain_share_sem,
            },
        )],
        markers: Vec::new(),
        log_x: false,
        log_y: false,
    };
    let surface = out.join(format!("{SURFACE_PREFIX}{}", slug(&e.label)));
    draw::point_panels(
        &surface,
        &format!("at the bed surface y_s under feedback, {}", e.label),
        &[
            ("fluid speed (Owen: stays near threshold)", speeds),
            ("share of the driving stress on the grains", share),
        ],
    )
    .with_context(|| format!("plotting {}", surface.display()))?;
    Ok(vec![profile, surface])
}
