//! Motion regimes: which grains rest, creep or saltate, the flux each class carries, the bed
//! surface and the hits of the top wall.
//!
//! Owns the per-grain flight bookkeeping, the per-sample split of q and the
//! [`RegimeSnapshot`] of the current instant. The bed surface comes from [`crate::surface`];
//! the hop split (docs/model.md's reading: a hop ends on the bed, not at any contact) from
//! [`crate::hops`], which this observer feeds the same contacts and samples; the event loop
//! tells this observer about contacts ([`Contact`]) and sync points, and nothing here
//! changes the dynamics.
//!
//! ## The criterion (contact-free flights)
//! At each sample a grain is
//! - **rest** if its speed |v| is below `observe.regimes.rest_speed` (default 0.05 l0/t0,
//!   the speed the sleeping shortcut also calls rest: a grain that slow needs 10 t0 to move
//!   one small diameter, while a hop of one diameter starts at √(2 g d) ≈ 3.5 l0/t0; TC
//!   rattling in a resting bed is ≈ g·t_c ≈ 10⁻⁵–10⁻⁴ l0/t0, far below);
//! - **saltation** if the sample lies in a *contact-free flight* whose apex (highest centre
//!   height) is more than `saltation_height` (default 2) mean diameters above the bed
//!   surface y_s;
//! - **creep** otherwise: rolling, sliding and low hops (reptation).
//!
//! A flight runs from one contact of the grain to the next. Contacts are collisions with
//! another grain (asleep or not: a sleeper is a grain of the bed) and with the plate. A
//! reflection at the top wall does **not** end a flight: the wall is the model's fluid
//! surface, not a grain, and a grain that reaches it is in the highest of flights; its apex
//! is then the wall height (less a radius). Drag kicks do not end a flight either (they are
//! the fluid's force, applied in steps).
//!
//! **Deferred booking.** Whether a flight is saltation is known only when it ends, from its
//! real apex, so a moving grain's samples are held per grain and booked to the flight's
//! class when its next contact comes (y_s of the latest sample then). Flights still open at
//! the end of the run are classified from the apex reached so far (counted in
//! [`FluxSplit::flights_open_at_end`](crate::output::FluxSplit::flights_open_at_end)); this can only book a rising saltation flight as
//! creep, for at most its last flight time. Every grain sample is booked exactly once, to
//! one class, so q = q_creep + q_saltation at every sample up to round-off; the tiny v_x of
//! resting grains is booked to creep. The apex is exact: each piece of a flight between two
//! velocity changes is a parabola, and its highest point is taken at every contact, wall
//! reflection and sync point (where drag kicks).
//!
//! **Steady values** are the means over q's steady part (the MSER cut of q(t),
//! [`crate::steady`]) with batch-means errors, so q_creep_sat + q_saltation_sat = q_sat.
//!
//! **The velocity-PDF split** (cruder, computed from the steady v_x histogram): the PDF,
//! smoothed over 5 bins, has an interior minimum if some local minimum above its main peak
//! is followed by a higher value, by at least 10 % and 3 √(counts) (a rise noise rarely
//! makes; samples are correlated in time, so this is not a significance test), reaching at
//! least 1 % of the peak (a population, not stray counts in the tail). The deepest
//! such minimum gives the PDF split's `split_velocity`, and the steady flux of the grains in the bins
//! above it (and the overflow) its `q_saltation_sat`. NaN where there is no interior minimum.
//!
//! **Top wall**: every reflection counts, per t0 and per box (not per width).
//!
//! ## Literature
//! The two modes are Bagnold's (1941, *The Physics of Blown Sand and Desert Dunes*): surface
//! creep driven along the bed, and saltation in ballistic hops. Andreotti (2004, J. Fluid
//! Mech. 510:47) splits the moving grains into high-energy saltons and low-energy reptons;
//! Durán, Claudin & Andreotti (2011, Aeolian Res. 3:243) and Durán, Andreotti & Claudin
//! (2012, Phys. Fluids 24:103306) define them at the grain scale by the hop height between
//! two contacts with the bed, reptation being hops of the order of a grain diameter, which is
//! the criterion here, with the threshold at two mean diameters (a hop of about one is
//! creep). Ho et al. (2011, Phys. Rev.
//! Lett. 106:094501) show the split in experiments, with the velocity distribution's
//! two populations — the second, cruder split above. docs/model.md's "saltation" is restricted
//! in the same sense: trajectories several diameters high in a 32-diameter deep box.

