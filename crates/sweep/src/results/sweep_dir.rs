//! The results directory: where each file lives, writing `DIR/sweep.json` (prepare, with
//! the changed-definition check) and loading it back into the job list.
//!
//! Owns the paths and the `sweep.json` format. It does not run jobs or read job files
//! (that is [`crate::results::status`] and [`crate::store`]).
//!
//! `DIR/sweep.json` = `{"format", "name", "fingerprint", "definition", "jobs": [...]}`;
//! the jobs list is informative (for h5py / jq users and the Slurm glue): loading re-expands
//! the definition and refuses a file whose jobs no longer match it.

use crate::atomic;
use crate::define::{self, DefError, Expanded, SweepDef, SweepJob};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// Format tag of `sweep.json`.
pub const FORMAT: &str = "sediment-sweep/1";

/// Paths inside a results directory.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepDir {
    /// The directory.
    pub root: PathBuf,
}

impl SweepDir {
    /// A results directory at `root` (nothing is created).
    pub fn new(root: impl Into<PathBuf>) -> Self {
        SweepDir { root: root.into() }
    }
    /// `DIR/sweep.json`.
    pub fn sweep_json(&self) -> PathBuf {
        self.root.join("sweep.json")
    }
    /// `DIR/jobs`.
    pub fn jobs_dir(&self) -> PathBuf {
        self.root.join("jobs")
    }
    /// `DIR/jobs/<id>.h5`.
    pub fn job_h5(&self, id: &str) -> PathBuf {
        self.jobs_dir().join(format!("{id}.h5"))
    }
    /// `DIR/jobs/<id>.ckpt.json`.
    pub fn job_ckpt(&self, id: &str) -> PathBuf {
        self.jobs_dir().join(format!("{id}.ckpt.json"))
    }
    /// `DIR/jobs/<id>.failed.json`.
    pub fn job_failed(&self, id: &str) -> PathBuf {
        self.jobs_dir().join(format!("{id}.failed.json"))
    }
    /// `DIR/summary.h5`.
    pub fn summary(&self) -> PathBuf {
        self.root.join("summary.h5")
    }
    /// `DIR/movies.h5`: the clips the report shows ([`crate::store::movies`]).
    pub fn movies(&self) -> PathBuf {
        self.root.join("movies.h5")
    }
    /// `DIR/plots`.
    pub fn plots(&self) -> PathBuf {
        self.root.join("plots")
    }
    /// `DIR/report.html`.
    pub fn report(&self) -> PathBuf {
        self.root.join("report.html")
    }
    /// `DIR/sweep.lock`: locked by a live run (see [`crate::results::lock`]).
    pub fn lock_file(&self) -> PathBuf {
        self.root.join("sweep.lock")
    }
    /// `DIR/running.json`: the jobs a live `sweep run` is running.
    pub fn running_file(&self) -> PathBuf {
        self.root.join("running.json")
    }
}

/// Why a results directory could not be prepared or loaded.
#[derive(Debug, Error)]
pub enum SweepDirError {
    /// File system trouble.
    // The message shows the error, so it is not also a `source` (that would print it twice).
    #[error("{path}: {error}")]
    Io {
        /// Path involved.
        path: PathBuf,
        /// The error.
        error: std::io::Error,
    },
    /// `sweep.json` is not what this program writes.
    #[error("{path}: not a sweep directory file: {reason}")]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The stored definition no longer expands as it did.
    #[error("{path}: {0}", path = .1.display())]
    Definition(DefError, PathBuf),
    /// The definition differs from the one the directory was made for.
    #[error("{dir} holds a different sweep definition (fingerprint {old:.12} there, {new:.12} now; {added} new and {lost} missing or changed jobs); use another --out directory{hint}", dir = .dir.display())]
    Changed {
        /// The directory.
        dir: PathBuf,
        /// Stored fingerprint.
        old: String,
        /// New fingerprint.
        new: String,
        /// Jobs only in the new definition.
        added: usize,
        /// Jobs of the old definition absent or changed in the new one.
        lost: usize,
        /// Advice about `--extend`.
        hint: String,
    },
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> SweepDirError + '_ {
    move |error| SweepDirError::Io {
        path: path.to_path_buf(),
        error,
    }
}

