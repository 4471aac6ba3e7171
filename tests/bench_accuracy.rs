//! `sweep bench accuracy` end to end on its hidden seconds-long budget (`--tiny`: a small
//! box, 2 t0, t_c >= 1e-4): the JSON has the documented schema with sane values, the files
//! are written, and everything but the times is the same on one thread and on two.

#[path = "support.rs"]
mod support;
use serde_json::Value;
use support::*;

const ROW_FIELDS: [&str; 8] = [
    "scene",
    "knob",
    "value",
    "wall_seconds",
    "q_sat",
    "q_sat_bias_rel",
    "q_sat_stat_err_rel",
    "pdf_distance",
];

const DEFAULTS_FIELDS: [&str; 4] = [
    "speedup_vs_reference",
    "q_sat_bias_rel",
    "q_sat_stat_err_rel",
    "sim_time_per_wall_second",
];

/// Fields that are times, or follow from them.
const TIMED: [&str; 12] = [
    "wall_seconds",
    "cpu_seconds",
    "wall_seconds_per_sim_time",
    "cpu_seconds_per_sim_time",
    "sim_time_per_wall_second",
    "speedup_vs_reference",
    "speedup_vs_reference_cpu",
    "meets_speedup_target",
    "meets_speed_target",
    "pareto",
    "run_seconds",
    "run_cpu_seconds",
];

fn bench(out: &std::path::Path, threads: &str) -> Value {
    let text = ok(sweep()
        .args([
            "bench",
            "accuracy",
            "--tiny",
            "--json",
            "--threads",
            threads,
        ])
        .arg("--out")
        .arg(out));
    serde_json::from_str(&text).expect("stdout is one JSON object")
}

fn finite(v: &Value, what: &str) -> f64 {
    let x = v
        .as_f64()
        .unwrap_or_else(|| panic!("{what} is not a number: {v}"));
    assert!(x.is_finite(), "{what} = {x}");
    x
}

/// The report without anything that depends on the clock.
fn untimed(mut v: Value) -> Value {
    fn strip(v: &mut Value) {
        match v {
            Value::Object(m) => {
                for k in TIMED {
                    m.remove(k);
                }
                for k in ["elapsed_seconds", "core_share", "threads"] {
                    m.remove(k);
                }
                m.values_mut().for_each(strip);
            }
            Value::Array(a) => a.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut v);
    v
}

#[test]
fn tiny_accuracy_benchmark_reports_the_documented_schema_and_is_deterministic() {
    let d = scratch("bench-accuracy");
    let two = bench(&d.join("two"), "2");

    let rows = two["rows"].as_array().expect("rows is a list");
    assert!(rows.len() > 20, "{} rows", rows.len());
    let scenes: Vec<&str> = two["scenes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(scenes.len(), 5, "{scenes:?}");
    for r in rows {
        for f in ROW_FIELDS {
            assert!(r.get(f).is_some(), "row lacks {f}: {r}");
        }
        assert!(finite(&r["wall_seconds"], "wall_seconds") > 0.0, "{r}");
        finite(&r["q_sat"], "q_sat");
        finite(&r["q_sat_bias_rel"], "q_sat_bias_rel");
        assert!(finite(&r["q_sat_stat_err_rel"], "q_sat_stat_err_rel") >= 0.0);
        let l1 = finite(&r["pdf_distance"], "pdf_distance");
        assert!((0.0..=2.0 + 1e-12).contains(&l1), "pdf_distance {l1}");
        if r["knob"] == "reference" {
            assert_eq!(r["q_sat_bias_rel"], 0.0, "{r}");
            assert_eq!(r["pdf_distance"], 0.0, "{r}");
        }
    }
    for knob in [
        "dt_drag_strang",
        "dt_drag_lie",
        "t_c",
        "sleep",
        "t_end",
        "seeds",
    ] {
        assert!(rows.iter().any(|r| r["knob"] == knob), "no {knob} rows");
    }
    let defaults = two["defaults"].as_object().expect("defaults is an object");
    for s in &scenes {
        let d = defaults
            .get(*s)
            .unwrap_or_else(|| panic!("no defaults for {s}"));
        for f in DEFAULTS_FIELDS {
            finite(&d[f], f);
        }
        assert!(finite(&d["speedup_vs_reference"], "speedup") > 0.0);
        assert!(finite(&d["sim_time_per_wall_second"], "speed") > 0.0);
    }

    let files = files(&d.join("two"));
    for f in ["accuracy.json", "accuracy.txt"] {
        assert!(files.contains(&f.to_string()), "{files:?}");
    }
    for s in &scenes {
        for ext in ["svg", "png"] {
            let name = format!("pareto_{s}.{ext}");
            assert!(files.contains(&name), "missing {name} in {files:?}");
        }
    }
    let saved: Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("two/accuracy.json")).unwrap())
            .unwrap();
    assert_eq!(saved["rows"], two["rows"]);

    let one = bench(&d.join("one"), "1");
    assert_eq!(untimed(one), untimed(two));
}

#[test]
fn bench_without_a_subcommand_is_still_the_speed_benchmark() {
    let help = ok(sweep().args(["bench", "--help"]));
    assert!(
        help.contains("accuracy") && help.contains("--quick"),
        "{help}"
    );
    let out = run(sweep().args(["bench", "--quick", "accuracy"]));
    assert!(
        !out.status.success(),
        "flags before the subcommand are refused"
    );
}
