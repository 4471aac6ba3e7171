//! Job files (`jobs/<id>.h5`, and what `sweep single` writes): what a job file holds for
//! the rest of the crate ([`JobMeta`], [`JobRecord`]), written from an engine `RunOutput`
//! and the bed the run ended with ([`write`]), validated against [`super::schema::JOB_FILE`]
//! and read back ([`read`]), older layouts included ([`legacy`]).
//!
//! Object names come from [`super::schema::job`]; engine records with a schema group
//! travel through [`super::record_io`], field by field, so that code here decides only
//! which group a record goes to (an observable switched off gives empty datasets, so the
//! layout is always complete).

pub(crate) mod legacy;
pub mod read;
#[cfg(test)]
pub(crate) mod tests;
pub mod write;

pub(crate) use read::get_frames;
pub use read::{
    read_job, read_job_age_series, read_job_bed, read_job_frames, read_job_regimes,
    read_job_seconds, read_job_split_series, read_job_stop, validate_job, AgeSeries, SplitSeries,
};
pub(crate) use write::put_frames;
pub use write::{write_job, write_job_with_bed};

use sediment_core::{
    FluidFeedback, FluxSeries, GrainStress, RegimeSeries, Stationarity, StopRecord,
};

/// Identity and bookkeeping of a job, stored as root attributes.
#[derive(Debug, Clone, PartialEq)]
pub struct JobMeta {
    /// Stable job id.
    pub job_id: String,
    /// Profile name.
    pub profile: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Engine seed (`run.seed`).
    pub seed: u64,
    /// Replica index within the sweep.
    pub seed_index: u32,
    /// Canonical JSON of the full scenario.
    pub scenario_json: String,
    /// sha256 of `scenario_json`.
    pub params_hash: String,
    /// Engine version that produced the file.
    pub engine_version: String,
    /// Commit of the sweep binary.
    pub git_commit: String,
    /// Wall time spent, summed over resumes (s).
    pub wall_seconds: f64,
    /// Events executed by the engine.
    pub events: u64,
    /// Number of grains.
    pub n_grains: u64,
    /// Ensemble label (profile plus `vary` values).
    pub ensemble: String,
    /// The job whose final bed the run started from (a continuation link), if any.
    pub after_job: Option<String>,
}

/// What aggregation needs from a job file, group by group.
#[derive(Debug, Clone, PartialEq)]
pub struct JobRecord {
    /// Root attributes.
    pub meta: JobMeta,
    /// Saturated flux (NaN if no steady state was found).
    pub q_sat: f64,
    /// Its standard error.
    pub q_sat_stderr: f64,
    /// Transient length (t0).
    pub transient_length: f64,
    /// How the run ended (group `stop`).
    pub stop: StopRecord,
    /// The stationarity test of the steady part (group `stationarity`; `None`: absent, as
    /// in job files written before it: [`crate::analyze::aggregate`] then recomputes it
    /// from `flux/q`).
    pub stationarity: Option<Stationarity>,
    /// q(t) (group `flux`).
    pub flux: FluxSeries,
    /// Velocity bin edges.
    pub pdf_edges: Vec<f64>,
    /// PDF over velocity, summed over height bins.
    pub pdf: Vec<f64>,
    /// Share of the grain samples of the PDF's steady part outside its velocity range.
    pub pdf_outside: f64,
    /// Height bin edges of the PDF (l0).
    pub pdf_height_edges: Vec<f64>,
    /// The PDF per height bin, height bins × velocity bins, normalised over all.
    pub pdf_by_height: Vec<f64>,
    /// Height bin edges of the profiles (l0).
    pub profile_y_edges: Vec<f64>,
    /// The regimes and the flux splits (group `regimes` and one group per criterion),
    /// steady values only: the per-sample series are dropped on reading (read them with
    /// [`read_job_split_series`]). [`RegimeSeries::off`] where the observer was off.
    pub regimes: RegimeSeries,
    /// Steady segregation index (NaN: segregation off or no steady state).
    pub segregation_index_sat: f64,
    /// Its standard error.
    pub segregation_index_sat_stderr: f64,
    /// The grain-borne shear stress profile (group `grain_stress`; `None`: not measured).
    pub grain_stress: Option<GrainStress>,
    /// Mean bed surface y_s over the steady part's samples (`regimes/bed_surface` at
    /// t ≥ the transient length, l0; NaN: regimes off or no steady sample).
    pub bed_surface_steady: f64,
    /// The fluid under feedback (group `fluid`; `None`: feedback off, or not measured).
    pub fluid: Option<FluidFeedback>,
}
