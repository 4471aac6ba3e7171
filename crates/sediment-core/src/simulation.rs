//! The event loop (interface stub; body in progress).

use crate::output::{Counters, RunOutput};
use crate::scenario::{Scenario, ScenarioError};
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a simulation could not be built, restored or continued.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimError {
    /// The scenario failed validation.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A checkpoint does not describe a consistent state.
    #[error("checkpoint rejected: {0}")]
    Checkpoint(String),
    /// An invariant broke (NaN, grain outside the box, event in the past).
    #[error("numerical failure at t = {t}: {what}")]
    Numerical {
        /// Simulated time (t0).
        t: f64,
        /// What broke.
        what: String,
    },
}

/// The whole resumable state at a sync point.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {}

/// A running simulation.
pub struct Simulation {}

impl Simulation {
    /// Validates the scenario and builds the initial state.
    pub fn new(_scenario: &Scenario) -> Result<Self, SimError> {
        todo!()
    }
    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        todo!()
    }
    /// Number of grains N.
    pub fn n_grains(&self) -> usize {
        todo!()
    }
    /// Current simulated time (t0): always a sync point between calls.
    pub fn time(&self) -> f64 {
        todo!()
    }
    /// True once `run.t_end` is reached.
    pub fn is_finished(&self) -> bool {
        todo!()
    }
    /// Advances to the next sync point (one drag interval, or to t_end).
    pub fn step(&mut self) -> Result<(), SimError> {
        todo!()
    }
    /// Counters so far.
    pub fn counters(&self) -> &Counters {
        todo!()
    }
    /// Captures the whole state; restoring it continues bit-identically.
    pub fn checkpoint(&self) -> Checkpoint {
        todo!()
    }
    /// Rebuilds a simulation from a checkpoint.
    pub fn restore(_cp: Checkpoint) -> Result<Self, SimError> {
        todo!()
    }
    /// Ends the run: steady-state analysis and the observables.
    pub fn finish(self) -> RunOutput {
        todo!()
    }
}
