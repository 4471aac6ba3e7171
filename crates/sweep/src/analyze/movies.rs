//! Which movie clips a report shows: per ensemble, three u* — the lowest moving one, the
//! saltation onset and the largest — each from the run of the lowest replica index there.
//!
//! Owns the choice and the copy of the chosen jobs' kept frames into `movies.h5`
//! ([`crate::store::movies`]); draws nothing (`sweep report` does).
//!
//! - **Lowest moving u\***: the first u* whose mean saturated flux reaches
//!   [`MOVING_Q`]: a bed where about one grain in the standard box moves at one l0/t0.
//! - **Saltation onset**: the first grid u* at or above the lead split's onset by number
//!   (half the moving grains saltate: what a viewer sees), or by flux where the number
//!   never crosses.
//! - **Largest u\***: the top of the grid.
//!
//! Points that coincide are shown once; an ensemble whose jobs kept no frames has none.

use super::regimes;
use crate::define::definition::SweepJob;
use crate::results::sweep_dir::SweepDir;
use crate::store::movies::MovieClip;
use crate::store::{self, EnsembleTable, JobRecord, Summary};
use anyhow::Context;

/// Mean saturated flux (l0²/t0) from which a point counts as moving.
pub const MOVING_Q: f64 = 0.05;

/// The (u*, reason) of each clip of an ensemble, in ascending u*.
pub fn choose(e: &EnsembleTable) -> Vec<(f64, &'static str)> {
    let mut picks: Vec<(f64, &'static str)> = Vec::new();
    if let Some(i) = e.q_mean.iter().position(|&q| q >= MOVING_Q) {
        picks.push((e.u_star[i], "lowest moving u*"));
    }
    if let Some((_, lead)) = regimes::splits(&e.regimes, e.u_star.len()).first() {
        let onset = if lead.onset_by_number_u_star.is_finite() {
            lead.onset_by_number_u_star
        } else {
            lead.saltation_onset_u_star
        };
        if let Some(&u) = e.u_star.iter().find(|&&u| onset.is_finite() && u >= onset) {
            picks.push((u, "saltation onset"));
        }
    }
    if let Some(&u) = e.u_star.last() {
        picks.push((u, "largest u*"));
    }
    picks.sort_by(|a, b| a.0.total_cmp(&b.0));
    picks.dedup_by(|b, a| a.0 == b.0);
    picks
}

/// The clips of every ensemble, read from the chosen jobs' files.
pub fn clips(
    dir: &SweepDir,
    summary: &Summary,
    records: &[(SweepJob, JobRecord)],
) -> anyhow::Result<Vec<MovieClip>> {
    let mut out = Vec::new();
    for e in &summary.ensembles {
        for (u, reason) in choose(e) {
            let Some((job, rec)) = records
                .iter()
                .filter(|(j, _)| j.ensemble() == e.label && j.u_star == u)
                .min_by_key(|(j, _)| j.seed_index)
            else {
                continue;
            };
            let path = dir.job_h5(&job.id);
            let Some(frames) = store::read_job_frames(&path)
                .with_context(|| format!("reading the frames of {}", path.display()))?
            else {
                continue;
            };
            out.push(MovieClip {
                ensemble: e.label.clone(),
                u_star: u,
                reason: reason.to_string(),
                job_id: job.id.clone(),
                seed_index: job.seed_index,
                scenario_json: rec.meta.scenario_json.clone(),
                frames,
            });
        }
    }
    Ok(out)
}
