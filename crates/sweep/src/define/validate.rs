//! The consistency checks of a definition that its format cannot express: names, counts,
//! u* lists, the fields the grid owns, `vary` lists, and distinct jobs. Each error names the
//! field (`profiles.log.u_star[2]`) and what is allowed.

use super::canonical::{get_path, to_canonical};
use super::format::{
    field_err, DefError, SweepDef, VaryMode, GRID_FIELDS, MAX_DESCRIPTION_CHARS, MAX_JOBS,
    MAX_NAME_CHARS,
};
use sediment_core::Profile;
use serde_json::{Map, Value};
use std::collections::{BTreeMap, BTreeSet};

pub(super) fn check_header(def: &SweepDef) -> Result<(), DefError> {
    let ok_char = |c: char| c.is_ascii_alphanumeric() || c == '-' || c == '_';
    if def.name.is_empty() || !def.name.chars().all(ok_char) {
        return Err(field_err(
            "name",
            format!(
                "{:?} must be non-empty letters, digits, `-` or `_`",
                def.name
            ),
        ));
    }
    if def.name.chars().count() > MAX_NAME_CHARS {
        return Err(field_err(
            "name",
            format!(
                "{} characters: at most {MAX_NAME_CHARS}",
                def.name.chars().count()
            ),
        ));
    }
    if let Some(d) = &def.description {
        let n = d.chars().count();
        if n > MAX_DESCRIPTION_CHARS {
            return Err(field_err(
                "description",
                format!("{n} characters: at most {MAX_DESCRIPTION_CHARS}"),
            ));
        }
    }
    if def.seeds < 1 {
        return Err(field_err("seeds", "must be >= 1"));
    }
    if let Some(s) = def.checkpoint_seconds {
        if !(s.is_finite() && s >= 0.0) {
            return Err(field_err(
                "checkpoint_seconds",
                format!("{s}: must be finite and >= 0"),
            ));
        }
    }
    if def.profiles.is_empty() {
        return Err(field_err(
            "profiles",
            "the grid is empty: give at least one profile",
        ));
    }
    for (name, grid) in &def.profiles {
        if grid.seeds == Some(0) {
            return Err(field_err(format!("profiles.{name}.seeds"), "must be >= 1"));
        }
    }
    let runs: u128 = def
        .profiles
        .values()
        .map(|g| g.u_star.len() as u128 * u128::from(def.seeds_of(g)))
        .sum();
    let combos: u128 = match def.vary_mode {
        VaryMode::Product => def.vary.values().map(|v| v.len() as u128).product(),
        VaryMode::OneAtATime => 1 + def.vary.values().map(|v| v.len() as u128).sum::<u128>(),
    };
    let jobs = runs * combos;
    if jobs > MAX_JOBS as u128 {
        return Err(field_err(
            "seeds",
            format!(
                "the grid has {jobs} jobs (u* points x vary combinations x seeds); at most {MAX_JOBS}"
            ),
        ));
    }
    check_no_grid_fields(&def.base, "base")
}

pub(super) fn check_no_grid_fields(
    overrides: &Map<String, Value>,
    where_: &str,
) -> Result<(), DefError> {
    let v = Value::Object(overrides.clone());
    for f in GRID_FIELDS {
        if get_path(&v, f).is_some() {
            return Err(field_err(
                format!("{where_}.{f}"),
                "is set by the grid (profiles / u_star / seeds); remove it",
            ));
        }
    }
    Ok(())
}

pub(super) fn parse_profile(name: &str) -> Result<Profile, DefError> {
    Profile::from_name(name).ok_or_else(|| {
        field_err(
            format!("profiles.{name}"),
            "unknown profile; allowed: `log`, `parabolic`",
        )
    })
}

pub(super) fn check_u_stars(name: &str, list: &[f64]) -> Result<(), DefError> {
    if list.is_empty() {
        return Err(field_err(
            format!("profiles.{name}.u_star"),
            "the grid is empty: give at least one u*",
        ));
    }
    let mut seen = BTreeSet::new();
    for (i, &u) in list.iter().enumerate() {
        if !(u.is_finite() && u >= 0.0) {
            return Err(field_err(
                format!("profiles.{name}.u_star[{i}]"),
                format!("{u}: must be finite and >= 0"),
            ));
        }
        if !seen.insert(u.to_bits()) {
            return Err(field_err(
                format!("profiles.{name}.u_star[{i}]"),
                format!("{u} appears twice"),
            ));
        }
    }
    Ok(())
}

pub(super) fn check_vary_lists(vary: &BTreeMap<String, Vec<Value>>) -> Result<(), DefError> {
    for (path, values) in vary {
        let field = format!("vary.{path}");
        if GRID_FIELDS.contains(&path.as_str()) {
            return Err(field_err(
                field,
                "is set by the grid (profiles / u_star / seeds)",
            ));
        }
        if values.is_empty() {
            return Err(field_err(
                field,
                "the list is empty: give at least one value",
            ));
        }
        let distinct: BTreeSet<String> = values.iter().map(to_canonical).collect();
        if distinct.len() != values.len() {
            return Err(field_err(field, "a value appears twice"));
        }
    }
    Ok(())
}
