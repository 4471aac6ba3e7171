//! The accuracy benchmark's figure: error against cost on log–log axes, one joined,
//! tagged series per knob, drawn with the plotting kit ([`crate::figures::kit`]).

use std::path::Path;

use anyhow::ensure;
use plotters::prelude::*;

use crate::figures::kit::axes::{drawable, padded_range, Axis};
use crate::figures::kit::colours::colour;
use crate::figures::kit::legend::Key;
use crate::figures::kit::marks::Bar;
use crate::figures::kit::plot::{Layer, Mark, Plot};
use crate::figures::kit::{write_both, ErrorPoints};

/// One series of a Pareto figure: points joined in the given order, each with a vertical
/// error bar and a short tag (e.g. the knob value) beside it.
pub struct TaggedPoints<'a> {
    /// Legend label.
    pub label: String,
    /// Abscissae (cost).
    pub x: &'a [f64],
    /// Ordinates (error).
    pub y: &'a [f64],
    /// Half-widths of the error bars (0: none).
    pub err: &'a [f64],
    /// Text beside each point.
    pub tags: &'a [String],
}

/// Error against cost on log–log axes: one joined, tagged series per knob, with error bars,
/// and an optional horizontal guide (a target) with its label. Points that are not
/// positive are left out; a bar whose lower end is not positive is cut at the axis.
pub fn pareto(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[TaggedPoints],
    guide: Option<(f64, &str)>,
) -> anyhow::Result<()> {
    let mut kept = Vec::with_capacity(series.len());
    for s in series {
        let n = s.x.len();
        let points = ErrorPoints {
            x: s.x,
            y: s.y,
            err: s.err,
        };
        points.check(&format!("pareto: series {}", s.label))?;
        ensure!(
            s.tags.len() == n,
            "pareto: series {}: {} tags for {n} points",
            s.label,
            s.tags.len()
        );
        let tags: Vec<String> = (0..n)
            .filter(|&i| drawable(s.x[i], true) && drawable(s.y[i], true))
            .map(|i| s.tags[i].clone())
            .collect();
        kept.push((&s.label, Bar::of(&points, true, true), tags));
    }
    let guide = guide.filter(|g| drawable(g.0, true));
    let bars = || kept.iter().flat_map(|s| s.1.iter());
    // Whole decades on x, so that a narrow cost range still gets labelled ticks.
    let x = padded_range(bars().map(|b| b.x), true);
    let x = (
        10f64.powf(x.0.log10().floor()),
        10f64.powf(x.1.log10().ceil()),
    );
    let ys = bars()
        .flat_map(|b| [b.mean, b.high])
        .chain(guide.map(|g| g.0));
    let y = padded_range(ys, true);
    let mut layers = Vec::new();
    if let Some((g, label)) = guide {
        let style = RGBColor(120, 120, 120).stroke_width(1);
        layers.push(Layer::labelled(
            Mark::HLine { y: g, style },
            label,
            Key::Line(style),
        ));
    }
    for (i, (label, bars, tags)) in kept.iter().enumerate() {
        let c = colour(i);
        let style = c.stroke_width(2);
        let at: Vec<(f64, f64)> = bars.iter().map(|b| (b.x, b.mean)).collect();
        let line = Mark::Line {
            points: at.clone(),
            style,
        };
        layers.push(Layer::labelled(line, *label, Key::Line(style)));
        layers.push(Layer::unlabelled(Mark::Bars {
            bars: bars.clone(),
            style: c.filled(),
        }));
        layers.push(Layer::unlabelled(Mark::Tags {
            at,
            text: tags.clone(),
        }));
    }
    let plot = Plot {
        title,
        x_desc: x_label,
        y_desc: y_label,
        x: Axis::Log(x.0, x.1),
        y: Axis::Log(y.0, y.1),
        layers,
        legend: (!kept.is_empty()).then_some(SeriesLabelPosition::UpperRight),
    };
    write_both(stem, &plot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::kit::testing::{assert_figure, scratch_dir, svg};

    fn tagged<'a>(
        label: &str,
        x: &'a [f64],
        y: &'a [f64],
        err: &'a [f64],
        tags: &'a [String],
    ) -> TaggedPoints<'a> {
        let label = label.into();
        TaggedPoints {
            label,
            x,
            y,
            err,
            tags,
        }
    }

    #[test]
    fn pareto_draws_tagged_series_and_leaves_out_zero_errors() {
        let dir = scratch_dir("pareto");
        let tags: Vec<String> = ["0.04", "0.02", "0.01"].map(String::from).to_vec();
        let series = [
            tagged(
                "dt_drag (strang)",
                &[10.0, 20.0, 40.0],
                &[0.02, 0.005, 0.0],
                &[0.004, 0.01, 0.003],
                &tags,
            ),
            tagged(
                "t_c",
                &[5.0, 50.0, 500.0],
                &[0.03, 0.004, 0.001],
                &[0.002; 3],
                &tags,
            ),
        ];
        let stem = dir.join("pareto_scene");
        pareto(
            &stem,
            "Error against cost",
            "wall s",
            "|bias|",
            &series,
            Some((0.01, "1 %")),
        )
        .unwrap();
        assert_figure(&stem, "Error against cost");
        let svg = svg(&stem);
        assert!(svg.contains("0.04") && svg.contains("t_c") && svg.contains("1 %"));
        let bad = [tagged("b", &[1.0], &[1.0], &[0.0], &tags[..1])];
        assert!(pareto(&dir.join("b"), "t", "x", "y", &bad, None).is_ok());
        let mismatched = [tagged("m", &[1.0, 2.0], &[1.0], &[0.0], &tags)];
        assert!(pareto(&dir.join("m"), "t", "x", "y", &mismatched, None).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
