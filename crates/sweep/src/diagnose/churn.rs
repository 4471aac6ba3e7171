//! `sweep diagnose churn`: the sleep/wake churn of the stillness policy in a moving bed
//! (issue #11; docs/notes/sleeping.md, *Sleeping amid stillness*).
//!
//! Runs the scene (default: bare numerics, so t_c = 10⁻⁵ and no velocity floor) under the
//! stillness policy at its defaults (`--no-sleep`: no sleeping; `--wake-speed` sets
//! `sleep.wake.speed`) and reports every `--every` t0 the events per t0, the sleepers, the
//! grains that fell asleep and the wakes; at the end, how long the sleeps ended by a wake
//! lasted; after `--settle` t0, the contacts per t0 by height band and per awake grain, for
//! awake grains touching a sleeper (within 0.01 l0) or not (a two-grain contact counts for
//! both grains); and the contacts split by how long ago their grain was last woken. Grains
//! are polled at every sync point.

use super::scene::{self, non_negative, positive, SceneArgs};
use super::tally::{per_t0, PerGrain};
use crate::output;
use anyhow::Result;
use sediment_core::collision::surface_gap;
use sediment_core::Simulation;
use serde::Serialize;

/// Height bands of 0.5 l0, from the plate up to 20 l0 (the last takes everything above).
const BAND: f64 = 0.5;
const BANDS: usize = 40;
/// Upper ends (t0) of the age classes: time since a grain was last woken.
const AGES: [f64; 3] = [0.1, 1.0, 5.0];
/// A grain this close (l0) to a sleeper touches it.
const TOUCH: f64 = 0.01;

/// Arguments of `sweep diagnose churn`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep diagnose churn --profile parabolic --u-star 0.1 --seed 2 --t-end 8   # docs/notes/sleeping.md
  sweep diagnose churn --profile parabolic --u-star 0.1 --seed 2 --t-end 8 --no-sleep
  sweep diagnose churn --profile log --u-star 1.5 --t-end 4 --wake-speed 0.5 --json")]
pub struct ChurnArgs {
    #[command(flatten)]
    pub scene: SceneArgs,
    /// Simulated duration (run.t_end).
    #[arg(long, allow_negative_numbers = true)]
    pub t_end: f64,
    /// Wake speed (sleep.wake.speed, l0/t0) [default: the wake rule's, 0.1].
    #[arg(long, allow_negative_numbers = true)]
    pub wake_speed: Option<f64>,
    /// No sleeping (sleep.policy = off): the same figures for the bed without the scheme.
    #[arg(long)]
    pub no_sleep: bool,
    /// Simulated t0 before the bands, touching and age figures start counting.
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    pub settle: f64,
    /// Simulated t0 between two interval reports.
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub every: f64,
    /// One JSON object instead of the text.
    #[arg(long)]
    pub json: bool,
}

/// The whole report.
#[derive(Debug, Serialize)]
pub struct ChurnReport {
    pub scene: String,
    pub n_grains: usize,
    pub sleeping: bool,
    pub intervals: Vec<Interval>,
    pub sleeps: SleepLengths,
    /// The bands, touching and age figures count from t = `settle` on, over `settled_time` t0.
    pub settle: f64,
    pub settled_time: f64,
    pub bands: Vec<Band>,
    pub touching_no_sleeper: Touch,
    pub touching_a_sleeper: Touch,
    /// Shares of the whole run's contacts by the time since their grain was last woken:
    /// under 0.1 t0, 0.1–1, 1–5, older or never woken (they sum to 1).
    pub by_age: [f64; 4],
    pub contacts: u64,
}

/// One reporting interval, ending at `t`.
#[derive(Debug, Serialize)]
pub struct Interval {
    pub t: f64,
    pub events_per_t0: f64,
    pub asleep: usize,
    pub falls_asleep: u64,
    pub wakes: u64,
    pub sleeper_bounces_per_t0: f64,
}

/// How long the sleeps that a wake ended lasted (t0).
#[derive(Debug, Serialize)]
pub struct SleepLengths {
    pub ended_by_wake: usize,
    pub quartiles: [f64; 3],
    pub under_0_1: usize,
    pub under_1: usize,
}

/// One height band (mean grains in it, contacts per t0 of its grains, and per awake grain).
#[derive(Debug, Serialize)]
pub struct Band {
    pub y_low: f64,
    pub grains: f64,
    pub awake: f64,
    pub contacts_per_t0: f64,
    pub per_awake_grain: f64,
}

