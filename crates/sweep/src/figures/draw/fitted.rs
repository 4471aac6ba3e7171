//! Fitted point sets: sets of points with error bars, each with the curve fitted to it in
//! its colour (a set may have none), on linear axes. The bed-age figure is one.

use std::path::Path;

use plotters::prelude::*;

use crate::figures::kit::axes::{padded_range, Axis};
use crate::figures::kit::colours::colour;
use crate::figures::kit::legend::Key;
use crate::figures::kit::marks::{check_series, Bar, Curve};
use crate::figures::kit::plot::{Layer, Mark, Plot};
use crate::figures::kit::{write_both, ErrorPoints, Series};

/// One set: its points and the curve fitted to them (`None`: no curve).
pub struct FittedSet<'a> {
    /// The points (their label is the legend's).
    pub label: String,
    /// The points with their errors.
    pub points: ErrorPoints<'a>,
    /// The fitted curve, labelled in the legend (an empty label: not in the legend).
    pub curve: Option<Series<'a>>,
}

/// Draws the sets to `<stem>.svg` and `<stem>.png`: set i's points as dots with error
/// bars and its curve as a line, both in colour i.
pub fn fitted_sets(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    sets: &[FittedSet],
) -> anyhow::Result<()> {
    let mut layers = Vec::new();
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for (i, s) in sets.iter().enumerate() {
        s.points.check(&format!("fitted_sets: {}", s.label))?;
        let bars = Bar::of(&s.points, false, false);
        xs.extend(bars.iter().map(|b| b.x));
        ys.extend(bars.iter().flat_map(|b| [b.bottom(), b.high]));
        layers.push(Layer::labelled(
            Mark::Bars {
                bars,
                style: colour(i).filled(),
            },
            s.label.clone(),
            Key::Dot(3, colour(i).filled()),
        ));
        if let Some(c) = &s.curve {
            check_series(std::slice::from_ref(c))?;
            let curve = Curve::on_axes(c.label.clone(), c.x, c.y, false, false);
            xs.extend(curve.points.iter().map(|p| p.0));
            ys.extend(curve.points.iter().map(|p| p.1));
            let style = colour(i).stroke_width(2);
            let line = Mark::Line {
                points: curve.points,
                style,
            };
            layers.push(if curve.label.is_empty() {
                Layer::unlabelled(line)
            } else {
                Layer::labelled(line, curve.label, Key::Line(style))
            });
        }
    }
    let plot = Plot {
        title,
        x_desc: x_label,
        y_desc: y_label,
        x: Axis::new(padded_range(xs.into_iter(), false), false),
        y: Axis::new(padded_range(ys.into_iter(), false), false),
        legend: (!sets.is_empty()).then_some(SeriesLabelPosition::MiddleRight),
        layers,
    };
    write_both(stem, &plot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::kit::testing::{assert_figure, scratch_dir};

    #[test]
    fn sets_with_and_without_a_curve_are_drawn() {
        let dir = scratch_dir("fitted");
        let (x, y, e) = (
            [20.0, 70.0, 150.0],
            [12.0, 11.6, 10.9],
            [0.2, 0.3, f64::NAN],
        );
        let (cx, cy) = ([20.0, 100.0, 150.0], [12.0, 11.2, 10.9]);
        let sets = [
            FittedSet {
                label: "u* = 2".into(),
                points: ErrorPoints {
                    x: &x,
                    y: &y,
                    err: &e,
                },
                curve: Some(Series {
                    label: "u* = 2: exponential".into(),
                    x: &cx,
                    y: &cy,
                }),
            },
            FittedSet {
                label: "u* = 1.35".into(),
                points: ErrorPoints {
                    x: &x,
                    y: &[1.6, 0.7, 0.0],
                    err: &[0.1, 0.4, 0.0],
                },
                curve: None,
            },
        ];
        let stem = dir.join("bed_age");
        fitted_sets(&stem, "q by bed age", "bed age (t0)", "q", &sets).unwrap();
        assert_figure(&stem, "q by bed age");
        let bad = [FittedSet {
            label: "bad".into(),
            points: ErrorPoints {
                x: &x,
                y: &y[..2],
                err: &e,
            },
            curve: None,
        }];
        assert!(fitted_sets(&dir.join("bad"), "t", "x", "y", &bad).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