use super::observer::{Observer, RunEnd, Sample};
use crate::observers::frames::FrameClass;
use crate::observers::hops::{
    highest_until, BedRule, HeightBins, HopNow, HopTracker, SaltationLevel, DENSITY_CLASSES,
};
use crate::observers::segregation::mean_diameter;
use crate::observers::split::{PdfSplit, SteadyPart};
use crate::observers::surface::{self, Slabs};
use crate::output::FluxSplit;

use crate::output::RegimeSeries;
use crate::physics::event::Contact;
use crate::physics::flight::vertical_at;
use crate::physics::grain::{GrainId, GrainSet};
use crate::scenario::Scenario;
use crate::scenario::{RegimeCriterion, RegimesConfig};
use serde::{Deserialize, Serialize};

/// What is known now of one grain's regime ([`RegimeSnapshot`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RegimeNow {
    /// Slower than the rest speed now.
    Rest,
    /// Moving, touched a grain or the plate since the previous sync point (rolling or
    /// sliding in contact), and its flight has stayed below the saltation level.
    Creep,
    /// Moving, and its current flight has already risen above the saltation level: it is
    /// saltation whatever comes (an apex only grows).
    Saltation,
    /// Moving, in a flight longer than a drag interval that has not (yet) risen above the
    /// saltation level: it ends as creep unless it still rises.
    InFlight {
        /// Highest centre height of the flight so far (l0).
        apex: f64,
    },
}

/// The regimes at the current sync point: for a movie of the run
/// ([`crate::Simulation::regimes_now`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegimeSnapshot {
    /// The instant (t0).
    pub t: f64,
    /// Bed surface y_s (l0) of the grains now.
    pub bed_surface: f64,
    /// Centre height (l0) above which a flight is saltation: y_s + `saltation_height` ×
    /// d_mean.
    pub saltation_level: f64,
    /// One entry per grain, by grain id.
    pub grains: Vec<RegimeNow>,
    /// The same grains under the hop criterion ([`crate::hops`]), by grain id.
    pub hops: Vec<HopNow>,
}

/// One grain's open flight.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
struct Flight {
    /// Instant of the contact that began it (t0).
    t_start: f64,
    /// Highest centre height up to the grain's current clock (l0).
    apex: f64,
    /// Samples taken while it moved in this flight: (sample index, v_x).
    pending: Vec<(u32, f64)>,
}

/// Geometry fixed at the first sample, from the grains present.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
struct Geometry {
    slabs: Slabs,
    /// Saltation threshold above y_s (l0): `saltation_height` × d_mean.
    rise: f64,
}

/// The regimes observer. Serialisable: part of a checkpoint.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub(crate) struct RegimesAccumulator {
    cfg: RegimesConfig,
    width: f64,
    height: f64,
    gravity: f64,
    dt_drag: f64,
    geometry: Option<Geometry>,
    flights: Vec<Flight>,
    /// y_s of the latest sample: the reference of flights ending now.
    surface_now: f64,
    hits_since_sample: u64,
    /// Per sample: Σ v_x of creeping and resting grains, of saltating grains.
    sum_creep: Vec<f64>,
    sum_saltation: Vec<f64>,
    n_rest: Vec<u32>,
    n_creep: Vec<u32>,
    n_saltation: Vec<u32>,
    bed_surface: Vec<f64>,
    top_hits: Vec<u64>,
    t: Vec<f64>,
    flights_creep: u64,
    flights_saltation: u64,
    /// The hop split ([`crate::hops`]), from the first sample on. Absent in checkpoints
    /// written before it existed: such a run resumes without a hop split (empty series).
    #[serde(default)]
    hops: Option<HopTracker>,
    /// The hop split's class densities' bins (`None`: profiles off).
    #[serde(default)]
    heights: Option<HeightBins>,
}

