//! `sweep diagnose events`: where a bed spends its events, and which of its grains move
//! (issue #11; docs/notes/sleeping.md, *Where a resting bed spends its events*, and
//! docs/results.md on the interval-mean flux).
//!
//! Runs the scene for `--warmup` t0, then over `--window` t0 measures the thread CPU
//! seconds and the events per t0; the share of contacts and of q by height (bins of
//! 0.5 l0, a contact counted at its first grain, [`Contact::first`]: a pair's queue
//! owner, the flyer at a sleeper); by starting height, how many grains stayed within 0.01 l0 of where the window
//! began; and the window's flux four ways: from the grains' displacements, from the flux
//! observer's samples, from Σ v_x just before each sync point and half-way between them.
//! The events of grains that stay still bound what any scheme that leaves moving grains
//! exact can save.

use super::scene::{self, non_negative, positive, SceneArgs};
use crate::bench::accuracy::measure::thread_cpu_seconds;
use crate::output;
use anyhow::Result;
use sediment_core::{Contact, Counters, EventHandler, Scenario, Simulation};
use serde::Serialize;
use std::ops::ControlFlow;

/// Height bins of 0.5 l0; the last one takes everything above.
const BIN: f64 = 0.5;
const BINS: usize = 16;
/// A grain that moved less than this (l0) over the window stayed still.
const STILL: f64 = 0.01;

/// Arguments of `sweep diagnose events`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep diagnose events --profile log --u-star 1.25 --warmup 8 --window 4
  sweep diagnose events --profile parabolic --u-star 0.1 --set 'sleep.policy={\"stillness\":{}}'
  sweep diagnose events --u-star 1 --set observe.flux_velocity=instant --json")]
pub struct EventsArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated t0 run before the window.
    #[arg(long, default_value_t = 8.0, allow_negative_numbers = true)]
    pub warmup: f64,
    /// Simulated t0 measured.
    #[arg(long, default_value_t = 4.0, allow_negative_numbers = true)]
    pub window: f64,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// What the window measured.
#[derive(Debug, Serialize)]
pub struct EventsReport {
    /// Profile, u*, seed, t_c, box width.
    pub scene: String,
    pub n_grains: usize,
    /// Where the window began and how long it lasted (t0).
    pub warmup: f64,
    pub window: f64,
    /// Thread CPU seconds per simulated t0 over the window.
    pub cpu_per_t0: f64,
    /// Every event popped (contacts, cell crossings, stale entries) per t0; then by kind.
    pub events_per_t0: f64,
    pub pairs_per_t0: f64,
    pub tc_elastic_per_t0: f64,
    pub plate_per_t0: f64,
    pub sleeper_bounces_per_t0: f64,
    pub asleep_end: usize,
    /// Per height bin, from y = 0 up.
    pub bins: Vec<HeightBin>,
    pub flux: FluxReadings,
}

/// One height bin of 0.5 l0.
#[derive(Debug, Serialize)]
pub struct HeightBin {
    pub y_low: f64,
    /// Share of the window's contacts whose first grain was in the bin.
    pub event_share: f64,
    /// Mean over sync points of Σ v_x / L of the grains in the bin.
    pub q: f64,
    /// Grains that started the window in the bin, how many stayed still, their mean |d|.
    pub grains: u32,
    pub still: u32,
    pub mean_displacement: f64,
}

/// The window's flux, four ways.
#[derive(Debug, Serialize)]
pub struct FluxReadings {
    /// Σ over grains of the x displacement / (L · window).
    pub from_displacements: f64,
    /// Mean of the flux observer's samples in the window (`observe.flux_velocity`), and
    /// how many.
    pub observer: f64,
    pub observer_samples: usize,
    /// Mean of Σ v_x / L just before each sync point's kick.
    pub before_kicks: f64,
    /// Mean of Σ v_x / L half-way between sync points.
    pub mid_interval: f64,
}

/// Contacts by height, and q at and half-way between the sync points.
struct Tally {
    width: f64,
    events: [u64; BINS],
    q_bins: [f64; BINS],
    q_sum: f64,
    syncs: u64,
    dt_drag: f64,
    next_mid: f64,
    mid_sum: f64,
    mids: u64,
}

fn bin(y: f64) -> usize {
    ((y / BIN).max(0.0) as usize).min(BINS - 1)
}

