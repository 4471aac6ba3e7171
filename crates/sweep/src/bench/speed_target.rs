//! The speed target of issue #4, measured per u*: one core must simulate the standard scene
//! in under 0.02 s per t0 (20× faster than a soft-sphere DEM's 0.4 s) at every u* of both
//! profiles and of the log profile with the linear law, at the numerics the overnight
//! sweeps ship (the production preset, [`SHIPPED`]), with the quiescent-bed shortcut off
//! (the default) and on.
//!
//! Owns the u* grid and the measurement; part of `sweep bench speed`. Costs are CPU seconds
//! of the measuring thread over a window after a warm-up from the initial bed, so another
//! process on the core does not change them.

use super::accuracy::measure::thread_cpu_seconds;
use anyhow::Result;
use sediment_core::perf;
use sediment_core::scenario::{DragLawChoice, Sleep};
use sediment_core::{Numerics, Profile, Scenario, Simulation};
use serde::Serialize;

/// Seconds of one core per simulated t0 that the target allows.
pub const TARGET_SECONDS_PER_T0: f64 = 0.02;

/// The numerics the shipped sweeps run, which every benchmark of `sweep bench` measures.
pub const SHIPPED: Numerics = Numerics::Production;

/// The TC time of [`SHIPPED`] (t0), for the benchmarks' headers.
pub fn shipped_t_c() -> f64 {
    SHIPPED.scenario().collision.t_c
}

/// Whether [`SHIPPED`] puts grains to sleep.
pub fn shipped_sleeps() -> bool {
    SHIPPED.scenario().sleep.enabled()
}

/// (profile, drag law, u* values): the shipped sweeps' ranges, thinned.
pub const GRID: [(Profile, DragLawChoice, &[f64]); 3] = [
    (
        Profile::Log,
        DragLawChoice::Auto,
        &[1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0],
    ),
    (
        Profile::Log,
        DragLawChoice::Linear,
        &[1.0, 2.0, 3.0, 5.0, 10.0],
    ),
    (
        Profile::Parabolic,
        DragLawChoice::Auto,
        &[0.05, 0.1, 0.2, 0.5, 1.0, 2.0],
    ),
];

/// One measured point.
#[derive(Debug, Clone, Serialize)]
pub struct TargetPoint {
    /// Profile name.
    pub profile: String,
    /// Drag law in force.
    pub drag_law: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Whether grains could sleep.
    pub sleep: bool,
    /// Simulated time before the window (t0).
    pub warmup: f64,
    /// Simulated time timed (t0).
    pub sim_time: f64,
    /// CPU seconds per simulated t0 over the window.
    pub cpu_seconds_per_t0: f64,
    /// Events per simulated t0 over the window.
    pub events_per_t0: f64,
    /// Fraction of grains asleep, averaged over the window's sync points.
    pub asleep_fraction: f64,
    /// `cpu_seconds_per_t0 < TARGET_SECONDS_PER_T0`.
    pub meets_target: bool,
}

/// Measures every grid point with sleeping off and on.
pub fn measure(warmup: f64, window: f64, say: &dyn Fn(&str)) -> Result<Vec<TargetPoint>> {
    let mut points = Vec::new();
    for (profile, law, us) in GRID {
        for &u in us {
            for sleep in [false, true] {
                say(&format!(
                    "target: {} {law:?} u* = {u}, sleep {sleep} ...",
                    profile.name()
                ));
                points.push(point(profile, law, u, sleep, warmup, window)?);
            }
        }
    }
    Ok(points)
}

fn point(
    profile: Profile,
    law: DragLawChoice,
    u: f64,
    sleep: bool,
    warmup: f64,
    window: f64,
) -> Result<TargetPoint> {
    let mut s = scene(profile, law, u);
    s.sleep = if sleep {
        Sleep::stillness_default()
    } else {
        Sleep::default()
    };
    s.run.t_end = warmup + window;
    let mut sim = Simulation::new(&s)?;
    while sim.time() < warmup {
        sim.step()?;
    }
    let (t0, c0) = (sim.time(), *sim.counters());
    let cpu0 = thread_cpu_seconds();
    sim.run_to_end()?;
    let cpu = thread_cpu_seconds() - cpu0;
    let c = sim.counters();
    let dt = sim.time() - t0;
    let syncs = (c.rebuilds - c0.rebuilds).max(1) as f64;
    Ok(TargetPoint {
        profile: profile.name().to_string(),
        drag_law: format!("{:?}", s.drag_law()).to_lowercase(),
        u_star: u,
        sleep,
        warmup: t0,
        sim_time: dt,
        cpu_seconds_per_t0: cpu / dt,
        events_per_t0: (c.events() - c0.events()) as f64 / dt,
        asleep_fraction: (c.sleeper_syncs - c0.sleeper_syncs) as f64
            / syncs
            / sim.n_grains() as f64,
        meets_target: cpu / dt < TARGET_SECONDS_PER_T0,
    })
}

/// A point's scene: the standard scene with the point's drag law at the shipped numerics,
/// without the PDF and the profiles (what the overnight sweeps' jobs cost, less their
/// histograms).
pub fn scene(profile: Profile, law: DragLawChoice, u: f64) -> Scenario {
    scene_under(SHIPPED, profile, law, u)
}

/// The same scene under the `numerics` preset: [`Numerics::Bare`] is the idle-work
/// benchmarks' "off" (the shipped t_c with no shortcut), whatever [`SHIPPED`] is.
pub fn scene_under(numerics: Numerics, profile: Profile, law: DragLawChoice, u: f64) -> Scenario {
    let mut s = perf::standard_scene(profile, u);
    s.drag.law = law;
    numerics.apply(&mut s);
    s.observe.pdf = None;
    s.observe.profiles = None;
    s
}

/// Prints the table.
pub fn print(points: &[TargetPoint]) {
    crate::output::line(&format!(
        "\nSpeed target: < {TARGET_SECONDS_PER_T0} CPU s per t0, standard scene, {SHIPPED} \
         numerics (t_c = {:e}), Δt_d = 0.01, Strang (one core)",
        shipped_t_c()
    ));
    crate::output::line(&format!(
        "{:>10} {:>9} {:>6} {:>6} {:>10} {:>12} {:>8} {:>6}",
        "profile", "drag", "u*", "sleep", "CPU s/t0", "events/t0", "asleep", "meets"
    ));
    for p in points {
        crate::output::line(&format!(
            "{:>10} {:>9} {:>6} {:>6} {:>10.4} {:>12.3e} {:>8.2} {:>6}",
            p.profile,
            p.drag_law,
            p.u_star,
            p.sleep,
            p.cpu_seconds_per_t0,
            p.events_per_t0,
            p.asleep_fraction,
            if p.meets_target { "yes" } else { "NO" }
        ));
    }
}
