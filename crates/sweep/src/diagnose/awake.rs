//! `sweep diagnose awake`: which grains keep a sleeping bed awake, and what they touch
//! (issue #11's parabolic bed that never fell asleep; docs/notes/sleeping.md, *The
//! plate–grain–sleeper trap*, and the pinned rule in `simulation/sleep.rs`).
//!
//! Runs the scene to `--t-end`; every `--every` t0 it reports how many grains are awake,
//! the contacts and wakes per t0 and the grains with the most contacts in that interval;
//! at the end, each awake grain's position and velocity and what it touches: the plate
//! (its gap) and every grain within 0.05 l0 (index, asleep or not, gap, height above).

use super::scene::{self, positive, SceneArgs};
use super::tally::{per_t0, PerGrain};
use crate::output;
use anyhow::Result;
use sediment_core::collision::surface_gap;
use sediment_core::{Counters, Simulation};
use serde::Serialize;

/// Neighbours closer than this (l0) are listed beside an awake grain.
const NEAR: f64 = 0.05;
/// Grains listed per interval.
const TOP: usize = 4;

/// Arguments of `sweep diagnose awake`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep prepare sweeps/bench-sleep-parabolic.json --out /tmp/bsp
  jq '.jobs[3].scenario' /tmp/bsp/sweep.json > job.json            # one job's scenario
  sweep diagnose awake --scenario job.json --t-end 13
  sweep diagnose awake --numerics production --profile parabolic --u-star 0.05 --seed 4 --t-end 10 --every 0.5")]
pub struct AwakeArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated duration (run.t_end).
    #[arg(long, allow_negative_numbers = true)]
    pub t_end: f64,
    /// Simulated t0 between two reports.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub every: f64,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// Every interval, then the grains still awake at the end.
#[derive(Debug, Serialize)]
pub struct AwakeReport {
    pub scene: String,
    pub n_grains: usize,
    pub intervals: Vec<Interval>,
    /// The grains awake at the end of the run.
    pub awake_grains: Vec<AwakeGrain>,
}

/// One reporting interval, ending at `t`.
#[derive(Debug, Serialize)]
pub struct Interval {
    pub t: f64,
    pub awake: usize,
    pub pairs_per_t0: f64,
    pub sleeper_bounces_per_t0: f64,
    pub plate_per_t0: f64,
    pub tc_elastic_per_t0: f64,
    pub wakes: u64,
    pub falls_asleep: u64,
    /// The grains with the most contacts in the interval, most first.
    pub busiest: Vec<BusyGrain>,
}

/// A grain and its contacts in one interval.
#[derive(Debug, Serialize)]
pub struct BusyGrain {
    pub grain: usize,
    pub contacts: u64,
    pub y: f64,
    pub speed: f64,
}

/// A grain awake at the end and what it touches.
#[derive(Debug, Serialize)]
pub struct AwakeGrain {
    pub grain: usize,
    pub radius: f64,
    pub x: f64,
    pub y: f64,
    pub vx: f64,
    pub vy: f64,
    pub plate_gap: f64,
    pub neighbours: Vec<Neighbour>,
}

/// A grain within [`NEAR`] of an awake one.
#[derive(Debug, Serialize)]
pub struct Neighbour {
    pub grain: usize,
    pub asleep: bool,
    pub gap: f64,
    /// How much higher its centre is.
    pub above: f64,
}

/// Runs the diagnostic and prints its report (the intervals as they come, in text).
pub fn run(a: &AwakeArgs) -> Result<()> {
    let t_end = positive("t-end", a.t_end)?;
    let every = positive("every", a.every)?;
    let s = scene::scenario(&a.scene, t_end, &[])?;
    let mut sim = Simulation::new(&s)?;
    let mut tally = PerGrain::new(sim.n_grains());
    let (mut next, mut last, mut t_last) = (every, *sim.counters(), 0.0);
    let mut intervals = Vec::new();
    while !sim.is_finished() {
        sim.step_with(&mut tally)?;
        if sim.time() >= next - 1e-9 || sim.is_finished() {
            let i = interval(&sim, &tally, &last, sim.time() - t_last);
            if !a.json {
                output::line(&interval_text(&i));
            }
            intervals.push(i);
            (next, last, t_last) = (next + every, *sim.counters(), sim.time());
            tally.clear();
        }
    }
    let report = AwakeReport {
        scene: scene::label(&s),
        n_grains: sim.n_grains(),
        intervals,
        awake_grains: awake_grains(&sim),
    };
    if a.json {
        output::json(&report);
    } else {
        report
            .awake_grains
            .iter()
            .for_each(|g| output::line(&grain_text(g)));
    }
    Ok(())
}

