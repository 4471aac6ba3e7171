//! Rasterising one frame of the movie: the grains as disks in the box, the fluid profile
//! beside it, the bed surface and the time, into palette indices.
//!
//! Owns the picture's geometry (pixels per l0, margins, the profile panel), the fixed
//! palette and the colour modes. It draws on an indexed canvas (one byte a pixel, an index
//! into [`PALETTE`]), so the GIF encoder needs no colour quantisation. It does not run the
//! simulation ([`super::replay`]) nor encode files ([`super::gif`]).

use super::text::TextRenderer;
use sediment_core::fluid::FluidProfile;
use sediment_core::Scenario;

/// Pixels per l0: a small grain (d = 0.5) is 10 px across, the standard 32 × 16 box
/// 640 × 320 px.
pub const PX_PER_L0: f64 = 20.0;
/// Height of the title strip above the box (px).
const HEADER_PX: usize = 22;
/// Margin around the box (px).
const MARGIN_PX: usize = 6;
/// Width of the fluid-profile panel right of the box (px).
const PANEL_PX: usize = 70;
/// Gap between the box and the panel (px).
const GAP_PX: usize = 10;
/// Narrowest image (px): the title and the legend need it, even for a small box (which is
/// then drawn at the left).
const MIN_WIDTH_PX: usize = 600;

/// How grains are coloured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColorMode {
    /// Small and large grains.
    Size,
    /// Rest, creep, saltation, and flights not yet decided (the regimes observer).
    Regime,
    /// Speed |v|, on a ramp from 0 to u_f at the top of the box.
    Speed,
}

impl ColorMode {
    /// The accepted names, for messages.
    pub const ALLOWED: &'static str = "size, regime, speed";

    /// Parses a `--color` value.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "size" => Some(ColorMode::Size),
            "regime" => Some(ColorMode::Regime),
            "speed" => Some(ColorMode::Speed),
            _ => None,
        }
    }

    /// The name as given on the command line.
    pub fn name(self) -> &'static str {
        match self {
            ColorMode::Size => "size",
            ColorMode::Regime => "regime",
            ColorMode::Speed => "speed",
        }
    }
}

/// A grain's motion class in a frame, as the regimes observer knows it at that instant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionClass {
    /// Slower than the rest speed.
    Rest,
    /// Moving in contact, or in a flight already known to stay low.
    Creep,
    /// In a flight that has risen above the saltation level.
    Saltation,
    /// In a flight not (yet) above the saltation level: it may still become saltation.
    Flight,
}

impl MotionClass {
    /// The name written to the XYZ `class` column.
    pub fn name(self) -> &'static str {
        match self {
            MotionClass::Rest => "rest",
            MotionClass::Creep => "creep",
            MotionClass::Saltation => "saltation",
            MotionClass::Flight => "flight",
        }
    }
}

/// One grain as a frame shows it (positions l0, velocities l0/t0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameGrain {
    /// Horizontal position in [0, L).
    pub x: f64,
    /// Height of the centre above the plate.
    pub y: f64,
    /// Horizontal velocity.
    pub vx: f64,
    /// Vertical velocity.
    pub vy: f64,
    /// Radius.
    pub radius: f64,
    /// Motion class, when the regimes observer ran.
    pub class: Option<MotionClass>,
}

/// Everything one frame shows.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameData {
    /// Simulated time (t0).
    pub t: f64,
    /// The grains, by grain id.
    pub grains: Vec<FrameGrain>,
    /// Bed surface y_s (l0), when the regimes observer ran.
    pub bed_surface: Option<f64>,
}

// ----- the fixed palette -----
const BG: u8 = 0;
const INK: u8 = 1;
const INK_75: u8 = 2;
const INK_50: u8 = 3;
const INK_25: u8 = 4;
const FLUID: u8 = 5;
const SURFACE: u8 = 6;
const OUTLINE: u8 = 7;
const SMALL: u8 = 8;
const LARGE: u8 = 9;
const REST: u8 = 10;
const CREEP: u8 = 11;
const SALTATION: u8 = 12;
const FLIGHT: u8 = 13;
const BOX_FILL: u8 = 14;
const PLATE: u8 = 15;
/// First of the speed ramp's entries.
const RAMP0: u8 = 16;
/// Entries of the speed ramp.
const RAMP_N: usize = 16;

