//! What a finished (or checkpointed) run hands back: time series, histograms, profiles,
//! counters and the steady-state summary.
//!
//! Plain data with units in the field docs. Collection lives in [`crate::observe`], the
//! steady-state analysis in [`crate::steady`], the stop rule in [`crate::stopping`]; this
//! module only defines the shapes.

use crate::observers::record::{FromValue, IntoValue, Value};
use serde::{Deserialize, Serialize};

/// Flux time series q(t) = (1/L) Σ_i ū_x,i (l0²/t0 per unit width, i.e. l0/t0 × grains/l0),
/// ū_x,i grain i's mean v_x over the interval ending at t (`observe.flux_velocity`;
/// [`crate::displacement`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FluxSeries {
    /// Sample instants (t0).
    pub t: Vec<f64>,
    /// Flux at each instant.
    pub q: Vec<f64>,
}

crate::record_fields!(FluxSeries { t, q });

/// Kinetic energy per grain over time, split by component (l0²/t0², mass 1).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergySeries {
    /// Sample instants (t0).
    pub t: Vec<f64>,
    /// (1/N) Σ v_x²/2.
    pub kx: Vec<f64>,
    /// (1/N) Σ v_y²/2.
    pub ky: Vec<f64>,
}

crate::record_fields!(EnergySeries { t, kx, ky });

/// Normalised histogram of horizontal grain velocities over the steady part.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct VelocityPdf {
    /// Velocity bin edges (l0/t0), `bins + 1` values.
    pub v_edges: Vec<f64>,
    /// Height bin edges (l0), `height_bins + 1` values over [0, h].
    pub height_edges: Vec<f64>,
    /// Probability density (t0/l0), row-major `height_bins × bins`. Each height row
    /// integrates to the fraction of in-range grain samples in that height bin, so the
    /// whole array integrates to 1 over velocity (0 if no sample fell in range).
    pub density: Vec<f64>,
    /// Grain samples with v_x below the first edge.
    pub underflow: u64,
    /// Grain samples with v_x at or above the last edge.
    pub overflow: u64,
    /// Number of samples (instants) that were averaged.
    pub samples: u64,
}

/// Height profiles averaged over the steady part.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct HeightProfiles {
    /// Bin edges (l0), `bins + 1` values over [0, h].
    pub y_edges: Vec<f64>,
    /// Number density of grain centres (grains / l0²).
    pub density: Vec<f64>,
    /// Mean horizontal flux velocity ū_x (as for q) of the grains in the bin (l0/t0); NaN where the bin was
    /// always empty.
    pub mean_vx: Vec<f64>,
    /// Flux density Σ ū_x / (L Δy) (1/t0); integrates over y to the mean flux q.
    pub flux: Vec<f64>,
    /// Number density of the large grains' centres (grains / l0²); size classes as in
    /// [`crate::segregation`]. `density_large + density_small = density`.
    #[serde(default)]
    pub density_large: Vec<f64>,
    /// Number density of the small grains' centres (grains / l0²).
    #[serde(default)]
    pub density_small: Vec<f64>,
    /// Number of samples (instants) that were averaged.
    pub samples: u64,
}

crate::record_fields!(HeightProfiles {
    y_edges,
    density,
    mean_vx,
    flux,
    density_large,
    density_small,
    samples,
});

/// Motion regimes ([`crate::regimes`]): the bed surface, the top-wall hits and the flux
/// split under each criterion, one value per flux sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegimeSeries {
    /// Sample instants (t0), the same as the flux series'.
    pub t: Vec<f64>,
    /// Bed surface y_s (l0) at each sample.
    pub bed_surface: Vec<f64>,
    /// Top-wall (fluid-surface) hits per t0, all grains, over the sample interval ending at
    /// each sample (0 at t = 0).
    pub top_hits: Vec<f64>,
    /// Top-wall hits per t0 over q's steady part (NaN without a steady state).
    pub top_hits_per_t0: f64,
    /// The criterion the regime readings lead with (`hop`, `free_flight`; `off`).
    pub lead_criterion: String,
    /// The split by hops from the bed ([`crate::hops`]).
    pub hop: FluxSplit,
    /// The split by contact-free flights.
    pub free_flight: FluxSplit,
    /// The split at the steady velocity PDF's interior minimum.
    pub pdf: FluxSplit,
}

