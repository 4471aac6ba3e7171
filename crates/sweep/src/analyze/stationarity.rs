//! Which q_sat are steady: the stationarity test of every job's steady part, per job and
//! per u* over the seeds, for summary.h5, `sweep aggregate`'s table, the report and the
//! fits' flags.
//!
//! Owns the aggregation of the engine's test ([`sediment_core::stationarity`]): a job file
//! written before the test existed is tested here from its `flux/q` and its scenario's
//! `steady` section ([`fill`]: the same pure function the engine calls at the end of a
//! run, so the result is the one the engine would have written). Per u*, the seeds' z
//! are combined by Stouffer's rule, Z = Σ z / √k over the k tested seeds: under
//! stationarity Z is a standard normal, so a point is **drifting** when |Z| exceeds the
//! jobs' threshold `steady.drift_z`. Where one run's test has little power (near
//! threshold, where the error of a third of a 100 t0 run is large), the seeds together
//! still see a common drift. The fits keep drifting points and say how many they hold
//! (docs/fits-and-plots.md).

use crate::define::SweepJob;
use crate::store::summary::{StationarityJobs, StationarityPoints, StationarityTables};
use crate::store::{EnsembleTable, JobRecord};
use sediment_core::{stationarity, Scenario};

/// Tests every record that lacks the test (a job file written before it), from its
/// `flux/q`, sample interval and `steady` section. A record whose scenario does not parse
/// or whose steady part is too short stays untested.
pub fn fill(records: &mut [(SweepJob, JobRecord)]) {
    for (_, r) in records.iter_mut() {
        if r.stationarity.is_some() {
            continue;
        }
        let Ok(s) = serde_json::from_str::<Scenario>(&r.meta.scenario_json) else {
            continue;
        };
        r.stationarity = stationarity::analyze(&r.flux.q, s.run.sample_interval, &s.steady);
    }
}

/// Stouffer's Z = Σ z / √k over the finite z (NaN: none).
pub fn combined_z(z: impl IntoIterator<Item = f64>) -> f64 {
    let finite: Vec<f64> = z.into_iter().filter(|v| v.is_finite()).collect();
    if finite.is_empty() {
        return f64::NAN;
    }
    finite.iter().sum::<f64>() / (finite.len() as f64).sqrt()
}

/// The threshold the jobs used: their common `drift_z`, the default if none was tested,
/// NaN if they differ.
fn threshold(records: &[(SweepJob, JobRecord)]) -> f64 {
    let mut ts = records
        .iter()
        .filter_map(|(_, r)| r.stationarity.as_ref().map(|s| s.z_threshold));
    let Some(first) = ts.next() else {
        return sediment_core::scenario::SteadyConfig::default().drift_z;
    };
    if ts.all(|t| t.to_bits() == first.to_bits()) {
        first
    } else {
        f64::NAN
    }
}

/// The summary's stationarity tables: per job in `records`' order, per ensemble and u*
/// in `ensembles`' order.
pub fn tables(
    records: &[(SweepJob, JobRecord)],
    ensembles: &[EnsembleTable],
) -> StationarityTables {
    let mut jobs = StationarityJobs::default();
    for (_, r) in records {
        let st = r.stationarity.as_ref();
        jobs.z.push(st.map_or(f64::NAN, |s| s.z));
        jobs.p.push(st.map_or(f64::NAN, |s| s.p_value));
        jobs.steady.push(u64::from(st.is_some_and(|s| s.steady)));
        jobs.q_sat_err_iat
            .push(st.map_or(f64::NAN, |s| s.q_sat_err_iat));
        jobs.tau_int.push(st.map_or(f64::NAN, |s| s.tau_int));
    }
    let points = ensembles
        .iter()
        .map(|e| {
            let mut p = StationarityPoints::default();
            for &u in &e.u_star {
                let rs: Vec<&JobRecord> = records
                    .iter()
                    .filter(|(j, _)| j.ensemble() == e.label && j.u_star.to_bits() == u.to_bits())
                    .map(|(_, r)| r)
                    .collect();
                let tests: Vec<_> = rs.iter().filter_map(|r| r.stationarity.as_ref()).collect();
                p.n_steady
                    .push(tests.iter().filter(|s| s.steady).count() as u64);
                p.z_combined.push(combined_z(tests.iter().map(|s| s.z)));
                p.q_err_iat_mean.push(crate::analyze::stats::mean_finite(
                    tests.iter().map(|s| s.q_sat_err_iat),
                ));
            }
            p
        })
        .collect();
    StationarityTables {
        z_threshold: threshold(records),
        jobs,
        ensembles: points,
    }
}

/// Whether the point `i` of ensemble table `p` is drifting: |Z| above `z_threshold`.
pub fn drifting(p: &StationarityPoints, i: usize, z_threshold: f64) -> bool {
    p.z_combined.get(i).is_some_and(|z| z.abs() > z_threshold)
}

/// The aggregate table's cell for point `i`: seeds passing over seeds, and Z, with `!`
/// when the point is drifting (`-` without a test).
pub fn cell(st: Option<&StationarityTables>, e: usize, i: usize, n_runs: u64) -> String {
    let Some(st) = st else {
        return "-".into();
    };
    let p = &st.ensembles[e];
    let z = p.z_combined[i];
    if !z.is_finite() {
        return "-".into();
    }
    let flag = if drifting(p, i, st.z_threshold) {
        "!"
    } else {
        ""
    };
    format!("{}/{} {:+.1}{flag}", p.n_steady[i], n_runs, z)
}

/// The legend under the table.
pub fn legend(st: &StationarityTables) -> String {
    format!(
        "steady: seeds whose steady part passes the drift test (|z| <= {}: last third's mean \
         against the first's, over its error from tau_int) and Z = sum z / sqrt(seeds); \
         ! marks a drifting point (|Z| > {}), which the fits keep and count\n",
        st.z_threshold, st.z_threshold
    )
}

/// Points of ensemble `e` inside `[lo, hi]` that are drifting, and the points there.
pub fn drifting_in(st: &StationarityTables, ens: &EnsembleTable, e: usize, u: &[f64]) -> usize {
    let p = &st.ensembles[e];
    ens.u_star
        .iter()
        .enumerate()
        .filter(|(_, x)| u.iter().any(|v| v.to_bits() == x.to_bits()))
        .filter(|(i, _)| drifting(p, *i, st.z_threshold))
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stouffer_combines_the_finite_z() {
        assert!((combined_z([1.0, 1.0, 1.0, 1.0]) - 2.0).abs() < 1e-12);
        assert!((combined_z([2.0, f64::NAN]) - 2.0).abs() < 1e-12);
        assert!(combined_z([f64::NAN]).is_nan());
    }

    #[test]
    fn a_drifting_point_is_marked() {
        let st = StationarityTables {
            z_threshold: 3.0,
            jobs: StationarityJobs::default(),
            ensembles: vec![StationarityPoints {
                n_steady: vec![5, 3],
                z_combined: vec![0.4, -4.2],
                q_err_iat_mean: vec![0.1, 0.2],
            }],
        };
        assert_eq!(cell(Some(&st), 0, 0, 5), "5/5 +0.4");
        assert_eq!(cell(Some(&st), 0, 1, 5), "3/5 -4.2!");
        assert_eq!(cell(None, 0, 0, 5), "-");
    }
}
