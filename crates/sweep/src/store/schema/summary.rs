//! Objects of `summary.h5`.

use super::{opt, req, GroupSchema, Kind::*, Object};

/// Sweep name.
pub const SWEEP_NAME: Object = req("sweep_name", Str);
/// Fingerprint of the definition aggregated.
pub const FINGERPRINT: Object = req("fingerprint", Str);
/// Jobs in the sweep (done or not).
pub const JOBS_TOTAL: Object = req("jobs_total", U64);
/// Finished jobs aggregated.
pub const JOBS_DONE: Object = req("jobs_done", U64);
// The burst rule the summary's `burst_*` objects were found by (the definition's `bursts`
// section; `analyze/bursts.rs`). Optional: summaries aggregated before bursts lack every
// `burst_*` object, and `BURST_K` tells which kind a file is.
/// The rule's k: robust standard deviations above the median.
pub const BURST_K: Object = opt("burst_k", F64);
/// The rule's floor of the threshold (l0²/t0).
pub const BURST_Q_FLOOR: Object = opt("burst_q_floor", F64);
/// The rule's settle time (t0): samples up to it are left out.
pub const BURST_SETTLE: Object = opt("burst_settle", F64);
/// The rule's merge gap (t0): runs above the threshold closer than it are one burst.
pub const BURST_MERGE_GAP: Object = opt("burst_merge_gap", F64);
/// Edges of the waiting-time histogram's bins (t0), shared by every ensemble.
pub const BURST_WAITING_EDGES: Object = opt("burst_waiting_edges", F64s);
/// The stationarity test's threshold on |z| (`steady.drift_z` of the jobs; NaN if they
/// differ). Optional: summaries aggregated before the test lack every stationarity object.
pub const STATIONARITY_Z_THRESHOLD: Object = opt("stationarity_z_threshold", F64);
/// Root: which sweep, how complete, and the burst rule.
pub const ROOT: GroupSchema = GroupSchema {
    path: "",
    datasets: &[],
    attrs: &[
        SWEEP_NAME,
        FINGERPRINT,
        JOBS_TOTAL,
        JOBS_DONE,
        BURST_K,
        BURST_Q_FLOOR,
        BURST_SETTLE,
        BURST_MERGE_GAP,
        BURST_WAITING_EDGES,
        STATIONARITY_Z_THRESHOLD,
        super::CONTENT_SHA256,
    ],
};

/// Job ids.
pub const JOB_ID: Object = req("job_id", Strs);
/// Profiles.
pub const PROFILE: Object = req("profile", Strs);
/// Ensemble labels.
pub const ENSEMBLE: Object = req("ensemble", Strs);
/// Shear velocities.
pub const U_STAR: Object = req("u_star", F64s);
/// Engine seeds.
pub const SEED: Object = req("seed", U64s);
/// Replica indices.
pub const SEED_INDEX: Object = req("seed_index", U64s);
/// Saturated fluxes.
pub const Q_SAT: Object = req("q_sat", F64s);
/// Their batch-means standard errors.
pub const Q_SAT_STDERR: Object = req("q_sat_stderr", F64s);
/// Transient lengths.
pub const TRANSIENT_LENGTH: Object = req("transient_length", F64s);
/// Simulated time each run ended at.
pub const T_STOP: Object = req("t_stop", F64s);
/// The rule that ended each run.
pub const STOP_REASON: Object = req("stop_reason", Strs);
/// Wall seconds per job.
pub const WALL_SECONDS: Object = req("wall_seconds", F64s);
/// Engine version that ran each job.
pub const ENGINE_VERSION: Object = req("engine_version", Strs);
/// Git commit of the binary that ran each job.
pub const GIT_COMMIT: Object = req("git_commit", Strs);
// The stationarity test per job (sediment_core::stationarity; recomputed from flux/q for
// job files written before it).
/// z of the split-window drift test (NaN: steady part too short to test).
pub const JOB_STATIONARITY_Z: Object = opt("stationarity_z", F64s);
/// Its two-sided p-value.
pub const JOB_STATIONARITY_P: Object = opt("stationarity_p", F64s);
/// 1: steady (|z| <= the threshold); 0: drifting or untested.
pub const JOB_STATIONARITY_STEADY: Object = opt("stationarity_steady", U64s);
/// The error of q_sat from q's integrated autocorrelation time (beside `q_sat_stderr`,
/// the batch-means error).
pub const JOB_Q_SAT_ERR_IAT: Object = opt("q_sat_err_iat", F64s);
/// q's integrated autocorrelation time over the steady part (t0).
pub const JOB_TAU_INT: Object = opt("tau_int", F64s);
/// The burst threshold q_b used per job (NaN: no sample after settle).
pub const JOB_BURST_THRESHOLD: Object = opt("burst_threshold", F64s);
/// The median m of each job's considered samples.
pub const JOB_BURST_NOISE_MEDIAN: Object = opt("burst_noise_median", F64s);
/// 1.4826 × their median absolute deviation about m.
pub const JOB_BURST_NOISE_SD: Object = opt("burst_noise_sd", F64s);
/// Bursts per job.
pub const JOB_BURST_COUNT: Object = opt("burst_count", U64s);
/// Bursts per t0 of considered time.
pub const JOB_BURST_RATE: Object = opt("burst_rate", F64s);
/// Considered time (t0): from the bed's first rest after settle to the end of the run.
pub const JOB_BURST_TIME: Object = opt("burst_time", F64s);
/// Mean burst duration (t0; NaN: none).
pub const JOB_BURST_MEAN_DURATION: Object = opt("burst_mean_duration", F64s);
/// The burst flux: Σ q Δt over the bursts per t0 of considered time (l0²/t0;
/// `analyze/bursts.rs`); NaN where no sample is considered, or, in a summary upgraded from
/// what it stored, where it kept no q(t) of the job (all but each u*'s first seed).
pub const JOB_BURST_FLUX: Object = opt("burst_flux", F64s);
/// Share of the considered samples inside bursts.
pub const JOB_BURST_TIME_FRACTION: Object = opt("burst_time_fraction", F64s);
/// 1 where the bed rests (q ≤ q_floor) in at least half the considered samples (the job enters the
/// per-u* burst statistics), else 0.
pub const JOB_BURST_INTERMITTENT: Object = opt("burst_intermittent", U64s);
/// 1 where the last burst reaches the end of the series (its end not seen), else 0.
pub const JOB_BURST_CENSORED: Object = opt("burst_censored", U64s);
/// `jobs`: one column per quantity over the finished jobs.
pub const JOBS: GroupSchema = GroupSchema {
    path: "jobs",
    datasets: &[
        JOB_ID,
        PROFILE,
        ENSEMBLE,
        U_STAR,
        SEED,
        SEED_INDEX,
        Q_SAT,
        Q_SAT_STDERR,
        TRANSIENT_LENGTH,
        T_STOP,
        STOP_REASON,
        WALL_SECONDS,
        ENGINE_VERSION,
        GIT_COMMIT,
        JOB_BURST_THRESHOLD,
        JOB_BURST_NOISE_MEDIAN,
        JOB_BURST_NOISE_SD,
        JOB_BURST_COUNT,
        JOB_BURST_RATE,
        JOB_BURST_TIME,
        JOB_BURST_MEAN_DURATION,
        JOB_BURST_FLUX,
        JOB_BURST_TIME_FRACTION,
        JOB_BURST_INTERMITTENT,
        JOB_BURST_CENSORED,
        JOB_STATIONARITY_Z,
        JOB_STATIONARITY_P,
        JOB_STATIONARITY_STEADY,
        JOB_Q_SAT_ERR_IAT,
        JOB_TAU_INT,
    ],
    attrs: &[],
};