#[derive(Serialize, Deserialize)]
struct StoredSweep {
    format: String,
    name: String,
    fingerprint: String,
    definition: SweepDef,
    jobs: Vec<StoredJob>,
}

/// A job as listed in `sweep.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StoredJob {
    /// Position in the expansion.
    pub index: usize,
    /// Stable id.
    pub id: String,
    /// Profile name.
    pub profile: String,
    /// Shear velocity.
    pub u_star: f64,
    /// Replica index.
    pub seed_index: u32,
    /// Engine seed.
    pub engine_seed: u64,
    /// Hash of the full scenario.
    pub params_hash: String,
    /// `vary` values.
    pub vary: BTreeMap<String, Value>,
    /// The full scenario.
    pub scenario: Value,
}

impl From<&SweepJob> for StoredJob {
    fn from(j: &SweepJob) -> Self {
        StoredJob {
            index: j.index,
            id: j.id.clone(),
            profile: j.profile.name().to_string(),
            u_star: j.u_star,
            seed_index: j.seed_index,
            engine_seed: j.engine_seed,
            params_hash: j.params_hash.clone(),
            vary: j.vary.clone(),
            scenario: serde_json::to_value(&j.scenario).expect("scenario serialises"),
        }
    }
}

/// What `prepare` did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Prepared {
    /// A new directory (or one without `sweep.json`).
    Created,
    /// Same definition as before: a resume.
    Unchanged,
    /// `--extend`: this many jobs were added.
    Extended(usize),
}

/// Writes `DIR/sweep.json` for `expanded` without running anything. A directory that
/// already holds another definition is refused, unless `extend` is set and every job of
/// the old definition is in the new one unchanged (same id and parameter hash).
pub fn prepare(
    dir: &SweepDir,
    expanded: &Expanded,
    extend: bool,
) -> Result<Prepared, SweepDirError> {
    let outcome = match read_stored(dir)? {
        None => Prepared::Created,
        Some(old) => {
            let outcome = compare(dir, &old, expanded, extend)?;
            if outcome == Prepared::Unchanged && old.fingerprint != expanded.fingerprint {
                // The same sweep spelled otherwise (5.0 for 5): the directory keeps the
                // definition and fingerprint it was made with.
                return Ok(outcome);
            }
            outcome
        }
    };
    std::fs::create_dir_all(dir.jobs_dir()).map_err(io_err(&dir.root))?;
    write_stored(dir, expanded)?;
    Ok(outcome)
}

fn compare(
    dir: &SweepDir,
    old: &StoredSweep,
    new: &Expanded,
    extend: bool,
) -> Result<Prepared, SweepDirError> {
    let key = |id: &str, h: &str| format!("{id}:{h}");
    let old_keys: BTreeSet<String> = old
        .jobs
        .iter()
        .map(|j| key(&j.id, &j.params_hash))
        .collect();
    let new_keys: BTreeSet<String> = new
        .jobs
        .iter()
        .map(|j| key(&j.id, &j.params_hash))
        .collect();
    let added = new_keys.difference(&old_keys).count();
    let lost = old_keys.difference(&new_keys).count();
    let same = old.fingerprint == new.fingerprint
        || crate::define::identity::same_by_value(&old.definition, &new.def);
    if same && added == 0 && lost == 0 {
        return Ok(Prepared::Unchanged);
    }
    if extend && lost == 0 {
        return Ok(Prepared::Extended(added));
    }
    let hint = if lost > 0 {
        ", or restore the old definition (--extend only adds points; it cannot change or drop them)"
            .to_string()
    } else {
        ", or pass --extend to run the new points only".to_string()
    };
    Err(SweepDirError::Changed {
        dir: dir.root.clone(),
        old: old.fingerprint.clone(),
        new: new.fingerprint.clone(),
        added,
        lost,
        hint,
    })
}

