//! Fluid feedback on real runs: with nothing to take from it the fluid is the fixed profile;
//! what the grains take slows it, never above the fixed profile and never decreasing with
//! height; the momentum the fluid hands over is what the grains gain, and its averaged
//! stress accounts for all of it; a resting bed slows the fluid alike with sleeping on and
//! off; every law and profile runs; a run is deterministic and resumes bit-identically from
//! a checkpoint read back from JSON.

mod common;

use sediment_core::fluid::FluidProfile;
use sediment_core::fluid_column::FeedbackParams;
use sediment_core::scenario::{DragLawChoice, Feedback, KickScheme, Sleep};
use sediment_core::{Numerics, Profile, Scenario, Simulation};

/// `s` with fluid feedback on at its defaults.
fn fed_back(mut s: Scenario) -> Scenario {
    s.fluid.feedback = Some(Feedback::default());
    s
}

/// `s` with fluid feedback on, the fluid answering within `t_f` (so a short run reaches
/// the coupled state).
fn fed_back_within(s: Scenario, t_f: f64) -> Scenario {
    let mut s = fed_back(s);
    s.fluid.feedback.as_mut().unwrap().response_time = t_f;
    s
}

/// The small bed (8 × 8, three layers) fed back within T_f = 0.2 t0 under `profile` and
/// `law`, driven well above its threshold for `t_end`. Fed back, the parabolic profile at
/// the default ν_f = 0.1 moves no grain at any u* of the fixed-profile sweeps (the laminar
/// fluid's stress ρ_f ν_f u* (h − y) is tens of times less than the drag the fixed profile
/// exerts on a resting bed), so it runs here with ν_f = 5 l0²/t0.
fn moving(profile: Profile, law: DragLawChoice, t_end: f64) -> Scenario {
    let mut s = fed_back_within(common::small_bed(t_end), 0.2);
    s.fluid.profile = profile;
    s.drag.law = law;
    match profile {
        Profile::Log => s.fluid.u_star = 8.0,
        Profile::Parabolic => {
            s.fluid.u_star = 1.0;
            if law == DragLawChoice::Empirical {
                s.drag.viscosity = Some(5.0);
            } else {
                s.fluid.feedback.as_mut().unwrap().viscosity = Some(5.0);
            }
        }
    }
    s.validate().unwrap();
    s
}

/// Heights across the fluid: the column's nodes and points between them.
fn heights(sim: &Simulation) -> Vec<f64> {
    let nodes = sim.fluid_column().expect("feedback is on").nodes();
    let mut ys: Vec<f64> = nodes[1..].to_vec();
    ys.extend(nodes.windows(2).map(|w| 0.3 * w[0] + 0.7 * w[1]));
    ys.sort_by(f64::total_cmp);
    ys
}

/// Runs `s` to its end, checking after every drag interval that the fed-back profile is
/// finite, rises with height and stays at or below the fixed one (to 1e-12 relative: the
/// two are computed along different paths), and that no two grains overlap by more than
/// 1e-9 l0; returns the run.
fn run_checking_the_profile(s: &Scenario) -> Simulation {
    let fixed = FluidProfile::from_scenario(s);
    let mut sim = Simulation::new(s).unwrap();
    let ys = heights(&sim);
    while !sim.is_finished() {
        sim.step().unwrap();
        let mut last = 0.0;
        for &y in &ys {
            let u = sim.fluid_velocity(y);
            let bound = fixed.velocity(y);
            assert!(
                u.is_finite() && u >= last && u <= bound * (1.0 + 1e-12),
                "t = {}: u_f({y}) = {u}, below it {last}, fixed {bound}",
                sim.time()
            );
            last = u;
        }
        let overlap = sim.max_overlap();
        assert!(overlap < 1e-9, "overlap {overlap:e} at t = {}", sim.time());
    }
    sim
}

#[test]
fn with_no_grain_in_the_fluid_the_profile_is_the_fixed_one_to_round_off() {
    for profile in Profile::ALL {
        let mut s = fed_back(common::small_bed(1.0));
        s.fluid.profile = profile;
        s.fluid.u_star = if profile == Profile::Log { 6.0 } else { 0.5 };
        // The bed lies below y0: the fluid acts on no grain.
        s.fluid.y0 = 4.0;
        let fixed = FluidProfile::from_scenario(&s);
        let mut sim = Simulation::new(&s).unwrap();
        let ys = heights(&sim);
        while !sim.is_finished() {
            sim.step().unwrap();
            for &y in &ys {
                let (u, want) = (sim.fluid_velocity(y), fixed.velocity(y));
                assert!(
                    (u - want).abs() <= 1e-13 * want,
                    "{profile:?} y = {y}: {u} against {want}"
                );
            }
        }
        let stress = sim.column_stress().unwrap();
        assert!(stress.tau_g_cells().iter().all(|&t| t == 0.0));
        assert_eq!(stress.handed_x(), 0.0);
    }
}

