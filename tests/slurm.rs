//! `sweep slurm` against a real Slurm: a one-node cluster on loopback started by
//! `scripts/slurm-local.sh` (munged, slurmctld, slurmd by hand), stopped by a drop guard.
//! Each test has its own cluster (own directory and ports), so they run in parallel.
//!
//! The claims, each into the same summary as one entirely local run of the same sweep:
//! a sweep submitted as a job array; a sweep half run locally (`sweep run-job`) and
//! finished with `--resume` on Slurm; a running array task `scancel`led, then one
//! `sweep slurm --resume --submit` that continues it from its checkpoint; a failed task
//! rerun alone by that same one command (the `afterany` aggregation ran regardless).
//!
//! "The same summary" means: every dataset of `summary.h5` equal bit for bit, except the
//! wall-clock ones (see [`comparable`]). Slurm must be installed (`scripts/slurm-local.sh
//! install`, run by `.ci/run`); if it is not, or the cluster does not come up, the tests fail
//! with the reason, they are never skipped.

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use sweep::results::status::{self, JobState};
use sweep::results::sweep_dir::{self, SweepDir};

/// How long any one wait on Slurm may take before the test fails with the cluster's logs.
const WAIT: Duration = Duration::from_secs(300);

/// Four jobs of one to five seconds each: a narrow box, two layers, t_c = 1e-4 (at
/// docs/model.md's 1e-6 a resting bed costs millions of events per t0). The checkpoint interval
/// is long here; the cancellation case passes a short one to `sweep slurm`.
/// Under the `bare` numerics, whose 2-layer bed keeps rattling: the cancel test must catch a
/// task running with a checkpoint, which a bed frozen by the production preset's sleeping
/// finishes too soon to show.
const SWEEP: &str = r#"{"name": "slurmtest", "seed": 11, "seeds": 2, "numerics": "bare",
    "checkpoint_seconds": 600,
    "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}},
             "collision": {"t_c": 1e-4}, "run": {"t_end": 15}},
    "profiles": {"log": {"u_star": [2, 4]}}}"#;

/// How long a local `sweep` command may take: a hung engine fails the test, not CI.
const LOCAL_LIMIT: Duration = Duration::from_secs(300);

/// Datasets left out of the comparison: wall time differs between any two runs.
const NOT_COMPARED: [&str; 1] = ["wall_seconds"];

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

fn sweep_bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_sweep"))
}

/// Runs the sweep binary locally (no Slurm) and returns its stdout; fails the test if it fails.
fn sweep(args: &[&OsStr]) -> String {
    let what = format!("sweep {args:?}");
    let out = output_within(Command::new(sweep_bin()).args(args), LOCAL_LIMIT, &what);
    check(out, &what)
}

/// Runs `cmd` to completion like `Command::output`, but kills it (by its pid: it is our
/// child) and fails the test once `limit` has passed.
fn output_within(cmd: &mut Command, limit: Duration, what: &str) -> Output {
    use std::process::Stdio;
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Drain the pipes on threads so a chatty child never blocks on a full pipe.
    let mut stdout = child.stdout.take().unwrap();
    let mut stderr = child.stderr.take().unwrap();
    let out_t = std::thread::spawn(move || read_all(&mut stdout));
    let err_t = std::thread::spawn(move || read_all(&mut stderr));
    let t0 = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what} still running after {limit:?}: killed");
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Output {
        status,
        stdout: out_t.join().unwrap(),
        stderr: err_t.join().unwrap(),
    }
}

fn read_all(r: &mut impl std::io::Read) -> Vec<u8> {
    let mut v = Vec::new();
    let _ = r.read_to_end(&mut v);
    v
}

/// What of a `summary.h5` must agree between runs: every group, attribute and dataset,
/// floats bit for bit, except [`NOT_COMPARED`].
fn comparable(summary: &Path) -> Vec<String> {
    assert!(summary.exists(), "no {}", summary.display());
    sweep::store::dump(summary, &NOT_COMPARED).expect("reading summary.h5")
}

