//! The `observe` section: which observables a run collects and their parameters (the
//! velocity PDF's bins, the height profiles', the regimes observer's criterion), with their
//! defaults and validation. The observers themselves are [`crate::observe`],
//! [`crate::regimes`] and [`crate::hops`].

use super::{err, finite, positive, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// Observables to collect.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Observe {
    /// Flux time series q(t) = (1/L) Σ v_x. Needed for the steady-state analysis.
    pub flux: bool,
    /// Which velocity of each grain the fluxes (q, its split and its height profile) are
    /// built from ([`crate::displacement`]).
    pub flux_velocity: FluxVelocity,
    /// Kinetic energy per grain over time, split horizontal / vertical.
    pub energy: bool,
    /// Horizontal-velocity PDF over the steady part.
    pub pdf: Option<PdfConfig>,
    /// Height profiles of number density, mean v_x and flux density over the steady part.
    pub profiles: Option<ProfilesConfig>,
    /// Motion regimes (rest, creep, saltation), the flux split, the bed surface and the
    /// top-wall hits ([`crate::regimes`]).
    pub regimes: Option<RegimesConfig>,
    /// Size segregation: mean heights of the large and the small grains and their index
    /// ([`crate::segregation`]).
    pub segregation: bool,
    /// Movie frames of the run's last samples, kept in the output so a report can show the
    /// motion without replaying the job ([`crate::frames`]).
    pub frames: Option<FramesConfig>,
}

/// Which flux split the regime readings lead with ([`crate::regimes`], [`crate::hops`]).
///
/// Both splits are computed in every job whatever this says (their observer is one, fed
/// the same contacts), so a sweep can be read under the other without a rerun; the
/// criterion decides which one movies colour grains by and which one `sweep aggregate`
/// and the report name *the* regime split.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RegimeCriterion {
    /// A hop runs from the bed a grain leaves to the bed it lands on; collisions with
    /// other airborne grains and the top wall do not end it (docs/model.md's reading).
    #[default]
    Hop,
    /// A flight ends at any contact with a grain or the plate (the engine's earlier reading,
    /// an option only; docs/notes/hops.md).
    FreeFlight,
}

impl RegimeCriterion {
    /// The name as written in a scenario (`hop`, `free_flight`).
    pub fn name(self) -> &'static str {
        match self {
            RegimeCriterion::Hop => "hop",
            RegimeCriterion::FreeFlight => "free_flight",
        }
    }
}

/// The movie frames a run keeps ([`crate::frames`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FramesConfig {
    /// Frames kept: the last `count` frames of the run, 1 ..= 2000.
    pub count: u32,
    /// A frame every this many samples, ≥ 1.
    pub every: u32,
}

impl FramesConfig {
    /// Most frames a run keeps (a ring buffer in every checkpoint).
    pub const MAX_COUNT: u32 = 2000;
}

impl Default for FramesConfig {
    /// 120 frames, one per sample: the last 12 t0 of a run at the default sample interval,
    /// an 8-second loop at 15 frames a second, and 13 bytes a grain a frame (x, y, flux
    /// velocity as f32 and a class byte): 580 kB for the standard bed's 372 grains.
    fn default() -> Self {
        FramesConfig {
            count: 120,
            every: 1,
        }
    }
}

/// Which velocity of a grain a sample's fluxes use (why: [`crate::displacement`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FluxVelocity {
    /// Its net displacement over the sample interval divided by the interval: the exact
    /// time average of v_x, unbiased on a bed that its contacts hold.
    #[default]
    IntervalMean,
    /// Its v_x at the sample instant: the engine's earlier reading, which carries half a drag
    /// kick on a held bed, a spurious flux where the bed rests (docs/notes/flux-reading.md).
    Instant,
}

/// Parameters of the regimes observer (criterion in [`crate::regimes`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RegimesConfig {
    /// Speed (l0/t0) below which a grain counts as at rest at a sample, > 0.
    pub rest_speed: f64,
    /// The bed surface is where the area fraction falls to this fraction of its interior
    /// value, in (0, 1).
    pub surface_fraction: f64,
    /// A flight is saltation if its apex (centre height) lies more than this many mean
    /// diameters above the bed surface, > 0; a hop ([`crate::hops`]) if its apex lies that
    /// much above its take-off height.
    pub saltation_height: f64,
    /// A grain is in the bed while its last bed contact is less than this long ago (t0, >
    /// 0): the hop criterion's line between lasting contact and flight ([`crate::hops`]).
    pub bed_contact_time: f64,
    /// A grain faster than this (l0/t0) is not part of the bed, however recently it
    /// touched it, > 0 ([`crate::hops`]).
    pub bed_speed: f64,
    /// The split the regime readings lead with (both are always computed).
    pub criterion: RegimeCriterion,
    /// What a hop's apex is measured from to call it saltation ([`crate::hops`]).
    pub hop_reference: HopReference,
}

/// The height a hop must rise `saltation_height` mean diameters above to be saltation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HopReference {
    /// The grain's centre height at the bed contact that began the hop: the local top of
    /// the bed it left, defined by the grains' state (docs/notes/hops.md says why).
    #[default]
    TakeOff,
    /// The bed surface y_s of the packing fraction at the sample before the hop ends: the
    /// contact-free split's reference, kept to measure what it does to the hop split.
    BedSurface,
}

