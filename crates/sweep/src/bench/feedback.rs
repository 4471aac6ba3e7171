//! `sweep bench feedback`: what fluid feedback (`fluid.feedback`) costs, and how far its three
//! numerical knobs move the result.
//!
//! - Cost (the default): at three points of the standard scene under the production preset
//!   (log u* = 10, saltating; log u* = 2, creeping; parabolic u* = 0.5), one run with feedback
//!   off and one with it on per seed start from the same bed, warm up, then take turns
//!   window by window, so a change of machine load falls on both alike. Reports the median
//!   over windows of wall seconds per t0, and the events per t0: feedback changes the
//!   trajectory (it slows the fluid), so its cost is mostly the other physics it runs, and
//!   seconds per event shows the coupling's own overhead.
//! - `--numerics`: the update interval Δt_d (the column follows every kick), the response
//!   time T_f and the height resolution Δy, one at a time about the defaults, each against a
//!   reference: q and the fluid speed at the bed surface u_s, averaged over a steady window
//!   and over seeds, with their standard errors, and the wall seconds per t0.
//!
//! Prints figures; asserts nothing (the machine is shared). The study and its reading:
//! docs/notes/feedback-numerics.md; the figures: BENCHMARKS.md, *Fluid feedback*.

use crate::analyze::stats;
use crate::output;
use anyhow::Result;
use sediment_core::scenario::Feedback;
use sediment_core::surface::{bed_surface, Slabs};
use sediment_core::{Numerics, Profile, Scenario, Simulation};
use std::time::Instant;

/// Arguments of `sweep bench feedback`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep bench feedback                  # cost per t0, feedback off and on (about 2 minutes)
  sweep bench feedback --numerics       # run time against error of dt_d, T_f and dy (~30 min)
  sweep bench feedback --numerics --quick")]
pub struct FeedbackArgs {
    /// The numerics study instead of the cost.
    #[arg(long)]
    pub numerics: bool,
    /// A short form (fewer seeds, shorter runs): a smoke test of the command.
    #[arg(long)]
    pub quick: bool,
}

/// Runs the chosen study and prints its table.
pub fn run(a: &FeedbackArgs) -> Result<()> {
    if a.numerics {
        numerics(a.quick)
    } else {
        cost(a.quick)
    }
}

/// The standard scene under the production preset at one point, feedback on or off.
fn scene(profile: Profile, u_star: f64, feedback: bool, seed: u64) -> Scenario {
    let mut s = Numerics::Production.scenario();
    s.fluid.profile = profile;
    s.fluid.u_star = u_star;
    s.run.seed = seed;
    s.run.t_end = 1e5;
    s.fluid.feedback = feedback.then(Feedback::default);
    s
}

/// Steps `sim` until it has advanced `t0` (whole drag intervals).
fn advance(sim: &mut Simulation, t0: f64) -> Result<()> {
    let end = sim.time() + t0 - 1e-9;
    while sim.time() < end {
        sim.step()?;
    }
    Ok(())
}

fn median(v: &mut [f64]) -> f64 {
    crate::analyze::stats::median(v)
}

/// One window of `t0`: wall seconds per t0 and events per t0.
fn window(sim: &mut Simulation, t0: f64) -> Result<(f64, f64)> {
    let events = sim.counters().events();
    let start = Instant::now();
    advance(sim, t0)?;
    let wall = start.elapsed().as_secs_f64();
    Ok((wall / t0, (sim.counters().events() - events) as f64 / t0))
}

fn cost(quick: bool) -> Result<()> {
    let (seeds, warmup, windows, length) = if quick {
        (1, 1.0, 2, 0.5)
    } else {
        (3, 15.0, 4, 2.0)
    };
    output::line(&format!(
        "# fluid feedback cost: standard scene, production preset, {seeds} seed(s), warm-up \
         {warmup} t0, {windows} alternating windows of {length} t0 (median over windows)"
    ));
    output::line(
        "profile    u*   s/t0 off  s/t0 on  on/off   events/t0 off  events/t0 on   us/event off  us/event on",
    );
    // Saltating with feedback on (log 10, parabolic 10), creeping with it on (log 5: 99 % of
    // q creeps at rho_f/rho_p = 0.168, docs/results.md, Fluid feedback), and two points where
    // the fed-back bed rests (log 2, parabolic 0.5): what the coupling costs over a sleeping bed.
    for (profile, u_star) in [
        (Profile::Log, 10.0),
        (Profile::Log, 5.0),
        (Profile::Log, 2.0),
        (Profile::Parabolic, 10.0),
        (Profile::Parabolic, 0.5),
    ] {
        let (mut off_s, mut on_s, mut off_e, mut on_e) = (vec![], vec![], vec![], vec![]);
        for seed in 0..seeds {
            let mut off = Simulation::new(&scene(profile, u_star, false, 17 + seed))?;
            let mut on = Simulation::new(&scene(profile, u_star, true, 17 + seed))?;
            advance(&mut off, warmup)?;
            advance(&mut on, warmup)?;
            for _ in 0..windows {
                let (s, e) = window(&mut off, length)?;
                off_s.push(s);
                off_e.push(e);
                let (s, e) = window(&mut on, length)?;
                on_s.push(s);
                on_e.push(e);
            }
        }
        let (so, sn) = (median(&mut off_s), median(&mut on_s));
        let (eo, en) = (median(&mut off_e), median(&mut on_e));
        output::line(&format!(
            "{:<9} {:>4}  {so:>8.4}  {sn:>8.4}  {:>6.2}   {eo:>13.0}  {en:>12.0}   {:>12.3}  {:>11.3}",
            profile.name(),
            u_star,
            sn / so,
            1e6 * so / eo,
            1e6 * sn / en,
        ));
    }
    Ok(())
}

