//! The accuracy benchmark's report: rows and per-scene summaries computed from the runs.
//!
//! Owns the report's shape (the `--json` schema) and the targets it is judged against; the
//! numbers come from [`super::stats`] applied to [`super::measure`]'s figures, the text and
//! figures from [`super::render`].

use super::measure::Measurements;
use super::plan::{
    self, Budget, Knob, Mode, NumericsSetting, RowSpec, SceneRun, Settings, Value, SCENES,
};
use super::stats::{self, Comparison};
use crate::analyze::stats::MeanSem;
use anyhow::{bail, Context, Result};
use sediment_core::scenario::KickScheme;
use serde::Serialize;
use std::collections::BTreeMap;

/// How the PDF distance is defined (also in the JSON).
pub const PDF_DISTANCE: &str = "L1 distance sum_i |p_i - p_ref,i| between the ensemble \
    (seed-averaged) probabilities of the v_x bins over the steady part, with the under- and \
    overflow as two more bins: 0 for equal PDFs, 2 for disjoint ones";

/// Relative q_sat bias the issue accepts (1 %), unless the statistical error is larger.
pub const BIAS_TARGET: f64 = 0.01;
/// Speed-up over the reference the issue asks of the defaults (judged on CPU seconds).
pub const SPEEDUP_TARGET: f64 = 5.0;
/// Seconds per simulated t0 on one core the issue asks of the defaults (judged on CPU
/// seconds, which a shared machine does not inflate).
pub const SPEED_TARGET: f64 = 0.02;

/// Everything `sweep bench accuracy` measured.
#[derive(Debug, Serialize)]
pub struct Report {
    /// Budget: full, quick or tiny.
    pub mode: Mode,
    /// What the figures are worth.
    pub note: &'static str,
    /// The defaults as run.
    pub defaults_settings: Settings,
    /// The reference as run.
    pub reference_settings: Settings,
    /// Definition of `pdf_distance`.
    pub pdf_distance: &'static str,
    /// The scenes with their reference figures.
    pub scenes: Vec<SceneSummary>,
    /// One per (scene, knob, value).
    pub rows: Vec<Row>,
    /// The defaults against the reference, per scene name.
    pub defaults: BTreeMap<String, DefaultsSummary>,
    /// Observed order in Δt_d per scene and scheme.
    pub convergence: Vec<Convergence>,
    /// Worker threads.
    pub threads: usize,
    /// Distinct simulations run.
    pub runs: usize,
    /// Wall seconds of all runs added up (one core each).
    pub run_seconds: f64,
    /// CPU seconds of all runs added up.
    pub run_cpu_seconds: f64,
    /// `run_cpu_seconds / run_seconds`: the share of a core the runs got. Well below 1, other
    /// work shared the cores and wall times are inflated: compare the `cpu_` figures.
    pub core_share: f64,
    /// Elapsed wall seconds of the benchmark.
    pub elapsed_seconds: f64,
}

/// A scene and its reference ensemble.
#[derive(Debug, Serialize)]
pub struct SceneSummary {
    /// Scene name.
    pub name: &'static str,
    /// Profile name.
    pub profile: &'static str,
    /// Shear velocity.
    pub u_star: f64,
    /// Drag law in force.
    pub drag_law: String,
    /// What the scene stands for.
    pub regime: &'static str,
    /// Number of grains.
    pub n_grains: usize,
    /// PDF bins: lower edge, upper edge, count.
    pub pdf_bins: (f64, f64, u32),
    /// Reference q_sat (ensemble mean) and its standard error.
    pub q_ref: f64,
    /// Standard error of `q_ref` from the seed scatter.
    pub q_ref_se: f64,
    /// L1 distance between the PDFs of the reference's odd and even seeds: a row's
    /// `pdf_distance` well below this is noise.
    pub pdf_noise_floor: f64,
}

