//! Naming the points of a benchmark (`PROFILE:U`) and picking some with `--only`.
//!
//! Owns the one spelling of a point on the command line, shared by `sweep bench sleep` and
//! its speed table, so neither imports the other. It measures nothing.

use anyhow::Result;
use sediment_core::Profile;

/// `--only`'s name of a point: `PROFILE:U`.
pub(super) fn point_name(profile: Profile, u: f64) -> String {
    format!("{}:{u}", profile.name())
}

/// Indices into `names` that `--only` names (all of them without it); an entry that names
/// none is an error listing the names.
pub(super) fn choose(only: &[String], names: &[String]) -> Result<Vec<usize>> {
    if only.is_empty() {
        return Ok((0..names.len()).collect());
    }
    let mut known: Vec<&str> = Vec::new();
    for n in names {
        if !known.contains(&n.as_str()) {
            known.push(n);
        }
    }
    for o in only {
        anyhow::ensure!(
            names.contains(o),
            "--only {o}: not one of the points ({})",
            known.join(", ")
        );
    }
    Ok((0..names.len())
        .filter(|&k| only.contains(&names[k]))
        .collect())
}
