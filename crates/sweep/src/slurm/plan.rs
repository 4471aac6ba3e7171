//! The validated settings of one `sweep slurm` call ([`Plan`]): options checked before
//! anything is written, paths made absolute, and where the scripts go. Writes nothing
//! (`scripts.rs` does) and calls no Slurm tool (`client.rs` does).

use super::SlurmArgs;
use anyhow::{ensure, Context, Result};
use std::path::{Path, PathBuf};

/// Validated settings of one `sweep slurm` call, with absolute paths.
#[derive(Debug, Clone)]
pub(super) struct Plan {
    pub(super) dir: PathBuf,
    pub(super) sweep_bin: PathBuf,
    pub(super) job_name: String,
    pub(super) partition: Option<String>,
    pub(super) time: Option<String>,
    pub(super) cpus_per_task: u32,
    pub(super) max_parallel: Option<u32>,
    pub(super) checkpoint_seconds: Option<f64>,
    pub(super) sbatch_options: Vec<String>,
    pub(super) resume: bool,
    pub(super) submit: bool,
}

impl Plan {
    pub(super) fn from_args(args: &SlurmArgs) -> Result<Self> {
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

    pub(super) fn slurm_dir(&self) -> PathBuf {
        self.dir.join("slurm")
    }

    pub(super) fn array_script_path(&self) -> PathBuf {
        self.slurm_dir().join("array.sh")
    }

    pub(super) fn aggregate_script_path(&self) -> PathBuf {
        self.slurm_dir().join("aggregate.sh")
    }
}

/// `HH:MM:SS` or `D-HH:MM:SS`, minutes and seconds below 60.
pub(super) fn valid_time(t: &str) -> bool {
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

pub(super) fn slurm_safe_path(p: &Path) -> bool {
    p.to_str().is_some_and(|s| {
        !s.chars()
            .any(|c| c.is_whitespace() || "%'\"\\$`".contains(c))
    })
}

/// `sweep-<last component of DIR>`, restricted to characters every Slurm accepts.
pub(super) fn job_name(dir: &Path) -> String {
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
