//! The bed one run hands on to the next: every grain's position, velocity and radius at the
//! end of a run, and a new run started from it (continuation sweeps, issue #24).
//!
//! Part of [`super`]. Owns [`BedState`] (plain serde data), taking it
//! ([`Simulation::bed_state`]), starting a run from it ([`Simulation::from_bed`]) and the
//! check that a bed fits a scenario ([`BedState::check_fits`], [`BedMismatch`]). What
//! carries over is the grains alone: clocks, TC stamps, sleep, the RNG, observers, counters
//! and ledgers belong to a run and start afresh (the crate docs, *Starting from another
//! run's bed*, say why). Not here: the fresh initial states ([`crate::bed`]), the whole
//! resumable state of a run ([`super::Checkpoint`]), and any file format (the runner's).

use super::{SimError, Simulation};
use crate::physics::bed::{initial_radii, BedSpec};
use crate::physics::collision::surface_gap;
use crate::physics::grain::{Grain, GrainSet};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Largest overlap a bed may carry, as a fraction of the pair's contact distance: the
/// stress suite's tolerance for round-off overlaps (`stress::MAX_OVERLAP`), which every
/// checked run stays below.
pub const BED_MAX_OVERLAP: f64 = 1e-9;

/// Tolerance on the box's walls, as a fraction of the grain's radius: the event loop's own
/// (a grain that far past a wall is a numerical failure there too).
const WALL_TOLERANCE: f64 = 1e-9;

/// The grains at the end of a run (a sync point), by id: what a continued run starts from.
/// Units: lengths in l0, velocities in l0/t0, times in t0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedState {
    /// Box width L (l0) of the run it was taken from.
    pub width: f64,
    /// Box height h (l0) of that run.
    pub height: f64,
    /// Simulated time (t0) it was taken at: provenance only, a run started from it
    /// starts at t = 0.
    pub t: f64,
    /// The grains; the index is the grain's id in both runs.
    pub grains: Vec<BedGrain>,
}

/// One grain of a [`BedState`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BedGrain {
    /// Horizontal position of the centre (l0), in [0, L).
    pub x: f64,
    /// Height of the centre above the plate (l0), in [radius, h − radius].
    pub y: f64,
    /// Horizontal velocity (l0/t0).
    pub vx: f64,
    /// Vertical velocity (l0/t0).
    pub vy: f64,
    /// Radius (l0).
    pub radius: f64,
}

/// Why a bed does not fit a scenario ([`BedState::check_fits`]).
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum BedMismatch {
    /// The box differs from the scenario's (`box.width` or `box.height`).
    #[error("the bed's {field} = {bed} differs from the scenario's {scenario}")]
    Box {
        /// The scenario field (`box.width`, `box.height`).
        field: &'static str,
        /// The bed's value (l0).
        bed: f64,
        /// The scenario's value (l0).
        scenario: f64,
    },
    /// The bed holds another number of grains than the scenario's `grains` section makes.
    #[error("the bed has {bed} grains where the scenario's `grains` section makes {scenario}")]
    GrainCount {
        /// Grains in the bed.
        bed: usize,
        /// Grains a fresh initial state of the scenario has.
        scenario: usize,
    },
    /// The same number of grains, but other sizes (`grains.d_small`, `d_large`,
    /// `large_fraction`, or explicit diameters).
    #[error(
        "the bed's grain sizes ({bed}) differ from the scenario's `grains` section ({scenario})"
    )]
    Radii {
        /// The bed's radii, counted: `74 × r 0.3, 298 × r 0.25`.
        bed: String,
        /// The scenario's, the same way.
        scenario: String,
    },
    /// A grain is not finite or lies outside the box.
    #[error("grain {id} of the bed lies outside the box or is not finite: {grain:?}")]
    Outside {
        /// Its id.
        id: usize,
        /// The grain.
        grain: BedGrain,
    },
    /// Two grains overlap beyond round-off ([`BED_MAX_OVERLAP`]).
    #[error("grains {a} and {b} of the bed overlap by {overlap:e} of their contact distance")]
    Overlap {
        /// One grain's id.
        a: usize,
        /// The other's.
        b: usize,
        /// The overlap as a fraction of the contact distance.
        overlap: f64,
    },
}

impl BedState {
    /// Number of grains.
    pub fn len(&self) -> usize {
        self.grains.len()
    }

    /// True when it holds no grain.
    pub fn is_empty(&self) -> bool {
        self.grains.is_empty()
    }

