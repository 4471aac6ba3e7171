//! A grid of dot panels: the same rows (one per ensemble) in every panel, each panel one
//! quantity on its own x axis, a point with a horizontal error bar per row and series.
//! What `sensitivity_<profile>` is drawn with: reading across a row shows what one choice
//! does to every figure, reading down a panel how the choices rank for one figure.
//!
//! Owns the layout (panels, row labels on the left column, a dashed guide at the first
//! row's value); the numbers and the file name are the caller's.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figures::kit::axes::{padded_range, tick_label};
use crate::figures::kit::colours::colour;
use crate::figures::kit::legend;
use crate::figures::kit::{write_sized, DrawResult, Figure};

/// Pixel width of one panel and of the row-label column, and the height of a panel.
const PANEL: (u32, u32) = (330, 360);
const LABEL_WIDTH: u32 = 250;

/// One quantity of a row, per series: value and half-width of its error bar (NaN: none).
pub struct DotSeries {
    /// Legend label (shown in the panel when the panel has more than one series).
    pub label: String,
    /// One value per row (NaN: not drawn).
    pub value: Vec<f64>,
    /// One error per row (NaN or 0: no bar).
    pub err: Vec<f64>,
}

/// One panel: a quantity and its series.
pub struct Panel {
    /// Caption, with units.
    pub title: String,
    /// Series drawn in it (distinct colours, slightly offset rows).
    pub series: Vec<DotSeries>,
}

/// Draws `panels` in rows of `columns`, every panel with `rows` as its rows (top to bottom),
/// to `<stem>.svg` and `<stem>.png`.
pub fn dot_panels(
    stem: &Path,
    title: &str,
    rows: &[String],
    panels: &[Panel],
    columns: usize,
) -> anyhow::Result<()> {
    for p in panels {
        for s in &p.series {
            anyhow::ensure!(
                s.value.len() == rows.len() && s.err.len() == rows.len(),
                "panel {}: series {} has {} values and {} errors for {} rows",
                p.title,
                s.label,
                s.value.len(),
                s.err.len(),
                rows.len()
            );
        }
    }
    let columns = columns.max(1);
    let lines = panels.len().div_ceil(columns) as u32;
    let size = (LABEL_WIDTH + PANEL.0 * columns as u32, 60 + PANEL.1 * lines);
    let fig = DotFigure {
        title,
        rows,
        panels,
        columns,
    };
    write_sized(stem, &fig, size)
}

struct DotFigure<'a> {
    title: &'a str,
    rows: &'a [String],
    panels: &'a [Panel],
    columns: usize,
}

impl Figure for DotFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let root = root.titled(self.title, ("sans-serif", 26))?;
        let (labels, grid) = root.split_horizontally(LABEL_WIDTH);
        let lines = self.panels.len().div_ceil(self.columns);
        let cells = grid.split_evenly((lines, self.columns));
        let most = self
            .panels
            .iter()
            .map(|p| p.series.len())
            .max()
            .unwrap_or(0);
        let legend_rows = if most > 1 { 0.55 * most as f64 } else { 0.0 };
        for (i, (panel, area)) in self.panels.iter().zip(&cells).enumerate() {
            let chart = draw_panel(area, panel, self.rows.len(), legend_rows)?;
            if i % self.columns == 0 {
                draw_row_labels(&labels, &chart, self.rows)?;
            }
        }
        Ok(())
    }
}

type PanelChart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Row `i` of `n` sits at y = n − 1 − i, so the first row is on top.
fn row_y(i: usize, n: usize) -> f64 {
    (n - 1 - i) as f64
}

/// `legend_rows`: empty rows under the data, the same in every panel (so that rows line
/// up across panels and with the labels), where a panel of several series puts its legend.
fn draw_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    panel: &Panel,
    n: usize,
    legend_rows: f64,
) -> Result<PanelChart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let ends = panel.series.iter().flat_map(|s| {
        s.value.iter().zip(&s.err).flat_map(|(&v, &e)| {
            let e = if e.is_finite() { e.abs() } else { 0.0 };
            [v - e, v + e]
        })
    });
    let x = padded_range(ends.filter(|v| v.is_finite()), false);
    let m = panel.series.len();
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 17))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(4)
        .build_cartesian_2d(x.0..x.1, (-0.6 - legend_rows)..(n as f64 - 0.4))?;
    chart
        .configure_mesh()
        .y_labels(0)
        .disable_y_mesh()
        .x_labels(4)
        .x_label_formatter(&tick_label)
        .label_style(("sans-serif", 13))
        .draw()?;
    if let Some(&base) = panel.series.first().and_then(|s| s.value.first()) {
        if base.is_finite() {
            let guide = RGBColor(150, 150, 150).stroke_width(1);
            let dashes = (0..=(4 * n))
                .map(|k| -0.6 + k as f64 * 0.25)
                .collect::<Vec<_>>();
            chart.draw_series(
                dashes
                    .chunks(2)
                    .filter(|c| c.len() == 2)
                    .map(|c| PathElement::new([(base, c[0]), (base, c[1])], guide)),
            )?;
        }
    }
    for (k, s) in panel.series.iter().enumerate() {
        let c = colour(k);
        let offset = if m > 1 {
            0.25 * (k as f64 / (m - 1) as f64 - 0.5)
        } else {
            0.0
        };
        let points: Vec<(f64, f64, f64)> = (0..n)
            .filter(|&i| s.value[i].is_finite())
            .map(|i| {
                let e = if s.err[i].is_finite() {
                    s.err[i].abs()
                } else {
                    0.0
                };
                (s.value[i], row_y(i, n) - offset, e)
            })
            .collect();
        chart.draw_series(
            points
                .iter()
                .map(|&(v, y, e)| ErrorBar::new_horizontal(y, v - e, v, v + e, c.filled(), 6)),
        )?;
        let series = chart.draw_series(
            points
                .iter()
                .map(|&(v, y, _)| Circle::new((v, y), 4, c.filled())),
        )?;
        if m > 1 {
            series
                .label(s.label.as_str())
                .legend(move |(x, y)| Circle::new((x, y), 4, c.filled()));
        }
    }
    if m > 1 {
        legend::draw(&mut chart, SeriesLabelPosition::LowerRight, 12)?;
    }
    Ok(chart)
}

/// The row names, right-aligned in the label column at the height of `chart`'s rows.
fn draw_row_labels<DB: DrawingBackend>(
    labels: &DrawingArea<DB, Shift>,
    chart: &PanelChart<'_, DB>,
    rows: &[String],
) -> DrawResult<DB> {
    let style = ("sans-serif", 14)
        .into_font()
        .into_text_style(labels)
        .pos(Pos::new(HPos::Right, VPos::Center));
    let (_, y0) = labels.get_base_pixel();
    for (i, row) in rows.iter().enumerate() {
        let (_, py) = chart.backend_coord(&(chart.x_range().start, row_y(i, rows.len())));
        labels.draw(&Text::new(
            row.clone(),
            (LABEL_WIDTH as i32 - 8, py - y0),
            style.clone(),
        ))?;
    }
    Ok(())
}
