//! Steady state of a time series (stub).
use crate::output::SteadyState;
use crate::scenario::SteadyConfig;

/// Finds the end of the transient and the saturated mean with its standard error.
pub fn analyze(_series: &[f64], _dt: f64, _cfg: &SteadyConfig) -> Option<SteadyState> {
    todo!()
}