#[test]
fn the_profile_rises_with_height_never_exceeds_the_fixed_one_and_slows_below_moving_grains() {
    for profile in Profile::ALL {
        let s = moving(profile, DragLawChoice::Auto, 2.0);
        let sim = run_checking_the_profile(&s);
        slower_near_the_bed(&sim, &s, "");
    }
}

/// Asserts that the grains move (a mean |v_x| above 0.1 l0/t0 at the end, and drag has
/// pushed them downstream) and that the fluid one diameter above the top of the initial bed
/// is at least 1 % slower than the fixed profile there.
fn slower_near_the_bed(sim: &Simulation, s: &Scenario, what: &str) {
    let g = &sim.grains().grains;
    let speed = g.iter().map(|g| g.vx.abs()).sum::<f64>() / g.len() as f64;
    let drag_x = sim.momentum_ledger().drag_x;
    assert!(
        speed > 0.1 && drag_x > 0.0,
        "{what} {:?}: mean |v_x| {speed}, drag impulse {drag_x}: the grains do not move",
        s.fluid.profile
    );
    // Three layers of d ≈ 0.52: the bed's top near y = 1.6; one diameter above it.
    let y = 2.1;
    let (u, fixed) = (
        sim.fluid_velocity(y),
        FluidProfile::from_scenario(s).velocity(y),
    );
    assert!(
        u < 0.99 * fixed,
        "{what} {:?}: u_f({y}) = {u}, fixed {fixed}",
        s.fluid.profile
    );
}

#[test]
fn every_drag_law_with_either_profile_runs_fed_back_and_slows_the_fluid_near_the_bed() {
    let laws = [
        DragLawChoice::Auto,
        DragLawChoice::Linear,
        DragLawChoice::Quadratic,
        DragLawChoice::Empirical,
    ];
    for profile in Profile::ALL {
        for law in laws {
            let s = moving(profile, law, 1.5);
            let sim = run_checking_the_profile(&s);
            slower_near_the_bed(&sim, &s, &format!("{law:?}"));
        }
        // No drag: nothing is taken, the fluid stays the fixed profile.
        let mut s = fed_back(common::small_bed(0.5));
        s.fluid.profile = profile;
        s.drag.law = DragLawChoice::None;
        let sim = run_checking_the_profile(&s);
        assert_eq!(sim.column_stress().unwrap().handed_x(), 0.0);
    }
}

/// Σ v_x over the grains (grain mass 1).
fn momentum_x(sim: &Simulation) -> f64 {
    sim.grains().grains.iter().map(|g| g.vx).sum()
}

