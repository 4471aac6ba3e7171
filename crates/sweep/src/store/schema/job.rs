//! Objects of a job file (`jobs/<id>.h5`, also what `sweep single` writes).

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
/// In a continuation sweep: the id of the job whose final bed this link started from
/// (absent for a start from the fresh bed). `sweep movie` replays the link from that
/// job's `final_state`, next to this file.
pub const AFTER_JOB: Object = opt("after_job", Str);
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
        AFTER_JOB,
        super::CONTENT_SHA256,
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
/// Bed surface y_s per sample.
pub const REGIMES_BED_SURFACE: Object = req("bed_surface", F64s);
/// Top-wall hits per t0 over each sample interval.
pub const REGIMES_TOP_HITS: Object = req("top_hits", F64s);
/// Steady top-wall hits per t0.
pub const REGIMES_TOP_HITS_PER_T0: Object = req("top_hits_per_t0", F64);
/// The split the readings lead with (`observe.regimes.criterion`; `off`).
pub const REGIMES_LEAD_CRITERION: Object = req("lead_criterion", Str);
/// `regimes`: the bed surface, the top-wall hits and the lead criterion (empty when off);
/// each flux split is a group below it.
pub const REGIMES: GroupSchema = GroupSchema {
    path: "regimes",
    datasets: &[REGIMES_T, REGIMES_BED_SURFACE, REGIMES_TOP_HITS],
    attrs: &[REGIMES_TOP_HITS_PER_T0, REGIMES_LEAD_CRITERION],
};

// One flux split (sediment_core::FluxSplit), the same objects under every criterion.
/// Flux of resting and creeping grains per sample (empty: the split has no series).
pub const SPLIT_Q_CREEP: Object = req("q_creep", F64s);
/// Flux of saltating grains per sample (q = q_creep + q_saltation).
pub const SPLIT_Q_SALTATION: Object = req("q_saltation", F64s);
/// Fraction of the grains at rest per sample.
pub const SPLIT_FRAC_REST: Object = req("frac_rest", F64s);
/// Fraction of the grains creeping per sample.
pub const SPLIT_FRAC_CREEP: Object = req("frac_creep", F64s);
/// Fraction of the grains saltating per sample.
pub const SPLIT_FRAC_SALTATION: Object = req("frac_saltation", F64s);
/// Steady number density of resting grains per height bin (`profiles/y_edges`; empty:
/// not kept).
pub const SPLIT_DENSITY_REST: Object = req("density_rest", F64s);
/// The same for creeping grains.
pub const SPLIT_DENSITY_CREEP: Object = req("density_creep", F64s);
/// The same for saltating grains.
pub const SPLIT_DENSITY_SALTATION: Object = req("density_saltation", F64s);
/// Steady creep flux (over q's steady part).
pub const SPLIT_Q_CREEP_SAT: Object = req("q_creep_sat", F64);
/// Its batch-means standard error.
pub const SPLIT_Q_CREEP_SAT_STDERR: Object = req("q_creep_sat_stderr", F64);
/// Steady saltation flux.
pub const SPLIT_Q_SALTATION_SAT: Object = req("q_saltation_sat", F64);
/// Its batch-means standard error.
pub const SPLIT_Q_SALTATION_SAT_STDERR: Object = req("q_saltation_sat_stderr", F64);
/// Steady share of the moving grains in saltation, by number.
pub const SPLIT_SALTATING_SHARE: Object = req("saltating_share", F64);
/// Flights (hops, contact-free flights) classified as creep over the run.
pub const SPLIT_FLIGHTS_CREEP: Object = req("flights_creep", U64);
/// Flights classified as saltation over the run.
pub const SPLIT_FLIGHTS_SALTATION: Object = req("flights_saltation", U64);
/// Of both, flights still open at the end of the run.
pub const SPLIT_FLIGHTS_OPEN_AT_END: Object = req("flights_open_at_end", U64);
/// The velocity between creep and saltation, for a split by velocity (NaN otherwise).
pub const SPLIT_SPLIT_VELOCITY: Object = req("split_velocity", F64);
/// The criterion in words.
pub const SPLIT_DEFINITION: Object = req("definition", Str);
/// A split's datasets.
const SPLIT_DATASETS: &[Object] = &[
    SPLIT_Q_CREEP,
    SPLIT_Q_SALTATION,
    SPLIT_FRAC_REST,
    SPLIT_FRAC_CREEP,
    SPLIT_FRAC_SALTATION,
    SPLIT_DENSITY_REST,
    SPLIT_DENSITY_CREEP,
    SPLIT_DENSITY_SALTATION,
];
/// A split's attributes.
const SPLIT_ATTRS: &[Object] = &[
    SPLIT_Q_CREEP_SAT,
    SPLIT_Q_CREEP_SAT_STDERR,
    SPLIT_Q_SALTATION_SAT,
    SPLIT_Q_SALTATION_SAT_STDERR,
    SPLIT_SALTATING_SHARE,
    SPLIT_FLIGHTS_CREEP,
    SPLIT_FLIGHTS_SALTATION,
    SPLIT_FLIGHTS_OPEN_AT_END,
    SPLIT_SPLIT_VELOCITY,
    SPLIT_DEFINITION,
];
/// `regimes/hop`: the split by hops from the bed.
pub const SPLIT_HOP: GroupSchema = GroupSchema {
    path: "regimes/hop",
    datasets: SPLIT_DATASETS,
    attrs: SPLIT_ATTRS,
};
/// `regimes/free_flight`: the split by contact-free flights.
pub const SPLIT_FREE_FLIGHT: GroupSchema = GroupSchema {
    path: "regimes/free_flight",
    datasets: SPLIT_DATASETS,
    attrs: SPLIT_ATTRS,
};
/// `regimes/pdf`: the split at the steady velocity PDF's interior minimum.
pub const SPLIT_PDF: GroupSchema = GroupSchema {
    path: "regimes/pdf",
    datasets: SPLIT_DATASETS,
    attrs: SPLIT_ATTRS,
};