fn interval(sim: &Simulation, tally: &PerGrain, last: &Counters, dt: f64) -> Interval {
    let c = sim.counters();
    let grains = &sim.grains().grains;
    let mut top: Vec<(u64, usize)> = tally.0.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    top.sort_unstable_by(|a, b| b.cmp(a));
    let busiest = top
        .iter()
        .take(TOP)
        .filter(|(k, _)| *k > 0)
        .map(|&(contacts, i)| BusyGrain {
            grain: i,
            contacts,
            y: grains[i].y,
            speed: grains[i].vx.hypot(grains[i].vy),
        })
        .collect();
    Interval {
        t: sim.time(),
        awake: grains.iter().filter(|g| !g.asleep).count(),
        pairs_per_t0: per_t0(c.pair_collisions, last.pair_collisions, dt),
        sleeper_bounces_per_t0: per_t0(c.sleeper_bounces, last.sleeper_bounces, dt),
        plate_per_t0: per_t0(c.plate_contacts, last.plate_contacts, dt),
        tc_elastic_per_t0: per_t0(c.tc_elastic, last.tc_elastic, dt),
        wakes: c.wakes - last.wakes,
        falls_asleep: c.falls_asleep - last.falls_asleep,
        busiest,
    }
}

fn awake_grains(sim: &Simulation) -> Vec<AwakeGrain> {
    let (grains, l) = (&sim.grains().grains, sim.scenario().domain.width);
    let near = |i: usize| -> Vec<Neighbour> {
        let g = &grains[i];
        (0..grains.len())
            .filter(|&j| j != i && surface_gap(g, &grains[j], l) < NEAR)
            .map(|j| Neighbour {
                grain: j,
                asleep: grains[j].asleep,
                gap: surface_gap(g, &grains[j], l),
                above: grains[j].y - g.y,
            })
            .collect()
    };
    (0..grains.len())
        .filter(|&i| !grains[i].asleep)
        .map(|i| {
            let g = &grains[i];
            AwakeGrain {
                grain: i,
                radius: g.radius,
                x: g.x,
                y: g.y,
                vx: g.vx,
                vy: g.vy,
                plate_gap: g.y - g.radius,
                neighbours: near(i),
            }
        })
        .collect()
}

fn interval_text(i: &Interval) -> String {
    let top: Vec<String> = i
        .busiest
        .iter()
        .map(|b| {
            format!(
                "{}: {} contacts, y {:.3}, |v| {:.2e}",
                b.grain, b.contacts, b.y, b.speed
            )
        })
        .collect();
    format!(
        "t {:.1}: {} awake, pairs/t0 {:.2e} sleeper bounces/t0 {:.2e} plate/t0 {:.2e} tc-elastic/t0 {:.2e} wakes {} sleeps {}; busiest {}",
        i.t, i.awake, i.pairs_per_t0, i.sleeper_bounces_per_t0, i.plate_per_t0, i.tc_elastic_per_t0,
        i.wakes, i.falls_asleep, top.join(" | ")
    )
}

fn grain_text(g: &AwakeGrain) -> String {
    let near: Vec<String> = g
        .neighbours
        .iter()
        .map(|n| {
            let z = if n.asleep { "z" } else { "" };
            format!("{}{z} gap {:.2e}, {:+.3} higher", n.grain, n.gap, n.above)
        })
        .collect();
    format!(
        "awake at the end: grain {} r {} at ({:.4}, {:.4}) v ({:.3e}, {:.3e}) plate gap {:.2e}: {}",
        g.grain,
        g.radius,
        g.x,
        g.y,
        g.vx,
        g.vy,
        g.plate_gap,
        near.join("; ")
    )
}
