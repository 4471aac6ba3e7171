//! The quiescent-bed shortcut under its one policy (stillness): a resting bed falls asleep
//! and stops costing events, hard impacts wake it, no invariant breaks while it sleeps, and
//! a bed that sleeps and wakes carries the same flux as one that never slept.

mod common;
use sediment_core::scenario::{Sleep, SleepPolicy, Stillness};
use sediment_core::{EventBudget, Profile, Scenario, Simulation};

/// The stillness policy's parameters in `s`, which must have it on.
fn stillness(s: &mut Scenario) -> &mut Stillness {
    match &mut s.sleep.policy {
        SleepPolicy::Stillness(p) => p,
        SleepPolicy::Off => panic!("the stillness policy is off"),
    }
}

/// A small bed in still fluid, sleeping under the stillness policy over a 50-sync-point
/// (0.5 t0) window: short enough that the settled bed is all asleep by t ≈ 2.5, well
/// before the t = 4 the tests below take it at.
fn still_bed(t_end: f64) -> Scenario {
    let mut s = common::small_bed(t_end);
    s.fluid.u_star = 0.0;
    s.sleep = Sleep::stillness_default();
    stillness(&mut s).window = 50;
    s
}

/// Steps `sim` to its end, checking overlaps and the momentum ledger at every sync point.
fn run_checked(sim: &mut Simulation) {
    let p0 = sim.grains().momentum_x() - sim.momentum_ledger().total();
    while !sim.is_finished() {
        sim.step().unwrap();
        let overlap = sim.max_overlap();
        assert!(overlap < 1e-9, "overlap {overlap:e} at t = {}", sim.time());
        let residual = sim.grains().momentum_x() - p0 - sim.momentum_ledger().total();
        assert!(residual.abs() < 1e-10, "momentum residual {residual:e}");
    }
}

fn asleep(sim: &Simulation) -> usize {
    sim.grains().grains.iter().filter(|g| g.asleep).count()
}

#[test]
fn a_resting_bed_falls_asleep_and_then_costs_no_events() {
    let mut sim = Simulation::new(&still_bed(4.0)).unwrap();
    run_checked(&mut sim);
    assert_eq!(
        asleep(&sim),
        sim.n_grains(),
        "every grain of a still bed sleeps"
    );
    // Once asleep, nothing happens: a further stretch executes no event at all.
    let mut s = still_bed(5.0);
    s.run.t_end = 5.0;
    let mut longer = Simulation::new(&s).unwrap();
    while longer.time() < 4.0 {
        longer.step().unwrap();
    }
    let events = longer.counters().events();
    longer.run_to_end().unwrap();
    assert_eq!(longer.counters().events(), events);
    assert!(longer
        .grains()
        .grains
        .iter()
        .all(|g| g.vx == 0.0 && g.vy == 0.0));
}

#[test]
fn without_sleeping_the_same_bed_keeps_rattling() {
    let mut s = still_bed(4.0);
    s.sleep.policy = SleepPolicy::Off;
    let mut sim = Simulation::new(&s).unwrap();
    sim.run_to_end().unwrap();
    assert_eq!(asleep(&sim), 0);
    assert_eq!(sim.counters().falls_asleep, 0);
}

/// The still bed after it fell asleep, with its highest grain lifted to y = 7 and thrown
/// down at `speed`: the checkpoint of the sleeping bed, edited.
fn projectile_over_sleeping_bed(speed: f64) -> Simulation {
    let mut settle = Simulation::new(&still_bed(4.0)).unwrap();
    settle.run_to_end().unwrap();
    assert_eq!(asleep(&settle), settle.n_grains());
    let mut cp = serde_json::to_value(settle.checkpoint()).unwrap();
    let state = &mut cp["state"];
    state["scenario"]["run"]["t_end"] = 10.0.into();
    state["finished"] = false.into();
    let grains = state["grains"]["grains"].as_array_mut().unwrap();
    let top = (0..grains.len())
        .max_by(|&a, &b| {
            grains[a]["y"]
                .as_f64()
                .partial_cmp(&grains[b]["y"].as_f64())
                .unwrap()
        })
        .unwrap();
    let g = &mut grains[top];
    g["y"] = 7.0.into();
    g["vx"] = (0.3 * speed).into();
    g["vy"] = (-speed).into();
    g["asleep"] = false.into();
    let mut sim = Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap();
    assert_eq!(asleep(&sim), sim.n_grains() - 1);
    sim.step().unwrap();
    sim
}

