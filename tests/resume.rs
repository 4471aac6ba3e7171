//! Resume: a sweep killed with SIGKILL mid-job (a real child process) and then resumed
//! gives a summary identical to an uninterrupted run; SIGTERM or SIGINT checkpoints the
//! running job at once and stops, and the resumed run is identical too; a truncated job file is detected and
//! rerun; a changed definition is refused unless it only extends and `--extend` is given.
//!
//! "Identical" here means: every dataset and every attribute holds the same values, bit for
//! bit (floats compared by their bit patterns), except `wall_seconds`; see
//! `sweep::store::dump`. Whole-file bytes are not compared (HDF5 may lay out free space
//! differently).

#[path = "support.rs"]
mod support;
use std::path::Path;
use std::time::{Duration, Instant};
use support::*;

/// Simulated time of the job that is killed (with docs/model.md's t_c = 1e-6 a resting bed
/// costs millions of events per t0): long enough for several checkpoints.
const KILL_T_END: f64 = 3.0;

fn dump(p: &Path) -> Vec<String> {
    sweep::store::dump(p, &["wall_seconds"]).unwrap()
}

fn checkpoint_time(path: &Path) -> Option<f64> {
    let text = std::fs::read_to_string(path).ok()?;
    // The header sits in the checksummed body (`{"content_sha256": …, "body": {…}}`).
    serde_json::from_str::<serde_json::Value>(&text).ok()?["body"]["sim_time"].as_f64()
}

/// `sweep status` calls the one job of `out` interrupted, and the same `sweep run` resumes
/// it from its checkpoint.
fn status_interrupted_then_resume(def: &Path, out: &Path) {
    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(out).arg("--json"))).unwrap();
    assert_eq!(status["jobs"][0]["state"], "interrupted", "{status}");
    let text = ok(sweep()
        .arg("run")
        .arg(def)
        .arg("--out")
        .arg(out)
        .args(["--threads", "1"]));
    assert!(text.contains("(1 resumed from a checkpoint)"), "{text}");
}

#[test]
fn sigkill_mid_job_then_resume_matches_an_uninterrupted_run() {
    let d = scratch("kill");
    let def = write(
        &d,
        "kill.json",
        &tiny_def("kill", KILL_T_END, &[4.0], &[], 1).replace(TC_DEFAULT.0, TC_DEFAULT.1),
    );
    let reference = d.join("reference");
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&reference)
        .args(["--threads", "1"]));
    ok(sweep().arg("aggregate").arg(&reference));

    let out = d.join("killed");
    let mut child = spawn_killable_run(&def, &out);
    let id = sweep::results::sweep_dir::load(&sweep::results::sweep_dir::SweepDir::new(&reference))
        .unwrap()
        .jobs[0]
        .id
        .clone();
    let ckpt = out.join("jobs").join(format!("{id}.ckpt.json"));
    let h5 = out.join("jobs").join(format!("{id}.h5"));
    let start = Instant::now();
    let t_killed = loop {
        assert!(
            !h5.exists(),
            "the job finished before a checkpoint was seen: make KILL_T_END longer"
        );
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "no checkpoint appeared"
        );
        match checkpoint_time(&ckpt) {
            Some(t) if t > 0.0 => break t,
            _ => std::thread::sleep(Duration::from_millis(20)),
        }
    };
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    assert!(
        !h5.exists(),
        "the job finished before the kill landed: make KILL_T_END longer"
    );
    assert!(t_killed < KILL_T_END);

    status_interrupted_then_resume(&def, &out);
    ok(sweep().arg("aggregate").arg(&out));
    assert_eq!(
        dump(&out.join("summary.h5")),
        dump(&reference.join("summary.h5"))
    );
    assert_eq!(
        dump(&h5),
        dump(&reference.join("jobs").join(format!("{id}.h5")))
    );
    assert!(
        !ckpt.exists(),
        "checkpoint removed once the job file is in place"
    );
}

/// Sends `signal` (`TERM`, `INT`) to `child` with the system's `kill`.
fn signal(child: &std::process::Child, signal: &str) {
    let status = std::process::Command::new("kill")
        .arg(format!("-{signal}"))
        .arg(child.id().to_string())
        .status()
        .unwrap();
    assert!(status.success(), "kill -{signal} failed");
}