/// The summary of [`SWEEP`] run entirely locally (`sweep run`, then `sweep aggregate`),
/// computed once for all tests.
fn local_summary() -> &'static [String] {
    static LOCAL: OnceLock<Vec<String>> = OnceLock::new();
    LOCAL.get_or_init(|| {
        let scratch = Scratch::new("local");
        let def = write_definition(&scratch.0);
        let dir = scratch.0.join("local");
        sweep(&[
            "run".as_ref(),
            def.as_os_str(),
            "--out".as_ref(),
            dir.as_os_str(),
        ]);
        sweep(&["aggregate".as_ref(), dir.as_os_str()]);
        let dump = comparable(&dir.join("summary.h5"));
        // Four finished jobs, or the comparisons would compare next to nothing.
        assert!(
            dump.iter().any(|l| l.starts_with("/jobs/q_sat [4] ")),
            "{dump:#?}"
        );
        dump
    })
}

fn write_definition(dir: &Path) -> PathBuf {
    let p = dir.join("slurmtest.json");
    std::fs::write(&p, SWEEP).unwrap();
    p
}

/// The state of every job of the sweep in `dir`, from its files.
fn job_states(dir: &Path) -> Vec<JobState> {
    let sd = SweepDir::new(dir);
    let e = sweep_dir::load(&sd).expect("loading sweep.json");
    status::scan(&sd, &e.jobs)
        .into_iter()
        .map(|s| s.state)
        .collect()
}

/// The last line of `DIR/slurm/submissions.jsonl`.
fn last_submission(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("slurm/submissions.jsonl")).unwrap();
    serde_json::from_str(text.lines().last().unwrap()).unwrap()
}

/// A fresh directory under the system temp dir, removed on drop unless the test failed
/// (then it is kept for the logs and its path is printed).
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap()
            .subsec_nanos();
        let p =
            std::env::temp_dir().join(format!("sweep-slurm-{name}-{}-{nanos}", std::process::id()));
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("kept {} for inspection", self.0.display());
        } else {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// A running one-node cluster; dropping it cancels its jobs and stops the daemons.
struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
}

impl Cluster {
    fn start(dir: &Path) -> Self {
        let t0 = Instant::now();
        let out = Command::new("bash")
            .arg(repo_root().join("scripts/slurm-local.sh"))
            .arg("start")
            .arg(dir)
            .output()
            .expect("running scripts/slurm-local.sh");
        let cluster = Self {
            dir: dir.to_owned(),
            conf: dir.join("etc/slurm.conf"),
        };
        assert!(
            out.status.success(),
            "could not start the local Slurm cluster (Slurm is required for this test; \
             install it with `scripts/slurm-local.sh install`):\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        eprintln!("slurm cluster up in {:.1} s", t0.elapsed().as_secs_f64());
        cluster
    }

    /// A command with this cluster's `SLURM_CONF`.
    fn cmd(&self, program: impl AsRef<OsStr>) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    fn logs(&self) -> String {
        let out = Command::new("bash")
            .arg(repo_root().join("scripts/slurm-local.sh"))
            .arg("logs")
            .arg(&self.dir)
            .output();
        out.map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
            .unwrap_or_default()
    }

    /// `JobState` of a job (or `ARRAY_ID_INDEX` task) as scontrol reports it.
    fn job_states(&self, job: &str) -> Vec<String> {
        let out = self
            .cmd("scontrol")
            .args(["show", "job", "-o", job])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        text.lines()
            .filter_map(|l| {
                l.split_whitespace()
                    .find_map(|w| w.strip_prefix("JobState="))
            })
            .map(str::to_owned)
            .collect()
    }

    /// Polls until `done` holds, or fails with the cluster's queue and logs.
    fn wait_until(&self, what: &str, mut done: impl FnMut() -> bool) {
        let t0 = Instant::now();
        while !done() {
            if t0.elapsed() > WAIT {
                let q = self
                    .cmd("squeue")
                    .output()
                    .map(|o| o.stdout)
                    .unwrap_or_default();
                panic!(
                    "timed out after {WAIT:?} waiting for {what}\nsqueue:\n{}\n{}",
                    String::from_utf8_lossy(&q),
                    self.logs()
                );
            }
            std::thread::sleep(Duration::from_millis(250));
        }
        eprintln!("waited {:.1} s for {what}", t0.elapsed().as_secs_f64());
    }

    /// `sweep slurm` with this cluster's configuration.
    fn sweep_slurm(&self, def: &Path, dir: &Path, extra: &[&str]) -> Output {
        let mut c = self.cmd(sweep_bin());
        c.arg("slurm").arg(def).arg("--out").arg(dir).args(extra);
        c.output().unwrap()
    }

    /// Submits with `sweep slurm … --submit`, returns (array job, aggregate job, indices).
    fn submit(&self, def: &Path, dir: &Path, extra: &[&str]) -> (Option<u64>, u64, Vec<u64>) {
        let out = check(
            self.sweep_slurm(def, dir, &[&["--submit"], extra].concat()),
            "sweep slurm --submit",
        );
        let sub = last_submission(dir);
        let agg = sub["aggregate_job"].as_u64().unwrap();
        assert!(out.contains(&format!("aggregate job {agg}")), "{out}");
        let indices = sub["indices"]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| i.as_u64().unwrap())
            .collect();
        (sub["array_job"].as_u64(), agg, indices)
    }

