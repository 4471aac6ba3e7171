//! Measurements of the engine's speed: the elastic-gas collision rate, the cost of the
//! standard scene, how that cost grows with N, and timed whole runs with their observables
//! at several lengths (the accuracy benchmark's unit of work).
//!
//! Owns the benchmark scenes and the timing loops that `cargo bench` and `sweep bench`
//! share, returning plain figures. It reads the wall clock but prints nothing and writes no
//! file; assertions on speed belong nowhere (machines are shared and noisy).

use crate::output::RunOutput;
use crate::scenario::{DragLawChoice, InitialState, Profile, Scenario};
use crate::simulation::{SimError, Simulation};
use serde::Serialize;
use std::time::Instant;

/// An elastic gas of `n` equal unit disks at packing fraction `phi` in a square box (centres
/// accessible over width × (height − d)): no gravity, no drag, r = 1. Sync points every
/// `dt` t0.
pub fn elastic_gas_scenario(n: u32, phi: f64, dt: f64) -> Scenario {
    let mut s = Scenario::default();
    let d = 1.0;
    let side = (n as f64 * std::f64::consts::PI * d * d / 4.0 / phi).sqrt();
    s.domain.width = side;
    s.domain.height = side + d;
    s.grains.d_small = d;
    s.grains.d_large = d;
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n, speed: 1.0 };
    s.gravity = 0.0;
    s.collision.restitution = 1.0;
    s.drag.law = DragLawChoice::None;
    s.drag.interval = dt;
    s.run.t_end = crate::scenario::MAX_T_END;
    s.run.sample_interval = dt;
    s.observe.flux = false;
    s.observe.energy = false;
    s.observe.pdf = None;
    s.observe.profiles = None;
    s.observe.regimes = None;
    s.observe.segregation = false;
    s
}

/// Collision rate of the elastic gas.
#[derive(Debug, Clone, Serialize)]
pub struct GasRate {
    /// Number of disks.
    pub n: u32,
    /// Packing fraction.
    pub packing_fraction: f64,
    /// Collisions timed.
    pub collisions: u64,
    /// Wall time of the timed part (s).
    pub wall_seconds: f64,
    /// Collisions per wall second (one core).
    pub collisions_per_second: f64,
    /// Events (collisions, wall contacts, cell crossings, stale entries) per wall second.
    pub events_per_second: f64,
    /// Cell crossings per collision.
    pub crossings_per_collision: f64,
    /// Stale queue entries per collision.
    pub stale_per_collision: f64,
}

/// Times `collisions` collisions of the elastic gas after `n` collisions of melting.
pub fn elastic_gas_rate(n: u32, phi: f64, collisions: u64) -> Result<GasRate, SimError> {
    let s = elastic_gas_scenario(n, phi, 100.0);
    let mut sim = Simulation::new(&s)?;
    while sim.counters().pair_collisions < n as u64 {
        sim.step()?;
    }
    let before = *sim.counters();
    let (c0, e0) = (before.pair_collisions, before.events());
    let start = Instant::now();
    while sim.counters().pair_collisions < c0 + collisions {
        sim.step()?;
    }
    let wall = start.elapsed().as_secs_f64();
    let after = *sim.counters();
    let c = after.pair_collisions - c0;
    let per_collision = |n: u64| n as f64 / c as f64;
    Ok(GasRate {
        n,
        packing_fraction: phi,
        collisions: c,
        wall_seconds: wall,
        collisions_per_second: c as f64 / wall,
        events_per_second: (after.events() - e0) as f64 / wall,
        crossings_per_collision: per_collision(after.cell_crossings - before.cell_crossings),
        stale_per_collision: per_collision(after.stale_events - before.stale_events),
    })
}

/// The standard scene (docs/model.md defaults, L = 32, six layers) at a profile and u*.
pub fn standard_scene(profile: Profile, u_star: f64) -> Scenario {
    let mut s = Scenario::default();
    s.fluid.profile = profile;
    s.fluid.u_star = u_star;
    s.run.t_end = crate::scenario::MAX_T_END;
    s
}

/// Cost of a scene over a window of simulated time.
#[derive(Debug, Clone, Serialize)]
pub struct SceneRate {
    /// Profile name.
    pub profile: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Drag law name.
    pub drag_law: String,
    /// TC time in force.
    pub t_c: f64,
    /// Number of grains.
    pub n_grains: usize,
    /// Simulated time before the timed window (t0).
    pub warmup: f64,
    /// Simulated time timed (t0).
    pub sim_time: f64,
    /// Wall time of the window (s).
    pub wall_seconds: f64,
    /// Simulated t0 per wall second.
    pub sim_time_per_wall_second: f64,
    /// Events per simulated t0.
    pub events_per_sim_time: f64,
}

