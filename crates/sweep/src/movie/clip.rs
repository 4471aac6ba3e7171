//! Drawing a stored movie clip ([`crate::store::movies::MovieClip`]): the frames a run
//! kept, coloured by the class they hold, into an animated GIF in memory, for the report.
//!
//! Owns the conversion of kept frames to what [`super::render`] draws. The frames are not
//! replayed (a committed results directory has no job files to replay): each holds the
//! positions, flux velocities and classes the run itself recorded.

use super::render::{ColorMode, FrameData, FrameGrain, Layout, MotionClass, Renderer};
use crate::store::movies::MovieClip;
use anyhow::Context;
use sediment_core::{FrameClass, Scenario};

/// Frames per second of a report's clips: one sample interval (0.1 t0 by default) per
/// frame, 10 t0 of motion in about 7 s.
pub const CLIP_FPS: u32 = 15;

/// Pixels per l0 of a report's clips: half of `sweep movie`'s, so a small grain is 5 px
/// across and three clips of the standard box stay near 1 MB each.
pub const CLIP_PX_PER_L0: f64 = 10.0;

/// A palette index the regime colours never draw (the top of the speed ramp): the GIF's
/// "unchanged" pixels.
const UNUSED_IN_REGIME_COLOURS: u8 = 31;

/// The clip as a looping GIF (bytes) and its size in pixels.
pub fn gif_bytes(clip: &MovieClip) -> anyhow::Result<(Vec<u8>, (usize, usize))> {
    let s: Scenario = serde_json::from_str(&clip.scenario_json)
        .with_context(|| format!("clip {}: its scenario does not parse", clip.group()))?;
    let layout = Layout::scaled(s.domain.width, s.domain.height, CLIP_PX_PER_L0);
    let m = &clip.frames;
    let mut renderer = Renderer::new(layout, ColorMode::Regime, &s, &m.radius);
    let (w, h) = renderer.size();
    let mut frames = Vec::with_capacity(m.len());
    for f in 0..m.len() {
        frames.push(renderer.render(&frame(clip, f)).to_vec());
    }
    let bytes = super::gif::encode(w, h, CLIP_FPS, &frames, Some(UNUSED_IN_REGIME_COLOURS))
        .with_context(|| format!("clip {}: encoding the GIF", clip.group()))?;
    Ok((bytes, (w, h)))
}

/// Frame `f` of a clip as the renderer takes it.
fn frame(clip: &MovieClip, f: usize) -> FrameData {
    let m = &clip.frames;
    let n = m.grains();
    let grains = (0..n)
        .map(|i| {
            let k = f * n + i;
            FrameGrain {
                x: m.x[k] as f64,
                y: m.y[k] as f64,
                vx: m.u[k] as f64,
                vy: 0.0,
                radius: m.radius[i],
                class: class(FrameClass::from_byte(m.class[k])),
            }
        })
        .collect();
    let ys = m.bed_surface[f];
    FrameData {
        t: m.t[f],
        grains,
        bed_surface: ys.is_finite().then_some(ys),
    }
}

fn class(c: FrameClass) -> Option<MotionClass> {
    match c {
        FrameClass::Rest => Some(MotionClass::Rest),
        FrameClass::Creep => Some(MotionClass::Creep),
        FrameClass::Flight => Some(MotionClass::Flight),
        FrameClass::Saltation => Some(MotionClass::Saltation),
        FrameClass::Unknown => None,
    }
}
