//! Expansion of a definition into jobs, deterministically: profiles in name order, then u*
//! in list order, then the `vary` combinations, then seed index; each job's full scenario
//! (engine defaults, the numerics preset, `base`, the profile's `base`, the `vary` values,
//! the grid's own fields) checked by the engine before anything runs.
//!
//! Owns the order and the making of the job list; what a job is, the definition with its
//! jobs and the ensemble labels are in `jobs.rs` (re-exported here). The checks it calls are
//! [`super::validate`]'s, [`super::fit_ranges`]'s and [`super::bed_age`]'s; ids, seeds and hashes are
//! [`super::identity`]'s.

mod jobs;
#[cfg(test)]
mod tests;

pub use jobs::{ensemble_label, label_choices, label_profile, Expanded, SweepJob};

use super::canonical::{deep_merge, set_path};
use super::continuation::{self, Continuation};
use super::fit_ranges::check_fits;
use super::format::{
    effective_base, field_err, from_json, DefError, ProfileGrid, SweepDef, VaryMode,
};
use super::identity::{engine_seed, fingerprint, job_id_after, params_hash};
use super::scenario::scenario_from_value;
use super::validate::{
    check_header, check_no_grid_fields, check_u_stars, check_vary_lists, parse_profile,
};
use sediment_core::{Profile, Scenario};
use serde_json::{Map, Value};
use std::collections::{BTreeMap, BTreeSet};
/// Validates a definition and expands it into jobs, deterministically: profiles in name
/// order, then u* in list order, then the `vary` combinations (keys in name order, values
/// in list order, last key fastest), then seed index.
pub fn expand(def: SweepDef) -> Result<Expanded, DefError> {
    check_header(&def)?;
    def.bursts
        .check()
        .map_err(|e| field_err(format!("bursts.{}", e.field), e.reason()))?;
    let base = scenario_value_with(&effective_base(&def), "base")?;
    let combos = vary_combinations(&def.vary, def.vary_mode)?;
    let mut jobs = Vec::new();
    if def.continuation.is_some() {
        for (name, grid) in &def.profiles {
            check_u_stars(name, &grid.u_star)?;
        }
        let grids = def
            .profiles
            .iter()
            .map(|(n, g)| (n.clone(), g.u_star.clone()));
        continuation::check(&grids.collect(), &def.vary)
            .map_err(|e| field_err(e.field, e.reason))?;
    }
    for (name, grid) in &def.profiles {
        let profile = parse_profile(name)?;
        check_u_stars(name, &grid.u_star)?;
        let mut pbase = base.clone();
        check_no_grid_fields(&grid.base, &format!("profiles.{name}.base"))?;
        deep_merge(&mut pbase, &Value::Object(grid.base.clone()));
        to_scenario(&pbase, &format!("profiles.{name}.base"))?;
        match &def.continuation {
            None => grid_jobs(&def, &pbase, profile, grid, &combos, &mut jobs)?,
            Some(c) => chain_jobs(&def, &pbase, profile, grid, c, &combos, &mut jobs)?,
        }
    }
    check_unique(&jobs)?;
    check_fits(&def)?;
    check_bed_age(&def, &jobs)?;
    let fingerprint = fingerprint(&def);
    Ok(Expanded {
        def,
        fingerprint,
        jobs,
    })
}

/// The jobs of one profile's grid without continuation: u* in list order, then the `vary`
/// combinations, then seed index.
fn grid_jobs(
    def: &SweepDef,
    base: &Value,
    profile: Profile,
    grid: &ProfileGrid,
    combos: &[BTreeMap<String, Value>],
    jobs: &mut Vec<SweepJob>,
) -> Result<(), DefError> {
    for &u_star in &grid.u_star {
        let mut base_ids = BTreeSet::new();
        for combo in combos {
            for seed_index in 0..def.seeds_of(grid) {
                let point = Point {
                    profile,
                    u_star,
                    seed_index,
                    vary: combo,
                };
                let job = make_job(def, base, &point, jobs.len())?;
                if combo.is_empty() {
                    base_ids.insert(job.id.clone());
                } else if base_ids.contains(&job.id) {
                    continue; // one at a time: this value is the base's own
                }
                jobs.push(job);
            }
        }
    }
    Ok(())
}

/// The jobs of one profile's grid as continuation chains: per `vary` combination and
/// seed index, one chain, its links in the order they run, each link's id naming its
/// predecessor's.
fn chain_jobs(
    def: &SweepDef,
    base: &Value,
    profile: Profile,
    grid: &ProfileGrid,
    c: &Continuation,
    combos: &[BTreeMap<String, Value>],
    jobs: &mut Vec<SweepJob>,
) -> Result<(), DefError> {
    let links = c.links(&grid.u_star);
    let mut base_firsts = BTreeSet::new();
    for combo in combos {
        for seed_index in 0..def.seeds_of(grid) {
            let mut chain: Vec<SweepJob> = Vec::with_capacity(links.len());
            for link in &links {
                let point = Point {
                    profile,
                    u_star: link.u_star,
                    seed_index,
                    vary: combo,
                };
                let after = link.after.map(|k| chain[k].id.clone());
                let mut job = make_link(def, base, &point, after, jobs.len() + chain.len())?;
                job.branch = Some(link.branch);
                chain.push(job);
            }
            if combo.is_empty() {
                base_firsts.insert(chain[0].id.clone());
            } else if base_firsts.contains(&chain[0].id) {
                continue; // one at a time: this chain is the base's own
            }
            jobs.extend(chain);
        }
    }
    Ok(())
}

