//! Hops from the bed: the regime split that follows a grain from the bed it leaves to the
//! bed it lands on, whatever it meets in the air (docs/model.md, *Regimes and the flux split*).
//!
//! Owns each grain's bed state and open hop, and the per-sample split of q into the flux of
//! the bed (resting and creeping grains, and low hops) and of saltation. Part of the regimes
//! observer ([`crate::regimes`], which feeds it contacts, samples and sync points and owns
//! the rest threshold); nothing here changes the dynamics.
//!
//! ## The criterion
//! - **The bed** is the plate, every sleeper, and every grain *in the bed*: one whose last
//!   *bed contact* was less than `bed_contact_time` ago (default 0.1 t0) and which is slower
//!   than `bed_speed` (default 1 l0/t0) at that instant. A grain resting or creeping
//!   touches the grains under it many times in that time (a resting bed every t_c, a
//!   rolling grain at each bump); a grain that has not touched the bed for that long is
//!   *airborne*: it has left the bed. The speed bound keeps the bed the resting and
//!   creeping grains once the whole bed is mobilised: without it, the grains of a dense
//!   sheared layer, colliding with one another more often than `bed_contact_time`, would
//!   keep each other "in the bed" without any of them touching what rests (measured at log
//!   u* = 10–30, 30 t0: saltation 2.4–7 % of q without the bound).
//! - **A bed contact** of a grain is a contact with the plate, with a sleeper, or with a
//!   grain that is in the bed at the instant of contact (both classes are read before the
//!   contact changes anything). A collision between two airborne grains and a reflection
//!   from the top wall are not bed contacts.
//! - **A hop** runs from one bed contact of a grain to its next, when the two are at least
//!   `bed_contact_time` apart (the grain was airborne in between); it is **saltation** if its
//!   apex (highest centre height, exact from the parabolas between velocity changes) rises
//!   more than `saltation_height` mean diameters above its *take-off height*, the grain's
//!   centre height at the bed contact that began it; otherwise it is a *low hop*
//!   (reptation, creep in docs/model.md's sense).
//! - **Each sample** of a grain is rest if the regimes observer calls it so (slower than
//!   `rest_speed`), else it is booked to what the grain was doing: the interval between its
//!   two bed contacts around the sample, so q = q_creep + q_saltation at every sample, with
//!   creep = rest + motion in the bed + low hops.
//!
//! ```text
//!  y  ═════════════════════════╤═══════════════ top wall: a reflection, not the bed
//!  │                    mid-air ╲
//!  │            ╭────────╳───────╲        apex − take-off > saltation_height · d_mean
//!  │        ╭───╯   (airborne     ╲       → the hop is saltation, every sample in it
//!  │  ●────╯         partner)      ●      landing: a bed contact ends the hop
//!  │ ○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○○  the bed: the plate, sleepers, and grains
//!  └─ take-off: the last bed contact       with a bed contact < bed_contact_time ago
//! ```
//!
//! **Why the take-off height and not y_s.** Once the whole bed is mobilised (sheet flow)
//! most grains move below the bed surface y_s of the packing fraction, so "apex above y_s"
//! calls almost nothing saltation whatever ends a hop; the take-off height is the local top
//! of the bed the grain left, defined by the grains' state alone. A dense sheared layer
//! whose grains collide more often than `bed_contact_time` stays in the bed (creep): what
//! leaves it is what hops.
//!
//! **Edges.** A grain that meets a grain which left the bed less than `bed_contact_time`
//! ago counts that as a bed contact. Hops still open at the end of the run are classified
//! from the apex reached so far.

use crate::physics::flight::vertical_at;
use crate::physics::grain::{Grain, GrainId, GrainSet};
use crate::scenario::HopReference;
use serde::{Deserialize, Serialize};

/// One grain's state for the hop split.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct GrainHop {
    /// Instant of its last bed contact (t0).
    t_bed: f64,
    /// Centre height at that contact (l0): the take-off height of a hop that begins there.
    y_takeoff: f64,
    /// Highest centre height since that contact, up to the last velocity change (l0).
    apex: f64,
    /// Samples taken while it moved since that contact.
    pending: Vec<Held>,
}

/// A moving grain's sample, held until its class is known.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Held {
    /// Sample index.
    k: u32,
    /// Flux velocity (l0/t0).
    u: f64,
    /// Height bin of its centre ([`HeightBins`]; 0 without them).
    bin: u16,
}

/// The height bins of the class densities, and the block of samples they are summed over
/// (the MSER batch, so the steady part is summed exactly).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct HeightBins {
    /// Bins over [0, height], ≥ 1, ≤ 65 536.
    pub bins: usize,
    /// Box height (l0).
    pub height: f64,
    /// Samples per block, ≥ 1.
    pub block: usize,
}

