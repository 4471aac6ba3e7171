//! The event loop: predicts, schedules and executes events, and runs the sync points where
//! drag kicks and the queue rebuild happen.
//!
//! Owns the [`Simulation`] type. Its state (`State`: grains, TC clocks, RNG, schedule
//! indices, observers, counters) is kept apart from the loop's scratch (event queue, cell
//! list, per-grain event counters), so a checkpoint is the state alone and the scratch is
//! rebuilt. The loop between two sync points is pure event-driven dynamics: peek, stream the
//! grains involved to now, execute, bump their counters, re-predict them. Stale entries are
//! re-predicted when they reach the top. The loop's constants are resolved from the scenario
//! once, in `params.rs`, the one place where configuration becomes physics.

mod bed_state;
mod checkpoint;
mod guard;
mod hook;
mod params;
mod predict;
mod sleep;

pub use bed_state::{BedGrain, BedMismatch, BedState, BED_MAX_OVERLAP};
pub use checkpoint::Checkpoint;
pub use guard::{TrapReport, TrappedGrain};
pub use hook::{EventBudget, EventHandler};

use params::Params;
use predict::earlier;

use crate::observers::observe::Observers;
use crate::observers::observer::FluidNow;
use crate::observers::regimes::RegimeSnapshot;
use crate::observers::stationarity;
use crate::observers::steady;
use crate::observers::stopping;
use crate::output::{Counters, RunOutput};
use crate::physics::bed::{initial_grains, BedSpec};
use crate::physics::cells::CellList;
use crate::physics::collision::{kinetic, pair_mut};
use crate::physics::drag::Drag;
use crate::physics::event::Contact;
use crate::physics::event_queue::{Event, EventKind, EventQueue, Face};
use crate::physics::flight::stream;
use crate::physics::fluid_column::{ColumnStress, FeedbackParams, FluidColumn};
use crate::physics::grain::{GrainId, GrainSet};
use crate::scenario::{KickScheme, Scenario, ScenarioError};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a simulation could not be built, restored or continued.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SimError {
    /// The scenario failed validation.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A checkpoint does not describe a consistent state.
    #[error("checkpoint rejected: {0}")]
    Checkpoint(String),
    /// A bed handed on from another run does not fit the scenario
    /// ([`Simulation::from_bed`]).
    #[error("bed state rejected: {0}")]
    Bed(#[from] BedMismatch),
    /// An invariant broke (NaN, grain outside the box, event in the past).
    #[error("numerical failure at t = {t}: {what}")]
    Numerical {
        /// Simulated time (t0).
        t: f64,
        /// What broke.
        what: String,
    },
    /// The event rate stayed far above what N and t_c allow (a Zeno trap): the grains and
    /// the events that repeat are named.
    #[error("{0}")]
    Trapped(Box<TrapReport>),
}

/// Everything that defines the future of a run at a sync point.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub(crate) struct State {
    pub(crate) scenario: Scenario,
    pub(crate) grains: GrainSet,
    pub(crate) rng: ChaCha8Rng,
    /// Sync points passed since t = 0; the current time is `syncs × Δt_d` (or t_end).
    pub(crate) syncs: u64,
    pub(crate) t_now: f64,
    /// Index of the next sample; its instant is `index × sample_interval`.
    pub(crate) next_sample: u64,
    pub(crate) observers: Observers,
    pub(crate) counters: Counters,
    pub(crate) ledger: MomentumLedger,
    #[serde(default)]
    pub(crate) energy: EnergyLedger,
    pub(crate) finished: bool,
    /// The adaptive rule that ended the run, if one did ([`stopping::at_sync`]).
    #[serde(default)]
    pub(crate) stopped: Option<crate::output::StopReason>,
    /// Where each grain's current rest spell began (the stillness policy; empty until first
    /// used).
    #[serde(default)]
    pub(crate) rest_anchors: Vec<(f64, f64)>,
    /// With fluid feedback on, the fluid's memory of the grains (the averaged τ_g per cell
    /// and its momentum ledger); absent, and not written, with it off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(crate) fluid: Option<ColumnStress>,
}

