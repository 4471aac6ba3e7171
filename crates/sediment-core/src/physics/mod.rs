//! The physics of one event and what it needs: a grain's state and free flight under
//! gravity, the roots of contact equations, the contact rules (pair, plate, surface), the
//! fluid's velocity profile and the drag laws, the cell list and the event queue that
//! find the next event, and the seeded deposition that builds the initial bed.
//!
//! Pure functions and data; the loop that strings events together is
//! [`crate::simulation`], and nothing here observes a run ([`crate::observers`]).

pub mod bed;
pub mod cells;
pub mod collision;
pub mod drag;
pub mod event;
pub mod event_queue;
pub mod flight;
pub mod fluid;
pub mod fluid_column;
pub mod grain;
pub mod roots;
