//! Job identity: the scheme that turns a scenario and a replica index into a job id, a
//! params hash and an engine seed.
//!
//! Owns the identity scheme's version and its frozen defaults (`identity_defaults.json`).
//! A job id and a params hash hash the scenario's **difference against the frozen
//! defaults**, so a knob added later at a default that reproduces the old behaviour leaves
//! every id and every hash as it was, without a serde predicate per field. A default that
//! moves keeps its old value in the frozen file ([`MOVED_DEFAULTS`]): a job that leaves it
//! unspelled then hashes the new value (a new id: it runs or observes otherwise), and one
//! that spells the old value keeps its old id. The frozen defaults are held to the engine's
//! by a test (`the_frozen_defaults_are_the_engines`): an added field asks for them to be
//! regenerated (no id changes), a default that moved without being listed, or a removed
//! field, for the version to be bumped (every id changes). The definition's
//! fingerprint is here too (the identity of a whole sweep); what a definition holds is
//! [`super::format`]'s.

use super::canonical::{get_path, remove_path, sha256, sha256_hex, to_canonical};
use super::format::{effective_base, SweepDef};
use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use sediment_core::Scenario;
use serde_json::{Map, Value};
use std::sync::OnceLock;

/// The identity scheme's version, the first bytes of every hashed text. Bump it, and
/// regenerate `identity_defaults.json` (`SEDIMENT_WRITE_IDENTITY_DEFAULTS=1 cargo test -p
/// sweep the_frozen_defaults`), when a default of the engine's scenario changes or a field
/// goes: every id then changes, as it must, since a scenario that spelled nothing now runs
/// other physics. A field added at a default that keeps the old physics only regenerates
/// the file: no id changes.
pub const IDENTITY_VERSION: &str = "identity-v2";

/// Defaults of the engine's scenario that moved since [`IDENTITY_VERSION`] was fixed, as
/// dotted paths. The frozen file keeps their old values; a definition that spells one at
/// its old value expands to the jobs, ids and fingerprint it had before the move
/// ([`fingerprint`]), so a committed sweep run under the old default stays itself.
///
/// - `observe.regimes.saltation_height`: 1 → 2 mean diameters (2026-12-24, issue #37):
///   hops of about a diameter are creep and trajectories several diameters high saltation
///   (docs/model.md, *Regime splits*).
pub const MOVED_DEFAULTS: [&str; 1] = ["observe.regimes.saltation_height"];

/// The default scenario's JSON as of [`IDENTITY_VERSION`].
const FROZEN_DEFAULTS: &str = include_str!("identity_defaults.json");

/// The frozen defaults, parsed once.
pub fn frozen_defaults() -> &'static Value {
    static FROZEN: OnceLock<Value> = OnceLock::new();
    FROZEN.get_or_init(|| {
        serde_json::from_str(FROZEN_DEFAULTS).expect("identity_defaults.json is JSON")
    })
}

/// The leaves of `v` that differ from `base` (objects compared key by key, every other
/// value whole); `None` when nothing differs. A key `base` lacks differs.
fn difference(v: &Value, base: Option<&Value>) -> Option<Value> {
    match (v, base) {
        (Value::Object(map), Some(Value::Object(b))) => {
            let out: Map<String, Value> = map
                .iter()
                .filter_map(|(k, x)| difference(x, b.get(k)).map(|d| (k.clone(), d)))
                .collect();
            (!out.is_empty()).then_some(Value::Object(out))
        }
        (x, Some(b)) if x == b => None,
        (x, _) => Some(x.clone()),
    }
}

/// The scenario's identity text: its difference against the frozen defaults, `run.seed`
/// removed, in canonical form.
pub fn identity_text(scenario: &Scenario) -> String {
    let mut v = serde_json::to_value(scenario).expect("a scenario always serialises");
    remove_path(&mut v, "run.seed");
    let diff = difference(&v, Some(frozen_defaults())).unwrap_or(Value::Object(Map::new()));
    to_canonical(&diff)
}

/// The stable id of a job: 16 hex digits of sha256(version ‖ `|` ‖ identity text ‖
/// `#replica=<seed_index>`).
pub fn job_id(scenario: &Scenario, seed_index: u32) -> String {
    job_id_after(scenario, seed_index, None)
}

