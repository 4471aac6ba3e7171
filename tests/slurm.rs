//! `sweep slurm` against a real Slurm: a one-node cluster on loopback started by
//! `scripts/slurm-local.sh` (munged, slurmctld, slurmd by hand), stopped by a drop guard.
//!
//! The claims: a sweep submitted as a job array aggregates into the same summary as a local
//! run of the same sweep; and after `scancel` of a running array task, one
//! `sweep slurm --resume --submit` finishes the sweep, the interrupted job continuing from
//! its checkpoint, into that same summary.
//!
//! "The same summary" means: every dataset of `summary.h5` equal bit for bit, except the
//! wall-clock ones (see [`comparable`]). Slurm must be installed (`scripts/slurm-local.sh
//! install`, run by `.ci/run`); if it is not, or the cluster does not come up, the tests fail
//! with the reason, they are never skipped.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// How long any one wait on Slurm may take before the test fails with the cluster's logs.
const WAIT: Duration = Duration::from_secs(300);

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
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
    fn cmd(&self, program: impl AsRef<std::ffi::OsStr>) -> Command {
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
        eprintln!("{what}: {:.1} s", t0.elapsed().as_secs_f64());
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
