//! Grid expansion: job ids are stable when points are added, and engine seeds are derived
//! from the sweep seed and the id exactly as docs/sweep.md specifies; every definition in
//! `sweeps/` expands.

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha20Rng;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use sweep::define::{self, SweepJob};

fn def(log_u: &str, parabolic_u: &str, seeds: u32, vary: &str) -> String {
    format!(
        r#"{{"name": "g", "seed": 99, "seeds": {seeds}, {vary}
            "base": {{"box": {{"width": 8}}, "run": {{"t_end": 5}}}},
            "profiles": {{"log": {{"u_star": {log_u}}}, "parabolic": {{"u_star": {parabolic_u}}}}}}}"#
    )
}

fn ids(text: &str) -> BTreeMap<String, (String, f64, u32, u64, String)> {
    define::parse(text)
        .unwrap()
        .jobs
        .into_iter()
        .map(|j: SweepJob| {
            let key = j.label();
            (
                key,
                (j.id, j.u_star, j.seed_index, j.engine_seed, j.params_hash),
            )
        })
        .collect()
}

fn assert_subset(small: &str, big: &str) {
    let a = ids(small);
    let b = ids(big);
    assert!(b.len() > a.len());
    for (label, v) in &a {
        assert_eq!(
            b.get(label),
            Some(v),
            "job {label} changed when points were added"
        );
    }
}

#[test]
fn ids_are_stable_when_u_star_points_are_added() {
    assert_subset(
        &def("[2, 4]", "[0.5]", 2, ""),
        &def("[1, 2, 3, 4, 30]", "[0.5, 0.05]", 2, ""),
    );
}

#[test]
fn ids_are_stable_when_seeds_are_added() {
    assert_subset(
        &def("[2, 4]", "[0.5]", 2, ""),
        &def("[2, 4]", "[0.5]", 5, ""),
    );
}

#[test]
fn ids_are_stable_when_a_vary_value_is_added() {
    assert_subset(
        &def(
            "[2]",
            "[0.5]",
            1,
            r#""vary": {"collision.restitution": [0.4]},"#,
        ),
        &def(
            "[2]",
            "[0.5]",
            1,
            r#""vary": {"collision.restitution": [0.4, 0.8]},"#,
        ),
    );
}

#[test]
fn expansion_is_deterministic() {
    let text = def("[2, 4]", "[0.5]", 3, "");
    assert_eq!(define::parse(&text).unwrap(), define::parse(&text).unwrap());
}

#[test]
fn ids_are_distinct_and_sixteen_hex_digits() {
    let e = define::parse(&def("[2, 4]", "[0.5]", 3, "")).unwrap();
    let mut seen = std::collections::BTreeSet::new();
    for j in &e.jobs {
        assert_eq!(j.id.len(), 16);
        assert!(j.id.chars().all(|c| c.is_ascii_hexdigit()));
        assert!(seen.insert(j.id.clone()));
    }
}

#[test]
fn engine_seed_is_first_chacha_word_of_sha256_of_sweep_seed_and_id() {
    let e = define::parse(&def("[2, 4]", "[0.5]", 2, "")).unwrap();
    let mut seeds = std::collections::BTreeSet::new();
    for j in &e.jobs {
        let mut h = Sha256::new();
        h.update(99u64.to_le_bytes());
        h.update(j.id.as_bytes());
        let expect = ChaCha20Rng::from_seed(h.finalize().into()).next_u64();
        assert_eq!(j.engine_seed, expect);
        assert_eq!(j.scenario.run.seed, expect);
        seeds.insert(expect);
    }
    assert_eq!(seeds.len(), e.jobs.len(), "replicas get distinct seeds");
}

