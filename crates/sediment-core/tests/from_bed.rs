//! Runs started from another run's bed (`Simulation::from_bed`, continuation sweeps): they
//! start on exactly the old run's final grains, the junction at the same u* is one ordinary
//! drag step, a JSON round trip of the bed changes no bit, a bed that does not fit the
//! scenario is refused naming the mismatch, the ledgers balance, and a resting bed restarted
//! under another fluid neither overlaps nor blows up.

mod common;
use sediment_core::drag::Drag;
use sediment_core::fluid::FluidProfile;
use sediment_core::grain::T_NEVER;
use sediment_core::scenario::{DragLawChoice, KickScheme, Sleep};
use sediment_core::{BedMismatch, BedState, Scenario, SimError, Simulation};

/// The small bed (L = 8, three layers, log u* = 6) run to `t_end`, and its final bed.
fn final_bed(s: &Scenario) -> BedState {
    let mut sim = Simulation::new(s).unwrap();
    sim.run_to_end().unwrap();
    let bed = sim.bed_state();
    assert_eq!(bed.t, s.run.t_end);
    bed
}

fn bits(v: impl IntoIterator<Item = f64>) -> Vec<u64> {
    v.into_iter().map(f64::to_bits).collect()
}

/// Every grain's x, y, vx, vy and radius, as bit patterns.
fn grain_bits(sim: &Simulation) -> Vec<[u64; 5]> {
    sim.grains()
        .grains
        .iter()
        .map(|g| [g.x, g.y, g.vx, g.vy, g.radius].map(f64::to_bits))
        .collect()
}

fn bed_bits(bed: &BedState) -> Vec<[u64; 5]> {
    bed.grains
        .iter()
        .map(|g| [g.x, g.y, g.vx, g.vy, g.radius].map(f64::to_bits))
        .collect()
}

fn output_json(sim: Simulation) -> String {
    serde_json::to_string(&sim.finish()).unwrap()
}

#[test]
fn a_run_from_a_bed_starts_on_the_old_runs_final_grains_awake_and_never_collided() {
    let a = common::small_bed(1.0);
    let bed = final_bed(&a);
    // Lie opens with no kick: the new run's grains at t = 0 are the bed, bit for bit.
    let mut b = common::small_bed(0.5);
    b.fluid.u_star = 3.0;
    b.run.seed = 99;
    b.drag.scheme = KickScheme::Lie;
    let sim = Simulation::from_bed(&b, &bed).unwrap();
    assert_eq!(sim.time(), 0.0);
    assert_eq!(grain_bits(&sim), bed_bits(&bed));
    for g in &sim.grains().grains {
        assert_eq!((g.t, g.t_last_collision), (0.0, T_NEVER));
        assert!(!g.asleep && g.rest_syncs == 0);
    }
    assert_eq!(sim.counters().events(), 0);
    assert_eq!(sim.momentum_ledger().total(), 0.0);

    // Strang opens with a half kick of the new fluid: the positions are the bed's, and
    // each velocity is the bed's kicked over Δt_d/2 by the new run's drag where the fluid
    // acts (left as it was below y0).
    b.drag.scheme = KickScheme::Strang;
    let sim = Simulation::from_bed(&b, &bed).unwrap();
    let (drag, fluid) = (Drag::from_scenario(&b), FluidProfile::from_scenario(&b));
    let mut kicked = 0;
    for (g, old) in sim.grains().grains.iter().zip(&bed.grains) {
        assert_eq!(bits([g.x, g.y, g.radius]), bits([old.x, old.y, old.radius]));
        let (mut vx, mut vy) = (old.vx, old.vy);
        if fluid.acts_at(old.y) {
            let u = fluid.velocity(old.y);
            drag.kick(&mut vx, &mut vy, u, 2.0 * old.radius, 0.5 * b.drag.interval);
            kicked += 1;
        }
        assert_eq!(bits([g.vx, g.vy]), bits([vx, vy]));
    }
    assert!(
        kicked > 0 && kicked < bed.len(),
        "{kicked} of {} kicked",
        bed.len()
    );
}

