//! End to end on a tiny sweep: run, status, aggregate, plot; summary.h5 holds the
//! documented layout; and the whole aggregate path recovers a known flux law from
//! synthetic job files within the fit's stated uncertainty.

#[path = "support.rs"]
mod support;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sediment_core::{
    Counters, FluxSeries, RunOutput, SteadyState, StopReason, StopRecord, VelocityPdf,
};
use support::*;
use sweep::execute::job::JobRun;
use sweep::results::sweep_dir::{self, SweepDir};

fn read_f64s(file: &hdf5::File, name: &str) -> Vec<f64> {
    file.dataset(name).unwrap().read_raw::<f64>().unwrap()
}

fn shape(file: &hdf5::File, name: &str) -> Vec<usize> {
    file.dataset(name).unwrap().shape()
}

#[test]
fn tiny_sweep_runs_end_to_end() {
    let d = scratch("e2e");
    let def = write(
        &d,
        "tiny.json",
        &tiny_def("tiny", 2.0, &[2.0, 6.0], &[0.5, 1.0], 2),
    );
    let out = d.join("out");
    let text = ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&out)
        .args(["--threads", "2"]));
    assert!(text.contains("8 jobs: 8 finished now"), "{text}");

    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert_eq!(status["counts"]["done"], 8, "{status}");
    assert_eq!(status["jobs"].as_array().unwrap().len(), 8);
    assert!(status["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .all(|j| j["state"] == "done" && j["reason"].is_null()));
    let table = ok(sweep().arg("status").arg(&out));
    assert!(table.contains("8 jobs: 8 done"), "{table}");

    let printed = ok(sweep().arg("aggregate").arg(&out));
    assert!(
        printed.contains("log") && printed.contains("parabolic") && printed.contains("q_mean"),
        "{printed}"
    );
    check_summary_layout(&out.join("summary.h5"));
    for f in job_files(&out) {
        check_job_layout(&f);
    }
    both_splits_add_up_to_the_mean_flux(&out.join("summary.h5"));
    for split in [
        "hops: by flux",
        "contact-free flights: by flux",
        "PDF: faster than",
    ] {
        assert!(printed.contains(split), "{split}: {printed}");
    }
    assert!(printed.contains("regime split: hop"), "{printed}");

    ok(sweep().arg("plot").arg(&out));
    let plots = files(&out.join("plots"));
    for stem in [
        "flux_law_log_loglog",
        "flux_law_parabolic_linear",
        "pdf_log",
        "flux_t_log_u2",
    ] {
        for ext in ["svg", "png"] {
            let name = format!("{stem}.{ext}");
            assert!(plots.contains(&name), "missing {name} in {plots:?}");
        }
    }

    // Figures read summary.h5: once a job is gone the summary no longer describes the
    // directory, and `sweep plot` says to aggregate again (one line) instead of drawing.
    let gone = &job_files(&out)[0];
    std::fs::remove_file(gone).unwrap();
    let e = fails(sweep().arg("plot").arg(&out));
    assert!(
        e.contains("stale") && e.contains("sweep aggregate") && e.trim().lines().count() == 1,
        "{e}"
    );
    std::fs::remove_file(out.join("summary.h5")).unwrap();
    let e = fails(sweep().arg("plot").arg(&out));
    assert!(
        e.contains("no summary") && e.contains("sweep aggregate"),
        "{e}"
    );
    ok(sweep().arg("aggregate").arg(&out));
    ok(sweep().arg("plot").arg(&out));
}

/// Each flux split of the summary (contact-free flights, hops from the bed) adds up to the
/// mean saturated flux at every u*: every job's steady creep and saltation fluxes sum to
/// its q_sat, and the means run over the same seeds.
fn both_splits_add_up_to_the_mean_flux(summary: &std::path::Path) {
    let sm = sweep::store::read_summary(summary).unwrap();
    for e in &sm.ensembles {
        use sediment_core::SplitCriterion::{FreeFlight, Hop};
        let (free, hop) = (e.regimes.split(FreeFlight), e.regimes.split(Hop));
        assert_eq!(hop.q_creep_mean.len(), e.u_star.len(), "{}", e.label);
        for i in 0..e.u_star.len() {
            let q = e.q_mean[i];
            if !q.is_finite() {
                continue; // no seed reached a steady state there
            }
            for (c, s) in [
                (free.q_creep_mean[i], free.q_saltation_mean[i]),
                (hop.q_creep_mean[i], hop.q_saltation_mean[i]),
            ] {
                assert!(
                    (c + s - q).abs() <= 1e-9 * q.abs().max(1e-12),
                    "{} u* = {}: {c} + {s} vs q_mean {q}",
                    e.label,
                    e.u_star[i]
                );
            }
        }
    }
}

fn check_job_layout(path: &std::path::Path) {
    let f = open_h5_copy(path);
    // Every object the one schema requires, under its declared name.
    for g in sweep::store::schema::JOB_FILE {
        let group = if g.path.is_empty() {
            f.as_group().unwrap()
        } else if let Ok(group) = f.group(g.path) {
            group
        } else {
            // Only a group of optional objects may be absent (`fluid` with feedback off).
            let optional = g.attrs.iter().chain(g.datasets).all(|o| !o.required);
            assert!(optional, "{}: group {} missing", path.display(), g.path);
            assert_eq!(
                g.path,
                "fluid",
                "{}: group {} missing",
                path.display(),
                g.path
            );
            continue;
        };
        for a in g.attrs.iter().filter(|o| o.required) {
            assert!(
                group.attr(a.name).is_ok(),
                "{}: attribute {}/{} missing",
                path.display(),
                g.path,
                a.name
            );
        }
        for ds in g.datasets {
            assert!(
                group.dataset(ds.name).is_ok(),
                "{}: dataset {}/{} missing",
                path.display(),
                g.path,
                ds.name
            );
        }
    }
    let t = read_f64s(&f, "flux/t");
    assert_eq!(t.len(), read_f64s(&f, "flux/q").len());
    assert!(!t.is_empty(), "flux series is empty");
    let bins = read_f64s(&f, "pdf/edges").len() - 1;
    assert_eq!(shape(&f, "pdf/density"), [1, bins]);
    let scenario: serde_json::Value = serde_json::from_str(
        f.attr("scenario_json")
            .unwrap()
            .read_scalar::<hdf5::types::VarLenUnicode>()
            .unwrap()
            .as_str(),
    )
    .unwrap();
    assert_eq!(
        scenario["box"]["width"], 6.0,
        "scenario_json holds every parameter"
    );
    assert!(
        scenario["collision"]["t_c"].is_number(),
        "defaults are included"
    );
}

fn check_summary_layout(path: &std::path::Path) {
    let f = open_h5_copy(path);
    let n = 8;
    for ds in [
        "u_star",
        "q_sat",
        "q_sat_stderr",
        "transient_length",
        "t_stop",
        "wall_seconds",
    ] {
        assert_eq!(read_f64s(&f, &format!("jobs/{ds}")).len(), n, "jobs/{ds}");
    }
    for ds in ["job_id", "profile", "seed", "stop_reason"] {
        assert_eq!(shape(&f, &format!("jobs/{ds}")), [n], "jobs/{ds}");
    }
    for (profile, us) in [("log", vec![2.0, 6.0]), ("parabolic", vec![0.5, 1.0])] {
        let g = format!("ensemble/{profile}");
        assert_eq!(read_f64s(&f, &format!("{g}/u_star")), us);
        for ds in ["q_mean", "q_sem", "transient_mean", "t_stop_mean"] {
            assert_eq!(read_f64s(&f, &format!("{g}/{ds}")).len(), 2, "{g}/{ds}");
        }
        let seeds = f
            .dataset(&format!("{g}/n_seeds"))
            .unwrap()
            .read_raw::<u64>()
            .unwrap();
        assert!(seeds.iter().all(|&s| s <= 2));
        let bins = read_f64s(&f, &format!("{g}/pdf_edges")).len() - 1;
        assert_eq!(shape(&f, &format!("{g}/pdf")), [2, bins]);
    }
    assert!(f.group("fits").is_ok());
}

fn read_str_attr(loc: &hdf5::Location, name: &str) -> String {
    loc.attr(name)
        .unwrap()
        .read_scalar::<hdf5::types::VarLenUnicode>()
        .unwrap()
        .as_str()
        .to_string()
}

/// A sweep with the adaptive stop rule, one loose target and one out of reach: every job
/// file records which rule ended it and when, `status` and `aggregate` say so, and
/// summary.h5 carries the stop columns.
#[test]
fn sweep_with_the_stop_rule_records_why_each_job_ended() {
    let d = scratch("stop");
    let text = tiny_def("stop", 6.0, &[6.0], &[], 2)
        .replace(
            r#""run": {"#,
            r#""stop": {"enabled": true, "abs_err": 0, "min_steady": 1, "check_interval": 0.5}, "run": {"#,
        )
        .replace(
            r#""profiles": {"log""#,
            r#""vary": {"stop.target_rel_err": [0.5, 1e-9]}, "profiles": {"log""#,
        );
    let def = write(&d, "stop.json", &text);
    let out = d.join("out");
    let printed = ok(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    assert!(printed.contains("4 jobs: 4 finished now"), "{printed}");
    assert!(printed.contains("converged (rel_err) at t = "), "{printed}");
    assert!(
        printed.contains("target not met by run.t_end = 6"),
        "{printed}"
    );

    let e = sweep_dir::load(&SweepDir::new(&out)).unwrap();
    for j in &e.jobs {
        let path = SweepDir::new(&out).job_h5(&j.id);
        check_job_layout(&path);
        let f = open_h5_copy(&path);
        let stop = f.group("stop").unwrap();
        let reason = read_str_attr(&stop, "reason");
        let t_stop = stop.attr("t_stop").unwrap().read_scalar::<f64>().unwrap();
        let t_max = stop.attr("t_max").unwrap().read_scalar::<f64>().unwrap();
        let t_last = *read_f64s(&f, "flux/t").last().unwrap();
        assert_eq!(t_max, 6.0);
        assert!((t_last - t_stop).abs() < 1e-9, "{t_last} vs {t_stop}");
        assert!(read_str_attr(&stop, "rule").starts_with("adaptive"));
        if j.scenario.stop.target_rel_err == 0.5 {
            assert_eq!(reason, "rel_err", "{}", j.label());
            assert!(t_stop < t_max, "{}: stopped at {t_stop}", j.label());
            let steady = f.group("steady").unwrap();
            let q = steady.attr("q_sat").unwrap().read_scalar::<f64>().unwrap();
            let se = steady
                .attr("q_sat_stderr")
                .unwrap()
                .read_scalar::<f64>()
                .unwrap();
            assert!(se <= 0.5 * q.abs(), "{}: {q} ± {se}", j.label());
        } else {
            assert_eq!(reason, "max_time", "{}", j.label());
            assert_eq!(t_stop, t_max);
        }
    }

    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert_eq!(status["counts"]["done"], 4, "{status}");
    let reasons: Vec<&str> = status["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["reason"].as_str().unwrap())
        .collect();
    assert_eq!(
        reasons
            .iter()
            .filter(|r| r.starts_with("converged"))
            .count(),
        2,
        "{reasons:?}"
    );
    assert_eq!(
        reasons
            .iter()
            .filter(|r| r.starts_with("target not met"))
            .count(),
        2,
        "{reasons:?}"
    );

    let table = ok(sweep().arg("aggregate").arg(&out));
    assert!(
        table.contains("t_stop") && table.contains("converged"),
        "{table}"
    );
    assert!(table.contains("2/2") && table.contains("0/2"), "{table}");
    let f = open_h5_copy(&out.join("summary.h5"));
    let reasons = f
        .dataset("jobs/stop_reason")
        .unwrap()
        .read_raw::<hdf5::types::VarLenUnicode>()
        .unwrap();
    let mut reasons: Vec<&str> = reasons.iter().map(|r| r.as_str()).collect();
    reasons.sort();
    assert_eq!(reasons, ["max_time", "max_time", "rel_err", "rel_err"]);
    assert_eq!(read_f64s(&f, "jobs/t_stop").len(), 4);
    let mut converged = Vec::new();
    for g in f.group("ensemble").unwrap().member_names().unwrap() {
        let n = f
            .dataset(&format!("ensemble/{g}/n_converged"))
            .unwrap()
            .read_raw::<u64>()
            .unwrap();
        converged.push((g, n));
    }
    converged.sort();
    assert_eq!(
        converged,
        [
            ("log;stop.target_rel_err=0.5".to_string(), vec![2]),
            ("log;stop.target_rel_err=1e-9".to_string(), vec![0])
        ]
    );
}

/// Synthetic job files with q_sat = a (u* − u_t)² and Gaussian scatter over seeds, then
/// `sweep aggregate`: the quadratic fit must recover a and u_t within 3 stated σ.
#[test]
fn aggregate_recovers_a_known_law_from_synthetic_jobs() {
    let (a, u_t) = (0.02, 1.5);
    let d = scratch("synthetic");
    let us: Vec<f64> = (1..=12).map(|i| 1.0 + 2.0 * i as f64).collect();
    let def = write(&d, "syn.json", &tiny_def("syn", 1.0, &us, &[], 6));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let dir = SweepDir::new(&out);
    let e = sweep_dir::load(&dir).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for j in &e.jobs {
        let truth = a * (j.u_star - u_t).powi(2);
        let sigma = 0.05 * truth;
        let q = truth + sigma * gaussian(&mut rng);
        let run = JobRun {
            output: synthetic_output(q, sigma),
            wall_seconds: 0.0,
            events: 0,
            resumed_from: 0.0,
            prior_wall_seconds: 0.0,
        };
        sweep::store::write_job(
            &dir.job_h5(&j.id),
            &sweep::execute::runner::job_meta(j, &run),
            &run.output,
        )
        .unwrap();
    }
    let printed = ok(sweep().arg("aggregate").arg(&out));
    let f = open_h5_copy(&out.join("summary.h5"));
    let g = f
        .group("fits/log/quadratic")
        .unwrap_or_else(|_| panic!("no quadratic fit:\n{printed}"));
    let values = g.attr("values").unwrap().read_raw::<f64>().unwrap();
    let stderr = g.attr("stderr").unwrap().read_raw::<f64>().unwrap();
    for (k, truth) in [a, u_t].into_iter().enumerate() {
        assert!(
            (values[k] - truth).abs() <= 3.0 * stderr[k] && stderr[k] > 0.0,
            "parameter {k}: {} ± {} vs true {truth}\n{printed}",
            values[k],
            stderr[k]
        );
    }
    let chi2 = g.attr("chi2_red").unwrap().read_scalar::<f64>().unwrap();
    assert!(chi2.is_finite() && chi2 < 5.0, "chi2_red = {chi2}");
}

fn gaussian(rng: &mut impl Rng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

fn synthetic_output(q: f64, sigma: f64) -> RunOutput {
    RunOutput {
        n_grains: 1,
        t_end: 1.0,
        flux: Some(FluxSeries {
            t: vec![0.0, 1.0],
            q: vec![q, q],
        }),
        energy: None,
        pdf: Some(VelocityPdf {
            v_edges: (0..=20).map(|i| -2.0 + i as f64).collect(),
            height_edges: vec![0.0, 8.0],
            density: vec![0.05; 20],
            underflow: 0,
            overflow: 0,
            samples: 1,
        }),
        profiles: None,
        regimes: None,
        segregation: None,
        grain_stress: None,
        fluid: None,
        frames: None,
        stationarity: None,
        steady: Some(SteadyState {
            q_sat: q,
            q_sat_stderr: sigma,
            transient_length: 0.0,
            first_steady_sample: 0,
            method: "synthetic".into(),
        }),
        stop: StopRecord {
            reason: StopReason::MaxTime,
            t_stop: 1.0,
            t_max: 1.0,
            adaptive: false,
            rule: "synthetic".into(),
        },
        counters: Counters::default(),
    }
}

#[test]
fn single_writes_the_job_file_layout() {
    let d = scratch("single");
    let out = d.join("sub").join("run.h5");
    let text = ok(sweep()
        .args([
            "single",
            "--profile",
            "log",
            "--u-star",
            "3",
            "--seed",
            "1",
            "--t-end",
            "0.5",
        ])
        .args([
            "--set",
            "box.width=6",
            "--set",
            "grains.init.layers=2",
            "--set",
            "box.height=8",
        ])
        .arg("--out")
        .arg(&out));
    assert!(text.contains("wrote"), "{text}");
    check_job_layout(&out);
    assert_eq!(files(&d), ["sub/run.h5"], "no checkpoint or temporary left");
}

#[test]
fn run_job_runs_exactly_one_job() {
    let d = scratch("runjob");
    let def = write(&d, "r.json", &tiny_def("r", 1.0, &[2.0, 4.0], &[], 2));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let e = sweep_dir::load(&SweepDir::new(&out)).unwrap();
    let text = ok(sweep().arg("run-job").arg(&out).args(["--index", "2"]));
    assert!(text.contains("1 finished now"), "{text}");
    assert_eq!(
        job_files(&out),
        [out.join("jobs").join(format!("{}.h5", e.jobs[2].id))]
    );
    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert_eq!(status["counts"]["done"], 1, "{status}");
    assert_eq!(status["counts"]["pending"], 3, "{status}");
    assert_eq!(status["jobs"][2]["state"], "done");
    let again = ok(sweep().arg("run-job").arg(&out).args(["--index", "2"]));
    assert!(again.contains("1 already done"), "{again}");
}

/// A job that cannot write its checkpoint fails: a failure record with the reason, a
/// non-zero exit after the other jobs ran, `status` shows it, and the next run retries it.
#[test]
fn failed_job_is_recorded_reported_and_retried() {
    let d = scratch("failed");
    let def = write(&d, "f.json", &tiny_def("f", 1.0, &[2.0, 4.0], &[], 1));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let e = sweep_dir::load(&SweepDir::new(&out)).unwrap();
    let victim = &e.jobs[0].id;
    let blocker = out.join("jobs").join(format!("{victim}.ckpt.json"));
    std::fs::create_dir_all(&blocker).unwrap();
    let msg = fails(
        sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(&out)
            .args(["--checkpoint-seconds", "0"]),
    );
    assert!(
        msg.contains("1 of 2 jobs failed") && msg.contains("checkpoint"),
        "{msg}"
    );
    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert_eq!(status["jobs"][0]["state"], "failed", "{status}");
    assert!(
        status["jobs"][0]["reason"]
            .as_str()
            .unwrap()
            .contains("checkpoint"),
        "{status}"
    );
    assert_eq!(status["jobs"][1]["state"], "done", "{status}");
    std::fs::remove_dir(&blocker).unwrap();
    let text = ok(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    assert!(
        text.contains("1 finished now") && text.contains("1 already done"),
        "{text}"
    );
    assert!(!out
        .join("jobs")
        .join(format!("{victim}.failed.json"))
        .exists());
}

/// Every command writes through one sink that ends quietly when stdout's reader has gone
/// (`sweep slurm … | head -0` used to panic with "failed printing to stdout").
#[test]
fn a_closed_stdout_pipe_ends_commands_quietly() {
    use std::os::fd::{FromRawFd, OwnedFd};
    let d = scratch("pipe");
    let def = write(
        &d,
        "def.json",
        &tiny_def("pipe", 1.0, &[2.0, 4.0], &[0.5], 1),
    );
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let commands: [Vec<std::ffi::OsString>; 3] = [
        vec!["status".into(), out.clone().into()],
        vec![
            "prepare".into(),
            def.clone().into(),
            "--out".into(),
            out.clone().into(),
        ],
        vec![
            "slurm".into(),
            def.clone().into(),
            "--out".into(),
            d.join("slurm").into(),
        ],
    ];
    for args in commands {
        // A pipe whose read end is closed before the command starts: every write fails
        // with EPIPE.
        let mut fds = [0; 2];
        assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
        unsafe { libc::close(fds[0]) };
        let write_end = unsafe { OwnedFd::from_raw_fd(fds[1]) };
        let o = sweep()
            .args(&args)
            .stdout(std::process::Stdio::from(write_end))
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{args:?}: {:?} {err}", o.status);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}
