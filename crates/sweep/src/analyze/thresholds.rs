//! The two thresholds of a continuation sweep, each from the seeds' own crossings: where
//! the up branch leaves zero (transport starts) and where the down branch reaches it
//! (transport stops).
//!
//! Owns the crossing rule below. Reads only the summary's per-job columns (so a committed
//! summary gives its thresholds again); which jobs form a branch is the ensemble label's
//! (`log;branch=up`, [`crate::define::Branch`]).
//!
//! The rule, per branch ensemble and seed index. "Zero" is q_sat ≤ q_floor, the resting
//! level of the burst rule (the definition's `bursts.q_floor`, 0.02 l0²/t0 by default), so
//! a resting bed's creep and its rare bursts do not count as transport.
//! - Up: walking the seed's links up in u*, the first u* with q_sat > q_floor. The
//!   crossing is the midpoint between it and the grid point below; half the step is its
//!   resolution.
//! - Down: walking down, the first u* with q_sat ≤ q_floor, and the midpoint between it
//!   and the grid point above.
//! - A seed whose branch already moves (up) or already rests (down) at its first point is
//!   censored at the branch's start; one that never crosses is censored at its end. Both
//!   are counted, neither enters the mean. A link without a steady state (q_sat NaN) is
//!   skipped.
//!
//! Per branch: the mean crossing over the seeds that cross and its standard error over
//! them (the seeds' own scatter; NaN with fewer than 2), and the largest half step among
//! their crossings (a bound from the grid that the standard error does not include).

use crate::analyze::stats;
use crate::define::Branch;
use crate::store::summary::ThresholdRow;
use crate::store::SummaryJobs;
use std::collections::BTreeMap;

/// Where one seed's branch crosses, walking its points in branch order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Crossing {
    /// Between two grid points: the midpoint and half the step.
    At { u_star: f64, half_step: f64 },
    /// Already across at the first point.
    AtStart,
    /// Never across.
    Never,
}

/// One seed's `(u*, q_sat)` points on a branch.
type SeedPoints = Vec<(f64, f64)>;

/// The crossing of one seed's `(u*, q_sat)` points on `branch` (any order; NaN q_sat
/// skipped). `None` for a lead-in, which has no threshold.
pub fn crossing(branch: Branch, points: &[(f64, f64)], q_floor: f64) -> Option<Crossing> {
    let mut walk: Vec<(f64, f64)> = points.iter().copied().filter(|p| !p.1.is_nan()).collect();
    walk.sort_by(|a, b| a.0.total_cmp(&b.0));
    let across: fn(f64, f64) -> bool = match branch {
        Branch::Lead => return None,
        Branch::Up => |q, floor| q > floor,
        Branch::Down => {
            walk.reverse();
            |q, floor| q <= floor
        }
    };
    Some(match walk.iter().position(|&(_, q)| across(q, q_floor)) {
        None => Crossing::Never,
        Some(0) => Crossing::AtStart,
        Some(k) => Crossing::At {
            u_star: 0.5 * (walk[k].0 + walk[k - 1].0),
            half_step: 0.5 * (walk[k].0 - walk[k - 1].0).abs(),
        },
    })
}

/// The thresholds of every branch ensemble in `jobs` (none without continuation), in
/// label order.
pub fn rows(jobs: &SummaryJobs, q_floor: f64) -> Vec<ThresholdRow> {
    let mut seeds: BTreeMap<&str, BTreeMap<u64, SeedPoints>> = BTreeMap::new();
    for i in 0..jobs.job_id.len() {
        seeds
            .entry(jobs.ensemble[i].as_str())
            .or_default()
            .entry(jobs.seed_index[i])
            .or_default()
            .push((jobs.u_star[i], jobs.q_sat[i]));
    }
    seeds
        .into_iter()
        .filter_map(|(label, by_seed)| {
            let branch = Branch::of_label(label)?;
            let found: Vec<Crossing> = by_seed
                .values()
                .filter_map(|pts| crossing(branch, pts, q_floor))
                .collect();
            (!found.is_empty()).then(|| row(label, &found))
        })
        .collect()
}

