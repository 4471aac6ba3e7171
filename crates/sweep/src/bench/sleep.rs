//! `sweep bench sleep`: what skipping the bed's idle work saves and what it moves, at the
//! seven near-threshold points of issue #11 (log, quadratic drag: u* = 1, 1.25, 1.5, 2;
//! parabolic, linear drag: u* = 0.05, 0.1, 0.2), scheme off and on, at the shipped numerics
//! (the production preset, [`speed_target::SHIPPED`]).
//!
//! Owns the points, the run plan and the report (a table, or the JSON). Each run
//! goes from the initial bed to `t_end`; its cost is the CPU seconds of the thread that ran
//! it per simulated t0, its flux the saturated flux after the MSER transient (or, in a run
//! too short for one, the mean of the second half of q(t)). Off and on share seeds. The
//! scheme under test is the stillness policy (`sleep.policy`, with the flags' parameters
//! over its defaults) plus the velocity floor (`collision.elastic_speed`, the preset's
//! unless told): by default, the production preset itself. Both are judged against the
//! committed converged reference ([`super::reference`]) as well as against each other.

use super::accuracy::measure::thread_cpu_seconds;
use super::points::{choose, point_name};
use super::reference::{Reference, ReferencePoint};
use super::speed_target::{self, shipped_t_c};
use crate::analyze::stats;
use anyhow::{Context, Result};
use rayon::prelude::*;
use sediment_core::scenario::{DragLawChoice, Sleep, SleepPolicy, Stillness};
use sediment_core::{Numerics, Profile, Scenario, Simulation};
use serde::Serialize;

/// The seven points: (profile, u*).
const POINTS: [(Profile, f64); 7] = [
    (Profile::Log, 1.0),
    (Profile::Log, 1.25),
    (Profile::Log, 1.5),
    (Profile::Log, 2.0),
    (Profile::Parabolic, 0.05),
    (Profile::Parabolic, 0.1),
    (Profile::Parabolic, 0.2),
];

/// Arguments of `sweep bench sleep`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep bench sleep --quick                          # 2 seeds x 1.5 t0, a few minutes of CPU
  sweep bench sleep --seeds 2 --t-end 4 --json       # a reduced measurement, stated as such
  sweep bench sleep --json > sleep.json              # the full form: 5 seeds x 100 t0 (hours)")]
pub struct SleepArgs {
    /// 2 seeds × 1.5 t0 instead of 5 seeds × 100 t0.
    #[arg(long)]
    pub quick: bool,
    /// Seeds per point and setting (overrides the form's), >= 2.
    #[arg(long)]
    pub seeds: Option<u64>,
    /// Simulated t0 per run (overrides the form's), > 0.
    #[arg(long)]
    pub t_end: Option<f64>,
    /// Sync points a grain must lie still before it sleeps (sleep.policy.stillness.window),
    /// >= 1 [default: the policy's, 100 = 1 t0].
    #[arg(long)]
    pub window: Option<u32>,
    /// How far a still grain may wander (sleep.policy.stillness.displacement, l0), > 0
    /// [default: the policy's].
    #[arg(long)]
    pub displacement: Option<f64>,
    /// Run only these points, as PROFILE:U (e.g. `--only parabolic:0.05`); repeatable. With
    /// `--speed-table`, `log:1` names the point under both drag laws.
    #[arg(long, value_name = "PROFILE:U")]
    pub only: Vec<String>,
    /// Wake speed of the scheme under test (sleep.wake.speed, l0/t0), > 0 [default: the
    /// wake rule's].
    #[arg(long)]
    pub wake_speed: Option<f64>,
    /// Least speed a grain leaves a sleeper at (sleep.policy.stillness.bounce_speed, l0/t0),
    /// >= 0 [default: the policy's].
    #[arg(long)]
    pub bounce_speed: Option<f64>,
    /// Velocity floor of the scheme under test (collision.elastic_speed, l0/t0), >= 0
    /// [default: the production preset's, `Numerics::Production`].
    #[arg(long)]
    pub elastic_speed: Option<f64>,
    /// A converged reference's results directory (its summary.h5); repeatable
    /// [default: results/reference-moving and results/reference-rest].
    #[arg(long, value_name = "DIR")]
    pub reference: Vec<std::path::PathBuf>,
    /// Worker threads (runs in parallel; each run's CPU time is its own thread's).
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Instead of the seven points, the 18 points of the speed table (BENCHMARKS.md), scheme
    /// off and on side by side: is the scheme anywhere more than 5 % dearer? (Full form:
    /// 2 seeds, 5 t0 warm-up, 3 windows of >= 0.5 CPU s each; `--quick`: 1 seed, 1.5 t0.)
    #[arg(long)]
    pub speed_table: bool,
    /// Print one JSON object instead of the table.
    #[arg(long)]
    pub json: bool,
}