/// The common part only: each split is its own record ([`FluxSplit`]), stored in a group of
/// its own.
impl crate::observers::record::Record for RegimeSeries {
    fn fields(&self) -> crate::observers::record::Fields {
        use crate::observers::record::IntoValue;
        vec![
            ("t", self.t.clone().into_value()),
            ("bed_surface", self.bed_surface.clone().into_value()),
            ("top_hits", self.top_hits.clone().into_value()),
            ("top_hits_per_t0", self.top_hits_per_t0.into_value()),
            ("lead_criterion", self.lead_criterion.clone().into_value()),
        ]
    }

    /// The common part, with every split empty ([`RegimeSeries::off`]'s).
    fn from_fields(
        map: &crate::observers::record::FieldMap,
    ) -> Result<Self, crate::observers::record::RecordError> {
        Ok(RegimeSeries {
            t: map.get("t")?,
            bed_surface: map.get("bed_surface")?,
            top_hits: map.get("top_hits")?,
            top_hits_per_t0: map.get("top_hits_per_t0")?,
            lead_criterion: map.get("lead_criterion")?,
            ..RegimeSeries::off()
        })
    }
}

impl RegimeSeries {
    /// The regimes observer switched off: empty series, NaN values, `off` in words.
    pub fn off() -> Self {
        let off = "off (observe.regimes = null)";
        RegimeSeries {
            t: Vec::new(),
            bed_surface: Vec::new(),
            top_hits: Vec::new(),
            top_hits_per_t0: f64::NAN,
            lead_criterion: "off".into(),
            hop: FluxSplit::none(off),
            free_flight: FluxSplit::none(off),
            pdf: FluxSplit::none(off),
        }
    }

    /// The split under criterion `c`.
    pub fn split(&self, c: SplitCriterion) -> &FluxSplit {
        match c {
            SplitCriterion::Hop => &self.hop,
            SplitCriterion::FreeFlight => &self.free_flight,
            SplitCriterion::Pdf => &self.pdf,
        }
    }

    /// Mutable access to the split under criterion `c`.
    pub fn split_mut(&mut self, c: SplitCriterion) -> &mut FluxSplit {
        match c {
            SplitCriterion::Hop => &mut self.hop,
            SplitCriterion::FreeFlight => &mut self.free_flight,
            SplitCriterion::Pdf => &mut self.pdf,
        }
    }
}

/// A criterion that splits the flux, in the order files and tables list them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SplitCriterion {
    /// Hops from the bed ([`crate::hops`]): docs/model.md's reading.
    Hop,
    /// Contact-free flights, between any two contacts ([`crate::regimes`]).
    FreeFlight,
    /// Faster than the steady velocity PDF's interior minimum ([`crate::observe`]).
    Pdf,
}

impl SplitCriterion {
    /// Every criterion, in file order.
    pub const ALL: [SplitCriterion; 3] = [
        SplitCriterion::Hop,
        SplitCriterion::FreeFlight,
        SplitCriterion::Pdf,
    ];

    /// The name in files and scenarios (`hop`, `free_flight`, `pdf`).
    pub fn name(self) -> &'static str {
        match self {
            SplitCriterion::Hop => "hop",
            SplitCriterion::FreeFlight => "free_flight",
            SplitCriterion::Pdf => "pdf",
        }
    }

    /// Its place in [`SplitCriterion::ALL`]: the index of per-criterion arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The criterion named `name`, if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// The flux split under one criterion. Per-sample series are empty for a split that has
