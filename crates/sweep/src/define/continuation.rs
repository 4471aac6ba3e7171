//! Continuation sweeps: the definition's optional `continuation` section, the branches a
//! chain runs, and the order of a chain's links over a profile's u* grid.
//!
//! A chain is one seed's walk over the grid: each link starts from the final bed of the
//! link before it (its job id names that predecessor, see [`super::identity::job_id`]).
//! Owns what a chain is and which definitions may have one; making the jobs is
//! [`super::expand`]'s, running a chain in order is [`crate::execute`]'s.

use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;

/// Scenario sections that make the bed itself (grain count, sizes, box): a continuation
/// keeps one bed per definition, so `vary` may not change them.
const BED_SECTIONS: [&str; 2] = ["box", "grains"];

/// The `continuation` section of a definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Continuation {
    /// Which way the chains walk the u* grid.
    pub direction: Direction,
    /// What the first link starts from.
    #[serde(default)]
    pub start: Start,
}

/// Which way a chain walks a profile's u* grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Ascending u*: the up branch (where transport starts).
    Up,
    /// Descending u*: the down branch (where transport stops).
    Down,
    /// The up branch, then the down branch from its top link.
    Both,
}

/// What a chain's first link starts from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// The scenario's fresh bed: the first link is an ordinary fresh job.
    #[default]
    Fresh,
    /// A bed already steady at the first u*: a lead-in link runs there from the fresh
    /// bed first (its own ensemble, `branch=lead`), and the branch starts from its end.
    Steady,
}

/// The part of a chain a link belongs to; it names the link's ensemble
/// (`log;branch=up`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Branch {
    /// The lead-in of a `steady` start.
    Lead,
    /// Ascending u*.
    Up,
    /// Descending u*.
    Down,
}

impl Branch {
    /// The name in ensemble labels and job labels.
    pub fn name(self) -> &'static str {
        match self {
            Branch::Lead => "lead",
            Branch::Up => "up",
            Branch::Down => "down",
        }
    }

    /// An ensemble label without its branch (`log;branch=up` → `log`): the fresh
    /// ensemble a branch continues.
    pub fn strip(label: &str) -> &str {
        match label.rfind(";branch=") {
            Some(k) => &label[..k],
            None => label,
        }
    }

    /// The branch an ensemble label names (`log;branch=down` → `Down`), if any.
    pub fn of_label(label: &str) -> Option<Branch> {
        label.split(';').find_map(|part| match part {
            "branch=lead" => Some(Branch::Lead),
            "branch=up" => Some(Branch::Up),
            "branch=down" => Some(Branch::Down),
            _ => None,
        })
    }
}

/// One link of a chain: where it runs, on which branch, and the position in the chain of
/// the link it starts from (`None`: the fresh bed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Shear velocity of the link.
    pub u_star: f64,
    /// Its branch.
    pub branch: Branch,
    /// Index in the chain of its predecessor.
    pub after: Option<usize>,
}

impl Continuation {
    /// The links of one chain over `u_stars` (any order; at least two distinct values,
    /// see [`check`]), in the order they run.
    ///
    /// `both` does not repeat the top: the down branch's first link continues from the up
    /// branch's top link, one grid step lower.
    pub fn links(&self, u_stars: &[f64]) -> Vec<Link> {
        let mut up = u_stars.to_vec();
        up.sort_by(f64::total_cmp);
        let down: Vec<f64> = up.iter().rev().copied().collect();
        let mut out: Vec<Link> = Vec::new();
        let push = |out: &mut Vec<Link>, u_star, branch| {
            let after = out.len().checked_sub(1);
            out.push(Link {
                u_star,
                branch,
                after,
            });
        };
        let first = match self.direction {
            Direction::Up | Direction::Both => up[0],
            Direction::Down => down[0],
        };
        if self.start == Start::Steady {
            push(&mut out, first, Branch::Lead);
        }
        match self.direction {
            Direction::Up => up.iter().for_each(|&u| push(&mut out, u, Branch::Up)),
            Direction::Down => down.iter().for_each(|&u| push(&mut out, u, Branch::Down)),
            Direction::Both => {
                up.iter().for_each(|&u| push(&mut out, u, Branch::Up));
                down[1..]
                    .iter()
                    .for_each(|&u| push(&mut out, u, Branch::Down));
            }
        }
        out
    }
}