/// The palette as RGB triples: 32 entries (5-bit GIF codes).
pub const PALETTE: [[u8; 3]; 32] = {
    let mut p = [[0u8; 3]; 32];
    p[BG as usize] = [255, 255, 255];
    p[INK as usize] = [20, 20, 20];
    p[INK_75 as usize] = [80, 80, 80];
    p[INK_50 as usize] = [140, 140, 140];
    p[INK_25 as usize] = [200, 200, 200];
    p[FLUID as usize] = [30, 100, 200];
    p[SURFACE as usize] = [220, 40, 40];
    p[OUTLINE as usize] = [60, 50, 40];
    p[SMALL as usize] = [232, 196, 120];
    p[LARGE as usize] = [150, 90, 40];
    p[REST as usize] = [170, 170, 170];
    p[CREEP as usize] = [60, 140, 230];
    p[SALTATION as usize] = [230, 60, 40];
    p[FLIGHT as usize] = [250, 170, 40];
    p[BOX_FILL as usize] = [238, 244, 250];
    p[PLATE as usize] = [90, 90, 90];
    // A perceptual-ish ramp from dark violet through teal to yellow (viridis' end points).
    let stops: [[i32; 3]; 4] = [[68, 1, 84], [49, 104, 142], [53, 183, 121], [253, 231, 37]];
    let mut i = 0;
    while i < RAMP_N {
        let f = i * 3 * 256 / (RAMP_N - 1); // position along the 3 segments, ×256
        let seg = if f / 256 >= 3 { 2 } else { f / 256 };
        let w = (f - seg * 256) as i32;
        let (a, b) = (stops[seg], stops[seg + 1]);
        let mut c = 0;
        while c < 3 {
            p[RAMP0 as usize + i][c] = (a[c] + (b[c] - a[c]) * w / 256) as u8;
            c += 1;
        }
        i += 1;
    }
    p
};

/// The palette flattened to `r g b r g b …`, as the GIF encoder takes it.
pub fn palette_bytes() -> Vec<u8> {
    PALETTE.iter().flatten().copied().collect()
}

/// Picture geometry for a box of width L and height h (l0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// Box width L (l0).
    pub width_l0: f64,
    /// Box height h (l0).
    pub height_l0: f64,
    /// Box width in pixels.
    box_w: usize,
    /// Box height in pixels.
    box_h: usize,
}

impl Layout {
    /// The layout of a box at [`PX_PER_L0`].
    pub fn new(width_l0: f64, height_l0: f64) -> Self {
        Layout::scaled(width_l0, height_l0, PX_PER_L0)
    }

    /// The layout of a box at `px_per_l0` pixels per l0 (a report's clips are drawn
    /// smaller than `sweep movie`'s).
    pub fn scaled(width_l0: f64, height_l0: f64, px_per_l0: f64) -> Self {
        Layout {
            width_l0,
            height_l0,
            box_w: (width_l0 * px_per_l0).round().max(1.0) as usize,
            box_h: (height_l0 * px_per_l0).round().max(1.0) as usize,
        }
    }

    /// Image width (px).
    pub fn image_width(&self) -> usize {
        (MARGIN_PX + self.box_w + GAP_PX + PANEL_PX + MARGIN_PX).max(MIN_WIDTH_PX)
    }

    /// Image height (px).
    pub fn image_height(&self) -> usize {
        HEADER_PX + self.box_h + MARGIN_PX + 2
    }

    fn box_left(&self) -> usize {
        MARGIN_PX
    }

    fn box_top(&self) -> usize {
        HEADER_PX
    }

    /// Pixel row (fractional) of height y.
    fn row_of(&self, y: f64) -> f64 {
        self.box_top() as f64 + (self.height_l0 - y) * self.box_h as f64 / self.height_l0
    }

    /// Pixel column (fractional) of x.
    fn col_of(&self, x: f64) -> f64 {
        self.box_left() as f64 + x * self.box_w as f64 / self.width_l0
    }
}

/// The radius above which a grain counts as large: halfway between the smallest and the
/// largest (docs/model.md's mixture has two sizes; with one size no grain is large).
pub fn large_radius(radii: &[f64]) -> f64 {
    let (lo, hi) = radii
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &r| (a.min(r), b.max(r)));
    0.5 * (lo + hi)
}