/// One (scene, knob, value) ensemble against the reference.
#[derive(Debug, Serialize)]
pub struct Row {
    /// Scene name.
    pub scene: &'static str,
    /// Knob name.
    pub knob: &'static str,
    /// Knob value.
    pub value: Value,
    /// The settings run (all of them, the varied one included).
    #[serde(flatten)]
    pub settings: Settings,
    /// Wall seconds summed over the seeds, one core.
    pub wall_seconds: f64,
    /// CPU seconds of the runs' threads summed over the seeds.
    pub cpu_seconds: f64,
    /// Wall seconds per simulated t0, whole runs from the initial bed.
    pub wall_seconds_per_sim_time: f64,
    /// Events per simulated t0.
    pub events_per_sim_time: f64,
    /// MeanSem mean over seeds of the per-seed q_sat.
    pub q_sat: f64,
    /// Its standard error from the seed scatter.
    pub q_sat_se: f64,
    /// (q_sat − q_ref) / |q_ref|.
    pub q_sat_bias_rel: f64,
    /// Standard error of that difference, relative (see `stats::Comparison`).
    pub q_sat_stat_err_rel: f64,
    /// |bias| <= 2 × stat_err.
    pub within_noise: bool,
    /// L1 distance of the ensemble PDF from the reference's ([`PDF_DISTANCE`]).
    pub pdf_distance: f64,
    /// On the knob's Pareto front of (CPU seconds, error); the error is |bias| for knobs
    /// of the numerics and the statistical error for `t_end` and `seeds`.
    pub pareto: bool,
}

/// The defaults of one scene against its reference.
#[derive(Debug, Serialize)]
pub struct DefaultsSummary {
    /// Reference wall seconds / defaults wall seconds (equal lengths and seeds).
    pub speedup_vs_reference: f64,
    /// The same ratio of CPU seconds (robust to a shared machine).
    pub speedup_vs_reference_cpu: f64,
    /// Relative q_sat bias of the defaults.
    pub q_sat_bias_rel: f64,
    /// Its statistical error.
    pub q_sat_stat_err_rel: f64,
    /// Whether the bias is within 2 sigma.
    pub within_noise: bool,
    /// PDF distance of the defaults.
    pub pdf_distance: f64,
    /// Simulated t0 per wall second, one core, whole runs from the initial bed.
    pub sim_time_per_wall_second: f64,
    /// Its inverse.
    pub wall_seconds_per_sim_time: f64,
    /// CPU seconds per simulated t0.
    pub cpu_seconds_per_sim_time: f64,
    /// |bias| <= max(1 %, stat_err).
    pub meets_bias_target: bool,
    /// CPU speed-up >= 5.
    pub meets_speedup_target: bool,
    /// CPU seconds per t0 < 0.02: a run's CPU time is its wall time on a core of its own.
    pub meets_speed_target: bool,
}

/// Observed order of convergence in Δt_d for one scene and scheme.
#[derive(Debug, Serialize)]
pub struct Convergence {
    /// Scene name.
    pub scene: &'static str,
    /// Kick scheme.
    pub scheme: KickScheme,
    /// The order, if resolved.
    pub order: Option<f64>,
    /// Why there is none, or which intervals gave it.
    pub note: String,
}

