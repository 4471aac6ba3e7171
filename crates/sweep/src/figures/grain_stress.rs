//! `grain_stress_<e>`: the grain-borne shear stress τ_g against height, one curve per u*
//! (at most six, spread over the grid), with the seeds' standard errors. Where τ_g at the
//! bed approaches the fluid's stress, the fixed profile gives the grains all the momentum
//! the fluid has (docs/model.md, *Observables*).

use super::draw::{self, PointSets};
use super::kit::ErrorPoints;
use super::regimes::spread;
use super::slug;
use crate::store::EnsembleTable;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// The figure of ensemble `e` (`None`: τ_g was not measured).
pub(super) fn figure(out: &Path, e: &EnsembleTable) -> anyhow::Result<Option<PathBuf>> {
    let r = &e.regimes;
    let bins = r.grain_stress_y_edges.len().saturating_sub(1);
    if bins == 0 || r.grain_stress_tau.len() != bins * e.u_star.len() {
        return Ok(None);
    }
    let y = &r.grain_stress_y_edges[..bins];
    let sets = spread(e.u_star.len(), 6)
        .into_iter()
        .map(|i| {
            (
                format!("u* = {}", e.u_star[i]),
                ErrorPoints {
                    x: y,
                    y: &r.grain_stress_tau[i * bins..(i + 1) * bins],
                    err: &r.grain_stress_tau_sem[i * bins..(i + 1) * bins],
                },
            )
        })
        .collect();
    let stem = out.join(format!("grain_stress_{}", slug(&e.label)));
    draw::point_sets(
        &stem,
        &format!(
            "grain-borne shear stress: drag on the grains above each height per unit width, {}",
            e.label
        ),
        &PointSets {
            x_label: "height y (l0)",
            y_label: "tau_g (l0/t0^2, unit grain mass)",
            sets,
            markers: Vec::new(),
            log_x: false,
            log_y: false,
        },
    )
    .with_context(|| format!("plotting {}", stem.display()))?;
    Ok(Some(stem))
}
