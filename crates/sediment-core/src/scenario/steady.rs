//! The `steady` section: how the steady part of q(t) is found (MSER) and its error
//! estimated (batch means), and the stationarity test's threshold. The methods are
//! [`crate::steady`]'s and [`crate::stationarity`]'s.

use super::{err, ScenarioError};
use serde::{Deserialize, Serialize};

/// Steady-state detection parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SteadyConfig {
    /// MSER batch size m (samples per batch); MSER-5 is the standard choice.
    pub mser_batch: u32,
    /// Number of batches for the batch-means standard error, ≥ 2.
    pub batches: u32,
    /// Threshold on |z| of the stationarity test ([`crate::stationarity`]): a steady part
    /// whose last and first thirds' means differ by more than `drift_z` errors is
    /// `drifting`. 3 is a two-sided normal tail of 0.27 %.
    pub drift_z: f64,
}

impl Default for SteadyConfig {
    fn default() -> Self {
        SteadyConfig {
            mser_batch: 5,
            batches: 20,
            drift_z: 3.0,
        }
    }
}

impl SteadyConfig {
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        if self.mser_batch < 1 {
            return Err(err("steady.mser_batch", self.mser_batch, ">= 1".into()));
        }
        if self.batches < 2 {
            return Err(err("steady.batches", self.batches, ">= 2".into()));
        }
        if !(self.drift_z.is_finite() && self.drift_z > 0.0) {
            return Err(err("steady.drift_z", self.drift_z, "> 0".into()));
        }
        Ok(())
    }
}
