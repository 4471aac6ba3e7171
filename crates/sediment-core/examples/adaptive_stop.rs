//! Simulated time and wall time saved by the adaptive stop rule, and the saturated flux it
//! gives, against fixed-length runs of the same seeds.
//!
//! `cargo run --release -p sediment-core --example adaptive_stop -- [t_max] [seeds]
//! [target_rel_err] [t_c] [min_steady] [profile:u* ...]` (defaults: 100, 8, 0.02, 1e-4,
//! the scenario default of `stop.min_steady`, `log:10`; `-` keeps a default).
//!
//! Per scene and seed (1 ..= seeds) it runs the standard scene twice: to `t_max`, and with
//! the rule on and `t_max` as its maximum. A stopped run must be a prefix of the fixed one
//! (the rule only reads), which is checked bit for bit. Per scene it prints the mean stop
//! time, the share of simulated and wall time saved, both ensemble means of q_sat with
//! their standard errors from the seed scatter, the paired difference, and how the seed
//! scatter of the stopped runs compares with the errors they report.

use sediment_core::scenario::Scenario;
use sediment_core::{perf, Profile, RunOutput, Simulation};
use std::time::Instant;

fn run(s: &Scenario) -> (RunOutput, f64) {
    let start = Instant::now();
    let mut sim = Simulation::new(s).expect("valid scenario");
    sim.run_to_end().expect("runs");
    let out = sim.finish();
    (out, start.elapsed().as_secs_f64())
}

fn mean_sem(x: &[f64]) -> (f64, f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let sd = (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0)).sqrt();
    (m, sd / n.sqrt(), sd)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mut next = |default: f64| {
        args.next()
            .filter(|a| a != "-")
            .map_or(default, |a| a.parse().expect("a number"))
    };
    let t_max = next(100.0);
    let seeds = next(8.0) as u64;
    let target = next(0.02);
    let t_c = next(1e-4);
    let min_steady = next(Scenario::default().stop.min_steady);
    let args = std::env::args().skip(6);
    let mut scenes: Vec<(Profile, f64)> = args
        .map(|a| {
            let (p, u) = a.split_once(':').expect("profile:u*");
            let p = if p == "log" {
                Profile::Log
            } else {
                Profile::Parabolic
            };
            (p, u.parse().expect("u*"))
        })
        .collect();
    if scenes.is_empty() {
        scenes.push((Profile::Log, 10.0));
    }
    println!("# t_max {t_max}, seeds 1..={seeds}, target_rel_err {target}, t_c {t_c:e}");
    for (profile, u) in scenes {
        let mut fixed = perf::standard_scene(profile, u);
        fixed.collision.t_c = t_c;
        fixed.run.t_end = t_max;
        let mut adaptive = fixed.clone();
        adaptive.stop.enabled = true;
        adaptive.stop.target_rel_err = target;
        adaptive.stop.min_steady = min_steady;
        let d = adaptive.stop.clone();
        println!(
            "# {}_u{u}: abs_err {}, min_steady {}, check_interval {}",
            profile.name(),
            d.abs_err,
            d.min_steady,
            d.check_interval
        );
        println!(
            "scene seed q_fixed se_fixed wall_fixed t_stop reason transient q_stop se_stop wall_stop"
        );
        let (mut qf, mut qa, mut sea, mut diff) = (vec![], vec![], vec![], vec![]);
        let (mut t_sum, mut wf_sum, mut wa_sum) = (0.0, 0.0, 0.0);
        for seed in 1..=seeds {
            fixed.run.seed = seed;
            adaptive.run.seed = seed;
            let (of, wf) = run(&fixed);
            let (oa, wa) = run(&adaptive);
            let (ff, fa) = (of.flux.as_ref().unwrap(), oa.flux.as_ref().unwrap());
            let prefix = ff.q.len() >= fa.q.len()
                && ff.q[..fa.q.len()]
                    .iter()
                    .zip(&fa.q)
                    .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(prefix, "seed {seed}: the stopped run is not a prefix");
            let (sf, sa) = (of.steady.unwrap(), oa.steady.unwrap());
            println!(
                "{}_u{u} {seed} {:.5e} {:.2e} {:.2} {:.1} {} {:.1} {:.5e} {:.2e} {:.2}",
                profile.name(),
                sf.q_sat,
                sf.q_sat_stderr,
                wf,
                oa.stop.t_stop,
                oa.stop.reason.name(),
                sa.transient_length,
                sa.q_sat,
                sa.q_sat_stderr,
                wa
            );
            qf.push(sf.q_sat);
            qa.push(sa.q_sat);
            sea.push(sa.q_sat_stderr);
            diff.push(sa.q_sat - sf.q_sat);
            t_sum += oa.stop.t_stop;
            wf_sum += wf;
            wa_sum += wa;
        }
        let n = seeds as f64;
        let (mf, sf, _) = mean_sem(&qf);
        let (ma, sa, sd_a) = mean_sem(&qa);
        let (md, sd, _) = mean_sem(&diff);
        let rms_se = (sea.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
        println!(
            "summary {}_u{u}: mean t_stop {:.1} of {t_max} (simulated time saved {:.0} %, \
             wall {:.0} %); q_fixed {mf:.4e} ± {sf:.2e}, q_stop {ma:.4e} ± {sa:.2e}, paired \
             difference {md:+.2e} ± {sd:.2e} ({:+.2} %); stopped runs: seed scatter \
             {sd_a:.2e} vs reported stderr (rms) {rms_se:.2e}",
            profile.name(),
            t_sum / n,
            100.0 * (1.0 - t_sum / (n * t_max)),
            100.0 * (1.0 - wa_sum / wf_sum),
            100.0 * md / mf
        );
    }
}
