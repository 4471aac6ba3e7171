//! # sediment-core: event-driven hard disks dragged by a fluid
//!
//! (The physicist's page on the scheme is being written; see `simulation` for the loop.)

pub mod bed;
pub mod cells;
pub mod collision;
pub mod drag;
pub mod event_queue;
pub mod flight;
pub mod fluid;
pub mod grain;
pub mod inspect;
pub mod observe;
pub mod output;
pub mod perf;
pub mod scenario;
pub mod simulation;
pub mod steady;

pub use output::{
    Counters, EnergySeries, FluxSeries, HeightProfiles, RunOutput, SteadyState, VelocityPdf,
};
pub use scenario::{Profile, Scenario, ScenarioError};
pub use simulation::{Checkpoint, SimError, Simulation};

/// Version of the engine, stored in every job file.
pub const ENGINE_VERSION: &str = env!("CARGO_PKG_VERSION");
