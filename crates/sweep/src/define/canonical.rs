//! Canonical JSON and hashing: the basis of job ids, parameter hashes and fingerprints.
//!
//! Owns the one byte representation that every hash in the crate is computed over (keys
//! sorted at every level, no whitespace, numbers as serde_json prints them) and the JSON
//! path helpers used to merge overrides into a scenario. It does not know what a scenario
//! or a sweep is.

use serde_json::{Map, Value};
use sha2::{Digest, Sha256};

/// Serialises `v` with object keys sorted at every level and no whitespace.
///
/// Sorting is done here, not left to serde_json's map type, so the result does not depend
/// on whether some dependency turns on serde_json's `preserve_order` feature.
pub fn to_canonical(v: &Value) -> String {
    let mut out = String::new();
    write_canonical(v, &mut out);
    out
}

fn write_canonical(v: &Value, out: &mut String) {
    match v {
        Value::Object(map) => {
            let mut keys: Vec<&String> = map.keys().collect();
            keys.sort();
            out.push('{');
            for (i, k) in keys.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String((*k).clone()).to_string());
                out.push(':');
                write_canonical(&map[k.as_str()], out);
            }
            out.push('}');
        }
        Value::Array(items) => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                write_canonical(item, out);
            }
            out.push(']');
        }
        scalar => out.push_str(&scalar.to_string()),
    }
}

/// SHA-256 digest of `bytes`.
pub fn sha256(bytes: &[u8]) -> [u8; 32] {
    Sha256::digest(bytes).into()
}

/// Lower-case hex of the whole SHA-256 digest of `text`.
pub fn sha256_hex(text: &str) -> String {
    hex(&sha256(text.as_bytes()))
}

/// Lower-case hex of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

pub use sediment_core::numerics::deep_merge;

/// Sets the value at a dotted path (`fluid.u_star`), creating objects where the path
/// passes through a missing key or `null` (so `observe.pdf.bins` works when `pdf` is off).
/// Fails only when the path runs through a non-object value.
pub fn set_path(target: &mut Value, path: &str, value: Value) -> Result<(), String> {
    let mut node = target;
    let parts: Vec<&str> = path.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("`{path}` is not a dotted field path"));
    }
    for (i, part) in parts.iter().enumerate() {
        if node.is_null() {
            *node = Value::Object(Map::new());
        }
        let Value::Object(map) = node else {
            let parent = parts[..i].join(".");
            return Err(format!(
                "`{parent}` is not an object, so `{path}` cannot be set"
            ));
        };
        if i + 1 == parts.len() {
            map.insert((*part).to_string(), value);
            return Ok(());
        }
        node = map.entry((*part).to_string()).or_insert(Value::Null);
    }
    unreachable!("a path has at least one part")
}

/// Removes the value at a dotted path if it exists.
pub fn remove_path(target: &mut Value, path: &str) {
    let mut node = target;
    let parts: Vec<&str> = path.split('.').collect();
    for part in &parts[..parts.len() - 1] {
        match node.get_mut(*part) {
            Some(next) => node = next,
            None => return,
        }
    }
    if let Value::Object(map) = node {
        map.remove(parts[parts.len() - 1]);
    }
}

/// The value at a dotted path, if present.
pub fn get_path<'a>(v: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(v, |node, part| node.get(part))
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn canonical_form_sorts_keys_at_every_level() {
        let a = json!({"b": 1, "a": {"y": [1, {"d": 2, "c": 3}], "x": null}});
        assert_eq!(
            to_canonical(&a),
            r#"{"a":{"x":null,"y":[1,{"c":3,"d":2}]},"b":1}"#
        );
    }

    #[test]
    fn canonical_floats_round_trip() {
        let v = json!({"x": 0.1 + 0.2});
        let back: Value = serde_json::from_str(&to_canonical(&v)).unwrap();
        assert_eq!(
            back["x"].as_f64().unwrap().to_bits(),
            (0.1f64 + 0.2).to_bits()
        );
    }

    #[test]
    fn deep_merge_keeps_sibling_keys() {
        let mut t = json!({"fluid": {"u_star": 1, "y0": 0.5}, "gravity": 12});
        deep_merge(&mut t, &json!({"fluid": {"u_star": 3}}));
        assert_eq!(t, json!({"fluid": {"u_star": 3, "y0": 0.5}, "gravity": 12}));
    }

    #[test]
    fn set_path_creates_objects_through_null() {
        let mut t = json!({"observe": {"pdf": null}});
        set_path(&mut t, "observe.pdf.bins", json!(10)).unwrap();
        assert_eq!(t, json!({"observe": {"pdf": {"bins": 10}}}));
        assert!(set_path(&mut t, "observe.pdf.bins.x", json!(1)).is_err());
        assert!(set_path(&mut t, "a..b", json!(1)).is_err());
    }

    #[test]
    fn remove_and_get_path() {
        let mut t = json!({"run": {"seed": 3, "t_end": 1}});
        assert_eq!(get_path(&t, "run.seed"), Some(&json!(3)));
        remove_path(&mut t, "run.seed");
        assert_eq!(t, json!({"run": {"t_end": 1}}));
        remove_path(&mut t, "no.such.path");
    }
}
