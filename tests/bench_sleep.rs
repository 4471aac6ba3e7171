//! `sweep bench sleep` end to end, reduced forms: the issue's JSON schema against the
//! committed converged reference, and the speed table's rows.

#[path = "support.rs"]
mod support;
use serde_json::Value;
use support::*;

fn number(v: &Value, field: &str) -> f64 {
    v[field]
        .as_f64()
        .unwrap_or_else(|| panic!("{field} is not a number: {v}"))
}

/// `--reference` flags naming the committed converged reference.
fn committed_reference() -> Vec<String> {
    ["reference-moving", "reference-rest"]
        .iter()
        .flat_map(|d| {
            let dir = repo_root().join("results").join(d);
            ["--reference".to_string(), dir.display().to_string()]
        })
        .collect()
}

#[test]
fn bench_sleep_reports_the_issue_schema_for_one_point() {
    let out = ok(sweep()
        .args([
            "bench", "sleep", "--only", "log:2", "--seeds", "2", "--t-end", "0.3", "--window",
            "10", "--json",
        ])
        .args(committed_reference()));
    let v: Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(
        v["default_on"].as_bool(),
        Some(
            sediment_core::Numerics::default()
                .scenario()
                .sleep
                .enabled()
        )
    );
    assert_eq!(v["criterion"], "stillness");
    assert_eq!(number(&v, "sync_points"), 10.0);
    let points = v["points"].as_array().expect("points");
    assert_eq!(points.len(), 1, "{v}");
    let p = &points[0];
    assert_eq!(p["profile"], "log");
    assert_eq!(number(p, "u_star"), 2.0);
    for f in ["cpu_per_t0_off", "cpu_per_t0_on"] {
        assert!(number(p, f) > 0.0, "{f}: {p}");
    }
    for f in ["q_off", "q_on"] {
        assert!(number(p, f).is_finite(), "{f}: {p}");
    }
    for f in ["q_off_sem", "q_on_sem"] {
        assert!(number(p, f) >= 0.0, "{f}: {p}");
    }
    let asleep = number(p, "asleep_fraction");
    assert!((0.0..=1.0).contains(&asleep), "{p}");
    // The scheme on is the production preset, judged against the model's committed runs.
    let production = sediment_core::Numerics::Production.scenario();
    assert_eq!(
        number(&v, "elastic_speed"),
        production.collision.elastic_speed
    );
    assert_eq!(v["reference"].as_array().map(Vec::len), Some(2), "{v}");
    // sweeps/reference-moving.json runs 5 seeds on the log profile.
    assert_eq!(number(p, "reference_seeds"), 5.0, "{p}");
    assert_eq!(p["reference_error"], "seed scatter");
    let (q_ref, err) = (number(p, "q_reference"), number(p, "q_reference_err"));
    assert!(
        q_ref > 5.0 && err > 0.0,
        "the model's q_sat at log u* = 2: {p}"
    );
    let expected = (number(p, "q_on") - q_ref) / number(p, "q_on_sem").hypot(err);
    assert!(
        (number(p, "bias_sigmas_reference") - expected).abs() < 1e-9,
        "{p}"
    );
}

#[test]
fn bench_sleep_without_its_reference_names_the_missing_summary() {
    let missing = scratch("no-reference");
    let err = fails(sweep().args([
        "bench",
        "sleep",
        "--only",
        "log:2",
        "--seeds",
        "2",
        "--t-end",
        "0.1",
        "--reference",
        missing.to_str().unwrap(),
    ]));
    assert!(
        err.contains("reading the converged reference") && err.contains("summary.h5"),
        "{err}"
    );
}

#[test]
fn bench_sleep_rejects_bad_flags_naming_them() {
    let err = fails(sweep().args(["bench", "sleep", "--speed-table", "--displacement", "0"]));
    assert!(err.contains("--displacement must be > 0"), "{err}");
    let err = fails(sweep().args(["bench", "sleep", "--only", "log:7"]));
    assert!(err.contains("--only log:7"), "{err}");
    let err = fails(sweep().args(["bench", "sleep", "--speed-table", "--only", "log:7"]));
    assert!(
        err.contains("--only log:7: not one of the points (log:1, log:1.5"),
        "{err}"
    );
    let err = fails(sweep().args(["bench", "sleep", "--wake-speed", "0"]));
    assert!(err.contains("--wake-speed must be > 0"), "{err}");
    let err = fails(sweep().args(["bench", "sleep", "--window", "0"]));
    assert!(err.contains("--window must be >= 1"), "{err}");
    let err = fails(sweep().args(["bench", "sleep", "--bounce-speed=-1"]));
    assert!(err.contains("--bounce-speed must be >= 0"), "{err}");
}

#[test]
fn bench_sleep_speed_table_runs_only_the_named_point_under_both_drag_laws() {
    let out = ok(sweep().args([
        "bench",
        "sleep",
        "--speed-table",
        "--quick",
        "--only",
        "log:10",
        "--wake-speed",
        "0.2",
        "--bounce-speed",
        "0.01",
        "--json",
    ]));
    let v: Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(number(&v, "wake_speed"), 0.2);
    assert_eq!(v["still_contacts"], true);
    assert_eq!(number(&v, "bounce_speed"), 0.01);
    let rows = v["speed_table"].as_array().expect("speed_table");
    let laws: Vec<&str> = rows
        .iter()
        .map(|r| r["drag_law"].as_str().unwrap())
        .collect();
    assert_eq!(laws, ["quadratic", "linear"], "{v}");
    for r in rows {
        assert_eq!(number(r, "u_star"), 10.0);
        assert!(number(r, "on_over_off") > 0.0, "{r}");
    }
}
