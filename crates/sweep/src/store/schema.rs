//! The one definition of the HDF5 layout: every group, dataset and attribute of a job
//! file (`jobs/<id>.h5`) and of `summary.h5`, with what each holds.
//!
//! Writing ([`super::job_file`], [`super::summary`]), validation ([`validate`]) and reading
//! all name objects through the constants here, never through string literals, and the
//! README's layout tables are checked against [`JOB_FILE`] and [`SUMMARY_FILE`] by a test.
//! So a name exists once.
//!
//! To add a group (say `movie` in job files): declare its objects as constants below,
//! list them in a [`GroupSchema`], add that to [`JOB_FILE`], write them in
//! `job_file.rs` with the typed helpers of [`super`] (which check the kind), and add a row
//! to the README's table. The round-trip tests then demand that the file holds exactly the
//! declared objects and that validation rejects a file missing any required one.
//!
//! A path segment written `<e>` or `<law>` is a placeholder: the group exists once per
//! ensemble or fitted law, and validation checks every instance present.

/// What an object holds: its element type and its rank.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Scalar f64 (attribute).
    F64,
    /// Scalar u64 (attribute).
    U64,
    /// Scalar variable-length UTF-8 string (attribute).
    Str,
    /// 1-D f64 (attribute or dataset).
    F64s,
    /// 1-D u64 (dataset).
    U64s,
    /// 1-D strings (attribute or dataset).
    Strs,
    /// 2-D f64, row-major (dataset).
    F64Matrix,
    /// 2-D f32, row-major (dataset): movie frames, where f64 would double the file.
    F32Matrix,
    /// 2-D u8, row-major (dataset): movie frames' classes.
    U8Matrix,
}

impl Kind {
    /// The number of dimensions an object of this kind has.
    pub fn rank(self) -> usize {
        match self {
            Kind::F64 | Kind::U64 | Kind::Str => 0,
            Kind::F64s | Kind::U64s | Kind::Strs => 1,
            Kind::F64Matrix | Kind::F32Matrix | Kind::U8Matrix => 2,
        }
    }

    /// Short name used in error messages and the README (`f64`, `u64[]`, `str`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Kind::F64 => "f64",
            Kind::U64 => "u64",
            Kind::Str => "str",
            Kind::F64s => "f64[]",
            Kind::U64s => "u64[]",
            Kind::Strs => "str[]",
            Kind::F64Matrix => "f64[][]",
            Kind::F32Matrix => "f32[][]",
            Kind::U8Matrix => "u8[][]",
        }
    }
}

/// One dataset or attribute: its name inside its group and its kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Object {
    /// Name inside the group (no `/`).
    pub name: &'static str,
    /// What it holds.
    pub kind: Kind,
    /// Whether every file has it (false: written only in some cases, e.g.
    /// `steady/first_steady_sample` only when a steady state was found).
    pub required: bool,
}

const fn req(name: &'static str, kind: Kind) -> Object {
    Object {
        name,
        kind,
        required: true,
    }
}

/// An object only some files have (see [`Object::required`]).
const fn opt(name: &'static str, kind: Kind) -> Object {
    Object {
        name,
        kind,
        required: false,
    }
}

/// One group: its path from the root (`""` is the root) and what it contains.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GroupSchema {
    /// Path from the root without a leading `/` (`""`, `flux`, `ensemble/<e>`).
    pub path: &'static str,
    /// Its datasets.
    pub datasets: &'static [Object],
    /// Its attributes.
    pub attrs: &'static [Object],
}

impl GroupSchema {
    /// The first segment of its path: `ensemble` for `ensemble/<e>`, `""` for the root.
    pub fn top(&self) -> &'static str {
        self.path.split('/').next().unwrap_or("")
    }
}

/// Objects of a job file (`jobs/<id>.h5`, also what `sweep single` writes).
pub mod job {
    use super::{opt, req, GroupSchema, Kind::*, Object};

