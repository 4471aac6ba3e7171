//! The engine's next event equals the one found by checking every pair and wall.

mod common;
use sediment_core::{Contact, EventHandler, Simulation};
use std::ops::ControlFlow;

/// Before each event, the engine's next event equals the brute-force one. The engine
/// promises this up to the next sync point only (it predicts nothing beyond it, since the
/// rebuild there predicts everything afresh), so before each sync point the brute-force
/// next event must lie at or after it.
struct AgainstBruteForce {
    checked: usize,
}

impl EventHandler for AgainstBruteForce {
    fn before_event(
        &mut self,
        sim: &Simulation,
        t: f64,
        event: Option<Contact>,
    ) -> ControlFlow<()> {
        let Some(event) = event else {
            return ControlFlow::Continue(());
        };
        let brute = sim.brute_force_next_event().expect("an event");
        let checked = self.checked;
        let tol = 1e-9 * (1.0 + t.abs());
        assert!(
            (t - brute.0).abs() <= tol,
            "event {checked}: engine {:?} vs brute force {brute:?}",
            (t, event)
        );
        // Exact ties may be reported in a different order; times must agree regardless.
        if (t - brute.0).abs() != 0.0 {
            assert_eq!(
                event.unordered(),
                brute.1.unordered(),
                "event {checked} at t = {t}"
            );
        }
        self.checked += 1;
        ControlFlow::Continue(())
    }

    fn before_sync(&mut self, sim: &Simulation, t_sync: f64) {
        if let Some(brute) = sim.brute_force_next_event() {
            assert!(
                brute.0 >= t_sync - 1e-9 * (1.0 + t_sync),
                "the engine missed {brute:?} before the sync point at {t_sync}"
            );
        }
    }
}

fn check_against_brute_force(mut s: sediment_core::Scenario, events: usize) {
    s.run.t_end = sediment_core::scenario::MAX_T_END;
    let mut sim = Simulation::new(&s).unwrap();
    let mut check = AgainstBruteForce { checked: 0 };
    while check.checked < events {
        assert!(sim.step_with(&mut check).unwrap());
    }
    assert!(sim.counters().rebuilds > 0, "the check crossed sync points");
}

#[test]
fn next_event_matches_brute_force_in_a_small_gas_without_gravity() {
    for seed in 1..4 {
        let mut s = common::elastic_gas(40, 0.3, 1.0, sediment_core::scenario::MAX_T_END);
        s.run.seed = seed;
        check_against_brute_force(s, 3000);
    }
}

#[test]
fn next_event_matches_brute_force_in_an_inelastic_bed_under_gravity() {
    for seed in 1..4 {
        let mut s = common::tiny_bed(3, 1.0, sediment_core::scenario::MAX_T_END);
        s.run.seed = seed;
        check_against_brute_force(s, 3000);
    }
}