/// Draws frames of one movie: the layout, the colour mode, the fluid, and the reusable
/// pixel buffer.
pub struct Renderer {
    layout: Layout,
    mode: ColorMode,
    fluid: FluidProfile,
    /// Title prefix: profile and u*.
    title: String,
    /// Radius (l0) above which a grain counts as large.
    large_radius: f64,
    /// Speed mapped to the top of the ramp (l0/t0).
    speed_max: f64,
    text: TextRenderer,
    pixels: Vec<u8>,
    /// The static background (box, plate, fluid panel), copied at the start of each frame.
    background: Vec<u8>,
}

impl Renderer {
    /// A renderer for a box, the fluid of scenario `s` and a colour mode; `radii` are the
    /// grains' radii (to tell large from small).
    pub fn new(layout: Layout, mode: ColorMode, s: &Scenario, radii: &[f64]) -> Self {
        let fluid = FluidProfile::from_scenario(s);
        let top = fluid.velocity(layout.height_l0);
        let speed_max = if top.is_finite() && top > 0.0 {
            top
        } else {
            1.0
        };
        let mut r = Renderer {
            layout,
            mode,
            fluid,
            title: format!("{} u* = {}", s.fluid.profile.name(), s.fluid.u_star),
            large_radius: large_radius(radii),
            speed_max,
            text: TextRenderer::new(13.0),
            pixels: vec![BG; layout.image_width() * layout.image_height()],
            background: Vec::new(),
        };
        r.draw_background();
        r.background = r.pixels.clone();
        r
    }

    /// Image width and height (px).
    pub fn size(&self) -> (usize, usize) {
        (self.layout.image_width(), self.layout.image_height())
    }

    /// Renders a frame; returns the palette indices, row-major, top row first.
    pub fn render(&mut self, f: &FrameData) -> &[u8] {
        self.pixels.copy_from_slice(&self.background);
        for g in &f.grains {
            let fill = self.fill_of(g);
            self.disk(g.x, g.y, g.radius, fill);
        }
        if let Some(ys) = f.bed_surface {
            self.surface_line(ys);
        }
        let header = format!("t = {:.2} t0   {}", f.t, self.title);
        let w = self.layout.image_width();
        self.text
            .draw(&mut self.pixels, w, MARGIN_PX as i32, 16, &header, INKS);
        self.legend(f.bed_surface.is_some());
        &self.pixels
    }

    fn fill_of(&self, g: &FrameGrain) -> u8 {
        match self.mode {
            ColorMode::Size => {
                if g.radius > self.large_radius {
                    LARGE
                } else {
                    SMALL
                }
            }
            ColorMode::Regime => match g.class {
                Some(MotionClass::Rest) => REST,
                Some(MotionClass::Creep) => CREEP,
                Some(MotionClass::Saltation) => SALTATION,
                Some(MotionClass::Flight) => FLIGHT,
                None => BOX_FILL,
            },
            ColorMode::Speed => {
                let s = (g.vx * g.vx + g.vy * g.vy).sqrt() / self.speed_max;
                let i = (s.clamp(0.0, 1.0) * (RAMP_N - 1) as f64).round() as u8;
                RAMP0 + i
            }
        }
    }

    /// The legend, right-aligned in the header: colour swatches with their names.
    fn legend(&mut self, surface: bool) {
        let entries: Vec<(u8, String)> = match self.mode {
            ColorMode::Size => vec![(SMALL, "small".into()), (LARGE, "large".into())],
            ColorMode::Regime => vec![
                (REST, "rest".into()),
                (CREEP, "creep".into()),
                (FLIGHT, "flight".into()),
                (SALTATION, "saltation".into()),
            ],
            ColorMode::Speed => vec![
                (RAMP0, "|v| 0".into()),
                (
                    RAMP0 + RAMP_N as u8 - 1,
                    format!("{:.3} = u_f(h)", self.speed_max),
                ),
            ],
        };
        let w = self.layout.image_width();
        let mut x = (w - MARGIN_PX) as i32;
        let mut items: Vec<(Option<u8>, String)> =
            entries.into_iter().map(|(c, s)| (Some(c), s)).collect();
        if surface {
            items.push((None, "bed surface".into()));
        }
        for (swatch, label) in items.iter().rev() {
            x -= self.text.width(label) as i32;
            if x < 26 + MARGIN_PX as i32 {
                break; // no room left of here: the title's
            }
            self.text.draw(&mut self.pixels, w, x, 16, label, INKS);
            x -= 14;
            match swatch {
                Some(c) => self.rect(x as usize, 6, 10, 10, *c),
                None => self.rect(x as usize, 11, 10, 2, SURFACE),
            }
            x -= 12;
        }
    }

