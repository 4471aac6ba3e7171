//! Point figures: sets of points with error bars joined by lines, and vertical markers;
//! alone ([`point_sets`]) or as panels side by side ([`point_panels`]).

use std::path::Path;

use plotters::prelude::*;

use crate::figures::kit::axes::{drawable, padded_range, Axis};
use crate::figures::kit::colours::colour;
use crate::figures::kit::legend::Key;
use crate::figures::kit::marks::Bar;
use crate::figures::kit::plot::{Layer, Mark, Panels, Plot};
use crate::figures::kit::{write_both, write_sized, ErrorPoints, SIZE};

/// Series of points with error bars joined by lines, and vertical markers (label, x) at
/// the abscissae given; log axes as asked (what is not positive on a log axis is left
/// out, and a bar whose lower end is not positive is cut at the axis). Markers that are
/// not finite are left out.
pub struct PointSets<'a> {
    /// Axis names.
    pub x_label: &'a str,
    /// Axis names.
    pub y_label: &'a str,
    /// Labelled point sets.
    pub sets: Vec<(String, ErrorPoints<'a>)>,
    /// Vertical markers: label and abscissa.
    pub markers: Vec<(String, f64)>,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
}

/// Draws [`PointSets`] to `<stem>.svg` and `<stem>.png`.
pub fn point_sets(stem: &Path, title: &str, p: &PointSets) -> anyhow::Result<()> {
    write_both(stem, &plot(title, p)?)
}

/// Panels of [`PointSets`] side by side, each `(caption, sets)`, under one `title`, to
/// `<stem>.svg` and `<stem>.png` (each panel as wide as [`SIZE`] is high).
pub fn point_panels(stem: &Path, title: &str, panels: &[(&str, PointSets)]) -> anyhow::Result<()> {
    let plots = panels
        .iter()
        .map(|(caption, p)| plot(caption, p))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let size = (SIZE.1 * panels.len().max(1) as u32, SIZE.1 + 40);
    write_sized(stem, &Panels { title, plots }, size)
}

/// The chart of [`PointSets`]: each set a line through its points, then its bars; then
/// the markers, in the colours after the sets'.
fn plot<'a>(title: &'a str, p: &'a PointSets) -> anyhow::Result<Plot<'a>> {
    let mut sets = Vec::with_capacity(p.sets.len());
    for (label, pts) in &p.sets {
        pts.check(&format!("point_sets: {label}"))?;
        sets.push((label, Bar::of(pts, p.log_x, p.log_y)));
    }
    let markers: Vec<&(String, f64)> = p
        .markers
        .iter()
        .filter(|m| drawable(m.1, p.log_x))
        .collect();
    let bars = || sets.iter().flat_map(|s| s.1.iter());
    let xs = bars().map(|b| b.x).chain(markers.iter().map(|m| m.1));
    let x = padded_range(xs, p.log_x);
    let y = padded_range(bars().flat_map(|b| [b.bottom(), b.high]), p.log_y);
    let mut layers = Vec::new();
    for (i, (label, bars)) in sets.iter().enumerate() {
        let style = colour(i).stroke_width(2);
        let points = bars.iter().map(|b| (b.x, b.mean)).collect();
        layers.push(Layer::labelled(
            Mark::Line { points, style },
            *label,
            Key::Line(style),
        ));
        layers.push(Layer::unlabelled(Mark::Bars {
            bars: bars.clone(),
            style: colour(i).filled(),
        }));
    }
    for (i, (label, x)) in markers.iter().enumerate() {
        let style = colour(sets.len() + i).stroke_width(2);
        let line = Mark::VLine { x: *x, style };
        layers.push(Layer::labelled(line, label, Key::Tick(style)));
    }
    let any = !sets.is_empty() || !markers.is_empty();
    Ok(Plot {
        title,
        x_desc: p.x_label,
        y_desc: p.y_label,
        x: Axis::new(x, p.log_x),
        y: Axis::new(y, p.log_y),
        layers,
        legend: any.then_some(SeriesLabelPosition::UpperLeft),
    })
}
