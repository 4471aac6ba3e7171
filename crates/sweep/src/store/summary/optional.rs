//! Reading an object a summary may lack (added after it was written): empty or NaN in its
//! place. Shared by every reader of `summary.h5`'s parts.

use crate::store::schema;
use crate::store::{get_f64, get_f64_matrix, get_f64s, get_u64s};
use hdf5::Group;

/// An optional dataset: empty where the summary predates it.
pub(super) fn opt_f64s(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<f64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    get_f64s(g, o)
}

/// An optional u64 dataset: empty where the summary predates it.
pub(super) fn opt_u64s(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<u64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    get_u64s(g, o)
}

/// An optional matrix: empty where the summary predates it.
pub(super) fn opt_matrix(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<f64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    Ok(get_f64_matrix(g, o)?.0)
}

/// An optional attribute: NaN where the summary predates it.
pub(super) fn opt_f64(g: &Group, o: &schema::Object) -> hdf5::Result<f64> {
    if g.attr(o.name).is_err() {
        return Ok(f64::NAN);
    }
    get_f64(g, o)
}
