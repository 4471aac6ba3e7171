//! Property tests of the two input parsers, the scenario (`sweep single`: a scenario
//! file plus `--set` overrides) and the sweep definition, on random and mutated JSON:
//! wrong types, huge, negative and non-finite numbers, missing and extra sections.
//!
//! The claim: each input gives either a valid scenario / definition, or a one-line error
//! that names a field (or says the text is not JSON, where no field exists), printed
//! once; never a panic. Case counts are modest (CI has two cores); a failure prints the
//! shrunk input.

use proptest::prelude::*;
use proptest::test_runner::Config;
use serde_json::{json, Map, Value};
use sweep::define;
use sweep::execute::single::{build_scenario, Overrides};

/// Field paths of the default scenario (every leaf and section), for mutations that hit
/// real fields rather than only unknown ones.
fn scenario_paths() -> Vec<String> {
    fn walk(v: &Value, prefix: &str, out: &mut Vec<String>) {
        if let Value::Object(m) = v {
            for (k, child) in m {
                let p = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                out.push(p.clone());
                walk(child, &p, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(
        &serde_json::to_value(sediment_core::Scenario::default()).unwrap(),
        "",
        &mut out,
    );
    out
}

/// Numbers that break naive code: huge, tiny, negative, zero, integral and not.
fn nasty_number() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(json!(0)),
        Just(json!(-1)),
        Just(json!(1e308)),
        Just(json!(-1e308)),
        Just(json!(5e-324)),
        Just(json!(u64::MAX)),
        Just(json!(i64::MIN)),
        Just(json!(4294967296u64)),
        (-1e6f64..1e6).prop_map(|x| json!(x)),
        (0u64..5).prop_map(|x| json!(x)),
    ]
}

/// Any JSON value, nasty numbers and strings that look like non-finite numbers included.
fn any_json() -> impl Strategy<Value = Value> {
    let leaf = prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        nasty_number(),
        prop_oneof![
            Just("NaN".to_string()),
            Just("inf".to_string()),
            Just("-inf".to_string()),
            Just("1e400".to_string()),
            Just("log".to_string()),
            "[a-z_]{0,8}",
        ]
        .prop_map(Value::String),
    ];
    leaf.prop_recursive(3, 16, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
            prop::collection::btree_map("[a-z_]{1,6}", inner, 0..4)
                .prop_map(|m| Value::Object(m.into_iter().collect::<Map<_, _>>())),
        ]
    })
}

/// One change to a JSON document at a dotted path.
#[derive(Debug, Clone)]
enum Mutation {
    Set(String, Value),
    Remove(String),
}

fn apply(v: &mut Value, m: &Mutation) {
    let (path, value) = match m {
        Mutation::Set(p, x) => (p, Some(x.clone())),
        Mutation::Remove(p) => (p, None),
    };
    let parts: Vec<&str> = path.split('.').collect();
    let mut node = v;
    for part in &parts[..parts.len() - 1] {
        match node.get_mut(*part) {
            Some(child) if child.is_object() => node = child,
            _ => return,
        }
    }
    if let Value::Object(map) = node {
        let last = parts[parts.len() - 1].to_string();
        match value {
            Some(x) => {
                map.insert(last, x);
            }
            None => {
                map.remove(&last);
            }
        }
    }
}

fn mutation(paths: Vec<String>) -> impl Strategy<Value = Mutation> {
    let known = prop::sample::select(paths);
    prop_oneof![
        3 => (known.clone(), any_json()).prop_map(|(p, v)| Mutation::Set(p, v)),
        1 => known.prop_map(Mutation::Remove),
        1 => ("[a-z]{1,5}(\\.[a-z_]{1,6}){0,2}", any_json()).prop_map(|(p, v)| Mutation::Set(p, v)),
    ]
}

/// The error contract: one line, naming a field (or saying the text is not JSON), and no
/// part of the message repeated (`… at line 1 column 3: … at line 1 column 3`).
fn assert_good_error(msg: &str) {
    assert!(!msg.contains('\n'), "more than one line: {msg}");
    assert!(
        msg.contains("field `") || msg.contains("not valid: ") || msg.contains("--set"),
        "names no field: {msg}"
    );
    let parts: Vec<&str> = msg.split(": ").filter(|p| p.len() >= 12).collect();
    for (i, p) in parts.iter().enumerate() {
        assert!(!parts[i + 1..].contains(p), "`{p}` printed twice: {msg}");
    }
}

fn scenario_result(file: Option<&Value>, sets: Vec<String>) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!("sweep-props-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = file.map(|v| {
        let p = dir.join(format!("s{}.json", rand_name()));
        std::fs::write(&p, v.to_string()).unwrap();
        p
    });
    let o = Overrides {
        file: file.clone(),
        sets,
        ..Overrides::default()
    };
    let r = build_scenario(&o);
    if let Some(p) = file {
        let _ = std::fs::remove_file(p);
    }
    match r {
        Ok(s) => {
            s.validate()
                .expect("build_scenario returned an invalid scenario");
            Ok(())
        }
        Err(e) => Err(format!("{e:#}")),
    }
}