/// One setting of the three knobs.
#[derive(Debug, Clone, Copy)]
struct Knobs {
    dt_drag: f64,
    t_f: f64,
    dy: f64,
}

const DEFAULTS: Knobs = Knobs {
    dt_drag: 0.01,
    t_f: sediment_core::scenario::DEFAULT_RESPONSE_TIME,
    dy: sediment_core::scenario::DEFAULT_RESOLUTION,
};

/// q, u_s (time means over the window) and wall seconds per t0 of one run.
fn measure(
    profile: Profile,
    u_star: f64,
    k: Knobs,
    seed: u64,
    t_start: f64,
    t_end: f64,
) -> Result<(f64, f64, f64)> {
    let mut s = scene(profile, u_star, true, seed);
    s.drag.interval = k.dt_drag;
    let f = s.fluid.feedback.as_mut().expect("on");
    f.response_time = k.t_f;
    f.resolution = k.dy;
    s.run.t_end = t_end;
    s.validate()?;
    let d_min = s.grains.d_small.min(s.grains.d_large);
    let slabs = Slabs::new(s.domain.width, s.domain.height, d_min, s.mean_diameter());
    let start = Instant::now();
    let mut sim = Simulation::new(&s)?;
    advance(&mut sim, t_start)?;
    let (mut q, mut u_s, mut scratch) = (vec![], vec![], vec![]);
    // Read every 0.1 t0 (the sample interval), whatever Δt_d.
    let every = 0.1;
    while sim.time() < t_end - 1e-9 {
        advance(&mut sim, every)?;
        let g = sim.grains();
        q.push(g.grains.iter().map(|g| g.vx).sum::<f64>() / s.domain.width);
        let y_s = bed_surface(g, sim.time(), s.gravity, slabs, 0.5, &mut scratch);
        u_s.push(sim.fluid_velocity(y_s));
    }
    let wall = start.elapsed().as_secs_f64() / t_end;
    Ok((stats::mean(&q), stats::mean(&u_s), wall))
}

fn numerics(quick: bool) -> Result<()> {
    let (seeds, t_start, t_end) = if quick {
        (1, 1.0, 2.0)
    } else {
        (6, 20.0, 50.0)
    };
    let (profile, u_star) = (Profile::Log, 10.0);
    output::line(&format!(
        "# fluid feedback numerics: standard scene, production preset, {} u* = {u_star}, \
         {seeds} seeds, q and u_s = u_f(bed surface, phi = phi_int/2) averaged over \
         [{t_start}, {t_end}] t0 every 0.1 t0; mean +- standard error over seeds",
        profile.name()
    ));
    let d = DEFAULTS;
    let mut settings: Vec<(&str, Knobs)> = vec![(
        "reference dt_d",
        Knobs {
            dt_drag: 0.0025,
            ..d
        },
    )];
    for dt in [0.04, 0.02, 0.01, 0.005] {
        settings.push(("dt_d", Knobs { dt_drag: dt, ..d }));
    }
    settings.push(("reference dy", Knobs { dy: 0.0125, ..d }));
    for dy in [0.4, 0.2, 0.1, 0.025] {
        settings.push(("dy", Knobs { dy, ..d }));
    }
    for t_f in [0.1, 0.25, 0.5, 2.0, 4.0] {
        settings.push(("T_f", Knobs { t_f, ..d }));
    }
    output::line("knob            dt_d     T_f      dy      q               u_s            s/t0");
    for (name, k) in settings {
        let (mut q, mut u, mut w) = (vec![], vec![], vec![]);
        for seed in 0..seeds {
            let (a, b, c) = measure(profile, u_star, k, 101 + seed, t_start, t_end)?;
            q.push(a);
            u.push(b);
            w.push(c);
        }
        let (q, u) = (stats::mean_sem(&q), stats::mean_sem(&u));
        output::line(&format!(
            "{name:<14} {:>6} {:>6} {:>7}   {:>7.2} +- {:<5.2}  {:>6.3} +- {:<6.3}  {:.4}",
            k.dt_drag,
            k.t_f,
            k.dy,
            q.mean,
            q.sem,
            u.mean,
            u.sem,
            median(&mut w)
        ));
    }
    Ok(())
}