    /// Stable job id (16 hex digits).
    pub const JOB_ID: Object = req("job_id", Str);
    /// Profile name.
    pub const PROFILE: Object = req("profile", Str);
    /// Shear velocity u*.
    pub const U_STAR: Object = req("u_star", F64);
    /// Engine seed (`run.seed`).
    pub const SEED: Object = req("seed", U64);
    /// Replica index within the sweep.
    pub const SEED_INDEX: Object = req("seed_index", U64);
    /// Canonical JSON of the full scenario, defaults included.
    pub const SCENARIO_JSON: Object = req("scenario_json", Str);
    /// sha256 of `scenario_json`.
    pub const PARAMS_HASH: Object = req("params_hash", Str);
    /// Engine version.
    pub const ENGINE_VERSION: Object = req("engine_version", Str);
    /// Commit of the sweep binary (provenance).
    pub const GIT_COMMIT: Object = req("git_commit", Str);
    /// Wall seconds summed over resumes (provenance).
    pub const WALL_SECONDS: Object = req("wall_seconds", F64);
    /// Events executed.
    pub const EVENTS: Object = req("events", U64);
    /// Number of grains.
    pub const N_GRAINS: Object = req("n_grains", U64);
    /// Ensemble label (profile plus `vary` values).
    pub const ENSEMBLE: Object = req("ensemble", Str);
    /// Root: identity and bookkeeping.
    pub const ROOT: GroupSchema = GroupSchema {
        path: "",
        datasets: &[],
        attrs: &[
            JOB_ID,
            PROFILE,
            U_STAR,
            SEED,
            SEED_INDEX,
            SCENARIO_JSON,
            PARAMS_HASH,
            ENGINE_VERSION,
            GIT_COMMIT,
            WALL_SECONDS,
            EVENTS,
            N_GRAINS,
            ENSEMBLE,
        ],
    };

    /// q(t) sample instants.
    pub const FLUX_T: Object = req("t", F64s);
    /// q(t).
    pub const FLUX_Q: Object = req("q", F64s);
    /// `flux`: the flux time series.
    pub const FLUX: GroupSchema = GroupSchema {
        path: "flux",
        datasets: &[FLUX_T, FLUX_Q],
        attrs: &[],
    };

    /// Energy sample instants.
    pub const ENERGY_T: Object = req("t", F64s);
    /// Horizontal kinetic energy per grain.
    pub const ENERGY_KX: Object = req("kx", F64s);
    /// Vertical kinetic energy per grain.
    pub const ENERGY_KY: Object = req("ky", F64s);
    /// `energy`: kinetic energy time series.
    pub const ENERGY: GroupSchema = GroupSchema {
        path: "energy",
        datasets: &[ENERGY_T, ENERGY_KX, ENERGY_KY],
        attrs: &[],
    };

    /// Velocity bin edges (bins + 1).
    pub const PDF_EDGES: Object = req("edges", F64s);
    /// Height bin edges (height_bins + 1).
    pub const PDF_HEIGHT_EDGES: Object = req("height_edges", F64s);
    /// PDF, height_bins × bins.
    pub const PDF_DENSITY: Object = req("density", F64Matrix);
    /// Samples below the first edge.
    pub const PDF_UNDERFLOW: Object = req("underflow", U64);
    /// Samples above the last edge.
    pub const PDF_OVERFLOW: Object = req("overflow", U64);
    /// Samples taken.
    pub const PDF_SAMPLES: Object = req("samples", U64);
    /// `pdf`: the velocity PDF over the steady part.
    pub const PDF: GroupSchema = GroupSchema {
        path: "pdf",
        datasets: &[PDF_EDGES, PDF_HEIGHT_EDGES, PDF_DENSITY],
        attrs: &[PDF_UNDERFLOW, PDF_OVERFLOW, PDF_SAMPLES],
    };

