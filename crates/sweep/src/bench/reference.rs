//! The converged reference of `sweep bench sleep`: docs/model.md's numerics (t_c = 10⁻⁶, no
//! shortcut) at the seven points, read from the committed summaries of
//! `sweeps/reference-moving.json` and `sweeps/reference-rest.json` (issue #23), so a
//! shortcut is judged against the model without rerunning it.
//!
//! Owns where the reference lives, which of its figures a point takes and the one rule for
//! its error; it runs nothing. A point with two or more seeds takes the seed scatter's
//! standard error; a point with one seed (the resting points, where the model costs about
//! 1/t_c events per contact per t0) takes that run's batch-means error, which the adaptive
//! stop study found 2–8× optimistic (docs/notes/adaptive-stop.md), so there |z| overstates
//! a disagreement (a pass is conservative), and the report says so (`reference_error`).

use crate::store::{self, Summary};
use anyhow::{Context, Result};
use sediment_core::Profile;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The committed reference directories, relative to the repository root.
pub const DEFAULT_DIRS: [&str; 2] = ["results/reference-moving", "results/reference-rest"];

/// The reference at one point.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ReferencePoint {
    /// Mean over seeds of q_sat (l0²/t0).
    pub q: f64,
    /// Its error: the seed scatter's standard error, or one run's batch-means error.
    pub q_err: f64,
    /// Seeds with a steady state.
    pub seeds: u64,
    /// Simulated t0 per run.
    pub t_end: f64,
}

impl ReferencePoint {
    /// What `q_err` is, in words (the report's `reference_error`).
    pub fn error_kind(&self) -> &'static str {
        if self.seeds >= 2 {
            "seed scatter"
        } else {
            "one run's batch means (optimistic 2-8x)"
        }
    }

    /// (q − reference) / √(sem² + q_err²): 0 when both agree exactly.
    pub fn z(&self, q: f64, sem: f64) -> f64 {
        let sigma = (sem * sem + self.q_err * self.q_err).sqrt();
        if sigma > 0.0 {
            (q - self.q) / sigma
        } else if q == self.q {
            0.0
        } else {
            f64::INFINITY.copysign(q - self.q)
        }
    }
}

/// The reference summaries, read once.
pub struct Reference {
    summaries: Vec<(PathBuf, Summary)>,
}

impl Reference {
    /// Reads `dir/summary.h5` for every directory; a missing one is an error naming it.
    pub fn load(dirs: &[PathBuf]) -> Result<Reference> {
        let summaries = dirs
            .iter()
            .map(|d| {
                let path = d.join("summary.h5");
                let sm = store::read_summary(&path).with_context(|| {
                    format!(
                        "reading the converged reference {} (run from the repository root, \
                         or name the reference with --reference DIR)",
                        path.display()
                    )
                })?;
                Ok((d.clone(), sm))
            })
            .collect::<Result<_>>()?;
        Ok(Reference { summaries })
    }

    /// The default directories under `root`.
    pub fn default_dirs(root: &Path) -> Vec<PathBuf> {
        DEFAULT_DIRS.iter().map(|d| root.join(d)).collect()
    }

    /// The reference at (profile, u*): the first summary whose ensemble named after the
    /// profile has that u*.
    pub fn at(&self, profile: Profile, u_star: f64) -> Option<ReferencePoint> {
        self.summaries
            .iter()
            .find_map(|(_, sm)| point_of(sm, profile.name(), u_star))
    }

    /// The directories read, for the report.
    pub fn dirs(&self) -> Vec<String> {
        self.summaries
            .iter()
            .map(|(d, _)| d.display().to_string())
            .collect()
    }
}

fn point_of(sm: &Summary, label: &str, u_star: f64) -> Option<ReferencePoint> {
    let e = sm.ensembles.iter().find(|e| e.label == label)?;
    let i = e
        .u_star
        .iter()
        .position(|u| u.to_bits() == u_star.to_bits())?;
    let seeds = e.n_seeds[i];
    let q_err = if seeds >= 2 {
        e.q_sem[i]
    } else {
        let jobs = &sm.jobs;
        (0..jobs.job_id.len())
            .find(|&k| {
                jobs.ensemble[k] == label
                    && jobs.u_star[k].to_bits() == u_star.to_bits()
                    && jobs.q_sat[k].is_finite()
            })
            .map_or(f64::NAN, |k| jobs.q_sat_stderr[k])
    };
    Some(ReferencePoint {
        q: e.q_mean[i],
        q_err,
        seeds,
        t_end: e.t_stop_mean[i],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn z_is_the_difference_over_the_combined_error() {
        let r = ReferencePoint {
            q: 10.0,
            q_err: 3.0,
            seeds: 3,
            t_end: 60.0,
        };
        assert_eq!(r.z(18.0, 4.0), 8.0 / 5.0);
        assert_eq!(r.z(10.0, 0.0), 0.0);
        let exact = ReferencePoint { q_err: 0.0, ..r };
        assert_eq!(exact.z(10.0, 0.0), 0.0);
        assert_eq!(exact.z(9.0, 0.0), f64::NEG_INFINITY);
        assert_eq!(r.error_kind(), "seed scatter");
        assert!(ReferencePoint { seeds: 1, ..r }
            .error_kind()
            .contains("batch means"));
    }
}
