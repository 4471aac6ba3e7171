//! The reproduced results of the shipped overnight sweeps, committed under `results/NAME/`
//! (`summary.h5`, `sweep.json`, `plots/*.svg`, `report.html`): each summary is a valid file
//! of the current layout, aggregated from exactly the jobs the shipped definition
//! `sweeps/NAME.json` expands to now. A definition or an engine default changed without
//! a rerun changes the fingerprint or the job ids, and fails here. A copy of the
//! committed summary and `sweep.json` alone (no job files) is enough for `sweep report`.

#[path = "support.rs"]
mod support;
use std::path::{Path, PathBuf};
use support::*;
use sweep::define::read_definition;
use sweep::results::sweep_dir::{self, SweepDir};
use sweep::store;

/// The sweeps whose results are committed. A sweep joins this list when its full run is
/// committed (the `.gitignore` lets exactly these files through).
const COMMITTED: [&str; 14] = [
    "bed-age-500",
    "feedback-log",
    "feedback-parabolic",
    "hysteresis-log",
    "hysteresis-parabolic",
    "log",
    "log-base10",
    "onset-saltation-height",
    "onset-saltation-height-base10",
    "parabolic",
    "sensitivity-log",
    "stress-budget",
    "threshold",
    "wide",
];

/// Sweeps in progress across sessions: only their `sweep.json`, finished job files and
/// checkpoints are let through, so the next session resumes them (they join COMMITTED,
/// without their job files, when their summary is committed).
const IN_PROGRESS: [&str; 0] = [];

/// The converged references of issue #23 (docs/model.md's numerics, no shortcut), which
/// `sweep bench sleep` and `sweep compare` judge the shortcuts against: their summary,
/// `sweep.json`, report and figures, no job files (so `sweep compare` reads them from their
/// summaries: every z, no PDF test). A reference may hold fewer
/// jobs than its definition expands to (at the resting points one seed of two finished:
/// the model costs hours a job there); what it holds is stated in BENCHMARKS.md.
const REFERENCES: [&str; 3] = ["reference-moving", "reference-rest", "reference-saltating"];

