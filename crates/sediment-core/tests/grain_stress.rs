//! The grain-borne shear stress profile τ_g(y) on a real run: at the plate it is the whole
//! drag the engine applied per unit width, which the momentum ledger counts independently.

mod common;

use sediment_core::Simulation;

#[test]
fn tau_g_at_the_plate_is_the_whole_drag_per_unit_width() {
    let mut s = common::small_bed(4.0);
    s.fluid.u_star = 8.0;
    // No steady part (the MSER batch is longer than the run): the average is the whole run.
    s.steady.mser_batch = 10_000;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end().unwrap();
    let drag_x = sim.momentum_ledger().drag_x;
    let out = sim.finish();
    assert!(out.steady.is_none());
    let g = out.grain_stress.expect("on with the profiles");
    assert!((g.duration - s.run.t_end).abs() < 1e-9, "{}", g.duration);
    let total = g.tau[0] * s.domain.width * g.duration;
    assert!(
        (total - drag_x).abs() <= 1e-12 * drag_x.abs(),
        "{total} vs ledger {drag_x}"
    );
    // Not vacuous: the fluid drives the bed forward, and the top bin carries less.
    assert!(drag_x > 0.0);
    assert!(g.tau[g.tau.len() - 1].abs() < g.tau[0]);
    assert_eq!(g.y_edges.len(), g.tau.len() + 1);
}

#[test]
fn tau_g_is_absent_without_the_height_profiles_and_changes_no_physics() {
    let mut s = common::small_bed(2.0);
    s.fluid.u_star = 8.0;
    let with = {
        let mut sim = Simulation::new(&s).unwrap();
        sim.run_to_end().unwrap();
        sim.finish()
    };
    s.observe.profiles = None;
    let without = {
        let mut sim = Simulation::new(&s).unwrap();
        sim.run_to_end().unwrap();
        sim.finish()
    };
    assert!(with.grain_stress.is_some() && without.grain_stress.is_none());
    assert_eq!(with.flux, without.flux, "observing changes nothing");
}

#[test]
fn a_resting_bed_carries_the_same_tau_g_asleep_or_awake() {
    use sediment_core::scenario::{Sleep, SleepPolicy};
    // Far below threshold: the bed settles and rests under the flow. With the stillness
    // policy it falls asleep (no kicks), without it every grain is kicked and held.
    let mut s = common::small_bed(8.0);
    s.fluid.u_star = 0.5;
    s.steady.mser_batch = 10_000;
    s.sleep = Sleep::stillness_default();
    if let SleepPolicy::Stillness(p) = &mut s.sleep.policy {
        p.window = 50;
    }
    let run = |s: &sediment_core::Scenario| {
        let mut sim = Simulation::new(s).unwrap();
        sim.run_to_end().unwrap();
        let asleep = sim.grains().grains.iter().filter(|g| g.asleep).count();
        (asleep, sim.n_grains(), sim.finish().grain_stress.unwrap())
    };
    let (asleep, n, sleeping) = run(&s);
    assert!(
        asleep * 10 >= n * 9,
        "the test needs a sleeping bed: {asleep}/{n}"
    );
    s.sleep.policy = SleepPolicy::Off;
    let (_, _, awake) = run(&s);
    assert!(awake.tau[0] > 0.0);
    for (b, (a, w)) in sleeping.tau.iter().zip(&awake.tau).enumerate() {
        assert!(
            (a - w).abs() <= 0.02 * awake.tau[0],
            "bin {b}: asleep {a} against awake {w} (plate {})",
            awake.tau[0]
        );
    }
}