    /// Height bin edges.
    pub const PROFILES_Y_EDGES: Object = req("y_edges", F64s);
    /// Number density per height bin.
    pub const PROFILES_DENSITY: Object = req("density", F64s);
    /// Mean horizontal velocity per height bin.
    pub const PROFILES_MEAN_VX: Object = req("mean_vx", F64s);
    /// Flux density per height bin.
    pub const PROFILES_FLUX: Object = req("flux", F64s);
    /// Number density of the large grains per height bin.
    pub const PROFILES_DENSITY_LARGE: Object = req("density_large", F64s);
    /// Number density of the small grains per height bin.
    pub const PROFILES_DENSITY_SMALL: Object = req("density_small", F64s);
    /// Samples taken.
    pub const PROFILES_SAMPLES: Object = req("samples", U64);
    /// `profiles`: height profiles over the steady part.
    pub const PROFILES: GroupSchema = GroupSchema {
        path: "profiles",
        datasets: &[
            PROFILES_Y_EDGES,
            PROFILES_DENSITY,
            PROFILES_MEAN_VX,
            PROFILES_FLUX,
            PROFILES_DENSITY_LARGE,
            PROFILES_DENSITY_SMALL,
        ],
        attrs: &[PROFILES_SAMPLES],
    };

    /// Sample instants of the regimes series.
    pub const REGIMES_T: Object = req("t", F64s);
    /// Flux of resting and creeping grains per sample.
    pub const REGIMES_Q_CREEP: Object = req("q_creep", F64s);
    /// Flux of saltating grains per sample (q = q_creep + q_saltation).
    pub const REGIMES_Q_SALTATION: Object = req("q_saltation", F64s);
    /// Fraction of grains at rest per sample.
    pub const REGIMES_FRAC_REST: Object = req("frac_rest", F64s);
    /// Fraction of grains creeping per sample.
    pub const REGIMES_FRAC_CREEP: Object = req("frac_creep", F64s);
    /// Fraction of grains saltating per sample.
    pub const REGIMES_FRAC_SALTATION: Object = req("frac_saltation", F64s);
    /// Bed surface y_s per sample.
    pub const REGIMES_BED_SURFACE: Object = req("bed_surface", F64s);
    /// Top-wall hits per t0 over each sample interval.
    pub const REGIMES_TOP_HITS: Object = req("top_hits", F64s);
    /// Steady creep flux (over q's steady part).
    pub const REGIMES_Q_CREEP_SAT: Object = req("q_creep_sat", F64);
    /// Its batch-means standard error.
    pub const REGIMES_Q_CREEP_SAT_STDERR: Object = req("q_creep_sat_stderr", F64);
    /// Steady saltation flux.
    pub const REGIMES_Q_SALTATION_SAT: Object = req("q_saltation_sat", F64);
    /// Its batch-means standard error.
    pub const REGIMES_Q_SALTATION_SAT_STDERR: Object = req("q_saltation_sat_stderr", F64);
    /// Velocity of the steady PDF's interior minimum (NaN: none).
    pub const REGIMES_PDF_MIN_VELOCITY: Object = req("pdf_min_velocity", F64);
    /// Steady flux of the grains faster than that minimum (NaN: none).
    pub const REGIMES_Q_PDF_FAST_SAT: Object = req("q_pdf_fast_sat", F64);
    /// Steady top-wall hits per t0.
    pub const REGIMES_TOP_HITS_PER_T0: Object = req("top_hits_per_t0", F64);
    /// The classification criterion in words.
    pub const REGIMES_CRITERION: Object = req("criterion", Str);
    // The hop split (sediment_core::hops), beside the contact-free flights'. Optional
    // because job files written before it (engine 0.x of 2026-12-21) lack it and still
    // validate: runs of hours in flight then keep their results.
    /// Hop split: flux of resting grains, motion in the bed and low hops, per sample.
    pub const REGIMES_HOP_Q_CREEP: Object = opt("hop_q_creep", F64s);
    /// Hop split: flux of saltation hops, per sample.
    pub const REGIMES_HOP_Q_SALTATION: Object = opt("hop_q_saltation", F64s);
    /// Hop split: fraction of the grains moving in the bed.
    pub const REGIMES_HOP_FRAC_BED: Object = opt("hop_frac_bed", F64s);
    /// Hop split: fraction of the grains in low hops.
    pub const REGIMES_HOP_FRAC_LOW: Object = opt("hop_frac_low", F64s);
    /// Hop split: fraction of the grains in saltation hops.
    pub const REGIMES_HOP_FRAC_SALTATION: Object = opt("hop_frac_saltation", F64s);
    /// Hop split: steady creep flux.
    pub const REGIMES_HOP_Q_CREEP_SAT: Object = opt("hop_q_creep_sat", F64);
    /// Its batch-means standard error.
    pub const REGIMES_HOP_Q_CREEP_SAT_STDERR: Object = opt("hop_q_creep_sat_stderr", F64);
    /// Hop split: steady saltation flux.
    pub const REGIMES_HOP_Q_SALTATION_SAT: Object = opt("hop_q_saltation_sat", F64);
    /// Its batch-means standard error.
    pub const REGIMES_HOP_Q_SALTATION_SAT_STDERR: Object = opt("hop_q_saltation_sat_stderr", F64);
    /// Low hops over the run.
    pub const REGIMES_HOPS_LOW: Object = opt("hops_low", U64);
    /// Saltation hops over the run.
    pub const REGIMES_HOPS_SALTATION: Object = opt("hops_saltation", U64);
    /// The hop criterion in words.
    pub const REGIMES_HOP_CRITERION: Object = opt("hop_criterion", Str);
    // Both splits counted by number, the PDF split's share and the hop classes' height
    // densities (issue #27). Optional: job files written before them lack them.
    /// Contact-free flights: steady share of the moving grains that saltate.
    pub const REGIMES_SALTATING_SHARE_SAT: Object = opt("saltating_share_sat", F64);
    /// Velocity-PDF split: steady share of the moving grains faster than its minimum.
    pub const REGIMES_PDF_FAST_SHARE_SAT: Object = opt("pdf_fast_share_sat", F64);
    /// The split the readings lead with (`observe.regimes.criterion`).
    pub const REGIMES_LEAD_CRITERION: Object = opt("lead_criterion", Str);
    /// Hop split: steady share of the moving grains in saltation hops.
    pub const REGIMES_HOP_SALTATING_SHARE_SAT: Object = opt("hop_saltating_share_sat", F64);
    /// Hop split: steady number density of resting grains per height bin
    /// (`profiles/y_edges`).
    pub const REGIMES_HOP_DENSITY_REST: Object = opt("hop_density_rest", F64s);
    /// Hop split: the same for creeping grains (motion in the bed, low hops).
    pub const REGIMES_HOP_DENSITY_CREEP: Object = opt("hop_density_creep", F64s);
    /// Hop split: the same for saltating grains.
    pub const REGIMES_HOP_DENSITY_SALTATION: Object = opt("hop_density_saltation", F64s);
    /// `regimes`: rest / creep / saltation and the flux split (empty when off).
    pub const REGIMES: GroupSchema = GroupSchema {
        path: "regimes",
        datasets: &[
            REGIMES_T,
            REGIMES_Q_CREEP,
            REGIMES_Q_SALTATION,
            REGIMES_FRAC_REST,
            REGIMES_FRAC_CREEP,
            REGIMES_FRAC_SALTATION,
            REGIMES_BED_SURFACE,
            REGIMES_TOP_HITS,
            REGIMES_HOP_Q_CREEP,
            REGIMES_HOP_Q_SALTATION,
            REGIMES_HOP_FRAC_BED,
            REGIMES_HOP_FRAC_LOW,
            REGIMES_HOP_FRAC_SALTATION,
            REGIMES_HOP_DENSITY_REST,
            REGIMES_HOP_DENSITY_CREEP,
            REGIMES_HOP_DENSITY_SALTATION,
        ],
        attrs: &[
            REGIMES_Q_CREEP_SAT,
            REGIMES_Q_SALTATION_SAT,
            REGIMES_Q_CREEP_SAT_STDERR,
            REGIMES_Q_SALTATION_SAT_STDERR,
            REGIMES_PDF_MIN_VELOCITY,
            REGIMES_Q_PDF_FAST_SAT,
            REGIMES_TOP_HITS_PER_T0,
            REGIMES_CRITERION,
            REGIMES_HOP_Q_CREEP_SAT,
            REGIMES_HOP_Q_CREEP_SAT_STDERR,
            REGIMES_HOP_Q_SALTATION_SAT,
            REGIMES_HOP_Q_SALTATION_SAT_STDERR,
            REGIMES_HOPS_LOW,
            REGIMES_HOPS_SALTATION,
            REGIMES_HOP_CRITERION,
            REGIMES_SALTATING_SHARE_SAT,
            REGIMES_PDF_FAST_SHARE_SAT,
            REGIMES_LEAD_CRITERION,
            REGIMES_HOP_SALTATING_SHARE_SAT,
        ],
    };

