//! What a run records while it goes, each observer fed by the loop at its sample points or
//! events: the flux and energy series and histograms ([`observe`]), the motion regimes
//! and their hop split ([`regimes`], [`hops`]), size segregation, the bed surface, the
//! displacement-based stillness measure, the steady-state detection, the stationarity test of the steady part, the adaptive stop
//! rule, and the movie frames. Each one reads the simulation and changes nothing, so a
//! run with an observer off is bit-identical in its physics.
//!
//! The records they produce are [`crate::output`]'s types; the loop that calls them is
//! [`crate::simulation`].

pub(crate) mod bins;
pub mod displacement;
pub mod fluid;
pub mod frames;
pub mod grain_stress;
pub mod hops;
pub mod observe;
pub(crate) mod observer;
pub(crate) mod profiles;
pub mod record;
pub mod regimes;
pub mod segregation;
pub(crate) mod series;
pub mod split;
pub mod stationarity;
pub mod steady;
pub mod stopping;
pub mod surface;
pub mod velocity_pdf;