impl RegimesAccumulator {
    /// `heights`: the bins the hop split's class densities are kept in (`None`: none).
    pub(crate) fn new(
        cfg: RegimesConfig,
        width: f64,
        height: f64,
        gravity: f64,
        dt_drag: f64,
        heights: Option<HeightBins>,
    ) -> Self {
        RegimesAccumulator {
            cfg,
            width,
            height,
            gravity,
            dt_drag,
            geometry: None,
            flights: Vec::new(),
            surface_now: 0.0,
            hits_since_sample: 0,
            sum_creep: Vec::new(),
            sum_saltation: Vec::new(),
            n_rest: Vec::new(),
            n_creep: Vec::new(),
            n_saltation: Vec::new(),
            bed_surface: Vec::new(),
            top_hits: Vec::new(),
            t: Vec::new(),
            flights_creep: 0,
            flights_saltation: 0,
            hops: None,
            heights,
        }
    }

    /// Geometry from the grains present, and every grain's first flight starting at `t`.
    fn init(&mut self, grains: &GrainSet, t: f64) -> Geometry {
        if let Some(g) = self.geometry {
            return g;
        }
        let d_min = grains
            .grains
            .iter()
            .map(|g| 2.0 * g.radius)
            .fold(f64::INFINITY, f64::min);
        let d_mean = mean_diameter(grains);
        let geo = Geometry {
            slabs: Slabs::new(self.width, self.height, d_min, d_mean),
            rise: self.cfg.saltation_height * d_mean,
        };
        self.geometry = Some(geo);
        let bed = BedRule {
            contact_time: self.cfg.bed_contact_time,
            speed: self.cfg.bed_speed,
        };
        self.hops = Some(HopTracker::new(
            grains,
            t,
            bed,
            SaltationLevel {
                rise: geo.rise,
                reference: self.cfg.hop_reference,
            },
            self.gravity,
            self.heights,
        ));
        self.flights = grains
            .grains
            .iter()
            .map(|g| Flight {
                t_start: t,
                apex: vertical_at(g, t, self.gravity).0,
                pending: Vec::new(),
            })
            .collect();
        geo
    }

    fn surface(&self, grains: &GrainSet, t: f64, slabs: Slabs) -> f64 {
        let mut phi = Vec::with_capacity(slabs.n);
        surface::bed_surface(
            grains,
            t,
            self.gravity,
            slabs,
            self.cfg.surface_fraction,
            &mut phi,
        )
    }

    /// Classifies every grain at `t` and holds its flux velocity `u` for booking.
    pub(crate) fn sample(&mut self, t: f64, grains: &GrainSet, u: &[f64]) {
        let geo = self.init(grains, t);
        let k = self.t.len();
        let y_s = self.surface(grains, t, geo.slabs);
        let rest2 = self.cfg.rest_speed * self.cfg.rest_speed;
        let (mut sum_rest, mut n_rest) = (0.0, 0);
        let mut rest = Vec::with_capacity(grains.len());
        for ((g, f), &u) in grains.grains.iter().zip(&mut self.flights).zip(u) {
            let (_, vy) = vertical_at(g, t, self.gravity);
            let at_rest = g.vx * g.vx + vy * vy < rest2;
            if at_rest {
                sum_rest += u;
                n_rest += 1;
            } else {
                f.pending.push((k as u32, u));
            }
            rest.push(at_rest);
        }
        if let Some(h) = &mut self.hops {
            h.set_surface(y_s);
            h.sample(k, t, grains, &rest, u);
        }
        self.t.push(t);
        self.sum_creep.push(sum_rest);
        self.sum_saltation.push(0.0);
        self.n_rest.push(n_rest);
        self.n_creep.push(0);
        self.n_saltation.push(0);
        self.bed_surface.push(y_s);
        self.top_hits.push(self.hits_since_sample);
        self.hits_since_sample = 0;
        self.surface_now = y_s;
    }

    pub(crate) fn contact(&mut self, grains: &GrainSet, c: Contact, t: f64) {
        if self.geometry.is_none() {
            return;
        }
        if let Some(h) = &mut self.hops {
            match c {
                Contact::Pair(i, j) => h.pair(grains, i, j, t),
                Contact::Sleeper(i, _) | Contact::Plate(i) => h.bed(grains, i, t),
                Contact::TopWall(i) => h.air(grains, i, t),
            }
        }
        match c {
            Contact::Pair(i, j) | Contact::Sleeper(i, j) => {
                self.end_flight(grains, i, t);
                self.end_flight(grains, j, t);
            }
            Contact::Plate(i) => self.end_flight(grains, i, t),
            Contact::TopWall(i) => {
                let f = &mut self.flights[i];
                f.apex = f
                    .apex
                    .max(highest_until(&grains.grains[i], t, self.gravity));
                self.hits_since_sample += 1;
            }
        }
    }