#[test]
fn at_the_same_u_star_the_junction_is_one_ordinary_drag_step() {
    // A run to t = 1 ends on its closing half kick; the run from its bed opens with its
    // own half kick, so its grains are those of a run that never stopped, after the sync
    // point at t = 1 (the two halves of its kick there), bit for bit.
    let bed = final_bed(&common::small_bed(1.0));
    let mut never_stopped = Simulation::new(&common::small_bed(2.0)).unwrap();
    while never_stopped.time() < 1.0 {
        never_stopped.step().unwrap();
    }
    assert_eq!(never_stopped.time(), 1.0);
    let continued = Simulation::from_bed(&common::small_bed(2.0), &bed).unwrap();
    assert_eq!(grain_bits(&continued), grain_bits(&never_stopped));
}

#[test]
fn from_bed_is_deterministic_and_a_json_round_trip_of_the_bed_changes_no_bit() {
    let bed = final_bed(&common::small_bed(1.0));
    let text = serde_json::to_string(&bed).unwrap();
    let back: BedState = serde_json::from_str(&text).unwrap();
    assert_eq!(bed_bits(&back), bed_bits(&bed));
    assert_eq!(serde_json::to_string(&back).unwrap(), text);

    let mut b = common::small_bed(1.0);
    b.fluid.u_star = 4.0;
    let run = |s: &Scenario, bed: &BedState| {
        let mut sim = Simulation::from_bed(s, bed).unwrap();
        sim.run_to_end().unwrap();
        let end = bed_bits(&sim.bed_state());
        (end, output_json(sim))
    };
    let reference = run(&b, &bed);
    assert_eq!(run(&b, &bed), reference, "the same inputs, the same run");
    assert_eq!(run(&b, &back), reference, "the bed read back from JSON");
    // The seed draws nothing for a run from a bed.
    b.run.seed += 1;
    assert_eq!(run(&b, &bed), reference);
}

#[test]
fn a_bed_that_does_not_fit_the_scenario_is_refused_naming_the_mismatch() {
    let s = common::small_bed(0.2);
    let bed = final_bed(&s);
    let refused = |t: &Scenario, bed: &BedState| match Simulation::from_bed(t, bed) {
        Err(SimError::Bed(m)) => m,
        Err(e) => panic!("not a bed mismatch: {e}"),
        Ok(_) => panic!("a bed that does not fit was accepted"),
    };

    // Another `grains` section: fewer layers make fewer grains.
    let mut t = s.clone();
    t.grains.init = sediment_core::scenario::InitialState::Bed {
        layers: 2,
        speed: 0.1,
    };
    let m = refused(&t, &bed);
    assert_eq!(
        m,
        BedMismatch::GrainCount {
            bed: bed.len(),
            scenario: bed.len() * 2 / 3
        }
    );
    assert!(m.to_string().contains("`grains` section"), "{m}");

    // The same count in other sizes.
    let mut t = s.clone();
    t.grains.large_fraction = 0.4;
    let m = refused(&t, &bed);
    assert!(matches!(m, BedMismatch::Radii { .. }), "{m}");
    assert!(m.to_string().contains("× r 0.3"), "{m}");

    // Another box.
    let mut t = s.clone();
    t.domain.width = 16.0;
    let m = refused(&t, &bed);
    assert_eq!(
        m,
        BedMismatch::Box {
            field: "box.width",
            bed: 8.0,
            scenario: 16.0
        }
    );
    assert!(
        SimError::from(m.clone()).to_string().contains("box.width"),
        "{m}"
    );

    // A grain outside the box, and two grains on top of each other.
    let mut outside = bed.clone();
    outside.grains[3].y = -1.0;
    assert!(matches!(
        refused(&s, &outside),
        BedMismatch::Outside { id: 3, .. }
    ));
    let mut outside = bed.clone();
    outside.grains[3].x = 8.0;
    assert!(matches!(
        refused(&s, &outside),
        BedMismatch::Outside { id: 3, .. }
    ));
    let mut stacked = bed.clone();
    let (x, y) = (stacked.grains[0].x, stacked.grains[0].y);
    stacked.grains[5].x = x;
    stacked.grains[5].y = y;
    assert!(matches!(
        refused(&s, &stacked),
        BedMismatch::Overlap { a: 0, b: 5, .. }
    ));

    // A bad scenario is the scenario's error, before the bed is looked at.
    let mut t = s.clone();
    t.fluid.u_star = -1.0;
    assert!(matches!(
        Simulation::from_bed(&t, &bed),
        Err(SimError::Scenario(_))
    ));
}

