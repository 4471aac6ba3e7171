//! Running jobs: one job with its checkpoints ([`job`]), a set of jobs on a thread pool with
//! one writer thread ([`runner`]), continuation chains in order ([`chains`]), `sweep single` ([`single`]), the progress display
//! ([`progress`]) and stop signals ([`interrupt`]).
//!
//! Reads the jobs [`crate::define`] expanded, writes job files through [`crate::store`] and
//! marks and files in the results directory through [`crate::results`]. Computes no
//! statistics.

pub mod chains;
pub mod checkpoint_file;
pub mod interrupt;
pub mod job;
pub mod progress;
pub mod runner;
pub mod single;