    // Movie frames (sediment_core::frames). All optional, so the group may be absent:
    // job files written before frames existed still validate.
    /// Frame instants (sample instants of the run).
    pub const FRAMES_T: Object = opt("t", F64s);
    /// Sample index of each frame.
    pub const FRAMES_SAMPLE: Object = opt("sample", U64s);
    /// Grain radii by id.
    pub const FRAMES_RADIUS: Object = opt("radius", F64s);
    /// Centre x in [0, width), frames × grains.
    pub const FRAMES_X: Object = opt("x", F32Matrix);
    /// Centre height, frames × grains.
    pub const FRAMES_Y: Object = opt("y", F32Matrix);
    /// Flux velocity of the sample, frames × grains: Σ u / width = q at the frame.
    pub const FRAMES_U: Object = opt("u", F32Matrix);
    /// Class under the lead criterion, frames × grains: 0 rest, 1 creep, 2 flight (not
    /// yet above the saltation level), 3 saltation, 255 unknown.
    pub const FRAMES_CLASS: Object = opt("class", U8Matrix);
    /// Bed surface y_s per frame.
    pub const FRAMES_BED_SURFACE: Object = opt("bed_surface", F64s);
    /// Box width.
    pub const FRAMES_WIDTH: Object = opt("width", F64);
    /// The criterion the classes follow.
    pub const FRAMES_CRITERION: Object = opt("criterion", Str);
    /// `frames`: the run's last movie frames (empty when off).
    pub const FRAMES: GroupSchema = GroupSchema {
        path: "frames",
        datasets: &[
            FRAMES_T,
            FRAMES_SAMPLE,
            FRAMES_RADIUS,
            FRAMES_X,
            FRAMES_Y,
            FRAMES_U,
            FRAMES_CLASS,
            FRAMES_BED_SURFACE,
        ],
        attrs: &[FRAMES_WIDTH, FRAMES_CRITERION],
    };

