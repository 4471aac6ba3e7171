//! Thread-count independence: the same sweep run with 1 and with 2 worker threads gives
//! identical job files: every dataset and attribute equal bit for bit except
//! `wall_seconds` (see `sweep::store::dump`), with the sleeping shortcut off and on.

#[path = "support.rs"]
mod support;
use support::*;

#[test]
fn one_and_two_threads_give_identical_job_files() {
    let d = scratch("threads");
    let text = tiny_def("t", 1.5, &[2.0, 5.0], &[0.5], 2);
    assert_eq!(identical_on_one_and_two_threads(&d, &text).len(), 6);
}

#[test]
fn one_and_two_threads_give_identical_job_files_with_beds_asleep() {
    // The stillness policy on a 0.1 t0 window, with a bed below threshold that falls
    // asleep (its wakes take the load above them), and two that move.
    let d = scratch("threads-sleep");
    let plain = tiny_def("t", 1.5, &[0.5, 5.0], &[0.5], 2);
    let asleep = plain.replacen(
        r#""base": {"#,
        r#""base": {"sleep": {"policy": {"stillness": {"window": 10}}},"#,
        1,
    );
    assert_ne!(plain, asleep);
    identical_on_one_and_two_threads(&d, &asleep);
    // The shortcut took part: the resting bed executed fewer events than without it.
    let off = run_definition(&d, "off", &plain, "off");
    let events = |dir: &std::path::Path| -> u64 {
        jobs_at(dir, "log", 0.5)
            .iter()
            .map(|p| {
                open_h5_copy(p)
                    .attr("events")
                    .unwrap()
                    .read_scalar::<u64>()
                    .unwrap()
            })
            .sum()
    };
    let (on, off) = (events(&d.join("one")), events(&off));
    assert!(on > 0 && on < off, "asleep {on} events, awake {off}");
}

/// The job files of the results directory `dir` at (`profile`, `u_star`), from its
/// `sweep.json`.
fn jobs_at(dir: &std::path::Path, profile: &str, u_star: f64) -> Vec<std::path::PathBuf> {
    let text = std::fs::read_to_string(dir.join("sweep.json")).unwrap();
    let stored: serde_json::Value = serde_json::from_str(&text).unwrap();
    let jobs: Vec<_> = stored["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|j| j["u_star"].as_f64() == Some(u_star) && j["profile"] == profile)
        .map(|j| {
            dir.join("jobs")
                .join(format!("{}.h5", j["id"].as_str().unwrap()))
        })
        .collect();
    assert!(!jobs.is_empty(), "no job at {profile} u* = {u_star}");
    jobs
}

/// Runs the definition `text` with 1 and with 2 threads, asserts that the two sets of job
/// files are identical, and returns those of the 1-thread run.
fn identical_on_one_and_two_threads(d: &std::path::Path, text: &str) -> Vec<std::path::PathBuf> {
    let def = write(d, "t.json", text);
    let (one, two) = (d.join("one"), d.join("two"));
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&one)
        .args(["--threads", "1"]));
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&two)
        .args(["--threads", "2"]));
    let a = job_files(&one);
    let b = job_files(&two);
    assert_eq!(
        a.iter()
            .map(|p| p.file_name().unwrap().to_owned())
            .collect::<Vec<_>>(),
        b.iter()
            .map(|p| p.file_name().unwrap().to_owned())
            .collect::<Vec<_>>()
    );
    for (x, y) in a.iter().zip(&b) {
        let dx = sweep::store::dump(x, &["wall_seconds"]).unwrap();
        let dy = sweep::store::dump(y, &["wall_seconds"]).unwrap();
        assert_eq!(dx, dy, "{} differs", x.display());
    }
    a
}