/// none (the PDF split is made from the steady histogram only); steady values are NaN
/// without a steady part. q_creep + q_saltation = q at every sample, and the steady means
/// add up to q_sat.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FluxSplit {
    /// The criterion in words, with its parameters.
    pub definition: String,
    /// Flux carried by resting and creeping grains, per sample (l0²/t0).
    pub q_creep: Vec<f64>,
    /// Flux carried by saltating grains, per sample (l0²/t0).
    pub q_saltation: Vec<f64>,
    /// Fraction of the grains at rest, per sample.
    pub frac_rest: Vec<f64>,
    /// Fraction of the grains creeping, per sample.
    pub frac_creep: Vec<f64>,
    /// Fraction of the grains saltating, per sample.
    pub frac_saltation: Vec<f64>,
    /// Mean of q_creep over q's steady part (l0²/t0).
    pub q_creep_sat: f64,
    /// Its batch-means standard error (NaN where the split has no per-sample series).
    pub q_creep_sat_stderr: f64,
    /// Mean of q_saltation over q's steady part (l0²/t0).
    pub q_saltation_sat: f64,
    /// Its batch-means standard error.
    pub q_saltation_sat_stderr: f64,
    /// Steady share of the moving grains in saltation: Σ saltating / Σ moving grain samples
    /// over q's steady part.
    pub saltating_share: f64,
    /// Flights (hops, contact-free flights) classified as creep over the run, open ones at
    /// the end included (0: the split has no flights).
    pub flights_creep: u64,
    /// Flights classified as saltation.
    pub flights_saltation: u64,
    /// Of both, flights still open at the end, classified from the apex reached so far.
    pub flights_open_at_end: u64,
    /// Steady number density (grains per l0²) of resting grains per height bin of the
    /// height profiles; empty where the split does not keep it.
    pub density_rest: Vec<f64>,
    /// The same for creeping grains.
    pub density_creep: Vec<f64>,
    /// The same for saltating grains.
    pub density_saltation: Vec<f64>,
    /// The velocity (l0/t0) that separates creep from saltation, where the split is by
    /// velocity (the PDF's interior minimum, bin centre); NaN otherwise, or where the PDF
    /// has no minimum.
    pub split_velocity: f64,
}

crate::record_fields!(FluxSplit {
    definition,
    q_creep,
    q_saltation,
    frac_rest,
    frac_creep,
    frac_saltation,
    q_creep_sat,
    q_creep_sat_stderr,
    q_saltation_sat,
    q_saltation_sat_stderr,
    saltating_share,
    flights_creep,
    flights_saltation,
    flights_open_at_end,
    density_rest,
    density_creep,
    density_saltation,
    split_velocity,
});

impl FluxSplit {
    /// No split: empty series, NaN values, `definition` in words.
    pub fn none(definition: &str) -> Self {
        FluxSplit {
            definition: definition.to_string(),
            q_creep: Vec::new(),
            q_saltation: Vec::new(),
            frac_rest: Vec::new(),
            frac_creep: Vec::new(),
            frac_saltation: Vec::new(),
            q_creep_sat: f64::NAN,
            q_creep_sat_stderr: f64::NAN,
            q_saltation_sat: f64::NAN,
            q_saltation_sat_stderr: f64::NAN,
            saltating_share: f64::NAN,
            flights_creep: 0,
            flights_saltation: 0,
            flights_open_at_end: 0,
            density_rest: Vec::new(),
            density_creep: Vec::new(),
            density_saltation: Vec::new(),
            split_velocity: f64::NAN,
        }
    }
}

impl IntoValue for SplitCriterion {
    fn into_value(self) -> Value {
        Value::Str(self.name().to_string())
    }
}

impl FromValue for SplitCriterion {
    const KIND: &'static str = "str";
    fn from_value(v: &Value) -> Option<Self> {
        match v {
            Value::Str(s) => SplitCriterion::from_name(s),
            _ => None,
        }
    }
}

/// τ_g(y) over the steady part.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GrainStress {
    /// Height bin edges (l0), `bins + 1` values over [0, h] (the height profiles' bins).
    pub y_edges: Vec<f64>,
    /// τ_g at each bin's lower edge (l0/t0², force per unit width with unit mass): Σ over
    /// the grains with centre at or above `y_edges[b]` of their drag force, / L. `tau[0]`
    /// is the drag on every grain per unit width.
    pub tau: Vec<f64>,
    /// Its batch-means standard error per bin (NaN with fewer than two batches).
    pub tau_stderr: Vec<f64>,
    /// Simulated time the average covers (t0).
    pub duration: f64,
    /// The definition in words.
    pub definition: String,
}

crate::record_fields!(GrainStress {
    y_edges,
    tau,
    tau_stderr,
    duration,
    definition,
});

