//! The stress scenes and the invariants checked through them, shared by
//! `tests/stress.rs` (short forms in CI, long forms with `--ignored`) and `sweep bench
//! stress`.
//!
//! Owns the extreme scenarios of issue #4 and one checked run loop. After every sync point
//! it checks: no overlap beyond 1e−9 of a contact distance, the horizontal momentum balance
//! (Σ v_x change = drag, plate and bed impulses) and the energy balance (E change = drag
//! work and the collision, plate and bed changes) to round-off, and the event rate against
//! a tripwire.
//! The engine itself refuses NaN or infinite state, grains outside the box and events in the
//! past ([`SimError::Numerical`]). It does not time anything but the wall clock of the
//! whole run, for the report.

use crate::scenario::{DragLawChoice, ExplicitGrain, InitialState, Profile, Scenario};
use crate::simulation::{EnergyLedger, SimError, Simulation};
use serde::Serialize;
use std::time::Instant;
use thiserror::Error;

/// Largest overlap tolerated, as a fraction of the pair's contact distance.
pub const MAX_OVERLAP: f64 = 1e-9;
/// Largest relative momentum or energy residual tolerated (round-off over ~1e8 events).
pub const MAX_RESIDUAL: f64 = 1e-9;

/// One extreme scene.
#[derive(Debug, Clone)]
pub struct StressScene {
    /// Short name, used to pick a scene in tests and reports.
    pub name: &'static str,
    /// The scenario, with its run length for the form asked for.
    pub scenario: Scenario,
}

/// What a checked run saw.
#[derive(Debug, Clone, Serialize)]
pub struct StressReport {
    /// Scene name.
    pub name: &'static str,
    /// Number of grains.
    pub n_grains: usize,
    /// Simulated time (t0).
    pub sim_time: f64,
    /// Events executed.
    pub events: u64,
    /// Wall time of the run, checks included (s).
    pub wall_seconds: f64,
    /// Largest overlap seen at any sync point, as a fraction of the contact distance.
    pub max_overlap: f64,
    /// Highest event rate over one drag interval (events/t0).
    pub peak_events_per_t0: f64,
    /// Largest |Σ v_x − Σ v_x(0) − impulses| over all sync points, relative.
    pub momentum_residual: f64,
    /// Largest |E − E(0) − ledger| over all sync points, relative to |E(0)| + Σ|ledger|.
    pub energy_residual: f64,
    /// Mechanical energy at t = 0 and at the end.
    pub energy_start: f64,
    /// Mechanical energy at the end.
    pub energy_end: f64,
    /// Where the energy went.
    pub energy_ledger: EnergyLedger,
}

/// An invariant that broke, with the time it broke at.
#[derive(Debug, Error)]
pub enum StressFailure {
    /// The engine refused to continue (NaN, grain outside the box, event in the past).
    #[error("{scene}: {source}")]
    Engine {
        /// Scene name.
        scene: &'static str,
        /// The engine's error.
        source: SimError,
    },
    /// A checked invariant broke.
    #[error("{scene}: {what} at t = {t}")]
    Invariant {
        /// Scene name.
        scene: &'static str,
        /// Simulated time (t0).
        t: f64,
        /// What broke, with the figure.
        what: String,
    },
}

/// The scenes, short (`long = false`, seconds in all) or long (minutes; ≥ 1e8 events for
/// the drift run).
pub fn scenes(long: bool) -> Vec<StressScene> {
    let len = |short: f64, long_: f64| if long { long_ } else { short };
    let mut v = vec![
        scene("plastic r=0, t_c=1e-8", sticky(0.0, len(0.01, 0.2))),
        scene(
            "nearly plastic r=0.05, t_c=1e-8",
            sticky(0.05, len(0.01, 0.2)),
        ),
        scene("thick bed, 30 layers", thick_bed(len(0.3, 20.0))),
        scene(
            "30 layers asleep, r=0",
            sleeping_thick_bed(if long { 1e-8 } else { 1e-6 }, len(0.5, 1.0)),
        ),
        scene(
            "log u*=60 (top wall)",
            top_wall(Profile::Log, 60.0, len(2.0, 20.0)),
        ),
        scene(
            "parabolic u*=6 (top wall)",
            top_wall(Profile::Parabolic, 6.0, len(2.0, 20.0)),
        ),
        scene(
            "quadratic drag, gamma dt >> 1",
            enormous_slip(false, len(1.0, 10.0)),
        ),
        scene(
            "linear drag, gamma dt = 5e4",
            enormous_slip(true, len(1.0, 10.0)),
        ),
        scene("touching row, exact ties", ties(6, len(0.5, 5.0))),
        scene("monodisperse crystal", crystal(len(1.0, 20.0))),
    ];
    if long {
        v.push(scene("standard scene, >= 1e8 events", long_drift()));
    }
    v
}

