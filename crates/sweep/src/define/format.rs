//! The sweep definition's JSON format (`sweeps/*.json`): its types, defaults and limits,
//! the error type every check reports through (naming the field), and parsing text or a
//! file into an expanded definition.
//!
//! Owns what a definition may say. What it means is [`super::expand`]'s (jobs), whether
//! it is consistent is [`super::validate`]'s, [`super::fit_ranges`]'s,
//! [`super::bursts`]'s and [`super::bed_age`]'s, and what identifies it is [`super::identity`]'s. Touches no file
//! but the definition it is asked to read.

use super::bed_age::BedAge;
use super::bursts::BurstRule;
use super::canonical::deep_merge;
use super::continuation::Continuation;
use sediment_core::Numerics;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::collections::BTreeMap;
use thiserror::Error;

/// Default wall-clock interval between checkpoints (s).
pub const DEFAULT_CHECKPOINT_SECONDS: f64 = 180.0;

/// Most jobs one definition may expand into: far above any real sweep (the shipped ones
/// have under 100), low enough that a mistyped `seeds` fails at once instead of
/// expanding for minutes.
pub const MAX_JOBS: usize = 100_000;

/// Fields the grid itself sets; a definition may not set them in `base` or `vary`.
/// The largest definition file read (bytes): the shipped ones are under 10 kB.
pub const MAX_DEFINITION_BYTES: u64 = 1 << 20;

/// The longest `name` (characters): it becomes a directory name.
pub const MAX_NAME_CHARS: usize = 64;

/// The longest `description` (characters): it is copied into every `sweep.json` and report.
pub const MAX_DESCRIPTION_CHARS: usize = 4096;

pub(super) const GRID_FIELDS: [&str; 3] = ["fluid.profile", "fluid.u_star", "run.seed"];

/// A sweep definition as written in `sweeps/*.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepDef {
    /// Short name: letters, digits, `-` and `_`; the default output is `results/<name>`.
    pub name: String,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The sweep seed from which every job's engine seed is derived.
    pub seed: u64,
    /// Number of replicas (seed indices 0 .. seeds−1) per grid point.
    pub seeds: u32,
    /// Wall seconds between checkpoints of a running job (default 180).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checkpoint_seconds: Option<f64>,
    /// The numerics preset every job starts from (default `production`); `base`, the
    /// profiles' `base` and `vary` go over it.
    #[serde(default)]
    pub numerics: Numerics,
    /// Scenario overrides shared by every job (any engine field, nested as in a scenario).
    #[serde(default)]
    pub base: Map<String, Value>,
    /// Per profile (`log`, `parabolic`): its u* list and optional overrides.
    pub profiles: BTreeMap<String, ProfileGrid>,
    /// Optional lists over other scenario fields, by dotted path (`"box.width": [16, 32]`).
    #[serde(default)]
    pub vary: BTreeMap<String, Vec<Value>>,
    /// How the `vary` lists combine (default: every combination). Left out of the
    /// serialised form at its default, so definitions without it keep their fingerprint.
    #[serde(default, skip_serializing_if = "VaryMode::is_product")]
    pub vary_mode: VaryMode,
    /// Optional u* range per flux law (`"cubic": {"u_star_max": 1}`) for every profile;
    /// a profile's own `fits` overrides it law by law. Left out of the serialised form
    /// when empty, so definitions without it keep their fingerprint.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub fits: BTreeMap<String, FitRange>,
    /// The rule bursts in q(t) are found by at aggregation (analysis only, no job
    /// parameter). Left out of the serialised form at its default, so definitions without
    /// it keep their fingerprint.
    #[serde(default, skip_serializing_if = "BurstRule::is_default")]
    pub bursts: BurstRule,
    /// Optional windows of bed age q, segregation and packing are read over at
    /// aggregation ([`super::bed_age`]; analysis only, no job parameter). Left out of the
    /// serialised form when absent, so definitions without it keep their fingerprint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bed_age: Option<BedAge>,
    /// Optional continuation: each seed's jobs form a chain over u*, each link starting
    /// from its predecessor's final bed ([`super::continuation`]). Left out of the
    /// serialised form when absent, so definitions without it keep their fingerprint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub continuation: Option<Continuation>,
}

impl SweepDef {
    /// Replicas per grid point of `grid`: its own `seeds`, else the sweep's.
    pub fn seeds_of(&self, grid: &ProfileGrid) -> u32 {
        grid.seeds.unwrap_or(self.seeds)
    }
}