impl HeightBins {
    fn bin(&self, y: f64) -> u16 {
        let b = (y / self.height * self.bins as f64).floor();
        b.clamp(0.0, (self.bins - 1) as f64) as u16
    }
}

/// The classes a density is kept for: rest, creep (motion in the bed and low hops),
/// saltation.
pub(crate) const DENSITY_CLASSES: usize = 3;

/// What a grain is doing now under the hop criterion (for a movie).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HopNow {
    /// In the bed (touched it less than `bed_contact_time` ago).
    Bed,
    /// Airborne, not (yet) higher than the saltation level above its take-off.
    Hop,
    /// Airborne and already higher than the saltation level: saltation whatever comes.
    Saltation,
}

/// Per-sample sums of the hop split, as [`HopTracker::finish`] returns them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct HopSums {
    /// Σ flux velocity of resting grains, grains moving in the bed and low hops.
    pub creep: Vec<f64>,
    /// Σ flux velocity of saltating grains.
    pub saltation: Vec<f64>,
    /// Moving grains in the bed, per sample.
    pub n_bed: Vec<u32>,
    /// Grains in low hops, per sample.
    pub n_low: Vec<u32>,
    /// Grains in saltation, per sample.
    pub n_saltation: Vec<u32>,
    /// Hops over the run: low, saltation (open ones included).
    pub hops_low: u64,
    /// Hops classified as saltation.
    pub hops_saltation: u64,
    /// Of both, hops still open at the end (airborne then), classified from the apex so
    /// far.
    pub hops_open_at_end: u64,
    /// Per block × class (rest, creep, saltation) × height bin: grain samples (empty
    /// without height bins).
    pub density: Vec<u32>,
    /// Moving grains' samples per sample: the denominator of the saltating share.
    pub n_moving: Vec<u32>,
}

/// The hop split. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub(crate) struct HopTracker {
    bed_contact_time: f64,
    /// Squared `bed_speed` ((l0/t0)²).
    bed_speed2: f64,
    /// Saltation threshold above the reference height (l0).
    rise: f64,
    /// What the apex is measured from. Absent in checkpoints written before: take-off.
    #[serde(default)]
    reference: HopReference,
    /// Bed surface y_s at the latest sample (l0), for [`HopReference::BedSurface`].
    #[serde(default)]
    surface: f64,
    gravity: f64,
    grains: Vec<GrainHop>,
    creep: Vec<f64>,
    saltation: Vec<f64>,
    n_bed: Vec<u32>,
    n_low: Vec<u32>,
    n_saltation: Vec<u32>,
    hops_low: u64,
    hops_saltation: u64,
    /// Class densities' bins (`None`: not kept). Absent in checkpoints written before.
    #[serde(default)]
    heights: Option<HeightBins>,
    /// Per block × class × bin: grain samples ([`HopSums::density`]).
    #[serde(default)]
    density: Vec<u32>,
}

/// Highest centre height of grain `g` along its parabola from its own clock to `t`.
pub(crate) fn highest_until(g: &Grain, t: f64, gravity: f64) -> f64 {
    let (y_end, _) = vertical_at(g, t, gravity);
    let top = g.y.max(y_end);
    if g.asleep || gravity <= 0.0 || g.vy <= 0.0 {
        return top;
    }
    let t_top = g.vy / gravity;
    if t_top < t - g.t {
        top.max(g.y + 0.5 * g.vy * t_top)
    } else {
        top
    }
}

impl HopTracker {
    /// Every grain in the bed at `t`, its take-off height where it is.
    pub(crate) fn new(
        grains: &GrainSet,
        t: f64,
        bed: BedRule,
        level: SaltationLevel,
        gravity: f64,
        heights: Option<HeightBins>,
    ) -> Self {
        let grains = grains
            .grains
            .iter()
            .map(|g| {
                let y = vertical_at(g, t, gravity).0;
                GrainHop {
                    t_bed: t,
                    y_takeoff: y,
                    apex: y,
                    pending: Vec::new(),
                }
            })
            .collect();
        HopTracker {
            bed_contact_time: bed.contact_time,
            bed_speed2: bed.speed * bed.speed,
            rise: level.rise,
            reference: level.reference,
            surface: 0.0,
            gravity,
            grains,
            creep: Vec::new(),
            saltation: Vec::new(),
            n_bed: Vec::new(),
            n_low: Vec::new(),
            n_saltation: Vec::new(),
            hops_low: 0,
            hops_saltation: 0,
            heights,
            density: Vec::new(),
        }
    }

    /// The bed surface y_s of the latest sample (the reference of hops ending until the
    /// next, under [`HopReference::BedSurface`]).
    pub(crate) fn set_surface(&mut self, y_s: f64) {
        self.surface = y_s;
    }