/// The thrown grain wakes the bed (momentum checked at every sync point through the
/// ledger, the frozen bed's share booked in `bed_x`), and the bed settles asleep again.
#[test]
fn a_hard_impact_wakes_the_bed_which_then_settles_again() {
    let mut sim = projectile_over_sleeping_bed(6.0);
    let before = *sim.counters();
    run_checked(&mut sim);
    let c = *sim.counters();
    assert!(c.wakes > before.wakes + 5, "the impact woke grains: {c:?}");
    assert!(
        c.falls_asleep - before.falls_asleep >= c.wakes - before.wakes,
        "{c:?}"
    );
    assert_eq!(
        asleep(&sim),
        sim.n_grains(),
        "everything settled again: {c:?}"
    );
}

#[test]
fn a_soft_touch_bounces_off_the_sleeping_bed_without_waking_it() {
    // Dropped from y = 7 it lands at about √(2·12·5.5) ≈ 11.5, above any wake speed we
    // would use: raise the threshold to make this a soft touch.
    let mut sim = projectile_over_sleeping_bed(0.0);
    let mut cp = serde_json::to_value(sim.checkpoint()).unwrap();
    cp["state"]["scenario"]["sleep"]["wake"]["speed"] = 100.0.into();
    sim = Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap();
    let before = *sim.counters();
    run_checked(&mut sim);
    let c = *sim.counters();
    assert!(c.sleeper_bounces > before.sleeper_bounces, "{c:?}");
    // It bounces and rolls on the frozen surface and falls asleep on it; the bed never
    // wakes (the same threshold governs waking by a fast neighbour at sync points).
    assert_eq!(c.wakes, before.wakes, "{c:?}");
    assert_eq!(asleep(&sim), sim.n_grains());
}

#[test]
fn checkpoints_with_sleepers_restore_bit_identically() {
    let json = |sim: Simulation| serde_json::to_string(&sim.finish()).unwrap();
    let mut whole = projectile_over_sleeping_bed(6.0);
    whole.run_to_end().unwrap();
    let reference = json(whole);
    for stop_after in [20usize, 60, 200] {
        let mut sim = projectile_over_sleeping_bed(6.0);
        for _ in 0..stop_after {
            sim.step().unwrap();
        }
        assert!(asleep(&sim) > 0, "checkpoint taken with sleepers");
        let (_, cp) = common::checkpoint_through_json(&sim);
        let mut resumed = Simulation::restore(cp).unwrap();
        resumed.run_to_end().unwrap();
        assert_eq!(json(resumed), reference, "stopped after {stop_after} steps");
    }
}

/// A checkpoint taken while rest spells are being counted carries each grain's count and
/// anchor: the resumed run falls asleep at the same sync points as the whole one.
#[test]
fn a_checkpoint_taken_while_rest_spells_count_restores_bit_identically() {
    let s = still_bed(4.0);
    let mut whole = Simulation::new(&s).unwrap();
    let mut part = whole.clone();
    run_checked(&mut whole);
    assert_eq!(asleep(&whole), whole.n_grains(), "{:?}", whole.counters());
    // Stopped half-way, while rest spells are being counted from their anchors.
    while part.time() < 1.0 {
        part.step().unwrap();
    }
    assert!(
        part.grains()
            .grains
            .iter()
            .any(|g| !g.asleep && g.rest_syncs > 0),
        "a rest spell is under way at the checkpoint"
    );
    let (_, cp) = common::checkpoint_through_json(&part);
    let mut resumed = Simulation::restore(cp).unwrap();
    resumed.run_to_end().unwrap();
    assert_eq!(
        serde_json::to_string(&resumed.finish()).unwrap(),
        serde_json::to_string(&whole.finish()).unwrap()
    );
}