/// The stable id of a link of a continuation chain: as [`job_id`], with `#after=<id>`
/// appended when it starts from the final bed of job `after`. So a link's id names its
/// whole chain back to the fresh bed, and a chain's first link is the fresh job itself.
pub fn job_id_after(scenario: &Scenario, seed_index: u32, after: Option<&str>) -> String {
    let mut text = format!(
        "{IDENTITY_VERSION}|{}#replica={seed_index}",
        identity_text(scenario)
    );
    if let Some(id) = after {
        text.push_str(&format!("#after={id}"));
    }
    sha256_hex(&text)[..16].to_string()
}

/// The engine seed of a job: first u64 of ChaCha20 seeded with sha256(sweep_seed (8 LE
/// bytes) ‖ job id).
pub fn engine_seed(sweep_seed: u64, job_id: &str) -> u64 {
    let mut bytes = sweep_seed.to_le_bytes().to_vec();
    bytes.extend_from_slice(job_id.as_bytes());
    ChaCha20Rng::from_seed(sha256(&bytes)).next_u64()
}

/// sha256 of version ‖ `|` ‖ identity text ‖ `|seed=<run.seed>`: what a job file records
/// so a resumed job can tell it is the same scenario, field for field (the identity text
/// and the frozen defaults determine every field). A field added since leaves it as it was,
/// so an old directory stays valid.
pub fn params_hash(scenario: &Scenario) -> String {
    sha256_hex(&format!(
        "{IDENTITY_VERSION}|{}|seed={}",
        identity_text(scenario),
        scenario.run.seed
    ))
}

/// Canonical JSON of a scenario.
pub fn scenario_canonical(scenario: &Scenario) -> String {
    to_canonical(&serde_json::to_value(scenario).expect("a scenario always serialises"))
}

/// The fingerprint of a definition.
///
/// The preset enters through what it sets: `base` is fingerprinted as the jobs see it, the
/// preset's fields with `base` merged over them ([`effective_base`]). So a value spelled out
/// in `base` or left to the preset that holds it gives the same fingerprint, and a preset
/// whose values change changes every fingerprint that uses it. A [`MOVED_DEFAULTS`] field
/// spelled in `base` at its frozen (old) value is left out, so spelling it keeps the
/// fingerprint the definition had before the move, when the value went without saying.
pub fn fingerprint(def: &SweepDef) -> String {
    sha256_hex(&to_canonical(&fingerprinted(def)))
}

/// Whether two definitions are the same sweep when numbers compare as numbers (`5.0` and
/// `5` in `base` alike) and the `description`, which is commentary, is left out. The
/// fingerprint itself hashes the JSON as written, and stays so: changing it would change
/// every stored fingerprint. So a results directory made for one spelling accepts the
/// other through this test instead.
pub fn same_by_value(a: &SweepDef, b: &SweepDef) -> bool {
    let by_value = |d| {
        let mut v = fingerprinted(d);
        remove_path(&mut v, "description");
        integral_floats_as_integers(v)
    };
    by_value(a) == by_value(b)
}

fn fingerprinted(def: &SweepDef) -> Value {
    let mut v = serde_json::to_value(def).expect("a definition always serialises");
    remove_path(&mut v, "checkpoint_seconds");
    remove_path(&mut v, "numerics");
    let mut base = Value::Object(effective_base(def));
    for path in MOVED_DEFAULTS {
        if same_number_or_value(get_path(&base, path), get_path(frozen_defaults(), path)) {
            remove_path_pruning(&mut base, path);
        }
    }
    v["base"] = base;
    v
}

