//! Continuation sweeps end to end: a chain of links equals the same runs made one by one
//! with `sweep single --start-from`, bit for bit; a chain killed with SIGKILL mid-link
//! resumes at its first unfinished link to the same files; 1 and 2 threads give the same
//! files; the summary keeps each branch as its own ensemble with its threshold.
//!
//! "The same files" means every dataset and attribute bit for bit except `wall_seconds`
//! (`sweep::store::dump`).

#[path = "support.rs"]
mod support;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use support::*;
use sweep::define::SweepJob;
use sweep::results::sweep_dir::{load, SweepDir};

/// The tiny sweep of `support::tiny_def` as a continuation over log u* = 2, 3, 4.
fn chained(name: &str, t_end: f64, seeds: u32, continuation: &str) -> String {
    tiny_def(name, t_end, &[2.0, 3.0, 4.0], &[], seeds).replacen(
        r#""numerics": "bare","#,
        &format!(r#""numerics": "bare", "continuation": {continuation},"#),
        1,
    )
}

fn jobs_of(dir: &Path) -> Vec<SweepJob> {
    load(&SweepDir::new(dir)).unwrap().jobs
}

fn dump(p: &Path) -> Vec<String> {
    sweep::store::dump(&private_copy(p), &["wall_seconds"]).unwrap()
}

/// The dump of a job file without its root attributes (job id, ensemble, replica: what
/// names the job rather than what it computed).
fn computed(p: &Path) -> Vec<String> {
    dump(p)
        .into_iter()
        .filter(|l| {
            l.split(' ')
                .next()
                .is_some_and(|path| path.matches('/').count() >= 2)
        })
        .collect()
}

fn dumps(dir: &Path) -> Vec<(String, Vec<String>)> {
    job_files(dir)
        .into_iter()
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                dump(&p),
            )
        })
        .collect()
}