/// Ensemble mean of q_sat over seeds and its standard error: the larger of the spread over
/// seeds and the runs' own batch-means errors, over √n.
fn ensemble(s: &Scenario, seeds: u64) -> (f64, f64, u64) {
    let (mut q, mut se2, mut wakes) = (vec![], 0.0, 0);
    for seed in 1..=seeds {
        let mut s = s.clone();
        s.run.seed = seed;
        let mut sim = Simulation::new(&s).unwrap();
        sim.run_to_end().unwrap();
        wakes += sim.counters().wakes;
        let st = sim.finish().steady.expect("steady state found");
        q.push(st.q_sat);
        se2 += st.q_sat_stderr * st.q_sat_stderr;
    }
    let n = q.len() as f64;
    let mean = q.iter().sum::<f64>() / n;
    let var = q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let se = (var.max(se2 / n) / n).sqrt();
    (mean, se, wakes)
}

/// Parabolic u* = 0.5 under the stillness policy over a 10-sync-point (0.1 t0) window: a
/// mobile bed whose lower layers keep falling asleep and being woken (thousands of wakes),
/// so the flux depends on waking being right. The short window is what makes the churn:
/// over the default 1 t0, amid stillness, few of this bed's grains sleep (about 400 wakes
/// over the four seeds).
#[test]
fn a_bed_that_sleeps_and_wakes_carries_the_flux_of_one_that_never_slept() {
    let mut s = sediment_core::perf::standard_scene(Profile::Parabolic, 0.5);
    s.domain.width = 16.0;
    s.collision.t_c = 1e-4;
    s.run.t_end = 30.0;
    s.observe.pdf = None;
    s.observe.profiles = None;
    let (q_awake, se_awake, none) = ensemble(&s, 4);
    assert_eq!(none, 0);
    s.sleep = Sleep::stillness_default();
    stillness(&mut s).window = 10;
    let (q_sleep, se_sleep, wakes) = ensemble(&s, 4);
    assert!(wakes > 1000, "the scene exercises waking: {wakes} wakes");
    let sigma = (se_awake * se_awake + se_sleep * se_sleep).sqrt();
    let diff = q_sleep - q_awake;
    // 3σ of the ensemble difference, or the benchmark's 1 % bias target if larger.
    let tol = (3.0 * sigma).max(0.01 * q_awake.abs());
    assert!(
        diff.abs() < tol,
        "q_sat {q_sleep:.3} ± {se_sleep:.3} asleep vs {q_awake:.3} ± {se_awake:.3} awake"
    );
}

/// A grain on the plate under a sleeper that rests on it. The load cascade keeps a wake
/// from leaving this state behind, so it is made by hand (the pair settled asleep over a
/// 5-sync-point window, the lower grain then woken in the checkpoint): the pinned rule is
/// what must catch it should it arise any other way.
fn grain_pinned_under_a_sleeper() -> Simulation {
    use sediment_core::scenario::{ExplicitGrain, InitialState};
    let mut s = still_bed(0.1);
    stillness(&mut s).window = 5;
    s.collision.t_c = 1e-8;
    let at = |y: f64| ExplicitGrain {
        x: 2.0,
        y,
        vx: 0.0,
        vy: 0.0,
        d: 0.5,
    };
    s.grains.init = InitialState::Explicit {
        grains: vec![at(0.25), at(0.75)],
    };
    let mut settle = Simulation::new(&s).unwrap();
    while asleep(&settle) < 2 {
        assert!(!settle.is_finished(), "the pair never fell asleep");
        settle.step().unwrap();
    }
    let mut cp = serde_json::to_value(settle.checkpoint()).unwrap();
    cp["state"]["grains"]["grains"][0]["asleep"] = false.into();
    Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap()
}