/// Where horizontal momentum came from: grain–grain collisions conserve it, so
/// Σ v_x(t) − Σ v_x(0) = `drag_x` + `plate_x` + `bed_x` up to round-off.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct MomentumLedger {
    /// Horizontal impulse given by drag kicks.
    pub drag_x: f64,
    /// Horizontal impulse given by the plate (v → −v).
    pub plate_x: f64,
    /// Horizontal impulse given by the sleeping bed: bounces off sleepers, and minus the
    /// momentum of each grain as it falls asleep. A frozen bed passes it to the ground, as
    /// the contact network of a resting bed passes stress to the plate.
    #[serde(default)]
    pub bed_x: f64,
}

impl MomentumLedger {
    /// Σ of all external horizontal impulses.
    pub fn total(&self) -> f64 {
        self.drag_x + self.plate_x + self.bed_x
    }
}

/// Where mechanical energy E = Σ (v²/2 + g y) went: free flight conserves it exactly, so
/// E(t) − E(0) = Σ of the fields up to round-off.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct EnergyLedger {
    /// Work done by drag kicks.
    pub drag: f64,
    /// Change in grain–grain collisions (≤ 0; round-off only for elastic ones).
    pub collisions: f64,
    /// Change at the plate: the TC bounce speed g·t_c given to a grain resting on it (≥ 0).
    pub plate: f64,
    /// Change at sleepers: bounces off them, and the kinetic energy of grains as they fall
    /// asleep.
    pub bed: f64,
}

impl EnergyLedger {
    /// Σ of all changes.
    pub fn total(&self) -> f64 {
        self.drag + self.collisions + self.plate + self.bed
    }
}

/// Rebuildable scratch of the event loop: never serialised.
#[derive(Debug, Clone)]
struct Scratch {
    cells: CellList,
    sched: Schedule,
    /// Each grain's impulse of the latest drag kick, kept only for observers that read it.
    kick_impulse: Vec<f64>,
    /// With fluid feedback on, the column's grid and profile table: a function of
    /// `State::fluid`, rebuilt from it on restore.
    column: Option<FluidColumn>,
    /// With fluid feedback on, the latest kick's impulse per cell of the column.
    column_impulse: Vec<f64>,
}

/// The queue and the per-grain bookkeeping that invalidates its entries.
#[derive(Debug, Clone)]
struct Schedule {
    queue: EventQueue,
    /// Per-grain event counters: bumped whenever a grain's velocity changes.
    count: Vec<u32>,
    /// Per-grain earliest non-crossing event (pair or wall). The queue holds the earlier of
    /// this and the next cell crossing, so a crossing only has to look at the new cells.
    other: Vec<Event>,
    /// Instant of the next sync point: contacts with sleepers are looked for up to here
    /// (the rebuild there predicts everything afresh).
    t_next_sync: f64,
}

/// A running simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    state: State,
    params: Params,
    scratch: Scratch,
}

impl Simulation {
    /// Validates the scenario, builds the initial state and takes the t = 0 sample.
    pub fn new(scenario: &Scenario) -> Result<Self, SimError> {
        scenario.validate()?;
        let mut rng = Self::rng(scenario);
        let grains = initial_grains(&BedSpec::from_scenario(scenario), &mut rng);
        Ok(Simulation::start_with(scenario, grains, rng))
    }