fn row(label: &str, found: &[Crossing]) -> ThresholdRow {
    let at: Vec<(f64, f64)> = found
        .iter()
        .filter_map(|c| match *c {
            Crossing::At { u_star, half_step } => Some((u_star, half_step)),
            _ => None,
        })
        .collect();
    let u: Vec<f64> = at.iter().map(|p| p.0).collect();
    let m = stats::mean_sem(&u);
    let count = |want: Crossing| found.iter().filter(|&&c| c == want).count() as u64;
    ThresholdRow {
        ensemble: label.to_string(),
        u_star: m.mean,
        u_star_err: m.sem,
        crossed: u.len() as u64,
        censored_start: count(Crossing::AtStart),
        censored_end: count(Crossing::Never),
        half_step: at.iter().map(|p| p.1).fold(f64::NAN, f64::max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FLOOR: f64 = 0.02;

    #[test]
    fn the_up_branch_crosses_where_it_first_leaves_zero() {
        let pts = [(1.0, 0.0), (1.2, 0.01), (1.4, 0.5), (1.6, 0.0), (1.8, 2.0)];
        let c = crossing(Branch::Up, &pts, FLOOR).unwrap();
        match c {
            Crossing::At { u_star, half_step } => {
                assert!((u_star - 1.3).abs() < 1e-12 && (half_step - 0.1).abs() < 1e-12)
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn the_down_branch_crosses_where_it_first_reaches_zero_walking_down() {
        // Given in any order; walking down: 1.8 moves, 1.6 moves, 1.4 rests.
        let pts = [(1.4, 0.0), (1.8, 2.0), (1.0, 0.0), (1.6, 0.3)];
        match crossing(Branch::Down, &pts, FLOOR).unwrap() {
            Crossing::At { u_star, half_step } => {
                assert!((u_star - 1.5).abs() < 1e-12 && (half_step - 0.1).abs() < 1e-12)
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn seeds_across_at_the_start_or_never_are_censored_and_counted() {
        let moving = [(1.0, 1.0), (2.0, 3.0)];
        let resting = [(1.0, 0.0), (2.0, 0.01)];
        assert_eq!(
            crossing(Branch::Up, &moving, FLOOR),
            Some(Crossing::AtStart)
        );
        assert_eq!(crossing(Branch::Up, &resting, FLOOR), Some(Crossing::Never));
        assert_eq!(
            crossing(Branch::Down, &resting, FLOOR),
            Some(Crossing::AtStart)
        );
        assert_eq!(
            crossing(Branch::Down, &moving, FLOOR),
            Some(Crossing::Never)
        );
        assert_eq!(crossing(Branch::Lead, &moving, FLOOR), None);
    }

    #[test]
    fn a_branch_threshold_is_the_mean_of_its_seeds_crossings() {
        let mut jobs = SummaryJobs::default();
        let mut add = |ensemble: &str, seed: u64, u: f64, q: f64| {
            jobs.job_id.push(format!("{ensemble}{seed}{u}"));
            jobs.ensemble.push(ensemble.into());
            jobs.seed_index.push(seed);
            jobs.u_star.push(u);
            jobs.q_sat.push(q);
        };
        // Up: seed 0 crosses at 1.5, seed 1 at 2.5, seed 2 never.
        for (seed, qs) in [(0, [0.0, 1.0, 2.0]), (1, [0.0, 0.0, 2.0]), (2, [0.0; 3])] {
            for (u, q) in [1.0, 2.0, 3.0].into_iter().zip(qs) {
                add("log;branch=up", seed, u, q);
            }
        }
        add("log", 0, 1.0, 0.0);
        let rows = rows(&jobs, FLOOR);
        assert_eq!(rows.len(), 1, "only branches have thresholds");
        let r = &rows[0];
        assert_eq!(r.ensemble, "log;branch=up");
        assert_eq!((r.u_star, r.crossed, r.censored_end), (2.0, 2, 1));
        assert!((r.u_star_err - 0.5).abs() < 1e-12, "{}", r.u_star_err);
        assert_eq!((r.censored_start, r.half_step), (0, 0.5));
    }
}
