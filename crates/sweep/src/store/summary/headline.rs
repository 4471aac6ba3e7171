//! The headline figures of a summary (group `headline`, one row per ensemble): the row
//! type, the positions of its values, and their objects' writing and reading. The figures
//! are computed in [`crate::analyze::headline`].

use crate::store::schema::summary as s;
use crate::store::{get_f64s, get_strs, put_f64s, put_strs, schema_group};
use hdf5::File;

/// The headline figures of one ensemble (`headline`, one row per ensemble): computed in
/// [`crate::analyze::headline`] from the ensemble and its fits. NaN where a figure does
/// not exist (no fit, the grid misses a reference u*, no crossing).
#[derive(Debug, Clone, PartialEq)]
pub struct HeadlineRow {
    /// Ensemble label.
    pub ensemble: String,
    /// The numbers, in the order of
    /// [`schema::summary::HEADLINE_VALUES`](crate::store::schema::summary::HEADLINE_VALUES) (each named
    /// there).
    pub values: [f64; 22],
}

/// Positions in [`HeadlineRow::values`].
pub mod headline_col {
    /// Lowest moving grid u*.
    pub const FIRST_MOVING: usize = 0;
    /// The grid u* below it.
    pub const LAST_RESTING: usize = 1;
    /// Shifted quadratic u_t (then its error).
    pub const U_T_SHIFTED: usize = 2;
    /// Shifted quadratic b (then its error).
    pub const B_SHIFTED: usize = 4;
    /// Power-law u_t (then its error).
    pub const U_T_POWER: usize = 6;
    /// Power-law n (then its error).
    pub const N_POWER: usize = 8;
    /// Lower reference u*, then q there and its error.
    pub const Q_LOW: usize = 10;
    /// Upper reference u*, then q there and its error.
    pub const Q_HIGH: usize = 13;
    /// q_high / q_low (then its error).
    pub const Q_RATIO: usize = 16;
    /// Hop onset by flux (then its error).
    pub const HOP_ONSET: usize = 18;
    /// Hop onset by number (then its error).
    pub const HOP_ONSET_BY_NUMBER: usize = 20;
}
pub(super) fn write_headline(file: &File, rows: &[HeadlineRow]) -> hdf5::Result<()> {
    if rows.is_empty() {
        return Ok(());
    }
    let g = schema_group(file, &s::HEADLINE)?;
    let labels: Vec<String> = rows.iter().map(|r| r.ensemble.clone()).collect();
    put_strs(&g, &s::HEADLINE_ENSEMBLE, &labels)?;
    for (k, o) in s::HEADLINE_VALUES.iter().enumerate() {
        let column: Vec<f64> = rows.iter().map(|r| r.values[k]).collect();
        put_f64s(&g, o, &column)?;
    }
    Ok(())
}

pub(super) fn read_headline(file: &File) -> hdf5::Result<Vec<HeadlineRow>> {
    let Ok(g) = file.group(s::HEADLINE.path) else {
        return Ok(Vec::new());
    };
    let labels = get_strs(&g, &s::HEADLINE_ENSEMBLE)?;
    let mut rows: Vec<HeadlineRow> = labels
        .into_iter()
        .map(|ensemble| HeadlineRow {
            ensemble,
            values: [f64::NAN; 22],
        })
        .collect();
    for (k, o) in s::HEADLINE_VALUES.iter().enumerate() {
        for (r, v) in rows.iter_mut().zip(get_f64s(&g, o)?) {
            r.values[k] = v;
        }
    }
    Ok(rows)
}