/// Whether two optional JSON values are equal, numbers as numbers (`1` and `1.0` alike: a
/// definition spells an old default as it likes).
fn same_number_or_value(a: Option<&Value>, b: Option<&Value>) -> bool {
    match (a.and_then(Value::as_f64), b.and_then(Value::as_f64)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// [`remove_path`], then every object on the path left empty by it.
fn remove_path_pruning(target: &mut Value, path: &str) {
    remove_path(target, path);
    let parts: Vec<&str> = path.split('.').collect();
    for depth in (1..parts.len()).rev() {
        let parent = parts[..depth].join(".");
        match get_path(target, &parent) {
            Some(Value::Object(m)) if m.is_empty() => remove_path(target, &parent),
            _ => break,
        }
    }
}

/// Every float with an integral value below 2^53 (where f64 holds integers exactly) as that
/// integer; other numbers, integers included, as they are (a u64 seed above 2^53 must not
/// round).
fn integral_floats_as_integers(v: Value) -> Value {
    const EXACT: f64 = 9_007_199_254_740_992.0;
    match v {
        Value::Number(n) if n.is_f64() => match n.as_f64() {
            Some(x) if x.fract() == 0.0 && x.abs() < EXACT => Value::from(x as i64),
            _ => Value::Number(n),
        },
        Value::Array(items) => {
            Value::Array(items.into_iter().map(integral_floats_as_integers).collect())
        }
        Value::Object(map) => Value::Object(
            map.into_iter()
                .map(|(k, x)| (k, integral_floats_as_integers(x)))
                .collect(),
        ),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    /// Every leaf of `frozen` that `current` does not hold at the same value, as dotted paths.
    fn changed_leaves(frozen: &Value, current: &Value, at: &str, out: &mut Vec<String>) {
        match (frozen, current) {
            (Value::Object(f), Value::Object(c)) => {
                for (k, x) in f {
                    let path = if at.is_empty() {
                        k.clone()
                    } else {
                        format!("{at}.{k}")
                    };
                    match c.get(k) {
                        Some(y) => changed_leaves(x, y, &path, out),
                        None => out.push(format!("{path} (absent from the other)")),
                    }
                }
            }
            (f, c) if f == c => {}
            (f, c) => out.push(format!("{at}: {f} -> {c}")),
        }
    }

    /// The engine's default scenario with every [`MOVED_DEFAULTS`] field at its frozen
    /// value: what the frozen file must hold.
    fn frozen_view_of_current() -> Value {
        let mut current = serde_json::to_value(Scenario::default()).unwrap();
        for path in MOVED_DEFAULTS {
            let old = get_path(frozen_defaults(), path)
                .unwrap_or_else(|| panic!("moved default {path} is not in the frozen file"));
            crate::define::canonical::set_path(&mut current, path, old.clone()).unwrap();
        }
        current
    }

    #[test]
    fn the_frozen_defaults_are_the_engines() {
        let current = frozen_view_of_current();
        if std::env::var_os("SEDIMENT_WRITE_IDENTITY_DEFAULTS").is_some() {
            let path = concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/src/define/identity_defaults.json"
            );
            let text = serde_json::to_string_pretty(&current).unwrap() + "\n";
            std::fs::write(path, text).unwrap();
            return;
        }
        let mut changed = Vec::new();
        changed_leaves(frozen_defaults(), &current, "", &mut changed);
        assert!(
            changed.is_empty(),
            "the engine's defaults moved since {IDENTITY_VERSION} was fixed: {changed:?}; \
             list each in MOVED_DEFAULTS (or bump IDENTITY_VERSION and regenerate \
             identity_defaults.json, see its doc)"
        );
        // Read the other way round, the frozen file's leaves are all still there: what
        // is left is a field added since, which changes no id but must be frozen now, so
        // that a later change of its default is caught above.
        let mut added = Vec::new();
        changed_leaves(&current, frozen_defaults(), "", &mut added);
        assert!(
            added.is_empty(),
            "fields added since identity_defaults.json was written: {added:?}; regenerate \
             it (see IDENTITY_VERSION's doc; no id changes, no version bump)"
        );
        // A listed default really moved: otherwise the list says something false.
        let engine = serde_json::to_value(Scenario::default()).unwrap();
        for path in MOVED_DEFAULTS {
            assert_ne!(
                get_path(&engine, path),
                get_path(frozen_defaults(), path),
                "{path}"
            );
        }
    }

    #[test]
    fn a_moved_default_spelled_at_its_old_value_keeps_ids_and_fingerprint() {
        let def = |base: &str| {
            crate::define::format::from_json(&format!(
                r#"{{"name": "m", "seed": 1, "seeds": 1, "base": {base},
                    "profiles": {{"log": {{"u_star": [2]}}}}}}"#
            ))
            .unwrap()
        };
        let old = serde_json::to_value(frozen_defaults()).unwrap();
        let path = MOVED_DEFAULTS[0];
        let old_value = get_path(&old, path).unwrap();
        // Spelled as a float and as an integer (`1`, as the committed definitions do).
        let spelled = def(&format!(
            r#"{{"run": {{"t_end": 5}}, "observe": {{"regimes": {{"saltation_height": {old_value}}}}}}}"#
        ));
        let as_integer = def(&format!(
            r#"{{"run": {{"t_end": 5}}, "observe": {{"regimes": {{"saltation_height": {}}}}}}}"#,
            old_value.as_f64().unwrap() as i64
        ));
        let unspelled = def(r#"{"run": {"t_end": 5}}"#);
        assert_eq!(fingerprint(&spelled), fingerprint(&unspelled));
        assert_eq!(fingerprint(&as_integer), fingerprint(&unspelled));
        // The old value hashes as the frozen file, so the job's id is the one it had when
        // that value was the default; the new default is a difference, so a new id.
        let mut s = Scenario::default();
        s.run.t_end = 5.0;
        let new_id = job_id(&s, 0);
        s.observe.regimes.as_mut().unwrap().saltation_height = old_value.as_f64().unwrap();
        assert_eq!(identity_text(&s), r#"{"run":{"t_end":5.0}}"#);
        assert_ne!(job_id(&s, 0), new_id);
        // Any other value is a difference in the fingerprint too.
        let other =
            def(r#"{"run": {"t_end": 5}, "observe": {"regimes": {"saltation_height": 3}}}"#);
        assert_ne!(fingerprint(&other), fingerprint(&unspelled));
    }

    #[test]
    fn the_default_scenario_hashes_only_its_moved_defaults() {
        let moved = r#"{"observe":{"regimes":{"saltation_height":2.0}}}"#;
        assert_eq!(identity_text(&Scenario::default()), moved);
        let mut s = Scenario::default();
        s.run.seed = 99;
        assert_eq!(identity_text(&s), moved, "the seed is not identity");
        s.observe.regimes.as_mut().unwrap().saltation_height = 1.0;
        assert_eq!(
            identity_text(&s),
            "{}",
            "the frozen defaults hash as nothing"
        );
        s.fluid.u_star = 2.5;
        assert_eq!(identity_text(&s), r#"{"fluid":{"u_star":2.5}}"#);
    }

    #[test]
    fn the_difference_keeps_the_leaves_away_from_the_frozen_defaults() {
        let frozen = json!({"a": {"x": 1, "new": 0}});
        let at_default = json!({"a": {"x": 1, "new": 0}});
        let moved = json!({"a": {"x": 1, "new": 5}});
        assert_eq!(difference(&at_default, Some(&frozen)), None);
        assert_eq!(
            difference(&moved, Some(&frozen)),
            Some(json!({"a": {"new": 5}}))
        );
        // A field the frozen defaults lack differs whatever its value.
        assert_eq!(
            difference(&json!({"b": 0}), Some(&json!({}))),
            Some(json!({"b": 0}))
        );
        // A whole value (an enum's variant, an array) differs as a whole.
        let frozen = json!({"p": "off"});
        let v = json!({"p": {"stillness": {"window": 100}}});
        assert_eq!(difference(&v, Some(&frozen)), Some(v.clone()));
    }

    #[test]
    fn the_params_hash_follows_the_identity_and_the_seed() {
        let mut s = Scenario::default();
        let h = params_hash(&s);
        s.run.seed += 1;
        assert_ne!(params_hash(&s), h, "the engine seed is part of the hash");
        s.run.seed -= 1;
        s.fluid.u_star += 1.0;
        assert_ne!(params_hash(&s), h);
        s.fluid.u_star -= 1.0;
        assert_eq!(params_hash(&s), h);
    }

    #[test]
    fn the_replica_and_the_version_enter_the_id() {
        let s = Scenario::default();
        assert_ne!(job_id(&s, 0), job_id(&s, 1));
        let v1 = sha256_hex(&format!("{}#replica=0", identity_text(&s)))[..16].to_string();
        assert_ne!(job_id(&s, 0), v1);
    }
}
