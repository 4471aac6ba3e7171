//! What the accuracy benchmark runs: the scenes, the reference and default settings, the
//! knob values per budget, and from them the rows of the report and the runs they need.
//!
//! Owns every choice of the benchmark (the one place to edit after measuring is
//! [`DEFAULTS`]); it builds scenarios but runs nothing.

use sediment_core::perf;
use sediment_core::scenario::{DragLawChoice, InitialState, KickScheme, PdfConfig};
use sediment_core::{Profile, Scenario};
use serde::Serialize;

/// The numerical settings of an ensemble: everything the benchmark varies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settings {
    /// TC time (`collision.t_c`, t0).
    pub t_c: f64,
    /// Drag interval Δt_d (`drag.interval`, t0).
    pub dt_drag: f64,
    /// Kick scheme (`drag.scheme`).
    pub scheme: KickScheme,
    /// The quiescent-bed shortcut (the stillness policy at its defaults, or off).
    pub sleep: bool,
    /// Run length (`run.t_end`, t0), from the initial bed.
    pub t_end: f64,
    /// Seeds 1 ..= `seeds` (`run.seed`).
    pub seeds: u32,
}

/// **The defaults under test**: what the benchmark calls "defaults" and varies one knob at
/// a time from. Edit these after measuring; the engine's own defaults (docs/model.md's t_c =
/// 1e-6, and so on) are not these and are not changed by them. `t_end` and `seeds` are an
/// overnight sweep's (sweeps/log.json), so the speed-up compares equal statistics.
pub const DEFAULTS: Settings = Settings {
    t_c: 1e-5,
    dt_drag: 0.01,
    scheme: KickScheme::Strang,
    sleep: false,
    t_end: 100.0,
    seeds: 5,
};

/// The converged reference every row is compared with: docs/model.md's t_c, half the default
/// drag interval with the second-order scheme, no shortcut; the same length and seeds as
/// [`DEFAULTS`], so that `speedup_vs_reference` is a ratio of costs at equal statistics.
pub const REFERENCE: Settings = Settings {
    t_c: 1e-6,
    dt_drag: 0.005,
    scheme: KickScheme::Strang,
    sleep: false,
    t_end: 100.0,
    seeds: 5,
};

/// A representative scene: docs/model.md's standard box (L = 32, six layers) at one u*.
#[derive(Debug, Clone, Copy)]
pub struct Scene {
    /// Name in tables, JSON keys and file names.
    pub name: &'static str,
    /// Fluid profile.
    pub profile: Profile,
    /// Shear velocity.
    pub u_star: f64,
    /// Drag law (`auto`: docs/model.md's for the profile).
    pub law: DragLawChoice,
    /// What the scene stands for, measured at t_c = 1e-5 over 20 t0.
    pub regime: &'static str,
    /// Velocity-PDF bins: (v_min, v_max, bins), chosen to resolve this scene's PDF.
    pub pdf: (f64, f64, u32),
    /// t_c values below the reference's that this scene can afford in the full run, each
    /// with its run length as a fraction of the budget's (1e-8 costs ~45 s per t0 even
    /// here).
    pub fine_t_c: &'static [(f64, f64)],
}

