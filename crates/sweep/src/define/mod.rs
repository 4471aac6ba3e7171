//! What a sweep is, before anything runs: the definition format (`sweeps/*.json`), its
//! expansion into jobs, each job's identity (id, engine seed, parameter hash), the
//! canonical JSON every hash is computed over, and what each job is projected to cost
//! ([`cost`]).
//!
//! Data flow: `define` → [`crate::execute`] (runs the jobs) → [`crate::store`] (job files)
//! → [`crate::analyze`] (summary) → [`crate::figures`]. Nothing here touches a results
//! directory or HDF5.

pub mod bed_age;
pub mod bursts;
pub mod canonical;
pub mod continuation;
pub mod cost;
pub mod expand;
pub mod fit_ranges;
pub mod format;
pub mod identity;
pub mod scenario;
pub mod validate;

pub use bed_age::BedAge;
pub use bursts::BurstRule;
pub use continuation::{Branch, Continuation};
pub use expand::{ensemble_label, expand, parse, read_definition, Expanded, SweepJob};
pub use format::{
    from_json, DefError, FitRange, ProfileGrid, SweepDef, VaryMode, DEFAULT_CHECKPOINT_SECONDS,
    MAX_JOBS,
};
pub use identity::fingerprint;
