//! Stress scenes: extreme parameters, with invariants checked at every sync point.
//!
//! Short forms run in `cargo test`; `cargo test --release -p sediment-core --test stress --
//! --ignored --nocapture` runs the long forms and prints each scene's report. The engine
//! itself refuses NaN or infinite state, grains outside the box and events in the past
//! (each is a `SimError`); here we add overlaps, the horizontal momentum balance and the
//! event rate.

mod common;
use sediment_core::scenario::{DragLawChoice, ExplicitGrain, InitialState};
use sediment_core::{Profile, Scenario, Simulation};

#[derive(Debug)]
#[allow(dead_code)] // printed through Debug as the scene's report
struct Report {
    n: usize,
    events: u64,
    max_overlap: f64,
    peak_events_per_t0: f64,
    momentum_residual: f64,
}

/// Runs `s` to its end, checking after every drag interval.
fn run_checked(s: &Scenario, label: &str) -> Report {
    let mut sim = Simulation::new(s).unwrap_or_else(|e| panic!("{label}: {e}"));
    // Strang's opening half kick is already in the ledger at t = 0.
    let l0 = *sim.momentum_ledger();
    let p0 = sim.grains().momentum_x() - l0.total();
    let (mut max_overlap, mut peak, mut residual) = (0.0f64, 0.0f64, 0.0f64);
    // Not a law, a tripwire: elastic TC rattling in a tight cage can exceed 1/t_c per
    // contact, but a collapse or a zero-time loop blows far past this.
    let bound = sim.n_grains() as f64 * 100.0 / s.collision.t_c;
    while !sim.is_finished() {
        let (t0, e0) = (sim.time(), sim.counters().events());
        sim.step().unwrap_or_else(|e| panic!("{label}: {e}"));
        let rate = (sim.counters().events() - e0) as f64 / (sim.time() - t0);
        peak = peak.max(rate);
        assert!(
            rate < bound,
            "{label}: {rate:e} events/t0 at t = {}",
            sim.time()
        );
        max_overlap = max_overlap.max(sim.max_overlap());
        assert!(
            max_overlap < 1e-9,
            "{label}: overlap {max_overlap:e} at t = {}",
            sim.time()
        );
        let ledger = sim.momentum_ledger();
        let p = sim.grains().momentum_x();
        let scale =
            1.0 + ledger.drag_x.abs() + ledger.plate_x.abs() + ledger.bed_x.abs() + p0.abs();
        residual = residual.max((p - p0 - ledger.total()).abs() / scale);
        assert!(residual < 1e-10, "{label}: momentum residual {residual:e}");
    }
    let report = Report {
        n: sim.n_grains(),
        events: sim.counters().events(),
        max_overlap,
        peak_events_per_t0: peak,
        momentum_residual: residual,
    };
    eprintln!("{label}: {report:?}");
    report
}

fn small_bed(t_end: f64) -> Scenario {
    common::tiny_bed(2, 0.5, t_end)
}

fn sticky(r: f64, t_end: f64) {
    let mut s = small_bed(t_end);
    s.collision.restitution = r;
    s.collision.t_c = 1e-8;
    let rep = run_checked(&s, &format!("r = {r}, t_c = 1e-8"));
    assert!(rep.events > 0);
}

#[test]
fn fully_and_nearly_plastic_collisions_with_tiny_tc_stay_exact() {
    sticky(0.0, 0.01);
    sticky(0.05, 0.01);
}

#[test]
#[ignore]
fn stress_long_plastic_collisions_with_tiny_tc() {
    sticky(0.0, 0.2);
    sticky(0.05, 0.2);
}

fn thick_bed(t_end: f64) -> Scenario {
    let mut s = common::small_bed(t_end);
    s.domain.height = 24.0;
    s.grains.init = InitialState::Bed {
        layers: 30,
        speed: 0.01,
    };
    s.fluid.u_star = 8.0;
    s
}

#[test]
fn thick_bed_of_thirty_layers_holds_together() {
    run_checked(&thick_bed(0.3), "30 layers");
}

#[test]
#[ignore]
fn stress_long_thick_bed() {
    run_checked(&thick_bed(20.0), "30 layers, long");
}