    /// Height above which a hop that began at `y_takeoff` is saltation.
    fn level(&self, y_takeoff: f64) -> f64 {
        let base = match self.reference {
            HopReference::TakeOff => y_takeoff,
            HopReference::BedSurface => self.surface,
        };
        base + self.rise
    }

    /// Index of (sample `k`, `class`, `bin`) in the density blocks.
    fn density_at(&self, k: usize, class: usize, bin: u16) -> Option<usize> {
        let h = self.heights?;
        Some(((k / h.block) * DENSITY_CLASSES + class) * h.bins + bin as usize)
    }

    /// Whether grain `i` touched the bed less than `bed_contact_time` before `t`.
    fn recent(&self, i: GrainId, t: f64) -> bool {
        t - self.grains[i].t_bed < self.bed_contact_time
    }

    /// Whether grain `i` is in the bed at `t`: recently on it, and slower than `bed_speed`.
    fn in_bed(&self, grains: &GrainSet, i: GrainId, t: f64) -> bool {
        // On every pair contact, so the cheap test first.
        if !self.recent(i, t) {
            return false;
        }
        let g = &grains.grains[i];
        let vy = vertical_at(g, t, self.gravity).1;
        g.vx * g.vx + vy * vy < self.bed_speed2
    }

    /// Opens sample `k` at `t`: resting grains (`rest[i]`) are booked to creep now, moving
    /// ones held until their bed interval ends. A sleeper is the bed: it has no contacts of
    /// its own, so its bed contact is renewed here.
    pub(crate) fn sample(&mut self, k: usize, t: f64, grains: &GrainSet, rest: &[bool], u: &[f64]) {
        if let Some(hb) = self.heights {
            if k % hb.block == 0 {
                let row = DENSITY_CLASSES * hb.bins;
                self.density.resize((k / hb.block + 1) * row, 0);
            }
        }
        let mut sum_rest = 0.0;
        let heights = self.heights;
        for (i, ((g, &r), &u)) in grains.grains.iter().zip(rest).zip(u).enumerate() {
            if g.asleep {
                let h = &mut self.grains[i];
                (h.t_bed, h.y_takeoff, h.apex) = (t, g.y, g.y);
            }
            let bin = heights.map_or(0, |hb| hb.bin(vertical_at(g, t, self.gravity).0));
            if r {
                sum_rest += u;
                if let Some(at) = self.density_at(k, 0, bin) {
                    self.density[at] += 1;
                }
            } else {
                self.grains[i].pending.push(Held {
                    k: k as u32,
                    u,
                    bin,
                });
            }
        }
        debug_assert_eq!(self.creep.len(), k);
        self.creep.push(sum_rest);
        self.saltation.push(0.0);
        self.n_bed.push(0);
        self.n_low.push(0);
        self.n_saltation.push(0);
    }

    /// A pair contact of `i` and `j` at `t`, before their velocities change.
    pub(crate) fn pair(&mut self, grains: &GrainSet, i: GrainId, j: GrainId, t: f64) {
        let (bed_i, bed_j) = (self.in_bed(grains, i, t), self.in_bed(grains, j, t));
        self.contact(grains, i, t, bed_j);
        self.contact(grains, j, t, bed_i);
    }

    /// A contact of `i` with the bed itself (the plate or a sleeper) at `t`.
    pub(crate) fn bed(&mut self, grains: &GrainSet, i: GrainId, t: f64) {
        self.contact(grains, i, t, true);
    }

    /// A contact of `i` that is not with the bed (the top wall) at `t`: the parabola
    /// changes, so the apex so far is taken.
    pub(crate) fn air(&mut self, grains: &GrainSet, i: GrainId, t: f64) {
        self.contact(grains, i, t, false);
    }

    fn contact(&mut self, grains: &GrainSet, i: GrainId, t: f64, with_bed: bool) {
        let g = &grains.grains[i];
        if !with_bed {
            let h = &mut self.grains[i];
            h.apex = h.apex.max(highest_until(g, t, self.gravity));
            return;
        }
        let airborne = !self.recent(i, t);
        let level = self.level(self.grains[i].y_takeoff);
        let h = &mut self.grains[i];
        if airborne || !h.pending.is_empty() {
            let apex = h.apex.max(highest_until(g, t, self.gravity));
            let class = Self::class(airborne, apex, level);
            let mut pending = std::mem::take(&mut h.pending);
            self.book(&pending, class);
            // Handed back empty, so a grain's buffer is allocated once.
            pending.clear();
            self.grains[i].pending = pending;
        }
        // In a bed that rattles every t_c nearly every contact lands here with nothing
        // held: three stores.
        let y = vertical_at(g, t, self.gravity).0;
        let h = &mut self.grains[i];
        (h.t_bed, h.y_takeoff, h.apex) = (t, y, y);
    }

