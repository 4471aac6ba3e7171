//! Continuation chains at run time: which of the jobs to run form one chain (a link runs
//! only after its predecessor), and the bed each link starts from.
//!
//! Owns the grouping and the start of a link. The links' order and identity are
//! [`crate::define::continuation`]'s; running a job is [`super::job`]'s.

use crate::define::SweepJob;
use crate::results::sweep_dir::SweepDir;
use crate::store;
use sediment_core::BedState;
use std::collections::BTreeMap;

/// Groups `todo` (in expansion order) into chains of positions in `todo`: a job whose
/// predecessor is also to run joins that job's chain, after it; any other job (no
/// predecessor, or one already done) starts a chain. Without continuation every job is a
/// chain of its own.
pub fn group(todo: &[&SweepJob]) -> Vec<Vec<usize>> {
    let mut chain_of: BTreeMap<&str, usize> = BTreeMap::new();
    let mut chains: Vec<Vec<usize>> = Vec::new();
    for (k, j) in todo.iter().enumerate() {
        let c = match j.after.as_deref().and_then(|a| chain_of.get(a)) {
            Some(&c) => c,
            None => {
                chains.push(Vec::new());
                chains.len() - 1
            }
        };
        chains[c].push(k);
        chain_of.insert(&j.id, c);
    }
    chains
}

/// The bed link `j` starts from: `None` for the fresh bed; the bed its predecessor just
/// ended with, when that ran in this chain (`last`, its id and bed); else the final bed
/// its predecessor's job file keeps. A predecessor without a job file has not finished.
pub fn start_bed(
    dir: &SweepDir,
    j: &SweepJob,
    last: Option<(&str, &BedState)>,
) -> Result<Option<BedState>, String> {
    let Some(after) = j.after.as_deref() else {
        return Ok(None);
    };
    if let Some((_, bed)) = last.filter(|(id, _)| *id == after) {
        return Ok(Some(bed.clone()));
    }
    let h5 = dir.job_h5(after);
    if !h5.exists() {
        return Err(format!(
            "its predecessor in the chain (job {after}) has not finished: run the sweep to \
             finish the chain in order"
        ));
    }
    store::read_job_bed(&h5)
        .map(Some)
        .map_err(|e| format!("cannot read the bed of its predecessor (job {after}): {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::define::parse;

    const CHAINS: &str = r#"{"name": "t", "seed": 7, "seeds": 2,
        "continuation": {"direction": "up"},
        "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}}},
        "profiles": {"log": {"u_star": [2, 3, 4]}}}"#;

    #[test]
    fn the_links_of_one_seed_form_one_chain_and_done_links_drop_out() {
        let e = parse(CHAINS).unwrap();
        let all: Vec<&SweepJob> = e.jobs.iter().collect();
        assert_eq!(group(&all), [vec![0, 1, 2], vec![3, 4, 5]]);
        // The first link of seed 0 done: its chain starts at the second link.
        let rest: Vec<&SweepJob> = e.jobs.iter().skip(1).collect();
        assert_eq!(group(&rest), [vec![0, 1], vec![2, 3, 4]]);
        let plain = parse(&CHAINS.replace(r#""continuation": {"direction": "up"},"#, "")).unwrap();
        let fresh: Vec<&SweepJob> = plain.jobs.iter().collect();
        assert_eq!(group(&fresh).len(), 6);
    }
}