/// References whose jobs ran under an earlier job identity: `reference-rest` ran on the
/// engine of `21212a4`, before the sleep-policy redesign changed how a scenario spells its
/// (unchanged, off) sleeping and so every job id; its jobs are those of the same
/// definition under that engine. Only their fingerprint and count are checked.
const EARLIER_IDENTITY: [&str; 1] = ["reference-rest"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The fingerprint of `results/NAME`'s own definition (its `sweep.json`), after checking
/// that it is the shipped one: the same sweep by [`same_by_value`] (numbers as numbers, the
/// description, which is commentary, left out), so a reworded description needs no rerun.
///
/// [`same_by_value`]: sweep::define::identity::same_by_value
fn stored_fingerprint(name: &str, shipped: &sweep::define::Expanded) -> String {
    let dir = SweepDir::new(root().join("results").join(name));
    let stored = sweep_dir::load(&dir).unwrap_or_else(|e| panic!("results/{name}/sweep.json: {e}"));
    assert!(
        sweep::define::identity::same_by_value(&stored.def, &shipped.def),
        "results/{name}/sweep.json was prepared from another definition than sweeps/{name}.json: rerun the sweep"
    );
    stored.fingerprint
}

/// `results/NAME`, its summary and the shipped definition `sweeps/NAME.json`.
fn committed(name: &str) -> (PathBuf, store::Summary, sweep::define::Expanded) {
    let dir = root().join("results").join(name);
    let summary = store::read_summary(&dir.join("summary.h5"))
        .unwrap_or_else(|e| panic!("results/{name}/summary.h5: {e}"));
    let shipped = read_definition(&root().join(format!("sweeps/{name}.json")))
        .unwrap_or_else(|e| panic!("sweeps/{name}.json: {e}"));
    (dir, summary, shipped)
}

#[test]
fn committed_summaries_are_current_and_match_the_shipped_definitions() {
    for name in COMMITTED {
        let (dir, summary, shipped) = committed(name);
        let fingerprint = stored_fingerprint(name, &shipped);
        assert_eq!(
            summary.fingerprint, fingerprint,
            "results/{name}/summary.h5 was aggregated from another definition than its sweep.json"
        );
        let mut held = summary.jobs.job_id.clone();
        let mut expected: Vec<String> = shipped.jobs.iter().map(|j| j.id.clone()).collect();
        held.sort();
        expected.sort();
        assert_eq!(
            held, expected,
            "results/{name}/summary.h5 does not hold every job of sweeps/{name}.json as it expands now (an engine default changed?): rerun the sweep"
        );
        assert_eq!(summary.jobs_total, expected.len() as u64);
        let report = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
        assert!(report.contains(&fingerprint), "report.html of another run");
        let svgs = std::fs::read_dir(dir.join("plots"))
            .expect("results/NAME/plots")
            .filter(|e| e.as_ref().unwrap().path().extension() == Some("svg".as_ref()))
            .count();
        assert!(svgs > 0, "results/{name}/plots holds no figure");
    }
}

#[test]
fn gitignore_lets_through_exactly_the_committed_results() {
    let text = std::fs::read_to_string(root().join(".gitignore")).unwrap();
    let mut let_through: Vec<String> = text
        .lines()
        .filter_map(|l| l.strip_prefix("!results/"))
        .filter_map(|l| l.split('/').next())
        .filter(|d| !d.is_empty() && *d != ".gitkeep")
        .map(str::to_string)
        .collect();
    let_through.sort();
    let_through.dedup();
    let mut committed: Vec<String> = COMMITTED
        .iter()
        .chain(&IN_PROGRESS)
        .chain(&REFERENCES)
        .map(|s| s.to_string())
        .collect();
    committed.sort();
    assert_eq!(let_through, committed);
    // An in-progress sweep lets through its definition and jobs, never a summary: a
    // summary of it would be a result claimed before it is finished.
    for name in IN_PROGRESS {
        for line in text
            .lines()
            .filter(|l| l.starts_with(&format!("!results/{name}/")))
        {
            let rest = &line[format!("!results/{name}/").len()..];
            assert!(
                ["", "sweep.json", "jobs/", "jobs/*.h5", "jobs/*.ckpt.json"].contains(&rest),
                ".gitignore lets through {line} of the sweep in progress {name}"
            );
        }
    }
}

#[test]
fn committed_references_hold_only_jobs_of_their_definitions() {
    for name in REFERENCES {
        let (dir, summary, shipped) = committed(name);
        let fingerprint = stored_fingerprint(name, &shipped);
        assert_eq!(summary.fingerprint, fingerprint, "results/{name}");
        let expected: Vec<&String> = shipped.jobs.iter().map(|j| &j.id).collect();
        assert!(
            !summary.jobs.job_id.is_empty(),
            "results/{name} holds no job"
        );
        assert!(
            summary.jobs.job_id.len() <= expected.len(),
            "results/{name}"
        );
        assert_eq!(summary.jobs_total, expected.len() as u64, "results/{name}");
        for id in &summary.jobs.job_id {
            assert!(
                EARLIER_IDENTITY.contains(&name) || expected.contains(&id),
                "results/{name}/summary.h5 holds job {id}, not one of sweeps/{name}.json"
            );
        }
        // Job files, where committed, are exactly the summary's.
        let mut files: Vec<String> = std::fs::read_dir(dir.join("jobs"))
            .map(|d| {
                d.flatten()
                    .filter_map(|e| {
                        let p = e.path();
                        (p.extension()? == "h5")
                            .then(|| p.file_stem()?.to_str().map(String::from))?
                    })
                    .collect()
            })
            .unwrap_or_default();
        if !files.is_empty() {
            let mut held = summary.jobs.job_id.clone();
            files.sort();
            held.sort();
            assert_eq!(files, held, "results/{name}/jobs against its summary");
        }
        // `sweep report` draws a published directory only when its summary holds every
        // job; a partial reference is its summary alone.
        if summary.jobs.job_id.len() == expected.len() {
            let report = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
            assert!(
                report.contains(&fingerprint),
                "results/{name}: report of another run"
            );
        }
    }
}

#[test]
fn sweeps_in_progress_are_the_shipped_definitions_they_say() {
    // Their committed job files resume only if the directory's definition is the shipped
    // one (up to its description): another would be refused by the next `sweep run`.
    for name in IN_PROGRESS {
        if !root()
            .join("results")
            .join(name)
            .join("sweep.json")
            .exists()
        {
            continue; // not started yet
        }
        let shipped = read_definition(&root().join(format!("sweeps/{name}.json"))).unwrap();
        stored_fingerprint(name, &shipped);
    }
}

#[test]
fn a_reader_regenerates_the_report_from_the_committed_files_alone() {
    for name in COMMITTED {
        let scratch = scratch(&format!("committed_{name}"));
        let dir = scratch.join(name);
        std::fs::create_dir_all(&dir).unwrap();
        for file in ["summary.h5", "sweep.json", "movies.h5"] {
            let from = root().join("results").join(name).join(file);
            if from.exists() || file != "movies.h5" {
                std::fs::copy(from, dir.join(file)).unwrap();
            }
        }
        ok(sweep().arg("report").arg(&dir));
        let page = std::fs::read_to_string(dir.join("report.html")).unwrap();
        let committed =
            std::fs::read_to_string(root().join("results").join(name).join("report.html")).unwrap();
        // The same figures as the committed page, and every job done.
        let figures = |p: &str| p.matches("<svg").count();
        assert_eq!(figures(&page), figures(&committed), "results/{name}");
        let movies = |p: &str| p.matches("data:image/gif;base64,").count();
        assert_eq!(movies(&page), movies(&committed), "results/{name}: movies");
        assert!(!page.contains(">pending<"), "a job shown as not done");
        assert!(
            committed.len() < MAX_REPORT_BYTES,
            "results/{name}/report.html is {} bytes",
            committed.len()
        );
    }
}

/// A committed report stays under 8 MB, movies included.
const MAX_REPORT_BYTES: usize = 8 << 20;

#[test]
fn committed_movie_frames_hold_the_q_of_their_job_at_that_instant() {
    let mut checked = 0;
    for name in COMMITTED {
        let dir = root().join("results").join(name);
        let clips = store::movies::read_movies(&dir.join("movies.h5"))
            .unwrap_or_else(|e| panic!("results/{name}/movies.h5: {e}"));
        if clips.is_empty() {
            continue; // a sweep run before frames existed (threshold)
        }
        let summary = store::read_summary(&dir.join("summary.h5")).unwrap();
        for c in &clips {
            let e = summary
                .ensembles
                .iter()
                .find(|e| e.label == c.ensemble)
                .unwrap_or_else(|| panic!("{}: no ensemble {}", name, c.ensemble));
            let i = e.u_star.iter().position(|&u| u == c.u_star).unwrap();
            assert_eq!(
                e.flux.first_seed[i],
                u64::from(c.seed_index),
                "{}",
                c.group()
            );
            let (_, q, _) = e.flux.row(i);
            let m = &c.frames;
            assert!(m.len() >= 2, "{}: {} frames", c.group(), m.len());
            for f in 0..m.len() {
                let k = m.sample[f] as usize;
                let scale = q[k].abs().max(1.0);
                assert!(
                    (m.q(f) - q[k]).abs() < 1e-5 * scale,
                    "results/{name} {} frame {f}: q {} from the frame, {} stored",
                    c.group(),
                    m.q(f),
                    q[k]
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 0, "no committed movie");
}

// The cost model's prior (`define/cost.rs`) against the committed sweeps' own job times.

/// The committed sweeps the cost table is the mean of, and whose summed job time its
/// projection must hold: every one that ran the standard scene and reading (the 32-wide
/// box, six layers, docs/model.md's κ, y0 and drag) under the production preset as it is now.
const COST_TABLE_SWEEPS: [&str; 5] = [
    "log",
    "parabolic",
    "threshold",
    "hysteresis-log",
    "hysteresis-parabolic",
];

/// The other committed sweeps and why the forecast is not held to them (each checked
/// below against their jobs: none ran the standard scene under the preset as it is now).
const NOT_COST_SWEEPS: [(&str, &str); 9] = [
    ("feedback-log", "fluid feedback on"),
    ("feedback-parabolic", "fluid feedback on"),
    (
        "onset-saltation-height-base10",
        "the base-10 reading (κ, C_D ρ_f/ρ_p)",
    ),
    (
        "wide",
        "the velocity floor 0.03 of the preset before 2026-12-23 (and a 128-wide box)",
    ),
    (
        "log-base10",
        "the velocity floor 0.03, and the base-10 reading (κ, C_D ρ_f/ρ_p)",
    ),
    (
        "sensitivity-log",
        "the velocity floor 0.03, and other readings one at a time",
    ),
    (
        "reference-moving",
        "docs/model.md's numerics (t_c = 1e-6, no shortcut)",
    ),
    (
        "reference-rest",
        "docs/model.md's numerics (t_c = 1e-6, no shortcut)",
    ),
    (
        "reference-saltating",
        "docs/model.md's numerics (t_c = 1e-6, no shortcut)",
    ),
];

/// Committed sweeps of the standard scene under the preset whose wall times do not measure
/// the job: they ran at low priority beside builds and tests, so their seconds are the
/// machine's load (each checked below to be the standard scene, or it would say why not).
const TIMED_UNDER_LOAD: [(&str, &str); 3] = [
    (
        "bed-age-500",
        "ran at nice 19 beside two sessions' builds and tests: 4.5x the projected job time",
    ),
    (
        "onset-saltation-height",
        "ran beside two helpers' builds on the same 2 cores: 16 min 58 s wall and 33 min 50 s of job time for 11 min 9 s of CPU",
    ),
    (
        "stress-budget",
        "ran beside builds on the same 2 cores: 11 min 26 s wall and 22 min 45 s of job time for 9 min 47 s of CPU",
    ),
];

/// The scenarios of `results/NAME/sweep.json` by job id.
fn stored_scenarios(name: &str) -> std::collections::BTreeMap<String, sediment_core::Scenario> {
    let text = std::fs::read_to_string(root().join("results").join(name).join("sweep.json"))
        .unwrap_or_else(|e| panic!("results/{name}/sweep.json: {e}"));
    let stored: serde_json::Value = serde_json::from_str(&text).unwrap();
    stored["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| {
            let s = serde_json::from_value(j["scenario"].clone())
                .unwrap_or_else(|e| panic!("results/{name}: a job's scenario: {e}"));
            (j["id"].as_str().unwrap().to_string(), s)
        })
        .collect()
}

/// Whether a job ran the standard scene and reading under the production preset as it is
/// now (the fields that set its cost; u*, t_end and the observers aside).
fn standard_production(s: &sediment_core::Scenario) -> bool {
    let p = sediment_core::Numerics::Production.scenario();
    s.domain == p.domain
        && s.grains == p.grains
        && s.gravity == p.gravity
        && s.collision == p.collision
        && s.sleep == p.sleep
        && s.drag == p.drag
        && (s.fluid.kappa, s.fluid.y0) == (p.fluid.kappa, p.fluid.y0)
        && s.fluid.feedback == p.fluid.feedback
}

/// (profile, u*, simulated t0, grain factor, wall seconds, projected seconds) of every job of a
/// committed sweep. The simulated time is the job's `t_stop`: `run.t_end` unless the adaptive
/// stop ended it earlier, and the projection is the table's for that time (before a run, an
/// adaptive job is projected at its maximum, which the ETA's correction then scales).
fn job_costs(name: &str) -> Vec<(String, f64, f64, f64, f64, f64)> {
    let (_, summary, _) = committed(name);
    let scenarios = stored_scenarios(name);
    let j = &summary.jobs;
    (0..j.job_id.len())
        .map(|k| {
            let s = &scenarios[&j.job_id[k]];
            (
                j.profile[k].clone(),
                j.u_star[k],
                j.t_stop[k],
                sweep::define::cost::grain_factor(s),
                j.wall_seconds[k],
                sweep::define::cost::projected_seconds(s) * j.t_stop[k] / s.run.t_end,
            )
        })
        .collect()
}

#[test]
fn every_committed_sweep_is_in_the_cost_table_or_says_why_not() {
    let mut all: Vec<&str> = COMMITTED.iter().chain(&REFERENCES).copied().collect();
    let mut classified: Vec<&str> = COST_TABLE_SWEEPS
        .iter()
        .copied()
        .chain(NOT_COST_SWEEPS.iter().map(|(n, _)| *n))
        .chain(TIMED_UNDER_LOAD.iter().map(|(n, _)| *n))
        .collect();
    all.sort();
    classified.sort();
    assert_eq!(all, classified);
    for name in COST_TABLE_SWEEPS {
        for (id, s) in stored_scenarios(name) {
            assert!(standard_production(&s), "results/{name} job {id}");
        }
    }
    for (name, why) in NOT_COST_SWEEPS {
        assert!(
            stored_scenarios(name).values().any(|s| !standard_production(s)),
            "results/{name} ran the standard scene under the preset: it belongs in the cost table (left out for {why})"
        );
    }
    for (name, why) in TIMED_UNDER_LOAD {
        assert!(
            stored_scenarios(name).values().all(standard_production),
            "results/{name} is not the standard scene under the preset: say so in NOT_COST_SWEEPS ({why})"
        );
    }
}

#[test]
fn the_cost_table_is_the_mean_job_time_per_t0_of_the_production_sweeps() {
    use sweep::define::cost;
    let mut per_point: std::collections::BTreeMap<(String, u64), Vec<f64>> = Default::default();
    for name in COST_TABLE_SWEEPS {
        for (profile, u, t_end, grains, wall, _) in job_costs(name) {
            per_point
                .entry((profile, u.to_bits()))
                .or_default()
                .push(wall / (t_end * grains));
        }
    }
    for (profile, table) in [("log", &cost::LOG[..]), ("parabolic", &cost::PARABOLIC[..])] {
        let measured: Vec<(f64, f64)> = per_point
            .iter()
            .filter(|((p, _), _)| p == profile)
            .map(|((_, u), v)| (f64::from_bits(*u), v.iter().sum::<f64>() / v.len() as f64))
            .collect();
        let grid: Vec<f64> = table.iter().map(|p| p.0).collect();
        let mut measured_grid: Vec<f64> = measured.iter().map(|p| p.0).collect();
        measured_grid.sort_by(f64::total_cmp);
        assert_eq!(
            grid, measured_grid,
            "{profile}: the table's u* are the sweeps'"
        );
        for (u, mean) in measured {
            let (_, c) = table.iter().find(|p| p.0 == u).unwrap();
            // Three significant digits, as the table is written.
            let rounded: f64 = format!("{mean:.2e}").parse().unwrap();
            assert_eq!(*c, rounded, "{profile} u* = {u}: mean {mean}");
        }
    }
}

#[test]
fn the_cost_forecast_holds_each_production_sweep_within_30_percent() {
    let mut lines = Vec::new();
    for name in COST_TABLE_SWEEPS {
        let jobs = job_costs(name);
        let measured: f64 = jobs.iter().map(|j| j.4).sum();
        let projected: f64 = jobs.iter().map(|j| j.5).sum();
        let error = projected / measured - 1.0;
        lines.push(format!(
            "{name}: projected {projected:.0} s, measured {measured:.0} s, {:+.0} %",
            100.0 * error
        ));
        assert!(error.abs() < 0.30, "{}", lines.join("\n"));
    }
    println!("{}", lines.join("\n"));
}

// What issue #40 asked of every committed summary: no statistic shown where it means
// nothing.

#[test]
fn no_committed_burst_share_lies_outside_0_1_and_the_undefined_ratio_is_gone() {
    let mut checked = 0;
    for name in COMMITTED.iter().chain(&REFERENCES) {
        let dir = root().join("results").join(name);
        let summary = store::read_summary(&dir.join("summary.h5")).unwrap();
        let Some(b) = &summary.bursts else {
            continue; // aggregated before bursts were found
        };
        // The shares a summary holds: of the considered samples in bursts, per job.
        for (k, f) in b.jobs.time_fraction.iter().enumerate() {
            assert!(
                f.is_nan() || (0.0..=1.0).contains(f),
                "results/{name} job {}: burst time share {f}",
                summary.jobs.job_id[k]
            );
        }
        // The burst flux replaced the share of the net flux (undefined at rest); every
        // summary with bursts carries it, NaN only where it is not known.
        assert_eq!(
            b.jobs.burst_flux.len(),
            summary.jobs.job_id.len(),
            "results/{name}: no burst flux (run `sweep upgrade`)"
        );
        // A burst keeps the dips between its runs above threshold, so its net flux is negative
        // where the bed slides back within it. Under the fixed profile no committed burst does;
        // under feedback, where the slowed fluid lets a bed relax after a burst, a few do
        // (feedback-log at rho_f/rho_p = 0.0168, u* 3-6: -1.1e-3 to -1e-5 l0^2/t0).
        let fed_back = stored_scenarios(name)
            .values()
            .any(|s| s.fluid.feedback.is_some());
        assert!(
            b.jobs
                .burst_flux
                .iter()
                .all(|q| q.is_nan() || (q.is_finite() && (fed_back || *q >= 0.0))),
            "results/{name}: {:?}",
            b.jobs.burst_flux
        );
        for p in &b.ensembles {
            assert!(p
                .burst_flux_n
                .iter()
                .zip(&p.n_intermittent)
                .all(|(n, i)| n <= i));
        }
        let objects = store::objects(&dir.join("summary.h5")).unwrap();
        assert!(
            !objects
                .iter()
                .any(|(_, n, _)| n.starts_with("burst_flux_share")),
            "results/{name} still holds the bursts' share of the net flux"
        );
        checked += 1;
    }
    assert!(checked > 0, "no committed summary has bursts");
}

#[test]
fn every_committed_fit_outside_its_domain_carries_its_flag() {
    use sweep::analyze::fit;
    use sweep::laws::Law;
    let mut flagged = 0;
    for name in COMMITTED.iter().chain(&REFERENCES) {
        let summary = committed(name).1;
        for f in &summary.fits {
            let what = format!("results/{name} {} {}", f.ensemble, f.law);
            let flag = f
                .flag
                .as_deref()
                .unwrap_or_else(|| panic!("{what}: not checked"));
            // Read off the parameters by name, independently of the check's own code.
            let value = |p: &str| f.params.iter().position(|n| n == p).map(|i| f.values[i]);
            let outside = value("a").is_some_and(|a| a <= 0.0)
                || value("u_t").is_some_and(|u| u < 0.0)
                || value("q0").is_some_and(|q| q < 0.0)
                || value("n").is_some_and(|n| !(1.0..=3.0).contains(&n));
            if outside {
                assert!(
                    !flag.is_empty(),
                    "{what}: {:?} outside the domain, unflagged",
                    f.values
                );
            }
            // And the flag is the check's on the fit's own points.
            let law = Law::ALL.into_iter().find(|l| l.name() == f.law).unwrap();
            let e = summary
                .ensembles
                .iter()
                .find(|e| e.label == f.ensemble)
                .unwrap();
            let u = sweep::analyze::upgrade::fit_u_stars(f, e);
            assert_eq!(flag, fit::flags(law, &f.values, &u).join("; "), "{what}");
            flagged += usize::from(!flag.is_empty());
            // A flagged fit gives no headline figure.
            if !flag.is_empty() {
                if let Some(r) = summary.headline.iter().find(|r| r.ensemble == f.ensemble) {
                    use sweep::store::headline_col as col;
                    let at = match law {
                        Law::Power => Some(col::U_T_POWER),
                        Law::QuadraticShifted => Some(col::U_T_SHIFTED),
                        _ => None,
                    };
                    assert!(
                        at.is_none_or(|k| r.values[k].is_nan()),
                        "{what}: in the headline"
                    );
                }
            }
        }
    }
    assert!(
        flagged > 0,
        "no committed fit is flagged: the check is not reached"
    );
}

/// The engine still computes what the committed sweeps hold: the log sweep's cheapest job
/// that is its ensemble's first seed (so its whole q(t) is in the summary), rerun now from
/// its stored scenario, gives the stored q(t), q_sat and t_stop bit for bit. An engine change
/// meant to leave a scenario's physics alone (fluid feedback, off unless asked for) fails here
/// if it moves one bit of a job that ran before it.
#[test]
fn a_committed_job_rerun_now_gives_its_stored_flux_bit_for_bit() {
    let (_, summary, _) = committed("log");
    let scenarios = stored_scenarios("log");
    let j = &summary.jobs;
    let first_of = |k: usize| {
        let e = summary
            .ensembles
            .iter()
            .find(|e| e.label == j.ensemble[k])?;
        let i = e.u_star.iter().position(|&u| u == j.u_star[k])?;
        (e.flux.first_seed[i] == j.seed_index[k]).then_some((e, i))
    };
    let k = (0..j.job_id.len())
        .filter(|&k| first_of(k).is_some())
        .min_by(|&a, &b| j.wall_seconds[a].total_cmp(&j.wall_seconds[b]))
        .expect("a first-seed job");
    let (e, i) = first_of(k).unwrap();
    let s = &scenarios[&j.job_id[k]];
    assert!(s.fluid.feedback.is_none(), "a job of before the feedback");
    let mut sim = sediment_core::Simulation::new(s).unwrap();
    sim.run_to_end().unwrap();
    let out = sim.finish();
    let (t, q, _) = e.flux.row(i);
    let flux = out.flux.expect("the sweep records q(t)");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let what = format!("results/log job {} (u* = {})", j.job_id[k], j.u_star[k]);
    assert_eq!(bits(&flux.t), bits(t), "{what}: t");
    assert_eq!(bits(&flux.q), bits(q), "{what}: q(t)");
    assert_eq!(out.t_end.to_bits(), j.t_stop[k].to_bits(), "{what}: t_stop");
    let q_sat = out.steady.map_or(f64::NAN, |st| st.q_sat);
    let same = q_sat.to_bits() == j.q_sat[k].to_bits() || (q_sat.is_nan() && j.q_sat[k].is_nan());
    assert!(same, "{what}: q_sat {q_sat}, stored {}", j.q_sat[k]);
}
