//! The flags that build one scene on the command line (`sweep single`, `sweep diagnose`):
//! a numerics preset, a scenario file, the profile, u*, the seed and any `--set`, and the
//! parsers of the engine's named choices (each error lists the allowed names, which are the
//! engine's: [`Profile::name`], [`Numerics::name`]).
//!
//! Owns the flags' shape only: the scenario is built from them by
//! [`crate::execute::single::build_scenario`] (the preset over the engine defaults, the file, the named
//! flags, then every `--set` in order), so a job and a diagnostic given the same flags run
//! the same scene. Each command names its own default preset.

use crate::execute::single::Overrides;
use sediment_core::{Numerics, Profile};
use std::path::PathBuf;

/// The scene flags.
#[derive(clap::Args, Debug, Clone)]
pub struct SceneArgs {
    /// Numerics preset applied over the engine defaults first: `production` (what the
    /// shipped sweeps run: t_c = 1e-5, velocity floor 0.1, sleeping), `model` (docs/model.md's
    /// t_c = 1e-6, no shortcut) or `bare` (t_c = 1e-5, no shortcut) [default: production
    /// for `sweep single`, bare for `sweep diagnose`].
    #[arg(long, value_parser = parse_numerics)]
    pub numerics: Option<Numerics>,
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
    #[arg(long, allow_negative_numbers = true, value_parser = parse_seed)]
    pub seed: Option<u64>,
    /// Set any scenario field: path.to.field=value (value parsed as JSON, else a string),
    /// e.g. `--set collision.t_c=1e-4 --set 'sleep.policy={"stillness":{}}'`.
    #[arg(long = "set", value_name = "PATH=VALUE")]
    pub sets: Vec<String>,
}

impl SceneArgs {
    /// What [`crate::execute::single::build_scenario`] takes: these flags, with `default` the preset when
    /// none is named and `base` settings applied before the user's `--set`s (so theirs win).
    pub fn overrides(&self, default: Numerics, t_end: Option<f64>, base: &[String]) -> Overrides {
        Overrides {
            numerics: self.numerics.unwrap_or(default),
            file: self.scenario.clone(),
            profile: self.profile,
            u_star: self.u_star,
            seed: self.seed,
            t_end,
            sets: base.iter().chain(&self.sets).cloned().collect(),
        }
    }

    /// The first seed of a command that runs several.
    pub fn first_seed(&self) -> u64 {
        self.seed.unwrap_or(1)
    }
}

/// `--profile NAME`.
pub fn parse_profile(s: &str) -> Result<Profile, String> {
    Profile::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Profile::ALL.iter().map(|p| p.name()).collect();
        format!("unknown profile {s:?}; allowed: {}", names.join(", "))
    })
}

/// `--numerics NAME`.
pub fn parse_numerics(s: &str) -> Result<Numerics, String> {
    Numerics::from_name(s).ok_or_else(|| {
        let names: Vec<&str> = Numerics::ALL.iter().map(|n| n.name()).collect();
        format!(
            "unknown numerics preset {s:?}; allowed: {}",
            names.join(", ")
        )
    })
}

/// A seed: an unsigned 64-bit integer (the engine's `run.seed`), said so when it is not.
pub fn parse_seed(s: &str) -> Result<u64, String> {
    s.trim()
        .parse::<u64>()
        .map_err(|_| format!("{s:?} is not a seed: an integer from 0 to {}", u64::MAX))
}
