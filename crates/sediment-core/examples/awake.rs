//! Which grains keep a sleeping bed awake, and what they hit (issue #11's parabolic bed that
//! never fell asleep).
//!
//! `awake SCENARIO.json T_END [EVERY]` runs the scenario to T_END and prints, every EVERY t0
//! (default 1), how many grains are awake, the events per t0 and the grains with the most
//! events in that interval; at the end, each awake grain's position, velocity and what it
//! touches (the plate, and every neighbour within 0.05 l0: index, asleep or not, gap).
//!
//! ```text
//! cargo build --release -p sediment-core --example awake
//! sweep prepare sweeps/bench-sleep-parabolic.json --out /tmp/bsp   # then take a job's scenario
//! target/release/examples/awake job.json 13
//! ```
use sediment_core::{Scenario, Simulation};

#[path = "support/per_grain.rs"]
mod per_grain;
use per_grain::PerGrain;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&a[1]).expect("scenario file");
    let mut s: Scenario = serde_json::from_str(&text).expect("scenario JSON");
    let t_end: f64 = a[2].parse().expect("T_END");
    let every: f64 = a.get(3).map_or(1.0, |e| e.parse().expect("EVERY"));
    s.run.t_end = t_end;
    let mut sim = Simulation::new(&s).unwrap();
    let n = sim.n_grains();
    let mut tally = PerGrain(vec![0; n]);
    let mut next = every;
    let mut last = *sim.counters();
    while !sim.is_finished() {
        sim.step_with(&mut tally).unwrap();
        if sim.time() >= next - 1e-9 {
            report(&sim, &mut tally, &mut last, every);
            next += every;
        }
    }
    for (i, g) in sim.grains().grains.iter().enumerate() {
        if g.asleep {
            continue;
        }
        let mut near = Vec::new();
        for (j, h) in sim.grains().grains.iter().enumerate() {
            let gap = sediment_core::collision::surface_gap(g, h, s.domain.width);
            if j != i && gap < 0.05 {
                let z = if h.asleep { "z" } else { "" };
                near.push(format!("{j}{z} gap {gap:.2e}, {:+.3} higher", h.y - g.y));
            }
        }
        println!(
            "grain {i} r {} at ({:.4}, {:.4}) v ({:.3e}, {:.3e}) plate gap {:.2e}: {}",
            g.radius,
            g.x,
            g.y,
            g.vx,
            g.vy,
            g.y - g.radius,
            near.join("; ")
        );
    }
}

fn report(sim: &Simulation, tally: &mut PerGrain, last: &mut sediment_core::Counters, dt: f64) {
    let c = *sim.counters();
    let awake = sim.grains().grains.iter().filter(|g| !g.asleep).count();
    let mut top: Vec<(u64, usize)> = tally.0.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    top.sort_unstable_by(|a, b| b.cmp(a));
    let top: Vec<String> = top
        .iter()
        .take(4)
        .filter(|(k, _)| *k > 0)
        .map(|(k, i)| {
            let g = &sim.grains().grains[*i];
            let v = (g.vx * g.vx + g.vy * g.vy).sqrt();
            format!("{i}: {k} ev, y {:.3}, |v| {v:.2e}", g.y)
        })
        .collect();
    println!(
        "t {:.1}: {awake} awake, pairs/t0 {:.2e} sleeper bounces/t0 {:.2e} plate/t0 {:.2e} tc-elastic/t0 {:.2e} wakes {} sleeps {}; top {}",
        sim.time(),
        (c.pair_collisions - last.pair_collisions) as f64 / dt,
        (c.sleeper_bounces - last.sleeper_bounces) as f64 / dt,
        (c.plate_contacts - last.plate_contacts) as f64 / dt,
        (c.tc_elastic - last.tc_elastic) as f64 / dt,
        c.wakes - last.wakes,
        c.falls_asleep - last.falls_asleep,
        top.join(" | ")
    );
    tally.0.iter_mut().for_each(|k| *k = 0);
    *last = c;
}
