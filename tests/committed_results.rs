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
use sweep::store;

/// The sweeps whose results are committed. A sweep joins this list when its full run is
/// committed (the `.gitignore` lets exactly these files through).
const COMMITTED: [&str; 8] = [
    "hysteresis-log",
    "hysteresis-parabolic",
    "log",
    "log-base10",
    "parabolic",
    "sensitivity-log",
    "threshold",
    "wide",
];

/// Sweeps in progress across sessions: only their `sweep.json`, finished job files and
/// checkpoints are let through, so the next session resumes them (they join COMMITTED,
/// without their job files, when their summary is committed).
const IN_PROGRESS: [&str; 0] = [];

/// The converged references of issue #23 (MODEL.md's numerics, no shortcut), which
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
        assert_eq!(
            summary.fingerprint, shipped.fingerprint,
            "results/{name}/summary.h5 was aggregated from another definition than sweeps/{name}.json: rerun the sweep"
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
        let stored: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join("sweep.json")).expect("results/NAME/sweep.json"),
        )
        .unwrap();
        assert_eq!(stored["fingerprint"], shipped.fingerprint.as_str());
        let report = std::fs::read_to_string(dir.join("report.html")).expect("report.html");
        assert!(
            report.contains(&shipped.fingerprint),
            "report.html of another run"
        );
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
        assert_eq!(summary.fingerprint, shipped.fingerprint, "results/{name}");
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
                report.contains(&shipped.fingerprint),
                "results/{name}: report of another run"
            );
        }
    }
}

#[test]
fn sweeps_in_progress_are_the_shipped_definitions_they_say() {
    // Their committed job files resume only if the directory's definition is the shipped
    // one: a definition changed since would be refused by the next `sweep run`.
    for name in IN_PROGRESS {
        let stored = root().join("results").join(name).join("sweep.json");
        let Ok(text) = std::fs::read_to_string(&stored) else {
            continue; // not started yet
        };
        let stored: serde_json::Value = serde_json::from_str(&text).unwrap();
        let shipped = read_definition(&root().join(format!("sweeps/{name}.json"))).unwrap();
        assert_eq!(
            stored["fingerprint"],
            shipped.fingerprint.as_str(),
            "results/{name}/sweep.json was prepared from another definition than sweeps/{name}.json"
        );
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
