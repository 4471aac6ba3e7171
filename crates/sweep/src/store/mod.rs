//! The only module that touches HDF5: the one schema of the layout ([`schema`]), job files
//! ([`job_file`]), the summary file ([`summary`]), validation against the schema, and a
//! canonical dump used to compare files.
//!
//! Every file is written through [`crate::atomic`] (temporary name, fsync,
//! rename). Object time tracking is off (HDF5 would otherwise stamp every group and
//! dataset with its creation time), so two writes of the same content give the same
//! datasets and attributes; byte equality of whole files is not promised (HDF5 may lay out
//! free space differently), which is why [`dump`] exists. The layout is documented in
//! docs/layout.md, one row per object, whose tables a test checks against [`schema`].
//! Every file is stamped with its content checksum last ([`digest`]) and verified by every
//! reader ([`open_verified`]).
//!
//! The typed helpers (`typed.rs`) are the only way objects are written and read: each takes
//! a [`schema::Object`], so a name comes from the schema and its kind is checked.
//!
//! This file only declares the modules and re-exports what the rest of the crate uses, so
//! `crate::store::X` and the submodules' `super::X` name one item wherever it lives.

pub mod columns;
pub mod digest;
mod dump;
mod error;
pub mod job_file;
pub mod movies;
pub(crate) mod record_io;
pub mod schema;
#[cfg(test)]
pub(crate) mod schema_tests;
pub mod summary;
mod typed;
mod validate;

pub use dump::dump;
pub(crate) use error::h5;
pub use error::StoreError;
pub(crate) use typed::{
    create_file, get_attr_f64s, get_attr_strs, get_f64, get_f64_matrix, get_f64s, get_matrix,
    get_str, get_strs, get_u64, get_u64s, new_group, open_verified, put_attr_f64s, put_attr_strs,
    put_f64, put_f64_matrix, put_f64s, put_matrix, put_str, put_strs, put_u64, put_u64s,
    schema_group,
};
pub use validate::{object_path, objects, validate_layout};

pub use job_file::{
    read_job, read_job_age_series, read_job_bed, read_job_frames, read_job_regimes,
    read_job_seconds, read_job_split_series, read_job_stop, validate_job, write_job,
    write_job_with_bed, AgeSeries, JobMeta, JobRecord, SplitSeries,
};
pub use summary::{
    group_name, headline_col, read_summary, write_summary, BedAgeFit, BedAgeTables, BedAgeWindow,
    EnsembleTable, FitRecord, FluidTable, HeadlineRow, RegimesTable, SplitTable,
    StationarityTables, Summary, SummaryJobs,
};
