//! One run per results directory: an advisory lock (`flock` through the `fs4` crate) on
//! `DIR/sweep.lock`, and the list of the jobs a live run is running (`DIR/running.json`).
//!
//! `sweep run` takes the lock exclusively, as does every other command while it writes
//! into the directory ([`writer`]); `sweep run-job` (one Slurm array task, many at
//! once in one directory) takes it shared, so array tasks coexist but a `sweep run` and
//! an array never run in one directory together. The kernel releases the lock when the
//! holding process ends, however it ends (SIGKILL included), so a lock never outlives its
//! run and there is nothing to clean up. The file's content (the last holder's pid) is
//! only for the error message; the file itself is never removed, since removing a locked
//! file would let a second process lock a new file of the same name.
//!
//! `DIR/running.json` (`{"pid": N, "jobs": [ids]}`, written atomically by the exclusive
//! holder as jobs start and end) means something only while the lock is held: `sweep
//! status` reads it then, and ignores it otherwise (a killed run leaves it behind).

use crate::atomic;
use crate::results::sweep_dir::SweepDir;
use fs4::FileExt;
use std::collections::BTreeSet;
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::PathBuf;
use std::sync::Mutex;
use std::time::Duration;
use thiserror::Error;

/// How a process holds the directory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LockMode {
    /// `sweep run`: alone in the directory.
    Exclusive,
    /// `sweep run-job`: beside other `run-job`s, never beside a `sweep run`.
    Shared,
}

/// The directory could not be locked.
#[derive(Debug, Error)]
pub enum LockError {
    /// Another process holds the lock.
    #[error("{} is in use by another sweep process{} (lock {}); wait for it to end or stop it", dir.display(), pid.map(|p| format!(" (pid {p})")).unwrap_or_default(), lock.display())]
    Held {
        /// The results directory.
        dir: PathBuf,
        /// The lock file.
        lock: PathBuf,
        /// The pid the lock file names, if readable.
        pid: Option<u32>,
    },
    /// The lock file could not be opened or locked.
    #[error("{}: cannot lock: {error}", path.display())]
    Io {
        /// The lock file.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
}

/// A held lock; released when dropped (or when the process ends).
#[derive(Debug)]
pub struct DirLock {
    file: File,
    mode: LockMode,
    running_path: PathBuf,
    running: Mutex<BTreeSet<String>>,
}

/// The status probe briefly takes a shared lock; a `sweep run` starting in that instant
/// retries for up to this long before it reports the directory as in use.
const RETRY: Duration = Duration::from_millis(200);

/// The lock a command that writes into an existing results directory holds while it
/// writes (`prepare`, `aggregate`, `plot`, `report`, `upgrade`, `slurm`): exclusive, so
/// none of them writes under a live `sweep run` or another writer. A directory that does
/// not exist yet holds nothing to protect (`None`); reporting it is the command's own job.
pub fn writer(dir: &SweepDir) -> Result<Option<DirLock>, LockError> {
    if !dir.root.is_dir() {
        return Ok(None);
    }
    lock(dir, LockMode::Exclusive).map(Some)
}

/// Takes the lock of `dir` (which must exist) or fails at once naming the holder.
pub fn lock(dir: &SweepDir, mode: LockMode) -> Result<DirLock, LockError> {
    let path = dir.lock_file();
    let io = |error| LockError::Io {
        path: path.clone(),
        error,
    };
    let mut file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(&path)
        .map_err(io)?;
    let start = std::time::Instant::now();
    loop {
        let tried = match mode {
            LockMode::Exclusive => FileExt::try_lock(&file),
            LockMode::Shared => FileExt::try_lock_shared(&file),
        };
        match tried {
            Ok(()) => break,
            Err(fs4::TryLockError::WouldBlock) if start.elapsed() < RETRY => {
                std::thread::sleep(Duration::from_millis(20));
            }
            Err(fs4::TryLockError::WouldBlock) => {
                return Err(LockError::Held {
                    dir: dir.root.clone(),
                    lock: path.clone(),
                    pid: read_pid(&mut file),
                })
            }
            Err(fs4::TryLockError::Error(e)) => return Err(io(e)),
        }
    }
    // Record this holder for the message a second run prints.
    let pid = format!("{}\n", std::process::id());
    file.set_len(0)
        .and_then(|()| file.seek(SeekFrom::Start(0)))
        .and_then(|_| file.write_all(pid.as_bytes()))
        .map_err(io)?;
    Ok(DirLock {
        file,
        mode,
        running_path: dir.running_file(),
        running: Mutex::new(BTreeSet::new()),
    })
}

fn read_pid(file: &mut File) -> Option<u32> {
    let mut text = String::new();
    file.seek(SeekFrom::Start(0)).ok()?;
    file.read_to_string(&mut text).ok()?;
    text.trim().parse().ok()
}

#[derive(serde::Serialize, serde::Deserialize)]
struct Running {
    pid: u32,
    jobs: Vec<String>,
}

impl DirLock {
    /// Marks a job as running now (an exclusive holder records it for `sweep status`).
    pub fn job_started(&self, id: &str) {
        self.update(|s| {
            s.insert(id.to_string());
        });
    }

