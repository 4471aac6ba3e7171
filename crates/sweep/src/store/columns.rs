//! The per-u* columns of an ensemble in `summary.h5`, read generically: every 1-D dataset
//! the schema declares for a `<group>/<e>` group, whatever it is, read for one ensemble.
//!
//! The report's ensemble table is built from this, so a column added to the schema (the
//! regime and segregation groups, say) appears in the report without touching it. Owns no
//! names: they all come from [`schema::SUMMARY_FILE`].

use super::schema::{self, Kind};
use super::{get_f64s, get_strs, get_u64s, group_name, h5, StoreError};
use std::path::Path;

/// The values of one column.
#[derive(Debug, Clone, PartialEq)]
pub enum ColumnValues {
    /// f64 per u*.
    F64(Vec<f64>),
    /// u64 per u*.
    U64(Vec<u64>),
    /// A string per u*.
    Str(Vec<String>),
}

impl ColumnValues {
    /// Number of rows.
    pub fn len(&self) -> usize {
        match self {
            ColumnValues::F64(v) => v.len(),
            ColumnValues::U64(v) => v.len(),
            ColumnValues::Str(v) => v.len(),
        }
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// One column of an ensemble.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// The top-level group it lives in (`ensemble`, `regimes`, ...).
    pub group: String,
    /// The dataset's name.
    pub name: String,
    /// Its values.
    pub values: ColumnValues,
}

/// Every 1-D dataset of every `<group>/<e>` group declared in the summary schema, read
/// for ensemble `label`, that has exactly `rows` entries (one per u*; `pdf_edges` and
/// other per-bin arrays are left out by that). Groups and optional datasets the file does
/// not hold are skipped. In schema order.
pub fn ensemble_columns(path: &Path, label: &str, rows: usize) -> Result<Vec<Column>, StoreError> {
    let file = super::open_verified(path)?;
    let mut out = Vec::new();
    for g in schema::SUMMARY_FILE {
        let parts: Vec<&str> = g.path.split('/').collect();
        let [top, e] = parts[..] else { continue };
        if e != "<e>" {
            continue;
        }
        let Ok(group) = file.group(&format!("{top}/{}", group_name(label))) else {
            continue;
        };
        for o in g.datasets {
            if group.dataset(o.name).is_err() {
                continue;
            }
            let values = match o.kind {
                Kind::F64s => ColumnValues::F64(get_f64s(&group, o).map_err(h5(path))?),
                Kind::U64s => ColumnValues::U64(get_u64s(&group, o).map_err(h5(path))?),
                Kind::Strs => ColumnValues::Str(get_strs(&group, o).map_err(h5(path))?),
                _ => continue,
            };
            if values.len() == rows {
                out.push(Column {
                    group: top.to_string(),
                    name: o.name.to_string(),
                    values,
                });
            }
        }
    }
    Ok(out)
}
