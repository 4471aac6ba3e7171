//! The legend: the key drawn beside a series' label, and the box of labels itself.

use plotters::element::DynElement;
use plotters::prelude::*;

use super::DrawResult;

/// The key of a legend entry: what the series looks like, drawn at the entry's position.
#[derive(Debug, Clone, Copy)]
pub enum Key {
    /// A short horizontal line (a curve).
    Line(ShapeStyle),
    /// A short vertical line (a vertical marker).
    Tick(ShapeStyle),
    /// A dot of the given radius (points).
    Dot(u32, ShapeStyle),
}

impl Key {
    /// The key's element at the legend entry's backend coordinates.
    pub fn at<'a, DB: DrawingBackend>(self, (x, y): (i32, i32)) -> DynElement<'a, DB, (i32, i32)> {
        match self {
            Key::Line(style) => PathElement::new([(x, y), (x + 20, y)], style).into_dyn(),
            Key::Tick(style) => {
                PathElement::new([(x + 10, y - 6), (x + 10, y + 6)], style).into_dyn()
            }
            Key::Dot(radius, style) => Circle::new((x + 10, y), radius, style).into_dyn(),
        }
    }
}

/// The box of series labels at `at`, in `font_size` text on a translucent white ground.
pub fn draw<'a, DB, CT>(
    chart: &mut ChartContext<'a, DB, CT>,
    at: SeriesLabelPosition,
    font_size: u32,
) -> DrawResult<DB>
where
    DB: DrawingBackend + 'a,
    CT: CoordTranslate,
{
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", font_size))
        .position(at)
        .draw()
}
