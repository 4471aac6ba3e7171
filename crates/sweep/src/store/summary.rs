//! `summary.h5`: what `sweep aggregate` computed (per-job columns, ensembles over seeds,
//! fits), written and read back whole. Figures read it (`sweep plot`), never the job files.
//!
//! Object names come from [`schema::summary`]; the numbers are computed in
//! [`crate::analyze::aggregate`].

use super::schema::{self, summary as s};
use super::{
    create_file, get_attr_f64s, get_attr_strs, get_f64, get_f64_matrix, get_f64s, get_str,
    get_strs, get_u64, get_u64s, h5, new_group, put_attr_f64s, put_attr_strs, put_f64,
    put_f64_matrix, put_f64s, put_str, put_strs, put_u64, put_u64s, schema_group, validate_layout,
    StoreError,
};
use crate::atomic;
use hdf5::{File, Group};
use sediment_core::SplitCriterion;
use std::path::Path;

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
#[derive(Debug, Clone, PartialEq)]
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

/// The headline figures of one ensemble (`headline`, one row per ensemble): computed in
/// [`crate::analyze::headline`] from the ensemble and its fits. NaN where a figure does
/// not exist (no fit, the grid misses a reference u*, no crossing).
#[derive(Debug, Clone, PartialEq)]
pub struct HeadlineRow {
    /// Ensemble label.
    pub ensemble: String,
    /// The numbers, in the order of [`schema::summary::HEADLINE_VALUES`] (each named
    /// there).
    pub values: [f64; 22],
}

/// Positions in [`HeadlineRow::values`].
pub mod headline_col {
    /// Lowest moving grid u*.
    pub const FIRST_MOVING: usize = 0;
    /// The grid u* below it.
    pub const LAST_RESTING: usize = 1;
    /// Shifted quadratic u_t (then its error).
    pub const U_T_SHIFTED: usize = 2;
    /// Shifted quadratic b (then its error).
    pub const B_SHIFTED: usize = 4;
    /// Power-law u_t (then its error).
    pub const U_T_POWER: usize = 6;
    /// Power-law n (then its error).
    pub const N_POWER: usize = 8;
    /// Lower reference u*, then q there and its error.
    pub const Q_LOW: usize = 10;
    /// Upper reference u*, then q there and its error.
    pub const Q_HIGH: usize = 13;
    /// q_high / q_low (then its error).
    pub const Q_RATIO: usize = 16;
    /// Hop onset by flux (then its error).
    pub const HOP_ONSET: usize = 18;
    /// Hop onset by number (then its error).
    pub const HOP_ONSET_BY_NUMBER: usize = 20;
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
}

/// The stationarity test's columns: `stationarity_z_threshold` at the root, the `jobs/`
/// and `ensemble/<e>/` stationarity objects.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityTables {
    /// The threshold on |z| (NaN if the jobs' differ).
    pub z_threshold: f64,
    /// Per job, in the order of [`SummaryJobs`].
    pub jobs: StationarityJobs,
    /// Per ensemble, in the order of [`Summary::ensembles`].
    pub ensembles: Vec<StationarityPoints>,
}

/// Per-job stationarity columns.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityJobs {
    /// z of the drift test (NaN: untested).
    pub z: Vec<f64>,
    /// Its two-sided p-value.
    pub p: Vec<f64>,
    /// 1 steady, 0 drifting or untested.
    pub steady: Vec<u64>,
    /// Error of q_sat from τ_int.
    pub q_sat_err_iat: Vec<f64>,
    /// τ_int (t0).
    pub tau_int: Vec<f64>,
}

/// One ensemble's stationarity per u*.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StationarityPoints {
    /// Seeds that pass.
    pub n_steady: Vec<u64>,
    /// Σ z / √k over the tested seeds.
    pub z_combined: Vec<f64>,
    /// Mean per-run error of q_sat from τ_int.
    pub q_err_iat_mean: Vec<f64>,
}

/// One branch's threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct ThresholdRow {
    /// The branch's ensemble label (`log;branch=up`).
    pub ensemble: String,
    /// Mean crossing u* over the seeds that cross (NaN: none).
    pub u_star: f64,
    /// Its standard error over those seeds (NaN with fewer than 2).
    pub u_star_err: f64,
    /// Seeds that cross inside the grid.
    pub crossed: u64,
    /// Seeds censored at the branch's start (moving at the first up point, resting at the
    /// first down point).
    pub censored_start: u64,
    /// Seeds that never cross.
    pub censored_end: u64,
    /// Largest half grid step among the crossings (NaN: none).
    pub half_step: f64,
}

/// Bursts in the jobs' q(t), found by [`crate::analyze::bursts`] (docs/layout.md:
/// the `burst_*` objects of the root, of `jobs` and of `ensemble/<e>`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstTables {
    /// The rule's k (robust standard deviations above the median).
    pub k: f64,
    /// The rule's floor of the threshold (l0²/t0).
    pub q_floor: f64,
    /// The rule's settle time (t0).
    pub settle: f64,
    /// The rule's merge gap (t0).
    pub merge_gap: f64,
    /// Edges of the waiting-time histogram's bins (t0), shared by every ensemble.
    pub waiting_edges: Vec<f64>,
    /// Per job, in the order of [`SummaryJobs`].
    pub jobs: BurstJobs,
    /// Per ensemble, in the order of [`Summary::ensembles`].
    pub ensembles: Vec<BurstPoints>,
}