/// The scenes. Saturated fluxes and PDF quantiles are from single 20-t0 runs at t_c = 1e-5
/// on the standard scene; thresholds from the shipped sweeps (log about 1–1.5, parabolic
/// about 0.05–0.1).
pub const SCENES: [Scene; 5] = [
    Scene {
        name: "log-creep",
        profile: Profile::Log,
        u_star: 2.0,
        law: DragLawChoice::Auto,
        regime: "log, quadratic drag, near threshold: creep (q_sat ~ 12, median v_x ~ 1)",
        pdf: (-2.0, 8.0, 40),
        fine_t_c: &[],
    },
    Scene {
        name: "log-saltation",
        profile: Profile::Log,
        u_star: 10.0,
        law: DragLawChoice::Auto,
        regime: "log, quadratic drag: saltation (q_sat ~ 330, median v_x ~ 32)",
        pdf: (-10.0, 70.0, 80),
        fine_t_c: &[(1e-7, 1.0), (1e-8, 0.1)],
    },
    Scene {
        name: "log-linear",
        profile: Profile::Log,
        u_star: 3.0,
        law: DragLawChoice::Linear,
        regime: "log, linear drag gamma = 1 (like the DEM comparison): hopping (q_sat ~ 50)",
        pdf: (-2.0, 14.0, 64),
        fine_t_c: &[],
    },
    Scene {
        name: "parabolic-creep",
        profile: Profile::Parabolic,
        u_star: 0.2,
        law: DragLawChoice::Auto,
        regime: "parabolic, linear drag, near threshold: creep (q_sat ~ 13, median v_x ~ 1)",
        pdf: (-2.0, 8.0, 40),
        fine_t_c: &[],
    },
    Scene {
        name: "parabolic-saltation",
        profile: Profile::Parabolic,
        u_star: 1.0,
        law: DragLawChoice::Auto,
        regime: "parabolic, linear drag: saltation (q_sat ~ 240, median v_x ~ 18)",
        pdf: (-10.0, 90.0, 100),
        fine_t_c: &[],
    },
];

/// How much the benchmark spends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The benchmark proper: [`DEFAULTS`] and [`REFERENCE`] as written (hours).
    Full,
    /// The converged reference (t_c = 1e-6) and every knob, with 25 t0 runs of 5 seeds and
    /// a coarser grid (no Lie at 0.005, no t_c below 1e-6, no runs longer than the
    /// defaults'): the figures of BENCHMARKS.md, about an hour on two cores.
    Medium,
    /// Same code path, tiny budgets: 4 t0, 2 seeds, t_c >= 1e-5 (a couple of minutes).
    Quick,
    /// Seconds, for the end-to-end test: a small box, 2 t0, t_c >= 1e-4.
    Tiny,
}

/// The knob values and budgets of one mode.
#[derive(Debug, Clone)]
pub struct Budget {
    /// Which mode.
    pub mode: Mode,
    /// Run length replacing both `t_end`s (None: as written).
    pub t_end: Option<f64>,
    /// Seed count replacing both `seeds` (None: as written).
    pub seeds: Option<u32>,
    /// No t_c below this is run; the reference's is raised to it.
    pub t_c_floor: f64,
    /// Drag intervals, for each scheme.
    pub dt_drag: Vec<f64>,
    /// TC times (each scene's `fine_t_c` are added in the full run).
    pub t_c: Vec<f64>,
    /// Run lengths as factors of the defaults' length.
    pub length_factors: Vec<f64>,
    /// Seed counts.
    pub seed_counts: Vec<u32>,
    /// Box width and layer count replacing the standard scene's (None: L = 32, six layers).
    pub geometry: Option<(f64, u32)>,
}

impl Budget {
    /// The budget of `mode`.
    pub fn new(mode: Mode) -> Self {
        match mode {
            Mode::Full => Budget {
                mode,
                t_end: None,
                seeds: None,
                t_c_floor: 0.0,
                dt_drag: vec![0.04, 0.02, 0.01, 0.005],
                t_c: vec![1e-4, 1e-5, 1e-6],
                length_factors: vec![0.25, 0.5, 1.0, 2.0],
                seed_counts: vec![2, 3, 5, 8],
                geometry: None,
            },
            Mode::Medium => Budget {
                mode,
                t_end: Some(25.0),
                seeds: Some(5),
                t_c_floor: 0.0,
                dt_drag: vec![0.04, 0.02, 0.01],
                t_c: vec![1e-4, 1e-5, 1e-6],
                length_factors: vec![0.25, 0.5, 1.0],
                seed_counts: vec![2, 3, 5],
                geometry: None,
            },
            Mode::Quick => Budget {
                mode,
                t_end: Some(4.0),
                seeds: Some(2),
                t_c_floor: 1e-5,
                dt_drag: vec![0.02, 0.01],
                t_c: vec![1e-4, 1e-5],
                length_factors: vec![0.5, 1.0],
                seed_counts: vec![2, 3],
                geometry: None,
            },
            Mode::Tiny => Budget {
                mode,
                t_end: Some(2.0),
                seeds: Some(2),
                t_c_floor: 1e-4,
                dt_drag: vec![0.04, 0.02, 0.01],
                t_c: vec![1e-3, 1e-4],
                length_factors: vec![0.5, 1.0],
                seed_counts: vec![2, 3],
                geometry: Some((8.0, 3)),
            },
        }
    }

