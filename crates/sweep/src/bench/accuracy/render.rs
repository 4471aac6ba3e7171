//! The accuracy benchmark's output: Pareto tables as text, one error-against-cost figure per
//! scene, and the files in the output directory.
//!
//! Owns the layout of the tables and figures and the file names; computes nothing but
//! ratios for display.

use super::pareto::{self, TaggedPoints};
use super::plan::{Knob, Settings};
use super::report::{
    pareto_error, Report, Row, SceneSummary, BIAS_TARGET, SPEEDUP_TARGET, SPEED_TARGET,
};
use anyhow::{Context, Result};
use std::fmt::Write as _;
use std::path::Path;

/// The Pareto tables, per scene and knob, as text.
pub fn tables(r: &Report) -> String {
    let mut t = String::new();
    let d = &r.defaults_settings;
    let _ = writeln!(t, "Accuracy benchmark ({:?}): {}", r.mode, r.note);
    let _ = writeln!(t, "{}", settings_line("defaults ", d));
    let _ = writeln!(t, "{}", settings_line("reference", &r.reference_settings));
    for line in [
        "bias = (q_sat - q_ref)/q_ref, q_sat the mean over seeds of each seed's saturated flux;",
        "2σ = twice the standard error of that difference from the seed scatter (both ensembles);",
        "noise = |bias| <= 2σ; PDF L1 = sum over bins (tails included) of |p - p_ref|, 0 to 2;",
        "* = on the knob's Pareto front of (cpu s, |bias|), of (cpu s, σ) for t_end and seeds;",
        "wall s: each run's own wall time, summed over the seeds; cpu s: the same runs' thread",
        "CPU time (= wall time on a core of their own); cpu s/t0, x ref (speed-up over the",
        "reference), the Pareto front, the figures and the targets all use cpu s.",
    ] {
        let _ = writeln!(t, "{line}");
    }
    for sc in &r.scenes {
        scene_tables(&mut t, r, sc);
    }
    defaults_table(&mut t, r);
    let _ = writeln!(
        t,
        "\n{} runs: {:.0} s of wall time and {:.0} s of CPU time added up (core share {:.2}); \
         {:.0} s elapsed on {} threads",
        r.runs, r.run_seconds, r.run_cpu_seconds, r.core_share, r.elapsed_seconds, r.threads
    );
    if r.core_share < 0.9 {
        let _ = writeln!(
            t,
            "NOTE: the runs got {:.0} % of a core: other work shared the machine, so wall times \
             (and wall speed-ups) are inflated and noisy; the cpu figures are not.",
            100.0 * r.core_share
        );
    }
    t
}

fn scene_tables(t: &mut String, r: &Report, sc: &SceneSummary) {
    let _ = writeln!(
        t,
        "\n== {} (profile {}, u* = {}, {} drag, N = {}): {}",
        sc.name, sc.profile, sc.u_star, sc.drag_law, sc.n_grains, sc.regime
    );
    let _ = writeln!(
        t,
        "   reference q_sat = {:.4} ± {:.4}; PDF L1 noise floor (odd vs even seeds) = {:.4}",
        sc.q_ref, sc.q_ref_se, sc.pdf_noise_floor
    );
    let ref_cpu = r
        .rows
        .iter()
        .find(|x| x.scene == sc.name && x.knob == Knob::Reference.name())
        .map_or(f64::NAN, |x| x.cpu_seconds);
    for knob in Knob::ALL {
        let rows: Vec<&Row> = r
            .rows
            .iter()
            .filter(|x| x.scene == sc.name && x.knob == knob.name())
            .collect();
        if rows.is_empty() {
            continue;
        }
        let _ = writeln!(t, "  {}", knob.name());
        let _ = writeln!(
            t,
            "    {:>10} {:>6} {:>4} {:>9} {:>9} {:>8} {:>6} {:>10} {:>8} {:>7} {:>5} {:>7} {:>1}",
            "value",
            "t_end",
            "n",
            "wall s",
            "cpu s",
            "cpu s/t0",
            "x ref",
            "q_sat",
            "bias %",
            "2σ %",
            "noise",
            "PDF L1",
            ""
        );
        for x in rows {
            let default = x.settings == r.defaults_settings && knob != Knob::Reference;
            let _ = writeln!(
                t,
                "    {:>10} {:>6} {:>4} {:>9.2} {:>9.2} {:>8.4} {:>6.2} {:>10.4} {:>+8.2} {:>7.2} {:>5} {:>7.4} {:>1}{}",
                x.value.to_string(),
                x.settings.t_end,
                x.settings.seeds,
                x.wall_seconds,
                x.cpu_seconds,
                x.cpu_seconds / (x.settings.t_end * x.settings.seeds as f64),
                ref_cpu / x.cpu_seconds,
                x.q_sat,
                100.0 * x.q_sat_bias_rel,
                200.0 * x.q_sat_stat_err_rel,
                if x.within_noise { "yes" } else { "NO" },
                x.pdf_distance,
                if x.pareto { "*" } else { "" },
                if default { " (default)" } else { "" },
            );
        }
    }
    for c in r.convergence.iter().filter(|c| c.scene == sc.name) {
        let order = match c.order {
            Some(p) => format!("{p:.2} ({})", c.note),
            None => format!("none: {}", c.note),
        };
        let _ = writeln!(t, "  observed order in dt_drag ({:?}): {order}", c.scheme);
    }
}

