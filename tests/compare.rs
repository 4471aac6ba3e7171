//! `sweep compare REF DIR`: a sweep compared with itself run again agrees exactly (z = 0,
//! PDF p = 1, the same events: the engine is deterministic); one whose physics differs
//! (doubled gravity) is flagged; a reference whose job files are gone is read from its
//! summary.h5 and gives the same z for every statistic a summary keeps; `--until` reads a
//! longer run's prefix as the shorter run itself; sweeps without a common point, or with
//! neither job files nor a summary, give a one-line error.

#[path = "support.rs"]
mod support;
use std::path::{Path, PathBuf};
use support::*;

/// Runs the tiny sweep `text` into `dir/name`.
fn run_sweep(dir: &Path, name: &str, text: &str) -> PathBuf {
    run_definition(dir, name, text, name)
}

fn compare_json(reference: &Path, test: &Path) -> serde_json::Value {
    compare_json_with(reference, test, &[])
}

fn compare_json_with(reference: &Path, test: &Path, extra: &[&str]) -> serde_json::Value {
    let text = ok(sweep()
        .arg("compare")
        .arg(reference)
        .arg(test)
        .arg("--json")
        .args(extra));
    serde_json::from_str(&text).unwrap()
}

fn scalar<'a>(point: &'a serde_json::Value, name: &str) -> &'a serde_json::Value {
    point["scalars"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["name"] == name)
        .unwrap()
}

