//! Cost and saturated flux against the drag interval Δt_d and the kick scheme, over a few
//! seeds per scene (t_c = 1e-4, the quick sweep's value).
//!
//! `cargo run --release -p sediment-core --example dt_accuracy -- [t_end] [seeds]`
//! Prints one line per (scene, scheme, Δt_d): mean q_sat over seeds, its standard error from
//! the seed scatter, and wall seconds per simulated t0. The same seeds for every Δt_d.

use sediment_core::scenario::KickScheme;
use sediment_core::{perf, Profile};

fn main() {
    let mut args = std::env::args().skip(1);
    let t_end: f64 = args.next().map_or(20.0, |a| a.parse().expect("t_end"));
    let seeds: u64 = args.next().map_or(3, |a| a.parse().expect("seeds"));
    println!("scene scheme dt_d seeds q_mean q_sem wall_s_per_t0");
    for (profile, u) in [(Profile::Log, 10.0), (Profile::Parabolic, 1.5)] {
        for scheme in [KickScheme::Strang, KickScheme::Lie] {
            for dt in [0.04, 0.02, 0.01, 0.005] {
                let mut s = perf::standard_scene(profile, u);
                s.collision.t_c = 1e-4;
                s.drag.interval = dt;
                s.drag.scheme = scheme;
                s.run.t_end = t_end;
                let e = perf::ensemble_flux(&s, seeds).expect("runs");
                println!(
                    "{}_u{u} {scheme:?} {dt} {seeds} {:.3} {:.3} {:.4}",
                    profile.name(),
                    e.q_mean,
                    e.q_sem,
                    e.wall_seconds_per_sim_time
                );
            }
        }
    }
}
