//! Job identity: the scheme that turns a scenario and a replica index into a job id, a
//! params hash and an engine seed.
//!
//! Owns the identity scheme's version and its frozen defaults (`identity_defaults.json`).
//! A job id and a params hash hash the scenario's **difference against the frozen
//! defaults**, so a knob added later at a default that reproduces the old behaviour leaves
//! every id and every hash as it was, without a serde predicate per field. The frozen
//! defaults are held equal to the engine's by a test (`the_frozen_defaults_are_the_engines`):
//! an added field asks for them to be regenerated (no id changes), a changed or removed
//! default for the version to be bumped as well (every id changes). The definition's
//! fingerprint is here too (the identity of a whole sweep); what a definition holds is
//! [`super::format`]'s.

use super::canonical::{remove_path, sha256, sha256_hex, to_canonical};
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
/// whose values change changes every fingerprint that uses it.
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
    v["base"] = Value::Object(effective_base(def));
    v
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

    #[test]
    fn the_frozen_defaults_are_the_engines() {
        let current = serde_json::to_value(Scenario::default()).unwrap();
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
             bump IDENTITY_VERSION and regenerate identity_defaults.json (see its doc)"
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
    }

    #[test]
    fn the_default_scenario_hashes_the_empty_difference() {
        assert_eq!(identity_text(&Scenario::default()), "{}");
        let mut s = Scenario::default();
        s.run.seed = 99;
        assert_eq!(identity_text(&s), "{}", "the seed is not identity");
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
