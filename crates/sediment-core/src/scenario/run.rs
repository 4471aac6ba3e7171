//! The `run` section: run length, sampling interval and seed, their defaults and ranges.
//! When a run may stop early is the `stop` section's.

use super::{err, positive, ScenarioError};
use serde::{Deserialize, Serialize};

/// Run length, sampling and seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Run {
    /// Simulated duration (t0), > 0.
    pub t_end: f64,
    /// Interval between observable samples (t0), > 0.
    pub sample_interval: f64,
    /// Seed of the initial state.
    pub seed: u64,
}

impl Default for Run {
    fn default() -> Self {
        Run {
            t_end: 100.0,
            sample_interval: 0.1,
            seed: 1,
        }
    }
}

/// The longest run a scenario may ask for (t0). A 400 t0 run of the standard scene takes
/// minutes; 1e5 t0 is days of it, and a `t_end` of 1e308 would run until killed with an
/// ETA of nothing.
pub const MAX_T_END: f64 = 1e5;

impl Run {
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        positive("run.t_end", self.t_end)?;
        if self.t_end > MAX_T_END {
            return Err(err(
                "run.t_end",
                self.t_end,
                format!("in (0, {MAX_T_END:e}] t0"),
            ));
        }
        positive("run.sample_interval", self.sample_interval)
    }
}