fn write_stored(dir: &SweepDir, e: &Expanded) -> Result<(), SweepDirError> {
    let stored = StoredSweep {
        format: FORMAT.to_string(),
        name: e.def.name.clone(),
        fingerprint: e.fingerprint.clone(),
        definition: e.def.clone(),
        jobs: e.jobs.iter().map(StoredJob::from).collect(),
    };
    let mut text = serde_json::to_string_pretty(&stored).expect("sweep.json serialises");
    text.push('\n');
    let path = dir.sweep_json();
    atomic::write_bytes(&path, text.as_bytes()).map_err(io_err(&path))
}

fn read_stored(dir: &SweepDir) -> Result<Option<StoredSweep>, SweepDirError> {
    let path = dir.sweep_json();
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(io_err(&path)(e)),
    };
    let stored: StoredSweep = serde_json::from_str(&text).map_err(|e| SweepDirError::Corrupt {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    if stored.format != FORMAT {
        return Err(SweepDirError::Corrupt {
            path,
            reason: format!("format {:?}, expected {FORMAT:?}", stored.format),
        });
    }
    Ok(Some(stored))
}

/// Loads `DIR/sweep.json` into the expanded job list (what `sweep run-job`, `status`,
/// `aggregate`, `plot` and the Slurm glue use). Fails if the directory has no sweep, or
/// if its stored definition no longer expands to the stored jobs (edited by hand, or an
/// engine whose defaults changed: the old results would be stale).
pub fn load(dir: &SweepDir) -> Result<Expanded, SweepDirError> {
    let path = dir.sweep_json();
    let stored = read_stored(dir)?.ok_or_else(|| SweepDirError::Corrupt {
        path: path.clone(),
        reason: "missing: not a sweep results directory (run `sweep run` or `sweep prepare` first)"
            .into(),
    })?;
    let expanded = define::expand(stored.definition.clone())
        .map_err(|e| SweepDirError::Definition(e, path.clone()))?;
    let same = expanded.fingerprint == stored.fingerprint
        && expanded.jobs.len() == stored.jobs.len()
        && expanded
            .jobs
            .iter()
            .zip(&stored.jobs)
            .all(|(a, b)| a.id == b.id && a.params_hash == b.params_hash);
    if !same {
        return Err(SweepDirError::Corrupt {
            path,
            reason: "its jobs no longer match its definition (edited by hand, or written by an engine with other defaults); start a new directory".into(),
        });
    }
    Ok(expanded)
}

/// Brings `DIR/sweep.json` to today's fingerprint rule where only the rule changed: its
/// stored definition, unedited, expands to exactly its stored jobs (ids and parameter
/// hashes) but to another fingerprint (a canonical form fixed since, such as a moved
/// default spelled `1` against `1.0`), and the stored fingerprint is `expected` (that of
/// the results that describe it). Rewrites the file with the new fingerprint and returns
/// it; `None` where nothing differs or the stored fingerprint is not `expected`. Any other
/// mismatch is [`load`]'s error: the jobs themselves are stale.
pub fn refingerprint(dir: &SweepDir, expected: &str) -> Result<Option<String>, SweepDirError> {
    let Some(stored) = read_stored(dir)? else {
        return load(dir).map(|_| None);
    };
    let path = dir.sweep_json();
    let expanded = define::expand(stored.definition.clone())
        .map_err(|e| SweepDirError::Definition(e, path.clone()))?;
    let same_jobs = expanded.jobs.len() == stored.jobs.len()
        && expanded
            .jobs
            .iter()
            .zip(&stored.jobs)
            .all(|(a, b)| a.id == b.id && a.params_hash == b.params_hash);
    if !same_jobs || expanded.fingerprint == stored.fingerprint || stored.fingerprint != expected {
        return load(dir).map(|_| None);
    }
    write_stored(dir, &expanded)?;
    Ok(Some(expanded.fingerprint))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEF: &str = r#"{"name": "t", "seed": 7, "seeds": 2,
        "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}}},
        "profiles": {"log": {"u_star": [2, 4]}}}"#;

    fn scratch(name: &str) -> SweepDir {
        let d = std::env::temp_dir().join(format!("sweep-layout-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        SweepDir::new(d)
    }

    #[test]
    fn prepare_then_load_round_trips() {
        let dir = scratch("roundtrip");
        let e = define::parse(DEF).unwrap();
        assert_eq!(prepare(&dir, &e, false).unwrap(), Prepared::Created);
        assert_eq!(load(&dir).unwrap(), e);
        assert_eq!(prepare(&dir, &e, false).unwrap(), Prepared::Unchanged);
    }

    #[test]
    fn changed_definition_is_refused_unless_it_only_extends() {
        let dir = scratch("changed");
        prepare(&dir, &define::parse(DEF).unwrap(), false).unwrap();
        let more = define::parse(&DEF.replace("[2, 4]", "[2, 4, 8]")).unwrap();
        let msg = prepare(&dir, &more, false).unwrap_err().to_string();
        assert!(msg.contains("--extend") && msg.contains("2 new"), "{msg}");
        assert_eq!(prepare(&dir, &more, true).unwrap(), Prepared::Extended(2));
        let fewer = define::parse(&DEF.replace("[2, 4]", "[2]")).unwrap();
        let msg = prepare(&dir, &fewer, true).unwrap_err().to_string();
        assert!(msg.contains("cannot change or drop"), "{msg}");
        let reseeded = define::parse(&DEF.replace(r#""seed": 7"#, r#""seed": 8"#)).unwrap();
        assert!(prepare(&dir, &reseeded, true).is_err());
    }

    /// `sweep.json` as an older fingerprint rule wrote it: the same definition and jobs,
    /// another fingerprint.
    fn with_old_fingerprint(dir: &SweepDir, old: &str) -> String {
        let path = dir.sweep_json();
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let new = v["fingerprint"].as_str().unwrap().to_string();
        v["fingerprint"] = serde_json::Value::String(old.into());
        std::fs::write(&path, serde_json::to_string_pretty(&v).unwrap()).unwrap();
        new
    }

    #[test]
    fn a_fingerprint_rule_change_alone_is_brought_up_to_date_and_nothing_else() {
        let dir = scratch("refingerprint");
        prepare(&dir, &define::parse(DEF).unwrap(), false).unwrap();
        let new = with_old_fingerprint(&dir, "old-rule");
        assert!(load(&dir).is_err(), "a stale fingerprint does not load");
        // Results that describe another stored fingerprint: left as they are.
        assert_eq!(
            refingerprint(&dir, "something-else").map_err(|_| ()),
            Err(())
        );
        assert!(load(&dir).is_err());
        // Results of exactly that file: the file takes today's fingerprint, jobs unchanged.
        assert_eq!(refingerprint(&dir, "old-rule").unwrap(), Some(new.clone()));
        let e = load(&dir).unwrap();
        assert_eq!(e.fingerprint, new);
        assert_eq!(
            refingerprint(&dir, &new).unwrap(),
            None,
            "nothing left to do"
        );
        // Jobs that no longer match (another seed) are stale, not a rule change.
        let dir = scratch("refingerprint-stale");
        let reseeded = define::parse(&DEF.replace(r#""seed": 7"#, r#""seed": 8"#)).unwrap();
        prepare(&dir, &reseeded, false).unwrap();
        let path = dir.sweep_json();
        let text = std::fs::read_to_string(&path).unwrap();
        std::fs::write(&path, text.replace(r#""seed": 8"#, r#""seed": 7"#)).unwrap();
        assert!(refingerprint(&dir, "anything").is_err());
    }
}