#[test]
fn the_momentum_the_fluid_hands_over_is_what_the_grains_gain_sleeping_or_not() {
    for profile in Profile::ALL {
        for sleeping in [false, true] {
            // Production numerics (its sleeping on or off), the first-order kick so that
            // every kick lasts Δt_d and the average's identity below is exact.
            let mut s = small_fed_back_bed();
            s.fluid.profile = profile;
            // Moving, but slowly enough that part of the bed falls asleep.
            s.fluid.u_star = if profile == Profile::Log { 3.0 } else { 0.3 };
            s.drag.scheme = KickScheme::Lie;
            s.run.t_end = 3.0;
            if !sleeping {
                s.sleep = Sleep::default();
            }
            let what = format!("{profile:?}, sleeping {sleeping}");
            let p = FeedbackParams::from_scenario(&s).unwrap();
            let (dt, width) = (s.drag.interval, s.domain.width);
            let mut sim = Simulation::new(&s).unwrap();
            let p0 = momentum_x(&sim);
            // Σ over kicks of L Δt_d τ̄_g(y0): the momentum the fluid's averaged stress, which
            // sets its profile, accounts for.
            let mut felt = 0.0;
            let mut tau_bar = 0.0;
            while !sim.is_finished() {
                felt += width * dt * tau_bar;
                sim.step().unwrap();
                tau_bar = sim.column_stress().unwrap().tau_g_at_nodes()[0];
            }
            let stress = sim.column_stress().unwrap();
            let (handed, held) = (stress.handed_x(), stress.held_x());
            let ledger = *sim.momentum_ledger();
            assert!(
                ledger.drag_x > 1.0,
                "{what}: not vacuous ({})",
                ledger.drag_x
            );
            if sleeping {
                assert!(held > 0.01 * handed, "{what}: nothing held ({held})");
            } else {
                assert_eq!(held, 0.0, "{what}");
            }
            // 1. The fluid's ledger is the grains', kick by kick, up to the order of the
            // sums: the awake grains' drag is the momentum ledger's, the rest is held.
            let rel = (handed - held - ledger.drag_x).abs() / handed;
            assert!(
                rel < 1e-12,
                "{what}: handed {handed} held {held} drag {}",
                ledger.drag_x
            );
            // 2. That drag is momentum the grains really gained: Σ v_x moved by the sum of
            // the external impulses (collisions conserve it), to round-off over ~1e5 events.
            let change = momentum_x(&sim) - p0;
            assert!(
                (change - ledger.total()).abs() < 1e-9 * handed,
                "{what}: Σ v_x moved by {change}, the ledger books {}",
                ledger.total()
            );
            // 3. The average loses nothing: for a moving average of weight w per kick,
            // Σ_n x_n = Σ_n x̄_n + x̄_N / w exactly, so what the grains took is what the
            // averaged stress accounted for plus what it still remembers. Round-off only
            // (≈300 kicks of sums over ≈150 cells).
            let remembered = width * dt * tau_bar / p.weight(dt);
            assert!(
                (handed - felt - remembered).abs() < 1e-10 * handed,
                "{what}: handed {handed}, accounted for {felt} + remembered {remembered}"
            );
        }
    }
}

/// A bed at rest under a fluid too slow to move it (log u* = 1, below the threshold near
/// 1.3), in a 4-wide box with production numerics.
fn resting_scene() -> Scenario {
    let mut s = Numerics::Production.scenario();
    s.domain.width = 4.0;
    s.fluid.u_star = 1.0;
    s
}

/// [`resting_scene`] fed back, the fluid answering within T_f = 0.1 t0 (the least at
/// Δt_d = 0.01).
fn resting_fed_back() -> Scenario {
    fed_back_within(resting_scene(), 0.1)
}

#[test]
fn a_resting_bed_slows_the_fluid_alike_with_sleeping_on_and_off() {
    // Sleeping on: the bed settles under the fed-back fluid and falls asleep within 4 t0.
    let mut s = resting_fed_back();
    s.run.t_end = 4.0;
    let mut sleeping = Simulation::new(&s).unwrap();
    sleeping.run_to_end().unwrap();
    // Sleeping off (Bare's numerics: without sleeping the velocity floor alone would set the
    // bed creeping, docs/notes/fast-default.md), from the very grains the first run ended
    // on, for 1 t0: 10 T_f, so the fluid's memory of its undisturbed start is e^(−10)
    // ≈ 5e-5 of what the bed takes.
    let mut s = resting_fed_back();
    s.run.t_end = 1.0;
    s.sleep = Sleep::default();
    s.collision.elastic_speed = 0.0;
    let mut awake = Simulation::from_bed(&s, &sleeping.bed_state()).unwrap();
    awake.run_to_end().unwrap();
    let n = sleeping.n_grains();
    let asleep = sleeping.grains().grains.iter().filter(|g| g.asleep).count();
    assert!(asleep == n, "{asleep} of {n} grains asleep");
    assert!(awake.grains().grains.iter().all(|g| !g.asleep));
    // The premise: awake, the bed rests too. Its grains jitter at a mean |v_x| below
    // 1e-3 l0/t0 (4e-4 measured), a few thousandths of the fluid's speed where it acts on
    // them (≥ 0.04 l0/t0 at y0 here, ≈ 2 at the bed's top).
    let jitter = awake
        .grains()
        .grains
        .iter()
        .map(|g| g.vx.abs())
        .sum::<f64>()
        / n as f64;
    assert!(jitter < 1e-3, "the awake bed moves: mean |v_x| {jitter}");
    // A sleeper's held drag is the kick a grain at rest gets, which is what an awake
    // resting grain gets up to its slip v/u_f, and the grains lie where they lay. The slip
    // is a zero-mean jitter (up to 1e-2 of u_f grain by grain), whose first order averages
    // out over T_f, so the two averages of τ_g differ by far less, plus the awake fluid's
    // 5e-5 memory of its start. Allowed: 5e-4 of τ (of the fixed profile for u_f), ten
    // times the 3.5e-5 (9e-6) measured.
    let fixed = FluidProfile::from_scenario(awake.scenario());
    let tau = awake.column_stress().unwrap().tau_g_at_nodes();
    let tau_asleep = sleeping.column_stress().unwrap().tau_g_at_nodes();
    let total = sediment_core::fluid_column::FeedbackParams::from_scenario(awake.scenario())
        .unwrap()
        .fluid_density;
    assert!(
        tau[0] > 0.5 * total,
        "the bed takes most of τ ({} of {total})",
        tau[0]
    );
    for (k, (a, b)) in tau.iter().zip(&tau_asleep).enumerate() {
        assert!(
            (a - b).abs() <= 5e-4 * total,
            "node {k}: τ_g {a} awake, {b} asleep"
        );
    }
    for y in heights(&awake) {
        let (a, b) = (awake.fluid_velocity(y), sleeping.fluid_velocity(y));
        let bound = 5e-4 * fixed.velocity(y);
        assert!((a - b).abs() <= bound, "u_f({y}): {a} awake, {b} asleep");
    }
    // And the bed slows the fluid: resting grains take their drag.
    let y = 2.0;
    assert!(awake.fluid_velocity(y) < 0.5 * fixed.velocity(y));
}

