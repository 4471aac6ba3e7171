//! `summary.h5`: what `sweep aggregate` computed (per-job columns, ensembles over seeds,
//! fits), written and read back whole. Figures read it (`sweep plot`), never the job files.
//!
//! Object names come from [`schema::summary`](super::schema::summary); the numbers are
//! computed in [`crate::analyze::aggregate`].
//!
//! This file holds what the summary is ([`Summary`] and its per-job, ensemble and fit
//! tables); writing it is `write.rs`, reading it back (older layouts included) `read.rs`.
//! The parts a summary may lack, each with its tables and their objects' writing and
//! reading: the headline figures (`headline.rs`), the bursts (`bursts.rs`), the fluid under
//! feedback (`fluid.rs`), the
//! stationarity test (`stationarity.rs`), a continuation sweep's thresholds
//! (`thresholds.rs`) and the windows of bed age with their decay fits (`bed_age.rs`). Every type is re-exported here, so `crate::store::summary::X` names
//! it wherever it lives.

mod bed_age;
mod bursts;
mod fluid;
mod headline;
mod optional;
mod read;
mod stationarity;
mod stress_budget;
#[cfg(test)]
mod tests;
mod thresholds;
mod write;

pub use bed_age::{BedAgeFit, BedAgeTables, BedAgeWindow};
pub use bursts::{BurstJobs, BurstPoints, BurstTables};
pub use fluid::FluidTable;
pub use headline::{headline_col, HeadlineRow};
pub use read::read_summary;
pub use stationarity::{StationarityJobs, StationarityPoints, StationarityTables};
pub use stress_budget::StressBudgetPoints;
pub use thresholds::ThresholdRow;
pub use write::write_summary;

use sediment_core::SplitCriterion;

/// Per-job columns of summary.h5 (`jobs/…`), all of equal length.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SummaryJobs {
    /// Job ids.
    pub job_id: Vec<String>,
    /// Profile names.
    pub profile: Vec<String>,
    /// Ensemble labels.
    pub ensemble: Vec<String>,
    /// Shear velocities.
    pub u_star: Vec<f64>,
    /// Engine seeds.
    pub seed: Vec<u64>,
    /// Replica indices.
    pub seed_index: Vec<u64>,
    /// Saturated fluxes.
    pub q_sat: Vec<f64>,
    /// Their standard errors.
    pub q_sat_stderr: Vec<f64>,
    /// Transient lengths.
    pub transient_length: Vec<f64>,
    /// Simulated time at which each run ended (t0).
    pub t_stop: Vec<f64>,
    /// The rule that ended each run (`max_time`, `rel_err`, `abs_err`).
    pub stop_reason: Vec<String>,
    /// Wall seconds.
    pub wall_seconds: Vec<f64>,
    /// Engine version that ran each job.
    pub engine_version: Vec<String>,
    /// Git commit of the binary that ran each job.
    pub git_commit: Vec<String>,
}

/// The q(t) series of one ensemble kept for figures: per u*, the first seed's series and
/// the mean over the runs, padded with NaN to a common number of columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FluxSeriesTable {
    /// Columns of the padded matrices (the longest first-seed series).
    pub cols: usize,
    /// Seed index of the run shown as the first seed, per u*.
    pub first_seed: Vec<u64>,
    /// Its sample instants, row-major u* × `cols`.
    pub t: Vec<f64>,
    /// Its q(t), row-major u* × `cols`.
    pub q_first: Vec<f64>,
    /// Valid samples of the first seed per u*.
    pub n_first: Vec<u64>,
    /// q(t) averaged over every run at that u*, row-major u* × `cols`.
    pub q_mean: Vec<f64>,
    /// Valid samples of the mean per u* (the shortest run's length).
    pub n_mean: Vec<u64>,
}

impl FluxSeriesTable {
    /// Row `i`: (t, q of the first seed, mean q), each trimmed to its valid length.
    pub fn row(&self, i: usize) -> (&[f64], &[f64], &[f64]) {
        let start = i * self.cols;
        let nf = self.n_first[i] as usize;
        let nm = self.n_mean[i] as usize;
        (
            &self.t[start..start + nf],
            &self.q_first[start..start + nf],
            &self.q_mean[start..start + nm],
        )
    }
}

