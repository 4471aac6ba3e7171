//! The figure kinds of `sweep plot`, one module each: [`lines`] (time series, velocity
//! PDFs), [`points`] (point sets with error bars and markers, alone or in panels),
//! [`fitted`] (point sets with error bars, each with its fitted curve),
//! [`flux_law`](mod@flux_law) (the flux against u* with the fitted laws) and
//! [`dot_panels`] (the sensitivity panels). Each says what goes on its chart; the drawing
//! is the plotting kit's, [`super::kit`].
//!
//! Owns: the layout and styling of each kind and its axis ranges. Does not own: the
//! numbers drawn (ensembles, fits and histograms are computed elsewhere) or file naming.

pub mod dot_panels;
pub mod fitted;
pub mod flux_law;
pub mod lines;
pub mod points;

pub use fitted::{fitted_sets, FittedSet};
pub use flux_law::flux_law;
pub use lines::{pdfs, time_series, time_series_by_parameter};
pub use points::{point_panels, point_sets, PointSets};