/// Runs `warmup` t0 untimed, then times up to `window` t0 or `wall_budget` seconds,
/// whichever ends first.
pub fn scene_rate(
    s: &Scenario,
    warmup: f64,
    window: f64,
    wall_budget: f64,
) -> Result<SceneRate, SimError> {
    let mut sim = Simulation::new(s)?;
    while sim.time() < warmup {
        sim.step()?;
    }
    let (t0, e0) = (sim.time(), sim.counters().events());
    let start = Instant::now();
    while sim.time() < t0 + window && start.elapsed().as_secs_f64() < wall_budget {
        sim.step()?;
    }
    let wall = start.elapsed().as_secs_f64();
    let dt = sim.time() - t0;
    Ok(SceneRate {
        profile: s.fluid.profile.name().to_string(),
        u_star: s.fluid.u_star,
        drag_law: format!("{:?}", s.drag_law()).to_lowercase(),
        t_c: s.collision.t_c,
        n_grains: sim.n_grains(),
        warmup: t0,
        sim_time: dt,
        wall_seconds: wall,
        sim_time_per_wall_second: dt / wall,
        events_per_sim_time: (sim.counters().events() - e0) as f64 / dt,
    })
}

/// Saturated flux of one scene over several seeds, with its cost.
#[derive(Debug, Clone, Serialize)]
pub struct EnsembleFlux {
    /// Seeds run (1 ..= seeds).
    pub seeds: u64,
    /// Mean over seeds of the saturated flux.
    pub q_mean: f64,
    /// Standard error of that mean from the seed scatter.
    pub q_sem: f64,
    /// Mean wall seconds per simulated t0, whole runs from the initial state.
    pub wall_seconds_per_sim_time: f64,
    /// Mean events per simulated t0.
    pub events_per_sim_time: f64,
}

/// Runs `s` to its end with seeds 1 ..= `seeds` (≥ 2) and summarises the saturated flux.
/// Fails if a run errs or has no steady state.
pub fn ensemble_flux(s: &Scenario, seeds: u64) -> Result<EnsembleFlux, SimError> {
    let (mut q, mut wall, mut events) = (Vec::new(), 0.0, 0.0);
    for seed in 1..=seeds {
        let mut s = s.clone();
        s.run.seed = seed;
        let start = Instant::now();
        let mut sim = Simulation::new(&s)?;
        sim.run_to_end()?;
        wall += start.elapsed().as_secs_f64() / s.run.t_end;
        events += sim.counters().events() as f64 / s.run.t_end;
        let steady = sim.finish().steady.ok_or_else(|| SimError::Numerical {
            t: s.run.t_end,
            what: "no steady state in the flux series".into(),
        })?;
        q.push(steady.q_sat);
    }
    let n = q.len() as f64;
    let mean = q.iter().sum::<f64>() / n;
    let var = q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    Ok(EnsembleFlux {
        seeds,
        q_mean: mean,
        q_sem: (var / n).sqrt(),
        wall_seconds_per_sim_time: wall / n,
        events_per_sim_time: events / n,
    })
}

/// What a run would have handed back had it ended at `t_end`, with the time spent getting
/// there.
#[derive(Debug, Clone)]
pub struct TimedOutput {
    /// The length this output stands for (t0).
    pub t_end: f64,
    /// Wall seconds from building the simulation to reaching `t_end` (the analyses of
    /// earlier outputs are not counted).
    pub wall_seconds: f64,
    /// The same span on the caller's second clock (see [`run_to_lengths`]).
    pub cpu_seconds: f64,
    /// Events popped up to `t_end`.
    pub events: u64,
    /// Steady state, PDF and the rest, as [`Simulation::finish`] returns them at `t_end`.
    pub output: RunOutput,
}

/// Wall clock and a second clock read at the same instants.
struct Stopwatch {
    cpu: fn() -> f64,
    wall: f64,
    cpu_spent: f64,
}

impl Stopwatch {
    fn time<T>(&mut self, f: impl FnOnce() -> T) -> T {
        let (start, c0) = (Instant::now(), (self.cpu)());
        let out = f();
        self.cpu_spent += (self.cpu)() - c0;
        self.wall += start.elapsed().as_secs_f64();
        out
    }
}