/// Per-job burst columns (`jobs/burst_*`), in the order of [`SummaryJobs`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstJobs {
    /// Threshold q_b used (NaN: no sample after settle).
    pub threshold: Vec<f64>,
    /// Median of the considered samples.
    pub noise_median: Vec<f64>,
    /// 1.4826 × their median absolute deviation.
    pub noise_sd: Vec<f64>,
    /// Bursts.
    pub count: Vec<u64>,
    /// Bursts per t0 of considered time.
    pub rate: Vec<f64>,
    /// Considered time (t0; empty in a summary that predates it).
    pub time: Vec<f64>,
    /// Mean duration (t0; NaN: none).
    pub mean_duration: Vec<f64>,
    /// The burst flux, Σ q Δt over the bursts per t0 of considered time (l0²/t0; empty in
    /// a summary that predates it).
    pub burst_flux: Vec<f64>,
    /// Share of the considered samples in bursts.
    pub time_fraction: Vec<f64>,
    /// 1: the bed rests (q ≤ q_floor) in at least half the samples (the job enters the
    /// per-u* statistics).
    pub intermittent: Vec<u64>,
    /// 1: the last burst reaches the end of the series.
    pub censored: Vec<u64>,
}

/// One ensemble's bursts per u* (`ensemble/<e>/burst_*`), over its intermittent seeds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BurstPoints {
    /// Intermittent seeds.
    pub n_intermittent: Vec<u64>,
    /// Their bursts, summed.
    pub count: Vec<u64>,
    /// Their considered time, summed (t0; empty in a summary that predates it).
    pub time: Vec<f64>,
    /// Mean rate (per t0).
    pub rate_mean: Vec<f64>,
    /// Its standard error.
    pub rate_sem: Vec<f64>,
    /// Mean burst flux (l0²/t0) over the seeds whose burst flux is known (empty in a
    /// summary that predates it).
    pub burst_flux_mean: Vec<f64>,
    /// Its standard error.
    pub burst_flux_sem: Vec<f64>,
    /// Seeds in that mean.
    pub burst_flux_n: Vec<u64>,
    /// Mean duration of all their bursts (t0).
    pub duration_mean: Vec<f64>,
    /// Their waiting times pooled: counts, row-major u* × bins.
    pub waiting_hist: Vec<f64>,
}

/// HDF5 group names may not contain `/`.
pub fn group_name(label: &str) -> String {
    label.replace('/', "_")
}

/// Writes summary.h5 atomically.
pub fn write_summary(path: &Path, sm: &Summary) -> Result<(), StoreError> {
    atomic::write_with(path, |tmp| -> Result<(), StoreError> {
        let file = create_file(tmp).map_err(h5(path))?;
        write_contents(&file, sm).map_err(h5(path))?;
        super::digest::stamp(&file).map_err(h5(path))?;
        file.close().map_err(h5(path))
    })
}

fn write_contents(file: &File, sm: &Summary) -> hdf5::Result<()> {
    put_str(file, &s::SWEEP_NAME, &sm.sweep_name)?;
    put_str(file, &s::FINGERPRINT, &sm.fingerprint)?;
    put_u64(file, &s::JOBS_TOTAL, sm.jobs_total)?;
    put_u64(file, &s::JOBS_DONE, sm.jobs.job_id.len() as u64)?;
    let j = &sm.jobs;
    let g = schema_group(file, &s::JOBS)?;
    put_strs(&g, &s::JOB_ID, &j.job_id)?;
    put_strs(&g, &s::PROFILE, &j.profile)?;
    put_strs(&g, &s::ENSEMBLE, &j.ensemble)?;
    put_f64s(&g, &s::U_STAR, &j.u_star)?;
    put_u64s(&g, &s::SEED, &j.seed)?;
    put_u64s(&g, &s::SEED_INDEX, &j.seed_index)?;
    put_f64s(&g, &s::Q_SAT, &j.q_sat)?;
    put_f64s(&g, &s::Q_SAT_STDERR, &j.q_sat_stderr)?;
    put_f64s(&g, &s::TRANSIENT_LENGTH, &j.transient_length)?;
    put_f64s(&g, &s::T_STOP, &j.t_stop)?;
    put_strs(&g, &s::STOP_REASON, &j.stop_reason)?;
    put_f64s(&g, &s::WALL_SECONDS, &j.wall_seconds)?;
    put_strs(&g, &s::ENGINE_VERSION, &j.engine_version)?;
    put_strs(&g, &s::GIT_COMMIT, &j.git_commit)?;
    let bursts = sm.bursts.as_ref();
    if let Some(b) = bursts {
        write_burst_rule(file, b)?;
        write_burst_jobs(&g, &b.jobs)?;
    }
    let stationarity = sm.stationarity.as_ref();
    if let Some(st) = stationarity {
        put_f64(file, &s::STATIONARITY_Z_THRESHOLD, st.z_threshold)?;
        put_f64s(&g, &s::JOB_STATIONARITY_Z, &st.jobs.z)?;
        put_f64s(&g, &s::JOB_STATIONARITY_P, &st.jobs.p)?;
        put_u64s(&g, &s::JOB_STATIONARITY_STEADY, &st.jobs.steady)?;
        put_f64s(&g, &s::JOB_Q_SAT_ERR_IAT, &st.jobs.q_sat_err_iat)?;
        put_f64s(&g, &s::JOB_TAU_INT, &st.jobs.tau_int)?;
    }
    let ens = new_group(file, s::ENSEMBLES_PARENT)?;
    for (i, e) in sm.ensembles.iter().enumerate() {
        let g = write_ensemble(&ens, e)?;
        if let Some(b) = bursts {
            write_burst_points(&g, &b.ensembles[i], b.waiting_edges.len().saturating_sub(1))?;
        }
        if let Some(st) = stationarity {
            let p = &st.ensembles[i];
            put_u64s(&g, &s::ENS_N_STEADY, &p.n_steady)?;
            put_f64s(&g, &s::ENS_STATIONARITY_Z_COMBINED, &p.z_combined)?;
            put_f64s(&g, &s::ENS_Q_ERR_IAT_MEAN, &p.q_err_iat_mean)?;
        }
    }
    let fits = new_group(file, s::FITS_PARENT)?;
    for f in &sm.fits {
        let parent = match fits.group(&group_name(&f.ensemble)) {
            Ok(g) => g,
            Err(_) => new_group(&fits, &group_name(&f.ensemble))?,
        };
        write_fit(&parent, f)?;
    }
    write_headline(file, &sm.headline)?;
    write_thresholds(file, &sm.thresholds)
}

