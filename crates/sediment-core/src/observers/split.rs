//! The flux split: how q divides between creep and saltation under one criterion, in one
//! shape for every criterion (hops from the bed, contact-free flights, grains faster than
//! the velocity PDF's interior minimum).
//!
//! Owns [`FluxSplit`], [`SplitCriterion`] and the steady statistics every split is read
//! with (the steady mean of a per-sample series, the steady share by number). How each
//! criterion classifies a grain sample is its own module's: [`crate::hops`],
//! [`crate::regimes`] (contact-free flights), [`crate::observe`] (the PDF's minimum).

use super::record::{FromValue, IntoValue, Value};
use crate::observers::steady;
use crate::scenario::SteadyConfig;
use serde::{Deserialize, Serialize};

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

/// The steady means of a split's per-sample series: what every split is read with.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SteadyPart<'a> {
    /// First steady sample (`None`: q has no steady state).
    pub first: Option<usize>,
    /// How the errors are taken.
    pub cfg: &'a SteadyConfig,
}

impl SteadyPart<'_> {
    /// Mean of `x` over the steady part and its batch-means error (NaN, NaN without one).
    pub fn mean(&self, x: &[f64]) -> (f64, f64) {
        self.first
            .and_then(|k| steady::batch_means(&x[k.min(x.len())..], self.cfg.batches as usize))
            .unwrap_or((f64::NAN, f64::NAN))
    }

    /// Σ `num` over the steady part divided by Σ `den` over the same samples: the share of
    /// the moving grains in a class, a ratio of means (NaN without a steady part or
    /// without moving grains).
    pub fn share(&self, num: &[u32], den: &[u32]) -> f64 {
        let Some(k) = self.first else { return f64::NAN };
        let n: u64 = num.iter().skip(k).map(|&x| x as u64).sum();
        let d: u64 = den.iter().skip(k).map(|&x| x as u64).sum();
        if d == 0 {
            f64::NAN
        } else {
            n as f64 / d as f64
        }
    }
}
