//! One run per results directory, with real processes: a second `sweep run` on a
//! directory a live run holds exits at once with a one-line error naming the holder's
//! pid; `sweep status` shows the jobs the live run holds as running; and a run killed by
//! SIGKILL leaves no lock behind (status no longer says running, a new run proceeds).

#[path = "support.rs"]
mod support;
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};
use support::*;

/// Long enough at t_c = 1e-6 that no job ends while the test looks (it is killed).
const T_END: f64 = 400.0;

fn status_json(out: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&ok(sweep().arg("status").arg(out).arg("--json"))).unwrap()
}

fn states(status: &serde_json::Value) -> Vec<String> {
    status["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["state"].as_str().unwrap().to_string())
        .collect()
}

/// A `sweep run` child that is killed when dropped, so a failed assertion does not leave
/// a 400 t0 run going after the test (one did, after the race fixed in e9c1e94).
struct Run(Child);

impl Drop for Run {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// Starts `sweep run` and waits until it lists a running job.
fn start_run(def: &std::path::Path, out: &std::path::Path) -> Run {
    let child = sweep()
        .arg("run")
        .arg(def)
        .arg("--out")
        .arg(out)
        .args(["--threads", "1"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    // This child's own list: a killed run's running.json stays behind and must not count.
    let mine = format!("\"pid\":{}", child.id());
    let start = Instant::now();
    while !std::fs::read_to_string(out.join("running.json"))
        .is_ok_and(|t| t.contains(&mine) && t.contains("\"jobs\":[\""))
    {
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the run never started a job"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    Run(child)
}

#[test]
fn a_second_run_is_refused_naming_the_holder_and_a_killed_run_leaves_no_lock() {
    let d = scratch("lock");
    let def = write(
        &d,
        "lock.json",
        &tiny_def("lock", T_END, &[2.0, 4.0], &[], 1).replace(TC_DEFAULT.0, TC_DEFAULT.1),
    );
    let out = d.join("out");
    let mut first = start_run(&def, &out);

    // The live run's job is running, the other pending (one thread).
    let st = status_json(&out);
    assert_eq!(states(&st), ["running", "pending"], "{st}");
    assert_eq!(st["counts"]["running"], 1, "{st}");
    assert!(ok(sweep().arg("status").arg(&out)).contains("1 running"));

    // A second run (and a Slurm-style run-job) exits at once, naming the holder's pid.
    for args in [
        vec!["run".to_string(), def.display().to_string()],
        vec![
            "run-job".into(),
            out.display().to_string(),
            "--index".into(),
            "1".into(),
        ],
    ] {
        let t0 = Instant::now();
        let mut cmd = sweep();
        cmd.args(&args);
        if args[0] == "run" {
            cmd.arg("--out").arg(&out);
        }
        let msg = fails(&mut cmd);
        assert!(
            t0.elapsed() < Duration::from_secs(10),
            "took {:?}",
            t0.elapsed()
        );
        assert!(
            msg.contains(&format!("pid {}", first.0.id())) && msg.contains("in use"),
            "{msg}"
        );
        assert_eq!(msg.trim().lines().count(), 1, "{msg}");
    }
    assert!(
        first.0.try_wait().unwrap().is_none(),
        "the first run was disturbed"
    );

    first.0.kill().unwrap(); // SIGKILL on Unix
    first.0.wait().unwrap();
    // The kernel released the lock with the process: nothing is running any more, though
    // the killed run's running.json is still there.
    assert!(out.join("running.json").exists());
    let st = status_json(&out);
    assert!(states(&st).iter().all(|s| s != "running"), "{st}");
    assert_eq!(st["counts"]["running"], 0, "{st}");

    // And a new run takes the directory.
    let _second = start_run(&def, &out);
    assert_eq!(states(&status_json(&out))[0], "running");
}

#[test]
fn every_writer_is_refused_under_a_live_run_and_sweep_json_is_untouched() {
    let d = scratch("lock-writers");
    let text = tiny_def("writers", T_END, &[2.0, 4.0], &[], 1).replace(TC_DEFAULT.0, TC_DEFAULT.1);
    let def = write(&d, "w.json", &text);
    // The same sweep with one more u*: what `prepare --extend` would add.
    let more = write(
        &d,
        "more.json",
        &text.replace("[2.0, 4.0]", "[2.0, 4.0, 6.0]"),
    );
    let out = d.join("out");
    let first = start_run(&def, &out);
    let stored = std::fs::read(out.join("sweep.json")).unwrap();
    let o = out.display().to_string();
    let m = more.display().to_string();
    for args in [
        vec!["prepare", &m, "--out", &o, "--extend"],
        vec!["aggregate", &o],
        vec!["plot", &o],
        vec!["report", &o],
        vec!["slurm", &m, "--out", &o, "--extend"],
    ] {
        let msg = fails(sweep().args(&args));
        assert!(
            msg.contains("in use") && msg.contains(&format!("pid {}", first.0.id())),
            "{args:?}: {msg}"
        );
    }
    assert_eq!(std::fs::read(out.join("sweep.json")).unwrap(), stored);
    // A reader needs no lock.
    assert!(ok(sweep().arg("status").arg(&out)).contains("1 running"));
}
