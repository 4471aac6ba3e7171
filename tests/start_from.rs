//! `sweep single --start-from JOB.h5` and the final bed state job files keep: every job file
//! the runner writes holds the bed its run ended with, bit for bit what the engine ended on;
//! a run started from it starts on exactly that bed (checked by running the engine from it
//! in this process and comparing q(t) and the final bed bit for bit); a file without a final
//! bed, a non-job file and a bed that does not fit the scenario are refused in one line
//! naming `--start-from` and the file.

#[path = "support.rs"]
mod support;
use sediment_core::{BedState, Scenario, Simulation};
use std::path::{Path, PathBuf};
use support::*;

/// The tiny scene of `support::tiny_def` (box 6 × 8, two layers, t_c = 1e-4, bare numerics)
/// at log u*, for `t_end`, as `sweep single` flags.
fn single(out: &Path, u_star: f64, t_end: f64) -> std::process::Command {
    let mut c = sweep();
    c.arg("single")
        .args(["--numerics", "bare", "--profile", "log"])
        .args(["--u-star", &u_star.to_string()])
        .args(["--t-end", &t_end.to_string()])
        .args(["--set", "box.width=6", "--set", "box.height=8"])
        .args([
            "--set",
            r#"grains.init={"kind": "bed", "layers": 2, "speed": 0.01}"#,
        ])
        .args(["--set", "collision.t_c=1e-4"])
        .arg("--out")
        .arg(out);
    c
}

/// The final bed a job file holds.
fn bed_of(job: &Path) -> BedState {
    sweep::store::read_job_bed(&private_copy(job)).unwrap()
}

/// What aggregation reads from a job file.
fn record_of(job: &Path) -> sweep::store::JobRecord {
    sweep::store::read_job(&private_copy(job)).unwrap()
}

/// The scenario a job file ran, from its `scenario_json`.
fn scenario_of(job: &Path) -> Scenario {
    serde_json::from_str(&record_of(job).meta.scenario_json).unwrap()
}

fn bed_bits(bed: &BedState) -> Vec<u64> {
    let mut v = vec![bed.width.to_bits(), bed.height.to_bits(), bed.t.to_bits()];
    for g in &bed.grains {
        v.extend([g.x, g.y, g.vx, g.vy, g.radius].map(f64::to_bits));
    }
    v
}

fn q_bits(q: &[f64]) -> Vec<u64> {
    q.iter().map(|x| x.to_bits()).collect()
}

/// Runs the engine on `s` (from `start` if given) here, and returns its final bed and q(t).
fn engine_run(s: &Scenario, start: Option<&BedState>) -> (BedState, Vec<f64>) {
    let mut sim = match start {
        Some(bed) => Simulation::from_bed(s, bed).unwrap(),
        None => Simulation::new(s).unwrap(),
    };
    sim.run_to_end().unwrap();
    let bed = sim.bed_state();
    (bed, sim.finish().flux.unwrap().q)
}

/// A finished `sweep single` run `a.h5` (log u* = 6 for 0.5 t0) in `d`.
fn first_run(d: &Path) -> PathBuf {
    let a = d.join("a.h5");
    ok(&mut single(&a, 6.0, 0.5));
    a
}

#[test]
fn a_single_run_started_from_a_job_file_starts_on_its_final_bed() {
    let d = scratch("start-from");
    let a = first_run(&d);
    // The job file keeps exactly the bed the engine ended on.
    let bed_a = bed_of(&a);
    let (engine_bed, engine_q) = engine_run(&scenario_of(&a), None);
    assert_eq!(bed_bits(&bed_a), bed_bits(&engine_bed));
    assert_eq!(q_bits(&record_of(&a).flux.q), q_bits(&engine_q));
    assert_eq!(bed_a.t, 0.5);

    // B at another u*, from A's bed: what the engine does from that bed, bit for bit.
    let b = d.join("b.h5");
    let text = ok(single(&b, 3.0, 0.3).arg("--start-from").arg(&a));
    assert!(text.contains("from the final bed of"), "{text}");
    let s_b = scenario_of(&b);
    assert_eq!(s_b.fluid.u_star, 3.0);
    let (engine_bed, engine_q) = engine_run(&s_b, Some(&bed_a));
    assert_eq!(bed_bits(&bed_of(&b)), bed_bits(&engine_bed));
    let record = record_of(&b);
    assert_eq!(q_bits(&record.flux.q), q_bits(&engine_q));
    assert_eq!(record.flux.q.len(), 4, "samples at t = 0, 0.1, 0.2, 0.3");
    // ... and not what it does from the fresh bed.
    let (_, fresh_q) = engine_run(&s_b, None);
    assert_ne!(q_bits(&fresh_q), q_bits(&engine_q));
    assert_eq!(files(&d), ["a.h5", "b.h5"], "no checkpoint left");

    // The same command again gives the same job file.
    let again = d.join("again.h5");
    ok(single(&again, 3.0, 0.3).arg("--start-from").arg(&a));
    let dump = |p: &Path| sweep::store::dump(&private_copy(p), &["wall_seconds"]).unwrap();
    assert_eq!(dump(&again), dump(&b));
}

