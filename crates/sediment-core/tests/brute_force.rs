//! The engine's next event equals the one found by checking every pair and wall.

mod common;
use sediment_core::Simulation;

fn check_against_brute_force(mut s: sediment_core::Scenario, events: usize) {
    s.run.t_end = 1e9;
    let mut sim = Simulation::new(&s).unwrap();
    let mut checked = 0;
    while checked < events {
        let engine = sim.next_physical_event().expect("an event");
        let brute = sim.brute_force_next_event().expect("an event");
        let tol = 1e-9 * (1.0 + engine.0.abs());
        assert!(
            (engine.0 - brute.0).abs() <= tol,
            "event {checked}: engine {engine:?} vs brute force {brute:?}"
        );
        // Exact ties may be reported in a different order; times must agree regardless.
        if (engine.0 - brute.0).abs() == 0.0 || engine.1 == brute.1 {
            checked += 1;
        } else {
            assert_eq!(engine.1, brute.1, "event {checked} at t = {}", engine.0);
        }
        sim.execute_next_event();
    }
}

#[test]
fn next_event_matches_brute_force_in_a_small_gas_without_gravity() {
    for seed in 1..4 {
        let mut s = common::elastic_gas(40, 0.3, 1.0, 1e9);
        s.run.seed = seed;
        check_against_brute_force(s, 3000);
    }
}

#[test]
fn next_event_matches_brute_force_in_an_inelastic_bed_under_gravity() {
    for seed in 1..4 {
        let mut s = common::tiny_bed(3, 1.0, 1e9);
        s.run.seed = seed;
        check_against_brute_force(s, 3000);
    }
}