impl RegimesConfig {
    /// Default of [`RegimesConfig::bed_contact_time`] (t0): a free flight that short rises
    /// at most g·τ²/8 = 0.015 l0 (3 % of a small diameter), a hop one small diameter high
    /// lasts 2√(2d/g) = 0.58 t0, and a grain resting or rolling touches the grains under
    /// it far more often (a resting bed about every t_c).
    pub const DEFAULT_BED_CONTACT_TIME: f64 = 0.1;

    /// Default of [`RegimesConfig::bed_speed`] (l0/t0): launched straight up, a grain that
    /// fast rises v²/2g = 0.04 l0 (8 % of a small diameter), and a creeping grain at that
    /// speed rolls two diameters per t0.
    pub const DEFAULT_BED_SPEED: f64 = 1.0;
}

/// Bins of the velocity PDF.
///
/// Put a bin's centre, not an edge, at v_x = 0 (v_min an odd multiple of half the bin
/// width, as in the default): a grain held at rest by its contacts is sampled with a
/// residual speed of a few 0.01 l0/t0 of either sign (the half drag kick, the rattle), and
/// a sleeping one at exactly 0, so with an edge at 0 the resting peak splits between two
/// bins by that sign (docs/notes/sleeping.md, *Stillness, continued*, measured it) and two
/// runs of one resting bed differ in their PDF.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PdfConfig {
    /// Number of velocity bins, ≥ 1.
    pub bins: u32,
    /// Lower edge of the first bin (l0/t0).
    pub v_min: f64,
    /// Upper edge of the last bin (l0/t0), > v_min. Velocities outside are counted in
    /// the under/overflow counters, not in the density.
    pub v_max: f64,
    /// Number of equal height bins over [0, h] (1 = no height resolution).
    pub height_bins: u32,
}

/// Bins of the height profiles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProfilesConfig {
    /// Number of equal height bins over [0, h], ≥ 1.
    pub bins: u32,
}

impl Default for Observe {
    fn default() -> Self {
        Observe {
            flux: true,
            flux_velocity: FluxVelocity::IntervalMean,
            energy: true,
            pdf: Some(PdfConfig::default()),
            profiles: Some(ProfilesConfig::default()),
            regimes: Some(RegimesConfig::default()),
            segregation: true,
            frames: Some(FramesConfig::default()),
        }
    }
}

impl Default for RegimesConfig {
    fn default() -> Self {
        RegimesConfig {
            rest_speed: 0.05,
            surface_fraction: 0.5,
            saltation_height: 2.0,
            bed_contact_time: RegimesConfig::DEFAULT_BED_CONTACT_TIME,
            bed_speed: RegimesConfig::DEFAULT_BED_SPEED,
            criterion: RegimeCriterion::Hop,
            hop_reference: HopReference::TakeOff,
        }
    }
}

impl Default for PdfConfig {
    fn default() -> Self {
        PdfConfig {
            bins: 80,
            v_min: -2.125,
            v_max: 17.875,
            height_bins: 1,
        }
    }
}

impl Default for ProfilesConfig {
    fn default() -> Self {
        ProfilesConfig { bins: 64 }
    }
}

impl Scenario {
    pub(super) fn validate_observe(&self) -> Result<(), ScenarioError> {
        if let Some(p) = &self.observe.pdf {
            if p.bins < 1 {
                return Err(err("observe.pdf.bins", p.bins, ">= 1".into()));
            }
            if p.height_bins < 1 {
                return Err(err("observe.pdf.height_bins", p.height_bins, ">= 1".into()));
            }
            finite("observe.pdf.v_min", p.v_min)?;
            finite("observe.pdf.v_max", p.v_max)?;
            if p.v_max <= p.v_min {
                return Err(err(
                    "observe.pdf.v_max",
                    p.v_max,
                    format!("> observe.pdf.v_min = {}", p.v_min),
                ));
            }
        }
        if let Some(p) = &self.observe.profiles {
            if p.bins < 1 {
                return Err(err("observe.profiles.bins", p.bins, ">= 1".into()));
            }
        }
        if let Some(r) = &self.observe.regimes {
            positive("observe.regimes.rest_speed", r.rest_speed)?;
            let f = r.surface_fraction;
            if !(f.is_finite() && f > 0.0 && f < 1.0) {
                return Err(err(
                    "observe.regimes.surface_fraction",
                    f,
                    "in (0, 1)".into(),
                ));
            }
            positive("observe.regimes.saltation_height", r.saltation_height)?;
            positive("observe.regimes.bed_contact_time", r.bed_contact_time)?;
            positive("observe.regimes.bed_speed", r.bed_speed)?;
        }
        if let Some(f) = &self.observe.frames {
            if !(1..=FramesConfig::MAX_COUNT).contains(&f.count) {
                return Err(err(
                    "observe.frames.count",
                    f.count,
                    format!("in 1 ..= {}", FramesConfig::MAX_COUNT),
                ));
            }
            if f.every < 1 {
                return Err(err("observe.frames.every", f.every, ">= 1".into()));
            }
        }
        Ok(())
    }
}
