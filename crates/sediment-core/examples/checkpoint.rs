//! Checkpoint a run half-way, serialise the checkpoint to JSON, restore it and finish:
//! the resumed run is bit-identical to one that never stopped (how `sweep` resumes jobs).
//!
//! ```text
//! cargo run --release -p sediment-core --example checkpoint -- [T_END]
//! ```
//! (default 4 t0 of the standard scene at log u* = 10: under a second.)

use sediment_core::{Checkpoint, Numerics, Simulation};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut s = Numerics::Production.scenario();
    s.run.t_end = std::env::args().nth(1).map_or(Ok(4.0), |a| a.parse())?;

    // The whole run in one go.
    let mut straight = Simulation::new(&s)?;
    straight.run_to_end()?;
    let straight = straight.finish();

    // The same run, stopped half-way at a sync point (between calls to `step`, every
    // grain's clock is the simulation's time, so a checkpoint can be taken).
    let mut first = Simulation::new(&s)?;
    while first.time() < 0.5 * s.run.t_end {
        first.step()?;
    }
    let json = serde_json::to_string(&first.checkpoint())?;
    println!(
        "checkpoint at t = {:.2}: {} kB of JSON",
        first.time(),
        json.len() / 1000
    );
    drop(first); // as if the process had been killed

    let restored: Checkpoint = serde_json::from_str(&json)?;
    let mut resumed = Simulation::restore(restored)?;
    resumed.run_to_end()?;
    let resumed = resumed.finish();

    // Compared as JSON, the form a job file keeps: `==` on the structs would call two NaN
    // readings (an observable with nothing to measure) different.
    let (a, b) = (
        serde_json::to_string(&straight)?,
        serde_json::to_string(&resumed)?,
    );
    let q = &resumed
        .flux
        .as_ref()
        .expect("observe.flux is on by default")
        .q;
    println!(
        "resumed to t = {}: {} samples of q(t), {} events; identical to the straight run: {}",
        resumed.t_end,
        q.len(),
        resumed.counters.events(),
        a == b
    );
    assert_eq!(a, b, "a resumed run is bit-identical");
    Ok(())
}
