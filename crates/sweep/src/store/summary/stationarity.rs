//! The stationarity test's part of a summary (`stationarity_z_threshold` at the root, the
//! stationarity columns of `jobs` and of `ensemble/<e>`): its tables and their objects'
//! writing and reading. The test itself is [`crate::analyze::stationarity`].

use crate::store::schema::summary as s;
use crate::store::{get_f64, get_f64s, get_u64s, put_f64, put_f64s, put_u64s};
use hdf5::{File, Group};

/// The stationarity test's columns: `stationarity_z_threshold` at the root, the `jobs/`
/// and `ensemble/<e>/` stationarity objects.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityTables {
    /// The threshold on |z| (NaN if the jobs' differ).
    pub z_threshold: f64,
    /// Per job, in the order of [`SummaryJobs`](super::SummaryJobs).
    pub jobs: StationarityJobs,
    /// Per ensemble, in the order of [`Summary::ensembles`](super::Summary::ensembles).
    pub ensembles: Vec<StationarityPoints>,
}

/// Per-job stationarity columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityJobs {
    /// z of the drift test (NaN: untested).
    pub z: Vec<f64>,
    /// Its two-sided p-value.
    pub p: Vec<f64>,
    /// 1 steady, 0 drifting or untested.
    pub steady: Vec<u64>,
    /// Error of q_sat from τ_int.
    pub q_sat_err_iat: Vec<f64>,
    /// τ_int (t0).
    pub tau_int: Vec<f64>,
}

/// One ensemble's stationarity per u*.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityPoints {
    /// Seeds that pass.
    pub n_steady: Vec<u64>,
    /// Σ z / √k over the tested seeds.
    pub z_combined: Vec<f64>,
    /// Mean per-run error of q_sat from τ_int.
    pub q_err_iat_mean: Vec<f64>,
}
/// The stationarity objects of the root and of `jobs`.
pub(super) fn write_stationarity(
    file: &File,
    g: &Group,
    st: &StationarityTables,
) -> hdf5::Result<()> {
    put_f64(file, &s::STATIONARITY_Z_THRESHOLD, st.z_threshold)?;
    put_f64s(g, &s::JOB_STATIONARITY_Z, &st.jobs.z)?;
    put_f64s(g, &s::JOB_STATIONARITY_P, &st.jobs.p)?;
    put_u64s(g, &s::JOB_STATIONARITY_STEADY, &st.jobs.steady)?;
    put_f64s(g, &s::JOB_Q_SAT_ERR_IAT, &st.jobs.q_sat_err_iat)?;
    put_f64s(g, &s::JOB_TAU_INT, &st.jobs.tau_int)
}

/// One ensemble's stationarity objects.
pub(super) fn write_stationarity_points(g: &Group, p: &StationarityPoints) -> hdf5::Result<()> {
    put_u64s(g, &s::ENS_N_STEADY, &p.n_steady)?;
    put_f64s(g, &s::ENS_STATIONARITY_Z_COMBINED, &p.z_combined)?;
    put_f64s(g, &s::ENS_Q_ERR_IAT_MEAN, &p.q_err_iat_mean)
}

/// The stationarity objects of a summary; `None` where it predates them (no
/// `stationarity_z_threshold`).
pub(super) fn read_stationarity(
    file: &File,
    ensembles: &[Group],
) -> hdf5::Result<Option<StationarityTables>> {
    if file.attr(s::STATIONARITY_Z_THRESHOLD.name).is_err() {
        return Ok(None);
    }
    let g = file.group(s::JOBS.path)?;
    let jobs = StationarityJobs {
        z: get_f64s(&g, &s::JOB_STATIONARITY_Z)?,
        p: get_f64s(&g, &s::JOB_STATIONARITY_P)?,
        steady: get_u64s(&g, &s::JOB_STATIONARITY_STEADY)?,
        q_sat_err_iat: get_f64s(&g, &s::JOB_Q_SAT_ERR_IAT)?,
        tau_int: get_f64s(&g, &s::JOB_TAU_INT)?,
    };
    let mut points = Vec::new();
    for e in ensembles {
        points.push(StationarityPoints {
            n_steady: get_u64s(e, &s::ENS_N_STEADY)?,
            z_combined: get_f64s(e, &s::ENS_STATIONARITY_Z_COMBINED)?,
            q_err_iat_mean: get_f64s(e, &s::ENS_Q_ERR_IAT_MEAN)?,
        });
    }
    Ok(Some(StationarityTables {
        z_threshold: get_f64(file, &s::STATIONARITY_Z_THRESHOLD)?,
        jobs,
        ensembles: points,
    }))
}