fn defaults_table(t: &mut String, r: &Report) {
    let _ = writeln!(
        t,
        "\nDefaults against the reference (targets: |bias| <= max(1 %, σ), speed-up >= \
         {SPEEDUP_TARGET} and under {SPEED_TARGET} s per t0, both on cpu seconds)"
    );
    let _ = writeln!(
        t,
        "  {:>20} {:>8} {:>8} {:>8} {:>6} {:>5} {:>7} {:>9} {:>9} {:>9}  targets met",
        "scene",
        "speed-up",
        "(cpu)",
        "bias %",
        "σ %",
        "noise",
        "PDF L1",
        "t0/wall s",
        "wall s/t0",
        "cpu s/t0"
    );
    for (name, s) in &r.defaults {
        let yn = |b: bool| if b { "yes" } else { "NO" };
        let _ = writeln!(
            t,
            "  {:>20} {:>8.2} {:>8.2} {:>+8.2} {:>6.2} {:>5} {:>7.4} {:>9.2} {:>9.4} {:>9.4}  bias {}, speed-up {}, speed {}",
            name,
            s.speedup_vs_reference,
            s.speedup_vs_reference_cpu,
            100.0 * s.q_sat_bias_rel,
            100.0 * s.q_sat_stat_err_rel,
            yn(s.within_noise),
            s.pdf_distance,
            s.sim_time_per_wall_second,
            s.wall_seconds_per_sim_time,
            s.cpu_seconds_per_sim_time,
            yn(s.meets_bias_target),
            yn(s.meets_speedup_target),
            yn(s.meets_speed_target),
        );
    }
}

fn settings_line(what: &str, s: &Settings) -> String {
    format!(
        "{what}: t_c = {:e}, dt_drag = {}, {:?}, sleep {}, t_end = {}, {} seeds",
        s.t_c,
        s.dt_drag,
        s.scheme,
        if s.sleep { "on" } else { "off" },
        s.t_end,
        s.seeds
    )
}

/// Writes `accuracy.json`, `accuracy.txt` and one `pareto_<scene>` figure per scene.
pub fn write(r: &Report, json: &str, text: &str, dir: &Path) -> Result<Vec<String>> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut written = Vec::new();
    for (name, body) in [("accuracy.json", json), ("accuracy.txt", text)] {
        let p = dir.join(name);
        crate::atomic::write_bytes(&p, body.as_bytes())
            .with_context(|| format!("writing {}", p.display()))?;
        written.push(p.display().to_string());
    }
    for sc in &r.scenes {
        let stem = dir.join(format!("pareto_{}", sc.name));
        figure(r, sc.name, &stem)?;
        written.push(format!("{}.{{svg,png}}", stem.display()));
    }
    Ok(written)
}

fn figure(r: &Report, scene: &str, stem: &Path) -> Result<()> {
    struct Data {
        label: String,
        x: Vec<f64>,
        y: Vec<f64>,
        err: Vec<f64>,
        tags: Vec<String>,
    }
    let mut data = Vec::new();
    for knob in Knob::ALL.into_iter().filter(|&k| k != Knob::Reference) {
        let rows: Vec<&Row> = r
            .rows
            .iter()
            .filter(|x| x.scene == scene && x.knob == knob.name())
            .collect();
        let stat = knob.statistical();
        data.push(Data {
            label: if stat {
                format!("{} (statistical error)", knob.name())
            } else {
                format!("{} (|bias|, bars 2σ)", knob.name())
            },
            x: rows.iter().map(|x| x.cpu_seconds).collect(),
            y: rows.iter().map(|x| pareto_error(x)).collect(),
            err: rows
                .iter()
                .map(|x| {
                    if stat {
                        0.0
                    } else {
                        2.0 * x.q_sat_stat_err_rel
                    }
                })
                .collect(),
            tags: rows.iter().map(|x| x.value.to_string()).collect(),
        });
    }
    let series: Vec<TaggedPoints> = data
        .iter()
        .map(|d| TaggedPoints {
            label: d.label.clone(),
            x: &d.x,
            y: &d.y,
            err: &d.err,
            tags: &d.tags,
        })
        .collect();
    pareto::pareto(
        stem,
        &format!("{scene}: q_sat error against cost ({:?})", r.mode).to_lowercase(),
        "CPU seconds (one core per run, summed over seeds)",
        "relative error of q_sat",
        &series,
        Some((BIAS_TARGET, "1 % target")),
    )
}