    /// Sample instants of the segregation series.
    pub const SEGREGATION_T: Object = req("t", F64s);
    /// Mean centre height of the large grains per sample.
    pub const SEGREGATION_MEAN_HEIGHT_LARGE: Object = req("mean_height_large", F64s);
    /// Mean centre height of the small grains per sample.
    pub const SEGREGATION_MEAN_HEIGHT_SMALL: Object = req("mean_height_small", F64s);
    /// Segregation index per sample.
    pub const SEGREGATION_INDEX: Object = req("index", F64s);
    /// Steady index (its own MSER cut).
    pub const SEGREGATION_INDEX_SAT: Object = req("index_sat", F64);
    /// Its batch-means standard error.
    pub const SEGREGATION_INDEX_SAT_STDERR: Object = req("index_sat_stderr", F64);
    /// End of the index's transient (t0).
    pub const SEGREGATION_INDEX_TRANSIENT_LENGTH: Object = req("index_transient_length", F64);
    /// The index's definition in words.
    pub const SEGREGATION_DEFINITION: Object = req("definition", Str);
    /// `segregation`: size segregation over time (empty when off).
    pub const SEGREGATION: GroupSchema = GroupSchema {
        path: "segregation",
        datasets: &[
            SEGREGATION_T,
            SEGREGATION_MEAN_HEIGHT_LARGE,
            SEGREGATION_MEAN_HEIGHT_SMALL,
            SEGREGATION_INDEX,
        ],
        attrs: &[
            SEGREGATION_INDEX_SAT,
            SEGREGATION_INDEX_SAT_STDERR,
            SEGREGATION_INDEX_TRANSIENT_LENGTH,
            SEGREGATION_DEFINITION,
        ],
    };