fn rand_name() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static N: AtomicU64 = AtomicU64::new(0);
    N.fetch_add(1, Ordering::Relaxed)
}

/// `--set` arguments: a real or made-up path, and a value text as a user would type it.
fn set_arg(paths: Vec<String>) -> impl Strategy<Value = String> {
    let path = prop_oneof![
        3 => prop::sample::select(paths),
        1 => "[a-z._]{0,10}",
    ];
    let value = prop_oneof![
        any_json().prop_map(|v| v.to_string()),
        Just("NaN".to_string()),
        Just("-inf".to_string()),
        Just("1e400".to_string()),
        Just("".to_string()),
        "[ -~]{0,8}",
    ];
    prop_oneof![
        9 => (path, value).prop_map(|(p, v)| format!("{p}={v}")),
        1 => "[a-z.]{0,10}",
    ]
}

proptest! {
    #![proptest_config(Config { cases: 192, ..Config::default() })]

    #[test]
    fn a_mutated_scenario_file_is_valid_or_a_one_line_field_error(
        muts in prop::collection::vec(mutation(scenario_paths()), 1..4)
    ) {
        let mut v = serde_json::to_value(sediment_core::Scenario::default()).unwrap();
        for m in &muts {
            apply(&mut v, m);
        }
        if let Err(msg) = scenario_result(Some(&v), Vec::new()) {
            assert_good_error(&msg);
        }
    }

    #[test]
    fn a_random_scenario_file_is_valid_or_a_one_line_field_error(v in any_json()) {
        if let Err(msg) = scenario_result(Some(&v), Vec::new()) {
            // A file that is not one object is refused by name of the file, not a field.
            if !v.is_object() {
                prop_assert!(msg.contains("one JSON object"), "{}", msg);
            } else {
                assert_good_error(&msg);
            }
        }
    }

    #[test]
    fn set_overrides_are_valid_or_a_one_line_field_error(
        sets in prop::collection::vec(set_arg(scenario_paths()), 1..4)
    ) {
        if let Err(msg) = scenario_result(None, sets) {
            assert_good_error(&msg);
        }
    }
}

/// A small valid definition; mutations start from it.
fn base_definition() -> Value {
    json!({
        "name": "p",
        "seed": 3,
        "seeds": 2,
        "checkpoint_seconds": 10,
        "base": {"box": {"width": 16}, "run": {"t_end": 1}},
        "profiles": {
            "log": {"u_star": [2, 4], "base": {"collision": {"t_c": 1e-4}}},
            "parabolic": {"u_star": [0.5]}
        },
        "vary": {"grains.large_fraction": [0, 0.5]}
    })
}

fn definition_paths() -> Vec<String> {
    [
        "name",
        "description",
        "seed",
        "seeds",
        "checkpoint_seconds",
        "base",
        "base.box",
        "base.box.width",
        "base.fluid.u_star",
        "base.run.t_end",
        "base.nope",
        "profiles",
        "profiles.log",
        "profiles.log.u_star",
        "profiles.log.base",
        "profiles.log.base.collision.t_c",
        "profiles.parabolic.u_star",
        "profiles.other",
        "vary",
        "vary.grains.large_fraction",
        "vary.box.width",
        "extra",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn definition_result(text: &str) -> Result<(), String> {
    match define::parse(text) {
        Ok(e) => {
            assert!(!e.jobs.is_empty() && e.jobs.len() <= define::MAX_JOBS);
            for j in &e.jobs {
                j.scenario.validate().expect("an expanded job is valid");
            }
            Ok(())
        }
        Err(e) => Err(format!("{:#}", anyhow::Error::from(e))),
    }
}

proptest! {
    #![proptest_config(Config { cases: 128, ..Config::default() })]

    #[test]
    fn a_mutated_definition_is_valid_or_a_one_line_field_error(
        muts in prop::collection::vec(mutation(definition_paths()), 1..4)
    ) {
        let mut v = base_definition();
        for m in &muts {
            apply(&mut v, m);
        }
        if let Err(msg) = definition_result(&v.to_string()) {
            assert_good_error(&msg);
        }
    }

    #[test]
    fn a_random_or_truncated_definition_is_a_one_line_error(
        v in any_json(), cut in 0usize..200
    ) {
        if let Err(msg) = definition_result(&v.to_string()) {
            assert_good_error(&msg);
        }
        let text = base_definition().to_string();
        let cut = cut.min(text.len());
        if let Err(msg) = definition_result(&text[..cut]) {
            assert_good_error(&msg);
        }
    }
}
