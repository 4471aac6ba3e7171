//! SVG and PNG figures of sweep results: time series, flux laws, velocity PDFs; and the
//! accuracy benchmark's error-against-cost (Pareto) figures.
//!
//! Owns: the layout and styling of the figure kinds, axis ranges, and writing each
//! figure as `<stem>.svg` and `<stem>.png` (parent directories created). Does not own: the
//! numbers drawn (ensembles, fits and histograms are computed elsewhere) or file naming.
//!
//! Text in the PNGs is drawn with DejaVu Sans compiled into the binary (the `dejavu`
//! crate, rasterised by plotters' `ab_glyph` feature), so figures need no system fonts
//! and no fontconfig: a fresh machine without fonts draws the same labels. The SVGs name
//! the font family and leave the glyphs to the viewer.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{bail, ensure, Context};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::symlog::SymLog;

/// Pixel size of every figure (the SVG uses the same numbers as its viewport).
pub const SIZE: (u32, u32) = (960, 640);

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
    check_series(series)?;
    let curves: Vec<Curve> = series
        .iter()
        .map(|s| Curve::linear(s.label.clone(), s.x, s.y))
        .collect();
    let fig = LineFigure {
        title,
        x_label,
        y_label,
        curves,
        legend: SeriesLabelPosition::LowerRight,
        sequential: false,
        log_y: false,
    };
    write_both(stem, &fig)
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
    check_series(series)?;
    let curves: Vec<Curve> = series
        .iter()
        .map(|s| Curve::on_axes(s.label.clone(), s.x, s.y, false, log_y))
        .collect();
    let fig = LineFigure {
        title,
        x_label,
        y_label,
        curves,
        legend: SeriesLabelPosition::LowerRight,
        sequential: true,
        log_y,
    };
    write_both(stem, &fig)
}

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
    write_both(stem, &points_figure(title, p)?)
}

/// Panels of [`PointSets`] side by side, each `(caption, sets)`, under one `title`, to
/// `<stem>.svg` and `<stem>.png` (each panel as wide as [`SIZE`] is high).
pub fn point_panels(stem: &Path, title: &str, panels: &[(&str, PointSets)]) -> anyhow::Result<()> {
    let figures = panels
        .iter()
        .map(|(caption, p)| points_figure(caption, p))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let size = (SIZE.1 * panels.len().max(1) as u32, SIZE.1 + 40);
    write_sized(stem, &PanelsFigure { title, figures }, size)
}

/// [`PointSets`] reduced to what can be drawn.
fn points_figure<'a>(title: &'a str, p: &'a PointSets) -> anyhow::Result<PointsFigure<'a>> {
    let mut sets = Vec::with_capacity(p.sets.len());
    for (label, pts) in &p.sets {
        if pts.x.len() != pts.y.len() || pts.y.len() != pts.err.len() {
            bail!(
                "point_sets: {label} has {} x, {} y and {} err",
                pts.x.len(),
                pts.y.len(),
                pts.err.len()
            );
        }
        let bars: Vec<Bar> = (0..pts.x.len())
            .filter_map(|i| {
                let (x, y, e) = (pts.x[i], pts.y[i], pts.err[i].abs());
                let e = if e.is_finite() { e } else { 0.0 };
                let low = Some(y - e).filter(|&l| drawable(l, p.log_y));
                (drawable(x, p.log_x) && drawable(y, p.log_y)).then_some((x, low, y, y + e))
            })
            .collect();
        sets.push((label.clone(), bars));
    }
    let markers = p
        .markers
        .iter()
        .filter(|m| drawable(m.1, p.log_x))
        .cloned()
        .collect();
    Ok(PointsFigure {
        title,
        x_label: p.x_label,
        y_label: p.y_label,
        sets,
        markers,
        log_x: p.log_x,
        log_y: p.log_y,
    })
}