/// The fluid under feedback over the steady part ([`crate::observers::fluid`]): its
/// profile and stress at the height profiles' bin edges above y0, and what it does at the
/// bed surface. Absent with feedback off.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FluidFeedback {
    /// Heights (l0): the height profiles' bin edges above y0.
    pub y: Vec<f64>,
    /// Mean fed-back fluid speed u_f at each height (l0/t0).
    pub u: Vec<f64>,
    /// Its batch-means standard error (NaN with fewer than two batches).
    pub u_stderr: Vec<f64>,
    /// The fixed (source's) profile at each height (l0/t0).
    pub u_fixed: Vec<f64>,
    /// The stress that drives the fluid, τ(y) (grain masses / t0²; log: ρ_f u*², parabolic:
    /// ρ_f ν_f u* (h − y)).
    pub tau: Vec<f64>,
    /// Mean stress the fluid carries, τ_f = τ − τ_g within [0, τ] (as `tau`).
    pub tau_f: Vec<f64>,
    /// Its batch-means standard error.
    pub tau_f_stderr: Vec<f64>,
    /// Mean bed surface y_s (l0).
    pub surface_height: f64,
    /// Its batch-means standard error.
    pub surface_height_stderr: f64,
    /// Mean fluid speed at the bed surface, u_f(y_s) (l0/t0).
    pub surface_u: f64,
    /// Its batch-means standard error.
    pub surface_u_stderr: f64,
    /// Mean speed of the fixed profile at the same surface heights (l0/t0).
    pub surface_u_fixed: f64,
    /// Mean share of the driving stress the grains carry at the surface,
    /// 1 − τ_f(y_s)/τ(y_s), in [0, 1].
    pub grain_share: f64,
    /// Its batch-means standard error.
    pub grain_share_stderr: f64,
    /// ρ_f/ρ_p in force (ρ_p: the small grain's 2-D density).
    pub density_ratio: f64,
    /// ρ_f, grain masses per l0².
    pub fluid_density: f64,
    /// The quadratic drag law's C_D = `drag.cd_rho` / (ρ_f/ρ_p); NaN under the other laws.
    pub drag_coefficient: f64,
    /// T_f, the fluid's response time (t0).
    pub response_time: f64,
    /// Δy, the column's height resolution (l0).
    pub resolution: f64,
    /// Simulated time the averages cover (t0).
    pub duration: f64,
    /// The definition in words.
    pub definition: String,
}

crate::record_fields!(FluidFeedback {
    y,
    u,
    u_stderr,
    u_fixed,
    tau,
    tau_f,
    tau_f_stderr,
    surface_height,
    surface_height_stderr,
    surface_u,
    surface_u_stderr,
    surface_u_fixed,
    grain_share,
    grain_share_stderr,
    density_ratio,
    fluid_density,
    drag_coefficient,
    response_time,
    resolution,
    duration,
    definition,
});

/// Movie frames of the run's last samples ([`crate::frames`]). Per-grain arrays are
/// frames × grains, row-major, grains by id.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct MovieFrames {
    /// Frame instants (t0): sample instants of the run.
    pub t: Vec<f64>,
    /// Sample index of each frame (its q is `flux.q[sample]`).
    pub sample: Vec<u64>,
    /// Box width (l0): Σ u / width of a frame is q at its instant.
    pub width: f64,
    /// Grain radii (l0), by id.
    pub radius: Vec<f64>,
    /// Centre x in [0, width) (l0).
    pub x: Vec<f32>,
    /// Centre height (l0).
    pub y: Vec<f32>,
    /// Flux velocity of the sample (l0/t0): what q sums.
    pub u: Vec<f32>,
    /// Regime class under the lead criterion ([`crate::observers::frames::FrameClass`] as a byte).
    pub class: Vec<u8>,
    /// Bed surface y_s per frame (l0; NaN without the regimes observer).
    pub bed_surface: Vec<f64>,
    /// The criterion the classes follow (`hop`, `free_flight`, `none`).
    pub criterion: String,
}

impl MovieFrames {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether no frame was kept.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// Number of grains per frame.
    pub fn grains(&self) -> usize {
        self.radius.len()
    }

    /// q at frame `f` from its grains' flux velocities (l0²/t0).
    pub fn q(&self, f: usize) -> f64 {
        let n = self.grains();
        self.u[f * n..(f + 1) * n]
            .iter()
            .map(|&u| u as f64)
            .sum::<f64>()
            / self.width
    }
}

