//! The figures of the flux splits against u* (`split_<ensemble>`: q, q_creep and
//! q_saltation; `saltation_fraction_<ensemble>` and `saltating_share_<ensemble>`: the
//! saltation share by flux and by number, with the onset and the 90 % u* marked;
//! `segregation_<ensemble>`), and the height profiles of the hop classes
//! (`class_density_<ensemble>`, `pdf_height_<ensemble>_u<u*>`), read from the summary's
//! regime tables.
//!
//! Owns which numbers go into these figures; the splits are
//! [`crate::analyze::regimes`]'s, the drawing [`draw::point_sets`].

use super::draw::{self, PointSets};
use super::kit::marks::bin_centres;
use super::kit::ErrorPoints;
use super::slug;
use crate::analyze::regimes;
use crate::store::{self, EnsembleTable};
use anyhow::Context;
use std::path::{Path, PathBuf};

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
pub fn figures(out: &Path, e: &EnsembleTable) -> anyhow::Result<Vec<PathBuf>> {
    let seg = &e.regimes;
    let label = slug(&e.label);
    let zeros = vec![0.0; e.u_star.len()];
    let mut stems = Vec::new();
    let mut draw_one = |name: &str, title: String, p: PointSets| -> anyhow::Result<()> {
        stems.push(figure(out.join(format!("{name}_{label}")), &title, &p)?);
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
        PointSets {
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
            PointSets {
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
        PointSets {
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

/// Labelled point sets, as [`PointSets`] takes them.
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
    let y = bin_centres(&r.density_y_edges);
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
    let stem = figure(
        stem,
        &format!(
            "number density of creeping and saltating grains (hops) against height, {}",
            e.label
        ),
        &PointSets {
            x_label: "height y (l0)",
            y_label: "grains per l0^2",
            sets,
            markers: Vec::new(),
            log_x: false,
            log_y: true,
        },
    )?;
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
    let v = bin_centres(&e.pdf_edges);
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
        let stem = figure(
            stem,
            &format!(
                "velocity PDF by height (share of all samples), {} at u* = {}",
                e.label, e.u_star[i]
            ),
            &PointSets {
                x_label: "v_x (l0/t0)",
                y_label: "density",
                sets,
                markers: Vec::new(),
                log_x: false,
                log_y: true,
            },
        )?;
        stems.push(stem);
    }
    Ok(stems)
}

/// Draws `p` to `stem`; returns the stem.
fn figure(stem: PathBuf, title: &str, p: &PointSets) -> anyhow::Result<PathBuf> {
    draw::point_sets(&stem, title, p).with_context(|| format!("plotting {}", stem.display()))?;
    Ok(stem)
}

/// At most `k` indices of `0..n`, spread evenly, first and last included.
pub(super) fn spread(n: usize, k: usize) -> Vec<usize> {
    if n <= k {
        return (0..n).collect();
    }
    let mut v: Vec<usize> = (0..k).map(|j| j * (n - 1) / (k - 1)).collect();
    v.dedup();
    v
}