/// One ensemble (`ensemble/<e>`): per u*, statistics over seeds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EnsembleTable {
    /// Group name: the profile, plus `vary` values if any.
    pub label: String,
    /// Sorted shear velocities.
    pub u_star: Vec<f64>,
    /// Mean saturated flux over seeds.
    pub q_mean: Vec<f64>,
    /// Its standard error.
    pub q_sem: Vec<f64>,
    /// Seeds that contributed.
    pub n_seeds: Vec<u64>,
    /// Mean transient length.
    pub transient_mean: Vec<f64>,
    /// Mean simulated run length over seeds (t0).
    pub t_stop_mean: Vec<f64>,
    /// Seeds whose run the adaptive rule ended (target met).
    pub n_converged: Vec<u64>,
    /// Finished runs per u* (with or without a steady state).
    pub n_runs: Vec<u64>,
    /// Velocity bin edges (bins + 1).
    pub pdf_edges: Vec<f64>,
    /// Ensemble PDF, row-major u* × bins.
    pub pdf: Vec<f64>,
    /// Mean over seeds of the share of grain samples outside the PDF's velocity range
    /// (under- and overflow): the part of the distribution the PDF does not show.
    pub pdf_outside: Vec<f64>,
    /// q(t) for the figures.
    pub flux: FluxSeriesTable,
    /// The flux split and segregation over u*.
    pub regimes: RegimesTable,
    /// The fluid under feedback over u* (empty: not measured).
    pub fluid: FluidTable,
}

/// Motion regimes and segregation of one ensemble: per u*, statistics over seeds (as for
/// q: mean and standard error of the seeds' steady values), and the two u* of the split.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RegimesTable {
    /// One table per flux split, in [`SplitCriterion::ALL`]'s order ([`RegimesTable::split`];
    /// empty, NaN: a summary aggregated before that split existed).
    pub splits: [SplitTable; 3],
    /// The split the readings lead with (`hop`, `free_flight`; empty: before the choice).
    pub lead_criterion: String,
    /// Height bin edges of the class densities (empty: not measured).
    pub density_y_edges: Vec<f64>,
    /// The hop split's mean steady number densities, each row-major u* × height bins:
    /// rest, creep, saltation.
    pub hop_density: [Vec<f64>; 3],
    /// Height bin edges of the height-resolved PDF (empty: not kept).
    pub pdf_height_edges: Vec<f64>,
    /// The ensemble PDF per height bin, row-major (u* × height bins) × velocity bins.
    pub pdf_by_height: Vec<f64>,
    /// Height bin edges of the grain-borne shear stress profile (empty: not measured).
    pub grain_stress_y_edges: Vec<f64>,
    /// Mean over seeds of τ_g at each bin's lower edge, row-major u* × bins.
    pub grain_stress_tau: Vec<f64>,
    /// Its standard error over seeds (one seed: its batch-means error).
    pub grain_stress_tau_sem: Vec<f64>,
    /// Mean steady segregation index.
    pub segregation_mean: Vec<f64>,
    /// Its standard error.
    pub segregation_sem: Vec<f64>,
    /// Mean steady top-wall hits per t0.
    pub top_hits_mean: Vec<f64>,
    /// Mean over seeds of the steady bed surface y_s (l0; empty: aggregated before it).
    pub bed_surface_mean: Vec<f64>,
    /// Its standard error over seeds.
    pub bed_surface_sem: Vec<f64>,
}

impl RegimesTable {
    /// The table of the split under criterion `c`.
    pub fn split(&self, c: SplitCriterion) -> &SplitTable {
        &self.splits[c.index()]
    }
}

/// One split of the flux across u*: creep and saltation per u* and the two u* it defines.
#[derive(Debug, Clone, PartialEq)]
pub struct SplitTable {
    /// Mean steady creep flux.
    pub q_creep_mean: Vec<f64>,
    /// Its standard error.
    pub q_creep_sem: Vec<f64>,
    /// Mean steady saltation flux.
    pub q_saltation_mean: Vec<f64>,
    /// Its standard error.
    pub q_saltation_sem: Vec<f64>,
    /// q_saltation_mean / (q_creep_mean + q_saltation_mean).
    pub saltation_fraction: Vec<f64>,
    /// u* where saltation first carries as much flux as creep (NaN: not reached).
    pub saltation_onset_u_star: f64,
    /// Its standard error from the seeds.
    pub saltation_onset_u_star_err: f64,
    /// u* where 90 % of the flux is first saltation (NaN: not reached).
    pub all_saltating_u_star: f64,
    /// Its standard error from the seeds.
    pub all_saltating_u_star_err: f64,
    /// Mean steady share of the moving grains that saltate, per u* (empty: not measured).
    pub share_mean: Vec<f64>,
    /// Its standard error.
    pub share_sem: Vec<f64>,
    /// u* where half the moving grains first saltate (NaN: not reached).
    pub onset_by_number_u_star: f64,
    /// Its standard error from the seeds.
    pub onset_by_number_u_star_err: f64,
    /// u* where 90 % of the moving grains first saltate (NaN: not reached).
    pub all_by_number_u_star: f64,
    /// Its standard error from the seeds.
    pub all_by_number_u_star_err: f64,
}