    /// Saturated flux (NaN without a steady state).
    pub const STEADY_Q_SAT: Object = req("q_sat", F64);
    /// Its batch-means standard error.
    pub const STEADY_Q_SAT_STDERR: Object = req("q_sat_stderr", F64);
    /// Transient length (t0).
    pub const STEADY_TRANSIENT_LENGTH: Object = req("transient_length", F64);
    /// First sample of the steady part (only when a steady state was found).
    pub const STEADY_FIRST_STEADY_SAMPLE: Object = Object {
        name: "first_steady_sample",
        kind: U64,
        required: false,
    };
    /// How the steady state was found, in words.
    pub const STEADY_METHOD: Object = req("method", Str);
    /// `steady`: the saturated flux.
    pub const STEADY: GroupSchema = GroupSchema {
        path: "steady",
        datasets: &[],
        attrs: &[
            STEADY_Q_SAT,
            STEADY_Q_SAT_STDERR,
            STEADY_TRANSIENT_LENGTH,
            STEADY_FIRST_STEADY_SAMPLE,
            STEADY_METHOD,
        ],
    };

    /// The rule that ended the run (`max_time`, `rel_err`, `abs_err`).
    pub const STOP_REASON: Object = req("reason", Str);
    /// Simulated time reached (t0).
    pub const STOP_T_STOP: Object = req("t_stop", F64);
    /// `run.t_end`.
    pub const STOP_T_MAX: Object = req("t_max", F64);
    /// 1 if the adaptive stop rule was on.
    pub const STOP_ADAPTIVE: Object = req("adaptive", U64);
    /// The rule and its parameters in words.
    pub const STOP_RULE: Object = req("rule", Str);
    /// `stop`: how the run ended.
    pub const STOP: GroupSchema = GroupSchema {
        path: "stop",
        datasets: &[],
        attrs: &[
            STOP_REASON,
            STOP_T_STOP,
            STOP_T_MAX,
            STOP_ADAPTIVE,
            STOP_RULE,
        ],
    };
}

/// Every group of a job file, in the order they are written.
pub const JOB_FILE: &[GroupSchema] = &[
    job::ROOT,
    job::FLUX,
    job::ENERGY,
    job::PDF,
    job::PROFILES,
    job::REGIMES,
    job::SEGREGATION,
    job::STEADY,
    job::STOP,
    job::FRAMES,
];

/// Objects of `summary.h5`.
pub mod summary {
    use super::{opt, req, GroupSchema, Kind::*, Object};

