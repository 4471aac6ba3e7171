//! Events per grain, the event handler the sleeping diagnostics (`awake`, `churn`) share:
//! a two-grain contact counts for both grains, a wall contact for its grain, bookkeeping
//! (cell crossings, stale entries) for none.

use sediment_core::{Contact, EventHandler, Simulation};
use std::ops::ControlFlow;

/// Contacts per grain since the counts were last cleared.
pub struct PerGrain(pub Vec<u64>);

impl PerGrain {
    /// Zero counts for `n` grains.
    pub fn new(n: usize) -> Self {
        PerGrain(vec![0; n])
    }

    /// Sets every count back to zero.
    pub fn clear(&mut self) {
        self.0.iter_mut().for_each(|k| *k = 0);
    }
}

impl EventHandler for PerGrain {
    fn before_event(&mut self, _: &Simulation, _: f64, e: Option<Contact>) -> ControlFlow<()> {
        if let Some(c) = e {
            self.0[c.first()] += 1;
            if let Some(j) = c.second() {
                self.0[j] += 1;
            }
        }
        ControlFlow::Continue(())
    }
}

/// Counter difference per simulated t0.
pub fn per_t0(now: u64, before: u64, dt: f64) -> f64 {
    (now - before) as f64 / dt
}
