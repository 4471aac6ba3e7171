//! Scenario builders shared by the engine's integration tests.
#![allow(dead_code)]

use sediment_core::scenario::InitialState;
use sediment_core::Scenario;

/// An elastic gas of `n` equal unit disks at packing fraction `phi` (see
/// [`sediment_core::perf::elastic_gas_scenario`]), with the flux and energy series on.
pub fn elastic_gas(n: u32, phi: f64, dt: f64, t_end: f64) -> Scenario {
    let mut s = sediment_core::perf::elastic_gas_scenario(n, phi, dt);
    s.run.t_end = t_end;
    s.observe.flux = true;
    s.observe.energy = true;
    s
}

/// One grain of diameter 0.5 alone in the box, at rest at mid-height.
pub fn lone_grain() -> Scenario {
    let mut s = Scenario::default();
    s.domain.width = 8.0;
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n: 1, speed: 0.0 };
    s.observe.pdf = None;
    s.observe.profiles = None;
    s
}

/// A small bed (L = 8, three layers) that runs in a fraction of a second: the stress
/// scenes' base, [`sediment_core::stress::small_bed`].
pub fn small_bed(t_end: f64) -> Scenario {
    sediment_core::stress::small_bed(t_end)
}

/// A 4 × 4 box holding `layers` layers dropped at velocity components up to ±`speed`
/// (otherwise as [`small_bed`]).
pub fn tiny_bed(layers: u32, speed: f64, t_end: f64) -> Scenario {
    let mut s = small_bed(t_end);
    s.domain.width = 4.0;
    s.domain.height = 4.0;
    s.grains.init = InitialState::Bed { layers, speed };
    s
}

/// `sim`'s checkpoint written as JSON text and read back: what a resumed job sees.
pub fn checkpoint_through_json(
    sim: &sediment_core::Simulation,
) -> (String, sediment_core::Checkpoint) {
    let text = serde_json::to_string(&sim.checkpoint()).unwrap();
    let cp = serde_json::from_str(&text).unwrap();
    (text, cp)
}

/// `s` run for `stop_after` steps, checkpointed through JSON (the restored checkpoint
/// re-serialising to the same bytes), restored and run to its end: what a job resumed
/// after an interruption finishes as.
pub fn resumed_after(s: &sediment_core::Scenario, stop_after: usize) -> sediment_core::Simulation {
    let mut sim = sediment_core::Simulation::new(s).unwrap();
    for _ in 0..stop_after {
        sim.step().unwrap();
    }
    let (text, cp) = checkpoint_through_json(&sim);
    drop(sim);
    assert_eq!(serde_json::to_string(&cp).unwrap(), text);
    let mut resumed = sediment_core::Simulation::restore(cp).unwrap();
    resumed.run_to_end().unwrap();
    resumed
}
