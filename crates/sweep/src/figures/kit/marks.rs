//! What a figure is drawn from (named curves, points with error bars) and their reduction
//! to what an axis can show: a [`Curve`] keeps the points that are finite (and positive on
//! a log axis), a [`Bar`] is one error bar, its lower end dropped where a log axis cuts it.

use anyhow::bail;

use super::axes::drawable;

/// A named curve.
pub struct Series<'a> {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
}

/// Every series has as many abscissae as ordinates.
pub fn check_series(series: &[Series]) -> anyhow::Result<()> {
    for s in series {
        if s.x.len() != s.y.len() {
            bail!("series {}: {} x but {} y", s.label, s.x.len(), s.y.len());
        }
    }
    Ok(())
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

impl ErrorPoints<'_> {
    /// As many abscissae, ordinates and errors; `what` names the points in the error.
    pub fn check(&self, what: &str) -> anyhow::Result<()> {
        if self.x.len() != self.y.len() || self.y.len() != self.err.len() {
            bail!(
                "{what}: {} x, {} y and {} err",
                self.x.len(),
                self.y.len(),
                self.err.len()
            );
        }
        Ok(())
    }
}

/// The centres of the bins between consecutive `edges`.
pub fn bin_centres(edges: &[f64]) -> Vec<f64> {
    edges.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect()
}

/// A curve reduced to the points that can be drawn (finite, and positive on log axes).
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// (x, y) in the order given.
    pub points: Vec<(f64, f64)>,
}

impl Curve {
    /// The points of `x`, `y` that axes of these kinds can draw.
    pub fn on_axes(label: String, x: &[f64], y: &[f64], log_x: bool, log_y: bool) -> Curve {
        let points = x
            .iter()
            .zip(y)
            .map(|(&x, &y)| (x, y))
            .filter(|&(x, y)| drawable(x, log_x) && drawable(y, log_y))
            .collect();
        Curve { label, points }
    }
}

/// One vertical error bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bar {
    /// Abscissa.
    pub x: f64,
    /// Lower end; `None` where a log axis cuts the bar (the end is not positive).
    pub low: Option<f64>,
    /// The point itself.
    pub mean: f64,
    /// Upper end.
    pub high: f64,
}

impl Bar {
    /// The bars of `points` that axes of these kinds can draw: a point that is not
    /// finite (or not positive on a log axis) is left out; an error that is not finite
    /// draws no bar.
    pub fn of(points: &ErrorPoints, log_x: bool, log_y: bool) -> Vec<Bar> {
        (0..points.x.len())
            .filter_map(|i| {
                let (x, y, e) = (points.x[i], points.y[i], points.err[i].abs());
                let e = if e.is_finite() { e } else { 0.0 };
                let low = Some(y - e).filter(|&l| drawable(l, log_y));
                (drawable(x, log_x) && drawable(y, log_y)).then_some(Bar {
                    x,
                    low,
                    mean: y,
                    high: y + e,
                })
            })
            .collect()
    }

    /// The lowest value the bar reaches: its lower end, or the point where that is cut.
    pub fn bottom(&self) -> f64 {
        self.low.unwrap_or(self.mean)
    }
}