/// Builds the report from the measurements.
pub fn build(
    budget: &Budget,
    specs: &[RowSpec],
    jobs: &[SceneRun],
    m: &Measurements,
    threads: usize,
) -> Result<Report> {
    let mut scenes = Vec::new();
    let mut rows: Vec<Row> = Vec::new();
    for (k, sc) in SCENES.iter().enumerate() {
        let reference = specs
            .iter()
            .find(|r| r.scene == k && r.knob == Knob::Reference)
            .context("no reference row")?;
        let ref_fig = figures(jobs, m, reference)?;
        let ref_q = stats::ensemble(&ref_fig.q);
        if ref_q.mean == 0.0 || !ref_q.mean.is_finite() {
            bail!("{}: the reference q_sat is {}", sc.name, ref_q.mean);
        }
        let ref_pdf = stats::mean_vector(&ref_fig.pdfs.iter().map(|p| &p[..]).collect::<Vec<_>>());
        let halves: [Vec<&[f64]>; 2] = [0, 1].map(|h| {
            ref_fig
                .pdfs
                .iter()
                .skip(h)
                .step_by(2)
                .map(|p| &p[..])
                .collect()
        });
        scenes.push(SceneSummary {
            name: sc.name,
            profile: sc.profile.name(),
            u_star: sc.u_star,
            drag_law: drag_law_name(budget, k),
            regime: sc.regime,
            n_grains: ref_fig.n_grains,
            pdf_bins: sc.pdf,
            q_ref: ref_q.mean,
            q_ref_se: ref_q.sem,
            pdf_noise_floor: stats::l1(
                &stats::mean_vector(&halves[0]),
                &stats::mean_vector(&halves[1]),
            ),
        });
        for spec in specs.iter().filter(|r| r.scene == k) {
            let f = figures(jobs, m, spec)?;
            let q = stats::ensemble(&f.q);
            let c: Comparison = stats::compare(&q, &ref_q, spec.knob == Knob::Reference);
            let pdf = stats::mean_vector(&f.pdfs.iter().map(|p| &p[..]).collect::<Vec<_>>());
            let sim_time = spec.settings.t_end * spec.settings.seeds as f64;
            rows.push(Row {
                scene: sc.name,
                knob: spec.knob.name(),
                value: spec.value,
                settings: spec.settings,
                wall_seconds: f.wall,
                cpu_seconds: f.cpu,
                wall_seconds_per_sim_time: f.wall / sim_time,
                events_per_sim_time: f.events as f64 / sim_time,
                q_sat: q.mean,
                q_sat_se: q.sem,
                q_sat_bias_rel: c.bias_rel,
                q_sat_stat_err_rel: c.stat_err_rel,
                within_noise: c.within_noise,
                pdf_distance: stats::l1(&pdf, &ref_pdf),
                pareto: false,
            });
        }
    }
    mark_pareto(&mut rows);
    let defaults = defaults_summaries(budget, &rows);
    let convergence = convergence(&rows);
    let last = || m.runs.iter().filter_map(|r| r.last());
    let run_seconds: f64 = last().map(|f| f.wall_seconds).sum();
    let run_cpu_seconds: f64 = last().map(|f| f.cpu_seconds).sum();
    Ok(Report {
        mode: budget.mode,
        note: match budget.mode {
            Mode::Full => "full budgets (100 t0, 5 seeds, t_c down to 1e-8)",
            Mode::Medium => {
                "MEDIUM budgets (25 t0 runs, 5 seeds, reference t_c = 1e-6): the figures of \
                 BENCHMARKS.md"
            }
            Mode::Quick => {
                "QUICK budgets (4 t0 runs, 2 seeds, t_c >= 1e-5, reference t_c = 1e-5): \
                 a check that the benchmark works, not converged figures"
            }
            Mode::Tiny => "TINY budgets (small box, 2 t0, t_c >= 1e-4): for the test suite only",
        },
        defaults_settings: budget.defaults(),
        reference_settings: budget.reference(),
        pdf_distance: PDF_DISTANCE,
        scenes,
        rows,
        defaults,
        convergence,
        threads,
        runs: last().count(),
        run_seconds,
        run_cpu_seconds,
        core_share: run_cpu_seconds / run_seconds,
        elapsed_seconds: m.elapsed_seconds,
    })
}

/// A row's runs, seeds 1 ..= n at its length.
struct RowFigures {
    q: Vec<f64>,
    pdfs: Vec<Vec<f64>>,
    wall: f64,
    cpu: f64,
    events: u64,
    n_grains: usize,
}

fn figures(jobs: &[SceneRun], m: &Measurements, spec: &RowSpec) -> Result<RowFigures> {
    let config = NumericsSetting::from(spec.settings);
    let mut f = RowFigures {
        q: Vec::new(),
        pdfs: Vec::new(),
        wall: 0.0,
        cpu: 0.0,
        events: 0,
        n_grains: 0,
    };
    for seed in 1..=spec.settings.seeds as u64 {
        let r = m
            .get(jobs, spec.scene, config, seed, spec.settings.t_end)
            .with_context(|| format!("no run for {spec:?} seed {seed}"))?;
        f.q.push(r.q_sat);
        f.pdfs.push(r.pdf.clone());
        f.wall += r.wall_seconds;
        f.cpu += r.cpu_seconds;
        f.events += r.events;
        f.n_grains = r.n_grains;
    }
    Ok(f)
}

