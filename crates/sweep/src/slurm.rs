//! `sweep slurm`: a sweep as a Slurm job array plus one aggregation job.
//!
//! Boundary: this module writes batch scripts and calls `sbatch` and `squeue`; it never
//! runs a job itself. Each array task is `sweep run-job DIR --index $SLURM_ARRAY_TASK_ID`
//! (in a continuation sweep, one task per chain: the index of its first unfinished link,
//! and `run-job` runs the chain's links from there in order),
//! the same code path (checkpoints, temporary name and rename) as a local run, and the
//! aggregation job is `sweep aggregate DIR`. So job ids, seeds and files are those of a
//! local run, and a sweep may be run partly here, partly there.
//!
//! Layout written under `DIR/slurm/`: `array.sh`, `aggregate.sh`, `submit.sh` (the sbatch
//! commands, for submitting by hand), `logs/` (Slurm's output files) and
//! `submissions.jsonl` (one line per `--submit`: the job ids and indices; a record for
//! people and tests). A resume is refused while squeue lists a job running this `DIR`'s
//! scripts, so no job runs twice at once.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::results::sweep_dir::SweepDir;
use anyhow::{ensure, Context, Result};

/// Arguments of `sweep slurm`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Examples:
  sweep slurm sweeps/log.json --out /scratch/me/log --time 02:00:00 --max-parallel 50
  sweep slurm sweeps/log.json --out /scratch/me/log --time 02:00:00 --max-parallel 50 --submit
  sweep slurm sweeps/log.json --out /scratch/me/log --resume --submit   # rerun what is not done
Scripts and Slurm logs go to DIR/slurm/; see docs/cluster.md.")]
pub struct SlurmArgs {
    /// The sweep definition (JSON).
    pub sweep: PathBuf,
    /// Output directory (the same as for a local run of this sweep).
    #[arg(long)]
    pub out: PathBuf,
    /// Slurm partition for all jobs (default: the cluster's default partition).
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each array task, `HH:MM:SS` or `D-HH:MM:SS`.
    #[arg(long)]
    pub time: Option<String>,
    /// CPUs per array task.
    #[arg(long, default_value_t = 1)]
    pub cpus_per_task: u32,
    /// At most K array tasks run at once (`--array=...%K`).
    #[arg(long)]
    pub max_parallel: Option<u32>,
    /// Call sbatch and print the job ids (default: print the commands).
    #[arg(long)]
    pub submit: bool,
    /// Submit only the jobs that `sweep status` does not count as done; interrupted jobs
    /// continue from their checkpoints.
    #[arg(long)]
    pub resume: bool,
    /// Add new jobs of an extended definition to an existing DIR (as `sweep prepare --extend`).
    #[arg(long)]
    pub extend: bool,
    /// The `sweep` binary the jobs run (default: this one). Must be reachable from the
    /// compute nodes at the same path.
    #[arg(long)]
    pub sweep_bin: Option<PathBuf>,
    /// Any other sbatch option for both scripts, as one word (repeatable), e.g.
    /// `--sbatch-option=--account=phys --sbatch-option=--mem=2G`.
    #[arg(
        long = "sbatch-option",
        value_name = "OPTION",
        allow_hyphen_values = true
    )]
    pub sbatch_options: Vec<String>,
    /// Wall seconds between checkpoints of each task [default: the definition's, else 180].
    #[arg(long, allow_negative_numbers = true)]
    pub checkpoint_seconds: Option<f64>,
}

