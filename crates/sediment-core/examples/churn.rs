//! Sleep/wake churn of the stillness policy in a moving bed (issue #11).
//!
//! `churn PROFILE U SEED T_END [WAKE_SPEED|off]` runs the speed table's scene (standard
//! scene, t_c = 1e-5, Auto drag law) under the stillness policy at its defaults (1 t0
//! window, sleeping amid stillness, 0.01 l0/t0 bounce floor; `off`: no sleeping;
//! WAKE_SPEED sets `sleep.wake.speed`) and prints, every 0.5 t0, events per t0, sleepers,
//! falls asleep and wakes; at the end, how long sleeps lasted before a wake, and, after
//! t = 2, the events per awake grain by height band and for awake grains touching a sleeper
//! or not (a pair event counts for both grains), and the events split by how long ago their
//! grain was last woken. The `still` switch of the runs in docs/notes/sleeping.md is gone:
//! sleeping amid stillness is no longer optional, and their bounce floor was 0 where the
//! policy's default is 0.01.
//!
//! ```text
//! cargo build --release -p sediment-core --example churn
//! target/release/examples/churn parabolic 0.1 2 8          # docs/notes/sleeping.md, Sleeping amid stillness
//! target/release/examples/churn parabolic 0.1 2 8 off
//! ```
use sediment_core::scenario::{Sleep, SleepPolicy};
use sediment_core::Simulation;

#[path = "support/per_grain.rs"]
mod per_grain;
#[path = "support/scene_args.rs"]
mod scene_args;
use per_grain::PerGrain;
use scene_args::standard_scene_from;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let seed: u64 = a[3].parse().unwrap();
    let t_end: f64 = a[4].parse().unwrap();
    let mut s = standard_scene_from(&a[1], &a[2]);
    s.observe.pdf = None;
    s.observe.profiles = None;
    s.run.seed = seed;
    s.run.t_end = t_end;
    s.sleep = Sleep::stillness_default();
    if a.get(5).is_some_and(|w| w == "off") {
        s.sleep.policy = SleepPolicy::Off;
    }
    if let Some(w) = a.get(5).and_then(|w| w.parse().ok()) {
        s.sleep.wake.speed = w;
    }
    let mut sim = Simulation::new(&s).unwrap();
    let n = sim.n_grains();
    let mut tally = PerGrain(vec![0; n]);
    // Per grain: time it last fell asleep, time it was last woken.
    let mut slept_at = vec![f64::NAN; n];
    let mut woke_at = vec![f64::NEG_INFINITY; n];
    let mut was = vec![false; n];
    let mut sleep_lengths = Vec::new();
    // events by age since last wake: <0.1, <1, <5, never woken / older
    let mut by_age = [0u64; 4];
    // Per height band of 0.5 l0 (after t = 2): events and awake grain-polls.
    let (mut band_ev, mut band_awake, mut band_all) =
        (vec![0u64; 40], vec![0u64; 40], vec![0u64; 40]);
    // Awake grains touching a sleeper, and not: events and grain-polls.
    let mut touch = [(0u64, 0u64); 2];
    let (mut next_poll, mut next_print) = (0.01, 0.5);
    let mut last = *sim.counters();
    while !sim.is_finished() {
        sim.step_with(&mut tally).unwrap();
        let t = sim.time();
        if t >= next_poll {
            next_poll += 0.01;
            for (i, g) in sim.grains().grains.iter().enumerate() {
                let age = t - woke_at[i];
                let k = if age < 0.1 {
                    0
                } else if age < 1.0 {
                    1
                } else if age < 5.0 {
                    2
                } else {
                    3
                };
                by_age[k] += tally.0[i];
                if t > 2.0 {
                    let b = ((g.y / 0.5) as usize).min(39);
                    band_ev[b] += tally.0[i];
                    band_all[b] += 1;
                    if !g.asleep {
                        band_awake[b] += 1;
                        let near = sim.grains().grains.iter().any(|h| {
                            h.asleep
                                && sediment_core::collision::surface_gap(g, h, s.domain.width)
                                    < 0.01
                        });
                        let e = &mut touch[near as usize];
                        e.0 += tally.0[i];
                        e.1 += 1;
                    }
                }
                tally.0[i] = 0;
                if g.asleep && !was[i] {
                    slept_at[i] = t;
                } else if !g.asleep && was[i] {
                    sleep_lengths.push(t - slept_at[i]);
                    woke_at[i] = t;
                }
                was[i] = g.asleep;
            }
        }
        if t >= next_print {
            next_print += 0.5;
            let c = *sim.counters();
            let asleep = sim.grains().grains.iter().filter(|g| g.asleep).count();
            println!(
                "t {t:6.2} events/t0 {:10.3e} asleep {asleep:4}/{n} falls {:5} wakes {:5} bounces/t0 {:9.3e}",
                (c.events() - last.events()) as f64 / 0.5,
                c.falls_asleep - last.falls_asleep,
                c.wakes - last.wakes,
                (c.sleeper_bounces - last.sleeper_bounces) as f64 / 0.5,
            );
            last = c;
        }
    }
    sleep_lengths.sort_by(f64::total_cmp);
    let q = |f: f64| {
        sleep_lengths
            .get(((sleep_lengths.len() as f64 - 1.0) * f) as usize)
            .copied()
            .unwrap_or(f64::NAN)
    };
    println!(
        "sleeps ended by a wake: {} (quartiles {:.2} {:.2} {:.2} t0; under 0.1 t0: {}; under 1 t0: {})",
        sleep_lengths.len(),
        q(0.25),
        q(0.5),
        q(0.75),
        sleep_lengths.iter().filter(|&&l| l < 0.1).count(),
        sleep_lengths.iter().filter(|&&l| l < 1.0).count()
    );
    for b in 0..40 {
        if band_all[b] > 0 {
            println!(
                "band y {:4.1}-{:4.1}: grains {:6.1} awake {:6.1} events/t0 {:10.3e} per awake grain {:10.3e}",
                b as f64 * 0.5,
                b as f64 * 0.5 + 0.5,
                band_all[b] as f64 / ((t_end - 2.0) * 100.0),
                band_awake[b] as f64 / ((t_end - 2.0) * 100.0),
                band_ev[b] as f64 / (t_end - 2.0),
                band_ev[b] as f64 / (band_awake[b].max(1) as f64 * 0.01)
            );
        }
    }
    for (k, name) in ["awake, touching no sleeper", "awake, touching a sleeper"]
        .iter()
        .enumerate()
    {
        println!(
            "{name}: {:.1} grains, {:.3e} events per grain per t0",
            touch[k].1 as f64 / ((t_end - 2.0) * 100.0),
            touch[k].0 as f64 / (touch[k].1.max(1) as f64 * 0.01)
        );
    }
    let total: u64 = by_age.iter().sum();
    println!(
        "grain events by time since last woken: <0.1 t0 {:.3}, 0.1-1 {:.3}, 1-5 {:.3}, older/never {:.3} (of {total})",
        by_age[0] as f64 / total as f64,
        by_age[1] as f64 / total as f64,
        by_age[2] as f64 / total as f64,
        by_age[3] as f64 / total as f64
    );
}