fn drag_law_name(budget: &Budget, scene: usize) -> String {
    let job = SceneRun {
        scene,
        config: NumericsSetting::from(budget.defaults()),
        seed: 1,
        t_ends: vec![1.0],
    };
    format!("{:?}", plan::scenario(budget, &job).drag_law()).to_lowercase()
}

/// The error a knob's Pareto front is drawn against.
pub(super) fn pareto_error(r: &Row) -> f64 {
    if knob_of(r).statistical() {
        r.q_sat_stat_err_rel
    } else {
        r.q_sat_bias_rel.abs()
    }
}

pub(super) fn knob_of(r: &Row) -> Knob {
    Knob::ALL
        .into_iter()
        .find(|k| k.name() == r.knob)
        .unwrap_or(Knob::Reference)
}

fn mark_pareto(rows: &mut [Row]) {
    for sc in SCENES {
        for knob in Knob::ALL {
            let idx: Vec<usize> = (0..rows.len())
                .filter(|&i| rows[i].scene == sc.name && rows[i].knob == knob.name())
                .collect();
            let pts: Vec<(f64, f64)> = idx
                .iter()
                .map(|&i| (rows[i].cpu_seconds, pareto_error(&rows[i])))
                .collect();
            for (&i, on) in idx.iter().zip(stats::pareto_front(&pts)) {
                rows[i].pareto = on;
            }
        }
    }
}

fn defaults_summaries(budget: &Budget, rows: &[Row]) -> BTreeMap<String, DefaultsSummary> {
    let d = budget.defaults();
    let mut out = BTreeMap::new();
    for sc in SCENES {
        let of_scene = || rows.iter().filter(move |r| r.scene == sc.name);
        let (Some(def), Some(reference)) = (
            of_scene().find(|r| r.settings == d && r.knob != "reference"),
            of_scene().find(|r| r.knob == "reference"),
        ) else {
            continue;
        };
        let per_t0 = def.wall_seconds_per_sim_time;
        let cpu_per_t0 = def.cpu_seconds / (d.t_end * d.seeds as f64);
        let speedup_cpu = reference.cpu_seconds / def.cpu_seconds;
        out.insert(
            sc.name.to_string(),
            DefaultsSummary {
                speedup_vs_reference: reference.wall_seconds / def.wall_seconds,
                speedup_vs_reference_cpu: speedup_cpu,
                q_sat_bias_rel: def.q_sat_bias_rel,
                q_sat_stat_err_rel: def.q_sat_stat_err_rel,
                within_noise: def.within_noise,
                pdf_distance: def.pdf_distance,
                sim_time_per_wall_second: 1.0 / per_t0,
                wall_seconds_per_sim_time: per_t0,
                cpu_seconds_per_sim_time: cpu_per_t0,
                meets_bias_target: def.q_sat_bias_rel.abs()
                    <= BIAS_TARGET.max(def.q_sat_stat_err_rel),
                meets_speedup_target: speedup_cpu >= SPEEDUP_TARGET,
                meets_speed_target: cpu_per_t0 < SPEED_TARGET,
            },
        );
    }
    out
}

fn convergence(rows: &[Row]) -> Vec<Convergence> {
    let mut out = Vec::new();
    for sc in SCENES {
        for (knob, scheme) in [
            (Knob::DtDragStrang, KickScheme::Strang),
            (Knob::DtDragLie, KickScheme::Lie),
        ] {
            let pts: Vec<(f64, MeanSem)> = rows
                .iter()
                .filter(|r| r.scene == sc.name && r.knob == knob.name())
                .map(|r| {
                    let e = MeanSem {
                        n: r.settings.seeds as usize,
                        mean: r.q_sat,
                        sem: r.q_sat_se,
                    };
                    (r.settings.dt_drag, e)
                })
                .collect();
            let (order, note) = match stats::observed_order(&pts) {
                Ok(p) => (
                    Some(p),
                    "from the coarsest resolved triple of intervals".into(),
                ),
                Err(why) => (None, why),
            };
            out.push(Convergence {
                scene: sc.name,
                scheme,
                order,
                note,
            });
        }
    }
    out
}