/// Prepares the sweep, writes the batch scripts and submits or prints them.
pub fn run(args: &SlurmArgs) -> Result<()> {
    let plan = Plan::from_args(args)?;
    // Held while sweep.json and the scripts are written; the array tasks take it shared
    // when they run, after this command has ended.
    let _held = crate::results::lock::writer(&SweepDir::new(&plan.dir))?;
    let expanded = glue::prepare(&args.sweep, &plan.dir, args.extend)?;
    let jobs = expanded.jobs.len();
    let (not_done, states) = glue::not_done(&plan.dir, &expanded);
    let to_run = select_indices(&plan, jobs, not_done)?;
    // One array task per chain, from its first unfinished link (every job, without
    // continuation).
    let indices = expanded.chain_heads(&to_run);
    plan.write_scripts(&indices)?;
    if indices.is_empty() {
        crate::output::line(&format!(
            "all {jobs} jobs are done; only the aggregation job is needed"
        ));
    } else {
        let tasks = if indices.len() < to_run.len() {
            format!(", in {} chains (one array task each)", indices.len())
        } else {
            String::new()
        };
        crate::output::line(&format!(
            "{} of {jobs} jobs to run ({states}){tasks}",
            to_run.len()
        ));
    }
    if args.submit {
        let sub = plan.submit(&indices)?;
        crate::output::line(&sub.describe());
    } else {
        crate::output::text(&plan.submit_commands(&indices));
    }
    Ok(())
}

/// Validated settings of one `sweep slurm` call, with absolute paths.
#[derive(Debug, Clone)]
struct Plan {
    dir: PathBuf,
    sweep_bin: PathBuf,
    job_name: String,
    partition: Option<String>,
    time: Option<String>,
    cpus_per_task: u32,
    max_parallel: Option<u32>,
    checkpoint_seconds: Option<f64>,
    sbatch_options: Vec<String>,
    resume: bool,
    submit: bool,
}

impl Plan {
    fn from_args(args: &SlurmArgs) -> Result<Self> {
        if let Some(t) = &args.time {
            ensure!(
                valid_time(t),
                "--time {t:?}: expected HH:MM:SS or D-HH:MM:SS"
            );
        }
        ensure!(
            args.cpus_per_task >= 1,
            "--cpus-per-task must be at least 1"
        );
        ensure!(
            args.max_parallel != Some(0),
            "--max-parallel must be at least 1"
        );
        for o in &args.sbatch_options {
            ensure!(
                o.starts_with("--")
                    && !o.contains(char::is_whitespace)
                    && !o.starts_with("--array"),
                "--sbatch-option {o:?}: expected one word such as --account=NAME (not --array)"
            );
        }
        if let Some(c) = args.checkpoint_seconds {
            ensure!(
                c.is_finite() && c >= 0.0,
                "--checkpoint-seconds {c}: must be finite and >= 0"
            );
        }
        if let Some(p) = &args.partition {
            ensure!(plain_word(p), "--partition {p:?}: not a partition name");
        }
        std::fs::create_dir_all(&args.out)
            .with_context(|| format!("creating {}", args.out.display()))?;
        let dir = std::fs::canonicalize(&args.out)?;
        let sweep_bin = match &args.sweep_bin {
            Some(b) => {
                std::fs::canonicalize(b).with_context(|| format!("--sweep-bin {}", b.display()))?
            }
            None => std::env::current_exe().context("locating the sweep binary")?,
        };
        for p in [&dir, &sweep_bin] {
            ensure!(
                slurm_safe_path(p),
                "{}: #SBATCH lines and Slurm's file patterns cannot hold whitespace, quotes or '%'",
                p.display()
            );
        }
        Ok(Self {
            job_name: job_name(&dir),
            dir,
            sweep_bin,
            partition: args.partition.clone(),
            time: args.time.clone(),
            cpus_per_task: args.cpus_per_task,
            max_parallel: args.max_parallel,
            checkpoint_seconds: args.checkpoint_seconds,
            sbatch_options: args.sbatch_options.clone(),
            resume: args.resume,
            submit: args.submit,
        })
    }

    fn slurm_dir(&self) -> PathBuf {
        self.dir.join("slurm")
    }

    fn array_script_path(&self) -> PathBuf {
        self.slurm_dir().join("array.sh")
    }

    fn aggregate_script_path(&self) -> PathBuf {
        self.slurm_dir().join("aggregate.sh")
    }