/// Size segregation over time ([`crate::segregation`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SegregationSeries {
    /// Sample instants (t0).
    pub t: Vec<f64>,
    /// Mean centre height of the large grains (l0); NaN if there are none.
    pub mean_height_large: Vec<f64>,
    /// Mean centre height of the small grains (l0).
    pub mean_height_small: Vec<f64>,
    /// Segregation index (ȳ_large − ȳ_small) / d_mean.
    pub index: Vec<f64>,
    /// Steady value of the index (its own MSER cut, batch means); NaN if none.
    pub index_sat: f64,
    /// Its batch-means standard error.
    pub index_sat_stderr: f64,
    /// End of the index's transient (t0): how long the bed took to reach its steady
    /// segregation.
    pub index_transient_length: f64,
    /// The definition in words.
    pub definition: String,
}

crate::record_fields!(SegregationSeries {
    t,
    mean_height_large,
    mean_height_small,
    index,
    index_sat,
    index_sat_stderr,
    index_transient_length,
    definition,
});

impl SegregationSeries {
    /// The observer switched off: empty series, NaN values, `off` in words.
    pub fn off() -> Self {
        SegregationSeries {
            index_sat: f64::NAN,
            index_sat_stderr: f64::NAN,
            index_transient_length: f64::NAN,
            definition: "off (observe.segregation = false)".into(),
            ..SegregationSeries::default()
        }
    }
}

/// The saturated flux and where the transient ends.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyState {
    /// Mean flux after the transient.
    pub q_sat: f64,
    /// Its standard error, accounting for correlation (batch means).
    pub q_sat_stderr: f64,
    /// Time at which the transient ends (t0), measured from t = 0.
    pub transient_length: f64,
    /// Index of the first steady sample in the series.
    pub first_steady_sample: usize,
    /// Description of the rule, e.g. `MSER-5 truncation; batch means (20 batches)`.
    pub method: String,
}

/// Whether the steady part is steady: the split-window drift test of q(t) after the MSER
/// cut, and the error of q_sat from q's integrated autocorrelation time
/// ([`crate::stationarity`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stationarity {
    /// Mean q over the first third of the steady part.
    pub mean_first: f64,
    /// Mean q over the last third of the steady part.
    pub mean_last: f64,
    /// `mean_last − mean_first`.
    pub difference: f64,
    /// Its error from the long-run variance about the thirds' means.
    pub difference_err: f64,
    /// `difference / difference_err`.
    pub z: f64,
    /// Two-sided normal tail of `z`.
    pub p_value: f64,
    /// The verdict's threshold on |z| (`steady.drift_z`).
    pub z_threshold: f64,
    /// The verdict: |z| ≤ `z_threshold`.
    pub steady: bool,
    /// Integrated autocorrelation time of q over the steady part (t0).
    pub tau_int: f64,
    /// Sokal's window (t0).
    pub window: f64,
    /// Whether the window was found below its cap (false: τ_int is a lower bound).
    pub window_found: bool,
    /// The error of the steady mean from τ_int: √(σ² τ_int / n).
    pub q_sat_err_iat: f64,
    /// Index of the first steady sample (the MSER cut).
    pub first_steady_sample: usize,
    /// The test in words, with its threshold.
    pub method: String,
}

impl Stationarity {
    /// `steady` or `drifting`.
    pub fn verdict(&self) -> &'static str {
        if self.steady {
            "steady"
        } else {
            "drifting"
        }
    }
}

/// Which rule ended a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// The run reached `run.t_end`: a fixed-length run, or the adaptive rule's target was
    /// still unmet at the last check (at `run.t_end`).
    MaxTime,
    /// The adaptive rule: stderr of q_sat ≤ `stop.target_rel_err` · |q_sat|.
    RelErr,
    /// The adaptive rule's absolute floor: stderr ≤ `stop.abs_err` (relative target unmet,
    /// typically q_sat ≈ 0).
    AbsErr,
}

impl StopReason {
    /// The name used in files (`max_time`, `rel_err`, `abs_err`).
    pub fn name(self) -> &'static str {
        match self {
            StopReason::MaxTime => "max_time",
            StopReason::RelErr => "rel_err",
            StopReason::AbsErr => "abs_err",
        }
    }
}

/// How a run ended (decided by [`crate::stopping`]), in [`RunOutput::stop`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StopRecord {
    /// The rule that ended the run.
    pub reason: StopReason,
    /// Simulated time at which the run ended (t0); equals [`RunOutput::t_end`].
    pub t_stop: f64,
    /// The maximum run length `run.t_end` (t0).
    pub t_max: f64,
    /// Whether the adaptive rule was on.
    pub adaptive: bool,
    /// The rule in words, with its parameters.
    pub rule: String,
}

