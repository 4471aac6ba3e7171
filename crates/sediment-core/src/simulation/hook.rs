//! The event loop seen from outside: a hook shown every event before it is executed.
//!
//! Part of [`super`]. Tests and benchmarks reach into the loop through
//! [`Simulation::step_with`] and an [`EventHandler`] (as rapier's physics pipeline takes
//! one); `()` is the handler that shows nothing, which [`Simulation::step`] passes, and the
//! loop then compiles to what it was without the hook. A handler reads the simulation, never
//! changes it.

use super::Simulation;
use crate::physics::event::Contact;
use crate::physics::event_queue::{Event, EventKind};
use crate::physics::grain::GrainId;
use std::ops::ControlFlow;

/// Shown every event of [`Simulation::step_with`] before it is executed. Both methods do
/// nothing by default.
pub trait EventHandler {
    /// Whether the loop calls [`Self::before_event`] at all: `()` says no, so the loop
    /// does not even classify its events.
    const SEES_EVENTS: bool = true;

    /// The loop is about to execute the event due at `t`: a contact, or `None` for
    /// bookkeeping (a cell crossing, a stale queue entry). `sim` is the state just before
    /// it (the grains on their own clocks, [`Simulation::time`] the previous event's
    /// instant). `Break` stops the loop before the event.
    #[inline]
    fn before_event(
        &mut self,
        sim: &Simulation,
        t: f64,
        event: Option<Contact>,
    ) -> ControlFlow<()> {
        let _ = (sim, t, event);
        ControlFlow::Continue(())
    }

    /// Every event before the sync point at `t_sync` has been executed; the sync (streaming,
    /// kick, rebuild) comes next.
    #[inline]
    fn before_sync(&mut self, sim: &Simulation, t_sync: f64) {
        let _ = (sim, t_sync);
    }
}

/// Shows nothing.
impl EventHandler for () {
    const SEES_EVENTS: bool = false;
}

/// Lets the loop execute this many more events (of any kind), then stops it: how a
/// benchmark times a fixed amount of work, or a test bounds a run that might be trapped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EventBudget(pub u64);

impl EventHandler for EventBudget {
    #[inline]
    fn before_event(&mut self, _: &Simulation, _: f64, _: Option<Contact>) -> ControlFlow<()> {
        if self.0 == 0 {
            return ControlFlow::Break(());
        }
        self.0 -= 1;
        ControlFlow::Continue(())
    }
}

impl Simulation {
    /// The contact the queue entry `ev` of grain `i` stands for: `None` for a crossing or
    /// a stale pair entry.
    #[inline]
    pub(super) fn contact_of(&self, i: GrainId, ev: Event) -> Option<Contact> {
        match ev.kind {
            EventKind::Pair {
                partner,
                partner_count,
            } if self.scratch.sched.count[partner as usize] == partner_count => {
                let j = partner as usize;
                let g = &self.state.grains.grains;
                Some(Contact::between(i, j, g[i].asleep, g[j].asleep))
            }
            EventKind::Plate => Some(Contact::Plate(i)),
            EventKind::TopWall => Some(Contact::TopWall(i)),
            EventKind::Pair { .. } | EventKind::Crossing(_) | EventKind::None => None,
        }
    }
}
