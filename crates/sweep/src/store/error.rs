//! [`StoreError`], why a file could not be written, read or accepted, and [`h5`], which
//! turns an HDF5 library error into one naming the file. Owns no I/O itself.

use std::path::{Path, PathBuf};
use thiserror::Error;

/// Why a file could not be written, read or accepted.
#[derive(Debug, Error)]
pub enum StoreError {
    /// The HDF5 library refused.
    // Messages show the underlying error, so it is not also a `source` (anyhow's `{:#}`
    // would print it twice).
    #[error("{}: {}", path.display(), crate::one_line::hdf5_brief(&error.to_string()))]
    Hdf5 {
        /// The file.
        path: PathBuf,
        /// The library's error.
        error: hdf5::Error,
    },
    /// A file system operation failed.
    #[error("{path}: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
    /// The file opened but does not hold what the schema requires.
    #[error("{path}: {reason}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is missing or wrong.
        reason: String,
    },
}

impl From<std::io::Error> for StoreError {
    fn from(error: std::io::Error) -> Self {
        StoreError::Io {
            path: PathBuf::new(),
            error,
        }
    }
}

/// Wraps an HDF5 library error as [`StoreError::Hdf5`] for the file at `path`: the
/// `map_err` argument of every HDF5 call in this module (`.map_err(h5(path))?`).
pub(crate) fn h5(path: &Path) -> impl Fn(hdf5::Error) -> StoreError + '_ {
    move |error| StoreError::Hdf5 {
        path: path.to_path_buf(),
        error,
    }
}
