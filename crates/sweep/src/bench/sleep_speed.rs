//! `sweep bench sleep --speed-table`: the cost of the idle-work scheme under test at the 18
//! points of the speed table ([`speed_target::GRID`]), against the scheme off. Issue #11
//! asks that it be nowhere more than 5 % dearer.
//!
//! Owns the interleaved measurement and its table; the scheme itself is configured by
//! [`super::sleep`]. Per point and seed, one simulation with the scheme off and one with it
//! on start from the same initial bed and run a warm-up; then they take turns, window by
//! window, each window at least [`Plan::window_cpu`] CPU seconds of the measuring thread and
//! [`Plan::window_t0`] simulated t0, so a change of machine load falls on both alike. A
//! point's cost is the median over its windows (all seeds) of CPU seconds per t0.

use super::accuracy::measure::thread_cpu_seconds;
use super::points;
use super::speed_target::{self, GRID};
use crate::analyze::stats;
use anyhow::{Context, Result};
use rayon::prelude::*;
use sediment_core::scenario::DragLawChoice;
use sediment_core::{Numerics, Profile, Scenario, Simulation};
use serde::Serialize;

/// How long each measurement runs.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Plan {
    /// Seeds per point (one simulation off and one on per seed).
    pub seeds: u64,
    /// Simulated t0 from the initial bed before the first window.
    pub warmup_t0: f64,
    /// Windows per simulation after the warm-up.
    pub windows: usize,
    /// A window lasts at least this many CPU seconds ...
    pub window_cpu: f64,
    /// ... and at least this many simulated t0.
    pub window_t0: f64,
}

impl Plan {
    /// The full form: 2 seeds, 5 t0 warm-up, 3 windows of ≥ 0.5 CPU s and ≥ 0.5 t0.
    pub const FULL: Plan = Plan {
        seeds: 2,
        warmup_t0: 5.0,
        windows: 3,
        window_cpu: 0.5,
        window_t0: 0.5,
    };
    /// `--quick`: 1 seed, 1.5 t0 warm-up, 2 windows of ≥ 0.05 CPU s and ≥ 0.1 t0.
    pub const QUICK: Plan = Plan {
        seeds: 1,
        warmup_t0: 1.5,
        windows: 2,
        window_cpu: 0.05,
        window_t0: 0.1,
    };
}

/// One row of the table.
#[derive(Debug, Clone, Serialize)]
pub struct SpeedRow {
    /// Profile name.
    pub profile: String,
    /// Drag law name.
    pub drag_law: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Median CPU seconds per t0 over the windows, scheme off.
    pub cpu_per_t0_off: f64,
    /// The same, scheme on.
    pub cpu_per_t0_on: f64,
    /// `cpu_per_t0_on / cpu_per_t0_off`: above 1.05 is more than 5 % dearer.
    pub on_over_off: f64,
    /// Per seed, the median CPU s per t0 of its scheme-on windows over that of its
    /// scheme-off ones. Where the scheme changes the trajectory (a grain that slept once),
    /// the two runs part within a t0 and each seed's ratio is one draw of a bed's
    /// fluctuating cost: their scatter, not the machine, sets how well `on_over_off` is known.
    pub seed_ratios: Vec<f64>,
    /// Mean of `seed_ratios`.
    pub seed_ratio_mean: f64,
    /// Standard error of `seed_ratio_mean` from the seeds' scatter (NaN with one seed).
    pub seed_ratio_sem: f64,
    /// Events per t0 over all windows, scheme off.
    pub events_per_t0_off: f64,
    /// The same, scheme on.
    pub events_per_t0_on: f64,
    /// Fraction of grains asleep over the windows (scheme on).
    pub asleep_fraction: f64,
}

/// One simulation's windows.
#[derive(Default)]
struct Windows {
    cpu_per_t0: Vec<f64>,
    events: u64,
    t0: f64,
    sleeper_syncs: u64,
    syncs: u64,
    grains: usize,
}

