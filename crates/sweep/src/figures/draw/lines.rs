//! Line figures: time series (q(t)) and velocity PDFs, curves on a linear x axis and a
//! linear or logarithmic y axis.

use std::path::Path;

use anyhow::bail;
use plotters::prelude::*;

use crate::figures::kit::axes::{padded_range, Axis};
use crate::figures::kit::colours::{colour, sequential_colour};
use crate::figures::kit::legend::Key;
use crate::figures::kit::marks::{bin_centres, check_series, Curve};
use crate::figures::kit::plot::{Layer, Mark, Plot};
use crate::figures::kit::{write_both, Series};

/// Line plot of one or more time series.
pub fn time_series(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> anyhow::Result<()> {
    let axes = (x_label, y_label);
    series_lines(stem, title, axes, series, false, false)
}

/// Line plot of time series ordered by a parameter (one per u*), in sequential colours;
/// a logarithmic y axis when `log_y` (values that are not positive are left out).
pub fn time_series_by_parameter(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_y: bool,
) -> anyhow::Result<()> {
    let axes = (x_label, y_label);
    series_lines(stem, title, axes, series, true, log_y)
}

/// Time series in distinct or `sequential` colours, the legend at the lower right (a
/// saturating flux leaves it empty); `axes` are the axis names.
fn series_lines(
    stem: &Path,
    title: &str,
    (x_label, y_label): (&str, &str),
    series: &[Series],
    sequential: bool,
    log_y: bool,
) -> anyhow::Result<()> {
    check_series(series)?;
    let lines = Lines {
        title,
        x_label,
        y_label,
        curves: series
            .iter()
            .map(|s| Curve::on_axes(s.label.clone(), s.x, s.y, false, log_y))
            .collect(),
        legend: SeriesLabelPosition::LowerRight,
        sequential,
        log_y,
    };
    write_both(stem, &lines.plot())
}

/// Velocity PDFs, one curve per label, density against the centres of the shared bins;
/// on a logarithmic density axis when `log_y` (empty bins are left out), so that the tail
/// of saltating grains and the gap before it show beside the creep peak.
pub fn pdfs(
    stem: &Path,
    title: &str,
    edges: &[f64],
    pdfs: &[(String, Vec<f64>)],
    log_y: bool,
) -> anyhow::Result<()> {
    if edges.len() < 2 {
        bail!("pdfs: need at least two bin edges, got {}", edges.len());
    }
    let centres = bin_centres(edges);
    let mut curves = Vec::with_capacity(pdfs.len());
    for (label, density) in pdfs {
        if density.len() != centres.len() {
            bail!(
                "pdfs: {label} has {} densities for {} bins",
                density.len(),
                centres.len()
            );
        }
        curves.push(Curve::on_axes(
            label.clone(),
            &centres,
            density,
            false,
            log_y,
        ));
    }
    let lines = Lines {
        title,
        x_label: "v_x",
        y_label: "probability density",
        curves,
        legend: SeriesLabelPosition::UpperRight,
        sequential: true,
        log_y,
    };
    write_both(stem, &lines.plot())
}

/// Line curves on a linear x axis: time series and PDFs.
struct Lines<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    curves: Vec<Curve>,
    /// Where the legend covers least: a saturating flux leaves the lower right empty,
    /// a PDF its upper corners.
    legend: SeriesLabelPosition,
    /// Distinct colours for unrelated curves; a sequential map for curves ordered by a
    /// parameter (the PDFs, by u*), so the trend reads off the colour.
    sequential: bool,
    /// Logarithmic y axis (the curves hold only positive values then).
    log_y: bool,
}

impl<'a> Lines<'a> {
    fn plot(self) -> Plot<'a> {
        let all = || self.curves.iter().flat_map(|c| c.points.iter());
        let x = padded_range(all().map(|p| p.0), false);
        let y = padded_range(all().map(|p| p.1), self.log_y);
        let n = self.curves.len();
        let layers = self
            .curves
            .into_iter()
            .enumerate()
            .map(|(i, c)| {
                let colour = if self.sequential {
                    sequential_colour(i, n)
                } else {
                    colour(i)
                };
                let style = colour.stroke_width(2);
                let line = Mark::Line {
                    points: c.points,
                    style,
                };
                Layer::labelled(line, c.label, Key::Line(style))
            })
            .collect();
        Plot {
            title: self.title,
            x_desc: self.x_label,
            y_desc: self.y_label,
            x: Axis::Linear(x.0, x.1),
            y: Axis::new(y, self.log_y),
            layers,
            legend: (n > 0).then_some(self.legend),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::kit::testing::{assert_figure, scratch_dir, svg};

    #[test]
    fn time_series_writes_svg_and_png_with_title_into_new_directories() {
        let dir = scratch_dir("ts");
        let stem = dir.join("nested/deeper/flux_u0.50");
        let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.1).collect();
        let q: Vec<f64> = t.iter().map(|t| 1.0 - (-t / 3.0).exp()).collect();
        let q2: Vec<f64> = q.iter().map(|q| 0.8 * q).collect();
        let series = [
            Series {
                label: "seed 1".into(),
                x: &t,
                y: &q,
            },
            Series {
                label: "seed 2".into(),
                x: &t,
                y: &q2,
            },
        ];
        time_series(&stem, "Flux against time", "t", "q", &series).unwrap();
        assert_figure(&stem, "Flux against time");
        // The dot in the stem is kept: the files are flux_u0.50.svg/.png, not flux_u0.svg.
        assert!(dir.join("nested/deeper/flux_u0.50.svg").is_file());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn pdfs_writes_one_curve_per_label_over_bin_centres() {
        let dir = scratch_dir("pdfs");
        let edges: Vec<f64> = (0..=40).map(|i| -2.0 + 0.25 * i as f64).collect();
        let gauss = |m: f64, s: f64| -> Vec<f64> {
            edges
                .windows(2)
                .map(|w| (-(0.5 * (w[0] + w[1]) - m).powi(2) / (2.0 * s * s)).exp())
                .collect()
        };
        let pdfs_in = vec![
            ("u* = 0.4".to_string(), gauss(0.2, 0.3)),
            ("u* = 0.8".to_string(), gauss(2.0, 1.5)),
        ];
        let stem = dir.join("pdfs");
        pdfs(&stem, "Velocity PDFs", &edges, &pdfs_in, false).unwrap();
        assert_figure(&stem, "Velocity PDFs");
        let svg = svg(&stem);
        assert!(
            svg.contains("u* = 0.4") && svg.contains("u* = 0.8"),
            "legend labels missing"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn mismatched_lengths_are_errors_not_panics() {
        let dir = scratch_dir("bad_lines");
        let e = pdfs(
            &dir.join("p"),
            "t",
            &[0.0, 1.0, 2.0],
            &[("x".into(), vec![1.0])],
            true,
        );
        assert!(e.is_err());
        let bad = [Series {
            label: "s".into(),
            x: &[1.0, 2.0],
            y: &[1.0],
        }];
        assert!(time_series(&dir.join("t"), "t", "x", "y", &bad).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }
}