    /// Every grain's flight so far includes its parabola up to `t` (drag is about to kick).
    pub(crate) fn before_sync(&mut self, grains: &GrainSet, t: f64) {
        for (g, f) in grains.grains.iter().zip(&mut self.flights) {
            f.apex = f.apex.max(highest_until(g, t, self.gravity));
        }
        if let Some(h) = &mut self.hops {
            h.before_sync(grains, t);
        }
    }

    fn end_flight(&mut self, grains: &GrainSet, i: GrainId, t: f64) {
        let g = &grains.grains[i];
        let f = &mut self.flights[i];
        // A flight that holds no sample books nothing, so its apex is not needed: in a bed
        // that rattles every t_c that is nearly every contact (the hook's hot path).
        if !f.pending.is_empty() {
            let rise = self.geometry.map_or(f64::INFINITY, |geo| geo.rise);
            let apex = f.apex.max(highest_until(g, t, self.gravity));
            let saltation = apex > self.surface_now + rise;
            book(
                &f.pending,
                saltation,
                &mut self.sum_creep,
                &mut self.sum_saltation,
                &mut self.n_creep,
                &mut self.n_saltation,
            );
            if saltation {
                self.flights_saltation += 1;
            } else {
                self.flights_creep += 1;
            }
            f.pending.clear();
        }
        f.t_start = t;
        f.apex = vertical_at(g, t, self.gravity).0;
    }

    /// The series, with open flights booked from their apex so far, and the steady values
    /// over q's steady part `steady`; `q_sat` is q's steady mean and `pdf_split` the
    /// velocity-PDF split over the same part.
    pub(crate) fn series(
        &self,
        steady: SteadyPart,
        q_sat: f64,
        dt_sample: f64,
        pdf_split: PdfSplit,
    ) -> RegimeSeries {
        let n_moving: Vec<u32> = self
            .n_rest
            .iter()
            .map(|&r| self.flights.len() as u32 - r)
            .collect();
        let top_hits: Vec<f64> = self
            .top_hits
            .iter()
            .map(|&h| h as f64 / dt_sample)
            .collect();
        let top_hits_per_t0 = match steady.first {
            Some(k) if k + 1 < self.t.len() => {
                let hits: u64 = self.top_hits[k + 1..].iter().sum();
                hits as f64 / (self.t[self.t.len() - 1] - self.t[k])
            }
            _ => f64::NAN,
        };
        RegimeSeries {
            t: self.t.clone(),
            bed_surface: self.bed_surface.clone(),
            top_hits,
            top_hits_per_t0,
            lead_criterion: self.cfg.criterion.name().to_string(),
            hop: self.hop_split(steady),
            free_flight: self.free_flight_split(steady, &n_moving),
            pdf: pdf_split.flux_split(q_sat, &n_moving, steady),
        }
    }

    /// Fractions of the grains per sample from counts.
    fn fractions(&self, counts: &[u32]) -> Vec<f64> {
        let n = self.flights.len().max(1) as f64;
        counts.iter().map(|&x| x as f64 / n).collect()
    }

    /// Per-sample flux from Σ u per sample.
    fn per_width(&self, sums: &[f64]) -> Vec<f64> {
        sums.iter().map(|x| x / self.width).collect()
    }

    /// The contact-free flights' split, open flights booked from their apex so far.
    fn free_flight_split(&self, steady: SteadyPart, n_moving: &[u32]) -> FluxSplit {
        let (mut sc, mut ss) = (self.sum_creep.clone(), self.sum_saltation.clone());
        let (mut nc, mut ns) = (self.n_creep.clone(), self.n_saltation.clone());
        let rise = self.geometry.map_or(f64::INFINITY, |geo| geo.rise);
        let (mut fc, mut fs, mut open) = (self.flights_creep, self.flights_saltation, 0);
        for f in self.flights.iter().filter(|f| !f.pending.is_empty()) {
            let saltation = f.apex > self.surface_now + rise;
            book(&f.pending, saltation, &mut sc, &mut ss, &mut nc, &mut ns);
            open += 1;
            if saltation {
                fs += 1;
            } else {
                fc += 1;
            }
        }
        let (q_creep, q_saltation) = (self.per_width(&sc), self.per_width(&ss));
        let (q_creep_sat, q_creep_sat_stderr) = steady.mean(&q_creep);
        let (q_saltation_sat, q_saltation_sat_stderr) = steady.mean(&q_saltation);
        FluxSplit {
            definition: self.criterion(),
            q_creep,
            q_saltation,
            frac_rest: self.fractions(&self.n_rest),
            frac_creep: self.fractions(&nc),
            frac_saltation: self.fractions(&ns),
            q_creep_sat,
            q_creep_sat_stderr,
            q_saltation_sat,
            q_saltation_sat_stderr,
            saltating_share: steady.share(&ns, n_moving),
            flights_creep: fc,
            flights_saltation: fs,
            flights_open_at_end: open,
            ..FluxSplit::none("")
        }
    }

