//! Calls to Slurm's client tools: `sbatch` to submit the scripts (and the record of each
//! submission in `submissions.jsonl`), `squeue` to see which of this directory's jobs are
//! still queued or running. Decides nothing about which jobs to submit (`mod.rs` does).

use super::plan::Plan;
use super::scripts::array_spec;
use anyhow::{ensure, Context, Result};
use std::path::{Path, PathBuf};
use std::process::Command;

impl Plan {
    /// Calls sbatch for the array (if any index is left) and the aggregation job.
    pub(super) fn submit(&self, indices: &[usize]) -> Result<Submission> {
        let array = array_spec(indices, self.max_parallel);
        let array_job = if indices.is_empty() {
            None
        } else {
            let flag = format!("--array={array}");
            Some(sbatch(&[flag.as_str()], &self.array_script_path())?)
        };
        let dep = array_job.map(|id| format!("--dependency=afterany:{id}"));
        let dep_args: Vec<&str> = dep.iter().map(String::as_str).collect();
        let aggregate_job = sbatch(&dep_args, &self.aggregate_script_path())?;
        let sub = Submission {
            array_job,
            array,
            aggregate_job,
            indices: indices.to_vec(),
        };
        sub.record(&self.slurm_dir())?;
        Ok(sub)
    }
}

/// One `--submit`: what was submitted, as recorded in `submissions.jsonl`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Submission {
    array_job: Option<u64>,
    /// The `--array` value, `%K` included.
    array: String,
    aggregate_job: u64,
    indices: Vec<usize>,
}

impl Submission {
    pub(super) fn describe(&self) -> String {
        match self.array_job {
            Some(a) => format!(
                "array job {a}: {} tasks (--array={})\naggregate job {} (afterany:{a})",
                self.indices.len(),
                self.array,
                self.aggregate_job
            ),
            None => format!("aggregate job {}", self.aggregate_job),
        }
    }

    fn record(&self, slurm_dir: &Path) -> Result<()> {
        use std::io::Write as _;
        let path = slurm_dir.join("submissions.jsonl");
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)?;
        writeln!(f, "{}", serde_json::to_string(self)?)?;
        Ok(())
    }
}

/// Ids of this directory's jobs that squeue still lists (pending, running, completing):
/// those whose batch script is this `DIR`'s `array.sh` or `aggregate.sh`, however they were
/// submitted (`--submit`, `submit.sh`, or sbatch by hand).
pub(super) fn live_jobs(plan: &Plan) -> Result<Vec<u64>> {
    // %F: the array's job id for array tasks, the job id otherwise; %o: the script.
    let out = run_tool(Command::new("squeue").args(["-h", "-o", "%F|%o"]))?;
    let scripts = [plan.array_script_path(), plan.aggregate_script_path()];
    Ok(ours_in_queue(&out, &scripts))
}

/// The job ids of `squeue -o "%F|%o"` lines running one of `scripts`, each once.
pub(super) fn ours_in_queue(squeue: &str, scripts: &[PathBuf]) -> Vec<u64> {
    let mut ids: Vec<u64> = squeue
        .lines()
        .filter_map(|l| l.trim().split_once('|'))
        .filter(|(_, cmd)| scripts.iter().any(|s| Path::new(cmd) == s))
        .filter_map(|(id, _)| id.parse().ok())
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// Runs `sbatch --parsable ARGS SCRIPT` and returns the job id.
fn sbatch(args: &[&str], script: &Path) -> Result<u64> {
    let out = run_tool(
        Command::new("sbatch")
            .arg("--parsable")
            .args(args)
            .arg(script),
    )?;
    parse_parsable(&out).with_context(|| format!("sbatch printed {out:?}"))
}

/// `--parsable` prints `JOBID` or `JOBID;CLUSTER`.
pub(super) fn parse_parsable(out: &str) -> Result<u64> {
    let id = out.trim().split(';').next().unwrap_or_default();
    id.parse().context("no job id")
}

/// Runs a Slurm client tool; a failure carries its stderr.
fn run_tool(cmd: &mut Command) -> Result<String> {
    let name = cmd.get_program().to_string_lossy().into_owned();
    let out = cmd
        .output()
        .with_context(|| format!("running {name} (is Slurm's client installed and on PATH?)"))?;
    ensure!(
        out.status.success(),
        "{name} failed ({}): {}",
        out.status,
        String::from_utf8_lossy(&out.stderr).trim()
    );
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}