#[test]
fn a_grain_pinned_between_the_plate_and_a_sleeper_wakes_it() {
    // Bounced between two immovable surfaces with no gap, the grain would meet them ever
    // faster and never reach the next sync point; waking the sleeper opens the gap, and
    // the pair then costs what two resting grains cost: about one event per t_c each.
    let mut sim = grain_pinned_under_a_sleeper();
    let (t0, events0) = (sim.time(), sim.counters().events());
    let t_target = t0 + 0.02;
    let mut budget = EventBudget(20_000_000);
    while sim.time() < t_target && sim.step_with(&mut budget).unwrap() {}
    let executed = 20_000_000 - budget.0;
    let c = *sim.counters();
    assert!(
        sim.time() >= t_target,
        "stuck at t = {} after {executed} events: {c:?}",
        sim.time()
    );
    assert!(c.wakes >= 1, "{c:?}");
    let per_t0 = (c.events() - events0) as f64 / (sim.time() - t0);
    assert!(per_t0 < 10.0 / 1e-8, "{per_t0:e} events per t0");
}

/// A row of 16 grains on the plate (below y0, so no drag on it), 10⁻⁴ apart, and one grain
/// in a pocket of the row, where a linear drag of `drag` l0/t0² acts on it at rest, under
/// the stillness policy over 50 sync points (0.5 t0). The pocket's normals are 30° either
/// side of vertical, so it holds a push up to g·tan 30° = 6.93. (The row is not exactly
/// touching: a periodic row of exactly touching grains bouncing on the plate in step is a
/// zero-time loop of pair contacts, which the trap guard stops.)
fn grain_in_a_pocket(drag: f64) -> Simulation {
    Simulation::new(&grain_in_a_pocket_scenario(drag)).unwrap()
}

/// The scenario of [`grain_in_a_pocket`].
fn grain_in_a_pocket_scenario(drag: f64) -> Scenario {
    use sediment_core::fluid::FluidProfile;
    use sediment_core::scenario::{DragLawChoice, ExplicitGrain, InitialState};
    let mut s = still_bed(2.0);
    s.domain.height = 4.0;
    s.fluid.profile = Profile::Parabolic;
    s.drag.law = DragLawChoice::Linear;
    s.drag.gamma = 1.0;
    let d = 0.5;
    let at = |x: f64, y: f64| ExplicitGrain {
        x,
        y,
        vx: 0.0,
        vy: 0.0,
        d,
    };
    let pitch = d + 1e-4;
    s.domain.width = 16.0 * pitch;
    let mut grains: Vec<_> = (0..16).map(|k| at(0.25 + k as f64 * pitch, 0.25)).collect();
    let half = 0.5 * pitch;
    let y_top = 0.25 + (d * d - half * half).sqrt() + 1e-9;
    grains.push(at(0.25 + 7.5 * pitch, y_top));
    s.grains.init = InitialState::Explicit { grains };
    s.fluid.u_star = 1.0;
    let f = FluidProfile::from_scenario(&s).velocity(y_top);
    s.fluid.u_star = drag / f;
    s
}

/// A grain whose pocket cannot hold it is never put to sleep: 7.2 > 6.93, so it creeps out
/// of its pocket, slowly at first, and however slow it leaves its spot; the still row
/// away from it sleeps under it meanwhile.
#[test]
fn a_creeping_grain_stays_awake_and_a_held_one_sleeps() {
    let top = 16;
    let mut creeping = grain_in_a_pocket(7.2);
    let x0 = creeping.grains().grains[top].x;
    let mut most_asleep = 0;
    while !creeping.is_finished() {
        creeping.step().unwrap();
        let g = &creeping.grains().grains[top];
        assert!(!g.asleep, "asleep at t = {}: {g:?}", creeping.time());
        most_asleep = most_asleep.max(asleep(&creeping));
    }
    // At some time all the row sleeps under it but the two grains of the pocket it lies
    // in, held awake beside it (amid stillness).
    assert!(
        most_asleep >= 14,
        "{most_asleep} of the row asleep at most: {:?}",
        creeping.counters()
    );
    let width = creeping.scenario().domain.width;
    let moved = (creeping.grains().grains[top].x - x0).rem_euclid(width);
    assert!(moved > 0.2, "the grain crept out of the pocket: {moved}");
    // A push the pocket holds: the grain stays put and sleeps.
    let mut held = grain_in_a_pocket(3.0);
    held.run_to_end().unwrap();
    assert!(held.grains().grains[top].asleep, "{:?}", held.counters());
}