    /// Steady number density (grains per l0²) per height bin of each of the hop split's
    /// classes (rest, creep, saltation), over the blocks from sample `first`; empty
    /// without height bins or a steady part.
    fn class_densities(&self, density: &[u32], first: Option<usize>) -> [Vec<f64>; 3] {
        let (Some(hb), Some(k)) = (self.heights, first) else {
            return Default::default();
        };
        let row = DENSITY_CLASSES * hb.bins;
        let first_block = k / hb.block;
        let samples = self.t.len().saturating_sub(first_block * hb.block).max(1);
        let area = self.width * hb.height / hb.bins as f64 * samples as f64;
        let mut out: [Vec<f64>; 3] = Default::default();
        for (c, o) in out.iter_mut().enumerate() {
            *o = (0..hb.bins)
                .map(|b| {
                    let n: u64 = density
                        .chunks_exact(row)
                        .skip(first_block)
                        .map(|blk| blk[c * hb.bins + b] as u64)
                        .sum();
                    n as f64 / area
                })
                .collect();
        }
        out
    }

    /// The hop split's series and steady values, booked up to the last sample. Its
    /// creeping grains are those moving in the bed and in low hops; its resting grains are
    /// this observer's (the same rest speed).
    fn hop_split(&self, steady: SteadyPart) -> FluxSplit {
        let (Some(h), Some(&t_last)) = (&self.hops, self.t.last()) else {
            return FluxSplit::none("");
        };
        let sums = h.finish(t_last);
        let (q_creep, q_saltation) = (self.per_width(&sums.creep), self.per_width(&sums.saltation));
        let (q_creep_sat, q_creep_sat_stderr) = steady.mean(&q_creep);
        let (q_saltation_sat, q_saltation_sat_stderr) = steady.mean(&q_saltation);
        let [density_rest, density_creep, density_saltation] =
            self.class_densities(&sums.density, steady.first);
        let n_creep: Vec<u32> = sums
            .n_bed
            .iter()
            .zip(&sums.n_low)
            .map(|(b, l)| b + l)
            .collect();
        FluxSplit {
            definition: h.criterion(self.cfg.saltation_height),
            q_creep,
            q_saltation,
            frac_rest: self.fractions(&self.n_rest),
            frac_creep: self.fractions(&n_creep),
            frac_saltation: self.fractions(&sums.n_saltation),
            q_creep_sat,
            q_creep_sat_stderr,
            q_saltation_sat,
            q_saltation_sat_stderr,
            saltating_share: steady.share(&sums.n_saltation, &sums.n_moving),
            flights_creep: sums.hops_low,
            flights_saltation: sums.hops_saltation,
            flights_open_at_end: sums.hops_open_at_end,
            density_rest,
            density_creep,
            density_saltation,
            split_velocity: f64::NAN,
        }
    }