/// Why continuation does not apply to a definition: the field, and the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NotApplicable {
    /// Dotted path inside the definition (`profiles.log.u_star`, `vary.grains.init`).
    pub field: String,
    /// What is wrong.
    pub reason: String,
}

fn not_applicable(field: String, reason: impl Into<String>) -> NotApplicable {
    NotApplicable {
        field,
        reason: reason.into(),
    }
}

/// Whether a definition with `continuation` can run it: every profile needs two u*
/// points or more (a chain of one link continues nothing), and `vary` may not change the
/// bed (a continuation keeps one bed per definition: every chain starts from, and hands
/// on, the same grains; write one definition per bed).
///
/// A profile change inside a chain cannot be written: chains are per profile, and the
/// grid alone sets `fluid.profile`.
pub fn check(
    u_stars: &BTreeMap<String, Vec<f64>>,
    vary: &BTreeMap<String, Vec<Value>>,
) -> Result<(), NotApplicable> {
    for (name, list) in u_stars {
        if list.len() < 2 {
            return Err(not_applicable(
                format!("profiles.{name}.u_star"),
                format!(
                    "continuation needs at least 2 u* points per chain, got {}",
                    list.len()
                ),
            ));
        }
    }
    for path in vary.keys() {
        let section = path.split('.').next().unwrap_or(path);
        if BED_SECTIONS.contains(&section) {
            return Err(not_applicable(
                format!("vary.{path}"),
                "changes the bed (grain count, sizes or box), and continuation keeps one \
                 bed per definition (each link starts from its predecessor's grains): \
                 remove `continuation` or write one definition per bed",
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(direction: Direction, start: Start) -> Vec<(f64, &'static str, Option<usize>)> {
        Continuation { direction, start }
            .links(&[1.5, 1.0, 2.0])
            .iter()
            .map(|l| (l.u_star, l.branch.name(), l.after))
            .collect()
    }

    #[test]
    fn up_and_down_walk_the_grid_in_order_from_the_fresh_bed() {
        assert_eq!(
            grid(Direction::Up, Start::Fresh),
            [
                (1.0, "up", None),
                (1.5, "up", Some(0)),
                (2.0, "up", Some(1))
            ]
        );
        assert_eq!(
            grid(Direction::Down, Start::Fresh),
            [
                (2.0, "down", None),
                (1.5, "down", Some(0)),
                (1.0, "down", Some(1))
            ]
        );
    }

    #[test]
    fn both_turns_at_the_top_without_repeating_it() {
        assert_eq!(
            grid(Direction::Both, Start::Fresh),
            [
                (1.0, "up", None),
                (1.5, "up", Some(0)),
                (2.0, "up", Some(1)),
                (1.5, "down", Some(2)),
                (1.0, "down", Some(3))
            ]
        );
    }

    #[test]
    fn a_steady_start_leads_in_at_the_first_point() {
        assert_eq!(
            grid(Direction::Down, Start::Steady),
            [
                (2.0, "lead", None),
                (2.0, "down", Some(0)),
                (1.5, "down", Some(1)),
                (1.0, "down", Some(2))
            ]
        );
    }

    #[test]
    fn a_branch_is_read_back_from_its_ensemble_label() {
        assert_eq!(Branch::of_label("log;branch=up"), Some(Branch::Up));
        assert_eq!(
            Branch::of_label("log;collision.restitution=0.5;branch=down"),
            Some(Branch::Down)
        );
        assert_eq!(Branch::of_label("log"), None);
    }

    #[test]
    fn one_point_chains_and_bed_varies_are_refused_naming_the_field() {
        let one = BTreeMap::from([("log".to_string(), vec![1.0])]);
        let err = check(&one, &BTreeMap::new()).unwrap_err();
        assert_eq!(err.field, "profiles.log.u_star");
        assert!(err.reason.contains("got 1"), "{err:?}");
        let two = BTreeMap::from([("log".to_string(), vec![1.0, 2.0])]);
        let bed = BTreeMap::from([("grains.init".to_string(), vec![Value::Null])]);
        assert_eq!(check(&two, &bed).unwrap_err().field, "vary.grains.init");
        let fluid = BTreeMap::from([("collision.restitution".to_string(), vec![0.5.into()])]);
        check(&two, &fluid).unwrap();
    }
}