/// The group of the split under criterion `c`.
pub fn split_group(c: sediment_core::SplitCriterion) -> &'static GroupSchema {
    use sediment_core::SplitCriterion::*;
    match c {
        Hop => &SPLIT_HOP,
        FreeFlight => &SPLIT_FREE_FLIGHT,
        Pdf => &SPLIT_PDF,
    }
}

// The grain-borne shear stress profile (sediment_core::grain_stress). Optional, so the
// group may be absent: job files written before it, or runs without height profiles.
/// Height bin edges (l0).
pub const GRAIN_STRESS_Y_EDGES: Object = opt("y_edges", F64s);
/// tau_g at each bin's lower edge.
pub const GRAIN_STRESS_TAU: Object = opt("tau", F64s);
/// Its batch-means standard error per bin.
pub const GRAIN_STRESS_TAU_STDERR: Object = opt("tau_stderr", F64s);
/// Simulated time the average covers (t0).
pub const GRAIN_STRESS_DURATION: Object = opt("duration", F64);
/// The definition in words.
pub const GRAIN_STRESS_DEFINITION: Object = opt("definition", Str);
/// `grain_stress`: tau_g(y) over the steady part.
pub const GRAIN_STRESS: GroupSchema = GroupSchema {
    path: "grain_stress",
    datasets: &[
        GRAIN_STRESS_Y_EDGES,
        GRAIN_STRESS_TAU,
        GRAIN_STRESS_TAU_STDERR,
    ],
    attrs: &[GRAIN_STRESS_DURATION, GRAIN_STRESS_DEFINITION],
};