    /// The lead criterion's name (`hop`, `free_flight`).
    pub(crate) fn criterion_name(&self) -> &'static str {
        self.cfg.criterion.name()
    }

    fn criterion(&self) -> String {
        let c = &self.cfg;
        format!(
            "per sample: rest if speed < {} l0/t0; else saltation if the contact-free flight \
             it lies in (between contacts with grains or the plate; top-wall reflections do \
             not end it) has its apex more than {} mean diameters above the bed surface \
             (where the area fraction falls to {} of its interior value), decided when the \
             flight ends; else creep; resting grains' v_x booked to creep",
            c.rest_speed, c.saltation_height, c.surface_fraction
        )
    }

    /// Every grain's class at `t` under the lead criterion, and the bed surface y_s, for a
    /// movie frame (empty before the first sample).
    pub(crate) fn frame_classes(&self, grains: &GrainSet, t: f64) -> (Vec<FrameClass>, f64) {
        let Some(now) = self.now(grains, t) else {
            return (Vec::new(), f64::NAN);
        };
        let classes = match self.cfg.criterion {
            RegimeCriterion::FreeFlight => now
                .grains
                .iter()
                .map(|c| match c {
                    RegimeNow::Rest => FrameClass::Rest,
                    RegimeNow::Creep => FrameClass::Creep,
                    RegimeNow::Saltation => FrameClass::Saltation,
                    RegimeNow::InFlight { .. } => FrameClass::Flight,
                })
                .collect(),
            RegimeCriterion::Hop => now
                .grains
                .iter()
                .zip(&now.hops)
                .map(|(c, h)| match (c, h) {
                    (RegimeNow::Rest, _) => FrameClass::Rest,
                    (_, HopNow::Bed) => FrameClass::Creep,
                    (_, HopNow::Hop) => FrameClass::Flight,
                    (_, HopNow::Saltation) => FrameClass::Saltation,
                })
                .collect(),
        };
        (classes, now.bed_surface)
    }

    /// The regimes at `t`, a sync point (every grain's clock at `t`).
    pub(crate) fn now(&self, grains: &GrainSet, t: f64) -> Option<RegimeSnapshot> {
        let geo = self.geometry?;
        let y_s = self.surface(grains, t, geo.slabs);
        let level = y_s + geo.rise;
        let rest2 = self.cfg.rest_speed * self.cfg.rest_speed;
        let classes = grains
            .grains
            .iter()
            .zip(&self.flights)
            .map(|(g, f)| {
                let (y, vy) = vertical_at(g, t, self.gravity);
                let apex = f.apex.max(y);
                if g.vx * g.vx + vy * vy < rest2 {
                    RegimeNow::Rest
                } else if apex > level {
                    RegimeNow::Saltation
                } else if t - f.t_start <= self.dt_drag * (1.0 + 1e-9) {
                    RegimeNow::Creep
                } else {
                    RegimeNow::InFlight { apex }
                }
            })
            .collect();
        Some(RegimeSnapshot {
            t,
            bed_surface: y_s,
            saltation_level: level,
            grains: classes,
            hops: self
                .hops
                .as_ref()
                .map(|h| h.now(grains, t))
                .unwrap_or_default(),
        })
    }
}

impl Observer for RegimesAccumulator {
    type Record = RegimeSeries;

    /// With the height profiles on, the hop split's class densities are kept on their bins.
    fn init(s: &Scenario) -> Option<Self> {
        let cfg = s.observe.regimes?;
        let heights = s.observe.profiles.as_ref().map(|p| HeightBins {
            bins: (p.bins as usize).min(u16::MAX as usize + 1),
            height: s.domain.height,
            block: s.steady.mser_batch.max(1) as usize,
        });
        Some(RegimesAccumulator::new(
            cfg,
            s.domain.width,
            s.domain.height,
            s.gravity,
            s.drag.interval,
            heights,
        ))
    }

    fn on_sample(&mut self, s: &Sample<'_>) {
        self.sample(s.t, s.grains, s.u);
    }

    fn on_contact(&mut self, grains: &GrainSet, c: Contact, t: f64) {
        self.contact(grains, c, t);
    }

    fn on_sync(&mut self, grains: &GrainSet, t: f64) {
        self.before_sync(grains, t);
    }

    fn finish(&self, end: &RunEnd<'_>) -> RegimeSeries {
        self.series(end.steady, end.q_sat, end.dt_sample, end.pdf_split)
    }
}

/// Books a flight's held samples to its class.
fn book(
    pending: &[(u32, f64)],
    saltation: bool,
    sum_creep: &mut [f64],
    sum_saltation: &mut [f64],
    n_creep: &mut [u32],
    n_saltation: &mut [u32],
) {
    let (sum, n) = if saltation {
        (sum_saltation, n_saltation)
    } else {
        (sum_creep, n_creep)
    };
    for &(k, vx) in pending {
        sum[k as usize] += vx;
        n[k as usize] += 1;
    }
}

#[cfg(test)]
mod tests;
