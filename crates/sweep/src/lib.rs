//! # sweep: the batch runner of sediment-core
//!
//! Sweep definitions, parallel jobs, HDF5 job files, resume, ensembles and flux-law fits.
//! The binary (`main.rs`) only maps one `Result` to an exit code; everything is here.
//! Only [`store`] touches HDF5. See docs/sweep.md for the user-facing description.
//!
//! Stable entry points for other front ends (the Slurm glue): [`layout::prepare`],
//! [`layout::load`], [`status::scan`], and `sweep run-job DIR --index I`.

pub mod aggregate;
pub mod atomic;
pub mod bench;
pub mod canonical;
pub mod cli;
pub mod figures;
pub mod fit;
pub mod job;
pub mod layout;
pub mod plot;
pub mod progress;
pub mod runner;
pub mod single;
pub mod slurm;
pub mod status;
pub mod store;
pub mod sweep_def;