    /// Sweep name.
    pub const SWEEP_NAME: Object = req("sweep_name", Str);
    /// Fingerprint of the definition aggregated.
    pub const FINGERPRINT: Object = req("fingerprint", Str);
    /// Jobs in the sweep (done or not).
    pub const JOBS_TOTAL: Object = req("jobs_total", U64);
    /// Finished jobs aggregated.
    pub const JOBS_DONE: Object = req("jobs_done", U64);
    /// Root: which sweep, how complete.
    pub const ROOT: GroupSchema = GroupSchema {
        path: "",
        datasets: &[],
        attrs: &[SWEEP_NAME, FINGERPRINT, JOBS_TOTAL, JOBS_DONE],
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
    /// u* where q_saltation first equals q_creep (interpolated; NaN: not reached).
    pub const ENS_SALTATION_ONSET_U_STAR: Object = req("saltation_onset_u_star", F64);
    /// Its standard error from the seeds' own crossings (NaN: fewer than two).
    pub const ENS_SALTATION_ONSET_U_STAR_ERR: Object = req("saltation_onset_u_star_err", F64);
    /// u* where 90 % of the flux is first saltation (NaN: not reached).
    pub const ENS_ALL_SALTATING_U_STAR: Object = req("all_saltating_u_star", F64);
    /// Its standard error from the seeds' own crossings (NaN: fewer than two).
    pub const ENS_ALL_SALTATING_U_STAR_ERR: Object = req("all_saltating_u_star_err", F64);
    // The hop split across u* (job files' `regimes/hop_*`), beside the contact-free one.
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
    pub const ENS_HOP_SALTATION_ONSET_U_STAR_ERR: Object =
        opt("hop_saltation_onset_u_star_err", F64);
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
    pub const ENS_ONSET_BY_NUMBER_U_STAR_ERR: Object =
        opt("saltation_onset_by_number_u_star_err", F64);
    /// Contact-free flights: u* where 90 % of the moving grains first saltate.
    pub const ENS_ALL_BY_NUMBER_U_STAR: Object = opt("all_saltating_by_number_u_star", F64);
    /// Its standard error from the seeds' own crossings.
    pub const ENS_ALL_BY_NUMBER_U_STAR_ERR: Object = opt("all_saltating_by_number_u_star_err", F64);
    /// Hop split: mean over seeds of the steady share of the moving grains that saltate.
    pub const ENS_HOP_SALTATING_SHARE_MEAN: Object = opt("hop_saltating_share_mean", F64s);
    /// Its standard error.
    pub const ENS_HOP_SALTATING_SHARE_SEM: Object = opt("hop_saltating_share_sem", F64s);
    /// Hop split: u* where half the moving grains first saltate.
    pub const ENS_HOP_ONSET_BY_NUMBER_U_STAR: Object =
        opt("hop_saltation_onset_by_number_u_star", F64);
    /// Its standard error from the seeds' own crossings.
    pub const ENS_HOP_ONSET_BY_NUMBER_U_STAR_ERR: Object =
        opt("hop_saltation_onset_by_number_u_star_err", F64);
    /// Hop split: u* where 90 % of the moving grains first saltate.
    pub const ENS_HOP_ALL_BY_NUMBER_U_STAR: Object = opt("hop_all_saltating_by_number_u_star", F64);
    /// Its standard error from the seeds' own crossings.
    pub const ENS_HOP_ALL_BY_NUMBER_U_STAR_ERR: Object =
        opt("hop_all_saltating_by_number_u_star_err", F64);
    // The velocity-PDF split across u* (job files' `regimes/q_pdf_fast_sat`): "saltation"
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
    pub const ENS_PDF_SALTATION_ONSET_U_STAR_ERR: Object =
        opt("pdf_saltation_onset_u_star_err", F64);
    /// PDF split: u* where 90 % of the flux is first carried by fast grains.
    pub const ENS_PDF_ALL_SALTATING_U_STAR: Object = opt("pdf_all_saltating_u_star", F64);
    /// Its standard error from the seeds' own crossings.
    pub const ENS_PDF_ALL_SALTATING_U_STAR_ERR: Object = opt("pdf_all_saltating_u_star_err", F64);
    /// PDF split: mean over seeds of the steady share of the moving grains that saltate.
    pub const ENS_PDF_SALTATING_SHARE_MEAN: Object = opt("pdf_saltating_share_mean", F64s);
    /// Its standard error.
    pub const ENS_PDF_SALTATING_SHARE_SEM: Object = opt("pdf_saltating_share_sem", F64s);
    /// PDF split: u* where half the moving grains first saltate.
    pub const ENS_PDF_ONSET_BY_NUMBER_U_STAR: Object =
        opt("pdf_saltation_onset_by_number_u_star", F64);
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
        ],
        attrs: &[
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
        ],
    };
}

/// Every group of `summary.h5`.
pub const SUMMARY_FILE: &[GroupSchema] = &[
    summary::ROOT,
    summary::JOBS,
    summary::ENSEMBLE_GROUP,
    summary::FIT,
    summary::HEADLINE,
];

/// Objects of `movies.h5`: the movie clips a report shows, copied from the job files
/// at aggregation so that a committed results directory (no job files) keeps them.
pub mod movies {
    use super::{job, req, GroupSchema, Kind::*, Object};

    /// A job file's optional frames object, required in a clip.
    const fn required(o: Object) -> Object {
        Object {
            required: true,
            ..o
        }
    }