/// The parent of every ensemble group.
pub const ENSEMBLES_PARENT: &str = "ensemble";
/// Shear velocities, ascending.
pub const ENS_U_STAR: Object = req("u_star", F64s);
/// Mean saturated flux over seeds.
pub const ENS_Q_MEAN: Object = req("q_mean", F64s);
/// Its standard error.
pub const ENS_Q_SEM: Object = req("q_sem", F64s);
/// Seeds with a steady state (those in the mean).
pub const ENS_N_SEEDS: Object = req("n_seeds", U64s);
/// Mean transient length.
pub const ENS_TRANSIENT_MEAN: Object = req("transient_mean", F64s);
/// Mean simulated run length.
pub const ENS_T_STOP_MEAN: Object = req("t_stop_mean", F64s);
/// Seeds the adaptive rule stopped.
pub const ENS_N_CONVERGED: Object = req("n_converged", U64s);
/// Finished runs at each u* (with or without a steady state).
pub const ENS_N_RUNS: Object = req("n_runs", U64s);
/// Velocity bin edges.
pub const ENS_PDF_EDGES: Object = req("pdf_edges", F64s);
/// Ensemble PDF, u* × bins.
pub const ENS_PDF: Object = req("pdf", F64Matrix);
/// Mean over seeds of the share of grain samples outside the PDF's velocity range.
pub const ENS_PDF_OUTSIDE: Object = req("pdf_outside", F64s);
/// Seed index of the run shown as "first seed" in q(t) figures.
pub const ENS_FLUX_FIRST_SEED: Object = req("flux_first_seed", U64s);
/// Sample instants of that run, u* × samples (NaN after `flux_n_first`).
pub const ENS_FLUX_T: Object = req("flux_t", F64Matrix);
/// q(t) of that run, u* × samples (NaN after `flux_n_first`).
pub const ENS_FLUX_Q_FIRST: Object = req("flux_q_first", F64Matrix);
/// Samples of that run per u*.
pub const ENS_FLUX_N_FIRST: Object = req("flux_n_first", U64s);
/// q(t) averaged over the runs at each u*, u* × samples (NaN after `flux_n_mean`).
pub const ENS_FLUX_Q_MEAN: Object = req("flux_q_mean", F64Matrix);
/// Samples every run at that u* has (the length of the mean).
pub const ENS_FLUX_N_MEAN: Object = req("flux_n_mean", U64s);
/// Mean steady creep flux over seeds.
pub const ENS_Q_CREEP_MEAN: Object = req("q_creep_mean", F64s);
/// Its standard error.
pub const ENS_Q_CREEP_SEM: Object = req("q_creep_sem", F64s);
/// Mean steady saltation flux over seeds.
pub const ENS_Q_SALTATION_MEAN: Object = req("q_saltation_mean", F64s);
/// Its standard error.
pub const ENS_Q_SALTATION_SEM: Object = req("q_saltation_sem", F64s);
/// q_saltation_mean / (q_creep_mean + q_saltation_mean).
pub const ENS_SALTATION_FRACTION: Object = req("saltation_fraction", F64s);
/// Mean steady segregation index over seeds.
pub const ENS_SEGREGATION_MEAN: Object = req("segregation_mean", F64s);
/// Its standard error.
pub const ENS_SEGREGATION_SEM: Object = req("segregation_sem", F64s);
/// Mean steady top-wall hits per t0 over seeds.
pub const ENS_TOP_HITS_MEAN: Object = req("top_hits_mean", F64s);
/// Mean over seeds of the steady bed surface y_s (l0; empty: aggregated before it).
pub const ENS_BED_SURFACE_MEAN: Object = opt("bed_surface_mean", F64s);
/// Its standard error over seeds.
pub const ENS_BED_SURFACE_SEM: Object = opt("bed_surface_sem", F64s);
/// u* where q_saltation first equals q_creep (interpolated; NaN: not reached).
pub const ENS_SALTATION_ONSET_U_STAR: Object = req("saltation_onset_u_star", F64);
/// Its standard error from the seeds' own crossings (NaN: fewer than two).
pub const ENS_SALTATION_ONSET_U_STAR_ERR: Object = req("saltation_onset_u_star_err", F64);
/// u* where 90 % of the flux is first saltation (NaN: not reached).
pub const ENS_ALL_SALTATING_U_STAR: Object = req("all_saltating_u_star", F64);
/// Its standard error from the seeds' own crossings (NaN: fewer than two).
pub const ENS_ALL_SALTATING_U_STAR_ERR: Object = req("all_saltating_u_star_err", F64);
// The hop split across u* (job files' `regimes/hop`), beside the contact-free one.
// Optional: summaries aggregated before it (the committed overnight sweeps) lack it.
/// Hop split: mean steady creep flux per u*.
pub const ENS_HOP_Q_CREEP_MEAN: Object = opt("hop_q_creep_mean", F64s);
/// Its standard error.
pub const ENS_HOP_Q_CREEP_SEM: Object = opt("hop_q_creep_sem", F64s);
/// Hop split: mean steady saltation flux per u*.
pub const ENS_HOP_Q_SALTATION_MEAN: Object = opt("hop_q_saltation_mean", F64s);
/// Its standard error.
pub const ENS_HOP_Q_SALTATION_SEM: Object = opt("hop_q_saltation_sem", F64s);
/// Hop split: saltation share of the mean fluxes.
pub const ENS_HOP_SALTATION_FRACTION: Object = opt("hop_saltation_fraction", F64s);
/// Hop split: u* where saltation first carries as much flux as creep.
pub const ENS_HOP_SALTATION_ONSET_U_STAR: Object = opt("hop_saltation_onset_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_HOP_SALTATION_ONSET_U_STAR_ERR: Object = opt("hop_saltation_onset_u_star_err", F64);
/// Hop split: u* where 90 % of the flux is first saltation.
pub const ENS_HOP_ALL_SALTATING_U_STAR: Object = opt("hop_all_saltating_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_HOP_ALL_SALTATING_U_STAR_ERR: Object = opt("hop_all_saltating_u_star_err", F64);
/// Contact-free flights: mean over seeds of the steady share of the moving grains that saltate.
pub const ENS_SALTATING_SHARE_MEAN: Object = opt("saltating_share_mean", F64s);
/// Its standard error.
pub const ENS_SALTATING_SHARE_SEM: Object = opt("saltating_share_sem", F64s);
/// Contact-free flights: u* where half the moving grains first saltate.
pub const ENS_ONSET_BY_NUMBER_U_STAR: Object = opt("saltation_onset_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_ONSET_BY_NUMBER_U_STAR_ERR: Object = opt("saltation_onset_by_number_u_star_err", F64);
/// Contact-free flights: u* where 90 % of the moving grains first saltate.
pub const ENS_ALL_BY_NUMBER_U_STAR: Object = opt("all_saltating_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_ALL_BY_NUMBER_U_STAR_ERR: Object = opt("all_saltating_by_number_u_star_err", F64);
/// Hop split: mean over seeds of the steady share of the moving grains that saltate.
pub const ENS_HOP_SALTATING_SHARE_MEAN: Object = opt("hop_saltating_share_mean", F64s);
/// Its standard error.
pub const ENS_HOP_SALTATING_SHARE_SEM: Object = opt("hop_saltating_share_sem", F64s);
/// Hop split: u* where half the moving grains first saltate.
pub const ENS_HOP_ONSET_BY_NUMBER_U_STAR: Object = opt("hop_saltation_onset_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_HOP_ONSET_BY_NUMBER_U_STAR_ERR: Object =
    opt("hop_saltation_onset_by_number_u_star_err", F64);
/// Hop split: u* where 90 % of the moving grains first saltate.
pub const ENS_HOP_ALL_BY_NUMBER_U_STAR: Object = opt("hop_all_saltating_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_HOP_ALL_BY_NUMBER_U_STAR_ERR: Object =
    opt("hop_all_saltating_by_number_u_star_err", F64);
// The velocity-PDF split across u* (job files' `regimes/pdf`): "saltation"
// is the grains faster than the PDF's interior minimum, "creep" the rest of q.
/// PDF split: mean steady flux of the grains slower than the minimum.
pub const ENS_PDF_Q_CREEP_MEAN: Object = opt("pdf_q_creep_mean", F64s);
/// Its standard error.
pub const ENS_PDF_Q_CREEP_SEM: Object = opt("pdf_q_creep_sem", F64s);
/// PDF split: mean steady flux of the grains faster than the minimum.
pub const ENS_PDF_Q_SALTATION_MEAN: Object = opt("pdf_q_saltation_mean", F64s);
/// Its standard error.
pub const ENS_PDF_Q_SALTATION_SEM: Object = opt("pdf_q_saltation_sem", F64s);
/// PDF split: fast share of the mean fluxes.
pub const ENS_PDF_SALTATION_FRACTION: Object = opt("pdf_saltation_fraction", F64s);
/// PDF split: u* where the fast grains first carry as much flux as the slow ones.
pub const ENS_PDF_SALTATION_ONSET_U_STAR: Object = opt("pdf_saltation_onset_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_PDF_SALTATION_ONSET_U_STAR_ERR: Object = opt("pdf_saltation_onset_u_star_err", F64);
/// PDF split: u* where 90 % of the flux is first carried by fast grains.
pub const ENS_PDF_ALL_SALTATING_U_STAR: Object = opt("pdf_all_saltating_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_PDF_ALL_SALTATING_U_STAR_ERR: Object = opt("pdf_all_saltating_u_star_err", F64);
/// PDF split: mean over seeds of the steady share of the moving grains that saltate.
pub const ENS_PDF_SALTATING_SHARE_MEAN: Object = opt("pdf_saltating_share_mean", F64s);
/// Its standard error.
pub const ENS_PDF_SALTATING_SHARE_SEM: Object = opt("pdf_saltating_share_sem", F64s);
/// PDF split: u* where half the moving grains first saltate.
pub const ENS_PDF_ONSET_BY_NUMBER_U_STAR: Object = opt("pdf_saltation_onset_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_PDF_ONSET_BY_NUMBER_U_STAR_ERR: Object =
    opt("pdf_saltation_onset_by_number_u_star_err", F64);
/// PDF split: u* where 90 % of the moving grains first saltate.
pub const ENS_PDF_ALL_BY_NUMBER_U_STAR: Object = opt("pdf_all_saltating_by_number_u_star", F64);
/// Its standard error from the seeds' own crossings.
pub const ENS_PDF_ALL_BY_NUMBER_U_STAR_ERR: Object =
    opt("pdf_all_saltating_by_number_u_star_err", F64);
/// The split the readings lead with (`observe.regimes.criterion` of the jobs).
pub const ENS_REGIME_CRITERION: Object = opt("regime_criterion", Str);
/// Height bin edges of the class densities (the jobs' `profiles/y_edges`).
pub const ENS_DENSITY_Y_EDGES: Object = opt("density_y_edges", F64s);
/// Hop split: mean steady number density of resting grains, u* × height bins.
pub const ENS_HOP_DENSITY_REST: Object = opt("hop_density_rest", F64Matrix);
/// Hop split: the same for creeping grains.
pub const ENS_HOP_DENSITY_CREEP: Object = opt("hop_density_creep", F64Matrix);
/// Hop split: the same for saltating grains.
pub const ENS_HOP_DENSITY_SALTATION: Object = opt("hop_density_saltation", F64Matrix);
/// Height bin edges of the height-resolved PDF.
pub const ENS_PDF_HEIGHT_EDGES: Object = opt("pdf_height_edges", F64s);
/// Ensemble PDF per height bin, (u* × height bins) × velocity bins, each u*'s block
/// normalised over all heights (its rows sum to `pdf`).
pub const ENS_PDF_BY_HEIGHT: Object = opt("pdf_by_height", F64Matrix);
/// Height bin edges of the grain-borne shear stress profile (empty: not measured).
pub const ENS_GRAIN_STRESS_Y_EDGES: Object = opt("grain_stress_y_edges", F64s);
/// Mean over seeds of tau_g at each bin's lower edge, u* × bins.
pub const ENS_GRAIN_STRESS_TAU: Object = opt("grain_stress_tau", F64Matrix);
/// Its standard error over seeds (one seed: its batch-means error), u* × bins.
pub const ENS_GRAIN_STRESS_TAU_SEM: Object = opt("grain_stress_tau_sem", F64Matrix);
// The fluid under feedback per u*, over the seeds (`fluid` of the job files); absent where
// no job measured it (feedback off), so a summary of feedback-off jobs is unchanged.
/// Heights of the fluid profile (l0): the jobs' `fluid/y`.
pub const ENS_FLUID_Y: Object = opt("fluid_y", F64s);
/// Mean over seeds of the fed-back fluid speed u_f, u* × heights.
pub const ENS_FLUID_U: Object = opt("fluid_u", F64Matrix);
/// Its standard error over seeds (one seed: its batch-means error), u* × heights.
pub const ENS_FLUID_U_SEM: Object = opt("fluid_u_sem", F64Matrix);
/// The fixed profile at the same heights, u* × heights.
pub const ENS_FLUID_U_FIXED: Object = opt("fluid_u_fixed", F64Matrix);
/// The stress driving the fluid, tau(y), u* × heights.
pub const ENS_FLUID_TAU: Object = opt("fluid_tau", F64Matrix);
/// Mean over seeds of the stress the fluid carries, tau_f, u* × heights.
pub const ENS_FLUID_TAU_F: Object = opt("fluid_tau_f", F64Matrix);
/// Its standard error, u* × heights.
pub const ENS_FLUID_TAU_F_SEM: Object = opt("fluid_tau_f_sem", F64Matrix);
/// Mean bed surface y_s per u* (l0).
pub const ENS_FLUID_SURFACE_HEIGHT: Object = opt("fluid_surface_height", F64s);
/// Its standard error.
pub const ENS_FLUID_SURFACE_HEIGHT_SEM: Object = opt("fluid_surface_height_sem", F64s);
/// Mean fluid speed at the bed surface, u_f(y_s), per u*.
pub const ENS_FLUID_SURFACE_U: Object = opt("fluid_surface_u", F64s);
/// Its standard error.
pub const ENS_FLUID_SURFACE_U_SEM: Object = opt("fluid_surface_u_sem", F64s);
/// Mean speed of the fixed profile at the same surface heights, per u*.
pub const ENS_FLUID_SURFACE_U_FIXED: Object = opt("fluid_surface_u_fixed", F64s);
/// Mean share of tau the grains carry at the surface, per u*.
pub const ENS_FLUID_GRAIN_SHARE: Object = opt("fluid_grain_share", F64s);
/// Its standard error.
pub const ENS_FLUID_GRAIN_SHARE_SEM: Object = opt("fluid_grain_share_sem", F64s);
/// rho_f/rho_p of the ensemble's jobs.
pub const ENS_FLUID_DENSITY_RATIO: Object = opt("fluid_density_ratio", F64);
/// The quadratic drag law's C_D (NaN under the other laws).
pub const ENS_FLUID_DRAG_COEFFICIENT: Object = opt("fluid_drag_coefficient", F64);
/// T_f (t0).
pub const ENS_FLUID_RESPONSE_TIME: Object = opt("fluid_response_time", F64);
/// Delta y (l0).
pub const ENS_FLUID_RESOLUTION: Object = opt("fluid_resolution", F64);
// Bursts per u*, over the seeds whose job is intermittent (`jobs/burst_intermittent`).
/// Intermittent seeds per u* (those in the burst statistics).
pub const ENS_BURST_N_INTERMITTENT: Object = opt("burst_n_intermittent", U64s);
/// Their bursts, summed.
pub const ENS_BURST_COUNT: Object = opt("burst_count", U64s);
/// Their considered time, summed (t0): `burst_count / burst_time` is the pooled rate.
pub const ENS_BURST_TIME: Object = opt("burst_time", F64s);
/// Mean burst rate over them (per t0).
pub const ENS_BURST_RATE_MEAN: Object = opt("burst_rate_mean", F64s);
/// Its standard error.
pub const ENS_BURST_RATE_SEM: Object = opt("burst_rate_sem", F64s);
/// Mean burst flux (l0²/t0) over those whose burst flux is known.
pub const ENS_BURST_FLUX_MEAN: Object = opt("burst_flux_mean", F64s);
/// Its standard error.
pub const ENS_BURST_FLUX_SEM: Object = opt("burst_flux_sem", F64s);
/// Seeds in that mean: the intermittent ones, or, in a summary upgraded from what it
/// stored, those of them whose q(t) it kept (the first seed).
pub const ENS_BURST_FLUX_N: Object = opt("burst_flux_n", U64s);
/// Mean duration of all their bursts (t0).
pub const ENS_BURST_DURATION_MEAN: Object = opt("burst_duration_mean", F64s);
/// Their waiting times pooled: counts, u* × bins of `burst_waiting_edges`.
pub const ENS_BURST_WAITING_HIST: Object = opt("burst_waiting_hist", F64Matrix);
// The stationarity test per u*, over the seeds.
/// Seeds whose steady part passes the test.
pub const ENS_N_STEADY: Object = opt("n_steady", U64s);
/// Stouffer's combination of the seeds' z: Σ z / √k over the k tested seeds (NaN: none).
pub const ENS_STATIONARITY_Z_COMBINED: Object = opt("stationarity_z_combined", F64s);
/// Mean over the seeds of the per-run error of q_sat from τ_int (`jobs/q_sat_err_iat`).
pub const ENS_Q_ERR_IAT_MEAN: Object = opt("q_err_iat_mean", F64s);
// The fixed profile's stress budget at the bed (crate::analyze::stress_budget), per u*.
/// ρ_f/ρ_p of the ensemble's scenario, the ratio `stress_budget_share` is at.
pub const ENS_STRESS_BUDGET_DENSITY_RATIO: Object = opt("stress_budget_density_ratio", F64);
/// τ_g(y_s), the grain-borne stress at the mean steady bed surface `bed_surface_mean`
/// (l0/t0², unit mass).
pub const ENS_STRESS_BUDGET_TAU_G: Object = opt("stress_budget_tau_g", F64s);
/// Its standard error over the seeds.
pub const ENS_STRESS_BUDGET_TAU_G_SEM: Object = opt("stress_budget_tau_g_sem", F64s);
/// τ_g(y_s) / (ρ_p τ̂(y_s)): the least ρ_f/ρ_p at which the fluid has that stress.
pub const ENS_STRESS_BUDGET_RATIO_NEEDED: Object = opt("stress_budget_ratio_needed", F64s);
/// τ_g(y_s) / τ(y_s) at `stress_budget_density_ratio`.
pub const ENS_STRESS_BUDGET_SHARE: Object = opt("stress_budget_share", F64s);
/// The highest height where τ_g reaches τ at that ratio (l0; NaN: nowhere): below it the
/// fixed profile hands the grains more than the fluid has.
pub const ENS_STRESS_BUDGET_Y_SPENT: Object = opt("stress_budget_y_spent", F64s);
/// The objects of one flux split in `ensemble/<e>` (datasets, then attributes).
#[derive(Debug, Clone, Copy)]
pub struct SplitNames {
    /// Mean steady creep flux per u*.
    pub q_creep_mean: Object,
    /// Its standard error.
    pub q_creep_sem: Object,
    /// Mean steady saltation flux per u*.
    pub q_saltation_mean: Object,
    /// Its standard error.
    pub q_saltation_sem: Object,
    /// Saltation share of the mean fluxes.
    pub saltation_fraction: Object,
    /// u* where saltation first carries as much flux as creep.
    pub onset: Object,
    /// Its standard error.
    pub onset_err: Object,
    /// u* where 90 % of the flux is first saltation.
    pub all: Object,
    /// Its standard error.
    pub all_err: Object,
    /// Mean share of the moving grains that saltate per u*.
    pub share_mean: Object,
    /// Its standard error.
    pub share_sem: Object,
    /// u* where half the moving grains first saltate.
    pub onset_by_number: Object,
    /// Its standard error.
    pub onset_by_number_err: Object,
    /// u* where 90 % of the moving grains first saltate.
    pub all_by_number: Object,
    /// Its standard error.
    pub all_by_number_err: Object,
}

/// The contact-free flights' split.
pub const FREE_FLIGHT_SPLIT: SplitNames = SplitNames {
    q_creep_mean: ENS_Q_CREEP_MEAN,
    q_creep_sem: ENS_Q_CREEP_SEM,
    q_saltation_mean: ENS_Q_SALTATION_MEAN,
    q_saltation_sem: ENS_Q_SALTATION_SEM,
    saltation_fraction: ENS_SALTATION_FRACTION,
    onset: ENS_SALTATION_ONSET_U_STAR,
    onset_err: ENS_SALTATION_ONSET_U_STAR_ERR,
    all: ENS_ALL_SALTATING_U_STAR,
    all_err: ENS_ALL_SALTATING_U_STAR_ERR,
    share_mean: ENS_SALTATING_SHARE_MEAN,
    share_sem: ENS_SALTATING_SHARE_SEM,
    onset_by_number: ENS_ONSET_BY_NUMBER_U_STAR,
    onset_by_number_err: ENS_ONSET_BY_NUMBER_U_STAR_ERR,
    all_by_number: ENS_ALL_BY_NUMBER_U_STAR,
    all_by_number_err: ENS_ALL_BY_NUMBER_U_STAR_ERR,
};

/// The hop split.
pub const HOP_SPLIT: SplitNames = SplitNames {
    q_creep_mean: ENS_HOP_Q_CREEP_MEAN,
    q_creep_sem: ENS_HOP_Q_CREEP_SEM,
    q_saltation_mean: ENS_HOP_Q_SALTATION_MEAN,
    q_saltation_sem: ENS_HOP_Q_SALTATION_SEM,
    saltation_fraction: ENS_HOP_SALTATION_FRACTION,
    onset: ENS_HOP_SALTATION_ONSET_U_STAR,
    onset_err: ENS_HOP_SALTATION_ONSET_U_STAR_ERR,
    all: ENS_HOP_ALL_SALTATING_U_STAR,
    all_err: ENS_HOP_ALL_SALTATING_U_STAR_ERR,
    share_mean: ENS_HOP_SALTATING_SHARE_MEAN,
    share_sem: ENS_HOP_SALTATING_SHARE_SEM,
    onset_by_number: ENS_HOP_ONSET_BY_NUMBER_U_STAR,
    onset_by_number_err: ENS_HOP_ONSET_BY_NUMBER_U_STAR_ERR,
    all_by_number: ENS_HOP_ALL_BY_NUMBER_U_STAR,
    all_by_number_err: ENS_HOP_ALL_BY_NUMBER_U_STAR_ERR,
};

/// The velocity-PDF split: fast grains against the rest.
pub const PDF_SPLIT: SplitNames = SplitNames {
    q_creep_mean: ENS_PDF_Q_CREEP_MEAN,
    q_creep_sem: ENS_PDF_Q_CREEP_SEM,
    q_saltation_mean: ENS_PDF_Q_SALTATION_MEAN,
    q_saltation_sem: ENS_PDF_Q_SALTATION_SEM,
    saltation_fraction: ENS_PDF_SALTATION_FRACTION,
    onset: ENS_PDF_SALTATION_ONSET_U_STAR,
    onset_err: ENS_PDF_SALTATION_ONSET_U_STAR_ERR,
    all: ENS_PDF_ALL_SALTATING_U_STAR,
    all_err: ENS_PDF_ALL_SALTATING_U_STAR_ERR,
    share_mean: ENS_PDF_SALTATING_SHARE_MEAN,
    share_sem: ENS_PDF_SALTATING_SHARE_SEM,
    onset_by_number: ENS_PDF_ONSET_BY_NUMBER_U_STAR,
    onset_by_number_err: ENS_PDF_ONSET_BY_NUMBER_U_STAR_ERR,
    all_by_number: ENS_PDF_ALL_BY_NUMBER_U_STAR,
    all_by_number_err: ENS_PDF_ALL_BY_NUMBER_U_STAR_ERR,
};

/// `ensemble/<e>`: per u*, statistics over seeds.
pub const ENSEMBLE_GROUP: GroupSchema = GroupSchema {
    path: "ensemble/<e>",
    datasets: &[
        ENS_U_STAR,
        ENS_Q_MEAN,
        ENS_Q_SEM,
        ENS_N_SEEDS,
        ENS_TRANSIENT_MEAN,
        ENS_T_STOP_MEAN,
        ENS_N_CONVERGED,
        ENS_N_RUNS,
        ENS_PDF_EDGES,
        ENS_PDF,
        ENS_PDF_OUTSIDE,
        ENS_FLUX_FIRST_SEED,
        ENS_FLUX_T,
        ENS_FLUX_Q_FIRST,
        ENS_FLUX_N_FIRST,
        ENS_FLUX_Q_MEAN,
        ENS_FLUX_N_MEAN,
        ENS_Q_CREEP_MEAN,
        ENS_Q_CREEP_SEM,
        ENS_Q_SALTATION_MEAN,
        ENS_Q_SALTATION_SEM,
        ENS_SALTATION_FRACTION,
        ENS_SEGREGATION_MEAN,
        ENS_SEGREGATION_SEM,
        ENS_TOP_HITS_MEAN,
        ENS_BED_SURFACE_MEAN,
        ENS_BED_SURFACE_SEM,
        ENS_HOP_Q_CREEP_MEAN,
        ENS_HOP_Q_CREEP_SEM,
        ENS_HOP_Q_SALTATION_MEAN,
        ENS_HOP_Q_SALTATION_SEM,
        ENS_HOP_SALTATION_FRACTION,
        ENS_PDF_Q_CREEP_MEAN,
        ENS_PDF_Q_CREEP_SEM,
        ENS_PDF_Q_SALTATION_MEAN,
        ENS_PDF_Q_SALTATION_SEM,
        ENS_PDF_SALTATION_FRACTION,
        ENS_SALTATING_SHARE_MEAN,
        ENS_SALTATING_SHARE_SEM,
        ENS_HOP_SALTATING_SHARE_MEAN,
        ENS_HOP_SALTATING_SHARE_SEM,
        ENS_PDF_SALTATING_SHARE_MEAN,
        ENS_PDF_SALTATING_SHARE_SEM,
        ENS_DENSITY_Y_EDGES,
        ENS_HOP_DENSITY_REST,
        ENS_HOP_DENSITY_CREEP,
        ENS_HOP_DENSITY_SALTATION,
        ENS_PDF_HEIGHT_EDGES,
        ENS_PDF_BY_HEIGHT,
        ENS_GRAIN_STRESS_Y_EDGES,
        ENS_GRAIN_STRESS_TAU,
        ENS_GRAIN_STRESS_TAU_SEM,
        ENS_FLUID_Y,
        ENS_FLUID_U,
        ENS_FLUID_U_SEM,
        ENS_FLUID_U_FIXED,
        ENS_FLUID_TAU,
        ENS_FLUID_TAU_F,
        ENS_FLUID_TAU_F_SEM,
        ENS_FLUID_SURFACE_HEIGHT,
        ENS_FLUID_SURFACE_HEIGHT_SEM,
        ENS_FLUID_SURFACE_U,
        ENS_FLUID_SURFACE_U_SEM,
        ENS_FLUID_SURFACE_U_FIXED,
        ENS_FLUID_GRAIN_SHARE,
        ENS_FLUID_GRAIN_SHARE_SEM,
        ENS_BURST_N_INTERMITTENT,
        ENS_BURST_COUNT,
        ENS_BURST_TIME,
        ENS_BURST_RATE_MEAN,
        ENS_BURST_RATE_SEM,
        ENS_BURST_FLUX_MEAN,
        ENS_BURST_FLUX_SEM,
        ENS_BURST_FLUX_N,
        ENS_BURST_DURATION_MEAN,
        ENS_BURST_WAITING_HIST,
        ENS_N_STEADY,
        ENS_STATIONARITY_Z_COMBINED,
        ENS_Q_ERR_IAT_MEAN,
        ENS_STRESS_BUDGET_TAU_G,
        ENS_STRESS_BUDGET_TAU_G_SEM,
        ENS_STRESS_BUDGET_RATIO_NEEDED,
        ENS_STRESS_BUDGET_SHARE,
        ENS_STRESS_BUDGET_Y_SPENT,
    ],
    attrs: &[
        ENS_FLUID_DENSITY_RATIO,
        ENS_FLUID_DRAG_COEFFICIENT,
        ENS_FLUID_RESPONSE_TIME,
        ENS_FLUID_RESOLUTION,
        ENS_SALTATION_ONSET_U_STAR,
        ENS_SALTATION_ONSET_U_STAR_ERR,
        ENS_ALL_SALTATING_U_STAR,
        ENS_ALL_SALTATING_U_STAR_ERR,
        ENS_HOP_SALTATION_ONSET_U_STAR,
        ENS_HOP_SALTATION_ONSET_U_STAR_ERR,
        ENS_HOP_ALL_SALTATING_U_STAR,
        ENS_HOP_ALL_SALTATING_U_STAR_ERR,
        ENS_PDF_SALTATION_ONSET_U_STAR,
        ENS_PDF_SALTATION_ONSET_U_STAR_ERR,
        ENS_PDF_ALL_SALTATING_U_STAR,
        ENS_PDF_ALL_SALTATING_U_STAR_ERR,
        ENS_ONSET_BY_NUMBER_U_STAR,
        ENS_ONSET_BY_NUMBER_U_STAR_ERR,
        ENS_ALL_BY_NUMBER_U_STAR,
        ENS_ALL_BY_NUMBER_U_STAR_ERR,
        ENS_HOP_ONSET_BY_NUMBER_U_STAR,
        ENS_HOP_ONSET_BY_NUMBER_U_STAR_ERR,
        ENS_HOP_ALL_BY_NUMBER_U_STAR,
        ENS_HOP_ALL_BY_NUMBER_U_STAR_ERR,
        ENS_PDF_ONSET_BY_NUMBER_U_STAR,
        ENS_PDF_ONSET_BY_NUMBER_U_STAR_ERR,
        ENS_PDF_ALL_BY_NUMBER_U_STAR,
        ENS_PDF_ALL_BY_NUMBER_U_STAR_ERR,
        ENS_REGIME_CRITERION,
        ENS_STRESS_BUDGET_DENSITY_RATIO,
    ],
};

/// Ensemble labels, one row of `headline` each.
pub const HEADLINE_ENSEMBLE: Object = opt("ensemble", Strs);
/// The numeric columns of `headline`, in the order of `HeadlineRow::values`.
pub const HEADLINE_VALUES: [Object; 22] = [
    // Lowest grid u* whose mean flux reaches the moving level (NaN: none).
    opt("first_moving_u_star", F64s),
    // The grid u* below it (NaN: the first point already moves).
    opt("last_resting_u_star", F64s),
    // The shifted quadratic's threshold u_t and its standard error.
    opt("u_t_shifted", F64s),
    opt("u_t_shifted_err", F64s),
    // The shifted quadratic's shift b and its standard error.
    opt("b_shifted", F64s),
    opt("b_shifted_err", F64s),
    // The free power law's threshold u_t and its standard error.
    opt("u_t_power", F64s),
    opt("u_t_power_err", F64s),
    // The free power law's exponent n and its standard error.
    opt("n_power", F64s),
    opt("n_power_err", F64s),
    // The lower reference u* and the mean flux there with its standard error.
    opt("q_low_u_star", F64s),
    opt("q_low", F64s),
    opt("q_low_sem", F64s),
    // The upper reference u* and the mean flux there with its standard error.
    opt("q_high_u_star", F64s),
    opt("q_high", F64s),
    opt("q_high_sem", F64s),
    // q_high / q_low and its propagated error.
    opt("q_ratio", F64s),
    opt("q_ratio_err", F64s),
    // Hop split: u* where saltation first carries half the flux, and its error.
    opt("hop_onset_u_star", F64s),
    opt("hop_onset_u_star_err", F64s),
    // Hop split: u* where half the moving grains first saltate, and its error.
    opt("hop_onset_by_number_u_star", F64s),
    opt("hop_onset_by_number_u_star_err", F64s),
];
/// `headline`: one row per ensemble of the figures a reader compares first (where
/// transport starts, the fits' threshold and shape, q at two reference u*, the
/// saltation onsets); what `sensitivity_<profile>` draws. Absent in summaries
/// aggregated before it.
pub const HEADLINE: GroupSchema = GroupSchema {
    path: "headline",
    datasets: &[
        HEADLINE_ENSEMBLE,
        HEADLINE_VALUES[0],
        HEADLINE_VALUES[1],
        HEADLINE_VALUES[2],
        HEADLINE_VALUES[3],
        HEADLINE_VALUES[4],
        HEADLINE_VALUES[5],
        HEADLINE_VALUES[6],
        HEADLINE_VALUES[7],
        HEADLINE_VALUES[8],
        HEADLINE_VALUES[9],
        HEADLINE_VALUES[10],
        HEADLINE_VALUES[11],
        HEADLINE_VALUES[12],
        HEADLINE_VALUES[13],
        HEADLINE_VALUES[14],
        HEADLINE_VALUES[15],
        HEADLINE_VALUES[16],
        HEADLINE_VALUES[17],
        HEADLINE_VALUES[18],
        HEADLINE_VALUES[19],
        HEADLINE_VALUES[20],
        HEADLINE_VALUES[21],
    ],
    attrs: &[],
};
/// The branch ensemble of each threshold row (`log;branch=up`).
pub const THRESHOLD_ENSEMBLE: Object = opt("ensemble", Strs);
/// Mean crossing u* over the seeds that cross (NaN: none).
pub const THRESHOLD_U_STAR: Object = opt("u_star", F64s);
/// Its standard error over those seeds (NaN with fewer than 2).
pub const THRESHOLD_U_STAR_ERR: Object = opt("u_star_err", F64s);
/// Seeds that cross inside the grid.
pub const THRESHOLD_CROSSED: Object = opt("seeds_crossed", U64s);
/// Seeds already across at the branch's first point.
pub const THRESHOLD_CENSORED_START: Object = opt("seeds_censored_start", U64s);
/// Seeds that never cross.
pub const THRESHOLD_CENSORED_END: Object = opt("seeds_censored_end", U64s);
/// Largest half grid step among the crossings (NaN: none).
pub const THRESHOLD_HALF_STEP: Object = opt("half_step", F64s);
/// `thresholds`: one row per branch of a continuation sweep, where the up branch leaves
/// zero and the down branch reaches it, from the seeds' own crossings
/// (`crate::analyze::thresholds`). Absent without continuation.
pub const THRESHOLDS: GroupSchema = GroupSchema {
    path: "thresholds",
    datasets: &[
        THRESHOLD_ENSEMBLE,
        THRESHOLD_U_STAR,
        THRESHOLD_U_STAR_ERR,
        THRESHOLD_CROSSED,
        THRESHOLD_CENSORED_START,
        THRESHOLD_CENSORED_END,
        THRESHOLD_HALF_STEP,
    ],
    attrs: &[],
};
/// The parent of every fit group.
pub const FITS_PARENT: &str = "fits";
/// Parameter names.
pub const FIT_PARAMS: Object = req("params", Strs);
/// Parameter values.
pub const FIT_VALUES: Object = req("values", F64s);
/// Their standard errors.
pub const FIT_STDERR: Object = req("stderr", F64s);
/// Reduced χ².
pub const FIT_CHI2_RED: Object = req("chi2_red", F64);
/// Degrees of freedom.
pub const FIT_DOF: Object = req("dof", U64);
/// Points used.
pub const FIT_N_POINTS: Object = req("n_points", U64);
/// Smallest u* of the points used.
pub const FIT_U_STAR_MIN: Object = req("u_star_min", F64);
/// Largest u* of the points used.
pub const FIT_U_STAR_MAX: Object = req("u_star_max", F64);
/// Lower end of the u* range the definition's `fits` asked for (-inf: open).
pub const FIT_REQUESTED_U_STAR_MIN: Object = req("requested_u_star_min", F64);
/// Upper end of the u* range the definition's `fits` asked for (inf: open).
pub const FIT_REQUESTED_U_STAR_MAX: Object = req("requested_u_star_max", F64);
/// The formula.
pub const FIT_FORMULA: Object = req("formula", Str);
/// Why the fit is no result, its reasons joined by `; ` (parameters outside the law's
/// domain, or no more points above u_t than parameters: `analyze::fit::flags`); empty
/// where it is one. Optional: summaries aggregated before the check lack it.
pub const FIT_FLAG: Object = opt("flag", Str);
/// `fits/<e>/<law>`: one fitted law.
pub const FIT: GroupSchema = GroupSchema {
    path: "fits/<e>/<law>",
    datasets: &[],
    attrs: &[
        FIT_PARAMS,
        FIT_VALUES,
        FIT_STDERR,
        FIT_CHI2_RED,
        FIT_DOF,
        FIT_N_POINTS,
        FIT_U_STAR_MIN,
        FIT_U_STAR_MAX,
        FIT_REQUESTED_U_STAR_MIN,
        FIT_REQUESTED_U_STAR_MAX,
        FIT_FORMULA,
        FIT_FLAG,
    ],
};

/// The summary names of the split under criterion `c`.
pub fn split_names(c: sediment_core::SplitCriterion) -> &'static SplitNames {
    use sediment_core::SplitCriterion::*;
    match c {
        Hop => &HOP_SPLIT,
        FreeFlight => &FREE_FLIGHT_SPLIT,
        Pdf => &PDF_SPLIT,
    }
}