/// Awake grains of one kind: how many on average, contacts per grain per t0.
#[derive(Debug, Serialize, Default)]
pub struct Touch {
    pub grains: f64,
    pub per_grain_per_t0: f64,
}

/// Per-grain sleep history and the sums after `--settle`.
struct Churn {
    settle: f64,
    was_asleep: Vec<bool>,
    slept_at: Vec<f64>,
    woke_at: Vec<f64>,
    sleep_lengths: Vec<f64>,
    by_age: [u64; 4],
    settled: f64,
    /// Per band: contacts, grain-time, awake grain-time.
    bands: Vec<(u64, f64, f64)>,
    /// Awake grains touching no sleeper, touching one: contacts, grain-time.
    touch: [(u64, f64); 2],
}

impl Churn {
    fn new(n: usize, settle: f64) -> Self {
        Churn {
            settle,
            was_asleep: vec![false; n],
            slept_at: vec![f64::NAN; n],
            woke_at: vec![f64::NEG_INFINITY; n],
            sleep_lengths: Vec::new(),
            by_age: [0; 4],
            settled: 0.0,
            bands: vec![(0, 0.0, 0.0); BANDS],
            touch: [(0, 0.0); 2],
        }
    }

    /// The sync point at `t`, `dt` after the previous one; `contacts` since then.
    fn poll(&mut self, sim: &Simulation, contacts: &[u64], dt: f64) {
        let (t, grains) = (sim.time(), &sim.grains().grains);
        let l = sim.scenario().domain.width;
        let counting = t > self.settle + 1e-9;
        self.settled += if counting { dt } else { 0.0 };
        for (i, g) in grains.iter().enumerate() {
            let age = t - self.woke_at[i];
            self.by_age[AGES.iter().position(|&a| age < a).unwrap_or(3)] += contacts[i];
            if counting {
                let band = &mut self.bands[((g.y / BAND).max(0.0) as usize).min(BANDS - 1)];
                band.0 += contacts[i];
                band.1 += dt;
                if !g.asleep {
                    band.2 += dt;
                    let near = grains
                        .iter()
                        .any(|h| h.asleep && surface_gap(g, h, l) < TOUCH);
                    let k = &mut self.touch[usize::from(near)];
                    k.0 += contacts[i];
                    k.1 += dt;
                }
            }
            if g.asleep && !self.was_asleep[i] {
                self.slept_at[i] = t;
            } else if !g.asleep && self.was_asleep[i] {
                self.sleep_lengths.push(t - self.slept_at[i]);
                self.woke_at[i] = t;
            }
            self.was_asleep[i] = g.asleep;
        }
    }
}