impl Default for SplitTable {
    fn default() -> Self {
        SplitTable {
            q_creep_mean: Vec::new(),
            q_creep_sem: Vec::new(),
            q_saltation_mean: Vec::new(),
            q_saltation_sem: Vec::new(),
            saltation_fraction: Vec::new(),
            saltation_onset_u_star: f64::NAN,
            saltation_onset_u_star_err: f64::NAN,
            all_saltating_u_star: f64::NAN,
            all_saltating_u_star_err: f64::NAN,
            share_mean: Vec::new(),
            share_sem: Vec::new(),
            onset_by_number_u_star: f64::NAN,
            onset_by_number_u_star_err: f64::NAN,
            all_by_number_u_star: f64::NAN,
            all_by_number_u_star_err: f64::NAN,
        }
    }
}

/// One fitted law (`fits/<e>/<law>`).
#[derive(Debug, Clone, PartialEq)]
pub struct FitRecord {
    /// Ensemble label.
    pub ensemble: String,
    /// Law name.
    pub law: String,
    /// The formula.
    pub formula: String,
    /// Parameter names.
    pub params: Vec<String>,
    /// Values.
    pub values: Vec<f64>,
    /// Standard errors.
    pub stderr: Vec<f64>,
    /// Reduced χ².
    pub chi2_red: f64,
    /// Degrees of freedom.
    pub dof: u64,
    /// Points used.
    pub n_points: u64,
    /// Smallest u* used.
    pub u_star_min: f64,
    /// Largest u* used.
    pub u_star_max: f64,
    /// Lower end of the u* range the definition asked for (−∞: open).
    pub requested_u_star_min: f64,
    /// Upper end of the u* range the definition asked for (+∞: open).
    pub requested_u_star_max: f64,
    /// Why the fit is no result, reasons joined by `; ` (empty: it is one; `None`: the
    /// summary predates the check).
    pub flag: Option<String>,
}

impl FitRecord {
    /// Whether the fit was checked and found to be no result (its `flag` names why).
    pub fn flagged(&self) -> bool {
        self.flag.as_deref().is_some_and(|f| !f.is_empty())
    }
}
/// Everything in summary.h5.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Sweep name.
    pub sweep_name: String,
    /// Sweep fingerprint.
    pub fingerprint: String,
    /// Jobs in the sweep (done or not).
    pub jobs_total: u64,
    /// Per-job columns (finished jobs only).
    pub jobs: SummaryJobs,
    /// Ensembles.
    pub ensembles: Vec<EnsembleTable>,
    /// Fits.
    pub fits: Vec<FitRecord>,
    /// Headline figures, one row per ensemble (empty: aggregated before them).
    pub headline: Vec<HeadlineRow>,
    /// Bursts in the jobs' q(t) (`None`: aggregated before bursts were found).
    pub bursts: Option<BurstTables>,
    /// The thresholds of a continuation sweep's branches ([`crate::analyze::thresholds`];
    /// empty without continuation).
    pub thresholds: Vec<ThresholdRow>,
    /// The stationarity test of the jobs' steady parts ([`crate::analyze::stationarity`];
    /// `None`: aggregated before the test).
    pub stationarity: Option<StationarityTables>,
    /// q, segregation and packing per window of bed age, and the decay forms fitted to
    /// them ([`crate::analyze::bed_age`]; `None`: the definition has no `bed_age`, or
    /// aggregated before it).
    pub bed_age: Option<BedAgeTables>,
    /// The fixed profile's stress budget at the bed, per ensemble in the order of
    /// [`Self::ensembles`] ([`crate::analyze::stress_budget`]; `None` for an ensemble without
    /// τ_g or densities; empty: aggregated before the budget).
    pub stress_budget: Vec<Option<StressBudgetPoints>>,
}
/// HDF5 group names may not contain `/`.
pub fn group_name(label: &str) -> String {
    label.replace('/', "_")
}