#[test]
fn a_chain_of_three_links_equals_three_single_runs_each_from_the_last_bed() {
    let d = scratch("chain-singles");
    let out = run_definition(
        &d,
        "c",
        &chained("c", 0.5, 1, r#"{"direction": "up"}"#),
        "out",
    );
    let jobs = jobs_of(&out);
    assert_eq!(
        jobs.iter().map(|j| j.u_star).collect::<Vec<_>>(),
        [2.0, 3.0, 4.0]
    );
    let mut previous: Option<PathBuf> = None;
    for (k, j) in jobs.iter().enumerate() {
        let scenario = write(&d, &format!("s{k}.json"), &j.scenario_json());
        let single = d.join(format!("single{k}.h5"));
        let mut c = sweep();
        c.args(["single", "--numerics", "bare", "--scenario"])
            .arg(&scenario)
            .arg("--out")
            .arg(&single);
        if let Some(p) = &previous {
            c.arg("--start-from").arg(p);
        }
        ok(&mut c);
        let link = out.join("jobs").join(format!("{}.h5", j.id));
        let (a, b) = (computed(&link), computed(&single));
        assert!(a.iter().any(|l| l.starts_with("/final_state/")), "{a:?}");
        assert_eq!(
            a, b,
            "link {k} (u* = {}) differs from its single run",
            j.u_star
        );
        previous = Some(single);
    }
    // The last link's movie replays it from its predecessor's bed: the replay's q(t) is
    // checked against the stored one, which a replay from the fresh bed would miss.
    let last = out.join("jobs").join(format!("{}.h5", jobs[2].id));
    let text = ok(sweep()
        .arg("movie")
        .arg(&last)
        .arg("--out")
        .arg(d.join("last.gif")));
    assert!(text.contains("bit-identical at 6/6"), "{text}");
}

#[test]
fn one_and_two_threads_give_the_same_chains_and_branches_get_thresholds() {
    let d = scratch("chain-threads");
    let text = chained("t", 0.5, 2, r#"{"direction": "both"}"#);
    let def = write(&d, "t.json", &text);
    let mut runs = Vec::new();
    for threads in ["1", "2"] {
        let out = d.join(format!("out{threads}"));
        ok(sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(&out)
            .args(["--threads", threads]));
        runs.push(dumps(&out));
    }
    assert_eq!(runs[0].len(), 10, "2 chains of 5 links");
    assert_eq!(runs[0], runs[1]);

    let text = ok(sweep().arg("aggregate").arg(d.join("out1")));
    assert!(
        text.contains("log;branch=up") && text.contains("log;branch=down"),
        "{text}"
    );
    let sm = sweep::store::read_summary(&private_copy(&d.join("out1/summary.h5"))).unwrap();
    let labels: Vec<&str> = sm.ensembles.iter().map(|e| e.label.as_str()).collect();
    assert_eq!(labels, ["log;branch=down", "log;branch=up"]);
    let rows: Vec<&str> = sm.thresholds.iter().map(|t| t.ensemble.as_str()).collect();
    assert_eq!(rows, ["log;branch=down", "log;branch=up"]);
    // At u* = 2-4 the tiny bed moves at every link: no seed crosses, each is counted.
    for t in &sm.thresholds {
        assert_eq!(t.crossed + t.censored_start + t.censored_end, 2, "{t:?}");
    }
    // The report draws both branches on one axis and tables the thresholds.
    ok(sweep().arg("report").arg(d.join("out1")));
    assert!(d.join("out1/plots/hysteresis_log.svg").exists());
    let page = std::fs::read_to_string(d.join("out1/report.html")).unwrap();
    assert!(
        page.contains("id=\"continuation\""),
        "no continuation section"
    );
    assert!(
        page.contains("<td>log;branch=down</td>"),
        "no threshold row"
    );
}

#[test]
fn a_chain_killed_mid_link_resumes_at_its_first_unfinished_link_bit_identical() {
    let d = scratch("chain-kill");
    // docs/model.md's t_c makes each link last long enough to be killed in the middle.
    let text = chained("k", 2.0, 1, r#"{"direction": "up"}"#).replace(TC_DEFAULT.0, TC_DEFAULT.1);
    let def = write(&d, "k.json", &text);
    let reference = d.join("reference");
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&reference)
        .args(["--threads", "1"]));

    let out = d.join("killed");
    let jobs = jobs_of(&reference);
    let second = out.join("jobs").join(format!("{}.ckpt.json", jobs[1].id));
    let mut child = spawn_killable_run(&def, &out);
    let start = Instant::now();
    while !second.exists() {
        assert!(
            !out.join("jobs").join(format!("{}.h5", jobs[1].id)).exists(),
            "the second link finished before a checkpoint was seen: make t_end longer"
        );
        assert!(
            start.elapsed() < Duration::from_secs(300),
            "no checkpoint of the second link"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(out.join("jobs").join(format!("{}.h5", jobs[0].id)).exists());
    assert!(!out.join("jobs").join(format!("{}.h5", jobs[2].id)).exists());

    let text = ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&out)
        .args(["--threads", "1"]));
    assert!(text.contains("1 of 3 jobs already done"), "{text}");
    assert!(text.contains("(1 resumed from a checkpoint)"), "{text}");
    assert_eq!(dumps(&out), dumps(&reference));
}

#[test]
fn a_run_job_task_runs_its_chain_from_that_link_on() {
    let d = scratch("chain-run-job");
    let def = write(
        &d,
        "r.json",
        &chained("r", 0.5, 1, r#"{"direction": "down", "start": "steady"}"#),
    );
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let jobs = jobs_of(&out);
    let branches: Vec<String> = jobs.iter().map(SweepJob::ensemble).collect();
    assert_eq!(
        branches,
        [
            "log;branch=lead",
            "log;branch=down",
            "log;branch=down",
            "log;branch=down"
        ]
    );
    // A link whose predecessor has not run fails, naming it, and writes nothing.
    let line = fails(sweep().arg("run-job").arg(&out).args(["--index", "2"]));
    assert!(
        line.contains(&jobs[1].id) && line.contains("has not finished"),
        "{line}"
    );
    ok(sweep().arg("run-job").arg(&out).args(["--index", "0"]));
    assert_eq!(
        job_files(&out).len(),
        4,
        "the whole chain ran from its first link"
    );
    let status: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    assert!(
        status["jobs"]
            .as_array()
            .unwrap()
            .iter()
            .all(|j| j["state"] == "done"),
        "{status}"
    );
    let branches: Vec<&str> = status["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["branch"].as_str().unwrap())
        .collect();
    assert_eq!(branches, ["lead", "down", "down", "down"]);
}