/// Measures the points of the speed table that `only` names (all without it, as
/// [`super::points::choose`]), `threads` points at a time. `on` turns the scheme under test
/// on in a scenario (it is given the scheme-off scenario).
pub fn measure(
    plan: Plan,
    threads: usize,
    only: &[String],
    on: &(dyn Fn(&mut Scenario) + Sync),
) -> Result<Vec<SpeedRow>> {
    let all: Vec<(Profile, DragLawChoice, f64)> = GRID
        .iter()
        .flat_map(|&(p, law, us)| us.iter().map(move |&u| (p, law, u)))
        .collect();
    let names: Vec<String> = all
        .iter()
        .map(|&(p, _, u)| points::point_name(p, u))
        .collect();
    let points: Vec<_> = points::choose(only, &names)?
        .into_iter()
        .map(|k| all[k])
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.max(1))
        .build()?;
    pool.install(|| {
        points
            .par_iter()
            .map(|&(p, law, u)| {
                row(plan, p, law, u, on)
                    .with_context(|| format!("speed table: {} {law:?} u* = {u}", p.name()))
            })
            .collect()
    })
}

fn row(
    plan: Plan,
    profile: Profile,
    law: DragLawChoice,
    u: f64,
    on: &dyn Fn(&mut Scenario),
) -> Result<SpeedRow> {
    let (mut off_w, mut on_w) = (Windows::default(), Windows::default());
    let drag_law = format!("{:?}", scene(profile, law, u, 1).drag_law()).to_lowercase();
    let mut seed_ratios = Vec::new();
    for seed in 1..=plan.seeds {
        let first = off_w.cpu_per_t0.len();
        let off_s = scene(profile, law, u, seed);
        let mut on_s = off_s.clone();
        on(&mut on_s);
        let mut sims = [Simulation::new(&off_s)?, Simulation::new(&on_s)?];
        for sim in &mut sims {
            while sim.time() < plan.warmup_t0 {
                sim.step()?;
            }
        }
        for _ in 0..plan.windows {
            window(&mut sims[0], plan, &mut off_w)?;
            window(&mut sims[1], plan, &mut on_w)?;
        }
        seed_ratios.push(median(&on_w.cpu_per_t0[first..]) / median(&off_w.cpu_per_t0[first..]));
    }
    let (off, on) = (median(&off_w.cpu_per_t0), median(&on_w.cpu_per_t0));
    let per_seed = stats::mean_sem(&seed_ratios);
    Ok(SpeedRow {
        profile: profile.name().to_string(),
        drag_law,
        u_star: u,
        cpu_per_t0_off: off,
        cpu_per_t0_on: on,
        on_over_off: on / off,
        seed_ratio_mean: per_seed.mean,
        seed_ratio_sem: per_seed.sem,
        seed_ratios,
        events_per_t0_off: off_w.events as f64 / off_w.t0,
        events_per_t0_on: on_w.events as f64 / on_w.t0,
        asleep_fraction: on_w.sleeper_syncs as f64
            / on_w.syncs.max(1) as f64
            / on_w.grains.max(1) as f64,
    })
}

/// The speed table's scene with the scheme off (the bare numerics: the shipped t_c, no
/// shortcut; until 2026-12-23 this was the shipped preset itself, which sleeps, so "off"
/// and "on" measured the same scheme), a seed and no end within any plan.
fn scene(profile: Profile, law: DragLawChoice, u: f64, seed: u64) -> Scenario {
    let mut s = speed_target::scene_under(Numerics::Bare, profile, law, u);
    s.run.seed = seed;
    s.run.t_end = sediment_core::scenario::MAX_T_END;
    s
}

/// Steps `sim` for one window and books it.
fn window(sim: &mut Simulation, plan: Plan, w: &mut Windows) -> Result<()> {
    let (t0, c0) = (sim.time(), *sim.counters());
    let cpu0 = thread_cpu_seconds();
    while thread_cpu_seconds() - cpu0 < plan.window_cpu || sim.time() - t0 < plan.window_t0 {
        sim.step()?;
    }
    let (cpu, dt, c) = (thread_cpu_seconds() - cpu0, sim.time() - t0, sim.counters());
    w.cpu_per_t0.push(cpu / dt);
    w.events += c.events() - c0.events();
    w.t0 += dt;
    w.sleeper_syncs += c.sleeper_syncs - c0.sleeper_syncs;
    w.syncs += c.rebuilds - c0.rebuilds;
    w.grains = sim.n_grains();
    Ok(())
}

fn median(v: &[f64]) -> f64 {
    crate::analyze::stats::median(v)
}

