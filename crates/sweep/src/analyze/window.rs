//! A finished job read over a shorter window: its steady statistics as the engine would
//! have found them had the run ended at `until` (t0), from the stored series.
//!
//! Why: runs of different lengths cannot be compared where q still relaxes (the 60 t0
//! converged reference against 100 t0 candidates, BENCHMARKS.md *Fast default*), and the
//! prefix of a run is the shorter run: the engine is deterministic and samples before the
//! end of an interval. Owns only the recomputation: the estimator is the engine's
//! ([`sediment_core::steady::analyze`], MSER then batch means, with the job's own
//! `steady` settings), applied to the samples at t ≤ `until`; q_creep and q_saltation are
//! batch means of their series over the same steady samples, as the engine takes them,
//! for each split that has series (hops, contact-free flights). A hop still open at
//! `until` is booked by its real end here and from its apex so far in a run that ended at
//! `until`, so the hop split of a window can differ from the shorter run's by those hops.
//! The velocity PDF is not windowed (job files keep only the whole run's).

use crate::define::SweepJob;
use crate::store::{self, JobRecord};
use anyhow::{ensure, Context, Result};
use sediment_core::{steady, SplitCriterion};
use std::path::Path;

/// `record` with q_sat, its error, the transient length, q_creep and q_saltation (and
/// their errors) recomputed over the samples at t ≤ `until`; NaN where that prefix has no
/// steady state. `path` is the job file (for the flux split's series).
pub fn until(job: &SweepJob, record: &JobRecord, path: &Path, until: f64) -> Result<JobRecord> {
    ensure!(
        until.is_finite() && until > 0.0,
        "--until must be > 0 (got {until})"
    );
    let n = samples_up_to(&record.flux.t, until);
    let cfg = &job.scenario.steady;
    let dt = job.scenario.run.sample_interval;
    let mut out = record.clone();
    let Some(st) = steady::analyze(&record.flux.q[..n], dt, cfg) else {
        let nan = f64::NAN;
        (out.q_sat, out.q_sat_stderr, out.transient_length) = (nan, nan, nan);
        for c in WINDOWED {
            let sp = out.regimes.split_mut(c);
            (sp.q_creep_sat, sp.q_creep_sat_stderr) = (nan, nan);
            (sp.q_saltation_sat, sp.q_saltation_sat_stderr) = (nan, nan);
        }
        return Ok(out);
    };
    (out.q_sat, out.q_sat_stderr, out.transient_length) =
        (st.q_sat, st.q_sat_stderr, st.transient_length);
    for c in WINDOWED {
        let split = store::read_job_split_series(path, c)
            .with_context(|| format!("reading the flux split of {}", path.display()))?;
        let m = samples_up_to(&split.t, until);
        let steady_part = |x: &[f64]| {
            x.get(st.first_steady_sample..m)
                .and_then(|s| steady::batch_means(s, cfg.batches as usize))
                .unwrap_or((f64::NAN, f64::NAN))
        };
        let sp = out.regimes.split_mut(c);
        (sp.q_creep_sat, sp.q_creep_sat_stderr) = steady_part(&split.q_creep);
        (sp.q_saltation_sat, sp.q_saltation_sat_stderr) = steady_part(&split.q_saltation);
    }
    Ok(out)
}

/// The splits with per-sample series, which a window can recompute (the PDF split is made
/// from the whole run's histogram and keeps its values).
const WINDOWED: [SplitCriterion; 2] = [SplitCriterion::Hop, SplitCriterion::FreeFlight];

/// How many leading samples lie at t ≤ `until`.
fn samples_up_to(t: &[f64], until: f64) -> usize {
    t.partition_point(|&x| x <= until)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_ends_at_the_last_sample_not_after_until() {
        let t = [0.0, 0.1, 0.2, 0.30000000000000004, 0.4];
        assert_eq!(samples_up_to(&t, 0.2), 3);
        assert_eq!(samples_up_to(&t, 0.3), 3);
        assert_eq!(samples_up_to(&t, 10.0), 5);
        assert_eq!(samples_up_to(&t, -1.0), 0);
    }
}