/// Mean flux against u* with error bars and fitted curves; when `log_log`, a log u* axis
/// and a symmetric-log q axis ([`SymLog`]: logarithmic over the [`LOG_DECADES`] below the
/// largest flux, linear through zero under that), so every point is drawn, the zero and
/// slightly negative sub-threshold fluxes included (a u* ≤ 0 puts u* on a symmetric-log
/// axis too).
pub fn flux_law(
    stem: &Path,
    title: &str,
    points: &ErrorPoints,
    curves: &[Series],
    log_log: bool,
) -> anyhow::Result<()> {
    if points.x.len() != points.y.len() || points.y.len() != points.err.len() {
        bail!(
            "flux_law: points have {} x, {} y and {} err",
            points.x.len(),
            points.y.len(),
            points.err.len()
        );
    }
    check_series(curves)?;
    let fig = FluxFigure {
        title,
        bars: flux_bars(points),
        curves: curves
            .iter()
            .map(|c| Curve::new(c.label.clone(), c.x, c.y, false))
            .collect(),
        log_log,
    };
    write_both(stem, &fig)
}

/// Velocity PDFs, one curve per label, density against the centres of the shared bins.
pub fn pdfs(
    stem: &Path,
    title: &str,
    edges: &[f64],
    pdfs: &[(String, Vec<f64>)],
) -> anyhow::Result<()> {
    pdf_figure(stem, title, edges, pdfs, false)
}

/// [`pdfs`] on a logarithmic density axis (empty bins are left out), so that the tail of
/// saltating grains and the gap before it show beside the creep peak.
pub fn pdfs_log(
    stem: &Path,
    title: &str,
    edges: &[f64],
    pdfs: &[(String, Vec<f64>)],
) -> anyhow::Result<()> {
    pdf_figure(stem, title, edges, pdfs, true)
}

fn pdf_figure(
    stem: &Path,
    title: &str,
    edges: &[f64],
    pdfs: &[(String, Vec<f64>)],
    log_y: bool,
) -> anyhow::Result<()> {
    if edges.len() < 2 {
        bail!("pdfs: need at least two bin edges, got {}", edges.len());
    }
    let centres: Vec<f64> = edges.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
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
    let fig = LineFigure {
        title,
        x_label: "v_x",
        y_label: "probability density",
        curves,
        legend: SeriesLabelPosition::UpperRight,
        sequential: true,
        log_y,
    };
    write_both(stem, &fig)
}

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
    let mut out = Vec::with_capacity(series.len());
    for s in series {
        let n = s.x.len();
        if s.y.len() != n || s.err.len() != n || s.tags.len() != n {
            bail!(
                "pareto: series {} has {} x, {} y, {} err and {} tags",
                s.label,
                n,
                s.y.len(),
                s.err.len(),
                s.tags.len()
            );
        }
        let points = ErrorPoints {
            x: s.x,
            y: s.y,
            err: s.err,
        };
        let bars = error_bars(&points, true);
        let tags = (0..n)
            .filter(|&i| drawable(s.x[i], true) && drawable(s.y[i], true))
            .map(|i| s.tags[i].clone())
            .collect();
        out.push((s.label.clone(), bars, tags));
    }
    let fig = ParetoFigure {
        title,
        x_label,
        y_label,
        series: out,
        guide: guide.map(|(y, l)| (y, l.to_string())),
    };
    write_both(stem, &fig)
}

/// Renders `fig` twice, to `<stem>.svg` and `<stem>.png`.
fn write_both(stem: &Path, fig: &impl Figure) -> anyhow::Result<()> {
    write_sized(stem, fig, SIZE)
}

/// [`write_both`] at another pixel size (a figure of several panels).
pub(super) fn write_sized(stem: &Path, fig: &impl Figure, size: (u32, u32)) -> anyhow::Result<()> {
    register_font()?;
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let svg = with_extension(stem, "svg");
    render(&svg, SVGBackend::new(&svg, size).into_drawing_area(), fig)?;
    let png = with_extension(stem, "png");
    render(
        &png,
        BitMapBackend::new(&png, size).into_drawing_area(),
        fig,
    )
}