/// One point of the report (the JSON schema, plus what the run measured).
#[derive(Debug, Clone, Serialize)]
pub struct SleepPoint {
    /// Profile name.
    pub profile: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Mean CPU seconds per simulated t0, scheme off.
    pub cpu_per_t0_off: f64,
    /// The same, scheme on.
    pub cpu_per_t0_on: f64,
    /// Mean over seeds of q_sat, scheme off.
    pub q_off: f64,
    /// Its standard error from the seed scatter.
    pub q_off_sem: f64,
    /// Mean over seeds of q_sat, scheme on.
    pub q_on: f64,
    /// Its standard error from the seed scatter.
    pub q_on_sem: f64,
    /// Fraction of grains asleep, averaged over sync points and seeds (scheme on).
    pub asleep_fraction: f64,
    /// Mean events per t0, off and on.
    pub events_per_t0_off: f64,
    /// Mean events per t0, scheme on.
    pub events_per_t0_on: f64,
    /// (q_on − q_off) / √(sem_off² + sem_on²).
    pub bias_sigmas: f64,
    /// The converged reference's q_sat here (null: the reference lacks the point).
    pub q_reference: Option<f64>,
    /// Its error ([`ReferencePoint::q_err`]).
    pub q_reference_err: Option<f64>,
    /// The reference's seeds.
    pub reference_seeds: Option<u64>,
    /// What the reference's error is ([`ReferencePoint::error_kind`]).
    pub reference_error: Option<&'static str>,
    /// (q_on − q_reference) / √(sem_on² + err²).
    pub bias_sigmas_reference: Option<f64>,
    /// (q_off − q_reference) / √(sem_off² + err²).
    pub bias_sigmas_reference_off: Option<f64>,
}

/// One run's figures.
#[derive(Debug, Clone, Copy)]
struct RunFigures {
    cpu_per_t0: f64,
    events_per_t0: f64,
    q: f64,
    asleep_fraction: f64,
}