impl Tally {
    /// Nothing counted yet, for a window from `t0` on.
    fn new(s: &Scenario, t0: f64) -> Tally {
        Tally {
            width: s.domain.width,
            events: [0; BINS],
            q_bins: [0.0; BINS],
            q_sum: 0.0,
            syncs: 0,
            dt_drag: s.drag.interval,
            next_mid: t0 + 0.5 * s.drag.interval,
            mid_sum: 0.0,
            mids: 0,
        }
    }

    /// Σ v_x / L at every mid-interval instant up to `t` (x velocities are constant between
    /// events, so the state before the event at `t` is the state at those instants).
    fn mid_samples(&mut self, sim: &Simulation, t: f64) {
        while self.next_mid <= t {
            self.mid_sum += sim.grains().momentum_x() / self.width;
            self.mids += 1;
            self.next_mid += self.dt_drag;
        }
    }
}

impl EventHandler for Tally {
    fn before_event(&mut self, sim: &Simulation, t: f64, e: Option<Contact>) -> ControlFlow<()> {
        self.mid_samples(sim, t);
        if let Some(c) = e {
            self.events[bin(sim.grains().grains[c.first()].y)] += 1;
        }
        ControlFlow::Continue(())
    }

    fn before_sync(&mut self, sim: &Simulation, t: f64) {
        self.mid_samples(sim, t);
        self.q_sum += sim.grains().momentum_x() / self.width;
        self.syncs += 1;
        for g in &sim.grains().grains {
            self.q_bins[bin(g.y)] += g.vx / self.width;
        }
    }
}

/// Runs the diagnostic and prints its report.
pub fn run(a: &EventsArgs) -> Result<()> {
    let report = measure(a)?;
    if a.json {
        output::json(&report);
    } else {
        output::text(&text(&report));
    }
    Ok(())
}

/// The counters, the CPU clock and the time where the window began.
struct Start {
    t0: f64,
    counters: Counters,
    cpu: f64,
}

fn measure(a: &EventsArgs) -> Result<EventsReport> {
    let warmup = non_negative("warmup", a.warmup)?;
    let window = positive("window", a.window)?;
    let s = scene::scenario(&a.scene, warmup + window, &[])?;
    let mut sim = Simulation::new(&s)?;
    while sim.time() < warmup - 1e-9 && !sim.is_finished() {
        sim.step()?;
    }
    let start = Start {
        t0: sim.time(),
        counters: *sim.counters(),
        cpu: thread_cpu_seconds(),
    };
    let (mut tally, mut track) = (Tally::new(&s, start.t0), Track::new(&sim));
    while !sim.is_finished() {
        sim.step_with(&mut tally)?;
        track.update(&sim);
    }
    let dt = sim.time() - start.t0;
    anyhow::ensure!(
        dt > 0.0,
        "the run ended at t = {} before the window began (--warmup {warmup})",
        start.t0
    );
    let cpu_per_t0 = (thread_cpu_seconds() - start.cpu) / dt;
    let asleep_end = sim.grains().grains.iter().filter(|g| g.asleep).count();
    let moved = Moved::measure(&sim, &track);
    let c = *sim.counters();
    let out = sim.finish();
    let (observer, observer_samples) = observer_mean(&out, start.t0);
    let c0 = start.counters;
    let rate = |now: u64, before: u64| (now - before) as f64 / dt;
    Ok(EventsReport {
        scene: scene::label(&s),
        n_grains: out.n_grains,
        warmup: start.t0,
        window: dt,
        cpu_per_t0,
        events_per_t0: rate(c.events(), c0.events()),
        pairs_per_t0: rate(c.pair_collisions, c0.pair_collisions),
        tc_elastic_per_t0: rate(c.tc_elastic, c0.tc_elastic),
        plate_per_t0: rate(c.plate_contacts, c0.plate_contacts),
        sleeper_bounces_per_t0: rate(c.sleeper_bounces, c0.sleeper_bounces),
        asleep_end,
        bins: bins(&tally, &moved),
        flux: FluxReadings {
            from_displacements: moved.sum_dx / (s.domain.width * dt),
            observer,
            observer_samples,
            before_kicks: tally.q_sum / tally.syncs as f64,
            mid_interval: tally.mid_sum / tally.mids as f64,
        },
    })
}

/// Each grain's start and its x displacement, unwrapped sync point by sync point (a grain
/// moves far less than half the box in one drag interval).
struct Track {
    start: Vec<(f64, f64)>,
    last_x: Vec<f64>,
    dx: Vec<f64>,
}

