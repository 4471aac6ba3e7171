//! Writing a figure: the [`Figure`] trait any plotters backend draws, and each figure
//! rendered twice, to `<stem>.svg` and `<stem>.png` (parent directories created).
//!
//! Text in the PNGs is drawn with DejaVu Sans compiled into the binary (the `dejavu`
//! crate, rasterised by plotters' `ab_glyph` feature), so figures need no system fonts
//! and no fontconfig: a fresh machine without fonts draws the same labels. The SVGs name
//! the font family and leave the glyphs to the viewer.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use anyhow::{ensure, Context};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Pixel size of every figure (the SVG uses the same numbers as its viewport).
pub const SIZE: (u32, u32) = (960, 640);

/// A figure drawable on any plotters backend (here: SVG and bitmap).
pub trait Figure {
    /// Draws the whole figure on `root`.
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// What drawing on a backend returns.
pub type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Renders `fig` twice, to `<stem>.svg` and `<stem>.png`, at [`SIZE`].
pub fn write_both(stem: &Path, fig: &impl Figure) -> anyhow::Result<()> {
    write_sized(stem, fig, SIZE)
}

/// [`write_both`] at another pixel size (a figure of several panels).
pub fn write_sized(stem: &Path, fig: &impl Figure, size: (u32, u32)) -> anyhow::Result<()> {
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

/// `<stem>.<ext>`, appending rather than replacing so a stem like `q_u0.5` keeps its dot.
pub fn with_extension(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

/// DejaVu Sans, the TTF the figures and the movie frames draw their text with. One
/// function that is never inlined, so the binary holds the font's 757 kB once: the
/// `dejavu` crate's accessor is small enough to be inlined, and each codegen unit that
/// inlines it gets its own copy of the bytes.
#[inline(never)]
pub fn dejavu_sans() -> &'static [u8] {
    dejavu::sans::regular()
}

/// plotters looks fonts up by family name; registering DejaVu Sans as "sans-serif" makes
/// every label use the embedded font. Done once per process.
fn register_font() -> anyhow::Result<()> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        let bytes = dejavu_sans();
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
    });
    // The bytes are a TTF compiled into the binary, so this would be a packaging defect.
    ensure!(ok, "the embedded DejaVu Sans font did not parse");
    Ok(())
}