fn render<DB: DrawingBackend>(
    path: &Path,
    root: DrawingArea<DB, Shift>,
    fig: &impl Figure,
) -> anyhow::Result<()> {
    // Each backend has its own error type; its text and the path are what a user needs.
    fig.draw_on(&root)
        .and_then(|()| root.present())
        .map_err(|e| anyhow::anyhow!("drawing {}: {e}", path.display()))
}

/// A figure drawable on any plotters backend (here: SVG and bitmap).
pub(super) trait Figure {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

pub(super) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// `<stem>.<ext>`, appending rather than replacing so a stem like `q_u0.5` keeps its dot.
fn with_extension(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

/// plotters looks fonts up by family name; registering DejaVu Sans as "sans-serif" makes
/// every label use the embedded font. Done once per process.
fn register_font() -> anyhow::Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        let bytes = dejavu::sans::regular();
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
    });
    // The bytes are a TTF compiled into the binary, so this would be a packaging defect.
    ensure!(ok, "the embedded DejaVu Sans font did not parse");
    Ok(())
}

/// A curve reduced to the points that can be drawn (finite, and positive on log axes).
struct Curve {
    label: String,
    points: Vec<(f64, f64)>,
}

impl Curve {
    fn new(label: String, x: &[f64], y: &[f64], log_log: bool) -> Curve {
        let points = x
            .iter()
            .zip(y)
            .map(|(&x, &y)| (x, y))
            .filter(|&(x, y)| drawable(x, log_log) && drawable(y, log_log))
            .collect();
        Curve { label, points }
    }

    fn linear(label: String, x: &[f64], y: &[f64]) -> Curve {
        Curve::new(label, x, y, false)
    }

    fn on_axes(label: String, x: &[f64], y: &[f64], log_x: bool, log_y: bool) -> Curve {
        let points = x
            .iter()
            .zip(y)
            .map(|(&x, &y)| (x, y))
            .filter(|&(x, y)| drawable(x, log_x) && drawable(y, log_y))
            .collect();
        Curve { label, points }
    }
}

fn drawable(v: f64, log: bool) -> bool {
    v.is_finite() && (!log || v > 0.0)
}

fn check_series(series: &[Series]) -> anyhow::Result<()> {
    for s in series {
        if s.x.len() != s.y.len() {
            bail!("series {}: {} x but {} y", s.label, s.x.len(), s.y.len());
        }
    }
    Ok(())
}

/// One error bar: (x, low, mean, high); `low` is None when it is cut by a log axis.
type Bar = (f64, Option<f64>, f64, f64);

fn error_bars(points: &ErrorPoints, log_log: bool) -> Vec<Bar> {
    (0..points.x.len())
        .filter_map(|i| {
            let (x, y, e) = (points.x[i], points.y[i], points.err[i].abs());
            let e = if e.is_finite() { e } else { 0.0 };
            let low = Some(y - e).filter(|&l| drawable(l, log_log));
            (drawable(x, log_log) && drawable(y, log_log)).then_some((x, low, y, y + e))
        })
        .collect()
}

/// One error bar of the flux figure, on axes that show every finite value:
/// (x, low, mean, high).
type FluxBar = (f64, f64, f64, f64);

fn flux_bars(points: &ErrorPoints) -> Vec<FluxBar> {
    (0..points.x.len())
        .filter_map(|i| {
            let (x, y, e) = (points.x[i], points.y[i], points.err[i].abs());
            let e = if e.is_finite() { e } else { 0.0 };
            (x.is_finite() && y.is_finite()).then_some((x, y - e, y, y + e))
        })
        .collect()
}