/// Prints the table and the verdict against the 5 % bound.
pub fn print(rows: &[SpeedRow], plan: Plan) {
    crate::output::line(&format!(
        "\nSpeed table with the scheme under test: standard scene, t_c = {:e}, {} seed(s), \
         {} t0 warm-up, {} windows of >= {} CPU s and >= {} t0 each, median CPU s per t0",
        speed_target::shipped_t_c(),
        plan.seeds,
        plan.warmup_t0,
        plan.windows,
        plan.window_cpu,
        plan.window_t0
    ));
    crate::output::line(&format!(
        "{:>10} {:>9} {:>6} {:>10} {:>10} {:>8} {:>13} {:>11} {:>11} {:>7}",
        "profile",
        "drag",
        "u*",
        "CPU off",
        "CPU on",
        "on/off",
        "seeds' ± s.e.",
        "events off",
        "events on",
        "asleep"
    ));
    for r in rows {
        crate::output::line(&format!(
            "{:>10} {:>9} {:>6} {:>10.4} {:>10.4} {:>8.3} {:>6.3} ± {:<5.3} {:>11.3e} {:>11.3e} {:>7.2}",
            r.profile,
            r.drag_law,
            r.u_star,
            r.cpu_per_t0_off,
            r.cpu_per_t0_on,
            r.on_over_off,
            r.seed_ratio_mean,
            r.seed_ratio_sem,
            r.events_per_t0_off,
            r.events_per_t0_on,
            r.asleep_fraction
        ));
    }
    if let Some(worst) = rows
        .iter()
        .max_by(|a, b| a.on_over_off.total_cmp(&b.on_over_off))
    {
        crate::output::line(&format!(
            "dearest with the scheme on: {} {} u* = {}, {:+.1} % (issue #11 allows +5 %)",
            worst.profile,
            worst.drag_law,
            worst.u_star,
            100.0 * (worst.on_over_off - 1.0)
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One cheap point, tiny windows: the row carries what it measured, and the scheme-on
    /// simulation is the one `on` configured (with sleeping on, some of a saltating bed's
    /// plate layer falls asleep within 0.3 t0).
    #[test]
    fn a_row_measures_both_settings_and_the_scheme_on_one_sleeps() {
        let plan = Plan {
            seeds: 2,
            warmup_t0: 0.3,
            windows: 3,
            window_cpu: 0.0,
            window_t0: 0.2,
        };
        let on = |s: &mut Scenario| {
            s.sleep = sediment_core::scenario::Sleep::stillness_over(5);
        };
        let r = row(plan, Profile::Log, DragLawChoice::Auto, 10.0, &on).unwrap();
        assert_eq!(
            (r.profile.as_str(), r.drag_law.as_str()),
            ("log", "quadratic")
        );
        for c in [
            r.cpu_per_t0_off,
            r.cpu_per_t0_on,
            r.events_per_t0_off,
            r.events_per_t0_on,
        ] {
            assert!(c.is_finite() && c > 0.0, "{r:?}");
        }
        assert!((r.on_over_off - r.cpu_per_t0_on / r.cpu_per_t0_off).abs() < 1e-12);
        assert!(r.asleep_fraction > 0.0 && r.asleep_fraction < 1.0, "{r:?}");
        assert_eq!(r.seed_ratios.len(), 2, "{r:?}");
        assert!(r.seed_ratios.iter().all(|&x| x.is_finite() && x > 0.0));
        assert!(
            r.seed_ratio_sem.is_finite() && r.seed_ratio_sem >= 0.0,
            "{r:?}"
        );
    }

    #[test]
    fn the_seeds_ratios_are_summarised_by_the_shared_mean_and_standard_error() {
        let m = stats::mean_sem(&[1.0, 2.0, 3.0]);
        assert_eq!(m.mean, 2.0);
        assert!((m.sem - (1.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert!(stats::mean_sem(&[1.0]).sem.is_nan(), "one seed: no error");
    }

    #[test]
    fn the_scheme_off_is_the_bare_numerics_whatever_ships() {
        let s = scene(Profile::Log, DragLawChoice::Auto, 1.0, 1);
        assert!(!s.sleep.enabled(), "off must not sleep");
        assert_eq!(s.collision.elastic_speed, 0.0, "off has no velocity floor");
        assert_eq!(s.collision.t_c, speed_target::shipped_t_c());
    }

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
    }
}