#[test]
fn a_rerun_agrees_exactly_and_stronger_gravity_is_flagged() {
    let d = scratch("compare");
    let def = |name: &str| tiny_def(name, 6.0, &[6.0], &[], 4);
    let a = run_sweep(&d, "a", &def("a"));
    let b = run_sweep(&d, "b", &def("b"));
    let heavy = def("heavy").replace(r#""base": {"#, r#""base": {"gravity": 2.0, "#);
    let c = run_sweep(&d, "heavy", &heavy);

    let same = compare_json(&a, &b);
    let points = same["points"].as_array().unwrap();
    assert_eq!(points.len(), 1, "{same}");
    let p = &points[0];
    for name in ["q_sat", "q_creep", "q_saltation", "transient"] {
        assert_eq!(scalar(p, name)["z"], 0.0, "{name}: {p}");
    }
    assert_eq!(p["pdf"]["p"], 1.0, "{p}");
    assert_eq!(
        p["pdf"]["permutations"], 70,
        "4 + 4 seeds: C(8, 4) relabellings"
    );
    assert_eq!(p["events_ratio"], 1.0, "{p}");
    assert_eq!(p["pdf"]["tv_distance"], 0.0, "{p}");

    let differs = compare_json(&a, &c);
    let p = &differs["points"][0];
    let z = scalar(p, "q_sat")["z"].as_f64().unwrap();
    assert!(z.abs() > 2.0, "doubling g moves q_sat well beyond 2σ: {p}");
    let table = ok(sweep().arg("compare").arg(&a).arg(&c));
    assert!(table.contains(" !"), "flagged lines are marked:\n{table}");
    assert!(table.contains("1 of 1 points flagged"), "{table}");
}

/// A committed overnight sweep keeps only its summary.h5: compared against it, a test sweep
/// gets the z of q_sat, q_creep, q_saltation and the transient its job files would give,
/// and neither a PDF test nor an event ratio (a summary keeps neither).
#[test]
fn a_reference_without_job_files_is_read_from_its_summary() {
    let d = scratch("compare-summary");
    let def = |name: &str| tiny_def(name, 6.0, &[6.0], &[], 4);
    let a = run_sweep(&d, "a", &def("a"));
    let heavy = def("heavy").replace(r#""base": {"#, r#""base": {"gravity": 2.0, "#);
    let c = run_sweep(&d, "heavy", &heavy);
    ok(sweep().arg("aggregate").arg(&a));
    let from_jobs = compare_json(&a, &c);

    std::fs::remove_dir_all(a.join("jobs")).unwrap();
    let from_summary = compare_json(&a, &c);
    assert_eq!(
        from_summary["reference_source"], "summary.h5",
        "{from_summary}"
    );
    assert_eq!(from_jobs["reference_source"], "job files", "{from_jobs}");
    let (pj, ps) = (&from_jobs["points"][0], &from_summary["points"][0]);
    for name in ["q_sat", "q_creep", "q_saltation", "transient"] {
        let (zj, zs) = (
            scalar(pj, name)["z"].as_f64(),
            scalar(ps, name)["z"].as_f64(),
        );
        let close = match (zj, zs) {
            (Some(x), Some(y)) => (x - y).abs() <= 1e-9 * x.abs().max(1.0),
            (x, y) => x == y,
        };
        assert!(
            close,
            "{name}: {zj:?} from job files, {zs:?} from summary.h5"
        );
    }
    assert!(
        scalar(ps, "q_sat")["z"].as_f64().unwrap().abs() > 2.0,
        "{ps}"
    );
    assert!(ps["pdf"].is_null() && ps["events_ratio"].is_null(), "{ps}");
    assert!(ps["wall_ratio"].as_f64().unwrap() > 0.0, "{ps}");
    let table = ok(sweep().arg("compare").arg(&a).arg(&c));
    assert!(table.contains("(read from its summary.h5)"), "{table}");
    assert!(table.contains("events not recorded"), "{table}");
}

#[test]
fn until_reads_a_longer_run_as_the_shorter_run_itself() {
    // The engine is deterministic and samples before an interval ends, so the first 3 t0
    // of a 6 t0 job are that job's scenario run to 3 t0: read up to 3, every scalar is
    // what the engine found for the shorter run, bit for bit.
    let d = scratch("compare-until");
    let def = write(&d, "long.json", &tiny_def("long", 6.0, &[6.0], &[], 2));
    let long = d.join("long");
    ok(sweep().arg("run").arg(&def).arg("--out").arg(&long));
    let expanded = sweep::define::read_definition(&def).unwrap();
    let job = &expanded.jobs[0];
    let path = long.join("jobs").join(format!("{}.h5", job.id));
    let record = sweep::store::read_job(&path).unwrap();
    let mut scenario: serde_json::Value = serde_json::from_str(&record.meta.scenario_json).unwrap();
    scenario["run"]["t_end"] = 3.0.into();
    let scenario_file = write(&d, "short.json", &scenario.to_string());
    let short_h5 = d.join("short.h5");
    ok(sweep()
        .args(["single", "--scenario"])
        .arg(&scenario_file)
        .arg("--out")
        .arg(&short_h5));
    let short = sweep::store::read_job(&short_h5).unwrap();
    let read = sweep::analyze::window::until(job, &record, &path, 3.0).unwrap();
    let pairs = [
        (read.q_sat, short.q_sat),
        (read.q_sat_stderr, short.q_sat_stderr),
        (read.transient_length, short.transient_length),
        (
            read.regimes.free_flight.q_creep_sat,
            short.regimes.free_flight.q_creep_sat,
        ),
        (
            read.regimes.free_flight.q_saltation_sat,
            short.regimes.free_flight.q_saltation_sat,
        ),
    ];
    // Hops last longer than the contact-free flights: one open at 3 t0 is booked by its
    // real landing in the longer run and from its apex so far in the shorter one, so the
    // hop split of the window is not the shorter run's bit for bit. It still adds up to
    // the window's q_sat, as every split does.
    let hop = &read.regimes.hop;
    let sum = hop.q_creep_sat + hop.q_saltation_sat;
    assert!(
        (sum - read.q_sat).abs() <= 1e-12 * read.q_sat.abs(),
        "hop split {sum} vs q_sat {}",
        read.q_sat
    );
    for (k, (a, b)) in pairs.iter().enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "statistic {k}: {a} read up to 3, {b} run to 3"
        );
    }
    assert_ne!(
        read.q_sat, record.q_sat,
        "a window that changes nothing tests nothing"
    );

    // Through the command: --until past the end is the whole run, as the engine read it.
    let past = compare_json_with(&long, &long, &["--until", "100"]);
    let whole = compare_json(&long, &long);
    assert_eq!(
        scalar(&past["points"][0], "q_sat"),
        scalar(&whole["points"][0], "q_sat"),
        "{past}"
    );
    let err = fails(
        sweep()
            .arg("compare")
            .arg(&long)
            .arg(&long)
            .args(["--until", "0"]),
    );
    assert!(err.contains("--until must be > 0 (got 0)"), "{err}");
    let published = d.join("published");
    std::fs::create_dir_all(&published).unwrap();
    ok(sweep().arg("aggregate").arg(&long));
    for f in ["sweep.json", "summary.h5"] {
        std::fs::copy(long.join(f), published.join(f)).unwrap();
    }
    let err = fails(
        sweep()
            .arg("compare")
            .arg(&published)
            .arg(&long)
            .args(["--until", "3"]),
    );
    assert!(
        err.contains("--until") && err.contains("no job files"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn sweeps_without_a_common_point_or_job_files_are_refused_in_one_line() {
    let d = scratch("compare-bad");
    let a = run_sweep(&d, "a", &tiny_def("a", 2.0, &[6.0], &[], 2));
    let other = run_sweep(&d, "other", &tiny_def("other", 2.0, &[8.0], &[], 2));
    let err = fails(sweep().arg("compare").arg(&a).arg(&other));
    assert!(err.contains("share no (ensemble, u*) point"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");

    let empty = d.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let err = fails(sweep().arg("compare").arg(&a).arg(&empty));
    assert!(err.contains("empty"), "names the directory: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}