    fn rect(&mut self, x: usize, y: usize, w: usize, h: usize, c: u8) {
        let iw = self.layout.image_width();
        for row in y..(y + h).min(self.layout.image_height()) {
            let start = row * iw + x.min(iw);
            let end = row * iw + (x + w).min(iw);
            self.pixels[start..end].fill(c);
        }
    }

    fn set(&mut self, col: usize, row: usize, c: u8) {
        let iw = self.layout.image_width();
        if col < iw && row < self.layout.image_height() {
            self.pixels[row * iw + col] = c;
        }
    }

    /// Box, plate, fluid panel: what does not change between frames.
    fn draw_background(&mut self) {
        let l = self.layout;
        let (x0, y0) = (l.box_left(), l.box_top());
        self.rect(x0, y0, l.box_w, l.box_h, BOX_FILL);
        // The plate (a thick line below the box) and the reflecting surface (a thin one).
        self.rect(x0, y0 + l.box_h, l.box_w, 2, PLATE);
        self.rect(x0, y0 - 1, l.box_w, 1, INK_50);
        // Fluid panel: u = 0 axis, the profile u_f(y) scaled to the panel, y0 marked.
        let px = x0 + l.box_w + GAP_PX;
        self.rect(px, y0, 1, l.box_h, INK_50);
        self.rect(px, y0 + l.box_h, PANEL_PX, 1, INK_50);
        let u_max = self.speed_max;
        for row in y0..y0 + l.box_h {
            let y = l.height_l0 - ((row - y0) as f64 + 0.5) * l.height_l0 / l.box_h as f64;
            if !self.fluid.acts_at(y) {
                continue;
            }
            let u = self.fluid.velocity(y);
            let w = ((u / u_max).clamp(0.0, 1.0) * (PANEL_PX - 4) as f64).round() as usize;
            self.set(px + w, row, FLUID);
            self.set(px + w + 1, row, FLUID);
            // Light hatching every 8 rows: the fluid's arrows, for reading the shape.
            if (row - y0) % 8 == 0 {
                for c in px + 1..px + w {
                    self.set(c, row, INK_25);
                }
            }
        }
        let w = self.layout.image_width();
        self.text.draw(
            &mut self.pixels,
            w,
            (px + 4) as i32,
            (y0 + 12) as i32,
            "u_f(y)",
            [FLUID, FLUID, FLUID],
        );
    }

    /// The bed surface: a dashed line across the box and a tick in the fluid panel.
    fn surface_line(&mut self, ys: f64) {
        let l = self.layout;
        let row = l.row_of(ys).round();
        if row < l.box_top() as f64 || row >= (l.box_top() + l.box_h) as f64 {
            return;
        }
        let row = row as usize;
        for c in l.box_left()..l.box_left() + l.box_w {
            if (c / 6) % 2 == 0 {
                self.set(c, row, SURFACE);
                self.set(c, row + 1, SURFACE);
            }
        }
        let px = l.box_left() + l.box_w + GAP_PX;
        for c in px..px + PANEL_PX - 2 {
            if (c / 4) % 2 == 0 {
                self.set(c, row, SURFACE);
            }
        }
    }

    /// A filled disk with a one-pixel outline, wrapped periodically in x and clipped to the
    /// box.
    fn disk(&mut self, x: f64, y: f64, radius: f64, fill: u8) {
        let l = self.layout;
        let (cx, cy) = (l.col_of(x), l.row_of(y));
        let r = radius * l.box_w as f64 / l.width_l0;
        let w = l.box_w as f64;
        self.disk_at(cx, cy, r, fill);
        if cx - r < l.box_left() as f64 {
            self.disk_at(cx + w, cy, r, fill);
        }
        if cx + r > (l.box_left() + l.box_w) as f64 {
            self.disk_at(cx - w, cy, r, fill);
        }
    }