fn write_thresholds(file: &File, rows: &[ThresholdRow]) -> hdf5::Result<()> {
    if rows.is_empty() {
        return Ok(());
    }
    let g = schema_group(file, &s::THRESHOLDS)?;
    let f64s = |f: fn(&ThresholdRow) -> f64| rows.iter().map(f).collect::<Vec<_>>();
    let u64s = |f: fn(&ThresholdRow) -> u64| rows.iter().map(f).collect::<Vec<_>>();
    let labels: Vec<String> = rows.iter().map(|r| r.ensemble.clone()).collect();
    put_strs(&g, &s::THRESHOLD_ENSEMBLE, &labels)?;
    put_f64s(&g, &s::THRESHOLD_U_STAR, &f64s(|r| r.u_star))?;
    put_f64s(&g, &s::THRESHOLD_U_STAR_ERR, &f64s(|r| r.u_star_err))?;
    put_u64s(&g, &s::THRESHOLD_CROSSED, &u64s(|r| r.crossed))?;
    put_u64s(
        &g,
        &s::THRESHOLD_CENSORED_START,
        &u64s(|r| r.censored_start),
    )?;
    put_u64s(&g, &s::THRESHOLD_CENSORED_END, &u64s(|r| r.censored_end))?;
    put_f64s(&g, &s::THRESHOLD_HALF_STEP, &f64s(|r| r.half_step))
}

fn read_thresholds(file: &File) -> hdf5::Result<Vec<ThresholdRow>> {
    let Ok(g) = file.group(s::THRESHOLDS.path) else {
        return Ok(Vec::new());
    };
    let labels = get_strs(&g, &s::THRESHOLD_ENSEMBLE)?;
    let (u, err) = (
        get_f64s(&g, &s::THRESHOLD_U_STAR)?,
        get_f64s(&g, &s::THRESHOLD_U_STAR_ERR)?,
    );
    let crossed = get_u64s(&g, &s::THRESHOLD_CROSSED)?;
    let start = get_u64s(&g, &s::THRESHOLD_CENSORED_START)?;
    let end = get_u64s(&g, &s::THRESHOLD_CENSORED_END)?;
    let half = get_f64s(&g, &s::THRESHOLD_HALF_STEP)?;
    Ok((0..labels.len())
        .map(|i| ThresholdRow {
            ensemble: labels[i].clone(),
            u_star: u[i],
            u_star_err: err[i],
            crossed: crossed[i],
            censored_start: start[i],
            censored_end: end[i],
            half_step: half[i],
        })
        .collect())
}

fn write_headline(file: &File, rows: &[HeadlineRow]) -> hdf5::Result<()> {
    if rows.is_empty() {
        return Ok(());
    }
    let g = schema_group(file, &s::HEADLINE)?;
    let labels: Vec<String> = rows.iter().map(|r| r.ensemble.clone()).collect();
    put_strs(&g, &s::HEADLINE_ENSEMBLE, &labels)?;
    for (k, o) in s::HEADLINE_VALUES.iter().enumerate() {
        let column: Vec<f64> = rows.iter().map(|r| r.values[k]).collect();
        put_f64s(&g, o, &column)?;
    }
    Ok(())
}

fn read_headline(file: &File) -> hdf5::Result<Vec<HeadlineRow>> {
    let Ok(g) = file.group(s::HEADLINE.path) else {
        return Ok(Vec::new());
    };
    let labels = get_strs(&g, &s::HEADLINE_ENSEMBLE)?;
    let mut rows: Vec<HeadlineRow> = labels
        .into_iter()
        .map(|ensemble| HeadlineRow {
            ensemble,
            values: [f64::NAN; 22],
        })
        .collect();
    for (k, o) in s::HEADLINE_VALUES.iter().enumerate() {
        for (r, v) in rows.iter_mut().zip(get_f64s(&g, o)?) {
            r.values[k] = v;
        }
    }
    Ok(rows)
}

fn write_burst_rule(file: &File, b: &BurstTables) -> hdf5::Result<()> {
    put_f64(file, &s::BURST_K, b.k)?;
    put_f64(file, &s::BURST_Q_FLOOR, b.q_floor)?;
    put_f64(file, &s::BURST_SETTLE, b.settle)?;
    put_f64(file, &s::BURST_MERGE_GAP, b.merge_gap)?;
    put_attr_f64s(file, &s::BURST_WAITING_EDGES, &b.waiting_edges)
}

