//! Cost and saturated flux against the TC time t_c, over a few seeds per scene.
//!
//! `cargo run --release -p sediment-core --example tc_accuracy -- [t_end] [seeds] [profile]`
//! (profile: `log` or `parabolic`; both when absent). Prints one line per (scene, t_c): mean
//! q_sat over seeds, its standard error from the seed scatter, wall seconds and events per
//! simulated t0.

use sediment_core::{perf, Profile};

fn main() {
    let mut args = std::env::args().skip(1);
    let t_end: f64 = args.next().map_or(20.0, |a| a.parse().expect("t_end"));
    let seeds: u64 = args.next().map_or(3, |a| a.parse().expect("seeds"));
    let only = args.next();
    let scenes = [
        (Profile::Log, 2.0),
        (Profile::Log, 10.0),
        (Profile::Parabolic, 0.5),
        (Profile::Parabolic, 1.5),
    ];
    println!("scene t_c seeds q_mean q_sem wall_s_per_t0 events_per_t0");
    for (profile, u) in scenes {
        if only.as_deref().is_some_and(|o| o != profile.name()) {
            continue;
        }
        for t_c in [1e-4, 1e-5, 1e-6] {
            let mut s = perf::standard_scene(profile, u);
            s.collision.t_c = t_c;
            s.run.t_end = t_end;
            let e = perf::ensemble_flux(&s, seeds).expect("runs");
            println!(
                "{}_u{u} {t_c:e} {seeds} {:.3} {:.3} {:.4} {:.0}",
                profile.name(),
                e.q_mean,
                e.q_sem,
                e.wall_seconds_per_sim_time,
                e.events_per_sim_time
            );
        }
    }
}
