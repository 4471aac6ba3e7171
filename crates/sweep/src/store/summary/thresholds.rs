//! A continuation sweep's thresholds in its summary (group `thresholds`, one row per
//! branch; absent without continuation): the row type and its objects' writing and
//! reading. The thresholds are found in [`crate::analyze::thresholds`].

use crate::store::schema::summary as s;
use crate::store::{get_f64s, get_strs, get_u64s, put_f64s, put_strs, put_u64s, schema_group};
use hdf5::File;

/// One branch's threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdRow {
    /// The branch's ensemble label (`log;branch=up`).
    pub ensemble: String,
    /// Mean crossing u* over the seeds that cross (NaN: none).
    pub u_star: f64,
    /// Its standard error over those seeds (NaN with fewer than 2).
    pub u_star_err: f64,
    /// Seeds that cross inside the grid.
    pub crossed: u64,
    /// Seeds censored at the branch's start (moving at the first up point, resting at the
    /// first down point).
    pub censored_start: u64,
    /// Seeds that never cross.
    pub censored_end: u64,
    /// Largest half grid step among the crossings (NaN: none).
    pub half_step: f64,
}
pub(super) fn write_thresholds(file: &File, rows: &[ThresholdRow]) -> hdf5::Result<()> {
    if rows.is_empty() {
        return Ok(());
    }
    let g = schema_group(file, &s::THRESHOLDS)?;
    let f64s = |f: fn(&ThresholdRow) -> f64| rows.iter().map(f).collect::<Vec<_>>();
    let u64s = |f: fn(&ThresholdRow) -> u64| rows.iter().map(f).collect::<Vec<_>>();
    let labels: Vec<String> = rows.iter().map(|r| r.ensemble.clone()).collect();
    put_strs(&g, &s::THRESHOLD_ENSEMBLE, &labels)?;
    put_f64s(&g, &s::THRESHOLD_U_STAR, &f64s(|r| r.u_star))?;
    put_f64s(&g, &s::THRESHOLD_U_STAR_ERR, &f64s(|r| r.u_star_err))?;
    put_u64s(&g, &s::THRESHOLD_CROSSED, &u64s(|r| r.crossed))?;
    put_u64s(
        &g,
        &s::THRESHOLD_CENSORED_START,
        &u64s(|r| r.censored_start),
    )?;
    put_u64s(&g, &s::THRESHOLD_CENSORED_END, &u64s(|r| r.censored_end))?;
    put_f64s(&g, &s::THRESHOLD_HALF_STEP, &f64s(|r| r.half_step))
}

pub(super) fn read_thresholds(file: &File) -> hdf5::Result<Vec<ThresholdRow>> {
    let Ok(g) = file.group(s::THRESHOLDS.path) else {
        return Ok(Vec::new());
    };
    let labels = get_strs(&g, &s::THRESHOLD_ENSEMBLE)?;
    let (u, err) = (
        get_f64s(&g, &s::THRESHOLD_U_STAR)?,
        get_f64s(&g, &s::THRESHOLD_U_STAR_ERR)?,
    );
    let crossed = get_u64s(&g, &s::THRESHOLD_CROSSED)?;
    let start = get_u64s(&g, &s::THRESHOLD_CENSORED_START)?;
    let end = get_u64s(&g, &s::THRESHOLD_CENSORED_END)?;
    let half = get_f64s(&g, &s::THRESHOLD_HALF_STEP)?;
    Ok((0..labels.len())
        .map(|i| ThresholdRow {
            ensemble: labels[i].clone(),
            u_star: u[i],
            u_star_err: err[i],
            crossed: crossed[i],
            censored_start: start[i],
            censored_end: end[i],
            half_step: half[i],
        })
        .collect())
}
