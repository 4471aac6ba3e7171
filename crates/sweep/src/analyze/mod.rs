//! From job files to numbers: the small statistics every caller shares ([`stats`]),
//! ensembles over seeds and the `sweep aggregate` command ([`aggregate`]), the flux-law
//! fits ([`fit`]), each ensemble's headline figures ([`headline`]), the creep/saltation split across u* ([`regimes`]), the bursts in each
//! job's q(t) ([`bursts`]), q, segregation and packing by bed age with their decay fits
//! ([`bed_age`]), the movie clips a report shows ([`movies`]) and the two thresholds of a continuation sweep's branches ([`thresholds`]), which q_sat are steady ([`stationarity`]), how much of the fluid's stress the fixed profile hands the grains at the bed ([`stress_budget`]), an older summary
//! brought up to date from what it stores ([`upgrade`]), the point-by-point
//! comparison of two sweeps, the bias test of a numerical shortcut ([`compare`]).
//!
//! Reads job files through [`crate::store`] and writes `summary.h5` through it; draws
//! nothing (that is [`crate::figures`], which reads the summary).

pub mod aggregate;
pub mod bed_age;
pub mod bursts;
pub mod compare;
pub mod fit;
pub mod fluid;
pub mod headline;
pub mod movies;
pub mod regimes;
pub mod stationarity;
pub mod stats;
pub mod stress_budget;
pub mod thresholds;
pub mod upgrade;
pub mod window;