/// Runs the benchmark and prints the table or the JSON.
pub fn run(args: &SleepArgs) -> Result<()> {
    check_scheme(args)?;
    if args.speed_table {
        return speed_table(args);
    }
    let (seeds, t_end) = if args.quick { (2, 1.5) } else { (5, 100.0) };
    let seeds = args.seeds.unwrap_or(seeds);
    let t_end = args.t_end.unwrap_or(t_end);
    anyhow::ensure!(seeds >= 2, "--seeds must be >= 2 (got {seeds})");
    anyhow::ensure!(
        t_end.is_finite() && t_end > 0.0,
        "--t-end must be > 0 (got {t_end})"
    );
    let chosen = chosen_points(&args.only)?;
    let reference = load_reference(args)?;
    let mut plan = Vec::new();
    for (k, &(profile, u)) in POINTS.iter().enumerate() {
        if !chosen.contains(&k) {
            continue;
        }
        for on in [false, true] {
            for seed in 1..=seeds {
                plan.push((k, on, scenario(profile, u, seed, t_end, on, args)));
            }
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.max(1))
        .build()?;
    let quiet = args.json;
    let figures: Vec<Result<(usize, bool, RunFigures)>> = pool.install(|| {
        plan.par_iter()
            .map(|(k, on, s)| {
                let f = run_one(s).with_context(|| {
                    format!(
                        "{} u* = {} seed {} on = {on}",
                        s.fluid.profile.name(),
                        s.fluid.u_star,
                        s.run.seed
                    )
                })?;
                if !quiet {
                    eprintln!(
                        "{} u* = {} seed {} {}: {:.3} CPU s/t0, q = {:.4}",
                        s.fluid.profile.name(),
                        s.fluid.u_star,
                        s.run.seed,
                        if *on { "on " } else { "off" },
                        f.cpu_per_t0,
                        f.q
                    );
                }
                Ok((*k, *on, f))
            })
            .collect()
    });
    let figures: Vec<(usize, bool, RunFigures)> = figures.into_iter().collect::<Result<_>>()?;
    let points: Vec<SleepPoint> = POINTS
        .iter()
        .enumerate()
        .filter(|(k, _)| chosen.contains(k))
        .map(|(k, &(profile, u))| {
            let mut p = summarise(profile, u, k, &figures);
            judge(&mut p, reference.at(profile, u));
            p
        })
        .collect();
    let default_on = speed_target::shipped_sleeps();
    if args.json {
        let mut out = scheme_json(args);
        out["default_on"] = default_on.into();
        out["reference"] = reference.dirs().into();
        out["seeds"] = seeds.into();
        out["t_end"] = t_end.into();
        out["points"] = serde_json::to_value(&points)?;
        crate::output::json_pretty(&out);
    } else {
        print_table(&points, seeds, t_end, default_on);
    }
    Ok(())
}

fn scenario(
    profile: Profile,
    u: f64,
    seed: u64,
    t_end: f64,
    on: bool,
    args: &SleepArgs,
) -> Scenario {
    let mut s = speed_target::scene_under(Numerics::Bare, profile, DragLawChoice::Auto, u);
    s.run.seed = seed;
    s.run.t_end = t_end;
    if on {
        switch_on(&mut s, args);
    }
    s
}

/// The converged reference named by `--reference`, or the committed one.
fn load_reference(args: &SleepArgs) -> Result<Reference> {
    if args.reference.is_empty() {
        Reference::load(&Reference::default_dirs(std::path::Path::new(".")))
    } else {
        Reference::load(&args.reference)
    }
}

/// Sets `p`'s reference fields from the converged reference at its point.
fn judge(p: &mut SleepPoint, r: Option<ReferencePoint>) {
    let Some(r) = r else { return };
    p.q_reference = Some(r.q);
    p.q_reference_err = Some(r.q_err);
    p.reference_seeds = Some(r.seeds);
    p.reference_error = Some(r.error_kind());
    p.bias_sigmas_reference = Some(r.z(p.q_on, p.q_on_sem));
    p.bias_sigmas_reference_off = Some(r.z(p.q_off, p.q_off_sem));
}

/// The velocity floor of the scheme under test: the flag's, else the preset's.
fn elastic_speed(args: &SleepArgs) -> f64 {
    args.elastic_speed
        .unwrap_or_else(|| speed_target::SHIPPED.scenario().collision.elastic_speed)
}

/// Checks the flags that set the scheme under test.
fn check_scheme(args: &SleepArgs) -> Result<()> {
    let v = elastic_speed(args);
    anyhow::ensure!(
        v.is_finite() && v >= 0.0,
        "--elastic-speed must be >= 0 (got {v})"
    );
    if let Some(n) = args.window {
        anyhow::ensure!(n >= 1, "--window must be >= 1 (got {n})");
    }
    if let Some(w) = args.wake_speed {
        anyhow::ensure!(
            w.is_finite() && w > 0.0,
            "--wake-speed must be > 0 (got {w})"
        );
    }
    if let Some(b) = args.bounce_speed {
        anyhow::ensure!(
            b.is_finite() && b >= 0.0,
            "--bounce-speed must be >= 0 (got {b})"
        );
    }
    if let Some(d) = args.displacement {
        anyhow::ensure!(
            d.is_finite() && d > 0.0,
            "--displacement must be > 0 (got {d})"
        );
    }
    Ok(())
}

/// The scheme under test: the stillness policy with the flags over its defaults.
fn scheme(args: &SleepArgs) -> Sleep {
    let d = Stillness::default();
    let policy = Stillness {
        window: args.window.unwrap_or(d.window),
        displacement: args.displacement.unwrap_or(d.displacement),
        bounce_speed: args.bounce_speed.unwrap_or(d.bounce_speed),
        ..d
    };
    let mut sleep = Sleep {
        policy: SleepPolicy::Stillness(policy),
        ..Sleep::default()
    };
    if let Some(w) = args.wake_speed {
        sleep.wake.speed = w;
    }
    sleep
}

/// The scheme's settings as the report's JSON header (the schema of issue #11's report:
/// `criterion`, `sync_points`, `still_contacts` name the stillness policy's).
fn scheme_json(args: &SleepArgs) -> serde_json::Value {
    let sleep = scheme(args);
    let p = sleep.stillness().expect("the scheme sleeps");
    serde_json::json!({
        "t_c": shipped_t_c(),
        "criterion": "stillness",
        "elastic_speed": elastic_speed(args),
        "sync_points": p.window,
        "displacement": p.displacement,
        "wake_speed": sleep.wake.speed,
        "still_contacts": true,
        "bounce_speed": p.bounce_speed,
    })
}

/// Turns the scheme under test on in `s`.
fn switch_on(s: &mut Scenario, args: &SleepArgs) {
    s.sleep = scheme(args);
    s.collision.elastic_speed = elastic_speed(args);
}

/// `--speed-table`: the scheme's cost at the speed table's points.
fn speed_table(args: &SleepArgs) -> Result<()> {
    use super::sleep_speed::{self, Plan};
    let plan = if args.quick { Plan::QUICK } else { Plan::FULL };
    let plan = Plan {
        seeds: args.seeds.unwrap_or(plan.seeds),
        ..plan
    };
    anyhow::ensure!(plan.seeds >= 1, "--seeds must be >= 1 (got {})", plan.seeds);
    let rows = sleep_speed::measure(plan, args.threads, &args.only, &|s: &mut Scenario| {
        switch_on(s, args)
    })?;
    if args.json {
        let mut out = scheme_json(args);
        out["default_on"] = speed_target::shipped_sleeps().into();
        out["plan"] = serde_json::to_value(plan)?;
        out["speed_table"] = serde_json::to_value(&rows)?;
        crate::output::json_pretty(&out);
    } else {
        sleep_speed::print(&rows, plan);
    }
    Ok(())
}

/// Indices into [`POINTS`] named by `--only` (all of them without it).
fn chosen_points(only: &[String]) -> Result<Vec<usize>> {
    let names: Vec<String> = POINTS.iter().map(|&(p, u)| point_name(p, u)).collect();
    choose(only, &names)
}

fn run_one(s: &Scenario) -> Result<RunFigures> {
    let cpu0 = thread_cpu_seconds();
    let mut sim = Simulation::new(s)?;
    sim.run_to_end()?;
    let cpu = thread_cpu_seconds() - cpu0;
    let c = *sim.counters();
    let n = sim.n_grains() as f64;
    let t = sim.time();
    let out = sim.finish();
    let q = match &out.steady {
        Some(st) => st.q_sat,
        None => {
            let q = &out.flux.as_ref().context("no flux series")?.q;
            let half = &q[q.len() / 2..];
            half.iter().sum::<f64>() / half.len() as f64
        }
    };
    Ok(RunFigures {
        cpu_per_t0: cpu / t,
        events_per_t0: c.events() as f64 / t,
        q,
        asleep_fraction: c.sleeper_syncs as f64 / (c.kicks.max(1) as f64 * n),
    })
}

fn summarise(profile: Profile, u: f64, k: usize, all: &[(usize, bool, RunFigures)]) -> SleepPoint {
    let of = |on: bool| -> Vec<RunFigures> {
        all.iter()
            .filter(|(kk, o, _)| *kk == k && *o == on)
            .map(|(_, _, f)| *f)
            .collect()
    };
    let (off, on) = (of(false), of(true));
    let avg = |v: &[RunFigures], f: fn(&RunFigures) -> f64| {
        stats::mean(&v.iter().map(f).collect::<Vec<_>>())
    };
    let q_off = stats::mean_sem(&off.iter().map(|f| f.q).collect::<Vec<_>>());
    let q_on = stats::mean_sem(&on.iter().map(|f| f.q).collect::<Vec<_>>());
    let (q_off, q_off_sem, q_on, q_on_sem) = (q_off.mean, q_off.sem, q_on.mean, q_on.sem);
    let sigma = (q_off_sem * q_off_sem + q_on_sem * q_on_sem).sqrt();
    SleepPoint {
        profile: profile.name().to_string(),
        u_star: u,
        cpu_per_t0_off: avg(&off, |f| f.cpu_per_t0),
        cpu_per_t0_on: avg(&on, |f| f.cpu_per_t0),
        q_off,
        q_off_sem,
        q_on,
        q_on_sem,
        asleep_fraction: avg(&on, |f| f.asleep_fraction),
        events_per_t0_off: avg(&off, |f| f.events_per_t0),
        events_per_t0_on: avg(&on, |f| f.events_per_t0),
        bias_sigmas: if sigma > 0.0 {
            (q_on - q_off) / sigma
        } else {
            0.0
        },
        q_reference: None,
        q_reference_err: None,
        reference_seeds: None,
        reference_error: None,
        bias_sigmas_reference: None,
        bias_sigmas_reference_off: None,
    }
}

fn print_table(points: &[SleepPoint], seeds: u64, t_end: f64, default_on: bool) {
    crate::output::line(&format!(
        "\nSkipping idle work: standard scene, t_c = {:e}, {seeds} seeds x {t_end} t0 from the \
         initial bed (default on: {default_on})",
        shipped_t_c()
    ));
    crate::output::line(&format!(
        "{:>10} {:>6} {:>10} {:>10} {:>7} {:>12} {:>12} {:>7} {:>7} {:>14} {:>8}",
        "profile",
        "u*",
        "CPU off",
        "CPU on",
        "saved",
        "q off",
        "q on",
        "bias σ",
        "asleep",
        "q model",
        "on σ"
    ));
    for p in points {
        let model = match (p.q_reference, p.q_reference_err) {
            (Some(q), Some(e)) => format!("{q:.3}±{e:<.3}"),
            _ => "-".into(),
        };
        let z = p
            .bias_sigmas_reference
            .map_or("-".into(), |z| format!("{z:.2}"));
        crate::output::line(&format!(
            "{:>10} {:>6} {:>10.3} {:>10.3} {:>6.2}x {:>6.3}±{:<5.3} {:>6.3}±{:<5.3} {:>7.2} {:>7.2} {model:>14} {z:>8}",
            p.profile,
            p.u_star,
            p.cpu_per_t0_off,
            p.cpu_per_t0_on,
            p.cpu_per_t0_off / p.cpu_per_t0_on,
            p.q_off,
            p.q_off_sem,
            p.q_on,
            p.q_on_sem,
            p.bias_sigmas,
            p.asleep_fraction
        ));
    }
    if points.iter().any(|p| p.reference_seeds == Some(1)) {
        crate::output::line(
            "q model: the converged reference (t_c = 1e-6, no shortcut); where it has one seed its \
             error is that run's batch means, 2-8x optimistic, so |on σ| there overstates the \
             disagreement's significance",
        );
    }
}
