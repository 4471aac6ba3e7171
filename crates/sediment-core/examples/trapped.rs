//! A grain thrown up from the plate layer under a sleeping bed: does it come to rest? (The
//! reproducer of a trap found in issue #11's parabolic runs: one bed of five never fell
//! asleep.)
//!
//! `trapped [VY ...]` settles the still small bed of the stress suite (no fluid, sleeping
//! on as the suite runs it: the stillness policy over a 10-sync-point window, t_c = 1e-4)
//! until every grain sleeps (t = 4), then wakes each grain of the plate
//! layer in turn, throws it up at VY (default 1) l0/t0, runs to t = 12 and prints its speed
//! once per t0 (`z` = asleep) and how many grains are awake at the end. A grain that
//! settles falls asleep within a t0. A grain wedged between the plate and a sleeper, every
//! contact inside t_c and so elastic, bounces on at 0.07–0.36 l0/t0 to the end unless the
//! pinned rule wakes a sleeper beside a fast grain on the plate (grain 4, in the bed where
//! the trap was found); with the rule every grain sleeps again (`tests/sleep.rs` checks it).
//!
//! ```text
//! cargo build --release -p sediment-core --example trapped --features harness
//! target/release/examples/trapped 0.07 0.3 1
//! ```
use sediment_core::Simulation;

fn main() {
    let speeds: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("VY is a number"))
        .collect();
    let speeds = if speeds.is_empty() { vec![1.0] } else { speeds };
    let mut s = sediment_core::stress::small_bed(4.0);
    s.fluid.u_star = 0.0;
    sediment_core::stress::sleep_on(&mut s);
    let mut settle = Simulation::new(&s).unwrap();
    settle.run_to_end().unwrap();
    let asleep = settle.grains().grains.iter().filter(|g| g.asleep).count();
    println!(
        "t_c {}, {asleep} of {} asleep at t = 4",
        s.collision.t_c,
        settle.n_grains()
    );
    let base = serde_json::to_value(settle.checkpoint()).unwrap();
    let plate: Vec<usize> = settle
        .grains()
        .grains
        .iter()
        .enumerate()
        .filter(|(_, g)| g.y - g.radius < 1e-3)
        .map(|(i, _)| i)
        .collect();
    for &k in &plate {
        for &vy in &speeds {
            let mut cp = base.clone();
            let st = &mut cp["state"];
            st["scenario"]["run"]["t_end"] = 12.0.into();
            st["finished"] = false.into();
            let g = &mut st["grains"]["grains"][k];
            g["vx"] = 0.001.into();
            g["vy"] = vy.into();
            g["asleep"] = false.into();
            let mut sim = Simulation::restore(serde_json::from_value(cp).unwrap()).unwrap();
            let mut trace = Vec::new();
            let mut next = 5.0;
            while !sim.is_finished() {
                sim.step().unwrap();
                if sim.time() >= next - 1e-9 {
                    let g = &sim.grains().grains[k];
                    let z = if g.asleep { "z" } else { "" };
                    trace.push(format!("{:.1e}{z}", g.vx.hypot(g.vy)));
                    next += 1.0;
                }
            }
            let awake = sim.grains().grains.iter().filter(|g| !g.asleep).count();
            println!(
                "grain {k:>2} vy {vy}: speed at t = 5..12: {}; awake at 12: {awake}; events {}",
                trace.join(" "),
                sim.counters().events()
            );
        }
    }
}
