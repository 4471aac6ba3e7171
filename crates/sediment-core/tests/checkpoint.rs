//! Checkpoints restore bit-identically; seeds determine the run.

mod common;
use sediment_core::{Checkpoint, Simulation};

fn output_json(sim: Simulation) -> String {
    serde_json::to_string(&sim.finish()).unwrap()
}

#[test]
fn checkpoint_and_restore_continue_bit_identically() {
    let s = common::small_bed(2.0);
    let mut uninterrupted = Simulation::new(&s).unwrap();
    uninterrupted.run_to_end().unwrap();
    let reference = output_json(uninterrupted);

    for stop_after in [1usize, 37, 150] {
        // Re-serialising the restored checkpoint gives the same bytes (checked inside).
        let resumed = common::resumed_after(&s, stop_after);
        assert_eq!(
            output_json(resumed),
            reference,
            "stopped after {stop_after} steps"
        );
    }
}

#[test]
fn same_seed_gives_identical_observables_and_different_seeds_differ() {
    let s = common::small_bed(1.0);
    let run = |seed: u64| {
        let mut s = s.clone();
        s.run.seed = seed;
        let mut sim = Simulation::new(&s).unwrap();
        sim.run_to_end().unwrap();
        output_json(sim)
    };
    assert_eq!(run(5), run(5));
    assert_ne!(run(5), run(6));
}

#[test]
fn checkpoint_with_a_wrong_format_is_rejected() {
    let s = common::small_bed(1.0);
    let sim = Simulation::new(&s).unwrap();
    let mut v = serde_json::to_value(sim.checkpoint()).unwrap();
    v["format"] = serde_json::json!(99);
    let cp: Checkpoint = serde_json::from_value(v).unwrap();
    assert!(Simulation::restore(cp).is_err());
}