    /// Waits until the job has ended, and returns its final state.
    fn wait_for_job(&self, job: u64) -> String {
        let mut last = String::new();
        self.wait_until(&format!("job {job} to end"), || {
            last = self.job_states(&job.to_string()).join(",");
            FINAL.contains(&last.as_str())
        });
        last
    }
}

/// Job states after which a job never runs again.
const FINAL: [&str; 6] = [
    "COMPLETED",
    "FAILED",
    "CANCELLED",
    "TIMEOUT",
    "NODE_FAIL",
    "OUT_OF_MEMORY",
];

impl Drop for Cluster {
    fn drop(&mut self) {
        let out = Command::new("bash")
            .arg(repo_root().join("scripts/slurm-local.sh"))
            .arg("stop")
            .arg(&self.dir)
            .output();
        if let Ok(o) = out {
            if !o.status.success() {
                eprintln!(
                    "stopping the cluster: {}",
                    String::from_utf8_lossy(&o.stderr)
                );
            }
        }
    }
}

fn check(out: Output, what: &str) -> String {
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn cluster_runs_a_job_array_and_an_afterany_job() {
    let scratch = Scratch::new("smoke");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let out = cluster
        .cmd("sbatch")
        .args(["--parsable", "--array=0-2", "-o"])
        .arg(scratch.0.join("task-%a.out"))
        .args([
            "--wrap",
            "echo task $SLURM_ARRAY_TASK_ID; [ $SLURM_ARRAY_TASK_ID != 1 ]",
        ])
        .output()
        .unwrap();
    let array: u64 = check(out, "sbatch").trim().parse().unwrap();
    let out = cluster
        .cmd("sbatch")
        .args([
            "--parsable",
            &format!("--dependency=afterany:{array}"),
            "-o",
            "/dev/null",
        ])
        .args(["--wrap", "true"])
        .output()
        .unwrap();
    let after: u64 = check(out, "sbatch").trim().parse().unwrap();
    assert_eq!(cluster.wait_for_job(after), "COMPLETED");
    let mut states = cluster.job_states(&array.to_string());
    states.sort();
    assert_eq!(states, ["COMPLETED", "COMPLETED", "FAILED"]);
    let task2 = std::fs::read_to_string(scratch.0.join("task-2.out")).unwrap();
    assert_eq!(task2.trim(), "task 2");
}

#[test]
fn slurm_array_aggregates_into_the_local_summary() {
    let scratch = Scratch::new("array");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let def = write_definition(&scratch.0);
    let dir = scratch.0.join("onslurm");
    // Without --submit nothing reaches Slurm: the commands are printed.
    let dry = check(
        cluster.sweep_slurm(&def, &dir, &["--max-parallel", "2"]),
        "sweep slurm",
    );
    assert!(dry.contains("--array=0-3%2"), "{dry}");
    assert!(!dir.join("slurm/submissions.jsonl").exists());

    let (array, agg, indices) = cluster.submit(&def, &dir, &["--max-parallel", "2"]);
    assert_eq!(indices, [0, 1, 2, 3]);
    let array = array.expect("an array job");
    assert_eq!(cluster.wait_for_job(agg), "COMPLETED", "{}", cluster.logs());
    assert_eq!(cluster.job_states(&array.to_string()), ["COMPLETED"; 4]);
    assert_eq!(job_states(&dir), [JobState::Done; 4]);
    assert_eq!(comparable(&dir.join("summary.h5")), local_summary());
}

#[test]
fn half_local_half_slurm_aggregates_into_the_local_summary() {
    let scratch = Scratch::new("mixed");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let def = write_definition(&scratch.0);
    let dir = scratch.0.join("mixed");
    sweep(&[
        "prepare".as_ref(),
        def.as_os_str(),
        "--out".as_ref(),
        dir.as_os_str(),
    ]);
    for i in ["1", "2"] {
        sweep(&[
            "run-job".as_ref(),
            dir.as_os_str(),
            "--index".as_ref(),
            i.as_ref(),
        ]);
    }
    // Submitting everything again would redo finished work: refused without --resume.
    let refused = cluster.sweep_slurm(&def, &dir, &["--submit"]);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--resume"));

    let (_, agg, indices) = cluster.submit(&def, &dir, &["--resume"]);
    assert_eq!(indices, [0, 3]);
    assert_eq!(cluster.wait_for_job(agg), "COMPLETED", "{}", cluster.logs());
    assert_eq!(comparable(&dir.join("summary.h5")), local_summary());
    // Nothing left to run: a resume would only aggregate again.
    let again = check(
        cluster.sweep_slurm(&def, &dir, &["--resume"]),
        "sweep slurm --resume",
    );
    assert!(again.contains("all 4 jobs are done"), "{again}");
    assert!(!again.contains("--array"), "{again}");
}

#[test]
fn cancelled_task_resumes_from_its_checkpoint_into_the_local_summary() {
    let scratch = Scratch::new("cancel");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let def = write_definition(&scratch.0);
    let dir = scratch.0.join("cancel");
    // One task at a time, checkpoints every 0.2 s: task 0 is caught running with one.
    let opts = ["--max-parallel", "1", "--checkpoint-seconds", "0.2"];
    let (array, agg, _) = cluster.submit(&def, &dir, &opts);
    let array = array.expect("an array job");
    let task0 = format!("{array}_0");
    cluster.wait_until("task 0 running with a checkpoint", || {
        cluster.job_states(&task0) == ["RUNNING"] && job_states(&dir)[0] == JobState::Interrupted
    });
    // While the first submission is queued or running, a resume would run jobs twice:
    // refused, by the directory's lock that the running task holds (shared), or, for tasks
    // still queued, by the check of the earlier submission's jobs.
    let early = cluster.sweep_slurm(&def, &dir, &["--resume", "--submit"]);
    assert!(!early.status.success());
    let said = String::from_utf8_lossy(&early.stderr);
    assert!(
        said.contains("still queued or running")
            || said.contains("in use by another sweep process"),
        "{said}"
    );

    check(
        cluster.cmd("scancel").arg(&task0).output().unwrap(),
        "scancel",
    );
    cluster.wait_for_job(agg);
    assert_eq!(cluster.job_states(&task0), ["CANCELLED"]);
    let states = job_states(&dir);
    assert_eq!(
        states[0],
        JobState::Interrupted,
        "the checkpoint must survive scancel"
    );
    assert_eq!(&states[1..], [JobState::Done; 3]);

    let (array2, agg2, indices) = cluster.submit(&def, &dir, &["--resume", "--max-parallel", "1"]);
    assert_eq!(indices, [0]);
    assert_eq!(
        cluster.wait_for_job(agg2),
        "COMPLETED",
        "{}",
        cluster.logs()
    );
    let log = dir.join(format!("slurm/logs/array-{}_0.out", array2.unwrap()));
    let log = std::fs::read_to_string(&log).unwrap();
    assert!(log.contains("(1 resumed from a checkpoint)"), "{log}");
    assert_eq!(comparable(&dir.join("summary.h5")), local_summary());
}

#[test]
fn failed_task_is_rerun_by_one_resume_into_the_local_summary() {
    let scratch = Scratch::new("failed");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let def = write_definition(&scratch.0);
    let dir = scratch.0.join("failed");
    // A `sweep` that fails array task 1 the first time (as a node failure or a bad
    // module load would), and is the real binary otherwise.
    let wrapper = scratch.0.join("flaky-sweep");
    let marker = scratch.0.join("failed-once");
    let script = format!(
        "#!/bin/bash\n\
         if [ \"${{SLURM_ARRAY_TASK_ID:-}}\" = 1 ] && [ ! -e {m} ]; then touch {m}; exit 3; fi\n\
         exec {bin} \"$@\"\n",
        m = marker.display(),
        bin = sweep_bin().display()
    );
    std::fs::write(&wrapper, script).unwrap();
    check(
        Command::new("chmod")
            .arg("+x")
            .arg(&wrapper)
            .output()
            .unwrap(),
        "chmod",
    );
    let bin = wrapper.display().to_string();
    let opts = ["--max-parallel", "2", "--sweep-bin", bin.as_str()];

    let (array, agg, _) = cluster.submit(&def, &dir, &opts);
    cluster.wait_for_job(agg);
    let mut states = cluster.job_states(&array.unwrap().to_string());
    states.sort();
    assert_eq!(states, ["COMPLETED", "COMPLETED", "COMPLETED", "FAILED"]);
    use JobState::{Done, Pending};
    assert_eq!(job_states(&dir), [Done, Pending, Done, Done]);

    // Rerunning only what failed is one command.
    let (_, agg2, indices) = cluster.submit(&def, &dir, &[&["--resume"], &opts[..]].concat());
    assert_eq!(indices, [1]);
    assert_eq!(
        cluster.wait_for_job(agg2),
        "COMPLETED",
        "{}",
        cluster.logs()
    );
    assert_eq!(comparable(&dir.join("summary.h5")), local_summary());
}

/// [`SWEEP`] as continuation chains (up over u* = 2, 4): one chain per seed.
fn chained_definition(dir: &Path) -> PathBuf {
    let p = dir.join("slurmchain.json");
    let text = SWEEP
        .replace(r#""name": "slurmtest""#, r#""name": "slurmchain""#)
        .replace(r#""run": {"t_end": 15}"#, r#""run": {"t_end": 3}"#)
        .replace(
            r#""numerics": "bare","#,
            r#""numerics": "bare", "continuation": {"direction": "up"},"#,
        );
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn continuation_chains_run_one_array_task_each_into_the_local_summary() {
    let scratch = Scratch::new("chains");
    let cluster = Cluster::start(&scratch.0.join("cluster"));
    let def = chained_definition(&scratch.0);
    let local = scratch.0.join("local");
    sweep(&[
        "run".as_ref(),
        def.as_os_str(),
        "--out".as_ref(),
        local.as_os_str(),
    ]);
    sweep(&["aggregate".as_ref(), local.as_os_str()]);

    let dir = scratch.0.join("onslurm");
    // Jobs 0, 1 are seed 0's chain, 2, 3 seed 1's: one task from each chain's first link.
    let (array, agg, indices) = cluster.submit(&def, &dir, &[]);
    assert_eq!(indices, [0, 2]);
    let array = array.expect("an array job");
    assert_eq!(cluster.wait_for_job(agg), "COMPLETED", "{}", cluster.logs());
    assert_eq!(cluster.job_states(&array.to_string()), ["COMPLETED"; 2]);
    assert_eq!(job_states(&dir), [JobState::Done; 4]);
    assert_eq!(
        comparable(&dir.join("summary.h5")),
        comparable(&local.join("summary.h5"))
    );
}
