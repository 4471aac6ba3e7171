//! # sweep: the batch runner of sediment-core
//!
//! Sweep definitions, parallel jobs, HDF5 job files, resume, ensembles and flux-law fits.
//! The binary (`main.rs`) only maps one `Result` to an exit code; everything is here.

pub mod bench;
pub mod cli;
pub mod fit;
pub mod plot;
pub mod slurm;
