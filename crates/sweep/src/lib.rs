//! # sweep: the batch runner of sediment-core
//!
//! Sweep definitions, parallel jobs, HDF5 job files, resume, ensembles and flux-law fits.
//! The binary (`main.rs`) only maps one `Result` to an exit code; everything is here.
//! Only [`store`] touches HDF5.

pub mod atomic;
pub mod bench;
pub mod canonical;
pub mod cli;
pub mod fit;
pub mod plot;
pub mod slurm;
pub mod store;
pub mod sweep_def;