// The fluid under feedback (sediment_core::observers::fluid). Optional, so the group may
// be absent: runs with feedback off (or without height profiles), and job files written
// before it.
/// Heights (l0): the height profiles' bin edges above y0.
pub const FLUID_Y: Object = opt("y", F64s);
/// Mean fed-back fluid speed u_f at each height over the steady part.
pub const FLUID_U: Object = opt("u", F64s);
/// Its batch-means standard error.
pub const FLUID_U_STDERR: Object = opt("u_stderr", F64s);
/// The fixed profile at the same heights.
pub const FLUID_U_FIXED: Object = opt("u_fixed", F64s);
/// The stress driving the fluid, tau(y).
pub const FLUID_TAU: Object = opt("tau", F64s);
/// Mean stress the fluid carries, tau_f = tau - tau_g within [0, tau].
pub const FLUID_TAU_F: Object = opt("tau_f", F64s);
/// Its batch-means standard error.
pub const FLUID_TAU_F_STDERR: Object = opt("tau_f_stderr", F64s);
/// Mean bed surface y_s (l0).
pub const FLUID_SURFACE_HEIGHT: Object = opt("surface_height", F64);
/// Its batch-means standard error.
pub const FLUID_SURFACE_HEIGHT_STDERR: Object = opt("surface_height_stderr", F64);
/// Mean fluid speed at the bed surface, u_f(y_s).
pub const FLUID_SURFACE_U: Object = opt("surface_u", F64);
/// Its batch-means standard error.
pub const FLUID_SURFACE_U_STDERR: Object = opt("surface_u_stderr", F64);
/// Mean speed of the fixed profile at the same surface heights.
pub const FLUID_SURFACE_U_FIXED: Object = opt("surface_u_fixed", F64);
/// Mean share of tau the grains carry at the surface, 1 - tau_f(y_s)/tau(y_s).
pub const FLUID_GRAIN_SHARE: Object = opt("grain_share", F64);
/// Its batch-means standard error.
pub const FLUID_GRAIN_SHARE_STDERR: Object = opt("grain_share_stderr", F64);
/// rho_f/rho_p in force.
pub const FLUID_DENSITY_RATIO: Object = opt("density_ratio", F64);
/// rho_f (grain masses per l0^2).
pub const FLUID_FLUID_DENSITY: Object = opt("fluid_density", F64);
/// The quadratic drag law's C_D (NaN under the other laws).
pub const FLUID_DRAG_COEFFICIENT: Object = opt("drag_coefficient", F64);
/// T_f (t0).
pub const FLUID_RESPONSE_TIME: Object = opt("response_time", F64);
/// Delta y (l0).
pub const FLUID_RESOLUTION: Object = opt("resolution", F64);
/// Simulated time the averages cover (t0).
pub const FLUID_DURATION: Object = opt("duration", F64);
/// The definition in words.
pub const FLUID_DEFINITION: Object = opt("definition", Str);
/// `fluid`: the fluid under feedback over the steady part.
pub const FLUID: GroupSchema = GroupSchema {
    path: "fluid",
    datasets: &[
        FLUID_Y,
        FLUID_U,
        FLUID_U_STDERR,
        FLUID_U_FIXED,
        FLUID_TAU,
        FLUID_TAU_F,
        FLUID_TAU_F_STDERR,
    ],
    attrs: &[
        FLUID_SURFACE_HEIGHT,
        FLUID_SURFACE_HEIGHT_STDERR,
        FLUID_SURFACE_U,
        FLUID_SURFACE_U_STDERR,
        FLUID_SURFACE_U_FIXED,
        FLUID_GRAIN_SHARE,
        FLUID_GRAIN_SHARE_STDERR,
        FLUID_DENSITY_RATIO,
        FLUID_FLUID_DENSITY,
        FLUID_DRAG_COEFFICIENT,
        FLUID_RESPONSE_TIME,
        FLUID_RESOLUTION,
        FLUID_DURATION,
        FLUID_DEFINITION,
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

// The stationarity test of q's steady part (sediment_core::stationarity). All optional,
// so the group may be absent: job files written before the test existed, or a steady part
// too short to test (aggregation recomputes the test from `flux/q` where it is absent).
/// Mean q over the first third of the steady part.
pub const STATIONARITY_MEAN_FIRST: Object = opt("mean_first", F64);
/// Mean q over the last third of the steady part.
pub const STATIONARITY_MEAN_LAST: Object = opt("mean_last", F64);
/// `mean_last - mean_first`.
pub const STATIONARITY_DIFFERENCE: Object = opt("difference", F64);
/// Its error from the long-run variance (integrated autocorrelation time).
pub const STATIONARITY_DIFFERENCE_ERR: Object = opt("difference_err", F64);
/// `difference / difference_err`.
pub const STATIONARITY_Z: Object = opt("z", F64);
/// Two-sided normal tail of `z`.
pub const STATIONARITY_P_VALUE: Object = opt("p_value", F64);
/// The verdict's threshold on |z| (`steady.drift_z`).
pub const STATIONARITY_Z_THRESHOLD: Object = opt("z_threshold", F64);
/// `steady` (|z| <= z_threshold) or `drifting`.
pub const STATIONARITY_VERDICT: Object = opt("verdict", Str);
/// Integrated autocorrelation time of q over the steady part (t0).
pub const STATIONARITY_TAU_INT: Object = opt("tau_int", F64);
/// Sokal's window (t0).
pub const STATIONARITY_WINDOW: Object = opt("window", F64);
/// 1 if the window was found below its cap (0: tau_int is a lower bound).
pub const STATIONARITY_WINDOW_FOUND: Object = opt("window_found", U64);
/// The error of q_sat from tau_int (beside `steady/q_sat_stderr`, the batch-means one).
pub const STATIONARITY_Q_SAT_ERR_IAT: Object = opt("q_sat_err_iat", F64);
/// The test in words.
pub const STATIONARITY_METHOD: Object = opt("method", Str);
/// `stationarity`: is the steady part steady?
pub const STATIONARITY: GroupSchema = GroupSchema {
    path: "stationarity",
    datasets: &[],
    attrs: &[
        STATIONARITY_MEAN_FIRST,
        STATIONARITY_MEAN_LAST,
        STATIONARITY_DIFFERENCE,
        STATIONARITY_DIFFERENCE_ERR,
        STATIONARITY_Z,
        STATIONARITY_P_VALUE,
        STATIONARITY_Z_THRESHOLD,
        STATIONARITY_VERDICT,
        STATIONARITY_TAU_INT,
        STATIONARITY_WINDOW,
        STATIONARITY_WINDOW_FOUND,
        STATIONARITY_Q_SAT_ERR_IAT,
        STATIONARITY_METHOD,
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

// The bed the run ended with (sediment_core::BedState): what a run continued from this job
// starts from (`sweep single --start-from`, continuation sweeps). Exact f64s, one entry per
// grain id. Optional, so the group may be absent: job files written before it still
// validate and read, they only cannot be continued.
/// Centre x (l0) in [0, width), per grain.
pub const FINAL_STATE_X: Object = opt("x", F64s);
/// Centre height (l0), per grain.
pub const FINAL_STATE_Y: Object = opt("y", F64s);
/// Horizontal velocity (l0/t0), per grain.
pub const FINAL_STATE_VX: Object = opt("vx", F64s);
/// Vertical velocity (l0/t0), per grain.
pub const FINAL_STATE_VY: Object = opt("vy", F64s);
/// Radius (l0), per grain.
pub const FINAL_STATE_RADIUS: Object = opt("radius", F64s);
/// Box width of the run (l0).
pub const FINAL_STATE_WIDTH: Object = opt("width", F64);
/// Box height of the run (l0).
pub const FINAL_STATE_HEIGHT: Object = opt("height", F64);
/// Simulated time the state was taken at (t0): the run's end.
pub const FINAL_STATE_T: Object = opt("t", F64);
/// `final_state`: the grains at the end of the run.
pub const FINAL_STATE: GroupSchema = GroupSchema {
    path: "final_state",
    datasets: &[
        FINAL_STATE_X,
        FINAL_STATE_Y,
        FINAL_STATE_VX,
        FINAL_STATE_VY,
        FINAL_STATE_RADIUS,
    ],
    attrs: &[FINAL_STATE_WIDTH, FINAL_STATE_HEIGHT, FINAL_STATE_T],
};
