//! The flux-law figure: the mean saturated flux against u* with error bars and the fitted
//! curves, on linear axes or on a log u* and a symmetric-log q axis.

use std::path::Path;

use plotters::prelude::*;

use crate::figures::kit::axes::{padded_range, symlog_threshold, tick_label, Axis};
use crate::figures::kit::colours::colour;
use crate::figures::kit::legend::Key;
use crate::figures::kit::marks::{check_series, Bar, Curve};
use crate::figures::kit::plot::{Layer, Mark, Plot};
use crate::figures::kit::symlog::SymLog;
use crate::figures::kit::{write_both, ErrorPoints, Series};

/// Mean flux against u* with error bars and fitted curves; when `log_log`, a log u* axis
/// and a symmetric-log q axis ([`SymLog`]: logarithmic over the
/// [`LOG_DECADES`](crate::figures::kit::axes::LOG_DECADES) below the largest flux, linear
/// through zero under that), so every point is drawn, the zero and slightly negative
/// sub-threshold fluxes included (a u* ≤ 0 puts u* on a symmetric-log axis too).
pub fn flux_law(
    stem: &Path,
    title: &str,
    points: &ErrorPoints,
    curves: &[Series],
    log_log: bool,
) -> anyhow::Result<()> {
    points.check("flux_law: the points")?;
    check_series(curves)?;
    // Every finite value is drawn: neither axis leaves anything out.
    let bars = Bar::of(points, false, false);
    let curves: Vec<Curve> = curves
        .iter()
        .map(|c| Curve::on_axes(c.label.clone(), c.x, c.y, false, false))
        .collect();
    let xs = || {
        bars.iter()
            .map(|b| b.x)
            .chain(curves.iter().flat_map(|c| c.points.iter().map(|p| p.0)))
    };
    let ys = || {
        bars.iter()
            .flat_map(|b| [b.bottom(), b.high])
            .chain(curves.iter().flat_map(|c| c.points.iter().map(|p| p.1)))
    };
    let (x, y, y_desc) = if log_log {
        let y = SymLog::padded(ys(), symlog_threshold(ys()));
        let y_desc = format!(
            "mean saturated flux q (log above {}, linear below)",
            tick_label(&y.threshold())
        );
        let x = if xs().all(|x| x > 0.0) {
            Axis::new(padded_range(xs(), true), true)
        } else {
            let smallest = xs().filter(|&x| x > 0.0).fold(f64::INFINITY, f64::min);
            let c = if smallest.is_finite() { smallest } else { 1.0 };
            Axis::SymLog(SymLog::padded(xs(), c))
        };
        (x, Axis::SymLog(y), y_desc)
    } else {
        let (x, y) = (padded_range(xs(), false), padded_range(ys(), false));
        (
            Axis::new(x, false),
            Axis::new(y, false),
            "mean saturated flux q".to_string(),
        )
    };
    let black = BLACK.stroke_width(1);
    let mut layers = vec![Layer::labelled(
        Mark::Bars {
            bars,
            style: black.filled(),
        },
        "ensemble mean ± standard error",
        Key::Dot(3, BLACK.filled()),
    )];
    for (i, c) in curves.into_iter().enumerate() {
        let style = colour(i).stroke_width(2);
        let line = Mark::Line {
            points: c.points,
            style,
        };
        layers.push(Layer::labelled(line, c.label, Key::Line(style)));
    }
    let plot = Plot {
        title,
        x_desc: "u*",
        y_desc: &y_desc,
        x,
        y,
        layers,
        legend: Some(SeriesLabelPosition::UpperLeft),
    };
    write_both(stem, &plot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::kit::testing::{assert_figure, scratch_dir};

    /// [u*, q, err] of the points, then [u*, q] of a curve through them.
    fn flux_data() -> [Vec<f64>; 5] {
        let u: Vec<f64> = (0..12).map(|i| 0.1 + 0.1 * i as f64).collect();
        // Zero and slightly negative means below threshold, as the estimator gives them.
        let q: Vec<f64> = u
            .iter()
            .map(|&u| {
                if u > 0.3 {
                    2.0 * (u - 0.3f64).powi(2)
                } else {
                    -1e-6
                }
            })
            .collect();
        let err: Vec<f64> = q.iter().map(|q| 0.1 * q.abs() + 1e-3).collect();
        let uc: Vec<f64> = (0..100).map(|i| 0.1 + 0.011 * i as f64).collect();
        let qc: Vec<f64> = uc
            .iter()
            .map(|&u| 2.0 * (u - 0.3f64).max(0.0).powi(2))
            .collect();
        [u, q, err, uc, qc]
    }

    #[test]
    fn flux_law_draws_linear_and_log_log_with_non_positive_values() {
        let dir = scratch_dir("flux");
        let [u, q, err, uc, qc] = flux_data();
        let points = ErrorPoints {
            x: &u,
            y: &q,
            err: &err,
        };
        let curves = [Series {
            label: "quadratic: q = a (u* - u_t)^2".into(),
            x: &uc,
            y: &qc,
        }];
        for log_log in [false, true] {
            let stem = dir.join(format!("flux_law_log{log_log}"));
            let title = format!("Flux law (log-log {log_log})");
            flux_law(&stem, &title, &points, &curves, log_log).unwrap();
            assert_figure(&stem, &title);
        }
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn flux_law_on_log_axes_survives_data_with_nothing_positive() {
        let dir = scratch_dir("flux_empty");
        let zeros = [0.0, -1.0, 0.0];
        let points = ErrorPoints {
            x: &[0.1, 0.2, 0.3],
            y: &zeros,
            err: &[0.0, 0.0, f64::NAN],
        };
        let stem = dir.join("nothing_positive");
        flux_law(&stem, "Nothing to draw", &points, &[], true).unwrap();
        assert_figure(&stem, "Nothing to draw");
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn mismatched_lengths_are_errors_not_panics() {
        let dir = scratch_dir("bad_flux");
        let points = ErrorPoints {
            x: &[1.0],
            y: &[1.0, 2.0],
            err: &[0.1],
        };
        assert!(flux_law(&dir.join("f"), "t", &points, &[], false).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }
}
