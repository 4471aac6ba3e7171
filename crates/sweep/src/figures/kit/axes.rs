//! Axes: the scale of an axis and its extent ([`Axis`]), the ranges figures give them
//! (padded so data do not sit on the frame, a log axis capped at [`LOG_DECADES`]), tidy
//! tick labels, and the frame every chart shares (caption, margins, grid, axis names).

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::symlog::SymLog;
use super::DrawResult;

/// Decades a log axis spans at most below its largest value, and the decades a
/// symmetric-log axis draws logarithmically ([`symlog_threshold`]). Below-threshold
/// fluxes are noise around zero; on a log axis a 1e-9 one would squeeze every real flux
/// into the top strip of the figure, so the flux axis turns linear there instead.
pub const LOG_DECADES: f64 = 4.0;

/// The scale of one axis and its extent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Axis {
    /// Linear from the first value to the second.
    Linear(f64, f64),
    /// Logarithmic from the first value to the second (both positive).
    Log(f64, f64),
    /// Symmetric-log ([`SymLog`]): linear through zero, logarithmic far from it.
    SymLog(SymLog),
}

impl Axis {
    /// Linear or logarithmic over `(lo, hi)`.
    pub fn new(range: (f64, f64), log: bool) -> Axis {
        if log {
            Axis::Log(range.0, range.1)
        } else {
            Axis::Linear(range.0, range.1)
        }
    }

    /// The smallest and largest value on the axis.
    pub fn range(&self) -> (f64, f64) {
        match *self {
            Axis::Linear(lo, hi) | Axis::Log(lo, hi) => (lo, hi),
            Axis::SymLog(s) => (s.range().start, s.range().end),
        }
    }
}

/// Whether `v` can be drawn: finite, and positive on a log axis.
pub fn drawable(v: f64, log: bool) -> bool {
    v.is_finite() && (!log || v > 0.0)
}

/// The linear threshold of a symmetric-log axis over `values`: the decade [`LOG_DECADES`]
/// below the decade of the largest |value| (1 when all are zero).
pub fn symlog_threshold(values: impl Iterator<Item = f64>) -> f64 {
    let top = values
        .filter(|v| v.is_finite())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    if top > 0.0 {
        10f64.powf(top.log10().floor() - LOG_DECADES)
    } else {
        1.0
    }
}

/// The smallest and largest of `values`, widened so that the range is never empty and
/// data do not sit on the frame: by 5 % on linear axes, by a factor on log axes (whose
/// span is also capped at [`LOG_DECADES`]).
pub fn padded_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
        (l.min(v), h.max(v))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        let lo = lo.max(hi * 10f64.powf(-LOG_DECADES));
        let (lo, hi) = if hi / lo < 1.01 {
            (lo / 2.0, hi * 2.0)
        } else {
            (lo, hi)
        };
        return (lo / 1.2, hi * 1.2);
    }
    let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
    (lo - 0.05 * span, hi + 0.05 * span)
}

/// A tick value with at most four significant digits and no float noise
/// (0.30000000000000004 → "0.3"), in scientific notation when very small or large.
pub fn tick_label(v: &f64) -> String {
    let v = *v;
    let magnitude = v.abs();
    if magnitude == 0.0 {
        return "0".into();
    }
    if !(1e-3..1e5).contains(&magnitude) {
        return format!("{v:.1e}");
    }
    let decimals = (3 - magnitude.log10().floor() as i32).max(0) as usize;
    let text = format!("{v:.decimals$}");
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The frame of a standard chart: its caption and the room for tick labels.
pub fn chart_builder<'a, 'b, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
) -> ChartBuilder<'a, 'b, DB> {
    let mut builder = ChartBuilder::on(root);
    builder
        .caption(title, ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80);
    builder
}

/// Grid, tick labels and axis names, with tidy numbers on either axis kind.
pub fn configure_mesh<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    x_desc: &str,
    y_desc: &str,
) -> DrawResult<DB>
where
    DB: DrawingBackend + 'a,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&tick_label)
        .y_label_formatter(&tick_label)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 18))
        .draw()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_are_tidy() {
        assert_eq!(tick_label(&(0.1 + 0.2)), "0.3");
        assert_eq!(tick_label(&2.0), "2");
        assert_eq!(tick_label(&-0.25), "-0.25");
        assert_eq!(tick_label(&1234.56), "1235");
        assert_eq!(tick_label(&1e-5), "1.0e-5");
        assert_eq!(tick_label(&0.0), "0");
    }

    #[test]
    fn log_range_spans_at_most_the_capped_decades() {
        let (lo, hi) = padded_range([1e-12, 3.0].into_iter(), true);
        assert!(
            hi > 3.0 && (hi / lo).log10() < LOG_DECADES + 0.2,
            "({lo}, {hi})"
        );
    }

    #[test]
    fn padded_range_is_never_empty() {
        assert_eq!(padded_range([2.0, 2.0].into_iter(), false), (1.9, 2.1));
        let (lo, hi) = padded_range(std::iter::empty(), true);
        assert!(lo > 0.0 && hi > lo);
        let (lo, hi) = padded_range([1e-3, 1e-3].into_iter(), true);
        assert!(lo > 0.0 && lo < 1e-3 && hi > 1e-3);
    }
}