/// Decades a log axis spans at most below its largest value (the Pareto figures), and the
/// decades the flux figure's symmetric-log axis draws logarithmically. Below-threshold
/// fluxes are noise around zero; on a log axis a 1e-9 one would squeeze every real flux
/// into the top strip of the figure, so the flux axis turns linear there instead.
const LOG_DECADES: f64 = 4.0;

/// The linear threshold of a symmetric-log axis over `values`: the decade [`LOG_DECADES`]
/// below the decade of the largest |value| (1 when all are zero).
fn symlog_threshold(values: impl Iterator<Item = f64>) -> f64 {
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
pub(super) fn padded_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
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

pub(super) fn colour(i: usize) -> RGBColor {
    // Palette99 mixes too-light yellows into the first ten; a fixed, print-safe list.
    const COLOURS: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(23, 190, 207),
    ];
    COLOURS[i % COLOURS.len()]
}

/// The i-th of n colours along viridis, stopping short of its last, too pale, yellows.
fn sequential_colour(i: usize, n: usize) -> RGBColor {
    let f = if n > 1 {
        i as f32 / (n - 1) as f32
    } else {
        0.0
    };
    ViridisRGB.get_color(0.85 * f)
}

/// Line curves on linear axes: time series and PDFs.
struct LineFigure<'a> {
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

impl Figure for LineFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let all = || self.curves.iter().flat_map(|c| c.points.iter());
        let x = padded_range(all().map(|p| p.0), false);
        let y = padded_range(all().map(|p| p.1), self.log_y);
        if self.log_y {
            self.draw_in(root, x.0..x.1, (y.0..y.1).log_scale(), y)
        } else {
            self.draw_in(root, x.0..x.1, y.0..y.1, y)
        }
    }
}

impl LineFigure<'_> {
    /// The body shared by both y axis kinds; points outside `y_range` (below a capped log
    /// axis) are left out, since plotters does not clip lines.
    fn draw_in<DB, X, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        x: X,
        y: Y,
        y_range: (f64, f64),
    ) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let mut chart = chart_builder(root, self.title).build_cartesian_2d(x, y)?;
        configure_mesh(&mut chart, self.x_label, self.y_label)?;
        for (i, c) in self.curves.iter().enumerate() {
            let colour = if self.sequential {
                sequential_colour(i, self.curves.len())
            } else {
                colour(i)
            };
            let style = colour.stroke_width(2);
            let inside = c
                .points
                .iter()
                .copied()
                .filter(|p| p.1 >= y_range.0 && p.1 <= y_range.1);
            chart
                .draw_series(LineSeries::new(inside, style))?
                .label(c.label.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        }
        draw_legend(&mut chart, !self.curves.is_empty(), self.legend.clone())
    }
}

/// Error-bar sets joined by lines, with vertical markers ([`point_sets`]).
struct PointsFigure<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    sets: Vec<(String, Vec<Bar>)>,
    markers: Vec<(String, f64)>,
    log_x: bool,
    log_y: bool,
}

impl Figure for PointsFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let bars = || self.sets.iter().flat_map(|s| s.1.iter());
        let xs = bars().map(|b| b.0).chain(self.markers.iter().map(|m| m.1));
        let x = padded_range(xs, self.log_x);
        let y = padded_range(bars().flat_map(|b| [b.1.unwrap_or(b.2), b.3]), self.log_y);
        match (self.log_x, self.log_y) {
            (false, false) => self.draw_in(root, x.0..x.1, y.0..y.1, y),
            (true, false) => self.draw_in(root, (x.0..x.1).log_scale(), y.0..y.1, y),
            (false, true) => self.draw_in(root, x.0..x.1, (y.0..y.1).log_scale(), y),
            (true, true) => self.draw_in(root, (x.0..x.1).log_scale(), (y.0..y.1).log_scale(), y),
        }
    }
}