#[test]
fn sigterm_or_sigint_checkpoints_the_running_job_and_resume_matches() {
    let d = scratch("signal");
    let text = tiny_def("signal", KILL_T_END, &[4.0], &[], 1).replace(TC_DEFAULT.0, TC_DEFAULT.1);
    let reference = run_definition(&d, "signal", &text, "reference");
    let id = sweep::results::sweep_dir::load(&sweep::results::sweep_dir::SweepDir::new(&reference))
        .unwrap()
        .jobs[0]
        .id
        .clone();
    let def = d.join("signal.json");
    for sig in ["TERM", "INT"] {
        let out = d.join(format!("stopped-{sig}"));
        // No periodic checkpoint: any checkpoint is the signal's.
        let mut child = sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(&out)
            .args(["--threads", "1", "--checkpoint-seconds", "100000"])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let mut stdout = std::io::BufReader::new(child.stdout.take().unwrap());
        let mut seen = String::new();
        while !seen.contains("start") {
            let mut line = String::new();
            let n = std::io::BufRead::read_line(&mut stdout, &mut line).unwrap();
            assert!(n > 0, "the run ended before its job started: {seen}");
            seen.push_str(&line);
        }
        std::thread::sleep(Duration::from_millis(300));
        signal(&child, sig);
        let mut rest = String::new();
        std::io::Read::read_to_string(&mut stdout, &mut rest).unwrap();
        let out_status = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&out_status.stderr).into_owned();
        let h5 = out.join("jobs").join(format!("{id}.h5"));
        assert!(
            !h5.exists(),
            "SIG{sig}: the job finished before the signal: make KILL_T_END longer"
        );
        assert!(!out_status.status.success(), "SIG{sig}: exit status 0");
        assert!(
            stderr.contains("interrupted by a signal: 1 running jobs checkpointed, 0 not started"),
            "SIG{sig}: {stderr}"
        );
        // It names what resumes them: the same `sweep run`, not `sweep status`.
        assert!(
            stderr.contains("the same `sweep run` resumes them")
                && !stderr.contains("(or `sweep status"),
            "SIG{sig}: {stderr}"
        );
        assert!(rest.contains("(checkpointed)"), "SIG{sig}: {rest}");
        let ckpt = out.join("jobs").join(format!("{id}.ckpt.json"));
        let t = checkpoint_time(&ckpt).expect("the signal's checkpoint");
        assert!(t > 0.0 && t < KILL_T_END, "SIG{sig}: checkpoint at t = {t}");
        status_interrupted_then_resume(&def, &out);
        assert_eq!(
            dump(&h5),
            dump(&reference.join("jobs").join(format!("{id}.h5"))),
            "SIG{sig}: resumed job differs"
        );
    }
}

#[test]
fn truncated_job_file_is_detected_and_rerun() {
    let d = scratch("truncated");
    let def = write(&d, "t.json", &tiny_def("t", 1.0, &[2.0, 4.0], &[], 1));
    let out = d.join("out");
    ok(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    let victim = job_files(&out)[0].clone();
    let before = dump(&victim);
    let bytes = std::fs::read(&victim).unwrap();
    std::fs::write(&victim, &bytes[..bytes.len() / 3]).unwrap();

    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert_eq!(status["counts"]["done"], 1, "{status}");
    assert_eq!(status["counts"]["failed"], 1, "{status}");
    let failed = status["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["state"] == "failed")
        .unwrap();
    assert!(
        failed["reason"]
            .as_str()
            .unwrap()
            .contains("invalid job file"),
        "{failed}"
    );

    let text = ok(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    assert!(
        text.contains("moved aside")
            && text.contains("1 finished now")
            && text.contains("1 already done"),
        "{text}"
    );
    assert_eq!(dump(&victim), before, "the rerun reproduces the lost file");
    let aside = victim.with_file_name(format!(
        "{}.invalid-1",
        victim.file_name().unwrap().to_string_lossy()
    ));
    assert!(aside.exists(), "the corrupt file is kept aside");
}

#[test]
fn changed_definition_is_refused_unless_extending() {
    let d = scratch("changed");
    let def = write(&d, "a.json", &tiny_def("c", 1.0, &[2.0, 4.0], &[], 1));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let stored = std::fs::read(out.join("sweep.json")).unwrap();

    let more = write(&d, "b.json", &tiny_def("c", 1.0, &[2.0, 4.0, 8.0], &[], 1));
    let msg = fails(sweep().arg("run").arg(&more).arg("--out").arg(&out));
    assert!(
        msg.contains("different sweep definition") && msg.contains("--extend"),
        "{msg}"
    );
    let other = write(&d, "c.json", &tiny_def("c", 1.5, &[2.0, 4.0], &[], 1));
    let msg = fails(
        sweep()
            .arg("run")
            .arg(&other)
            .arg("--out")
            .arg(&out)
            .arg("--extend"),
    );
    assert!(msg.contains("cannot change or drop"), "{msg}");
    assert_eq!(
        std::fs::read(out.join("sweep.json")).unwrap(),
        stored,
        "sweep.json untouched"
    );
    assert!(job_files(&out).is_empty(), "nothing ran");

    let text = ok(sweep()
        .arg("prepare")
        .arg(&more)
        .arg("--out")
        .arg(&out)
        .arg("--extend"));
    assert!(text.contains("extended by 1 jobs"), "{text}");
    let e =
        sweep::results::sweep_dir::load(&sweep::results::sweep_dir::SweepDir::new(&out)).unwrap();
    assert_eq!(e.jobs.len(), 3);
}
