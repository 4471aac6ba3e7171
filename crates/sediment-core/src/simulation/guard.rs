//! The trap guard: no job may hang. A loop whose event rate stays far above what its N and
//! t_c allow is stopped with a typed error naming the grains involved and their state.
//!
//! Part of [`super`]. The event loop counts the events of the current drag interval; every
//! [`WINDOW`] events it compares the simulated time they took with the least time a
//! legitimate bed needs for them, [`RATE_FACTOR`] · N / min(t_c, Δt_d) events per t0. A bed
//! under the TC model makes about one velocity change per t_c per contact; the densest
//! legitimate case measured, the monodisperse crystal of the stress suite, rattles at about
//! 100 changes per t_c per grain (BENCHMARKS.md, "Stress suite"), so the bound stands 100×
//! above it. A Zeno trap (a grain bounced between two immovable surfaces with no gap, ever
//! faster) passes any bound within a few windows, i.e. within seconds. Everything here reads
//! event counts and simulated time only, never the wall clock, so whether and where a run
//! trips is part of its deterministic result. After a trip the loop runs [`DIAGNOSIS`] more
//! events to see what repeats; the run is over anyway.

use super::Simulation;
use crate::physics::event_queue::EventKind;
use crate::physics::flight::stream;
use crate::physics::grain::GrainId;
use std::collections::BTreeMap;
use std::fmt;

/// Events between two looks at the rate (a few tenths of a CPU second).
pub(super) const WINDOW: u32 = 1 << 21;

/// Velocity changes per grain per min(t_c, Δt_d) above which a loop counts as trapped:
/// 100× the monodisperse crystal's legitimate rattle.
pub(super) const RATE_FACTOR: f64 = 1e4;

/// Events executed after a trip to find what repeats.
const DIAGNOSIS: usize = 4096;

/// How many grains and event kinds a trap report names.
const NAMED: usize = 4;

/// A grain named in a trap report, at the instant of the trip.
#[derive(Debug, Clone, PartialEq)]
pub struct TrappedGrain {
    /// Grain id (index).
    pub id: GrainId,
    /// Velocity changes since the last sync point.
    pub changes: u64,
    /// Position (l0) and velocity (l0/t0) at the trip.
    pub x: f64,
    /// Height of the centre (l0).
    pub y: f64,
    /// Horizontal velocity (l0/t0).
    pub vx: f64,
    /// Vertical velocity (l0/t0).
    pub vy: f64,
    /// Asleep at the trip.
    pub asleep: bool,
}

/// What a trapped loop was doing: the engine's diagnostic of [`super::SimError::Trapped`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrapReport {
    /// Simulated time of the trip (t0).
    pub t: f64,
    /// Events in the window that tripped.
    pub events: u64,
    /// Simulated time those events took (t0).
    pub span: f64,
    /// The bound they broke (events per t0).
    pub bound: f64,
    /// The grains with the most velocity changes since the last sync point, most first.
    pub grains: Vec<TrappedGrain>,
    /// The events that repeated most after the trip, as (kind, count out of the diagnosis).
    pub looping: Vec<(String, u64)>,
}

impl fmt::Display for TrapReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "trapped at t = {}: {} events in {:.3e} t0 ({:.3e} per t0, bound {:.3e}); grains",
            self.t,
            self.events,
            self.span,
            self.events as f64 / self.span.max(f64::MIN_POSITIVE),
            self.bound
        )?;
        for g in &self.grains {
            write!(
                f,
                " #{} ({} changes, x = {:.6}, y = {:.6}, v = ({:.3e}, {:.3e}){})",
                g.id,
                g.changes,
                g.x,
                g.y,
                g.vx,
                g.vy,
                if g.asleep { ", asleep" } else { "" }
            )?;
        }
        write!(f, "; repeating:")?;
        for (kind, n) in &self.looping {
            write!(f, " {kind} ×{n}")?;
        }
        Ok(())
    }
}

impl Simulation {
    /// The least simulated time (t0) a legitimate bed needs for `events` events.
    pub(super) fn guard_span(&self, events: u32) -> f64 {
        let p = &self.params;
        let per_t0 = RATE_FACTOR * self.state.grains.len() as f64 / p.contacts.t_c.min(p.dt_drag);
        events as f64 / per_t0
    }