    /// The parent of every clip group.
    pub const CLIPS_PARENT: &str = "movie";
    /// Ensemble label of the clip.
    pub const ENSEMBLE: Object = req("ensemble", Str);
    /// Its shear velocity.
    pub const U_STAR: Object = req("u_star", F64);
    /// Why this u* was chosen (`lowest moving u*`, `saltation onset`, `largest u*`).
    pub const REASON: Object = req("reason", Str);
    /// The job the frames are from.
    pub const JOB_ID: Object = req("job_id", Str);
    /// Its replica index (the summary's `flux_q_first` is that run's q(t) when it is the
    /// lowest).
    pub const SEED_INDEX: Object = req("seed_index", U64);
    /// Its scenario (canonical JSON): the box, grains and fluid the picture needs.
    pub const SCENARIO_JSON: Object = req("scenario_json", Str);
    /// `movie/<m>`: one clip, its frames as in a job file's `frames` group.
    pub const CLIP: GroupSchema = GroupSchema {
        path: "movie/<m>",
        datasets: &[
            required(job::FRAMES_T),
            required(job::FRAMES_SAMPLE),
            required(job::FRAMES_RADIUS),
            required(job::FRAMES_X),
            required(job::FRAMES_Y),
            required(job::FRAMES_U),
            required(job::FRAMES_CLASS),
            required(job::FRAMES_BED_SURFACE),
        ],
        attrs: &[
            ENSEMBLE,
            U_STAR,
            REASON,
            JOB_ID,
            SEED_INDEX,
            SCENARIO_JSON,
            required(job::FRAMES_WIDTH),
            required(job::FRAMES_CRITERION),
        ],
    };
}

/// Every group of `movies.h5`.
pub const MOVIES_FILE: &[GroupSchema] = &[movies::CLIP];

/// Whether a path segment is a placeholder (`<e>`, `<law>`).
pub fn is_placeholder(segment: &str) -> bool {
    segment.starts_with('<') && segment.ends_with('>')
}

/// The declared group whose path matches the concrete `path` (placeholders match any
/// segment), if any.
pub fn find_group<'a>(layout: &'a [GroupSchema], path: &str) -> Option<&'a GroupSchema> {
    layout.iter().find(|g| {
        let want: Vec<&str> = g.path.split('/').filter(|s| !s.is_empty()).collect();
        let have: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
        want.len() == have.len()
            && want
                .iter()
                .zip(&have)
                .all(|(w, h)| is_placeholder(w) || w == h)
    })
}

/// Intermediate groups a layout implies (`fits`, `fits/<e>`, `ensemble`): they hold
/// nothing themselves.
pub fn is_parent(layout: &[GroupSchema], path: &str) -> bool {
    let have: Vec<&str> = path.split('/').filter(|s| !s.is_empty()).collect();
    layout.iter().any(|g| {
        let want: Vec<&str> = g.path.split('/').filter(|s| !s.is_empty()).collect();
        want.len() > have.len()
            && want
                .iter()
                .zip(&have)
                .all(|(w, h)| is_placeholder(w) || w == h)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_within_each_group() {
        for layout in [JOB_FILE, SUMMARY_FILE, MOVIES_FILE] {
            for g in layout {
                let mut names: Vec<&str> =
                    g.datasets.iter().chain(g.attrs).map(|o| o.name).collect();
                let n = names.len();
                names.sort_unstable();
                names.dedup();
                assert_eq!(names.len(), n, "duplicate name in group `{}`", g.path);
            }
        }
    }

    #[test]
    fn attributes_are_scalars_or_lists_and_datasets_are_arrays() {
        for layout in [JOB_FILE, SUMMARY_FILE, MOVIES_FILE] {
            for g in layout {
                for a in g.attrs {
                    assert!(
                        a.kind != Kind::F64Matrix && a.kind != Kind::U64s,
                        "{}",
                        a.name
                    );
                }
                for d in g.datasets {
                    assert!(d.kind.rank() >= 1, "{}/{} is a scalar", g.path, d.name);
                }
            }
        }
    }

    #[test]
    fn placeholders_match_any_label() {
        assert_eq!(
            find_group(SUMMARY_FILE, "fits/log;box.width=16/power").map(|g| g.path),
            Some("fits/<e>/<law>")
        );
        assert_eq!(find_group(JOB_FILE, "flux").map(|g| g.path), Some("flux"));
        assert!(find_group(JOB_FILE, "no_such_group").is_none());
        assert!(is_parent(SUMMARY_FILE, "fits/log"));
        assert!(!is_parent(SUMMARY_FILE, "jobs"));
    }
}