    /// Marks a job as no longer running.
    pub fn job_ended(&self, id: &str) {
        self.update(|s| {
            s.remove(id);
        });
    }

    fn update(&self, change: impl FnOnce(&mut BTreeSet<String>)) {
        if self.mode != LockMode::Exclusive {
            return;
        }
        let mut set = self.running.lock().unwrap_or_else(|p| p.into_inner());
        change(&mut set);
        let doc = Running {
            pid: std::process::id(),
            jobs: set.iter().cloned().collect(),
        };
        // Only informative: a failed write must not fail the run.
        let _ = atomic::write_bytes(
            &self.running_path,
            serde_json::to_string(&doc).expect("serialises").as_bytes(),
        );
    }
}

impl Drop for DirLock {
    fn drop(&mut self) {
        if self.mode == LockMode::Exclusive {
            let _ = std::fs::remove_file(&self.running_path);
        }
        let _ = FileExt::unlock(&self.file);
    }
}

/// The jobs a live `sweep run` holds in `dir`, if one holds it; `None` when no exclusive
/// holder is alive (whatever `running.json` says).
pub fn live_running(dir: &SweepDir) -> Option<BTreeSet<String>> {
    let file = File::open(dir.lock_file()).ok()?;
    match FileExt::try_lock_shared(&file) {
        Ok(()) => {
            let _ = FileExt::unlock(&file);
            None
        }
        Err(fs4::TryLockError::WouldBlock) => {
            let text = std::fs::read_to_string(dir.running_file()).unwrap_or_default();
            let r: Option<Running> = serde_json::from_str(&text).ok();
            Some(r.map(|r| r.jobs.into_iter().collect()).unwrap_or_default())
        }
        Err(fs4::TryLockError::Error(_)) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(name: &str) -> SweepDir {
        let d = std::env::temp_dir().join(format!("sweep-lock-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        SweepDir::new(d)
    }

    #[test]
    fn exclusive_excludes_everyone_and_shared_excludes_exclusive() {
        let d = dir("modes");
        let a = lock(&d, LockMode::Exclusive).unwrap();
        let e = lock(&d, LockMode::Exclusive).unwrap_err().to_string();
        assert!(e.contains(&format!("pid {}", std::process::id())), "{e}");
        assert!(lock(&d, LockMode::Shared).is_err());
        drop(a);
        let s1 = lock(&d, LockMode::Shared).unwrap();
        let _s2 = lock(&d, LockMode::Shared).unwrap();
        assert!(lock(&d, LockMode::Exclusive).is_err());
        drop(s1);
    }

    #[test]
    fn status_sees_the_running_jobs_only_while_the_lock_is_held() {
        let d = dir("running");
        assert_eq!(live_running(&d), None);
        let a = lock(&d, LockMode::Exclusive).unwrap();
        assert_eq!(live_running(&d), Some(BTreeSet::new()));
        a.job_started("j1");
        a.job_started("j2");
        a.job_ended("j1");
        assert_eq!(live_running(&d), Some(["j2".to_string()].into()));
        drop(a);
        assert_eq!(live_running(&d), None);
        assert!(!d.running_file().exists());
    }
}