    /// The defaults as this budget runs them.
    pub fn defaults(&self) -> Settings {
        self.apply(DEFAULTS)
    }

    /// The reference as this budget runs it.
    pub fn reference(&self) -> Settings {
        self.apply(REFERENCE)
    }

    fn apply(&self, s: Settings) -> Settings {
        Settings {
            t_c: s.t_c.max(self.t_c_floor),
            t_end: self.t_end.unwrap_or(s.t_end),
            seeds: self.seeds.unwrap_or(s.seeds),
            ..s
        }
    }
}

/// A knob: what a row varies from the defaults.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Knob {
    /// The reference itself (bias 0 by definition).
    Reference,
    /// Δt_d with Strang splitting.
    DtDragStrang,
    /// Δt_d with Lie splitting.
    DtDragLie,
    /// The TC time.
    TC,
    /// The quiescent-bed shortcut.
    Sleep,
    /// Run length.
    TEnd,
    /// Number of seeds.
    Seeds,
}

impl Knob {
    /// Every knob, in report order.
    pub const ALL: [Knob; 7] = [
        Knob::Reference,
        Knob::DtDragStrang,
        Knob::DtDragLie,
        Knob::TC,
        Knob::Sleep,
        Knob::TEnd,
        Knob::Seeds,
    ];

    /// The name in JSON and tables.
    pub fn name(self) -> &'static str {
        match self {
            Knob::Reference => "reference",
            Knob::DtDragStrang => "dt_drag_strang",
            Knob::DtDragLie => "dt_drag_lie",
            Knob::TC => "t_c",
            Knob::Sleep => "sleep",
            Knob::TEnd => "t_end",
            Knob::Seeds => "seeds",
        }
    }

    /// True for the knobs that change only the statistics (not the dynamics): their error
    /// is the statistical one, not the bias.
    pub fn statistical(self) -> bool {
        matches!(self, Knob::TEnd | Knob::Seeds)
    }
}

/// A knob's value: a number, or a word (`on`/`off`, `reference`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// A numeric setting.
    Number(f64),
    /// A named setting.
    Word(&'static str),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(v) if *v != 0.0 && v.abs() < 1e-3 => write!(f, "{v:e}"),
            Value::Number(v) => write!(f, "{v}"),
            Value::Word(w) => f.write_str(w),
        }
    }
}

/// One row of the report: a scene, a knob value and the settings it stands for.
#[derive(Debug, Clone, Copy)]
pub struct RowSpec {
    /// Index into [`SCENES`].
    pub scene: usize,
    /// The knob varied.
    pub knob: Knob,
    /// Its value.
    pub value: Value,
    /// The settings of the ensemble.
    pub settings: Settings,
}

