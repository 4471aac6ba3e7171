//! What an expansion gives: each job ([`SweepJob`]: its parameters, identity and place
//! in a continuation chain), the definition with its jobs ([`Expanded`]: chains, fit
//! ranges), and the ensemble labels jobs are grouped by ([`ensemble_label`] and its
//! parts). Does not expand anything ([`super::expand`] does).

use crate::define::continuation::Branch;
use crate::define::fit_ranges::{fit_range_of, fits_law};
use crate::define::format::{FitRange, SweepDef, DEFAULT_CHECKPOINT_SECONDS};
use crate::define::identity::scenario_canonical;
use crate::laws::Law;
use sediment_core::{Profile, Scenario};
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};

/// One job of an expanded sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepJob {
    /// Position in the expansion (the `--index` of `sweep run-job`).
    pub index: usize,
    /// Stable id: 16 hex digits.
    pub id: String,
    /// The fluid profile.
    pub profile: Profile,
    /// The shear velocity.
    pub u_star: f64,
    /// Replica number 0 .. seeds−1.
    pub seed_index: u32,
    /// The engine seed (`run.seed` of the scenario).
    pub engine_seed: u64,
    /// sha256 of the canonical full scenario.
    pub params_hash: String,
    /// The values of the `vary` fields for this job (empty without `vary`).
    pub vary: BTreeMap<String, Value>,
    /// The full scenario, defaults included.
    pub scenario: Scenario,
    /// In a continuation sweep: the link's branch (it names the ensemble).
    pub branch: Option<Branch>,
    /// In a continuation sweep: the id of the job whose final bed this link starts from
    /// (`None`: the fresh bed).
    pub after: Option<String>,
}

impl SweepJob {
    /// Canonical JSON of the full scenario (every parameter, defaults included).
    pub fn scenario_json(&self) -> String {
        scenario_canonical(&self.scenario)
    }

    /// The ensemble this job belongs to: the profile, plus the `vary` values if any, plus
    /// the branch of a continuation (`log`, `log;box.width=16`, `log;branch=up`). Used as a
    /// group name in summary.h5.
    pub fn ensemble(&self) -> String {
        let mut s = ensemble_label(self.profile, &self.vary);
        if let Some(b) = self.branch {
            s.push_str(&format!(";branch={}", b.name()));
        }
        s
    }

    /// Human label: `log u*=2 seed#0`.
    pub fn label(&self) -> String {
        let mut s = format!(
            "{} u*={} seed#{}",
            self.profile.name(),
            self.u_star,
            self.seed_index
        );
        for (k, v) in &self.vary {
            s.push_str(&format!(" {k}={v}"));
        }
        if let Some(b) = self.branch {
            s.push_str(&format!(" branch={}", b.name()));
        }
        s
    }
}

/// The ensemble label of a profile and a `vary` combination.
pub fn ensemble_label(profile: Profile, vary: &BTreeMap<String, Value>) -> String {
    let mut s = profile.name().to_string();
    for (k, v) in vary {
        s.push_str(&format!(";{k}={v}"));
    }
    s
}

/// The profile an [`ensemble_label`] names (`log;fluid.kappa=0.921` → `log`).
pub fn label_profile(label: &str) -> &str {
    label.split(';').next().unwrap_or(label)
}

/// The `vary` part of an [`ensemble_label`] (`fluid.kappa=0.921`; several joined by `;`),
/// `None` for a profile alone.
pub fn label_choices(label: &str) -> Option<&str> {
    label.split_once(';').map(|(_, rest)| rest)
}

/// A definition and its jobs.
#[derive(Debug, Clone, PartialEq)]
pub struct Expanded {
    /// The definition as given.
    pub def: SweepDef,
    /// sha256 of its canonical form (without `checkpoint_seconds`).
    pub fingerprint: String,
    /// Every job, in expansion order.
    pub jobs: Vec<SweepJob>,
}

impl Expanded {
    /// Checkpoint interval of the definition (or the default).
    pub fn checkpoint_seconds(&self) -> f64 {
        self.def
            .checkpoint_seconds
            .unwrap_or(DEFAULT_CHECKPOINT_SECONDS)
    }

    /// Job `index` and, in a continuation sweep, every later link of its chain, in the
    /// order they run: what one worker (or one Slurm array task) runs from that link on.
    pub fn chain_from(&self, index: usize) -> Vec<&SweepJob> {
        let mut chain = vec![&self.jobs[index]];
        for j in &self.jobs[index + 1..] {
            if j.after.as_deref() == Some(chain[chain.len() - 1].id.as_str()) {
                chain.push(j);
            }
        }
        chain
    }

    /// Of the jobs `not_done` (indices, ascending), those that can start now: without
    /// continuation all of them; in a continuation sweep each chain's first unfinished
    /// link (its predecessor done, or none).
    pub fn chain_heads(&self, not_done: &[usize]) -> Vec<usize> {
        let waiting: BTreeSet<&str> = not_done.iter().map(|&i| self.jobs[i].id.as_str()).collect();
        not_done
            .iter()
            .copied()
            .filter(|&i| {
                self.jobs[i]
                    .after
                    .as_deref()
                    .is_none_or(|a| !waiting.contains(a))
            })
            .collect()
    }

    /// The u* range `law` is fitted over in `profile`: the profile's own, else the
    /// sweep's, else the whole grid (both ends open).
    pub fn fit_range(&self, profile: &str, law: Law) -> FitRange {
        fit_range_of(&self.def, profile, law)
    }

    /// Whether `law` is fitted on `profile`'s ensembles at all: every law but the opt-in
    /// ones ([`Law::opt_in`]), which only where the definition's `fits` names them.
    pub fn fits_law(&self, profile: &str, law: Law) -> bool {
        fits_law(&self.def, profile, law)
    }
}
