//! The TC model keeps inelastic grains resting under gravity from collapsing.

mod common;
use sediment_core::scenario::DragLawChoice;
use sediment_core::Simulation;

#[test]
fn dropped_inelastic_grains_settle_without_stalling_and_tc_collisions_are_counted() {
    let mut s = common::tiny_bed(2, 2.0, 0.3);
    s.collision.restitution = 0.4;
    s.collision.t_c = 1e-6;
    s.drag.law = DragLawChoice::None;
    let mut sim = Simulation::new(&s).unwrap();
    let mut steps = 0u64;
    while !sim.is_finished() {
        sim.step().unwrap();
        steps += 1;
    }
    let c = sim.counters();
    assert!(
        (sim.time() - 0.3).abs() < 1e-12,
        "simulated time advanced to the end"
    );
    assert!(c.tc_elastic > 0, "TC made some collisions elastic: {c:?}");
    assert!(c.tc_elastic < c.pair_collisions);
    // Without TC the event count would diverge; with it the rate is bounded by ~1/t_c per
    // contact: N grains × 3 contacts × t / t_c.
    let bound = sim.n_grains() as f64 * 3.0 * 0.3 / 1e-6;
    assert!(
        (c.events() as f64) < bound,
        "{} events > {bound}",
        c.events()
    );
    assert_eq!(steps, 30);
    assert!(sim.max_overlap() < 1e-9);
}
