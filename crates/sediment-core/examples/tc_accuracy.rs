//! Cost and saturated flux against the TC time t_c, over a few seeds per scene.
//!
//! `cargo run --release -p sediment-core --example tc_accuracy -- [t_end] [seeds] [scene]`
//! (scene: `log`, `parabolic` or both when absent)
//! Prints one line per run and a summary per (scene, t_c): mean q_sat over seeds, its
//! standard error from the seed scatter, and the mean wall seconds per simulated t0.

use sediment_core::{perf, Profile, Simulation};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let t_end: f64 = args.next().map_or(30.0, |a| a.parse().expect("t_end"));
    let seeds: u64 = args.next().map_or(4, |a| a.parse().expect("seeds"));
    let scenes = [
        (Profile::Log, 2.0),
        (Profile::Log, 10.0),
        (Profile::Parabolic, 0.5),
        (Profile::Parabolic, 1.5),
    ];
    let only = args.next();
    let scenes = scenes
        .into_iter()
        .filter(|(p, _)| only.as_deref().is_none_or(|o| o == p.name()));
    println!("scene t_c seeds q_mean q_sem wall_s_per_t0 events_per_t0");
    for (profile, u) in scenes {
        for t_c in [1e-4, 1e-5, 1e-6] {
            let (mut q, mut wall, mut events) = (Vec::new(), 0.0, 0.0);
            for seed in 1..=seeds {
                let mut s = perf::standard_scene(profile, u);
                s.collision.t_c = t_c;
                s.run.t_end = t_end;
                s.run.seed = seed;
                let start = Instant::now();
                let mut sim = Simulation::new(&s).expect("valid scene");
                sim.run_to_end().expect("run");
                wall += start.elapsed().as_secs_f64() / t_end;
                events += sim.counters().events() as f64 / t_end;
                let st = sim.finish().steady.expect("steady state");
                eprintln!(
                    "{} u*={u} t_c={t_c:e} seed={seed}: q_sat={:.3} ± {:.3}",
                    profile.name(),
                    st.q_sat,
                    st.q_sat_stderr
                );
                q.push(st.q_sat);
            }
            let n = q.len() as f64;
            let mean = q.iter().sum::<f64>() / n;
            let sem = (q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0) / n).sqrt();
            println!(
                "{}_u{u} {t_c:e} {seeds} {mean:.3} {sem:.3} {:.4} {:.0}",
                profile.name(),
                wall / n,
                events / n
            );
        }
    }
}