impl PointsFigure<'_> {
    fn draw_in<DB, X, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        x: X,
        y: Y,
        y_range: (f64, f64),
    ) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let (y_floor, y_top) = y_range;
        let mut chart = chart_builder(root, self.title).build_cartesian_2d(x, y)?;
        configure_mesh(&mut chart, self.x_label, self.y_label)?;
        for (i, (label, bars)) in self.sets.iter().enumerate() {
            let c = colour(i);
            let style = c.stroke_width(2);
            let shown: Vec<&Bar> = bars.iter().filter(|b| b.2 >= y_floor).collect();
            chart
                .draw_series(LineSeries::new(shown.iter().map(|b| (b.0, b.2)), style))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            chart.draw_series(shown.iter().map(|b| {
                let lo = b.1.map_or(y_floor, |l| l.max(y_floor));
                ErrorBar::new_vertical(b.0, lo, b.2, b.3.min(y_top), c.filled(), 6)
            }))?;
        }
        for (i, (label, xm)) in self.markers.iter().enumerate() {
            let style = colour(self.sets.len() + i).stroke_width(2);
            chart
                .draw_series(LineSeries::new([(*xm, y_floor), (*xm, y_top)], style))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new([(x + 10, y - 6), (x + 10, y + 6)], style));
        }
        let any = !self.sets.is_empty() || !self.markers.is_empty();
        draw_legend(&mut chart, any, SeriesLabelPosition::UpperLeft)
    }
}

/// Point figures side by side under one title ([`point_panels`]).
struct PanelsFigure<'a> {
    title: &'a str,
    figures: Vec<PointsFigure<'a>>,
}

impl Figure for PanelsFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let root = root.titled(self.title, ("sans-serif", 24))?;
        let areas = root.split_evenly((1, self.figures.len().max(1)));
        for (f, area) in self.figures.iter().zip(&areas) {
            f.draw_on(area)?;
        }
        Ok(())
    }
}

/// Mean flux with error bars and fitted curves, on linear or log–log axes.
struct FluxFigure<'a> {
    title: &'a str,
    bars: Vec<FluxBar>,
    curves: Vec<Curve>,
    log_log: bool,
}

impl Figure for FluxFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let xs = || {
            self.bars.iter().map(|b| b.0).chain(
                self.curves
                    .iter()
                    .flat_map(|c| c.points.iter().map(|p| p.0)),
            )
        };
        let ys = || {
            self.bars.iter().flat_map(|b| [b.1, b.3]).chain(
                self.curves
                    .iter()
                    .flat_map(|c| c.points.iter().map(|p| p.1)),
            )
        };
        if !self.log_log {
            let (x, y) = (padded_range(xs(), false), padded_range(ys(), false));
            return self.draw_in(root, x.0..x.1, y.0..y.1, y, "mean saturated flux q");
        }
        let y = SymLog::padded(ys(), symlog_threshold(ys()));
        let y_desc = format!(
            "mean saturated flux q (log above {}, linear below)",
            tick_label(&y.threshold())
        );
        let y_range = (y.range().start, y.range().end);
        if xs().all(|x| x > 0.0) {
            let x = padded_range(xs(), true);
            self.draw_in(root, (x.0..x.1).log_scale(), y, y_range, &y_desc)
        } else {
            let smallest = xs().filter(|&x| x > 0.0).fold(f64::INFINITY, f64::min);
            let c = if smallest.is_finite() { smallest } else { 1.0 };
            self.draw_in(root, SymLog::padded(xs(), c), y, y_range, &y_desc)
        }
    }
}