fn write_burst_jobs(g: &Group, j: &BurstJobs) -> hdf5::Result<()> {
    put_f64s(g, &s::JOB_BURST_THRESHOLD, &j.threshold)?;
    put_f64s(g, &s::JOB_BURST_NOISE_MEDIAN, &j.noise_median)?;
    put_f64s(g, &s::JOB_BURST_NOISE_SD, &j.noise_sd)?;
    put_u64s(g, &s::JOB_BURST_COUNT, &j.count)?;
    put_f64s(g, &s::JOB_BURST_RATE, &j.rate)?;
    put_f64s(g, &s::JOB_BURST_TIME, &j.time)?;
    put_f64s(g, &s::JOB_BURST_MEAN_DURATION, &j.mean_duration)?;
    put_f64s(g, &s::JOB_BURST_FLUX, &j.burst_flux)?;
    put_f64s(g, &s::JOB_BURST_TIME_FRACTION, &j.time_fraction)?;
    put_u64s(g, &s::JOB_BURST_INTERMITTENT, &j.intermittent)?;
    put_u64s(g, &s::JOB_BURST_CENSORED, &j.censored)
}

fn write_burst_points(g: &Group, p: &BurstPoints, bins: usize) -> hdf5::Result<()> {
    put_u64s(g, &s::ENS_BURST_N_INTERMITTENT, &p.n_intermittent)?;
    put_u64s(g, &s::ENS_BURST_COUNT, &p.count)?;
    put_f64s(g, &s::ENS_BURST_TIME, &p.time)?;
    put_f64s(g, &s::ENS_BURST_RATE_MEAN, &p.rate_mean)?;
    put_f64s(g, &s::ENS_BURST_RATE_SEM, &p.rate_sem)?;
    put_f64s(g, &s::ENS_BURST_FLUX_MEAN, &p.burst_flux_mean)?;
    put_f64s(g, &s::ENS_BURST_FLUX_SEM, &p.burst_flux_sem)?;
    put_u64s(g, &s::ENS_BURST_FLUX_N, &p.burst_flux_n)?;
    put_f64s(g, &s::ENS_BURST_DURATION_MEAN, &p.duration_mean)?;
    let rows = p.n_intermittent.len();
    put_f64_matrix(g, &s::ENS_BURST_WAITING_HIST, rows, bins, &p.waiting_hist)
}

/// The stationarity objects of a summary; `None` where it predates them (no
/// `stationarity_z_threshold`).
fn read_stationarity(file: &File, ensembles: &[Group]) -> hdf5::Result<Option<StationarityTables>> {
    if file.attr(s::STATIONARITY_Z_THRESHOLD.name).is_err() {
        return Ok(None);
    }
    let g = file.group(s::JOBS.path)?;
    let jobs = StationarityJobs {
        z: get_f64s(&g, &s::JOB_STATIONARITY_Z)?,
        p: get_f64s(&g, &s::JOB_STATIONARITY_P)?,
        steady: get_u64s(&g, &s::JOB_STATIONARITY_STEADY)?,
        q_sat_err_iat: get_f64s(&g, &s::JOB_Q_SAT_ERR_IAT)?,
        tau_int: get_f64s(&g, &s::JOB_TAU_INT)?,
    };
    let mut points = Vec::new();
    for e in ensembles {
        points.push(StationarityPoints {
            n_steady: get_u64s(e, &s::ENS_N_STEADY)?,
            z_combined: get_f64s(e, &s::ENS_STATIONARITY_Z_COMBINED)?,
            q_err_iat_mean: get_f64s(e, &s::ENS_Q_ERR_IAT_MEAN)?,
        });
    }
    Ok(Some(StationarityTables {
        z_threshold: get_f64(file, &s::STATIONARITY_Z_THRESHOLD)?,
        jobs,
        ensembles: points,
    }))
}

/// The burst objects of a summary; `None` where it predates them (no `burst_k`).
fn read_bursts(file: &File, ensembles: &[Group]) -> hdf5::Result<Option<BurstTables>> {
    if file.attr(s::BURST_K.name).is_err() {
        return Ok(None);
    }
    let g = file.group(s::JOBS.path)?;
    let jobs = BurstJobs {
        threshold: get_f64s(&g, &s::JOB_BURST_THRESHOLD)?,
        noise_median: get_f64s(&g, &s::JOB_BURST_NOISE_MEDIAN)?,
        noise_sd: get_f64s(&g, &s::JOB_BURST_NOISE_SD)?,
        count: get_u64s(&g, &s::JOB_BURST_COUNT)?,
        rate: get_f64s(&g, &s::JOB_BURST_RATE)?,
        time: opt_f64s(&g, &s::JOB_BURST_TIME)?,
        mean_duration: get_f64s(&g, &s::JOB_BURST_MEAN_DURATION)?,
        burst_flux: opt_f64s(&g, &s::JOB_BURST_FLUX)?,
        time_fraction: get_f64s(&g, &s::JOB_BURST_TIME_FRACTION)?,
        intermittent: get_u64s(&g, &s::JOB_BURST_INTERMITTENT)?,
        censored: get_u64s(&g, &s::JOB_BURST_CENSORED)?,
    };
    let mut points = Vec::new();
    for e in ensembles {
        points.push(BurstPoints {
            n_intermittent: get_u64s(e, &s::ENS_BURST_N_INTERMITTENT)?,
            count: get_u64s(e, &s::ENS_BURST_COUNT)?,
            time: opt_f64s(e, &s::ENS_BURST_TIME)?,
            rate_mean: get_f64s(e, &s::ENS_BURST_RATE_MEAN)?,
            rate_sem: get_f64s(e, &s::ENS_BURST_RATE_SEM)?,
            burst_flux_mean: opt_f64s(e, &s::ENS_BURST_FLUX_MEAN)?,
            burst_flux_sem: opt_f64s(e, &s::ENS_BURST_FLUX_SEM)?,
            burst_flux_n: opt_u64s(e, &s::ENS_BURST_FLUX_N)?,
            duration_mean: get_f64s(e, &s::ENS_BURST_DURATION_MEAN)?,
            waiting_hist: get_f64_matrix(e, &s::ENS_BURST_WAITING_HIST)?.0,
        });
    }
    Ok(Some(BurstTables {
        k: get_f64(file, &s::BURST_K)?,
        q_floor: get_f64(file, &s::BURST_Q_FLOOR)?,
        settle: get_f64(file, &s::BURST_SETTLE)?,
        merge_gap: get_f64(file, &s::BURST_MERGE_GAP)?,
        waiting_edges: get_attr_f64s(file, &s::BURST_WAITING_EDGES)?,
        jobs,
        ensembles: points,
    }))
}