    fn class(airborne: bool, apex: f64, level: f64) -> Class {
        match (airborne, apex > level) {
            (false, _) => Class::Bed,
            (true, false) => Class::Low,
            (true, true) => Class::Saltation,
        }
    }

    fn book(&mut self, pending: &[Held], class: Class) {
        match class {
            Class::Low => self.hops_low += 1,
            Class::Saltation => self.hops_saltation += 1,
            Class::Bed => {}
        }
        let c = if class == Class::Saltation { 2 } else { 1 };
        for &Held { k, u, bin } in pending {
            let k = k as usize;
            if let Some(at) = self.density_at(k, c, bin) {
                self.density[at] += 1;
            }
            match class {
                Class::Saltation => {
                    self.saltation[k] += u;
                    self.n_saltation[k] += 1;
                }
                Class::Low => {
                    self.creep[k] += u;
                    self.n_low[k] += 1;
                }
                Class::Bed => {
                    self.creep[k] += u;
                    self.n_bed[k] += 1;
                }
            }
        }
    }

    /// Every grain's parabola so far enters its apex (drag is about to kick at `t`).
    pub(crate) fn before_sync(&mut self, grains: &GrainSet, t: f64) {
        for (g, h) in grains.grains.iter().zip(&mut self.grains) {
            h.apex = h.apex.max(highest_until(g, t, self.gravity));
        }
    }

    /// The sums with every open interval booked as it stands at `t` (the run's end): a
    /// grain airborne then is a hop classified from its apex so far.
    pub(crate) fn finish(&self, t: f64) -> HopSums {
        let mut done = self.clone();
        let mut open = 0;
        for i in 0..done.grains.len() {
            let h = &done.grains[i];
            let airborne = t - h.t_bed >= done.bed_contact_time;
            if !airborne && h.pending.is_empty() {
                continue;
            }
            open += airborne as u64;
            let class = Self::class(airborne, h.apex, done.level(h.y_takeoff));
            let pending = std::mem::take(&mut done.grains[i].pending);
            done.book(&pending, class);
        }
        let n_moving = (0..done.n_bed.len())
            .map(|k| done.n_bed[k] + done.n_low[k] + done.n_saltation[k])
            .collect();
        HopSums {
            creep: done.creep,
            saltation: done.saltation,
            n_bed: done.n_bed,
            n_low: done.n_low,
            n_saltation: done.n_saltation,
            hops_low: done.hops_low,
            hops_saltation: done.hops_saltation,
            hops_open_at_end: open,
            density: done.density,
            n_moving,
        }
    }

    /// What every grain is doing at `t`, a sync point (every grain's clock at `t`).
    pub(crate) fn now(&self, grains: &GrainSet, t: f64) -> Vec<HopNow> {
        grains
            .grains
            .iter()
            .zip(&self.grains)
            .enumerate()
            .map(|(i, (g, h))| {
                if self.recent(i, t) {
                    HopNow::Bed
                } else if h.apex.max(vertical_at(g, t, self.gravity).0) > self.level(h.y_takeoff) {
                    HopNow::Saltation
                } else {
                    HopNow::Hop
                }
            })
            .collect()
    }

    /// The criterion in words, with its parameters.
    pub(crate) fn criterion(&self, saltation_height: f64) -> String {
        format!(
            "hop: a hop runs from a grain's bed contact (with the plate, a sleeper or a grain \
             in the bed, i.e. one that touched the bed less than {} t0 before and is slower \
             than {} l0/t0) to its next one at least {} t0 later; contacts with other grains \
             and top-wall reflections do not end it; saltation if its apex rises more than {} \
             mean diameters above {}, else a low hop (creep); resting grains and motion in \
             the bed are creep",
            self.bed_contact_time,
            self.bed_speed2.sqrt(),
            self.bed_contact_time,
            saltation_height,
            match self.reference {
                HopReference::TakeOff => "its take-off height",
                HopReference::BedSurface => "the bed surface y_s at its end",
            }
        )
    }
}

/// What makes a grain part of the bed (`observe.regimes.bed_contact_time`, `bed_speed`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BedRule {
    /// Longest time since its last bed contact (t0).
    pub contact_time: f64,
    /// Speed below which it can be part of the bed (l0/t0).
    pub speed: f64,
}

/// When a hop is saltation: `rise` (l0) above its [`HopReference`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SaltationLevel {
    /// Height above the reference (l0): `saltation_height` × d_mean.
    pub rise: f64,
    /// What it is measured from.
    pub reference: HopReference,
}

/// What an interval between two bed contacts was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Bed,
    Low,
    Saltation,
}

#[cfg(test)]
mod tests;