impl StopRecord {
    /// True if the adaptive rule ended the run (its target was met).
    pub fn converged(&self) -> bool {
        self.reason != StopReason::MaxTime
    }

    /// One line for people: `converged (rel_err) at t = 35.2 of at most 100`.
    pub fn summary(&self) -> String {
        match (self.reason, self.adaptive) {
            (StopReason::MaxTime, false) => format!("fixed length t = {}", self.t_stop),
            (StopReason::MaxTime, true) => {
                format!("target not met by run.t_end = {}", self.t_max)
            }
            (r, _) => format!(
                "converged ({}) at t = {} of at most {}",
                r.name(),
                self.t_stop,
                self.t_max
            ),
        }
    }
}

/// Event and work counters: what the engine spent its time on.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    /// Grain–grain collisions executed.
    pub pair_collisions: u64,
    /// Of these, collisions made elastic by the TC model.
    pub tc_elastic: u64,
    /// Bottom-plate contacts.
    pub plate_contacts: u64,
    /// Fluid-surface contacts.
    pub surface_contacts: u64,
    /// Cell-list crossings.
    pub cell_crossings: u64,
    /// Queue entries found stale (partner changed) and re-predicted.
    pub stale_events: u64,
    /// Drag kick instants.
    pub kicks: u64,
    /// Grain velocity updates by drag (grains below y0 are not touched).
    pub grains_kicked: u64,
    /// Observable samples taken.
    pub samples: u64,
    /// Sync points: all grains brought to a common time and the queue rebuilt.
    pub rebuilds: u64,
    /// Bounces of flying grains off sleepers (immovable disks).
    #[serde(default)]
    pub sleeper_bounces: u64,
    /// Grains put to sleep.
    #[serde(default)]
    pub falls_asleep: u64,
    /// Sleepers woken (by an impact or a moving neighbour).
    #[serde(default)]
    pub wakes: u64,
    /// Σ over sync points of the number of sleepers: divided by `rebuilds` and N, the mean
    /// fraction of the bed that did no work.
    #[serde(default)]
    pub sleeper_syncs: u64,
}

impl Counters {
    /// Events popped from the queue (collisions, contacts, crossings, stale entries).
    pub fn events(&self) -> u64 {
        self.pair_collisions
            + self.sleeper_bounces
            + self.plate_contacts
            + self.surface_contacts
            + self.cell_crossings
            + self.stale_events
    }
}

/// Everything a run produced. Observables not asked for in the scenario are `None`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutput {
    /// Number of grains.
    pub n_grains: usize,
    /// Simulated time reached (t0).
    pub t_end: f64,
    /// q(t), if `observe.flux`.
    pub flux: Option<FluxSeries>,
    /// Kinetic energy series, if `observe.energy`.
    pub energy: Option<EnergySeries>,
    /// Velocity PDF over the steady part (the whole run if no steady state was found).
    pub pdf: Option<VelocityPdf>,
    /// Height profiles over the steady part (the whole run if no steady state was found).
    pub profiles: Option<HeightProfiles>,
    /// Steady-state summary from q(t); `None` if the flux was not collected or the series is
    /// too short to analyse.
    pub steady: Option<SteadyState>,
    /// The stationarity test of q's steady part; `None` where `steady` is, or when the
    /// steady part is shorter than 30 samples.
    #[serde(default)]
    pub stationarity: Option<Stationarity>,
    /// Motion regimes and the flux split, if `observe.regimes`.
    #[serde(default)]
    pub regimes: Option<RegimeSeries>,
    /// Size segregation, if `observe.segregation`.
    #[serde(default)]
    pub segregation: Option<SegregationSeries>,
    /// The grain-borne shear stress profile τ_g(y), if `observe.profiles`.
    #[serde(default)]
    pub grain_stress: Option<GrainStress>,
    /// The fluid under feedback, with `fluid.feedback` and `observe.profiles`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fluid: Option<FluidFeedback>,
    /// Movie frames of the last samples, if `observe.frames`.
    #[serde(default)]
    pub frames: Option<MovieFrames>,
    /// Which rule ended the run, and when.
    pub stop: StopRecord,
    /// Work counters.
    pub counters: Counters,
}