fn write_ensemble(parent: &Group, e: &EnsembleTable) -> hdf5::Result<Group> {
    let g = new_group(parent, &group_name(&e.label))?;
    let rows = e.u_star.len();
    put_f64s(&g, &s::ENS_U_STAR, &e.u_star)?;
    put_f64s(&g, &s::ENS_Q_MEAN, &e.q_mean)?;
    put_f64s(&g, &s::ENS_Q_SEM, &e.q_sem)?;
    put_u64s(&g, &s::ENS_N_SEEDS, &e.n_seeds)?;
    put_f64s(&g, &s::ENS_TRANSIENT_MEAN, &e.transient_mean)?;
    put_f64s(&g, &s::ENS_T_STOP_MEAN, &e.t_stop_mean)?;
    put_u64s(&g, &s::ENS_N_CONVERGED, &e.n_converged)?;
    put_u64s(&g, &s::ENS_N_RUNS, &e.n_runs)?;
    put_f64s(&g, &s::ENS_PDF_EDGES, &e.pdf_edges)?;
    let bins = e.pdf_edges.len().saturating_sub(1);
    put_f64_matrix(&g, &s::ENS_PDF, rows, bins, &e.pdf)?;
    put_f64s(&g, &s::ENS_PDF_OUTSIDE, &e.pdf_outside)?;
    let f = &e.flux;
    put_u64s(&g, &s::ENS_FLUX_FIRST_SEED, &f.first_seed)?;
    put_f64_matrix(&g, &s::ENS_FLUX_T, rows, f.cols, &f.t)?;
    put_f64_matrix(&g, &s::ENS_FLUX_Q_FIRST, rows, f.cols, &f.q_first)?;
    put_u64s(&g, &s::ENS_FLUX_N_FIRST, &f.n_first)?;
    put_f64_matrix(&g, &s::ENS_FLUX_Q_MEAN, rows, f.cols, &f.q_mean)?;
    put_u64s(&g, &s::ENS_FLUX_N_MEAN, &f.n_mean)?;
    let r = &e.regimes;
    put_f64s(&g, &s::ENS_SEGREGATION_MEAN, &r.segregation_mean)?;
    put_f64s(&g, &s::ENS_SEGREGATION_SEM, &r.segregation_sem)?;
    put_f64s(&g, &s::ENS_TOP_HITS_MEAN, &r.top_hits_mean)?;
    for c in SplitCriterion::ALL {
        write_split(&g, r.split(c), s::split_names(c))?;
    }
    put_str(&g, &s::ENS_REGIME_CRITERION, &r.lead_criterion)?;
    let hb = r.density_y_edges.len().saturating_sub(1);
    put_f64s(&g, &s::ENS_DENSITY_Y_EDGES, &r.density_y_edges)?;
    let names = [
        &s::ENS_HOP_DENSITY_REST,
        &s::ENS_HOP_DENSITY_CREEP,
        &s::ENS_HOP_DENSITY_SALTATION,
    ];
    for (o, d) in names.into_iter().zip(&r.hop_density) {
        put_f64_matrix(&g, o, if hb > 0 { rows } else { 0 }, hb, d)?;
    }
    put_f64s(&g, &s::ENS_PDF_HEIGHT_EDGES, &r.pdf_height_edges)?;
    let hp = r.pdf_height_edges.len().saturating_sub(1);
    put_f64_matrix(&g, &s::ENS_PDF_BY_HEIGHT, rows * hp, bins, &r.pdf_by_height)?;
    let gb = r.grain_stress_y_edges.len().saturating_sub(1);
    let gr = if gb > 0 { rows } else { 0 };
    put_f64s(&g, &s::ENS_GRAIN_STRESS_Y_EDGES, &r.grain_stress_y_edges)?;
    put_f64_matrix(&g, &s::ENS_GRAIN_STRESS_TAU, gr, gb, &r.grain_stress_tau)?;
    put_f64_matrix(
        &g,
        &s::ENS_GRAIN_STRESS_TAU_SEM,
        gr,
        gb,
        &r.grain_stress_tau_sem,
    )?;
    Ok(g)
}

