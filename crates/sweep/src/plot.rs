//! SVG and PNG figures (stub; owned by the fit/plot engineer). Each function writes
//! `<stem>.svg` and `<stem>.png`.

use std::path::Path;

/// A named curve.
pub struct Series<'a> {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
}

/// Points with symmetric error bars.
pub struct ErrorPoints<'a> {
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
    /// Half-widths of the error bars.
    pub err: &'a [f64],
}

/// Line plot of one or more time series.
pub fn time_series(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> anyhow::Result<()> {
    let _ = (stem, title, x_label, y_label, series);
    anyhow::bail!("plotting is not built yet")
}

/// Mean flux against u* with error bars and fitted curves.
pub fn flux_law(
    stem: &Path,
    title: &str,
    points: &ErrorPoints,
    curves: &[Series],
    log_log: bool,
) -> anyhow::Result<()> {
    let _ = (stem, title, points, curves, log_log);
    anyhow::bail!("plotting is not built yet")
}

/// Velocity PDFs, one curve per label, over shared bin edges.
pub fn pdfs(
    stem: &Path,
    title: &str,
    edges: &[f64],
    pdfs: &[(String, Vec<f64>)],
) -> anyhow::Result<()> {
    let _ = (stem, title, edges, pdfs);
    anyhow::bail!("plotting is not built yet")
}
