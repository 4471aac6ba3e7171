//! Text on the movie's frames: DejaVu Sans (embedded by the `dejavu` crate, handed out by
//! [`crate::figures::kit::write::dejavu_sans`] as to the figures) rasterised by
//! `ab_glyph`, its coverage mapped to three palette inks, so no system font is needed.
//!
//! Owns glyph layout along one line and the coverage → ink thresholds; knows nothing of
//! what the text says ([`super::render`]).

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};

/// Draws single lines of text at one size.
pub struct TextRenderer {
    font: FontRef<'static>,
    scale: PxScale,
}

impl TextRenderer {
    /// A renderer of text `px` pixels high.
    pub fn new(px: f32) -> Self {
        let font = FontRef::try_from_slice(crate::figures::kit::write::dejavu_sans())
            .expect("the embedded DejaVu Sans parses");
        TextRenderer {
            font,
            scale: PxScale::from(px),
        }
    }

    /// Advance width of `s` (px).
    pub fn width(&self, s: &str) -> f32 {
        let f = self.font.as_scaled(self.scale);
        s.chars().map(|c| f.h_advance(f.glyph_id(c))).sum()
    }

    /// Draws `s` with its baseline at row `baseline`, starting at column `x`, into a
    /// row-major index buffer `width` pixels wide. `inks` are the indices for coverage
    /// above 2/3, 1/3 and 1/6; fainter coverage leaves the background.
    pub fn draw(
        &self,
        pixels: &mut [u8],
        width: usize,
        x: i32,
        baseline: i32,
        s: &str,
        inks: [u8; 3],
    ) {
        let f = self.font.as_scaled(self.scale);
        let height = pixels.len() / width.max(1);
        let mut pen = x as f32;
        for c in s.chars() {
            let id = f.glyph_id(c);
            let glyph =
                id.with_scale_and_position(self.scale, ab_glyph::point(pen, baseline as f32));
            pen += f.h_advance(id);
            let Some(outline) = self.font.outline_glyph(glyph) else {
                continue;
            };
            let b = outline.px_bounds();
            outline.draw(|gx, gy, cov| {
                let ink = if cov > 2.0 / 3.0 {
                    inks[0]
                } else if cov > 1.0 / 3.0 {
                    inks[1]
                } else if cov > 1.0 / 6.0 {
                    inks[2]
                } else {
                    return;
                };
                let (px, py) = (b.min.x as i32 + gx as i32, b.min.y as i32 + gy as i32);
                if px >= 0 && py >= 0 && (px as usize) < width && (py as usize) < height {
                    pixels[py as usize * width + px as usize] = ink;
                }
            });
        }
    }
}
