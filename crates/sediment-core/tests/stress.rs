//! Stress scenes (`sediment_core::stress`): extreme parameters, with overlaps, momentum and
//! energy balances and the event rate checked at every sync point.
//!
//! Short forms run in `cargo test`; `cargo test --release -p sediment-core --test stress --
//! --ignored --nocapture` runs the long forms and prints each scene's report, as does
//! `sweep bench stress --long`.

use sediment_core::stress::{self, StressReport};

fn check(name: &str, long: bool) -> StressReport {
    let scene = stress::scene_named(name, long).unwrap_or_else(|| panic!("no scene {name}"));
    let report = stress::run(&scene).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{report:?}");
    assert!(report.events > 0, "{name}: nothing happened");
    report
}

#[test]
fn every_scene_has_a_short_and_a_long_form() {
    let short: Vec<_> = stress::scenes(false).iter().map(|s| s.name).collect();
    let long: Vec<_> = stress::scenes(true).iter().map(|s| s.name).collect();
    assert!(short.iter().all(|n| long.contains(n)));
    for (s, l) in stress::scenes(false)
        .iter()
        .zip(stress::scenes(true).iter())
    {
        assert!(l.scenario.run.t_end >= s.scenario.run.t_end, "{}", s.name);
    }
}

#[test]
fn fully_and_nearly_plastic_collisions_with_tiny_tc_stay_exact() {
    check("plastic r=0, t_c=1e-8", false);
    check("nearly plastic r=0.05, t_c=1e-8", false);
}

#[test]
fn thick_bed_of_thirty_layers_holds_together() {
    check("thick bed, 30 layers", false);
}

#[test]
fn thick_bed_asleep_under_a_saltating_layer_holds_together_through_its_wakes() {
    let name = "30 layers asleep, r=0";
    let r = check(name, false);
    assert!(r.energy_ledger.bed != 0.0, "sleepers took part: {r:?}");
    // The scene sends grains to sleep and wakes them (with the load above them) in its
    // short form, so the checks above covered those paths.
    let scene = stress::scene_named(name, false).unwrap();
    let mut sim = sediment_core::Simulation::new(&scene.scenario).unwrap();
    sim.run_to_end().unwrap();
    let c = sim.counters();
    assert!(c.falls_asleep > 0 && c.wakes > 0, "{c:?}");
}

#[test]
fn far_into_the_top_wall_regime_grains_stay_in_the_box() {
    check("log u*=60 (top wall)", false);
    check("parabolic u*=6 (top wall)", false);
}

#[test]
fn drag_with_enormous_slip_is_stable() {
    check("quadratic drag, gamma dt >> 1", false);
    check("linear drag, gamma dt = 5e4", false);
}

#[test]
fn grains_starting_in_contact_with_exactly_tied_events() {
    check("touching row, exact ties", false);
}

#[test]
fn monodisperse_crystal_under_drag() {
    check("monodisperse crystal", false);
}

#[test]
fn energy_ledger_accounts_for_the_losses_of_an_inelastic_bed() {
    let r = check("thick bed, 30 layers", false);
    let e = r.energy_ledger;
    assert!(
        e.collisions < 0.0 && e.drag != 0.0 && e.plate >= 0.0,
        "{e:?}"
    );
}

#[test]
#[ignore]
fn stress_long_forms() {
    for scene in stress::scenes(true) {
        let report = stress::run(&scene).unwrap_or_else(|e| panic!("{e}"));
        eprintln!("{report:?}");
        if scene.name.starts_with("standard scene") {
            assert!(report.events >= 100_000_000, "{} events", report.events);
        }
    }
}

/// Every short scene with sleeping on as the stress suite runs it ([`stress::sleep_on`]):
/// grains sleep only amid stillness and leave sleepers at no less than the 0.01 l0/t0 bounce
/// floor, far above g·t_c in most scenes.
#[test]
fn every_short_scene_holds_with_sleeping_on() {
    let mut slept = 0;
    for mut scene in stress::scenes(false) {
        stress::sleep_on(&mut scene.scenario);
        let report = stress::run(&scene).unwrap_or_else(|e| panic!("{e}"));
        assert!(report.events > 0, "{}: nothing happened", scene.name);
        slept += (report.energy_ledger.bed != 0.0) as usize;
    }
    assert!(slept >= 2, "sleepers took part in {slept} scenes");
}