struct Point<'a> {
    profile: Profile,
    u_star: f64,
    seed_index: u32,
    vary: &'a BTreeMap<String, Value>,
}

fn make_job(def: &SweepDef, base: &Value, p: &Point, index: usize) -> Result<SweepJob, DefError> {
    make_link(def, base, p, None, index)
}

/// A job that starts from the final bed of job `after` (`None`: the fresh bed).
fn make_link(
    def: &SweepDef,
    base: &Value,
    p: &Point,
    after: Option<String>,
    index: usize,
) -> Result<SweepJob, DefError> {
    let mut v = base.clone();
    for (path, value) in p.vary {
        set_path(&mut v, path, value.clone()).map_err(|e| field_err(format!("vary.{path}"), e))?;
    }
    let profile_json = serde_json::to_value(p.profile).expect("profile serialises");
    set_path(&mut v, "fluid.profile", profile_json).expect("fluid is an object");
    set_path(&mut v, "fluid.u_star", p.u_star.into()).expect("fluid is an object");
    set_path(&mut v, "run.seed", 0.into()).expect("run is an object");
    let where_ = format!("job {} u*={}", p.profile.name(), p.u_star);
    let mut scenario = to_scenario(&v, &where_)?;
    let id = job_id_after(&scenario, p.seed_index, after.as_deref());
    scenario.run.seed = engine_seed(def.seed, &id);
    scenario
        .validate()
        .map_err(|e| field_err(where_, e.to_string()))?;
    Ok(SweepJob {
        index,
        params_hash: params_hash(&scenario),
        id,
        profile: p.profile,
        u_star: p.u_star,
        seed_index: p.seed_index,
        engine_seed: scenario.run.seed,
        vary: p.vary.clone(),
        scenario,
        branch: None,
        after,
    })
}

/// Default scenario with `overrides` merged, checked by deserialising.
fn scenario_value_with(overrides: &Map<String, Value>, where_: &str) -> Result<Value, DefError> {
    let mut v = serde_json::to_value(Scenario::default()).expect("default serialises");
    deep_merge(&mut v, &Value::Object(overrides.clone()));
    to_scenario(&v, where_)?;
    Ok(v)
}

fn to_scenario(v: &Value, where_: &str) -> Result<Scenario, DefError> {
    scenario_from_value(v).map_err(|e| field_err(where_, e.to_string()))
}

/// The `vary` combinations in expansion order: under [`VaryMode::Product`] every
/// combination (last key fastest); under [`VaryMode::OneAtATime`] the base (no field set)
/// first, then each key's values in list order.
fn vary_combinations(
    vary: &BTreeMap<String, Vec<Value>>,
    mode: VaryMode,
) -> Result<Vec<BTreeMap<String, Value>>, DefError> {
    check_vary_lists(vary)?;
    let mut combos = vec![BTreeMap::new()];
    for (path, values) in vary {
        combos = match mode {
            VaryMode::Product => combos
                .into_iter()
                .flat_map(|c| {
                    values.iter().map(move |v| {
                        let mut c = c.clone();
                        c.insert(path.clone(), v.clone());
                        c
                    })
                })
                .collect(),
            VaryMode::OneAtATime => {
                let one = values
                    .iter()
                    .map(|v| BTreeMap::from([(path.clone(), v.clone())]));
                combos.into_iter().chain(one).collect()
            }
        };
    }
    Ok(combos)
}

/// Parses and expands a definition from JSON text.
pub fn parse(text: &str) -> Result<Expanded, DefError> {
    expand(from_json(text)?)
}

/// Reads and expands a definition file; errors name the file.
pub fn read_definition(path: &std::path::Path) -> Result<Expanded, DefError> {
    let read_err = |error| DefError::Read {
        path: path.to_path_buf(),
        error,
    };
    let bytes = std::fs::metadata(path).map_err(read_err)?.len();
    if bytes > super::format::MAX_DEFINITION_BYTES {
        return Err(DefError::InFile {
            path: path.to_path_buf(),
            error: Box::new(field_err(
                "(file)",
                format!(
                    "{bytes} bytes: a definition is at most {} bytes",
                    super::format::MAX_DEFINITION_BYTES
                ),
            )),
        });
    }
    let text = std::fs::read_to_string(path).map_err(read_err)?;
    parse(&text).map_err(|e| DefError::InFile {
        path: path.to_path_buf(),
        error: Box::new(e),
    })
}

/// The `bed_age` windows, against the shortest job's run length (a window past a job's
/// end would average nothing).
fn check_bed_age(def: &SweepDef, jobs: &[SweepJob]) -> Result<(), DefError> {
    let Some(b) = &def.bed_age else {
        return Ok(());
    };
    let t_end = jobs
        .iter()
        .map(|j| j.scenario.run.t_end)
        .fold(f64::INFINITY, f64::min);
    b.check(t_end)
        .map_err(|e| field_err(format!("bed_age.{}", e.field), e.reason))
}

/// Two jobs of one definition with the same id would share a job file.
fn check_unique(jobs: &[SweepJob]) -> Result<(), DefError> {
    let mut seen = BTreeMap::new();
    for j in jobs {
        if let Some(other) = seen.insert(j.id.clone(), j.label()) {
            return Err(field_err(
                "profiles",
                format!(
                    "jobs `{other}` and `{}` have identical parameters",
                    j.label()
                ),
            ));
        }
    }
    Ok(())
}