/// The rows of every scene: the reference, then each knob's values from the defaults.
pub fn rows(budget: &Budget) -> Vec<RowSpec> {
    let d = budget.defaults();
    let mut out = Vec::new();
    for (scene, sc) in SCENES.iter().enumerate() {
        let mut push = |knob, value, settings| {
            out.push(RowSpec {
                scene,
                knob,
                value,
                settings,
            })
        };
        push(
            Knob::Reference,
            Value::Word("reference"),
            budget.reference(),
        );
        for (knob, scheme) in [
            (Knob::DtDragStrang, KickScheme::Strang),
            (Knob::DtDragLie, KickScheme::Lie),
        ] {
            for dt in with_default(&budget.dt_drag, d.dt_drag, true) {
                let s = Settings {
                    dt_drag: dt,
                    scheme,
                    ..d
                };
                push(knob, Value::Number(dt), s);
            }
        }
        let mut t_c: Vec<(f64, f64)> = budget.t_c.iter().map(|&t| (t, d.t_end)).collect();
        if budget.mode == Mode::Full {
            t_c.extend(sc.fine_t_c.iter().map(|&(t, f)| (t, f * d.t_end)));
        }
        if !t_c.iter().any(|&(t, _)| t == d.t_c) {
            t_c.push((d.t_c, d.t_end));
        }
        t_c.retain(|&(t, _)| t >= budget.t_c_floor);
        t_c.sort_by(|a, b| b.0.total_cmp(&a.0));
        for (t, t_end) in t_c {
            push(Knob::TC, Value::Number(t), Settings { t_c: t, t_end, ..d });
        }
        for (word, sleep) in [("off", false), ("on", true)] {
            push(Knob::Sleep, Value::Word(word), Settings { sleep, ..d });
        }
        for f in with_default(&budget.length_factors, 1.0, false) {
            let t_end = f * d.t_end;
            push(Knob::TEnd, Value::Number(t_end), Settings { t_end, ..d });
        }
        let mut counts = budget.seed_counts.clone();
        if !counts.contains(&d.seeds) {
            counts.push(d.seeds);
        }
        counts.sort_unstable();
        for n in counts.into_iter().filter(|&n| n >= 2) {
            push(
                Knob::Seeds,
                Value::Number(n as f64),
                Settings { seeds: n, ..d },
            );
        }
    }
    out
}

/// `values` with `default` added if missing, sorted (descending when `descending`).
fn with_default(values: &[f64], default: f64, descending: bool) -> Vec<f64> {
    let mut v = values.to_vec();
    if !v.contains(&default) {
        v.push(default);
    }
    v.sort_by(|a, b| {
        if descending {
            b.total_cmp(a)
        } else {
            a.total_cmp(b)
        }
    });
    v
}

/// The setting of the numerical knobs a run is made under (t_c, drag interval, kick
/// scheme, sleeping): what makes two runs of a scene the same run, the seed and length
/// aside. Not [`sediment_core::Numerics`], which names a preset of the engine.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumericsSetting {
    /// TC time.
    pub t_c: f64,
    /// Drag interval.
    pub dt_drag: f64,
    /// Kick scheme.
    pub scheme: KickScheme,
    /// Sleeping grains.
    pub sleep: bool,
}

impl From<Settings> for NumericsSetting {
    fn from(s: Settings) -> Self {
        NumericsSetting {
            t_c: s.t_c,
            dt_drag: s.dt_drag,
            scheme: s.scheme,
            sleep: s.sleep,
        }
    }
}

/// One simulation to run: a scene, a configuration and a seed, finished at every length
/// some row needs (see `sediment_core::perf::run_to_lengths`).
#[derive(Debug, Clone)]
pub struct SceneRun {
    /// Index into [`SCENES`].
    pub scene: usize,
    /// The configuration.
    pub config: NumericsSetting,
    /// The seed.
    pub seed: u64,
    /// The lengths wanted, ascending, without repeats.
    pub t_ends: Vec<f64>,
}