/// The quiescent-bed shortcut under load: 30 layers, most of them asleep, hit by the
/// mobile top layers; plastic collisions and a tiny t_c make the floor bounce matter.
fn sleeping_thick_bed(t_c: f64, t_end: f64) -> Scenario {
    let mut s = thick_bed(t_end);
    s.sleep.enabled = true;
    s.collision.restitution = 0.0;
    s.collision.t_c = t_c;
    s
}

#[test]
fn thick_bed_asleep_under_a_saltating_layer_holds_together() {
    let r = run_checked(&sleeping_thick_bed(1e-6, 0.5), "30 layers asleep, r = 0");
    assert!(r.events > 0);
}

#[test]
#[ignore]
fn stress_long_thick_bed_asleep_with_tiny_tc() {
    // Measured: 1.3e8 events in 1 t0, peak 8.4e8 events/t0, overlap 1.3e-15.
    run_checked(
        &sleeping_thick_bed(1e-8, 1.0),
        "30 layers asleep, r = 0, t_c = 1e-8",
    );
}

fn top_wall(profile: Profile, u: f64, t_end: f64) -> Scenario {
    let mut s = common::small_bed(t_end);
    s.domain.height = 16.0;
    s.fluid.profile = profile;
    s.fluid.u_star = u;
    s
}

#[test]
fn far_into_the_top_wall_regime_grains_stay_in_the_box() {
    let log = run_checked(&top_wall(Profile::Log, 60.0, 2.0), "log u* = 60");
    let par = run_checked(&top_wall(Profile::Parabolic, 6.0, 2.0), "parabolic u* = 6");
    assert!(log.events > 0 && par.events > 0);
}

#[test]
fn quadratic_drag_with_enormous_slip_is_stable() {
    let mut s = top_wall(Profile::Log, 20.0, 1.0);
    s.drag.law = DragLawChoice::Quadratic;
    s.drag.cd_rho = 1e4; // γΔt_d = 0.75·1e4/0.5·|slip|·0.05 ≫ 1
    s.drag.interval = 0.05;
    run_checked(&s, "quadratic, gamma dt >> 1");
    s.drag.law = DragLawChoice::Linear;
    s.drag.gamma = 1e6;
    run_checked(&s, "linear, gamma dt = 5e4");
}

/// A row of touching grains on the plate, mirror-symmetric so that events tie exactly.
fn ties(n_row: usize) -> Scenario {
    let mut s = common::small_bed(0.5);
    s.domain.width = 8.0;
    s.domain.height = 4.0;
    let d = 0.5;
    let mut grains = Vec::new();
    for k in 0..n_row {
        let x = 1.0 + k as f64 * d; // exactly touching neighbours
        let v = if k == 0 {
            1.0
        } else if k + 1 == n_row {
            -1.0
        } else {
            0.0
        };
        grains.push(ExplicitGrain {
            x,
            y: 0.25,
            vx: v,
            vy: 0.0,
            d,
        });
        // A second, symmetric pair falling from the same height: plate contacts tie.
        grains.push(ExplicitGrain {
            x,
            y: 2.0,
            vx: 0.0,
            vy: -1.0,
            d,
        });
    }
    s.grains.init = InitialState::Explicit { grains };
    s
}

#[test]
fn grains_starting_in_contact_with_exactly_tied_events() {
    let rep = run_checked(&ties(6), "touching row with ties");
    assert!(rep.events > 0);
}

#[test]
fn monodisperse_crystal_under_drag() {
    let mut s = common::small_bed(1.0);
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n: 48, speed: 0.0 };
    s.domain.height = 6.0;
    s.fluid.u_star = 4.0;
    run_checked(&s, "monodisperse crystal");
}

#[test]
#[ignore]
fn stress_long_run_drift() {
    // ≥ 1e8 events: the standard scene at t_c = 1e-5.
    let mut s = Scenario::default();
    s.collision.t_c = 1e-5;
    s.run.t_end = 300.0;
    let rep = run_checked(&s, "standard scene, long");
    assert!(rep.events >= 100_000_000, "{} events", rep.events);
}