/// Production numerics in an 8 × 8 box of three layers, fed back within 0.2 t0.
fn small_fed_back_bed() -> Scenario {
    let mut s = fed_back_within(Numerics::Production.scenario(), 0.2);
    s.domain.width = 8.0;
    s.domain.height = 8.0;
    s.grains.init = sediment_core::scenario::InitialState::Bed {
        layers: 3,
        speed: 0.1,
    };
    s
}

#[test]
fn a_fed_back_run_is_deterministic_and_resumes_bit_identically_from_json() {
    // Production numerics (sleeping, Strang's half kicks around samples), a moving bed.
    let mut s = small_fed_back_bed();
    s.fluid.u_star = 4.0;
    s.run.t_end = 2.0;
    let full = |s: &Scenario| {
        let mut sim = Simulation::new(s).unwrap();
        sim.run_to_end().unwrap();
        let cp = serde_json::to_string(&sim.checkpoint()).unwrap();
        (cp, serde_json::to_string(&sim.finish()).unwrap())
    };
    let reference = full(&s);
    assert!(
        reference.0.contains("tau_g_cells"),
        "the checkpoint holds the column"
    );
    assert_eq!(full(&s), reference, "two runs of one scenario");
    let mut other = s.clone();
    other.run.seed += 1;
    assert_ne!(full(&other).1, reference.1, "another seed, another run");
    // Stopped mid-run at a sync point with a sample (after 10 intervals) and without one
    // (after 57), through JSON text, and continued.
    for stop_after in [10usize, 57, 143] {
        let resumed = common::resumed_after(&s, stop_after);
        let cp = serde_json::to_string(&resumed.checkpoint()).unwrap();
        let out = serde_json::to_string(&resumed.finish()).unwrap();
        assert!(
            cp == reference.0,
            "checkpoint after resuming at step {stop_after}"
        );
        assert!(
            out == reference.1,
            "output after resuming at step {stop_after}"
        );
    }
}

#[test]
fn a_checkpoint_whose_column_does_not_match_its_scenario_is_refused() {
    let s = fed_back(common::small_bed(0.2));
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end().unwrap();
    let mut v = serde_json::to_value(sim.checkpoint()).unwrap();
    v["state"]["scenario"]["fluid"]["feedback"]["resolution"] = serde_json::json!(0.1);
    let cp: sediment_core::Checkpoint = serde_json::from_value(v).unwrap();
    assert!(Simulation::restore(cp).is_err());
    let mut v = serde_json::to_value(sim.checkpoint()).unwrap();
    v["state"]["scenario"]["fluid"]
        .as_object_mut()
        .unwrap()
        .remove("feedback");
    let cp: sediment_core::Checkpoint = serde_json::from_value(v).unwrap();
    assert!(Simulation::restore(cp).is_err());
}
