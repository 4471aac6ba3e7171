//! The aging bed (the definition's `bed_age`, docs/notes/bed-age.md): per ensemble and
//! u*, over the fresh seeds, q, the segregation index and the packing fraction per window
//! of bed age, and the three decay forms fitted to the window means of q.
//!
//! A fresh job's sample time is its bed's age, so only jobs that start from the fresh bed
//! enter (a continuation link's bed is older by its chain's history, which is not read
//! here). Per window (a, b] each seed gives its mean over the samples with a < t ≤ b; the
//! window's numbers are the mean and standard error over the seeds of those means
//! ([`windows`]). The fits are [`fit`]'s; the lines `sweep aggregate` prints,
//! [`table`]'s. The job files are read through [`crate::store::read_job_age_series`].

mod fit;
pub mod table;
#[cfg(test)]
mod tests;
mod windows;

use crate::define::{BedAge, SweepJob};
use crate::results::sweep_dir::SweepDir;
use crate::store::{self, AgeSeries, BedAgeTables, JobRecord};
use std::collections::BTreeMap;

pub use windows::window_row;

/// A seed moves in a window when its mean q there exceeds this (l0²/t0): five times the
/// largest |mean q| of the beds at rest of docs/notes/bed-age.md's aged-bed table (0.002),
/// as `scripts/bed-age.py`'s `MOVING`.
pub const MOVING: f64 = 0.01;

/// One u* of an ensemble: its value and each fresh seed's (seed index, series).
type PointSeries = (f64, Vec<(u32, AgeSeries)>);

/// The windows and fits of every ensemble and u* of `records`' fresh jobs, their series
/// read from `dir`'s job files.
pub fn tables(
    dir: &SweepDir,
    def: &BedAge,
    records: &[(SweepJob, JobRecord)],
) -> anyhow::Result<BedAgeTables> {
    let mut by: BTreeMap<(String, u64), PointSeries> = BTreeMap::new();
    for (j, _) in records.iter().filter(|(j, _)| j.after.is_none()) {
        let series = store::read_job_age_series(&dir.job_h5(&j.id))?;
        // u* ordered as numbers: the bits of a non-negative float sort as it does.
        let key = (j.ensemble(), j.u_star.to_bits());
        let point = by.entry(key).or_insert_with(|| (j.u_star, Vec::new()));
        point.1.push((j.seed_index, series));
    }
    Ok(tables_of(def, by.into_iter().map(|((e, _), p)| (e, p))))
}

/// [`tables`] from the series, grouped as (ensemble, (u*, [(seed index, series)])) in
/// the order the rows are to have.
fn tables_of(def: &BedAge, points: impl Iterator<Item = (String, PointSeries)>) -> BedAgeTables {
    let t_scale = def.windows.last().copied().unwrap_or(1.0);
    let mut out = BedAgeTables {
        moving_q: MOVING,
        ..BedAgeTables::default()
    };
    for (ensemble, (u_star, mut seeds)) in points {
        seeds.sort_by_key(|s| s.0);
        let series: Vec<&AgeSeries> = seeds.iter().map(|s| &s.1).collect();
        let rows: Vec<_> = def
            .pairs()
            .map(|(lo, hi)| window_row(&ensemble, u_star, lo, hi, &series))
            .collect();
        out.fits
            .extend(fit::fit_forms(&ensemble, u_star, &rows, t_scale));
        out.windows.extend(rows);
    }
    out
}
