//! Watch every event of a run with an `EventHandler`: count the contacts by kind, and the
//! contacts per grain, then check the counts against the engine's own counters.
//!
//! ```text
//! cargo run --release -p sediment-core --example event_handler -- [U_STAR] [T_END]
//! ```
//! (defaults 2 and 3 t0: a creeping bed under the production numerics, whose resting grains
//! fall asleep, so flying grains meet sleepers too.)

use sediment_core::{Contact, EventHandler, Numerics, Simulation};
use std::ops::ControlFlow;

/// Contacts by kind, and per grain (a two-grain contact counts for both).
#[derive(Default)]
struct Tally {
    pairs: u64,
    sleepers: u64,
    plate: u64,
    top_wall: u64,
    bookkeeping: u64,
    per_grain: Vec<u64>,
}

impl EventHandler for Tally {
    // Shown each event before it is executed; `sim` is the state just before it.
    fn before_event(&mut self, _sim: &Simulation, _t: f64, e: Option<Contact>) -> ControlFlow<()> {
        match e {
            Some(Contact::Pair(..)) => self.pairs += 1,
            Some(Contact::Sleeper(..)) => self.sleepers += 1,
            Some(Contact::Plate(_)) => self.plate += 1,
            Some(Contact::TopWall(_)) => self.top_wall += 1,
            None => self.bookkeeping += 1, // a cell crossing or a stale queue entry
        }
        if let Some(c) = e {
            self.per_grain[c.first()] += 1;
            if let Some(j) = c.second() {
                self.per_grain[j] += 1;
            }
        }
        ControlFlow::Continue(()) // `Break` would stop the loop before this event
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let mut s = Numerics::Production.scenario();
    s.fluid.u_star = args.next().map_or(Ok(2.0), |a| a.parse())?;
    s.run.t_end = args.next().map_or(Ok(3.0), |a| a.parse())?;

    let mut sim = Simulation::new(&s)?;
    let mut tally = Tally {
        per_grain: vec![0; sim.n_grains()],
        ..Tally::default()
    };
    while !sim.is_finished() {
        sim.step_with(&mut tally)?; // one drag interval, every event shown to `tally`
    }
    let c = *sim.counters();
    println!(
        "log u* = {}, {} t0: {} pair collisions, {} sleeper contacts, {} plate, {} top wall, {} bookkeeping",
        s.fluid.u_star, s.run.t_end, tally.pairs, tally.sleepers, tally.plate, tally.top_wall, tally.bookkeeping
    );
    // A hard hit wakes the sleeper and counts as a pair collision, a soft one as a bounce.
    assert_eq!(
        tally.pairs + tally.sleepers,
        c.pair_collisions + c.sleeper_bounces
    );
    assert_eq!(
        (tally.plate, tally.top_wall),
        (c.plate_contacts, c.surface_contacts)
    );
    let shown = tally.pairs + tally.sleepers + tally.plate + tally.top_wall + tally.bookkeeping;
    assert_eq!(shown, c.events(), "every event is shown once");
    let busiest = (0..sim.n_grains())
        .max_by_key(|&i| tally.per_grain[i])
        .unwrap_or(0);
    let g = &sim.grains().grains[busiest];
    println!(
        "busiest grain {busiest}: {} contacts, now at y = {:.3}, {}; {} of {} grains asleep",
        tally.per_grain[busiest],
        g.y,
        if g.asleep { "asleep" } else { "awake" },
        sim.grains().grains.iter().filter(|g| g.asleep).count(),
        sim.n_grains()
    );
    Ok(())
}