    /// Checks that the bed can start a run of `s`: the same box, the grain count and sizes
    /// a fresh initial state of `s` has (in any order: the seed only shuffles them), every
    /// grain finite and inside the box (to the event loop's tolerance), and no overlap
    /// beyond [`BED_MAX_OVERLAP`]. O(N²) in the overlap check: milliseconds for thousands of
    /// grains, once per run.
    pub fn check_fits(&self, s: &Scenario) -> Result<(), BedMismatch> {
        let (l, h) = (s.domain.width, s.domain.height);
        for (field, bed, scenario) in [("box.width", self.width, l), ("box.height", self.height, h)]
        {
            if bed != scenario {
                return Err(BedMismatch::Box {
                    field,
                    bed,
                    scenario,
                });
            }
        }
        let want = initial_radii(&BedSpec::from_scenario(s));
        if self.len() != want.len() {
            return Err(BedMismatch::GrainCount {
                bed: self.len(),
                scenario: want.len(),
            });
        }
        let mut have: Vec<f64> = self.grains.iter().map(|g| g.radius).collect();
        have.sort_by(f64::total_cmp);
        if have != want {
            return Err(BedMismatch::Radii {
                bed: counted(&have),
                scenario: counted(&want),
            });
        }
        for (id, g) in self.grains.iter().enumerate() {
            let finite = [g.x, g.y, g.vx, g.vy].iter().all(|v| v.is_finite());
            let tol = WALL_TOLERANCE * g.radius;
            let inside =
                (0.0..l).contains(&g.x) && g.y >= g.radius - tol && g.y <= h - g.radius + tol;
            if !(finite && inside) {
                return Err(BedMismatch::Outside { id, grain: *g });
            }
        }
        let grains = self.grain_set(0.0);
        for (a, ga) in grains.grains.iter().enumerate() {
            for (b, gb) in grains.grains.iter().enumerate().skip(a + 1) {
                let sigma = ga.radius + gb.radius;
                let overlap = -surface_gap(ga, gb, l) / sigma;
                if overlap > BED_MAX_OVERLAP {
                    return Err(BedMismatch::Overlap { a, b, overlap });
                }
            }
        }
        Ok(())
    }

    /// The grains as a new run holds them at `t`: awake, never collided, clocks at `t`.
    fn grain_set(&self, t: f64) -> GrainSet {
        GrainSet {
            grains: self
                .grains
                .iter()
                .map(|g| Grain::new(g.x, g.y, g.vx, g.vy, g.radius, t))
                .collect(),
        }
    }
}

/// Sorted radii as `n × r value` runs, largest first: `74 × r 0.3, 298 × r 0.25`.
fn counted(sorted: &[f64]) -> String {
    let mut runs: Vec<(usize, f64)> = Vec::new();
    for &r in sorted.iter().rev() {
        match runs.last_mut() {
            Some((n, v)) if v.to_bits() == r.to_bits() => *n += 1,
            _ => runs.push((1, r)),
        }
    }
    let shown: Vec<String> = runs.iter().map(|(n, r)| format!("{n} × r {r}")).collect();
    shown.join(", ")
}

impl Simulation {
    /// The grains now, for a run to start from ([`Self::from_bed`]): at the end of a run,
    /// before [`Self::finish`] consumes it. Meant at a sync point (between calls to
    /// [`Self::step`]), where every grain's clock is [`Self::time`]; the velocities are
    /// those after the drag the run has applied up to now (at the end of a Strang run, the
    /// closing half kick: the state its last sample read).
    pub fn bed_state(&self) -> BedState {
        let s = &self.state.scenario;
        BedState {
            width: s.domain.width,
            height: s.domain.height,
            t: self.state.t_now,
            grains: self
                .state
                .grains
                .grains
                .iter()
                .map(|g| BedGrain {
                    x: g.x,
                    y: g.y,
                    vx: g.vx,
                    vy: g.vy,
                    radius: g.radius,
                })
                .collect(),
        }
    }

    /// A new run of `scenario` (its own u*, seed, observers and run length, from t = 0)
    /// whose grains are `bed`'s instead of the scenario's fresh initial state. Positions,
    /// velocities and radii are kept exactly; every grain's clock starts at t = 0, its TC
    /// clock as never collided, and it is awake. Validates the scenario, then the bed
    /// against it ([`BedState::check_fits`]: [`SimError::Bed`] names the mismatch), and
    /// takes the t = 0 sample as [`Self::new`] does. Deterministic: the same scenario and
    /// bed give the same run bit for bit, and the seed draws nothing (it only builds a fresh
    /// bed).
    pub fn from_bed(scenario: &Scenario, bed: &BedState) -> Result<Self, SimError> {
        scenario.validate()?;
        bed.check_fits(scenario)?;
        Ok(Simulation::start_with(
            scenario,
            bed.grain_set(0.0),
            Self::rng(scenario),
        ))
    }
}