    /// The diagnostic of a trip whose window began at `t_window` (all of it before
    /// `t_sync`): the busiest grains, then what repeats over the next events.
    pub(super) fn trap_report(&mut self, t_window: f64, t_sync: f64) -> TrapReport {
        let now = self.state.t_now;
        let p = self.params;
        let mut busiest: Vec<GrainId> = (0..self.state.grains.len()).collect();
        busiest.sort_by_key(|&i| std::cmp::Reverse(self.scratch.sched.count[i]));
        let grains = busiest
            .into_iter()
            .take(NAMED)
            .map(|i| {
                let mut g = self.state.grains.grains[i];
                stream(&mut g, now, p.gravity);
                TrappedGrain {
                    id: i,
                    changes: self.scratch.sched.count[i] as u64,
                    x: g.x,
                    y: g.y,
                    vx: g.vx,
                    vy: g.vy,
                    asleep: g.asleep,
                }
            })
            .collect();
        let mut seen: BTreeMap<String, u64> = BTreeMap::new();
        for _ in 0..DIAGNOSIS {
            let (i, ev) = self.scratch.sched.queue.peek();
            if ev.t >= t_sync {
                break;
            }
            let kind = match ev.kind {
                EventKind::Pair {
                    partner,
                    partner_count,
                } if self.scratch.sched.count[partner as usize] == partner_count => {
                    let j = partner as usize;
                    let what = if self.state.grains.grains[j].asleep {
                        "grain-sleeper"
                    } else {
                        "pair"
                    };
                    format!("{what} #{i}-#{j}")
                }
                EventKind::Pair { .. } => format!("stale #{i}"),
                EventKind::Plate => format!("plate #{i}"),
                EventKind::TopWall => format!("surface #{i}"),
                EventKind::Crossing(_) => format!("crossing #{i}"),
                EventKind::None => break,
            };
            *seen.entry(kind).or_default() += 1;
            self.state.t_now = ev.t;
            self.execute(i, ev);
        }
        let mut looping: Vec<(String, u64)> = seen.into_iter().collect();
        looping.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
        looping.truncate(NAMED);
        TrapReport {
            t: now,
            events: WINDOW as u64,
            span: now - t_window,
            bound: WINDOW as f64 / self.guard_span(WINDOW),
            grains,
            looping,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::SimError;
    use super::*;
    use crate::scenario::Scenario;
    use crate::scenario::{ExplicitGrain, InitialState};

    /// Two grains stacked on the plate in still fluid at t_c = 1e-8, settled asleep, the
    /// lower one woken beneath its sleeping load: the trap of `tests/sleep.rs`, here with the
    /// rule that prevents it (`pinned_wake`) on or off.
    fn pinned_pair(pinned_wake: bool) -> Simulation {
        let mut s = Scenario::default();
        s.domain.width = 8.0;
        s.domain.height = 8.0;
        s.fluid.u_star = 0.0;
        crate::harness::stress::sleep_on(&mut s);
        s.collision.t_c = 1e-8;
        // Long enough for the stillness window (0.1 t0) to pass and both to sleep.
        s.run.t_end = 1.0;
        let at = |y: f64| ExplicitGrain {
            x: 2.0,
            y,
            vx: 0.0,
            vy: 0.0,
            d: 0.5,
        };
        s.grains.init = InitialState::Explicit {
            grains: vec![at(0.25), at(0.75)],
        };
        let mut settle = Simulation::new(&s).unwrap();
        while settle.grains().grains.iter().any(|g| !g.asleep) {
            assert!(settle.time() < 0.9, "the pair never fell asleep");
            settle.step().unwrap();
        }
        let mut cp = settle.checkpoint();
        cp.state.grains.grains[0].asleep = false;
        let mut sim = Simulation::restore(cp).unwrap();
        sim.params.pinned_wake = pinned_wake;
        sim
    }

    #[test]
    fn a_trapped_grain_fails_the_step_with_its_id_state_and_loop() {
        let mut sim = pinned_pair(false);
        let t0 = sim.time();
        let err = loop {
            match sim.step() {
                Ok(()) => assert!(sim.time() < t0 + 0.05, "ran through: no trap built"),
                Err(e) => break e,
            }
        };
        let SimError::Trapped(report) = &err else {
            panic!("not a trap: {err}")
        };
        assert!(
            report.events as f64 > report.bound * report.span,
            "{report}"
        );
        assert_eq!(
            report.grains[0].id, 0,
            "the woken grain is the busiest: {report}"
        );
        assert!(
            !report.grains[0].asleep && report.grains[1].asleep,
            "{report}"
        );
        let kinds: Vec<&str> = report.looping.iter().map(|(k, _)| k.as_str()).collect();
        assert!(kinds.contains(&"plate #0"), "{report}");
        assert!(kinds.contains(&"grain-sleeper #0-#1"), "{report}");
        let text = err.to_string();
        assert!(!text.contains('\n') && text.contains("#0 (") && text.contains("plate #0"));
        eprintln!("{text}");
    }

    #[test]
    fn with_the_pinned_wake_rule_the_same_pair_runs_untrapped() {
        let mut sim = pinned_pair(true);
        let t0 = sim.time();
        while sim.time() < t0 + 0.05 {
            sim.step().unwrap();
        }
    }
}