impl FluxFigure<'_> {
    /// The body shared by every axis kind. `y_range` is the y axis's extent: curves are
    /// kept inside it (plotters does not clip lines to the plotting area).
    fn draw_in<DB, X, Y>(
        &self,
        root: &DrawingArea<DB, Shift>,
        x: X,
        y: Y,
        y_range: (f64, f64),
        y_desc: &str,
    ) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let (y_floor, y_top) = y_range;
        let mut chart = chart_builder(root, self.title).build_cartesian_2d(x, y)?;
        configure_mesh(&mut chart, "u*", y_desc)?;
        let black = BLACK.stroke_width(1);
        chart
            .draw_series(self.bars.iter().map(|&(x, lo, mean, hi)| {
                ErrorBar::new_vertical(x, lo, mean, hi, black.filled(), 6)
            }))?
            .label("ensemble mean ± standard error")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, BLACK.filled()));
        for (i, c) in self.curves.iter().enumerate() {
            let style = colour(i).stroke_width(2);
            let inside = c
                .points
                .iter()
                .copied()
                .filter(|p| p.1 >= y_floor && p.1 <= y_top);
            chart
                .draw_series(LineSeries::new(inside, style))?
                .label(c.label.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        }
        draw_legend(&mut chart, true, SeriesLabelPosition::UpperLeft)
    }
}

/// Tagged error-bar series joined by lines, on log–log axes.
struct ParetoFigure<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    /// Label, bars (x, low, y, high) and one tag per bar.
    series: Vec<(String, Vec<Bar>, Vec<String>)>,
    guide: Option<(f64, String)>,
}

impl Figure for ParetoFigure<'_> {
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let bars = || self.series.iter().flat_map(|s| s.1.iter());
        // Whole decades on x, so that a narrow cost range still gets labelled ticks.
        let x = padded_range(bars().map(|b| b.0), true);
        let x = (
            10f64.powf(x.0.log10().floor()),
            10f64.powf(x.1.log10().ceil()),
        );
        let ys = bars().flat_map(|b| [b.2, b.3]).chain(
            self.guide
                .as_ref()
                .map(|g| g.0)
                .filter(|&g| drawable(g, true)),
        );
        let y = padded_range(ys, true);
        let mut chart = chart_builder(root, self.title)
            .build_cartesian_2d((x.0..x.1).log_scale(), (y.0..y.1).log_scale())?;
        configure_mesh(&mut chart, self.x_label, self.y_label)?;
        if let Some((g, label)) = self.guide.as_ref().filter(|g| drawable(g.0, true)) {
            let style = RGBColor(120, 120, 120).stroke_width(1);
            chart
                .draw_series(LineSeries::new([(x.0, *g), (x.1, *g)], style))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        }
        for (i, (label, bars, tags)) in self.series.iter().enumerate() {
            let c = colour(i);
            let style = c.stroke_width(2);
            let shown: Vec<(&Bar, &String)> =
                bars.iter().zip(tags).filter(|(b, _)| b.2 >= y.0).collect();
            chart
                .draw_series(LineSeries::new(
                    shown.iter().map(|(b, _)| (b.0, b.2)),
                    style,
                ))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            chart.draw_series(shown.iter().map(|(b, _)| {
                let lo = b.1.map_or(y.0, |l| l.max(y.0));
                ErrorBar::new_vertical(b.0, lo, b.2, b.3, c.filled(), 6)
            }))?;
            chart.draw_series(shown.iter().map(|(b, tag)| {
                EmptyElement::at((b.0, b.2))
                    + Text::new((*tag).clone(), (6, -16), ("sans-serif", 13).into_font())
            }))?;
        }
        draw_legend(
            &mut chart,
            !self.series.is_empty(),
            SeriesLabelPosition::UpperRight,
        )
    }
}

fn chart_builder<'a, 'b, DB: DrawingBackend>(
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

fn draw_legend<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    any: bool,
    at: SeriesLabelPosition,
) -> DrawResult<DB>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    if !any {
        return Ok(());
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .position(at)
        .draw()
}

/// Grid, tick labels and axis names, with tidy numbers on either axis kind.
fn configure_mesh<'a, DB, X, Y>(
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