impl Track {
    fn new(sim: &Simulation) -> Track {
        let g = &sim.grains().grains;
        Track {
            start: g.iter().map(|g| (g.x, g.y)).collect(),
            last_x: g.iter().map(|g| g.x).collect(),
            dx: vec![0.0; g.len()],
        }
    }

    /// At a sync point (every grain's clock at the simulation's time).
    fn update(&mut self, sim: &Simulation) {
        let l = sim.scenario().domain.width;
        for (i, g) in sim.grains().grains.iter().enumerate() {
            self.dx[i] += (g.x - self.last_x[i] + 0.5 * l).rem_euclid(l) - 0.5 * l;
            self.last_x[i] = g.x;
        }
    }
}

/// Per start-height bin: grains, still grains, Σ |d|; and Σ dx over all grains.
struct Moved {
    n: [u32; BINS],
    still: [u32; BINS],
    dist: [f64; BINS],
    sum_dx: f64,
}

impl Moved {
    fn measure(sim: &Simulation, track: &Track) -> Moved {
        let mut m = Moved {
            n: [0; BINS],
            still: [0; BINS],
            dist: [0.0; BINS],
            sum_dx: 0.0,
        };
        for (i, g) in sim.grains().grains.iter().enumerate() {
            let (dx, y0) = (track.dx[i], track.start[i].1);
            let d = dx.hypot(g.y - y0);
            let b = bin(y0);
            m.sum_dx += dx;
            m.n[b] += 1;
            m.dist[b] += d;
            m.still[b] += u32::from(d < STILL);
        }
        m
    }
}

fn bins(t: &Tally, m: &Moved) -> Vec<HeightBin> {
    let total: u64 = t.events.iter().sum();
    (0..BINS)
        .map(|b| HeightBin {
            y_low: b as f64 * BIN,
            event_share: t.events[b] as f64 / total.max(1) as f64,
            q: t.q_bins[b] / t.syncs as f64,
            grains: m.n[b],
            still: m.still[b],
            mean_displacement: m.dist[b] / f64::from(m.n[b].max(1)),
        })
        .collect()
}

/// Mean of the flux observer's samples after `t0`, and how many (NaN, 0 without it).
fn observer_mean(out: &sediment_core::RunOutput, t0: f64) -> (f64, usize) {
    let Some(f) = &out.flux else {
        return (f64::NAN, 0);
    };
    let q: Vec<f64> =
        f.t.iter()
            .zip(&f.q)
            .filter(|(t, _)| **t > t0 + 1e-9)
            .map(|(_, q)| *q)
            .collect();
    (q.iter().sum::<f64>() / q.len() as f64, q.len())
}

fn text(r: &EventsReport) -> String {
    let join =
        |f: &dyn Fn(&HeightBin) -> String| r.bins.iter().map(f).collect::<Vec<_>>().join(" ");
    let moved: Vec<String> = r
        .bins
        .iter()
        .enumerate()
        .filter(|(_, b)| b.grains > 0)
        .map(|(k, b)| {
            format!(
                "[{k}] n{} still{} mean|d|{:.2e}",
                b.grains, b.still, b.mean_displacement
            )
        })
        .collect();
    let f = &r.flux;
    format!(
        "{}, N = {}, window t = {} + {}: cpu/t0 {:.3} events/t0 {:.3e} pairs/t0 {:.3e} tc-elastic/t0 {:.3e} plate/t0 {:.3e} sleeper bounces/t0 {:.3e} asleep at the end {}\n\
         contact share by height bin (0.5 l0): {}\n\
         q by height bin: {}\n\
         displacement over the window by start-height bin: {}\n\
         q over the window: from displacements {:.4}, observer {:.4} ({} samples), before the kicks {:.4}, mid-interval {:.4}\n",
        r.scene, r.n_grains, r.warmup, r.window, r.cpu_per_t0, r.events_per_t0, r.pairs_per_t0,
        r.tc_elastic_per_t0, r.plate_per_t0, r.sleeper_bounces_per_t0, r.asleep_end,
        join(&|b| format!("{:.2}", b.event_share)),
        join(&|b| format!("{:.3}", b.q)),
        moved.join("; "),
        f.from_displacements, f.observer, f.observer_samples, f.before_kicks, f.mid_interval
    )
}