fn write_split(g: &Group, t: &SplitTable, n: &s::SplitNames) -> hdf5::Result<()> {
    put_f64s(g, &n.q_creep_mean, &t.q_creep_mean)?;
    put_f64s(g, &n.q_creep_sem, &t.q_creep_sem)?;
    put_f64s(g, &n.q_saltation_mean, &t.q_saltation_mean)?;
    put_f64s(g, &n.q_saltation_sem, &t.q_saltation_sem)?;
    put_f64s(g, &n.saltation_fraction, &t.saltation_fraction)?;
    put_f64(g, &n.onset, t.saltation_onset_u_star)?;
    put_f64(g, &n.onset_err, t.saltation_onset_u_star_err)?;
    put_f64(g, &n.all, t.all_saltating_u_star)?;
    put_f64(g, &n.all_err, t.all_saltating_u_star_err)?;
    put_f64s(g, &n.share_mean, &t.share_mean)?;
    put_f64s(g, &n.share_sem, &t.share_sem)?;
    put_f64(g, &n.onset_by_number, t.onset_by_number_u_star)?;
    put_f64(g, &n.onset_by_number_err, t.onset_by_number_u_star_err)?;
    put_f64(g, &n.all_by_number, t.all_by_number_u_star)?;
    put_f64(g, &n.all_by_number_err, t.all_by_number_u_star_err)
}

/// An optional dataset: empty where the summary predates it.
fn opt_f64s(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<f64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    get_f64s(g, o)
}

/// An optional u64 dataset: empty where the summary predates it.
fn opt_u64s(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<u64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    get_u64s(g, o)
}

/// An optional matrix: empty where the summary predates it.
fn opt_matrix(g: &Group, o: &schema::Object) -> hdf5::Result<Vec<f64>> {
    if g.dataset(o.name).is_err() {
        return Ok(Vec::new());
    }
    Ok(get_f64_matrix(g, o)?.0)
}

/// An optional attribute: NaN where the summary predates it.
fn opt_f64(g: &Group, o: &schema::Object) -> hdf5::Result<f64> {
    if g.attr(o.name).is_err() {
        return Ok(f64::NAN);
    }
    get_f64(g, o)
}

/// One split of an ensemble group; the default (empty, NaN) where it is optional and the
/// summary predates it.
fn read_split(g: &Group, n: &s::SplitNames) -> hdf5::Result<SplitTable> {
    if !n.q_creep_mean.required && g.dataset(n.q_creep_mean.name).is_err() {
        return Ok(SplitTable::default());
    }
    Ok(SplitTable {
        q_creep_mean: get_f64s(g, &n.q_creep_mean)?,
        q_creep_sem: get_f64s(g, &n.q_creep_sem)?,
        q_saltation_mean: get_f64s(g, &n.q_saltation_mean)?,
        q_saltation_sem: get_f64s(g, &n.q_saltation_sem)?,
        saltation_fraction: get_f64s(g, &n.saltation_fraction)?,
        saltation_onset_u_star: get_f64(g, &n.onset)?,
        saltation_onset_u_star_err: get_f64(g, &n.onset_err)?,
        all_saltating_u_star: get_f64(g, &n.all)?,
        all_saltating_u_star_err: get_f64(g, &n.all_err)?,
        share_mean: opt_f64s(g, &n.share_mean)?,
        share_sem: opt_f64s(g, &n.share_sem)?,
        onset_by_number_u_star: opt_f64(g, &n.onset_by_number)?,
        onset_by_number_u_star_err: opt_f64(g, &n.onset_by_number_err)?,
        all_by_number_u_star: opt_f64(g, &n.all_by_number)?,
        all_by_number_u_star_err: opt_f64(g, &n.all_by_number_err)?,
    })
}

fn write_fit(parent: &Group, f: &FitRecord) -> hdf5::Result<()> {
    let g = new_group(parent, &f.law)?;
    put_attr_strs(&g, &s::FIT_PARAMS, &f.params)?;
    put_attr_f64s(&g, &s::FIT_VALUES, &f.values)?;
    put_attr_f64s(&g, &s::FIT_STDERR, &f.stderr)?;
    put_f64(&g, &s::FIT_CHI2_RED, f.chi2_red)?;
    put_u64(&g, &s::FIT_DOF, f.dof)?;
    put_u64(&g, &s::FIT_N_POINTS, f.n_points)?;
    put_f64(&g, &s::FIT_U_STAR_MIN, f.u_star_min)?;
    put_f64(&g, &s::FIT_U_STAR_MAX, f.u_star_max)?;
    put_f64(&g, &s::FIT_REQUESTED_U_STAR_MIN, f.requested_u_star_min)?;
    put_f64(&g, &s::FIT_REQUESTED_U_STAR_MAX, f.requested_u_star_max)?;
    if let Some(flag) = &f.flag {
        put_str(&g, &s::FIT_FLAG, flag)?;
    }
    put_str(&g, &s::FIT_FORMULA, &f.formula)
}

/// Reads summary.h5 back whole, after checking it against [`schema::SUMMARY_FILE`]
/// (a file of an older layout is refused with the object it lacks).
pub fn read_summary(path: &Path) -> Result<Summary, StoreError> {
    let file = super::open_verified(path)?;
    validate_layout(&file, schema::SUMMARY_FILE).map_err(|reason| StoreError::Invalid {
        path: path.to_path_buf(),
        reason,
    })?;
    read_contents(&file).map_err(h5(path))
}