    /// The `#SBATCH` header shared by both scripts.
    fn header(&self, name: &str, output: &str, with_limits: bool) -> String {
        let mut s = String::from("#!/bin/bash\n");
        let _ = writeln!(s, "#SBATCH --job-name={name}");
        let _ = writeln!(
            s,
            "#SBATCH --output={}/logs/{output}",
            self.slurm_dir().display()
        );
        if let Some(p) = &self.partition {
            let _ = writeln!(s, "#SBATCH --partition={p}");
        }
        for o in &self.sbatch_options {
            let _ = writeln!(s, "#SBATCH {o}");
        }
        if with_limits {
            let _ = writeln!(s, "#SBATCH --cpus-per-task={}", self.cpus_per_task);
            if let Some(t) = &self.time {
                let _ = writeln!(s, "#SBATCH --time={t}");
            }
        }
        s
    }

    /// `array.sh`: one array task runs one job, by its index in `DIR/sweep.json`.
    fn array_script(&self) -> String {
        let mut s = self.header(&self.job_name, "array-%A_%a.out", true);
        s.push_str(
            "# Generated by `sweep slurm`; submit with sbatch --array=INDICES (see submit.sh).\n\
             # exec: Slurm's SIGTERM (scancel, time limit) reaches the job directly.\n\
             set -euo pipefail\n",
        );
        let _ = writeln!(s, "cd {}", shell_quote(&self.dir.display().to_string()));
        let mut words = vec![self.sweep_bin.display().to_string(), "run-job".into()];
        words.push(self.dir.display().to_string());
        if let Some(c) = self.checkpoint_seconds {
            words.extend(["--checkpoint-seconds".to_string(), c.to_string()]);
        }
        let words: Vec<String> = words.iter().map(|w| shell_quote(w)).collect();
        let _ = writeln!(
            s,
            "exec {} --index \"$SLURM_ARRAY_TASK_ID\"",
            words.join(" ")
        );
        s
    }

    /// `aggregate.sh`: runs after the array whatever its tasks' fate (`afterany`).
    fn aggregate_script(&self) -> String {
        let mut s = self.header(
            &format!("{}-aggregate", self.job_name),
            "aggregate-%j.out",
            false,
        );
        let bin = shell_quote(&self.sweep_bin.display().to_string());
        let dir = shell_quote(&self.dir.display().to_string());
        s.push_str("# Generated by `sweep slurm`; depends on the array with afterany.\n");
        s.push_str("set -euo pipefail\n");
        let _ = writeln!(s, "cd {dir}");
        // The status goes to the log first, so an incomplete sweep is visible there.
        let _ = writeln!(s, "{bin} status {dir} || true");
        let _ = writeln!(s, "exec {bin} aggregate {dir}");
        s
    }

    fn write_scripts(&self, indices: &[usize]) -> Result<()> {
        std::fs::create_dir_all(self.slurm_dir().join("logs"))?;
        write_executable(&self.array_script_path(), &self.array_script())?;
        write_executable(&self.aggregate_script_path(), &self.aggregate_script())?;
        let submit = format!(
            "#!/bin/bash\nset -euo pipefail\n{}",
            self.submit_commands(indices)
        );
        write_executable(&self.slurm_dir().join("submit.sh"), &submit)
    }

    /// The sbatch commands for these indices, as shell text.
    fn submit_commands(&self, indices: &[usize]) -> String {
        let agg = shell_quote(&self.aggregate_script_path().display().to_string());
        if indices.is_empty() {
            return format!("echo \"aggregate job $(sbatch --parsable {agg})\"\n");
        }
        let spec = array_spec(indices, self.max_parallel);
        let arr = shell_quote(&self.array_script_path().display().to_string());
        format!(
            "array=$(sbatch --parsable --array={spec} {arr})\n\
             echo \"array job ${{array%%;*}}\"\n\
             echo \"aggregate job $(sbatch --parsable --dependency=afterany:\"${{array%%;*}}\" {agg})\"\n"
        )
    }