#[test]
fn changing_the_sweep_seed_changes_engine_seeds_but_not_ids() {
    let a = define::parse(&def("[2]", "[0.5]", 2, "")).unwrap();
    let b = define::parse(&def("[2]", "[0.5]", 2, "").replace(r#""seed": 99"#, r#""seed": 100"#))
        .unwrap();
    for (x, y) in a.jobs.iter().zip(&b.jobs) {
        assert_eq!(x.id, y.id);
        assert_ne!(x.engine_seed, y.engine_seed);
        assert_ne!(x.params_hash, y.params_hash);
    }
    assert_ne!(a.fingerprint, b.fingerprint);
}

#[test]
fn id_ignores_how_a_number_is_written() {
    let a = define::parse(&def("[2]", "[0.5]", 1, "")).unwrap();
    let b = define::parse(&def("[2.0]", "[0.50]", 1, "")).unwrap();
    assert_eq!(a.jobs, b.jobs);
}

#[test]
fn every_shipped_definition_expands() {
    // A definition in sweeps/ that no longer parses or validates (a field renamed in the
    // engine, a value out of range) would otherwise be found only when someone runs it.
    // sweeps/bench/ holds the benchmark studies' definitions, one per BENCHMARKS section.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps");
    let mut names = Vec::new();
    let entries = std::fs::read_dir(&dir)
        .unwrap()
        .chain(std::fs::read_dir(dir.join("bench")).unwrap());
    for entry in entries {
        let path = entry.unwrap().path();
        if path.extension() != Some("json".as_ref()) {
            continue;
        }
        let e = define::read_definition(&path)
            .unwrap_or_else(|err| panic!("{}: {err}", path.display()));
        assert!(!e.jobs.is_empty(), "{}: no jobs", path.display());
        let stem = path.file_stem().unwrap().to_str().unwrap().to_string();
        assert_eq!(
            e.def.name,
            stem,
            "{}: name differs from the file name",
            path.display()
        );
        names.push(stem);
    }
    for shipped in [
        "quick",
        "log",
        "parabolic",
        "sleeping-log-floor",
        "tc-time-fine",
    ] {
        assert!(
            names.iter().any(|n| n == shipped),
            "sweeps/{shipped}.json missing"
        );
    }
}

/// Every leaf of a JSON object as (dotted path, value).
fn leaves(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, serde_json::Value)>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let path = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                leaves(&path, x, out);
            }
        }
        _ => out.push((prefix.to_string(), v.clone())),
    }
}

#[test]
fn no_shipped_definition_spells_out_what_its_numerics_preset_holds() {
    // The preset is the one home of the shipped numerics (t_c today): a definition that
    // copies a value the preset holds would keep it when the preset changes.
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension() != Some("json".as_ref()) {
            continue;
        }
        let e = define::read_definition(&path).unwrap();
        let mut held = Vec::new();
        leaves("", &e.def.numerics.overrides(), &mut held);
        let mut written = Vec::new();
        leaves(
            "",
            &serde_json::Value::Object(e.def.base.clone()),
            &mut written,
        );
        for grid in e.def.profiles.values() {
            leaves(
                "",
                &serde_json::Value::Object(grid.base.clone()),
                &mut written,
            );
        }
        for (p, v) in &written {
            assert!(
                !held.iter().any(|(hp, hv)| hp == p && hv == v),
                "{}: `{p}` = {v} is what the `{}` numerics preset holds: leave it to the preset",
                path.display(),
                e.def.numerics
            );
        }
    }
}

#[test]
fn a_value_left_to_the_preset_gives_the_jobs_and_fingerprint_of_one_spelled_out() {
    let spelled = r#"{"name": "p", "seed": 1, "seeds": 2,
        "base": {"collision": {"t_c": 1e-5}, "run": {"t_end": 3}},
        "profiles": {"log": {"u_star": [1, 2]}}}"#;
    let left = r#"{"name": "p", "seed": 1, "seeds": 2, "numerics": "production",
        "base": {"run": {"t_end": 3}},
        "profiles": {"log": {"u_star": [1, 2]}}}"#;
    let (a, b) = (
        define::parse(spelled).unwrap(),
        define::parse(left).unwrap(),
    );
    assert_eq!(a.fingerprint, b.fingerprint);
    assert_eq!(ids(spelled), ids(left));
    assert!(b.jobs.iter().all(|j| j.scenario.collision.t_c == 1e-5));
    // The model preset is docs/model.md's t_c, and another preset is another sweep.
    let model = left.replace("production", "model");
    let c = define::parse(&model).unwrap();
    assert!(c.jobs.iter().all(|j| j.scenario.collision.t_c == 1e-6));
    assert_ne!(c.fingerprint, b.fingerprint);
    let job_ids =
        |e: &define::Expanded| -> Vec<String> { e.jobs.iter().map(|j| j.id.clone()).collect() };
    assert!(job_ids(&c).iter().all(|id| !job_ids(&b).contains(id)));
    // An explicit field wins over the preset.
    let explicit = left.replace(
        r#""run": {"t_end": 3}"#,
        r#""run": {"t_end": 3}, "collision": {"t_c": 1e-4}"#,
    );
    let d = define::parse(&explicit).unwrap();
    assert!(d.jobs.iter().all(|j| j.scenario.collision.t_c == 1e-4));
}