fn read_contents(file: &File) -> hdf5::Result<Summary> {
    let g = file.group(s::JOBS.path)?;
    let jobs = SummaryJobs {
        job_id: get_strs(&g, &s::JOB_ID)?,
        profile: get_strs(&g, &s::PROFILE)?,
        ensemble: get_strs(&g, &s::ENSEMBLE)?,
        u_star: get_f64s(&g, &s::U_STAR)?,
        seed: get_u64s(&g, &s::SEED)?,
        seed_index: get_u64s(&g, &s::SEED_INDEX)?,
        q_sat: get_f64s(&g, &s::Q_SAT)?,
        q_sat_stderr: get_f64s(&g, &s::Q_SAT_STDERR)?,
        transient_length: get_f64s(&g, &s::TRANSIENT_LENGTH)?,
        t_stop: get_f64s(&g, &s::T_STOP)?,
        stop_reason: get_strs(&g, &s::STOP_REASON)?,
        wall_seconds: get_f64s(&g, &s::WALL_SECONDS)?,
        engine_version: get_strs(&g, &s::ENGINE_VERSION)?,
        git_commit: get_strs(&g, &s::GIT_COMMIT)?,
    };
    // Ensembles in the order of the jobs' labels (as aggregation wrote them), so that a
    // summary read back equals the one written.
    let ens = file.group(s::ENSEMBLES_PARENT)?;
    let mut labels: Vec<String> = jobs.ensemble.clone();
    labels.sort();
    labels.dedup();
    let mut ensembles = Vec::new();
    let mut groups = Vec::new();
    for label in &labels {
        let g = ens.group(&group_name(label))?;
        ensembles.push(read_ensemble(&g, label)?);
        groups.push(g);
    }
    let fits_g = file.group(s::FITS_PARENT)?;
    let mut fits = Vec::new();
    for label in &labels {
        let Ok(parent) = fits_g.group(&group_name(label)) else {
            continue;
        };
        for law in parent.member_names()? {
            fits.push(read_fit(&parent.group(&law)?, label, &law)?);
        }
    }
    Ok(Summary {
        sweep_name: get_str(file, &s::SWEEP_NAME)?,
        fingerprint: get_str(file, &s::FINGERPRINT)?,
        jobs_total: get_u64(file, &s::JOBS_TOTAL)?,
        jobs,
        ensembles,
        fits,
        headline: read_headline(file)?,
        bursts: read_bursts(file, &groups)?,
        thresholds: read_thresholds(file)?,
        stationarity: read_stationarity(file, &groups)?,
    })
}

fn read_ensemble(g: &Group, label: &str) -> hdf5::Result<EnsembleTable> {
    let (pdf, _) = get_f64_matrix(g, &s::ENS_PDF)?;
    let (t, cols) = get_f64_matrix(g, &s::ENS_FLUX_T)?;
    Ok(EnsembleTable {
        label: label.to_string(),
        u_star: get_f64s(g, &s::ENS_U_STAR)?,
        q_mean: get_f64s(g, &s::ENS_Q_MEAN)?,
        q_sem: get_f64s(g, &s::ENS_Q_SEM)?,
        n_seeds: get_u64s(g, &s::ENS_N_SEEDS)?,
        transient_mean: get_f64s(g, &s::ENS_TRANSIENT_MEAN)?,
        t_stop_mean: get_f64s(g, &s::ENS_T_STOP_MEAN)?,
        n_converged: get_u64s(g, &s::ENS_N_CONVERGED)?,
        n_runs: get_u64s(g, &s::ENS_N_RUNS)?,
        pdf_edges: get_f64s(g, &s::ENS_PDF_EDGES)?,
        pdf,
        pdf_outside: get_f64s(g, &s::ENS_PDF_OUTSIDE)?,
        flux: FluxSeriesTable {
            cols,
            first_seed: get_u64s(g, &s::ENS_FLUX_FIRST_SEED)?,
            t,
            q_first: get_f64_matrix(g, &s::ENS_FLUX_Q_FIRST)?.0,
            n_first: get_u64s(g, &s::ENS_FLUX_N_FIRST)?,
            q_mean: get_f64_matrix(g, &s::ENS_FLUX_Q_MEAN)?.0,
            n_mean: get_u64s(g, &s::ENS_FLUX_N_MEAN)?,
        },
        regimes: RegimesTable {
            splits: [
                read_split(g, s::split_names(SplitCriterion::ALL[0]))?,
                read_split(g, s::split_names(SplitCriterion::ALL[1]))?,
                read_split(g, s::split_names(SplitCriterion::ALL[2]))?,
            ],
            lead_criterion: match g.attr(s::ENS_REGIME_CRITERION.name) {
                Ok(_) => get_str(g, &s::ENS_REGIME_CRITERION)?,
                Err(_) => String::new(),
            },
            density_y_edges: opt_f64s(g, &s::ENS_DENSITY_Y_EDGES)?,
            hop_density: [
                opt_matrix(g, &s::ENS_HOP_DENSITY_REST)?,
                opt_matrix(g, &s::ENS_HOP_DENSITY_CREEP)?,
                opt_matrix(g, &s::ENS_HOP_DENSITY_SALTATION)?,
            ],
            pdf_height_edges: opt_f64s(g, &s::ENS_PDF_HEIGHT_EDGES)?,
            pdf_by_height: opt_matrix(g, &s::ENS_PDF_BY_HEIGHT)?,
            grain_stress_y_edges: opt_f64s(g, &s::ENS_GRAIN_STRESS_Y_EDGES)?,
            grain_stress_tau: opt_matrix(g, &s::ENS_GRAIN_STRESS_TAU)?,
            grain_stress_tau_sem: opt_matrix(g, &s::ENS_GRAIN_STRESS_TAU_SEM)?,
            segregation_mean: get_f64s(g, &s::ENS_SEGREGATION_MEAN)?,
            segregation_sem: get_f64s(g, &s::ENS_SEGREGATION_SEM)?,
            top_hits_mean: get_f64s(g, &s::ENS_TOP_HITS_MEAN)?,
        },
    })
}