/// The distinct runs the rows need: rows that share a configuration share its runs (seed
/// k of every ensemble is the same run), and one run serves every length.
pub fn jobs(rows: &[RowSpec]) -> Vec<SceneRun> {
    let mut jobs: Vec<SceneRun> = Vec::new();
    for r in rows {
        let config = NumericsSetting::from(r.settings);
        for seed in 1..=r.settings.seeds as u64 {
            let found = jobs
                .iter_mut()
                .find(|j| j.scene == r.scene && j.config == config && j.seed == seed);
            match found {
                Some(j) => {
                    if !j.t_ends.contains(&r.settings.t_end) {
                        j.t_ends.push(r.settings.t_end);
                        j.t_ends.sort_by(f64::total_cmp);
                    }
                }
                None => jobs.push(SceneRun {
                    scene: r.scene,
                    config,
                    seed,
                    t_ends: vec![r.settings.t_end],
                }),
            }
        }
    }
    jobs
}

/// The scenario of a job: the standard scene with the job's settings, only q(t) and the
/// velocity PDF observed.
pub fn scenario(budget: &Budget, job: &SceneRun) -> Scenario {
    let sc = &SCENES[job.scene];
    let mut s = perf::standard_scene(sc.profile, sc.u_star);
    s.drag.law = sc.law;
    s.collision.t_c = job.config.t_c;
    s.drag.interval = job.config.dt_drag;
    s.drag.scheme = job.config.scheme;
    s.sleep = if job.config.sleep {
        sediment_core::scenario::Sleep::stillness_default()
    } else {
        sediment_core::scenario::Sleep::default()
    };
    s.run.seed = job.seed;
    s.run.t_end = job.t_ends.last().copied().unwrap_or(1.0);
    s.observe.energy = false;
    s.observe.profiles = None;
    s.observe.pdf = Some(PdfConfig {
        v_min: sc.pdf.0,
        v_max: sc.pdf.1,
        bins: sc.pdf.2,
        height_bins: 1,
    });
    if let Some((width, layers)) = budget.geometry {
        s.domain.width = width;
        s.grains.init = InitialState::Bed {
            layers,
            speed: 0.01,
        };
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_scenario_of_every_budget_is_valid() {
        for mode in [Mode::Full, Mode::Medium, Mode::Quick, Mode::Tiny] {
            let b = Budget::new(mode);
            for j in jobs(&rows(&b)) {
                scenario(&b, &j).validate().unwrap();
            }
        }
    }

    #[test]
    fn rows_vary_one_knob_from_the_defaults() {
        let b = Budget::new(Mode::Full);
        let d = b.defaults();
        for r in rows(&b) {
            let s = r.settings;
            let changed = [
                s.t_c != d.t_c,
                s.dt_drag != d.dt_drag || s.scheme != d.scheme,
                s.sleep != d.sleep,
                s.t_end != d.t_end,
                s.seeds != d.seeds,
            ];
            let n = changed.iter().filter(|&&c| c).count();
            match r.knob {
                Knob::Reference => assert_eq!(s, b.reference()),
                // The finest t_c values run shorter (they are expensive).
                Knob::TC => assert!(!changed[1] && !changed[2] && !changed[4]),
                _ => assert!(n <= 1, "{r:?}"),
            }
        }
    }

    #[test]
    fn rows_sharing_a_configuration_share_their_runs() {
        let b = Budget::new(Mode::Quick);
        let rows = rows(&b);
        let jobs = jobs(&rows);
        // Per scene: the reference, the defaults (seeds 1-3, two lengths), Strang 0.02,
        // Lie 0.02 and 0.01, t_c = 1e-4, sleep off.
        let per_scene = 2 + 3 + 2 * 5;
        assert_eq!(jobs.len(), SCENES.len() * per_scene);
        let d = NumericsSetting::from(b.defaults());
        let default_seed1 = jobs
            .iter()
            .find(|j| j.scene == 0 && j.config == d && j.seed == 1)
            .unwrap();
        assert_eq!(default_seed1.t_ends, vec![2.0, 4.0]);
    }

    #[test]
    fn quick_budgets_keep_t_c_at_or_above_their_floor() {
        for mode in [Mode::Quick, Mode::Tiny] {
            let b = Budget::new(mode);
            assert!(rows(&b).iter().all(|r| r.settings.t_c >= b.t_c_floor));
        }
    }
}