/// The bed `s` settled until every grain sleeps (t = 4), then, for each grain of its plate
/// layer in turn, the same sleeping bed with that grain woken and thrown at (`vx`, `vy`),
/// to run until `t_end`: (grain, simulation) pairs, restored from the edited checkpoint.
fn plate_grains_thrown(s: &Scenario, vx: f64, vy: f64, t_end: f64) -> Vec<(usize, Simulation)> {
    let mut settle = Simulation::new(s).unwrap();
    settle.run_to_end().unwrap();
    assert_eq!(asleep(&settle), settle.n_grains());
    let base = serde_json::to_value(settle.checkpoint()).unwrap();
    let plate: Vec<usize> = (0..settle.n_grains())
        .filter(|&i| {
            let g = &settle.grains().grains[i];
            g.y - g.radius < 1e-3
        })
        .collect();
    assert!(plate.len() > 5, "{} grains on the plate", plate.len());
    plate
        .into_iter()
        .map(|k| {
            let mut cp = base.clone();
            let state = &mut cp["state"];
            state["scenario"]["run"]["t_end"] = t_end.into();
            state["finished"] = false.into();
            let g = &mut state["grains"]["grains"][k];
            g["vx"] = vx.into();
            g["vy"] = vy.into();
            g["asleep"] = false.into();
            (
                k,
                Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap(),
            )
        })
        .collect()
}

/// `examples/trapped.rs` (deleted in issue 25) as a test: every grain of the plate layer
/// of the sleeping still bed, thrown up at 1 l0/t0, comes to rest and sleeps again within
/// 4 t0. A grain wedged between the plate and a sleeper, every contact inside t_c and so elastic, would bounce
/// on at 0.07–0.36 l0/t0 for ever, were the pinned rule not to catch a sleeper beside a
/// fast grain on the plate.
#[test]
fn a_grain_thrown_up_from_the_plate_under_a_sleeping_bed_sleeps_again() {
    for (k, mut sim) in plate_grains_thrown(&still_bed(4.0), 0.001, 1.0, 8.0) {
        run_checked(&mut sim);
        let g = &sim.grains().grains[k];
        assert!(
            g.asleep,
            "grain {k} still awake at t = 8, speed {:.3e}",
            g.vx.hypot(g.vy)
        );
        assert_eq!(asleep(&sim), sim.n_grains(), "grain {k}'s throw");
    }
}

/// Watches every wake: a grain that was asleep at the previous event and is awake now was
/// woken by that event, and its position is still the one it slept at (its clock stopped
/// there); no sleeper may rest (within `contact_gap`, centre higher) on it.
struct WakeWatch {
    was_asleep: Vec<bool>,
    woken: u64,
    on_woken: Vec<(usize, usize)>,
}

impl WakeWatch {
    fn look(&mut self, sim: &Simulation) {
        let (g, s) = (&sim.grains().grains, sim.scenario());
        let gap = s.sleep.stillness().unwrap().contact_gap;
        for w in 0..g.len() {
            if !self.was_asleep[w] || g[w].asleep {
                continue;
            }
            self.woken += 1;
            for (k, a) in g.iter().enumerate() {
                let d = sediment_core::collision::surface_gap(a, &g[w], s.domain.width);
                if a.asleep && a.y > g[w].y && d < gap {
                    self.on_woken.push((k, w));
                }
            }
        }
        self.was_asleep = g.iter().map(|a| a.asleep).collect();
    }
}

