//! `sweep bench` (or `sweep bench speed`): the engine's headline speed figures, as a table
//! or one JSON object.
//!
//! Owns the choice of speed cases and their printing; the timing loops are
//! `sediment_core::perf`. Everything runs on one core, in sequence. Figures vary with the
//! machine's load: compare ratios measured in one run.

use anyhow::Result;
use sediment_core::perf::{self, GasRate, SceneRate};
use sediment_core::Profile;
use serde::Serialize;

use super::speed_target::{self, TargetPoint};

/// Arguments of `sweep bench [speed]`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:\n  sweep bench --quick\n  sweep bench speed --json > bench.json")]
pub struct SpeedArgs {
    /// Print one JSON object instead of tables.
    #[arg(long)]
    pub json: bool,
    /// Short runs only (the whole benchmark in under a minute).
    #[arg(long)]
    pub quick: bool,
}

/// One grid point of the N-scaling measurement.
#[derive(Debug, Serialize)]
struct ScalingPoint {
    box_width: f64,
    n_grains: usize,
    wall_seconds_per_sim_time: f64,
    sim_time: f64,
}

#[derive(Debug, Serialize)]
struct Report {
    quick: bool,
    elastic_gas: Vec<GasRate>,
    scenes: Vec<SceneRate>,
    scaling_scene: String,
    scaling: Vec<ScalingPoint>,
    scaling_exponent: f64,
    speed_target: Vec<TargetPoint>,
}

struct Budget {
    gas_collisions: u64,
    warmup: f64,
    window: f64,
}

impl Budget {
    fn new(quick: bool) -> Self {
        if quick {
            Budget {
                gas_collisions: 500_000,
                warmup: 0.5,
                window: 1.0,
            }
        } else {
            Budget {
                gas_collisions: 5_000_000,
                warmup: 2.0,
                window: 5.0,
            }
        }
    }
}

const SCENES: [(Profile, f64); 5] = [
    (Profile::Log, 2.0),
    (Profile::Log, 10.0),
    (Profile::Log, 20.0),
    (Profile::Parabolic, 0.5),
    (Profile::Parabolic, 1.5),
];

/// The TC time of the shipped sweeps; docs/model.md's 1e-6 is measured separately below.
const TC_SWEEPS: f64 = 1e-4;

/// docs/model.md's t_c; its resting contacts rattle at ~1/t_c, so it is timed over shorter
/// windows (fractions of the budget's).
const TC_MODEL: f64 = 1e-6;
const TC_MODEL_SHARE: f64 = 0.25;

/// Runs the benchmarks and prints them.
pub fn run(args: &SpeedArgs) -> Result<()> {
    let b = Budget::new(args.quick);
    let say = |msg: &str| {
        if !args.json {
            eprintln!("{msg}");
        }
    };
    let mut elastic_gas = Vec::new();
    for phi in [0.3, 0.6] {
        say(&format!("elastic gas N = 10000, phi = {phi} ..."));
        elastic_gas.push(perf::elastic_gas_rate(10_000, phi, b.gas_collisions)?);
    }
    let mut scenes = Vec::new();
    let cases = [
        (TC_SWEEPS, b.warmup, b.window),
        (
            TC_MODEL,
            b.warmup * TC_MODEL_SHARE,
            b.window * TC_MODEL_SHARE,
        ),
    ];
    for (t_c, warmup, window) in cases {
        for (profile, u) in SCENES {
            say(&format!(
                "scene {} u* = {u}, t_c = {t_c:e} ...",
                profile.name()
            ));
            let mut s = perf::standard_scene(profile, u);
            s.collision.t_c = t_c;
            scenes.push(perf::scene_rate(&s, warmup, window, f64::INFINITY)?);
        }
    }
    let (scaling, scaling_exponent) = scaling(&b, &say)?;
    let speed_target = speed_target::measure(b.warmup, b.window * TC_MODEL_SHARE, &say)?;
    let report = Report {
        quick: args.quick,
        elastic_gas,
        scenes,
        scaling_scene: format!("log u* = 10, six layers, t_c = {TC_SWEEPS:e}"),
        scaling,
        scaling_exponent,
        speed_target,
    };
    if args.json {
        crate::output::json_pretty(&report);
    } else {
        print_tables(&report);
    }
    Ok(())
}

fn scaling(b: &Budget, say: &dyn Fn(&str)) -> Result<(Vec<ScalingPoint>, f64)> {
    let mut points = Vec::new();
    for width in [16.0, 32.0, 64.0, 128.0] {
        say(&format!("scaling L = {width} ..."));
        let mut s = perf::standard_scene(Profile::Log, 10.0);
        s.domain.width = width;
        s.collision.t_c = TC_SWEEPS;
        let r = perf::scene_rate(&s, b.warmup, b.window, f64::INFINITY)?;
        points.push(ScalingPoint {
            box_width: width,
            n_grains: r.n_grains,
            wall_seconds_per_sim_time: r.wall_seconds / r.sim_time,
            sim_time: r.sim_time,
        });
    }
    let n: Vec<f64> = points.iter().map(|p| p.n_grains as f64).collect();
    let c: Vec<f64> = points.iter().map(|p| p.wall_seconds_per_sim_time).collect();
    Ok((points, perf::power_law_exponent(&n, &c)))
}

fn print_tables(r: &Report) {
    crate::output::line("Elastic hard-disk gas (no gravity, r = 1), one core");
    crate::output::line(&format!(
        "{:>7} {:>6} {:>12} {:>16} {:>14}",
        "N", "phi", "collisions", "collisions/s", "events/s"
    ));
    for g in &r.elastic_gas {
        crate::output::line(&format!(
            "{:>7} {:>6.2} {:>12} {:>16.3e} {:>14.3e}",
            g.n, g.packing_fraction, g.collisions, g.collisions_per_second, g.events_per_second
        ));
    }
    crate::output::line(
        "\nStandard scene (L = 32, six layers), timed after `t0 warm` of simulated time, one core",
    );
    crate::output::line(&format!(
        "{:>10} {:>5} {:>9} {:>7} {:>5} {:>7} {:>8} {:>10} {:>12} {:>14}",
        "profile",
        "u*",
        "drag",
        "t_c",
        "N",
        "t0 warm",
        "t0 timed",
        "wall s/t0",
        "t0/wall s",
        "events/t0"
    ));
    for s in &r.scenes {
        crate::output::line(&format!(
            "{:>10} {:>5} {:>9} {:>7.0e} {:>5} {:>7.2} {:>8.3} {:>10.4} {:>12.3} {:>14.3e}",
            s.profile,
            s.u_star,
            s.drag_law,
            s.t_c,
            s.n_grains,
            s.warmup,
            s.sim_time,
            s.wall_seconds / s.sim_time,
            s.sim_time_per_wall_second,
            s.events_per_sim_time
        ));
    }
    crate::output::line(&format!("\nCost against N ({})", r.scaling_scene));
    crate::output::line(&format!(
        "{:>6} {:>7} {:>12} {:>10}",
        "L", "N", "wall s/t0", "t0 timed"
    ));
    for p in &r.scaling {
        crate::output::line(&format!(
            "{:>6} {:>7} {:>12.4} {:>10.3}",
            p.box_width, p.n_grains, p.wall_seconds_per_sim_time, p.sim_time
        ));
    }
    crate::output::line(&format!(
        "fitted exponent: cost ∝ N^{:.3}",
        r.scaling_exponent
    ));
    speed_target::print(&r.speed_target);
}
