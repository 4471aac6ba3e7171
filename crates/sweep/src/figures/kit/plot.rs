//! The one drawing path of a chart: a [`Plot`] is a caption, two [`Axis`] and a list of
//! [`Layer`]s (lines, error bars, markers, tags), drawn in order on whichever scales the
//! axes have; [`Panels`] puts plots side by side under one title. The figure kinds only
//! say what goes on the chart; the plotters types of each pair of scales are met here.
//!
//! plotters does not clip what it draws to the plotting area, so the layers are kept
//! inside the y axis here: a line keeps its points within it, an error bar whose point is
//! below it is left out and the others are cut at its ends, a vertical marker spans it.

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{chart_builder, configure_mesh, Axis};
use super::legend::{self, Key};
use super::marks::Bar;
use super::{DrawResult, Figure};

/// Font size of the legend of a standard chart.
const LEGEND_FONT: u32 = 16;

/// What a layer draws.
pub enum Mark {
    /// A line through `points` in their order.
    Line {
        /// (x, y) of the line.
        points: Vec<(f64, f64)>,
        /// Colour and width.
        style: ShapeStyle,
    },
    /// Vertical error bars.
    Bars {
        /// The bars.
        bars: Vec<Bar>,
        /// Colour and fill of the bars.
        style: ShapeStyle,
    },
    /// A vertical line across the y axis at `x`.
    VLine {
        /// Abscissa.
        x: f64,
        /// Colour and width.
        style: ShapeStyle,
    },
    /// A horizontal line across the x axis at `y` (a guide).
    HLine {
        /// Ordinate.
        y: f64,
        /// Colour and width.
        style: ShapeStyle,
    },
    /// A short text beside each point.
    Tags {
        /// Where each text is anchored.
        at: Vec<(f64, f64)>,
        /// One text per point.
        text: Vec<String>,
    },
}

/// One layer of a chart, and its legend entry (none: not in the legend).
pub struct Layer {
    /// What it draws.
    pub mark: Mark,
    /// Legend label and key.
    pub legend: Option<(String, Key)>,
}

impl Layer {
    /// A layer the legend does not name.
    pub fn unlabelled(mark: Mark) -> Layer {
        Layer { mark, legend: None }
    }

    /// A layer named `label` in the legend, with `key` beside it.
    pub fn labelled(mark: Mark, label: impl Into<String>, key: Key) -> Layer {
        Layer {
            mark,
            legend: Some((label.into(), key)),
        }
    }
}

/// A chart: caption, axes, layers and the legend.
pub struct Plot<'a> {
    /// Caption.
    pub title: &'a str,
    /// The x axis.
    pub x: Axis,
    /// Its name.
    pub x_desc: &'a str,
    /// The y axis.
    pub y: Axis,
    /// Its name.
    pub y_desc: &'a str,
    /// Drawn in order.
    pub layers: Vec<Layer>,
    /// Where the legend goes; none: no legend.
    pub legend: Option<SeriesLabelPosition>,
}

impl Figure for Plot<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        match self.x {
            Axis::Linear(lo, hi) => self.on_x(root, lo..hi),
            Axis::Log(lo, hi) => self.on_x(root, (lo..hi).log_scale()),
            Axis::SymLog(s) => self.on_x(root, s),
        }
    }
}

impl Plot<'_> {
    /// The x scale chosen; now the y scale.
    fn on_x<DB, X>(&self, root: &DrawingArea<DB, Shift>, x: X) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
    {
        match self.y {
            Axis::Linear(lo, hi) => self.draw_in(root, x, lo..hi),
            Axis::Log(lo, hi) => self.draw_in(root, x, (lo..hi).log_scale()),
            Axis::SymLog(s) => self.draw_in(root, x, s),
        }
    }

    /// The chart on the scales chosen: frame, layers, legend.
    fn draw_in<DB, X, Y>(&self, root: &DrawingArea<DB, Shift>, x: X, y: Y) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = chart_builder(root, self.title).build_cartesian_2d(x, y)?;
        configure_mesh(&mut chart, self.x_desc, self.y_desc)?;
        for layer in &self.layers {
            self.draw_layer(&mut chart, layer)?;
        }
        match &self.legend {
            Some(at) => legend::draw(&mut chart, at.clone(), LEGEND_FONT),
            None => Ok(()),
        }
    }

    fn draw_layer<'a, DB, X, Y>(
        &self,
        chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
        layer: &Layer,
    ) -> DrawResult<DB>
    where
        DB: DrawingBackend + 'a,
        X: Ranged<ValueType = f64>,
        Y: Ranged<ValueType = f64>,
    {
        let (x_lo, x_hi) = self.x.range();
        let (floor, top) = self.y.range();
        let inside = |y: f64| y >= floor && y <= top;
        let series = match &layer.mark {
            Mark::Line { points, style } => chart.draw_series(LineSeries::new(
                points.iter().copied().filter(|p| inside(p.1)),
                *style,
            ))?,
            Mark::Bars { bars, style } => {
                chart.draw_series(bars.iter().filter(|b| b.mean >= floor).map(|b| {
                    let low = b.low.map_or(floor, |l| l.max(floor));
                    ErrorBar::new_vertical(b.x, low, b.mean, b.high.min(top), *style, 6)
                }))?
            }
            Mark::VLine { x, style } => {
                chart.draw_series(LineSeries::new([(*x, floor), (*x, top)], *style))?
            }
            Mark::HLine { y, style } => {
                chart.draw_series(LineSeries::new([(x_lo, *y), (x_hi, *y)], *style))?
            }
            Mark::Tags { at, text } => {
                chart.draw_series(at.iter().zip(text).filter(|(p, _)| inside(p.1)).map(
                    |(&p, t)| {
                        EmptyElement::at(p)
                            + Text::new(t.clone(), (6, -16), ("sans-serif", 13).into_font())
                    },
                ))?
            }
        };
        if let Some((label, key)) = &layer.legend {
            let key = *key;
            series.label(label.as_str()).legend(move |p| key.at(p));
        }
        Ok(())
    }
}

/// Plots side by side under one title.
pub struct Panels<'a> {
    /// The title over all panels.
    pub title: &'a str,
    /// Left to right.
    pub plots: Vec<Plot<'a>>,
}

impl Figure for Panels<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let root = root.titled(self.title, ("sans-serif", 24))?;
        let areas = root.split_evenly((1, self.plots.len().max(1)));
        for (plot, area) in self.plots.iter().zip(&areas) {
            plot.draw_on(area)?;
        }
        Ok(())
    }
}
