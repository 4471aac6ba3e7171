//! Which movie clips a report shows: per profile, for its lead ensemble (the one without
//! `vary` values if the sweep has it, else the first), three u* — the lowest moving one,
//! the saltation onset and the largest — each from the run of the lowest replica index
//! there. One ensemble per profile, so a sensitivity study of nine readings still makes a
//! report of a few megabytes; `sweep movie` draws any other job.
//!
//! Owns the choice and the copy of the chosen jobs' kept frames into `movies.h5`
//! ([`crate::store::movies`]); draws nothing (`sweep report` does).
//!
//! - **Lowest moving u\***: the first u* whose mean saturated flux reaches
//!   [`headline::MOVING_Q`]: a bed where about one grain in the standard box moves at
//!   one l0/t0.
//! - **Saltation onset**: the first grid u* at or above the lead split's onset by number
//!   (half the moving grains saltate: what a viewer sees), or by flux where the number
//!   never crosses.
//! - **Largest u\***: the top of the grid.
//!
//! Points that coincide are shown once; an ensemble whose jobs kept no frames has none.
//! A clip holds at most [`MAX_GRAIN_FRAMES`] grain-frames, the last ones the run kept: all
//! 120 of the standard box, the last 33 of a box four times wider, so a report with six
//! clips stays under 8 MB.

use super::{headline, regimes};
use crate::define::SweepJob;
use crate::results::sweep_dir::SweepDir;
use crate::store::movies::MovieClip;
use crate::store::{self, EnsembleTable, JobRecord, Summary};
use anyhow::Context;
use sediment_core::MovieFrames;

/// Most grains × frames a clip keeps (the standard bed: 372 × 120 = 44 640).
pub const MAX_GRAIN_FRAMES: usize = 50_000;

/// The last frames of `m` that fit [`MAX_GRAIN_FRAMES`] (at least two).
pub fn within_budget(mut m: MovieFrames) -> MovieFrames {
    let n = m.grains().max(1);
    let keep = (MAX_GRAIN_FRAMES / n).max(2);
    if m.len() <= keep {
        return m;
    }
    let drop = m.len() - keep;
    m.t.drain(..drop);
    m.sample.drain(..drop);
    m.bed_surface.drain(..drop);
    for v in [&mut m.x, &mut m.y, &mut m.u] {
        v.drain(..drop * n);
    }
    m.class.drain(..drop * n);
    m
}

/// The (u*, reason) of each clip of an ensemble, in ascending u*.
pub fn choose(e: &EnsembleTable) -> Vec<(f64, &'static str)> {
    let mut picks: Vec<(f64, &'static str)> = Vec::new();
    if let Some(i) = headline::first_moving(e) {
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

/// The clips of each profile's lead ensemble, read from the chosen jobs' files.
pub fn clips(
    dir: &SweepDir,
    summary: &Summary,
    records: &[(SweepJob, JobRecord)],
) -> anyhow::Result<Vec<MovieClip>> {
    let mut out = Vec::new();
    for e in headline::lead_ensembles(&summary.ensembles) {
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
                frames: within_budget(frames),
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clip_over_budget_keeps_its_last_frames_whole() {
        let n = MAX_GRAIN_FRAMES / 3; // three frames fit
        let frames = 5;
        let m = MovieFrames {
            t: (0..frames).map(|f| f as f64).collect(),
            sample: (0..frames as u64).collect(),
            width: 1.0,
            radius: vec![0.25; n],
            x: (0..frames * n).map(|k| (k / n) as f32).collect(),
            y: vec![0.0; frames * n],
            u: vec![0.0; frames * n],
            class: (0..frames * n).map(|k| (k / n) as u8).collect(),
            bed_surface: vec![1.0; frames],
            criterion: "hop".into(),
        };
        let kept = within_budget(m.clone());
        assert_eq!(kept.t, vec![2.0, 3.0, 4.0]);
        assert_eq!(kept.sample, vec![2, 3, 4]);
        assert_eq!(kept.x.len(), 3 * n);
        assert_eq!((kept.x[0], kept.x[3 * n - 1]), (2.0, 4.0));
        assert_eq!(kept.class[n], 3);
        let small = MovieFrames {
            radius: vec![0.25; 10],
            ..m.clone()
        };
        assert_eq!(within_budget(small.clone()), small);
    }
}