fn read_fit(g: &Group, ensemble: &str, law: &str) -> hdf5::Result<FitRecord> {
    Ok(FitRecord {
        ensemble: ensemble.to_string(),
        law: law.to_string(),
        formula: get_str(g, &s::FIT_FORMULA)?,
        params: get_attr_strs(g, &s::FIT_PARAMS)?,
        values: get_attr_f64s(g, &s::FIT_VALUES)?,
        stderr: get_attr_f64s(g, &s::FIT_STDERR)?,
        chi2_red: get_f64(g, &s::FIT_CHI2_RED)?,
        dof: get_u64(g, &s::FIT_DOF)?,
        n_points: get_u64(g, &s::FIT_N_POINTS)?,
        u_star_min: get_f64(g, &s::FIT_U_STAR_MIN)?,
        u_star_max: get_f64(g, &s::FIT_U_STAR_MAX)?,
        requested_u_star_min: get_f64(g, &s::FIT_REQUESTED_U_STAR_MIN)?,
        requested_u_star_max: get_f64(g, &s::FIT_REQUESTED_U_STAR_MAX)?,
        flag: match g.attr(s::FIT_FLAG.name) {
            Ok(_) => Some(get_str(g, &s::FIT_FLAG)?),
            Err(_) => None,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::super::job_file::tests::scratch;
    use super::super::schema_tests::summary;
    use super::*;

    fn bursts() -> BurstTables {
        let nan = f64::NAN;
        BurstTables {
            k: 5.0,
            q_floor: 0.02,
            settle: 5.0,
            merge_gap: 1.0,
            waiting_edges: vec![0.1, 1.0, 10.0],
            jobs: BurstJobs {
                threshold: vec![0.02, 0.4],
                noise_median: vec![0.0, 0.1],
                noise_sd: vec![0.0, 0.06],
                count: vec![3, 0],
                rate: vec![0.12, 0.0],
                time: vec![25.0, 12.5],
                mean_duration: vec![2.0, nan],
                burst_flux: vec![0.54, 0.0],
                time_fraction: vec![0.24, 0.0],
                intermittent: vec![1, 1],
                censored: vec![1, 0],
            },
            ensembles: vec![BurstPoints {
                n_intermittent: vec![1, 1],
                count: vec![3, 0],
                time: vec![25.0, 12.5],
                rate_mean: vec![0.12, 0.0],
                rate_sem: vec![nan, nan],
                burst_flux_mean: vec![0.54, 0.0],
                burst_flux_sem: vec![nan, nan],
                burst_flux_n: vec![1, 1],
                duration_mean: vec![2.0, nan],
                waiting_hist: vec![0.0, 2.0, 0.0, 0.0],
            }],
        }
    }

    #[test]
    fn thresholds_read_back_equal_and_are_absent_without_continuation() {
        let d = scratch("summary-thresholds");
        let p = d.join("summary.h5");
        let mut sm = summary();
        write_summary(&p, &sm).unwrap();
        assert!(read_summary(&p).unwrap().thresholds.is_empty());
        sm.thresholds = vec![
            ThresholdRow {
                ensemble: "log;branch=down".into(),
                u_star: 1.25,
                u_star_err: 0.02,
                crossed: 9,
                censored_start: 0,
                censored_end: 1,
                half_step: 0.025,
            },
            ThresholdRow {
                ensemble: "log;branch=up".into(),
                u_star: f64::NAN,
                u_star_err: f64::NAN,
                crossed: 0,
                censored_start: 2,
                censored_end: 8,
                half_step: f64::NAN,
            },
        ];
        write_summary(&p, &sm).unwrap();
        let back = read_summary(&p).unwrap();
        assert_eq!(
            format!("{:?}", back.thresholds),
            format!("{:?}", sm.thresholds)
        );
    }

    #[test]
    fn bursts_read_back_equal_and_a_summary_without_them_reads_as_none() {
        let d = scratch("summary-bursts");
        let p = d.join("summary.h5");
        let mut sm = summary();
        sm.bursts = Some(bursts());
        write_summary(&p, &sm).unwrap();
        let back = read_summary(&p).unwrap();
        // NaN is not equal to itself: compare the printed forms.
        assert_eq!(format!("{:?}", back.bursts), format!("{:?}", sm.bursts));
        let names: Vec<String> = super::super::objects(&p)
            .unwrap()
            .into_iter()
            .map(|(_, n, _)| n)
            .collect();
        assert!(names.iter().any(|n| n == "burst_waiting_hist"), "{names:?}");

        // An older summary: no `burst_*` object at all, and it still reads.
        sm.bursts = None;
        write_summary(&p, &sm).unwrap();
        let names = super::super::objects(&p).unwrap();
        assert!(
            !names.iter().any(|(_, n, _)| n.starts_with("burst")),
            "{names:?}"
        );
        assert_eq!(read_summary(&p).unwrap().bursts, None);
    }
}
