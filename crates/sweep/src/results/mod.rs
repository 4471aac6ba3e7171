//! The results directory on disk: where each file lives and `sweep.json` ([`sweep_dir`]),
//! the state of every job read from the files alone ([`status`]) and one run per directory
//! ([`lock`]). Files are created atomically through [`crate::atomic`].
//!
//! Knows file names and the directory's life cycle, not the contents of job files
//! (that is [`crate::store`]).

pub mod lock;
pub mod status;
pub mod sweep_dir;