/// Runs `s` once to the largest of `t_ends` and returns, for each of them in ascending
/// order, what a run of that length would have produced: the simulation is cloned and
/// finished at each intermediate length. This equals a separate run with `run.t_end` set
/// to that length up to round-off in the last sync time (a run ending at T syncs exactly at
/// T, a longer one at k·Δt_d). Lengths are clamped to sync points by the engine as usual.
///
/// `cpu` is a second clock in seconds (any origin), read where the wall clock is: the
/// calling thread's CPU time, which a shared machine does not inflate. The engine has no
/// such clock of its own (it needs the operating system); pass `|| 0.0` for none.
pub fn run_to_lengths(
    s: &Scenario,
    t_ends: &[f64],
    cpu: fn() -> f64,
) -> Result<Vec<TimedOutput>, SimError> {
    let mut lengths: Vec<f64> = t_ends.to_vec();
    lengths.sort_by(f64::total_cmp);
    lengths.dedup();
    let Some(&longest) = lengths.last() else {
        return Ok(Vec::new());
    };
    let mut s = s.clone();
    s.run.t_end = longest;
    let mut clock = Stopwatch {
        cpu,
        wall: 0.0,
        cpu_spent: 0.0,
    };
    let mut sim = clock.time(|| Simulation::new(&s))?;
    let mut out = Vec::with_capacity(lengths.len());
    // A length within a thousandth of a drag interval of a sync point ends there.
    let tol = 1e-3 * s.drag.interval;
    for &t_end in &lengths {
        clock.time(|| -> Result<(), SimError> {
            while sim.time() < t_end - tol && !sim.is_finished() {
                sim.step()?;
            }
            Ok(())
        })?;
        out.push(TimedOutput {
            t_end,
            wall_seconds: clock.wall,
            cpu_seconds: clock.cpu_spent,
            events: sim.counters().events(),
            output: sim.clone().finish(),
        });
    }
    Ok(out)
}

/// Least-squares slope of ln y against ln x: the exponent of a power law.
pub fn power_law_exponent(x: &[f64], y: &[f64]) -> f64 {
    let lx: Vec<f64> = x.iter().map(|v| v.ln()).collect();
    let ly: Vec<f64> = y.iter().map(|v| v.ln()).collect();
    let n = lx.len() as f64;
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let num: f64 = lx.iter().zip(&ly).map(|(a, b)| (a - mx) * (b - my)).sum();
    let den: f64 = lx.iter().map(|a| (a - mx) * (a - mx)).sum();
    num / den
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outputs_at_shorter_lengths_match_runs_of_those_lengths() {
        let mut s = standard_scene(Profile::Parabolic, 1.0);
        s.domain.width = 6.0;
        s.grains.init = InitialState::Bed {
            layers: 2,
            speed: 0.01,
        };
        s.collision.t_c = 1e-4;
        s.steady.mser_batch = 2;
        s.steady.batches = 4;
        let outs = run_to_lengths(&s, &[1.5, 0.8], || 0.0).unwrap();
        assert_eq!(outs.len(), 2);
        assert!(outs[0].t_end == 0.8 && outs[1].t_end == 1.5);
        assert!(outs[0].events < outs[1].events);
        for o in &outs {
            let mut alone = s.clone();
            alone.run.t_end = o.t_end;
            let mut sim = Simulation::new(&alone).unwrap();
            sim.run_to_end().unwrap();
            assert_eq!(sim.counters().events(), o.events);
            let alone = sim.finish();
            let (a, b) = (alone.steady.unwrap(), o.output.steady.clone().unwrap());
            assert_eq!(a.first_steady_sample, b.first_steady_sample);
            assert!((a.q_sat - b.q_sat).abs() <= 1e-12 * a.q_sat.abs().max(1.0));
            let (pa, pb) = (alone.pdf.unwrap(), o.output.pdf.clone().unwrap());
            assert_eq!(pa.samples, pb.samples);
            for (x, y) in pa.density.iter().zip(&pb.density) {
                assert!((x - y).abs() <= 1e-12 * x.abs().max(1.0));
            }
        }
    }

    #[test]
    fn power_law_exponent_recovers_the_power() {
        let x = [1.0, 2.0, 4.0, 8.0];
        let y: Vec<f64> = x.iter().map(|v: &f64| 3.0 * v.powf(1.3)).collect();
        assert!((power_law_exponent(&x, &y) - 1.3).abs() < 1e-12);
    }
}