/// An event handler that calls `look` with the simulation before every event.
struct BeforeEach<F>(F);

impl<F: FnMut(&Simulation)> sediment_core::EventHandler for BeforeEach<F> {
    fn before_event(
        &mut self,
        sim: &Simulation,
        _: f64,
        _: Option<sediment_core::Contact>,
    ) -> std::ops::ControlFlow<()> {
        (self.0)(sim);
        std::ops::ControlFlow::Continue(())
    }
}

/// A sleeper woken under the sleeping bed wakes the load above it, up the bed, so that no
/// sleeper is left resting on a grain that wakes: squeezed between the plate and the
/// sleepers on it, such a column rattled at up to 3·10⁷ events per t0 a grain (the
/// parabolic bed at u* = 0.05, seed 4, `sweep diagnose awake`). With an impact waking one
/// level only, the sleepers on the woken grains stay asleep and this fails.
#[test]
fn a_sleeper_woken_under_the_bed_wakes_what_rests_on_it() {
    for (k, mut sim) in plate_grains_thrown(&still_bed(4.0), 0.0, 2.0, 5.0) {
        let mut watch = WakeWatch {
            was_asleep: sim.grains().grains.iter().map(|a| a.asleep).collect(),
            woken: 0,
            on_woken: Vec::new(),
        };
        while !sim.is_finished() {
            sim.step_with(&mut BeforeEach(|sim: &Simulation| watch.look(sim)))
                .unwrap();
        }
        assert!(
            watch.woken > 1,
            "grain {k}'s throw at 2 l0/t0 woke {}",
            watch.woken
        );
        assert!(
            watch.on_woken.is_empty(),
            "grain {k}'s throw: {} wakes; (sleeper, woken grain below) {:?}",
            watch.woken,
            watch.on_woken
        );
    }
}

/// Watches each sync point's sleep pass, from the first event after it (the grains then
/// stand where the pass left them, their rest spells as it counted them). It counts the
/// grains that fell asleep beside an awake grain not at rest for a whole window, which
/// sleeping amid stillness forbids, and the grains the pass held awake beside one: still
/// for a whole window, on the plate, nothing awake below, so that every other condition
/// for sleep held.
struct SleepBesideMotion {
    was_asleep: Vec<bool>,
    pass_done: bool,
    slept: u64,
    beside_motion: u64,
    held_awake: u64,
}

impl SleepBesideMotion {
    fn look(&mut self, sim: &Simulation) {
        let (g, s) = (&sim.grains().grains, sim.scenario());
        let p = s.sleep.stillness().unwrap();
        let touch = |a: usize, k: usize| {
            a != k
                && sediment_core::collision::surface_gap(&g[a], &g[k], s.domain.width)
                    < p.contact_gap
        };
        let awake_touching = |k: usize, also: &dyn Fn(usize) -> bool| {
            (0..g.len()).any(|a| !g[a].asleep && touch(a, k) && also(a))
        };
        for k in 0..g.len() {
            let beside_motion = awake_touching(k, &|a| g[a].rest_syncs < p.window);
            if self.was_asleep[k] {
                continue;
            }
            if g[k].asleep {
                self.slept += 1;
                self.beside_motion += beside_motion as u64;
            } else if g[k].rest_syncs >= p.window
                && g[k].y - g[k].radius < p.contact_gap
                && !awake_touching(k, &|a| g[a].y < g[k].y)
                && beside_motion
            {
                self.held_awake += 1;
            }
        }
    }
}

impl sediment_core::EventHandler for SleepBesideMotion {
    fn before_event(
        &mut self,
        sim: &Simulation,
        _: f64,
        _: Option<sediment_core::Contact>,
    ) -> std::ops::ControlFlow<()> {
        if std::mem::take(&mut self.pass_done) {
            self.look(sim);
        }
        std::ops::ControlFlow::Continue(())
    }