    fn disk_at(&mut self, cx: f64, cy: f64, r: f64, fill: u8) {
        let l = self.layout;
        let (left, right) = (l.box_left() as f64, (l.box_left() + l.box_w) as f64);
        let (top, bottom) = (l.box_top() as f64, (l.box_top() + l.box_h) as f64);
        let iw = l.image_width();
        let r_in = (r - 1.0).max(0.0);
        let row_lo = (cy - r).floor().max(top) as usize;
        let row_hi = (cy + r).ceil().min(bottom) as usize;
        for row in row_lo..row_hi {
            // Pixel centres: the row's centre is at row + 0.5.
            let dy = row as f64 + 0.5 - cy;
            let h2 = r * r - dy * dy;
            if h2 <= 0.0 {
                continue;
            }
            let hw = h2.sqrt();
            let span = |hw: f64| {
                let a = (cx - hw - 0.5).ceil().max(left) as usize;
                let b = ((cx + hw - 0.5).floor() + 1.0).clamp(left, right) as usize;
                (a, b.max(a))
            };
            let (a, b) = span(hw);
            self.pixels[row * iw + a..row * iw + b].fill(OUTLINE);
            let h2_in = r_in * r_in - dy * dy;
            if h2_in > 0.0 {
                let (a, b) = span(h2_in.sqrt());
                self.pixels[row * iw + a..row * iw + b].fill(fill);
            }
        }
    }
}

/// Text inks from full coverage to faint: anti-aliased text on a light background.
const INKS: [u8; 3] = [INK, INK_50, INK_25];

#[cfg(test)]
mod tests {
    use super::*;

    fn renderer(mode: ColorMode) -> Renderer {
        let s = Scenario::default();
        let l = Layout::new(s.domain.width, s.domain.height);
        Renderer::new(l, mode, &s, &[0.25, 0.3])
    }

    fn grain(x: f64, y: f64, radius: f64) -> FrameGrain {
        FrameGrain {
            x,
            y,
            vx: 0.0,
            vy: 0.0,
            radius,
            class: Some(MotionClass::Saltation),
        }
    }

    /// Pixels of colour `c` inside the box (the legend's swatches are outside).
    fn count(r: &Renderer, px: &[u8], c: u8) -> usize {
        let (l, w) = (r.layout, r.layout.image_width());
        (l.box_top()..l.box_top() + l.box_h)
            .map(|row| {
                px[row * w + l.box_left()..row * w + l.box_left() + l.box_w]
                    .iter()
                    .filter(|&&p| p == c)
                    .count()
            })
            .sum()
    }

    #[test]
    fn a_disk_covers_its_area_in_pixels() {
        let mut r = renderer(ColorMode::Size);
        let f = FrameData {
            t: 0.0,
            grains: vec![grain(10.0, 8.0, 0.3)],
            bed_surface: None,
        };
        let px = r.render(&f).to_vec();
        let area = std::f64::consts::PI * (0.3 * PX_PER_L0).powi(2);
        let drawn = (count(&r, &px, LARGE) + count(&r, &px, OUTLINE)) as f64;
        assert!((drawn - area).abs() < 0.05 * area, "{drawn} px for {area}");
    }

    #[test]
    fn a_disk_across_the_periodic_edge_is_drawn_on_both_sides() {
        let mut r = renderer(ColorMode::Regime);
        let whole = FrameData {
            t: 0.0,
            grains: vec![grain(10.0, 8.0, 0.3)],
            bed_surface: None,
        };
        let px = r.render(&whole).to_vec();
        let n_whole = count(&r, &px, SALTATION);
        let split = FrameData {
            grains: vec![grain(0.05, 8.0, 0.3)],
            ..whole
        };
        let px = r.render(&split).to_vec();
        let (w, l) = (r.layout.image_width(), r.layout);
        let row = l.row_of(8.0) as usize;
        let line = &px[row * w..(row + 1) * w];
        assert_eq!(line[l.box_left() + 1], SALTATION, "left part");
        assert_eq!(line[l.box_left() + l.box_w - 2], SALTATION, "wrapped part");
        assert_eq!(
            count(&r, &px, SALTATION),
            n_whole,
            "same area, split in two"
        );
    }

    #[test]
    fn speed_ramp_runs_from_its_first_to_its_last_entry() {
        let r = renderer(ColorMode::Speed);
        let mut g = grain(1.0, 1.0, 0.25);
        assert_eq!(r.fill_of(&g), RAMP0);
        g.vx = 1e9;
        assert_eq!(r.fill_of(&g), RAMP0 + RAMP_N as u8 - 1);
        assert_eq!(PALETTE[RAMP0 as usize], [68, 1, 84]);
        assert_eq!(PALETTE[RAMP0 as usize + RAMP_N - 1], [253, 231, 37]);
    }
}
