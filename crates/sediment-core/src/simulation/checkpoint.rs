//! Checkpoints: the whole state at a sync point, and restoring it.
//!
//! Part of [`super`]. A checkpoint is the `State` alone (grains with their clocks and TC
//! stamps, RNG, schedule indices, observers, counters, momentum ledger, and with fluid
//! feedback on the fluid column's averaged τ_g); the scratch (queue, cells, event counters,
//! the column's profile table, a function of its τ_g) is rebuilt on restore exactly as
//! every sync point rebuilds it, so a resumed run is bit-identical to one that never
//! stopped. A checkpoint of a run without feedback is written as before the feedback
//! existed (format 3 either way).

use super::{column_cells, SimError, Simulation, State};
use crate::physics::fluid_column::ColumnStress;
use serde::{Deserialize, Serialize};

/// The whole resumable state at a sync point. Restoring it with [`Simulation::restore`]
/// continues bit-identically to a run that never stopped.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Checkpoint {
    /// Layout version of this struct; restore refuses others.
    pub format: u32,
    /// Engine version that wrote it.
    pub engine_version: String,
    pub(crate) state: State,
}

/// 2: the observers hold the regimes and segregation state (flights, pending samples).
/// 3: they hold each grain's position at the previous sample ([`crate::displacement`]).
const CHECKPOINT_FORMAT: u32 = 3;

impl Simulation {
    /// Captures the whole state; restoring it continues bit-identically.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            format: CHECKPOINT_FORMAT,
            engine_version: crate::ENGINE_VERSION.to_string(),
            state: self.state.clone(),
        }
    }

    /// Rebuilds a simulation from a checkpoint.
    pub fn restore(cp: Checkpoint) -> Result<Self, SimError> {
        if cp.format != CHECKPOINT_FORMAT {
            return Err(SimError::Checkpoint(format!(
                "format {} (this engine reads {CHECKPOINT_FORMAT})",
                cp.format
            )));
        }
        cp.state.scenario.validate()?;
        let n = cp.state.grains.len();
        if cp.state.grains.grains.iter().any(|g| g.t != cp.state.t_now) {
            return Err(SimError::Checkpoint(
                "grain clocks differ from the sync time".into(),
            ));
        }
        if n == 0 {
            return Err(SimError::Checkpoint("no grains".into()));
        }
        let cells = cp.state.fluid.as_ref().map(ColumnStress::cells);
        if cells != column_cells(&cp.state.scenario) {
            return Err(SimError::Checkpoint(
                "the fluid column does not match fluid.feedback".into(),
            ));
        }
        Ok(Simulation::from_state(cp.state))
    }
}
