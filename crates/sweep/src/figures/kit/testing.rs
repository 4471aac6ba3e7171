//! Helpers of the figure tests: a scratch directory, and a check that both files of a
//! figure were written and hold its title.

use std::path::{Path, PathBuf};

use super::write::with_extension;
use super::SIZE;

/// A fresh directory under the system temp dir, unique per test.
pub fn scratch_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sweep-plot-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The SVG of the figure at `stem`.
pub fn svg(stem: &Path) -> String {
    std::fs::read_to_string(with_extension(stem, "svg")).expect("SVG written")
}

/// Checks both files of a figure: the SVG is non-empty and has the title, the PNG
/// decodes at `SIZE` and has dark pixels in the caption band (the title's glyphs,
/// which only appear if the embedded font was found and rasterised).
pub fn assert_figure(stem: &Path, title: &str) {
    let svg = svg(stem);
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
