//! `hysteresis_<profile>`: a continuation sweep's branches on one q(u*) axis, the mean
//! saturated flux of each branch ensemble (`log;branch=up`, `log;branch=down`, and a
//! `steady` start's lead-in) with the seeds' standard errors as bars, and the two
//! thresholds (where the up branch leaves zero, where the down branch reaches it) as
//! vertical markers. One figure per profile that has branches; none without continuation.
//!
//! Owns which numbers go into the figure; the thresholds are
//! [`crate::analyze::thresholds`]'s, the drawing [`draw::point_sets`].

use super::draw::{self, PointSets};
use super::kit::ErrorPoints;
use crate::define::expand::label_profile;
use crate::define::Branch;
use crate::store::Summary;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// Stem prefix of the figures in `DIR/plots/` (`hysteresis_<profile>`).
pub const PREFIX: &str = "hysteresis_";

/// Writes one figure per profile with branch ensembles; returns their stems.
pub fn figures(out: &Path, sm: &Summary) -> anyhow::Result<Vec<PathBuf>> {
    let mut profiles: Vec<&str> = sm
        .ensembles
        .iter()
        .filter(|e| Branch::of_label(&e.label).is_some())
        .map(|e| label_profile(&e.label))
        .collect();
    profiles.dedup();
    let mut stems = Vec::new();
    for profile in profiles {
        let branches: Vec<_> = sm
            .ensembles
            .iter()
            .filter(|e| label_profile(&e.label) == profile && Branch::of_label(&e.label).is_some())
            .collect();
        let sets = branches
            .iter()
            .map(|e| {
                let points = ErrorPoints {
                    x: &e.u_star,
                    y: &e.q_mean,
                    err: &e.q_sem,
                };
                (e.label.clone(), points)
            })
            .collect();
        let markers = sm
            .thresholds
            .iter()
            .filter(|t| label_profile(&t.ensemble) == profile)
            .map(|t| {
                let what = match Branch::of_label(&t.ensemble) {
                    Some(Branch::Down) => "stops",
                    _ => "starts",
                };
                (
                    format!(
                        "transport {what}: u* = {:.3} ± {:.3}",
                        t.u_star, t.u_star_err
                    ),
                    t.u_star,
                )
            })
            .collect();
        let p = PointSets {
            x_label: "u*",
            y_label: "q_sat (l0²/t0)",
            sets,
            markers,
            log_x: false,
            log_y: false,
        };
        let stem = out.join(format!("{PREFIX}{profile}"));
        let title = format!("both branches of the continuation, {profile} profile");
        draw::point_sets(&stem, &title, &p)
            .with_context(|| format!("plotting {}", stem.display()))?;
        stems.push(stem);
    }
    Ok(stems)
}
