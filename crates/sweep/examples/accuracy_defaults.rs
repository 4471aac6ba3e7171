//! The accuracy benchmark's `defaults` rows alone (its five scenes at t_c = 1e-5,
//! Δt_d = 0.01, Strang, no sleeping; 25 t0; seeds 1–5, the `--medium` budget): q_sat per
//! scene with its seed standard error. A few CPU minutes instead of the benchmark's hour,
//! for checking that an engine change leaves the fluxes of BENCHMARKS.md within noise:
//!
//! `cargo run --release -p sweep --features harness --example accuracy_defaults`
use sediment_core::Simulation;
use sweep::analyze::stats::mean_sem;
use sweep::bench::accuracy::plan::{scenario, Budget, Mode, NumericsSetting, SceneRun, SCENES};

fn main() {
    let budget = Budget::new(Mode::Medium);
    let defaults = budget.defaults();
    let jobs: Vec<SceneRun> = (0..SCENES.len())
        .flat_map(|scene| {
            (1..=defaults.seeds as u64).map(move |seed| SceneRun {
                scene,
                config: NumericsSetting::from(defaults),
                seed,
                t_ends: vec![defaults.t_end],
            })
        })
        .collect();
    let q_sat: Vec<(usize, f64)> = {
        use rayon::prelude::*;
        jobs.par_iter()
            .map(|job| {
                let mut sim = Simulation::new(&scenario(&budget, job)).expect("valid scene");
                sim.run_to_end().expect("run");
                let steady = sim.finish().steady.expect("a steady state");
                (job.scene, steady.q_sat)
            })
            .collect()
    };
    println!("scene                  q_sat (mean of seeds) ± seed s.e.");
    for (k, sc) in SCENES.iter().enumerate() {
        let q: Vec<f64> = q_sat.iter().filter(|r| r.0 == k).map(|r| r.1).collect();
        let m = mean_sem(&q);
        println!("{:22} {:10.4} ± {:.4}", sc.name, m.mean, m.sem);
    }
}