/// How a definition's `vary` lists combine into ensembles.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VaryMode {
    /// Every combination of every list (the grid is multiplied by the lists' product).
    #[default]
    Product,
    /// The base, plus one ensemble per listed value with every other field at the base: a
    /// sensitivity study, one choice at a time. A value that leaves the scenario equal to
    /// the base's is the base ensemble itself and adds no jobs.
    OneAtATime,
}

impl VaryMode {
    pub(super) fn is_product(&self) -> bool {
        *self == VaryMode::Product
    }
}

/// The u* range a law is fitted over (both ends inclusive; a missing end is open).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitRange {
    /// Smallest u* that enters the fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_star_min: Option<f64>,
    /// Largest u* that enters the fit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub u_star_max: Option<f64>,
}

impl FitRange {
    /// Whether `u_star` lies in the range.
    pub fn contains(&self, u_star: f64) -> bool {
        self.u_star_min.is_none_or(|lo| u_star >= lo)
            && self.u_star_max.is_none_or(|hi| u_star <= hi)
    }

    /// The lower end, −∞ when open.
    pub fn lo(&self) -> f64 {
        self.u_star_min.unwrap_or(f64::NEG_INFINITY)
    }

    /// The upper end, +∞ when open.
    pub fn hi(&self) -> f64 {
        self.u_star_max.unwrap_or(f64::INFINITY)
    }
}

/// The grid of one profile.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileGrid {
    /// Shear velocities to run, each finite and ≥ 0, no duplicates.
    pub u_star: Vec<f64>,
    /// Scenario overrides for this profile only, applied after the sweep's `base`.
    #[serde(default)]
    pub base: Map<String, Value>,
    /// Replicas per grid point of this profile, overriding the sweep's `seeds` (seed
    /// indices 0 .. seeds−1, so a profile's first seeds are the same jobs whatever the
    /// count). Left out of the serialised form when absent, so definitions without it
    /// keep their fingerprint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seeds: Option<u32>,
    /// u* ranges of flux laws for this profile, overriding the sweep's `fits` per law.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub fits: BTreeMap<String, FitRange>,
}

/// Why a definition was rejected.
#[derive(Debug, Error)]
pub enum DefError {
    /// Not JSON, or not of the definition's shape (serde names the field and position).
    // Shown in the message, so not also a `source` (it would print twice).
    #[error("sweep definition is not valid: {0}")]
    Parse(serde_json::Error),
    /// A field of the definition has a bad value.
    #[error("sweep field `{field}`: {reason}")]
    Field {
        /// Dotted path inside the definition, e.g. `profiles.log.u_star[2]`.
        field: String,
        /// What is wrong.
        reason: String,
    },
    /// The definition file could not be read.
    #[error("cannot read {}: {error}", path.display())]
    Read {
        /// The file.
        path: std::path::PathBuf,
        /// The error.
        error: std::io::Error,
    },
    /// The definition file was read but is not valid.
    #[error("{}: {error}", path.display())]
    InFile {
        /// The file.
        path: std::path::PathBuf,
        /// What is wrong with it.
        error: Box<DefError>,
    },
}

impl From<serde_json::Error> for DefError {
    fn from(e: serde_json::Error) -> Self {
        DefError::Parse(e)
    }
}

pub(super) fn field_err(field: impl Into<String>, reason: impl Into<String>) -> DefError {
    DefError::Field {
        field: field.into(),
        reason: reason.into(),
    }
}

/// Deserialises a definition from JSON text: its shape only (an unknown field, a wrong
/// type, naming the field); what it means is checked as it expands ([`super::expand`]).
pub fn from_json(text: &str) -> Result<SweepDef, DefError> {
    let shape: Value = serde_json::from_str(text)?;
    if !shape.is_object() {
        let found = match shape {
            Value::Array(_) => "an array",
            Value::String(_) => "a string",
            Value::Number(_) => "a number",
            Value::Bool(_) => "a boolean",
            _ => "null",
        };
        return Err(field_err(
            "(top level)",
            format!(
                "a definition is a JSON object ({{\"name\": ..., \"profiles\": ...}}), not {found}"
            ),
        ));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let def: SweepDef = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let field = e.path().to_string();
        let inner = e.into_inner();
        // A syntax error has no field; a shape error names the one serde stopped at.
        if field == "." || inner.is_syntax() || inner.is_eof() {
            DefError::Parse(inner)
        } else {
            field_err(field, inner.to_string())
        }
    })?;
    de.end()?;
    Ok(def)
}

/// The preset's fields with the definition's `base` merged over them.
pub fn effective_base(def: &SweepDef) -> Map<String, Value> {
    let mut v = def.numerics.overrides();
    deep_merge(&mut v, &Value::Object(def.base.clone()));
    match v {
        Value::Object(m) => m,
        _ => unreachable!("a preset's overrides are an object"),
    }
}
