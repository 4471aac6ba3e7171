//! Cost and saturated flux against the drag interval Δt_d and the kick scheme, over a few
//! seeds per scene (t_c = 1e-4, the shipped sweeps' value).
//!
//! `cargo run --release -p sediment-core --example dt_accuracy -- [t_end] [seeds]`
//! Prints a summary per (scene, scheme, Δt_d): mean q_sat over seeds, its standard error
//! from the seed scatter, and the mean wall seconds per simulated t0. Same seeds for every
//! Δt_d, so differences between rows are partly correlated noise.

use sediment_core::scenario::KickScheme;
use sediment_core::{perf, Profile, Simulation};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let t_end: f64 = args.next().map_or(20.0, |a| a.parse().expect("t_end"));
    let seeds: u64 = args.next().map_or(3, |a| a.parse().expect("seeds"));
    let scenes = [(Profile::Log, 10.0), (Profile::Parabolic, 1.5)];
    println!("scene scheme dt_d seeds q_mean q_sem wall_s_per_t0");
    for (profile, u) in scenes {
        for scheme in [KickScheme::Strang, KickScheme::Lie] {
            for dt in [0.04, 0.02, 0.01, 0.005] {
                let (mut q, mut wall) = (Vec::new(), 0.0);
                for seed in 1..=seeds {
                    let mut s = perf::standard_scene(profile, u);
                    s.collision.t_c = 1e-4;
                    s.drag.interval = dt;
                    s.drag.scheme = scheme;
                    s.run.t_end = t_end;
                    s.run.seed = seed;
                    let start = Instant::now();
                    let mut sim = Simulation::new(&s).expect("valid scene");
                    sim.run_to_end().expect("run");
                    wall += start.elapsed().as_secs_f64() / t_end;
                    q.push(sim.finish().steady.expect("steady state").q_sat);
                }
                let n = q.len() as f64;
                let mean = q.iter().sum::<f64>() / n;
                let var = q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
                let sem = (var / n).sqrt();
                println!(
                    "{}_u{u} {scheme:?} {dt} {seeds} {mean:.3} {sem:.3} {:.4}",
                    profile.name(),
                    wall / n
                );
            }
        }
    }
}