/// The scene called `name` in the given form.
pub fn scene_named(name: &str, long: bool) -> Option<StressScene> {
    scenes(long).into_iter().find(|s| s.name == name)
}

fn scene(name: &'static str, scenario: Scenario) -> StressScene {
    StressScene { name, scenario }
}

/// Runs a scene to its end, checking after every drag interval.
pub fn run(scene: &StressScene) -> Result<StressReport, StressFailure> {
    let name = scene.name;
    let engine = |source| StressFailure::Engine {
        scene: name,
        source,
    };
    let start = Instant::now();
    let mut sim = Simulation::new(&scene.scenario).map_err(engine)?;
    let mut check = Checker::new(&sim);
    while !sim.is_finished() {
        let (t0, e0) = (sim.time(), sim.counters().events());
        sim.step().map_err(engine)?;
        check
            .after_step(&sim, t0, e0)
            .map_err(|what| StressFailure::Invariant {
                scene: name,
                t: sim.time(),
                what,
            })?;
    }
    Ok(StressReport {
        name,
        n_grains: sim.n_grains(),
        sim_time: sim.time(),
        events: sim.counters().events(),
        wall_seconds: start.elapsed().as_secs_f64(),
        max_overlap: check.max_overlap,
        peak_events_per_t0: check.peak_rate,
        momentum_residual: check.momentum_residual,
        energy_residual: check.energy_residual,
        energy_start: check.e0,
        energy_end: sim.total_energy(),
        energy_ledger: *sim.energy_ledger(),
    })
}

/// The invariants and their running extremes.
struct Checker {
    p0: f64,
    e0: f64,
    rate_bound: f64,
    max_overlap: f64,
    peak_rate: f64,
    momentum_residual: f64,
    energy_residual: f64,
}

impl Checker {
    fn new(sim: &Simulation) -> Self {
        // Strang's opening half kick is already in the ledgers at t = 0.
        Checker {
            p0: sim.grains().momentum_x() - sim.momentum_ledger().total(),
            e0: sim.total_energy() - sim.energy_ledger().total(),
            // Not a law, a tripwire: elastic TC rattling in a tight cage can exceed 1/t_c
            // per contact, but a collapse or a zero-time loop blows far past this.
            rate_bound: sim.n_grains() as f64 * 100.0 / sim.scenario().collision.t_c,
            max_overlap: 0.0,
            peak_rate: 0.0,
            momentum_residual: 0.0,
            energy_residual: 0.0,
        }
    }

    fn after_step(&mut self, sim: &Simulation, t0: f64, events0: u64) -> Result<(), String> {
        let rate = (sim.counters().events() - events0) as f64 / (sim.time() - t0);
        self.peak_rate = self.peak_rate.max(rate);
        if rate > self.rate_bound {
            return Err(format!(
                "event rate {rate:e}/t0 above {:e}",
                self.rate_bound
            ));
        }
        self.max_overlap = self.max_overlap.max(sim.max_overlap());
        if self.max_overlap > MAX_OVERLAP {
            return Err(format!("overlap {:e}", self.max_overlap));
        }
        let m = sim.momentum_ledger();
        let scale = 1.0 + m.drag_x.abs() + m.plate_x.abs() + m.bed_x.abs() + self.p0.abs();
        let residual = (sim.grains().momentum_x() - self.p0 - m.total()).abs() / scale;
        self.momentum_residual = self.momentum_residual.max(residual);
        if residual > MAX_RESIDUAL {
            return Err(format!("momentum residual {residual:e}"));
        }
        let e = sim.energy_ledger();
        let scale =
            1.0 + self.e0.abs() + e.drag.abs() + e.collisions.abs() + e.plate.abs() + e.bed.abs();
        let residual = (sim.total_energy() - self.e0 - e.total()).abs() / scale;
        self.energy_residual = self.energy_residual.max(residual);
        if residual > MAX_RESIDUAL {
            return Err(format!("energy residual {residual:e}"));
        }
        Ok(())
    }
}