#[test]
fn without_drag_a_restarted_bed_balances_momentum_and_energy_to_round_off() {
    // A moving bed, then the run from it with the fluid off: only the plate and the
    // collisions change momentum and energy, and the ledgers book every change.
    let bed = final_bed(&common::small_bed(1.0));
    let mut s = common::small_bed(1.0);
    s.drag.law = DragLawChoice::None;
    let mut sim = Simulation::from_bed(&s, &bed).unwrap();
    let p0 = sim.grains().momentum_x();
    let e0 = sim.total_energy();
    assert_eq!(p0, bed.grains.iter().map(|g| g.vx).sum::<f64>());
    while !sim.is_finished() {
        sim.step().unwrap();
        let (m, e) = (sim.momentum_ledger(), sim.energy_ledger());
        assert_eq!((m.drag_x, e.drag), (0.0, 0.0), "no fluid, no drag");
        let scale = 1.0 + p0.abs() + m.plate_x.abs() + m.bed_x.abs();
        let residual = (sim.grains().momentum_x() - p0 - m.total()).abs() / scale;
        assert!(residual < 1e-9, "momentum residual {residual:e}");
        let scale = 1.0 + e0.abs() + e.collisions.abs() + e.plate.abs() + e.bed.abs();
        let residual = (sim.total_energy() - e0 - e.total()).abs() / scale;
        assert!(residual < 1e-9, "energy residual {residual:e}");
        let overlap = sim.max_overlap();
        assert!(overlap < 1e-9, "overlap {overlap:e} at t = {}", sim.time());
    }
    let e = sim.energy_ledger();
    assert!(
        e.collisions < 0.0,
        "inelastic collisions lose energy: {e:?}"
    );
}

/// A small bed in still fluid that sleeps over a 50-sync-point window (as in
/// `tests/sleep.rs`): settled and asleep by t = 4.
fn still_bed(t_end: f64) -> Scenario {
    let mut s = common::small_bed(t_end);
    s.fluid.u_star = 0.0;
    s.sleep = Sleep::stillness_over(50);
    s
}

fn asleep(sim: &Simulation) -> usize {
    sim.grains().grains.iter().filter(|g| g.asleep).count()
}

#[test]
fn a_resting_bed_restarted_under_a_fluid_stays_finite_and_overlap_free() {
    let rest = still_bed(4.0);
    let mut settle = Simulation::new(&rest).unwrap();
    settle.run_to_end().unwrap();
    assert_eq!(asleep(&settle), settle.n_grains(), "the bed settled asleep");
    let bed = settle.bed_state();
    assert!(bed.grains.iter().all(|g| g.vx == 0.0 && g.vy == 0.0));

    for (u_star, sleep) in [
        (1.0, Sleep::default()),
        (8.0, Sleep::default()),
        (1.0, rest.sleep),
    ] {
        let mut s = common::small_bed(3.0);
        s.fluid.u_star = u_star;
        s.sleep = sleep;
        let mut sim = Simulation::from_bed(&s, &bed).unwrap();
        assert_eq!(asleep(&sim), 0, "every grain starts awake");
        while !sim.is_finished() {
            sim.step().unwrap();
            let overlap = sim.max_overlap();
            assert!(
                overlap < 1e-9,
                "u* = {u_star}: overlap {overlap:e} at {}",
                sim.time()
            );
        }
        let end = sim.bed_state();
        end.check_fits(&s).unwrap();
        assert!(end
            .grains
            .iter()
            .all(|g| g.vx.is_finite() && g.vy.is_finite()));
        let q = sim.finish().flux.unwrap().q;
        assert!(q.iter().all(|q| q.is_finite()), "u* = {u_star}: {q:?}");
    }
}

#[test]
fn a_still_bed_restarted_awake_falls_asleep_again_within_its_window() {
    let mut settle = Simulation::new(&still_bed(4.0)).unwrap();
    settle.run_to_end().unwrap();
    let bed = settle.bed_state();
    // The window is 0.5 t0; the bed is still from the start, so one window and a little
    // settling put it back to sleep.
    let mut sim = Simulation::from_bed(&still_bed(1.0), &bed).unwrap();
    assert_eq!(asleep(&sim), 0);
    sim.run_to_end().unwrap();
    assert_eq!(asleep(&sim), sim.n_grains());
}