    fn before_sync(&mut self, sim: &Simulation, _: f64) {
        // A pass followed by no event is seen here, as it left the grains.
        if std::mem::take(&mut self.pass_done) {
            self.look(sim);
        }
        self.was_asleep = sim.grains().grains.iter().map(|g| g.asleep).collect();
        self.pass_done = true;
    }
}

/// Under the stillness policy no grain falls asleep beside a moving one. The creeping grain
/// of [`grain_in_a_pocket`] rolls over a row that lies still for whole windows, so the row
/// grains it touches would sleep but for this rule: the run must show them held awake,
/// never asleep beside it, while the row away from it sleeps.
#[test]
fn no_grain_falls_asleep_beside_a_moving_one() {
    let mut sim = grain_in_a_pocket(7.2);
    let mut watch = SleepBesideMotion {
        was_asleep: vec![false; sim.n_grains()],
        pass_done: false,
        slept: 0,
        beside_motion: 0,
        held_awake: 0,
    };
    let mut most = 0;
    while !sim.is_finished() {
        sim.step_with(&mut watch).unwrap();
        most = most.max(asleep(&sim));
    }
    let (slept, beside, held) = (watch.slept, watch.beside_motion, watch.held_awake);
    assert!(
        held > 0,
        "a still row grain beside the creeping grain is held awake: {slept} sleeps"
    );
    assert_eq!(beside, 0, "{slept} sleeps");
    assert!(
        most >= 14,
        "the row away from the creeping grain still sleeps: {most} at most, {slept} sleeps"
    );
}

/// The grain of [`projectile_over_sleeping_bed`] dropped softly (no impact wakes the bed)
/// and kept awake (a window longer than the run), with the stillness policy's
/// `bounce_speed` as given: its bounces on the sleepers per t0 once it has come to rest on
/// them (t = 8–10), and how far its height ranged meanwhile.
fn resting_on_sleepers(bounce_speed: f64) -> (f64, f64) {
    let sim = projectile_over_sleeping_bed(0.0);
    let mut cp = serde_json::to_value(sim.checkpoint()).unwrap();
    let sleep = &mut cp["state"]["scenario"]["sleep"];
    sleep["wake"]["speed"] = 100.0.into();
    let policy = &mut sleep["policy"]["stillness"];
    policy["window"] = u32::MAX.into();
    policy["bounce_speed"] = bounce_speed.into();
    let mut sim = Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap();
    let top = (0..sim.n_grains())
        .find(|&i| !sim.grains().grains[i].asleep)
        .unwrap();
    while sim.time() < 8.0 {
        sim.step().unwrap();
    }
    let b0 = sim.counters().sleeper_bounces;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    while !sim.is_finished() {
        sim.step().unwrap();
        let y = sim.grains().grains[top].y;
        (lo, hi) = (lo.min(y), hi.max(y));
    }
    assert_eq!(asleep(&sim), sim.n_grains() - 1, "the bed stayed asleep");
    let bounces = (sim.counters().sleeper_bounces - b0) as f64 / (sim.time() - 8.0);
    (bounces, hi - lo)
}

#[test]
fn a_bounce_speed_off_sleepers_makes_a_resting_grain_chatter_less_and_still_rest() {
    let s = still_bed(1.0);
    let (g, v) = (s.gravity, 0.01);
    let (at_tc, _) = resting_on_sleepers(0.0);
    let (at_v, range) = resting_on_sleepers(v);
    // A bounce off a fixed surface returns in 2v/g: the rate falls by v / (g·t_c) (8.3
    // here), whatever the number of sleepers the grain rests on.
    let expected = v / (g * s.collision.t_c);
    let ratio = at_tc / at_v;
    assert!(
        (ratio / expected - 1.0).abs() < 0.3,
        "{at_tc:.0} against {at_v:.0} bounces per t0: {ratio:.2}x, expected {expected:.2}x"
    );
    // It rests: its hops are v²/2g high (4·10⁻⁶ l0), a few contacts' worth at most.
    let hop = v * v / (2.0 * g);
    assert!(range < 5.0 * hop, "height ranged {range:e} l0, hop {hop:e}");
}