/// A tick value with at most four significant digits and no float noise
/// (0.30000000000000004 → "0.3"), in scientific notation when very small or large.
pub(super) fn tick_label(v: &f64) -> String {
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A fresh directory under the system temp dir, unique per test.
    fn scratch_dir(test: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("sweep-plot-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    /// Checks both files of a figure: the SVG is non-empty and has the title, the PNG
    /// decodes at `SIZE` and has dark pixels in the caption band (the title's glyphs,
    /// which only appear if the embedded font was found and rasterised).
    fn assert_figure(stem: &Path, title: &str) {
        let svg = std::fs::read_to_string(with_extension(stem, "svg")).expect("SVG written");
        assert!(
            svg.starts_with("<svg") && svg.contains(title),
            "SVG lacks the title {title:?}"
        );
        let png = image::open(with_extension(stem, "png"))
            .expect("PNG decodes")
            .to_luma8();
        assert_eq!(png.dimensions(), SIZE);
        let dark_in_caption = (0..SIZE.0)
            .flat_map(|x| (0..40).map(move |y| (x, y)))
            .filter(|&(x, y)| png.get_pixel(x, y).0[0] < 128)
            .count();
        assert!(
            dark_in_caption > 100,
            "title not rasterised: {dark_in_caption} dark pixels"
        );
    }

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
        pdfs(&stem, "Velocity PDFs", &edges, &pdfs_in).unwrap();
        assert_figure(&stem, "Velocity PDFs");
        let svg = std::fs::read_to_string(with_extension(&stem, "svg")).unwrap();
        assert!(
            svg.contains("u* = 0.4") && svg.contains("u* = 0.8"),
            "legend labels missing"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn pareto_draws_tagged_series_and_leaves_out_zero_errors() {
        let dir = scratch_dir("pareto");
        let tags: Vec<String> = ["0.04", "0.02", "0.01"].map(String::from).to_vec();
        let series = [
            TaggedPoints {
                label: "dt_drag (strang)".into(),
                x: &[10.0, 20.0, 40.0],
                y: &[0.02, 0.005, 0.0],
                err: &[0.004, 0.01, 0.003],
                tags: &tags,
            },
            TaggedPoints {
                label: "t_c".into(),
                x: &[5.0, 50.0, 500.0],
                y: &[0.03, 0.004, 0.001],
                err: &[0.002, 0.002, 0.002],
                tags: &tags,
            },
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
        let svg = std::fs::read_to_string(with_extension(&stem, "svg")).unwrap();
        assert!(svg.contains("0.04") && svg.contains("t_c") && svg.contains("1 %"));
        let bad = [TaggedPoints {
            tags: &tags[..1],
            ..TaggedPoints {
                label: "b".into(),
                x: &[1.0],
                y: &[1.0],
                err: &[0.0],
                tags: &[],
            }
        }];
        assert!(pareto(&dir.join("b"), "t", "x", "y", &bad, None).is_ok());
        let mismatched = [TaggedPoints {
            label: "m".into(),
            x: &[1.0, 2.0],
            y: &[1.0],
            err: &[0.0],
            tags: &tags,
        }];
        assert!(pareto(&dir.join("m"), "t", "x", "y", &mismatched, None).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn mismatched_lengths_are_errors_not_panics() {
        let dir = scratch_dir("bad");
        let e = pdfs(
            &dir.join("p"),
            "t",
            &[0.0, 1.0, 2.0],
            &[("x".into(), vec![1.0])],
        );
        assert!(e.is_err());
        let bad = [Series {
            label: "s".into(),
            x: &[1.0, 2.0],
            y: &[1.0],
        }];
        assert!(time_series(&dir.join("t"), "t", "x", "y", &bad).is_err());
        let points = ErrorPoints {
            x: &[1.0],
            y: &[1.0, 2.0],
            err: &[0.1],
        };
        assert!(flux_law(&dir.join("f"), "t", &points, &[], false).is_err());
        let _ = std::fs::remove_dir_all(dir);
    }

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