    /// The run's RNG, seeded from `run.seed`; only a fresh initial state draws from it.
    fn rng(scenario: &Scenario) -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(scenario.run.seed)
    }

    /// A run of the (validated) `scenario` from `grains` at t = 0, its t = 0 sample taken.
    fn start_with(scenario: &Scenario, grains: GrainSet, rng: ChaCha8Rng) -> Self {
        // With feedback on, the fluid starts undisturbed: the grains slow it within T_f.
        let fluid = column_cells(scenario).map(ColumnStress::undisturbed);
        let state = State {
            scenario: scenario.clone(),
            grains,
            rng,
            syncs: 0,
            t_now: 0.0,
            next_sample: 0,
            observers: Observers::new(scenario),
            counters: Counters::default(),
            ledger: MomentumLedger::default(),
            energy: EnergyLedger::default(),
            finished: false,
            stopped: None,
            rest_anchors: Vec::new(),
            fluid,
        };
        let mut sim = Simulation::from_state(state);
        sim.start();
        sim
    }

    fn from_state(state: State) -> Self {
        let params = Params::new(&state.scenario);
        let n = state.grains.len();
        let cells = CellList::new(params.width, params.height, params.cell_size, n);
        let column = params.feedback.map(|f| {
            let mut column = FluidColumn::new(params.fluid, f, params.height);
            if let Some(stress) = &state.fluid {
                column.update(stress);
            }
            column
        });
        let mut sim = Simulation {
            state,
            params,
            scratch: Scratch {
                cells,
                kick_impulse: Vec::new(),
                column,
                column_impulse: Vec::new(),
                sched: Schedule {
                    queue: EventQueue::new(n),
                    count: vec![0; n],
                    other: vec![Event::NONE; n],
                    t_next_sync: 0.0,
                },
            },
        };
        sim.rebuild();
        sim
    }

    /// t = 0: sample the initial state; Strang's opening half kick.
    fn start(&mut self) {
        self.take_samples_at_sync(0.0);
        if self.params.scheme == KickScheme::Strang {
            self.kick(0.5 * self.params.dt_drag);
            self.state.counters.kicks += 1;
        }
        self.rebuild();
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.state.scenario
    }

    /// Number of grains N.
    pub fn n_grains(&self) -> usize {
        self.state.grains.len()
    }

    /// The grains; between calls to [`Self::step`] every grain's clock equals [`Self::time`].
    pub fn grains(&self) -> &GrainSet {
        &self.state.grains
    }

    /// Current simulated time (t0): always a sync point between calls.
    pub fn time(&self) -> f64 {
        self.state.t_now
    }

    /// True once `run.t_end` is reached, or the adaptive stop rule ended the run.
    pub fn is_finished(&self) -> bool {
        self.state.finished
    }

    /// Counters so far.
    pub fn counters(&self) -> &Counters {
        &self.state.counters
    }

    /// The motion regimes now (a sync point): the bed surface and each grain's class, or
    /// `None` if `observe.regimes` is off. Read-only; for rendering a run as it goes (see
    /// [`crate::regimes::RegimeNow`] for what each class means at the current instant).
    pub fn regimes_now(&self) -> Option<RegimeSnapshot> {
        self.state
            .observers
            .regimes_now(&self.state.grains, self.state.t_now)
    }

    /// The fluid's velocity u_f(y) now (l0/t0): with fluid feedback on the profile the grains
    /// have slowed, otherwise the fixed one; 0 where the fluid does nothing (y ≤ y0).
    pub fn fluid_velocity(&self, y: f64) -> f64 {
        if !self.params.fluid.acts_at(y) {
            return 0.0;
        }
        match &self.scratch.column {
            Some(column) => column.velocity(y),
            None => self.params.fluid.velocity(y),
        }
    }

    /// With fluid feedback on, the fluid column: its grid and the profile in force.
    pub fn fluid_column(&self) -> Option<&FluidColumn> {
        self.scratch.column.as_ref()
    }

    /// With fluid feedback on, the fluid's memory of the grains: τ_g per cell averaged over
    /// T_f, and the momentum the fluid has handed to them.
    pub fn column_stress(&self) -> Option<&ColumnStress> {
        self.state.fluid.as_ref()
    }

    /// Horizontal impulses from drag, plate and sleeping bed so far.
    pub fn momentum_ledger(&self) -> &MomentumLedger {
        &self.state.ledger
    }

    /// Changes of mechanical energy by drag, collisions, plate and sleeping bed so far.
    pub fn energy_ledger(&self) -> &EnergyLedger {
        &self.state.energy
    }

    /// Advances to the next sync point (one drag interval, or to t_end).
    pub fn step(&mut self) -> Result<(), SimError> {
        self.step_with(&mut ()).map(|_| ())
    }

    /// [`Self::step`], showing every event to `handler` before it is executed (`&mut ()`
    /// shows nothing). Returns `false` if the handler stopped the loop before the sync
    /// point: the simulation is then between two sync points (grains on their own clocks,
    /// so no checkpoint), and the next call goes on from the event it was shown.
    pub fn step_with<H: EventHandler>(&mut self, handler: &mut H) -> Result<bool, SimError> {
        if self.state.finished {
            return Ok(true);
        }
        let t_sync = self.params.sync_time(self.state.syncs + 1);
        if !self.run_events_until(t_sync, handler)? {
            return Ok(false);
        }
        self.sync(t_sync)?;
        Ok(true)
    }

    /// Runs [`Self::step`] until the end of the run.
    pub fn run_to_end(&mut self) -> Result<(), SimError> {
        while !self.state.finished {
            self.step()?;
        }
        Ok(())
    }

    /// Ends the run: steady-state analysis and the observables.
    pub fn finish(self) -> RunOutput {
        let s = &self.state.scenario;
        let steady = self
            .state
            .observers
            .flux()
            .and_then(|f| steady::analyze(&f.q, s.run.sample_interval, &s.steady));
        let stationarity = self
            .state
            .observers
            .flux()
            .and_then(|f| stationarity::analyze(&f.q, s.run.sample_interval, &s.steady));
        let first = steady.as_ref().map(|st| st.first_steady_sample);
        let q_sat = steady.as_ref().map_or(f64::NAN, |st| st.q_sat);
        let r = self.state.observers.finish(first, q_sat, &s.steady);
        RunOutput {
            n_grains: self.state.grains.len(),
            t_end: self.state.t_now,
            flux: r.flux,
            energy: r.energy,
            pdf: r.pdf,
            profiles: r.profiles,
            steady,
            stationarity,
            regimes: r.regimes,
            segregation: r.segregation,
            grain_stress: r.grain_stress,
            fluid: r.fluid,
            frames: r.frames,
            stop: stopping::record(s, self.state.t_now, self.state.stopped),
            counters: self.state.counters,
        }
    }

    // ----- the loop between sync points -----

    /// Executes every event before `t_sync`; `false` if the handler stopped first.
    fn run_events_until<H: EventHandler>(
        &mut self,
        t_sync: f64,
        handler: &mut H,
    ) -> Result<bool, SimError> {
        let (mut window_events, mut t_window) = (0u32, self.state.t_now);
        loop {
            let (i, ev) = self.scratch.sched.queue.peek();
            let ts = self.params.sample_time(self.state.next_sample);
            if ts <= ev.t && ts < t_sync && !self.params.at_sync(ts, t_sync) {
                let fluid = fluid_now(&self.scratch.column, &self.state.fluid);
                self.state.observers.sample(ts, &self.state.grains, fluid);
                self.state.counters.samples += 1;
                self.state.next_sample += 1;
                continue;
            }
            if ev.t >= t_sync {
                handler.before_sync(self, t_sync);
                return Ok(true);
            }
            if ev.t < self.state.t_now {
                return Err(SimError::Numerical {
                    t: self.state.t_now,
                    what: format!("event for grain {i} scheduled in the past at {}", ev.t),
                });
            }
            if H::SEES_EVENTS
                && handler
                    .before_event(self, ev.t, self.contact_of(i, ev))
                    .is_break()
            {
                return Ok(false);
            }
            self.state.t_now = ev.t;
            self.execute(i, ev);
            window_events += 1;
            if window_events == guard::WINDOW {
                if self.state.t_now - t_window < self.guard_span(guard::WINDOW) {
                    let report = self.trap_report(t_window, t_sync);
                    return Err(SimError::Trapped(Box::new(report)));
                }
                (window_events, t_window) = (0, self.state.t_now);
            }
        }
    }

    fn execute(&mut self, i: GrainId, ev: Event) {
        match ev.kind {
            EventKind::Pair {
                partner,
                partner_count,
            } => {
                let j = partner as usize;
                if self.scratch.sched.count[j] == partner_count {
                    self.pair_collision(i, j);
                } else {
                    self.state.counters.stale_events += 1;
                    self.predict(i);
                }
            }
            EventKind::Plate => {
                let now = self.state.t_now;
                self.state
                    .observers
                    .contact(&self.state.grains, Contact::Plate(i), now);
                let contacts = self.params.contacts;
                let out = contacts.plate_rule(self.touch(i));
                self.state.energy.plate += out.d_energy;
                self.state.ledger.plate_x += out.impulse_x;
                self.state.counters.plate_contacts += 1;
                self.after_change(i);
            }
            EventKind::TopWall => {
                let now = self.state.t_now;
                self.state
                    .observers
                    .contact(&self.state.grains, Contact::TopWall(i), now);
                let contacts = self.params.contacts;
                contacts.surface_rule(self.touch(i));
                self.state.counters.surface_contacts += 1;
                self.after_change(i);
            }
            EventKind::Crossing(face) => {
                self.cross(i, face);
                self.state.counters.cell_crossings += 1;
                self.predict_after_crossing(i, face);
            }
            EventKind::None => unreachable!("an empty entry has infinite time"),
        }
    }

    /// Streams grain `i` to now and stamps its TC clock: it is about to change velocity.
    fn touch(&mut self, i: GrainId) -> &mut crate::physics::grain::Grain {
        let now = self.state.t_now;
        let g = &mut self.state.grains.grains[i];
        stream(g, now, self.params.gravity);
        g.t_last_collision = now;
        g
    }

    fn after_change(&mut self, i: GrainId) {
        self.scratch.sched.count[i] = self.scratch.sched.count[i].wrapping_add(1);
        self.predict(i);
    }

    fn pair_collision(&mut self, i: GrainId, j: GrainId) {
        debug_assert!(
            !self.state.grains.grains[i].asleep,
            "sleepers own no events"
        );
        if self.state.grains.grains[j].asleep {
            return self.hit_sleeper(i, j);
        }
        let now = self.state.t_now;
        self.state
            .observers
            .contact(&self.state.grains, Contact::Pair(i, j), now);
        let p = self.params;
        let (a, b) = pair_mut(&mut self.state.grains.grains, i, j);
        stream(a, now, p.gravity);
        stream(b, now, p.gravity);
        if let Some(out) = p.contacts.pair_rule(now, a, b) {
            self.state.energy.collisions += out.d_energy;
            self.state.counters.tc_elastic += out.tc_elastic as u64;
        }
        self.state.counters.pair_collisions += 1;
        self.scratch.sched.count[i] = self.scratch.sched.count[i].wrapping_add(1);
        self.scratch.sched.count[j] = self.scratch.sched.count[j].wrapping_add(1);
        self.predict(i);
        self.predict(j);
    }

    fn cross(&mut self, i: GrainId, face: Face) {
        let cells = &mut self.scratch.cells;
        let (mut col, mut row) = cells.col_row(i);
        let g = &mut self.state.grains.grains[i];
        let x = g.x;
        match face {
            Face::Right if col + 1 == cells.ncx => {
                col = 0;
                g.x -= self.params.width;
                self.state.observers.wrapped(i, x, g.x);
            }
            Face::Right => col += 1,
            Face::Left if col == 0 => {
                col = cells.ncx - 1;
                g.x += self.params.width;
                self.state.observers.wrapped(i, x, g.x);
            }
            Face::Left => col -= 1,
            Face::Up => row += 1,
            Face::Down => row -= 1,
        }
        cells.move_to(i, col, row);
    }

    // ----- sync points -----

    /// Brings every grain to `t_sync`, takes the samples due there, kicks, and rebuilds the
    /// cells and the queue (unless the run is over).
    fn sync(&mut self, t_sync: f64) -> Result<(), SimError> {
        let p = self.params;
        self.state.t_now = t_sync;
        self.state.observers.before_sync(&self.state.grains, t_sync);
        let observers = &mut self.state.observers;
        for (i, g) in self.state.grains.grains.iter_mut().enumerate() {
            stream(g, t_sync, p.gravity);
            let x = g.x;
            g.x = g.x.rem_euclid(p.width);
            if g.x >= p.width {
                g.x = 0.0;
            }
            if g.x != x {
                observers.wrapped(i, x, g.x);
            }
        }
        self.check_state()?;
        let dt = p.dt_drag;
        // Strang: the closing half kick of the interval that ends here, then the samples
        // (where none is due, it merges with the next opening half below).
        let sample_due = self.sample_due_at(t_sync);
        if p.scheme == KickScheme::Strang && sample_due {
            self.kick(0.5 * dt);
        }
        self.take_samples_at_sync(t_sync);
        self.state.syncs += 1;
        let (scenario, flux) = (&self.state.scenario, self.state.observers.flux());
        self.state.stopped = stopping::at_sync(scenario, self.state.syncs, t_sync >= p.t_end, flux);
        let last = t_sync >= p.t_end || self.state.stopped.is_some();
        // Lie: the interval's full kick, after its samples. Strang: the next interval's
        // opening half, which the last sync point does not have: a run ends on the state
        // its last sample read, which a run started from its bed opens with its own half
        // kick (`Simulation::from_bed`).
        match p.scheme {
            KickScheme::Lie => self.kick(dt),
            KickScheme::Strang if sample_due && last => {}
            KickScheme::Strang if sample_due || last => self.kick(0.5 * dt),
            KickScheme::Strang => self.kick(dt),
        }
        self.state.counters.kicks += 1;
        if last {
            self.state.finished = true;
            return Ok(());
        }
        self.update_sleep();
        self.rebuild();
        self.state.counters.rebuilds += 1;
        Ok(())
    }

    fn sample_due_at(&self, t_sync: f64) -> bool {
        let ts = self.params.sample_time(self.state.next_sample);
        self.params.at_sync(ts, t_sync) || ts < t_sync
    }

    fn take_samples_at_sync(&mut self, t_sync: f64) {
        while self.sample_due_at(t_sync)
            && self.params.sample_time(self.state.next_sample)
                <= self.params.t_end + 1e-9 * self.params.dt_drag
        {
            let fluid = fluid_now(&self.scratch.column, &self.state.fluid);
            self.state
                .observers
                .sample(t_sync, &self.state.grains, fluid);
            self.state.counters.samples += 1;
            self.state.next_sample += 1;
        }
    }

    /// Drag over `dt` on every awake grain the fluid acts on (all grains at a common time).
    fn kick(&mut self, dt: f64) {
        let p = self.params;
        if p.drag == Drag::None {
            return;
        }
        if self.scratch.column.is_some() {
            return self.kick_fed_back(dt);
        }
        let (mut kicked, mut impulse, mut work) = (0, 0.0, 0.0);
        // Each grain's impulse, only where an observer reads it (τ_g).
        let per_grain = &mut self.scratch.kick_impulse;
        per_grain.clear();
        let record = self.state.observers.hears_kicks();
        for g in &mut self.state.grains.grains {
            let mut dp = 0.0;
            if !g.asleep && p.fluid.acts_at(g.y) {
                let (u, vx0, e0) = (p.fluid.velocity(g.y), g.vx, kinetic(g.vx, g.vy));
                p.drag.kick(&mut g.vx, &mut g.vy, u, 2.0 * g.radius, dt);
                dp = g.vx - vx0;
                impulse += dp;
                work += kinetic(g.vx, g.vy) - e0;
                kicked += 1;
            } else if record && p.fluid.acts_at(g.y) {
                // A sleeper is not kicked, but the fluid still pushes it and its contacts
                // hold it: τ_g counts that held drag, the kick a grain at rest would get.
                let (mut vx, mut vy) = (0.0, 0.0);
                p.drag
                    .kick(&mut vx, &mut vy, p.fluid.velocity(g.y), 2.0 * g.radius, dt);
                dp = vx;
            }
            if record {
                per_grain.push(dp);
            }
        }
        if record {
            self.state
                .observers
                .kick(dt, &self.state.grains, &self.scratch.kick_impulse);
        }
        self.state.counters.grains_kicked += kicked;
        self.state.ledger.drag_x += impulse;
        self.state.energy.drag += work;
    }

    /// [`Self::kick`] with fluid feedback on. Each grain the fluid acts on meets the column's
    /// profile; its horizontal impulse, or a sleeper's held drag (the kick it would get at
    /// rest, which its contacts hold, counted whether or not an observer listens), goes to
    /// the column's cell of its centre height. After the kick the column's average folds the
    /// kick in and its profile follows, for the next kick.
    fn kick_fed_back(&mut self, dt: f64) {
        let p = self.params;
        let feedback = p.feedback.expect("a column exists only with feedback on");
        let (mut kicked, mut impulse, mut work) = (0, 0.0, 0.0);
        let Scratch {
            column,
            column_impulse,
            kick_impulse,
            ..
        } = &mut self.scratch;
        let column = column.as_mut().expect("feedback is on");
        let mut held = 0.0;
        column_impulse.clear();
        column_impulse.resize(column.cells(), 0.0);
        kick_impulse.clear();
        let record = self.state.observers.hears_kicks();
        for g in &mut self.state.grains.grains {
            let mut dp = 0.0;
            if p.fluid.acts_at(g.y) {
                let u = column.velocity(g.y);
                if !g.asleep {
                    let (vx0, e0) = (g.vx, kinetic(g.vx, g.vy));
                    p.drag.kick(&mut g.vx, &mut g.vy, u, 2.0 * g.radius, dt);
                    dp = g.vx - vx0;
                    impulse += dp;
                    work += kinetic(g.vx, g.vy) - e0;
                    kicked += 1;
                } else {
                    let (mut vx, mut vy) = (0.0, 0.0);
                    p.drag.kick(&mut vx, &mut vy, u, 2.0 * g.radius, dt);
                    dp = vx;
                    held += dp;
                }
                column_impulse[column.cell_of(g.y)] += dp;
            }
            if record {
                kick_impulse.push(dp);
            }
        }
        if record {
            self.state
                .observers
                .kick(dt, &self.state.grains, kick_impulse);
        }
        let stress = self
            .state
            .fluid
            .as_mut()
            .expect("feedback on: the state holds it");
        stress.fold_kick(column_impulse, held, dt, p.width, &feedback);
        column.update(stress);
        self.state.counters.grains_kicked += kicked;
        self.state.ledger.drag_x += impulse;
        self.state.energy.drag += work;
    }

    /// Cells from positions, counters reset, every grain predicted afresh.
    fn rebuild(&mut self) {
        self.scratch.cells.rebuild(&self.state.grains);
        self.scratch.sched.count.fill(0);
        self.scratch.sched.t_next_sync = self.params.sync_time(self.state.syncs + 1);
        for i in 0..self.state.grains.len() {
            self.scratch.sched.queue.set_deferred(i, Event::NONE);
        }
        for i in 0..self.state.grains.len() {
            if self.state.grains.grains[i].asleep {
                self.scratch.sched.other[i] = Event::NONE;
                continue;
            }
            let other = self.predict_value(i);
            self.scratch.sched.other[i] = other;
            let e = earlier(other, self.crossing_event(i));
            self.scratch.sched.queue.set_deferred(i, e);
        }
        self.scratch.sched.queue.rebuild_tree();
    }

    fn check_state(&self) -> Result<(), SimError> {
        let p = &self.params;
        for (i, g) in self.state.grains.grains.iter().enumerate() {
            let finite = g.x.is_finite() && g.y.is_finite() && g.vx.is_finite() && g.vy.is_finite();
            let tol = 1e-9 * g.radius;
            if !finite || g.y < g.radius - tol || g.y > p.height - g.radius + tol {
                return Err(SimError::Numerical {
                    t: self.state.t_now,
                    what: format!("grain {i} left the box or is not finite: {g:?}"),
                });
            }
        }
        Ok(())
    }
}

/// The number of cells of a scenario's fluid column with feedback on; `None` with it off.
fn column_cells(s: &Scenario) -> Option<usize> {
    FeedbackParams::from_scenario(s).map(|f| f.cells(s.fluid.y0, s.domain.height))
}

/// What a sample shows the fluid observer: the column and its stress, with feedback on.
fn fluid_now<'a>(
    column: &'a Option<FluidColumn>,
    stress: &'a Option<ColumnStress>,
) -> Option<FluidNow<'a>> {
    Some(FluidNow {
        column: column.as_ref()?,
        stress: stress.as_ref()?,
    })
}
