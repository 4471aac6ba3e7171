//! The scene flags every diagnostic shares, and the scenario they build.
//!
//! Owns only the flags' shape: the scenario itself is built as `sweep single` builds it
//! ([`single::build_scenario`]: the `--numerics` preset over the engine defaults, the
//! `--scenario` file, the named flags, then every `--set` in order), so a diagnostic and a
//! job run the same scene for the same flags. The default preset is `bare` (t_c = 10⁻⁵, no
//! shortcut): MODEL.md's standard scene at the speed table's t_c, which the diagnostics
//! were measured on.

use crate::arg_values::{parse_numerics, parse_profile};
use crate::execute::single::{self, Overrides};
use anyhow::Result;
use sediment_core::{Numerics, Profile, Scenario};
use std::path::PathBuf;

/// The scene of a diagnostic.
#[derive(clap::Args, Debug, Clone)]
pub struct SceneArgs {
    /// Numerics preset applied over the engine defaults first: `bare` (t_c = 1e-5, no
    /// shortcut), `production` (bare plus the velocity floor and sleeping) or `model`
    /// (t_c = 1e-6).
    #[arg(long, value_parser = parse_numerics, default_value = "bare")]
    pub numerics: Numerics,
    /// Scenario file (JSON, any subset of the fields, e.g. a job's scenario from a
    /// prepared sweep.json); applied over the preset.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Fluid profile [default: the scenario's, log].
    #[arg(long, value_parser = parse_profile)]
    pub profile: Option<Profile>,
    /// Shear velocity u* [default: the scenario's, 10].
    #[arg(long, allow_negative_numbers = true)]
    pub u_star: Option<f64>,
    /// Engine seed (run.seed); the first seed of a command that runs several [default: the
    /// scenario's, 1].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Set any scenario field: path.to.field=value (value parsed as JSON, else a string),
    /// e.g. `--set collision.t_c=1e-4 --set 'sleep.policy={"stillness":{}}'`.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub sets: Vec<String>,
}

impl SceneArgs {
    /// The scenario for a run to `t_end`, with `base` (`PATH=VALUE` settings of the
    /// diagnostic itself) applied before the user's `--set`s, so the user's win.
    pub fn scenario(&self, t_end: f64, base: &[String]) -> Result<Scenario> {
        let sets = base.iter().chain(&self.sets).cloned().collect();
        single::build_scenario(&Overrides {
            numerics: self.numerics,
            file: self.scenario.clone(),
            profile: self.profile,
            u_star: self.u_star,
            seed: self.seed,
            t_end: Some(t_end),
            sets,
        })
    }

    /// The first seed of a command that runs several.
    pub fn first_seed(&self) -> u64 {
        self.seed.unwrap_or(1)
    }
}

/// `--NAME VALUE` must be finite and > 0.
pub fn positive(name: &str, value: f64) -> Result<f64> {
    anyhow::ensure!(
        value.is_finite() && value > 0.0,
        "--{name} {value}: must be finite and > 0"
    );
    Ok(value)
}

/// `--NAME VALUE` must be finite and >= 0.
pub fn non_negative(name: &str, value: f64) -> Result<f64> {
    anyhow::ensure!(
        value.is_finite() && value >= 0.0,
        "--{name} {value}: must be finite and >= 0"
    );
    Ok(value)
}

/// The scene's name in a report: `log u* = 10, seed 1, t_c = 1e-5, L = 32`.
pub fn label(s: &Scenario) -> String {
    label_seeds(s, &format!("seed {}", s.run.seed))
}

/// The same for a command that runs `n` seeds from `first` on.
pub fn label_seeds(s: &Scenario, seeds: &str) -> String {
    format!(
        "{} u* = {}, {seeds}, t_c = {:e}, L = {}",
        s.fluid.profile.name(),
        s.fluid.u_star,
        s.collision.t_c,
        s.domain.width
    )
}

/// `seeds 1-8` (or `seed 1`).
pub fn seed_range(first: u64, n: u64) -> String {
    match n {
        1 => format!("seed {first}"),
        _ => format!("seeds {first}-{}", first + n - 1),
    }
}
