//! The sweep crate's job model, as far as Slurm needs it: writing `DIR/sweep.json`, and
//! which jobs are not done. Everything here is the local runner's own code.

use std::path::Path;

use anyhow::Result;

use crate::define::Expanded;
use crate::results::status::{self, JobState};
use crate::results::sweep_dir::{self, Prepared, SweepDir};

/// Writes `DIR/sweep.json` (refusing another definition, as `sweep prepare`) and
/// returns the expanded sweep.
pub(super) fn prepare(sweep: &Path, dir: &Path, extend: bool) -> Result<Expanded> {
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
pub(super) fn not_done(dir: &Path, e: &Expanded) -> (Vec<usize>, String) {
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