/// Runs the diagnostic and prints its report (the intervals as they come, in text).
pub fn run(a: &ChurnArgs) -> Result<()> {
    let t_end = positive("t-end", a.t_end)?;
    let every = positive("every", a.every)?;
    let settle = non_negative("settle", a.settle)?;
    let mut base = vec![
        r#"sleep.policy={"stillness":{}}"#.to_string(),
        "observe.pdf=null".to_string(),
        "observe.profiles=null".to_string(),
    ];
    if let Some(w) = a.wake_speed {
        base.push(format!("sleep.wake.speed={}", positive("wake-speed", w)?));
    }
    if a.no_sleep {
        base.push(r#"sleep.policy="off""#.to_string());
    }
    let s = scene::scenario(&a.scene, t_end, &base)?;
    let mut sim = Simulation::new(&s)?;
    let n = sim.n_grains();
    let (mut tally, mut churn) = (PerGrain::new(n), Churn::new(n, settle));
    let mut intervals = Vec::new();
    let (mut t_poll, mut t_print, mut last) = (0.0, 0.0, *sim.counters());
    while !sim.is_finished() {
        sim.step_with(&mut tally)?;
        churn.poll(&sim, &tally.0, sim.time() - t_poll);
        tally.clear();
        t_poll = sim.time();
        if t_poll >= t_print + every - 1e-9 || sim.is_finished() {
            let i = interval(&sim, &last, t_poll - t_print);
            if !a.json {
                output::line(&interval_text(&i, n));
            }
            intervals.push(i);
            (t_print, last) = (t_poll, *sim.counters());
        }
    }
    let report = report(&sim, churn, intervals);
    if a.json {
        output::json(&report);
    } else {
        output::text(&summary_text(&report));
    }
    Ok(())
}

fn interval(sim: &Simulation, last: &sediment_core::Counters, dt: f64) -> Interval {
    let c = sim.counters();
    Interval {
        t: sim.time(),
        events_per_t0: per_t0(c.events(), last.events(), dt),
        asleep: sim.grains().grains.iter().filter(|g| g.asleep).count(),
        falls_asleep: c.falls_asleep - last.falls_asleep,
        wakes: c.wakes - last.wakes,
        sleeper_bounces_per_t0: per_t0(c.sleeper_bounces, last.sleeper_bounces, dt),
    }
}

fn report(sim: &Simulation, mut c: Churn, intervals: Vec<Interval>) -> ChurnReport {
    c.sleep_lengths.sort_by(f64::total_cmp);
    let lengths = &c.sleep_lengths;
    let q = |f: f64| {
        let k = ((lengths.len() as f64 - 1.0) * f).max(0.0) as usize;
        lengths.get(k).copied().unwrap_or(f64::NAN)
    };
    let total: u64 = c.by_age.iter().sum();
    let span = c.settled.max(f64::MIN_POSITIVE);
    let touch = |(ev, time): (u64, f64)| Touch {
        grains: time / span,
        per_grain_per_t0: ev as f64 / time,
    };
    ChurnReport {
        scene: scene::label(sim.scenario()),
        n_grains: sim.n_grains(),
        sleeping: sim.scenario().sleep.enabled(),
        intervals,
        sleeps: SleepLengths {
            ended_by_wake: lengths.len(),
            quartiles: [q(0.25), q(0.5), q(0.75)],
            under_0_1: lengths.iter().filter(|&&l| l < 0.1).count(),
            under_1: lengths.iter().filter(|&&l| l < 1.0).count(),
        },
        settle: c.settle,
        settled_time: c.settled,
        bands: (0..BANDS)
            .filter(|&b| c.bands[b].1 > 0.0)
            .map(|b| Band {
                y_low: b as f64 * BAND,
                grains: c.bands[b].1 / span,
                awake: c.bands[b].2 / span,
                contacts_per_t0: c.bands[b].0 as f64 / span,
                per_awake_grain: c.bands[b].0 as f64 / c.bands[b].2,
            })
            .collect(),
        touching_no_sleeper: touch(c.touch[0]),
        touching_a_sleeper: touch(c.touch[1]),
        by_age: c.by_age.map(|k| k as f64 / total.max(1) as f64),
        contacts: total,
    }
}

fn interval_text(i: &Interval, n: usize) -> String {
    format!(
        "t {:6.2} events/t0 {:10.3e} asleep {:4}/{n} falls {:5} wakes {:5} bounces/t0 {:9.3e}",
        i.t, i.events_per_t0, i.asleep, i.falls_asleep, i.wakes, i.sleeper_bounces_per_t0
    )
}

fn summary_text(r: &ChurnReport) -> String {
    let s = &r.sleeps;
    let mut out = format!(
        "{} (sleeping {}): sleeps ended by a wake {} (quartiles {:.2} {:.2} {:.2} t0; under 0.1 t0: {}; under 1 t0: {})\n",
        r.scene,
        if r.sleeping { "on" } else { "off" },
        s.ended_by_wake, s.quartiles[0], s.quartiles[1], s.quartiles[2], s.under_0_1, s.under_1
    );
    out += &format!("after t = {} ({} t0 counted):\n", r.settle, r.settled_time);
    for b in &r.bands {
        out += &format!(
            "band y {:4.1}-{:4.1}: grains {:6.1} awake {:6.1} contacts/t0 {:10.3e} per awake grain {:10.3e}\n",
            b.y_low, b.y_low + BAND, b.grains, b.awake, b.contacts_per_t0, b.per_awake_grain
        );
    }
    for (name, t) in [
        ("awake, touching no sleeper", &r.touching_no_sleeper),
        ("awake, touching a sleeper", &r.touching_a_sleeper),
    ] {
        out += &format!(
            "{name}: {:.1} grains, {:.3e} contacts per grain per t0\n",
            t.grains, t.per_grain_per_t0
        );
    }
    let a = &r.by_age;
    out += &format!(
        "contacts by time since their grain was last woken: <0.1 t0 {:.3}, 0.1-1 {:.3}, 1-5 {:.3}, older/never {:.3} (of {})\n",
        a[0], a[1], a[2], a[3], r.contacts
    );
    out
}
