//! Movie frames kept by the run itself: every grain's position, flux velocity and regime
//! class at the last `observe.frames.count` frames (one every `every` samples).
//!
//! Owns the ring buffer of frames and their layout in [`MovieFrames`]. A report shows the
//! motion from these frames without replaying the job, which a committed results directory
//! could not (it keeps no job files). Each frame is taken at a sample instant, after the
//! sample's fluxes, so Σ u / width of a frame is the run's q(t) at that instant: the frame is
//! checked against the stored series. The classes come from the regimes observer under its
//! lead criterion ([`crate::regimes`]); it does not draw (the `sweep` crate's `movie`).

use crate::output::MovieFrames;
use crate::physics::flight::vertical_at;
use crate::physics::grain::GrainSet;
use crate::scenario::FramesConfig;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// A grain's class in a frame ([`MovieFrames::class`]): the lead criterion's reading at
/// that instant, as a byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[repr(u8)]
pub enum FrameClass {
    /// Slower than the rest speed.
    Rest = 0,
    /// Moving in the bed (hop criterion) or in contact (free flight).
    Creep = 1,
    /// Airborne, not (yet) above the saltation level: a low hop unless it still rises.
    Flight = 2,
    /// Airborne and already above the saltation level.
    Saltation = 3,
    /// The regimes observer is off: no class.
    Unknown = 255,
}

impl FrameClass {
    /// The class a stored byte holds (`Unknown` for any other byte).
    pub fn from_byte(b: u8) -> Self {
        match b {
            0 => FrameClass::Rest,
            1 => FrameClass::Creep,
            2 => FrameClass::Flight,
            3 => FrameClass::Saltation,
            _ => FrameClass::Unknown,
        }
    }
}

/// One frame: f32 positions and velocities, enough for a picture and for the q check to
/// a relative 1e-6.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Frame {
    t: f64,
    sample: u64,
    x: Vec<f32>,
    y: Vec<f32>,
    u: Vec<f32>,
    class: Vec<u8>,
    bed_surface: f64,
}

/// The ring buffer of frames. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct FrameRecorder {
    cfg: FramesConfig,
    width: f64,
    gravity: f64,
    radius: Vec<f64>,
    frames: VecDeque<Frame>,
}

impl FrameRecorder {
    pub(crate) fn new(cfg: FramesConfig, width: f64, gravity: f64) -> Self {
        FrameRecorder {
            cfg,
            width,
            gravity,
            radius: Vec::new(),
            frames: VecDeque::with_capacity(cfg.count as usize),
        }
    }

    /// Whether sample `k` is a frame.
    pub(crate) fn wants(&self, k: usize) -> bool {
        k % self.cfg.every as usize == 0
    }

    /// Keeps sample `k` at `t` as a frame: the grains where they are at `t`, their flux
    /// velocities `u` and `classes` (empty: unknown), dropping the oldest frame when full.
    pub(crate) fn record(
        &mut self,
        k: usize,
        t: f64,
        grains: &GrainSet,
        u: &[f64],
        classes: &[FrameClass],
        bed_surface: f64,
    ) {
        if self.radius.is_empty() {
            self.radius = grains.grains.iter().map(|g| g.radius).collect();
        }
        let x = grains
            .grains
            .iter()
            .map(|g| (g.x + g.vx * (t - g.t)).rem_euclid(self.width) as f32);
        let y = grains
            .grains
            .iter()
            .map(|g| vertical_at(g, t, self.gravity).0 as f32);
        let class = if classes.is_empty() {
            vec![FrameClass::Unknown as u8; grains.len()]
        } else {
            classes.iter().map(|&c| c as u8).collect()
        };
        if self.frames.len() == self.cfg.count as usize {
            self.frames.pop_front();
        }
        self.frames.push_back(Frame {
            t,
            sample: k as u64,
            x: x.collect(),
            y: y.collect(),
            u: u.iter().map(|&v| v as f32).collect(),
            class,
            bed_surface,
        });
    }

    /// The frames kept, oldest first.
    pub(crate) fn finish(&self, criterion: &str) -> MovieFrames {
        let rows = |f: fn(&Frame) -> &Vec<f32>| -> Vec<f32> {
            self.frames
                .iter()
                .flat_map(|fr| f(fr).iter().copied())
                .collect()
        };
        MovieFrames {
            t: self.frames.iter().map(|f| f.t).collect(),
            sample: self.frames.iter().map(|f| f.sample).collect(),
            width: self.width,
            radius: self.radius.clone(),
            x: rows(|f| &f.x),
            y: rows(|f| &f.y),
            u: rows(|f| &f.u),
            class: self
                .frames
                .iter()
                .flat_map(|f| f.class.iter().copied())
                .collect(),
            bed_surface: self.frames.iter().map(|f| f.bed_surface).collect(),
            criterion: criterion.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::grain::Grain;

    fn two() -> GrainSet {
        GrainSet {
            grains: vec![
                Grain::new(31.5, 1.0, 2.0, 0.0, 0.25, 0.0),
                Grain::new(1.0, 3.0, 0.0, 1.0, 0.5, 0.0),
            ],
        }
    }

    #[test]
    fn the_buffer_keeps_the_last_frames_and_positions_at_the_frame_instant() {
        let cfg = FramesConfig { count: 2, every: 1 };
        let mut r = FrameRecorder::new(cfg, 32.0, 10.0);
        let gs = two();
        for k in 0..3 {
            let t = 0.5 * k as f64;
            r.record(
                k,
                t,
                &gs,
                &[2.0, 0.0],
                &[FrameClass::Creep, FrameClass::Flight],
                1.0,
            );
        }
        let m = r.finish("hop");
        assert_eq!(m.t, vec![0.5, 1.0]);
        assert_eq!(m.sample, vec![1, 2]);
        // Grain 0 at t = 1: 31.5 + 2 wraps to 1.5; grain 1 at y = 3 + 1 − 5.
        assert_eq!(m.x[2], 1.5);
        assert_eq!(m.y[3], -1.0);
        assert_eq!(m.class, vec![1, 2, 1, 2]);
        assert_eq!(m.radius, vec![0.25, 0.5]);
    }
}