    /// Calls sbatch for the array (if any index is left) and the aggregation job.
    fn submit(&self, indices: &[usize]) -> Result<Submission> {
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

/// The indices to submit: all jobs, or with `--resume` those not done.
fn select_indices(plan: &Plan, jobs: usize, not_done: Vec<usize>) -> Result<Vec<usize>> {
    // Only a submission can make a job run twice; printing commands needs no squeue (and
    // works where Slurm is not installed).
    if plan.submit {
        let live = live_jobs(plan)?;
        ensure!(
            live.is_empty(),
            "jobs {live:?} of an earlier submission for {} are still queued or running; \
             wait for them or scancel them, then resume",
            plan.dir.display()
        );
    }
    if plan.resume {
        return Ok(not_done);
    }
    // A plain submission over finished work would silently redo or race it.
    ensure!(
        not_done.len() == jobs,
        "{} already has {} of {jobs} jobs done; use --resume to submit the rest",
        plan.dir.display(),
        jobs - not_done.len()
    );
    Ok((0..jobs).collect())
}

/// One `--submit`: what was submitted, as recorded in `submissions.jsonl`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
struct Submission {
    array_job: Option<u64>,
    /// The `--array` value, `%K` included.
    array: String,
    aggregate_job: u64,
    indices: Vec<usize>,
}

impl Submission {
    fn describe(&self) -> String {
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
fn live_jobs(plan: &Plan) -> Result<Vec<u64>> {
    // %F: the array's job id for array tasks, the job id otherwise; %o: the script.
    let out = run_tool(Command::new("squeue").args(["-h", "-o", "%F|%o"]))?;
    let scripts = [plan.array_script_path(), plan.aggregate_script_path()];
    Ok(ours_in_queue(&out, &scripts))
}

/// The job ids of `squeue -o "%F|%o"` lines running one of `scripts`, each once.
fn ours_in_queue(squeue: &str, scripts: &[PathBuf]) -> Vec<u64> {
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
fn parse_parsable(out: &str) -> Result<u64> {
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

/// Slurm's array syntax for sorted indices: runs collapse to ranges, `%K` caps parallelism.
fn array_spec(indices: &[usize], max_parallel: Option<u32>) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            indices[i].to_string()
        } else {
            format!("{}-{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    let mut spec = parts.join(",");
    if let Some(k) = max_parallel {
        let _ = write!(spec, "%{k}");
    }
    spec
}

/// `HH:MM:SS` or `D-HH:MM:SS`, minutes and seconds below 60.
fn valid_time(t: &str) -> bool {
    let (days, hms) = match t.split_once('-') {
        Some((d, rest)) => (Some(d), rest),
        None => (None, t),
    };
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    if days.is_some_and(|d| !digits(d)) {
        return false;
    }
    let f: Vec<&str> = hms.split(':').collect();
    f.len() == 3
        && f.iter().all(|x| digits(x))
        && f[1].len() == 2
        && f[2].len() == 2
        && f[1] < "60"
        && f[2] < "60"
}

fn plain_word(s: &str) -> bool {
    !s.is_empty()
        && s.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_.,".contains(&b))
}

fn slurm_safe_path(p: &Path) -> bool {
    p.to_str().is_some_and(|s| {
        !s.chars()
            .any(|c| c.is_whitespace() || "%'\"\\$`".contains(c))
    })
}

/// `sweep-<last component of DIR>`, restricted to characters every Slurm accepts.
fn job_name(dir: &Path) -> String {
    let base = dir.file_name().and_then(|n| n.to_str()).unwrap_or("run");
    let clean: String = base
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("sweep-{clean}")
}

/// Single-quotes a word for bash unless it is plainly safe.
fn shell_quote(w: &str) -> String {
    let safe = !w.is_empty()
        && w.bytes()
            .all(|b| b.is_ascii_alphanumeric() || b"-_./=:,+@%".contains(&b));
    if safe {
        w.to_owned()
    } else {
        format!("'{}'", w.replace('\'', r"'\''"))
    }
}

fn write_executable(path: &Path, text: &str) -> Result<()> {
    use std::os::unix::fs::PermissionsExt as _;
    std::fs::write(path, text).with_context(|| format!("writing {}", path.display()))?;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755))?;
    Ok(())
}

/// The sweep crate's job model, as far as Slurm needs it: writing `DIR/sweep.json`, and
/// which jobs are not done. Everything here is the local runner's own code.
mod glue {
    use std::path::Path;

    use anyhow::Result;

    use crate::define::Expanded;
    use crate::results::status::{self, JobState};
    use crate::results::sweep_dir::{self, Prepared, SweepDir};

    /// Writes `DIR/sweep.json` (refusing another definition, as `sweep prepare`) and
    /// returns the expanded sweep.
    pub fn prepare(sweep: &Path, dir: &Path, extend: bool) -> Result<Expanded> {
        let e = crate::define::read_definition(sweep)?;
        let how = match sweep_dir::prepare(&SweepDir::new(dir), &e, extend)? {
            Prepared::Created => "new".to_string(),
            Prepared::Unchanged => "same definition as before".to_string(),
            Prepared::Extended(n) => format!("extended by {n} jobs"),
        };
        crate::output::line(&format!(
            "sweep {}: {} jobs in {} ({how}; fingerprint {:.12})",
            e.def.name,
            e.jobs.len(),
            dir.display(),
            e.fingerprint
        ));
        Ok(e)
    }

    /// Indices of the jobs that `sweep status` does not count as done, in order, and
    /// their states in words (`1 interrupted, 2 pending`).
    pub fn not_done(dir: &Path, e: &Expanded) -> (Vec<usize>, String) {
        let todo: Vec<_> = status::scan(&SweepDir::new(dir), &e.jobs)
            .into_iter()
            .filter(|s| s.state != JobState::Done)
            .collect();
        let words: Vec<String> = status::counts(&todo)
            .into_iter()
            .filter(|&(k, n)| n > 0 && k != "total")
            .map(|(k, n)| format!("{n} {k}"))
            .collect();
        (todo.iter().map(|s| s.index).collect(), words.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_spec_collapses_runs_and_appends_the_cap() {
        assert_eq!(array_spec(&[0, 1, 2, 3], Some(2)), "0-3%2");
        assert_eq!(array_spec(&[3, 7, 8, 9, 12], None), "3,7-9,12");
        assert_eq!(array_spec(&[5], Some(1)), "5%1");
    }

    #[test]
    fn time_accepts_slurm_hms_and_days_only() {
        for ok in ["00:10:00", "1:00:00", "2-12:00:00", "100:59:59"] {
            assert!(valid_time(ok), "{ok}");
        }
        for bad in ["10", "10:00", "00:60:00", "1-2", "a:00:00", "00:1:00", ""] {
            assert!(!valid_time(bad), "{bad}");
        }
    }

    #[test]
    fn parsable_output_may_carry_a_cluster_name() {
        assert_eq!(parse_parsable("42\n").unwrap(), 42);
        assert_eq!(parse_parsable("42;big\n").unwrap(), 42);
        assert!(parse_parsable("Submitted batch job 42").is_err());
    }

    #[test]
    fn shell_quote_leaves_plain_words_and_quotes_the_rest() {
        assert_eq!(shell_quote("/a/b-c.h5"), "/a/b-c.h5");
        assert_eq!(shell_quote("it's"), r"'it'\''s'");
        assert_eq!(shell_quote(""), "''");
    }

    fn plan() -> Plan {
        Plan {
            dir: "/scratch/u/run1".into(),
            sweep_bin: "/opt/bin/sweep".into(),
            job_name: "sweep-run1".into(),
            partition: Some("short".into()),
            time: Some("01:00:00".into()),
            cpus_per_task: 1,
            max_parallel: Some(4),
            checkpoint_seconds: Some(30.0),
            sbatch_options: vec!["--account=phys".into()],
            resume: false,
            submit: false,
        }
    }

    #[test]
    fn array_script_runs_the_task_index_by_absolute_paths() {
        let s = plan().array_script();
        assert!(s.starts_with("#!/bin/bash\n"));
        assert!(s.contains("#SBATCH --output=/scratch/u/run1/slurm/logs/array-%A_%a.out\n"));
        assert!(s.contains("#SBATCH --partition=short\n"));
        assert!(s.contains("#SBATCH --time=01:00:00\n"));
        assert!(s.contains("#SBATCH --cpus-per-task=1\n"));
        assert!(s.contains("#SBATCH --account=phys\n"));
        assert!(s.contains(
            "exec /opt/bin/sweep run-job /scratch/u/run1 --checkpoint-seconds 30 --index \"$SLURM_ARRAY_TASK_ID\"\n"
        ));
        assert!(
            !s.contains("#SBATCH --array"),
            "indices belong on the command line"
        );
    }

    #[test]
    fn aggregate_script_aggregates_without_task_limits() {
        let s = plan().aggregate_script();
        assert!(s.contains("#SBATCH --job-name=sweep-run1-aggregate\n"));
        assert!(s.contains("exec /opt/bin/sweep aggregate /scratch/u/run1\n"));
        assert!(!s.contains("--time"));
    }

    #[test]
    fn submit_commands_chain_the_aggregation_with_afterany() {
        let s = plan().submit_commands(&[3, 7, 8]);
        assert_eq!(
            s,
            "array=$(sbatch --parsable --array=3,7-8%4 /scratch/u/run1/slurm/array.sh)\n\
             echo \"array job ${array%%;*}\"\n\
             echo \"aggregate job $(sbatch --parsable --dependency=afterany:\"${array%%;*}\" /scratch/u/run1/slurm/aggregate.sh)\"\n"
        );
        assert_eq!(
            plan().submit_commands(&[]),
            "echo \"aggregate job $(sbatch --parsable /scratch/u/run1/slurm/aggregate.sh)\"\n"
        );
    }

    #[test]
    fn queued_jobs_are_ours_by_their_script_path() {
        let p = plan();
        let scripts = [p.array_script_path(), p.aggregate_script_path()];
        let squeue = "12|/scratch/u/run1/slurm/array.sh\n12|/scratch/u/run1/slurm/array.sh\n\
                      13|/scratch/u/run1/slurm/aggregate.sh\n14|/scratch/u/run10/slurm/array.sh\n\
                      15|(null)\n";
        assert_eq!(ours_in_queue(squeue, &scripts), [12, 13]);
        assert!(ours_in_queue("", &scripts).is_empty());
    }

    #[test]
    fn paths_slurm_cannot_hold_are_refused() {
        assert!(slurm_safe_path(Path::new("/a/b_c-1.d")));
        assert!(!slurm_safe_path(Path::new("/a/b c")));
        assert!(!slurm_safe_path(Path::new("/a/100%")));
        assert_eq!(job_name(Path::new("/x/my run.1")), "sweep-my_run_1");
    }

    #[derive(clap::Parser)]
    struct Wrap {
        #[command(flatten)]
        args: SlurmArgs,
    }

    fn never_created() -> PathBuf {
        std::env::temp_dir().join(format!("sweep-slurm-never-{}", std::process::id()))
    }

    fn parse(extra: &[&str]) -> SlurmArgs {
        use clap::Parser as _;
        let out = never_created().display().to_string();
        let base = ["sweep-slurm", "def.json", "--out", out.as_str()];
        Wrap::try_parse_from(base.iter().chain(extra))
            .expect("clap accepts the syntax")
            .args
    }

    #[test]
    fn bad_options_are_refused_before_anything_is_written() {
        for (extra, needle) in [
            (&["--time", "90"][..], "--time"),
            (&["--max-parallel", "0"], "--max-parallel"),
            (&["--cpus-per-task", "0"], "--cpus-per-task"),
            (&["--checkpoint-seconds", "-1"], "--checkpoint-seconds"),
            (&["--partition", "a b"], "--partition"),
            (&["--sbatch-option", "--mem 2G"], "--sbatch-option"),
            (&["--sbatch-option=--array=0-3"], "--sbatch-option"),
        ] {
            let msg = Plan::from_args(&parse(extra)).unwrap_err().to_string();
            assert!(msg.contains(needle), "{extra:?}: {msg}");
        }
        assert!(!never_created().exists());
    }
}