#[test]
fn every_job_file_of_a_sweep_holds_its_final_bed_and_validates() {
    let d = scratch("start-from-sweep");
    let out = run_definition(&d, "t", &tiny_def("t", 0.3, &[6.0], &[0.5], 1), "out");
    let jobs: Vec<PathBuf> = std::fs::read_dir(out.join("jobs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(jobs.len(), 2, "{jobs:?}");
    for job in &jobs {
        let s = scenario_of(job);
        let bed = bed_of(job);
        bed.check_fits(&s).unwrap();
        assert_eq!(bed_bits(&bed), bed_bits(&engine_run(&s, None).0), "{job:?}");
        // Any finished job can be continued.
        let next = d.join("next.h5");
        let profile = format!("fluid.profile={}", s.fluid.profile.name());
        ok(single(&next, 1.0, 0.1)
            .args(["--set", &profile])
            .arg("--start-from")
            .arg(job));
        assert_eq!(scenario_of(&next).fluid.profile, s.fluid.profile);
    }
    // A second run validates the files (the final bed included) and skips them.
    let text = ok(sweep()
        .arg("run")
        .arg(d.join("t.json"))
        .arg("--out")
        .arg(&out));
    assert!(
        text.contains("0 finished now") && text.contains("2 already done"),
        "{text}"
    );
}

#[test]
fn a_file_without_a_final_bed_or_a_bed_that_does_not_fit_is_refused_in_one_line() {
    let d = scratch("start-from-bad");
    let a = first_run(&d);
    let b = d.join("b.h5");
    let refused = |start: &Path, extra: &[&str]| {
        let mut c = single(&b, 3.0, 0.1);
        c.args(extra).arg("--start-from").arg(start);
        let line = fails(&mut c);
        assert!(line.contains("--start-from"), "{line}");
        assert!(line.contains(&start.display().to_string()), "{line}");
        assert!(!b.exists(), "nothing written");
        line
    };

    // A job file written before job files kept the final bed.
    let old = d.join("old.h5");
    std::fs::copy(&a, &old).unwrap();
    edit_h5(&old, |f| f.unlink("final_state").unwrap());
    let copy = private_copy(&old);
    sweep::store::validate_job(&copy, &record_of(&old).meta.params_hash).unwrap();
    let line = refused(&old, &[]);
    assert!(line.contains("holds no final bed state"), "{line}");

    // Not a job file at all, and no file.
    let text = write(&d, "notes.h5", "not HDF5");
    refused(&text, &[]);
    refused(&d.join("missing.h5"), &[]);

    // A bed that does not fit: another box, another grain count, other sizes.
    let line = refused(&a, &["--set", "box.width=8"]);
    assert!(
        line.contains("box.width = 6 differs from the scenario's 8"),
        "{line}"
    );
    let line = refused(
        &a,
        &[
            "--set",
            r#"grains.init={"kind": "bed", "layers": 3, "speed": 0.01}"#,
        ],
    );
    assert!(line.contains("the bed has 24 grains"), "{line}");
    let line = refused(&a, &["--set", "grains.d_large=0.55"]);
    assert!(line.contains("grain sizes"), "{line}");

    // The movie replays from the fresh bed: not with --start-from.
    let line = refused(&a, &["--movie", "m.gif"]);
    assert!(line.contains("--movie"), "{line}");
}
