//! Colours: a fixed list of distinct, print-safe colours for unrelated series, and a
//! sequential map for series ordered by a parameter (so a trend reads off the colour).

use plotters::prelude::*;

/// The `i`-th of the distinct colours (the list repeats after eight).
pub fn colour(i: usize) -> RGBColor {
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
pub fn sequential_colour(i: usize, n: usize) -> RGBColor {
    let f = if n > 1 {
        i as f32 / (n - 1) as f32
    } else {
        0.0
    };
    ViridisRGB.get_color(0.85 * f)
}
