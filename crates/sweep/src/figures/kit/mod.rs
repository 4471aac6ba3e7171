//! The plotting kit: what every figure is drawn with, over plotters, knowing nothing of
//! sweeps, fluxes or benchmarks.
//!
//! Owns: writing a figure as `<stem>.svg` and `<stem>.png` ([`write`](mod@write)), the axes (scales,
//! padded ranges, tick labels, the chart frame: [`axes`], [`symlog`]), the colours
//! ([`colours`]), the legend ([`legend`]), what a figure is drawn from and its reduction
//! to what an axis can show ([`marks`]), and the one drawing path of a chart of lines,
//! error bars, markers and tags on any pair of axes ([`plot`]). Does not own: which
//! figure kinds there are (`figures::draw`, and the accuracy benchmark's Pareto figure)
//! or what they show.

pub mod axes;
pub mod colours;
pub mod legend;
pub mod marks;
pub mod plot;
pub mod symlog;
pub mod write;

#[cfg(test)]
pub(crate) mod testing;

pub use marks::{ErrorPoints, Series};
pub use write::{write_both, write_sized, DrawResult, Figure, SIZE};