/// A small bed (L = 8, h = 8, three layers, t_c = 1e-4, log u* = 6) that runs in a fraction
/// of a second: the base of most stress scenes and of the engine's integration tests.
pub fn small_bed(t_end: f64) -> Scenario {
    let mut s = Scenario::default();
    s.domain.width = 8.0;
    s.domain.height = 8.0;
    s.grains.init = InitialState::Bed {
        layers: 3,
        speed: 0.1,
    };
    s.collision.t_c = 1e-4;
    s.fluid.u_star = 6.0;
    s.run.t_end = t_end;
    s
}

/// Two layers in a 4 × 4 box, dropped fast, with (nearly) plastic collisions and t_c = 1e-8.
fn sticky(r: f64, t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.domain.width = 4.0;
    s.domain.height = 4.0;
    s.grains.init = InitialState::Bed {
        layers: 2,
        speed: 0.5,
    };
    s.collision.restitution = r;
    s.collision.t_c = 1e-8;
    s
}

fn thick_bed(t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.domain.height = 24.0;
    s.grains.init = InitialState::Bed {
        layers: 30,
        speed: 0.01,
    };
    s.fluid.u_star = 8.0;
    s
}

/// The quiescent-bed shortcut under load: 30 layers, most asleep, under mobile top layers;
/// plastic collisions and a tiny t_c make the bounce speed off sleepers matter, and the
/// wakes also wake the load above the woken grains.
fn sleeping_thick_bed(t_c: f64, t_end: f64) -> Scenario {
    let mut s = thick_bed(t_end);
    sleep_on(&mut s);
    s.collision.restitution = 0.0;
    s.collision.t_c = t_c;
    s
}

/// Sleeping on, as the stress suite runs it: the stillness policy over a 0.1 t0 window (10
/// sync points) instead of its default 1 t0, so that grains fall asleep, and are woken,
/// within the short forms.
pub fn sleep_on(s: &mut Scenario) {
    s.sleep = crate::scenario::Sleep::stillness_over(10);
}

fn top_wall(profile: Profile, u: f64, t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.domain.height = 16.0;
    s.fluid.profile = profile;
    s.fluid.u_star = u;
    s
}

fn enormous_slip(linear: bool, t_end: f64) -> Scenario {
    let mut s = top_wall(Profile::Log, 20.0, t_end);
    s.drag.interval = 0.05;
    if linear {
        s.drag.law = DragLawChoice::Linear;
        s.drag.gamma = 1e6;
    } else {
        s.drag.law = DragLawChoice::Quadratic;
        s.drag.cd_rho = 1e4; // γΔt_d = 0.75·1e4/0.5·|slip|·0.05 ≫ 1
    }
    s
}

/// A row of touching grains on the plate, mirror-symmetric so that events tie exactly,
/// with a symmetric second row falling onto it.
fn ties(n_row: usize, t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.domain.width = 8.0;
    s.domain.height = 4.0;
    let d = 0.5;
    let mut grains = Vec::new();
    for k in 0..n_row {
        let x = 1.0 + k as f64 * d; // exactly touching neighbours
        let vx = if k == 0 {
            1.0
        } else if k + 1 == n_row {
            -1.0
        } else {
            0.0
        };
        grains.push(ExplicitGrain {
            x,
            y: 0.25,
            vx,
            vy: 0.0,
            d,
        });
        grains.push(ExplicitGrain {
            x,
            y: 2.0,
            vx: 0.0,
            vy: -1.0,
            d,
        });
    }
    s.grains.init = InitialState::Explicit { grains };
    s
}

fn crystal(t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n: 48, speed: 0.0 };
    s.domain.height = 6.0;
    s.fluid.u_star = 4.0;
    s
}

/// The standard scene near threshold (log u* = 2, dense and agitated) at t_c = 1e-5 for
/// 150 t0: ≥ 1e8 events.
fn long_drift() -> Scenario {
    let mut s = Scenario::default();
    s.fluid.u_star = 2.0;
    s.collision.t_c = 1e-5;
    s.run.t_end = 150.0;
    s
}
