//! The scenario of a diagnostic from the scene flags ([`SceneArgs`], shared with `sweep
//! single`), the checks of the diagnostics' own numeric flags, and a scene's label.
//!
//! The default preset is `bare` (t_c = 10⁻⁵, no shortcut): docs/model.md's standard scene at the
//! speed table's t_c, which the diagnostics were measured on.

use crate::execute::single;
pub use crate::scene_args::SceneArgs;
use anyhow::Result;
use sediment_core::{Numerics, Scenario};

/// The scenario of a diagnostic run to `t_end`: the scene flags under the `bare` default,
/// with `base` (`PATH=VALUE` settings of the diagnostic itself) before the user's `--set`s.
pub fn scenario(scene: &SceneArgs, t_end: f64, base: &[String]) -> Result<Scenario> {
    single::build_scenario(&scene.overrides(Numerics::Bare, Some(t_end), base))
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
