//! `sweep diagnose` end to end: every diagnostic's `--help` lists its flags, a short run on
//! a small bed (L = 8, two layers: 30 grains) reports figures that add up, and a bad flag
//! is a one-line error naming it.

#[path = "support.rs"]
mod support;
use serde_json::Value;
use support::*;

/// The small bed every run here uses.
const SMALL: [&str; 4] = ["--set", "box.width=8", "--set", "grains.init.layers=2"];

/// Runs `sweep diagnose ARGS... --json` on the small bed and parses its one JSON object.
fn diagnose(args: &[&str]) -> Value {
    let out = ok(sweep().arg("diagnose").args(args).args(SMALL).arg("--json"));
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("not one JSON object ({e}):\n{out}"))
}

fn num(v: &Value, field: &str) -> f64 {
    v[field]
        .as_f64()
        .unwrap_or_else(|| panic!("{field} is not a number: {v}"))
}

fn list<'a>(v: &'a Value, field: &str) -> &'a Vec<Value> {
    v[field]
        .as_array()
        .unwrap_or_else(|| panic!("{field} is not a list: {v}"))
}

fn sum(items: &[Value], field: &str) -> f64 {
    items.iter().map(|x| num(x, field)).sum()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn every_diagnostic_is_listed_and_its_help_names_its_flags() {
    let top = ok(sweep().args(["diagnose", "--help"]));
    for sub in ["events", "awake", "churn", "stop", "observers"] {
        assert!(top.contains(sub), "{sub} missing from:\n{top}");
    }
    let cases: [(&[&str], &[&str]); 7] = [
        (&["events"], &["--warmup", "--window"]),
        (&["awake"], &["--t-end", "--every"]),
        (
            &["churn"],
            &[
                "--t-end",
                "--wake-speed",
                "--no-sleep",
                "--settle",
                "--every",
            ],
        ),
        (
            &["stop"],
            &["--t-max", "--seeds", "--target-rel-err", "--min-steady"],
        ),
        (&["observers", "summary"], &["--t-end"]),
        (
            &["observers", "cost"],
            &["--warmup", "--window", "--repeats"],
        ),
        (&["observers", "segregation"], &["--t-end", "--seeds"]),
    ];
    for (sub, flags) in cases {
        let help = ok(sweep().arg("diagnose").args(sub).arg("--help"));
        let scene = [
            "--numerics",
            "--scenario",
            "--profile",
            "--u-star",
            "--seed",
            "--set",
            "--json",
        ];
        for flag in flags.iter().chain(&scene) {
            assert!(help.contains(flag), "{sub:?} --help lacks {flag}:\n{help}");
        }
    }
    assert!(ok(sweep().arg("--help")).contains("diagnose"));
}

#[test]
fn events_shares_add_up_and_the_flux_readings_agree() {
    let v = diagnose(&[
        "events", "--u-star", "10", "--warmup", "0.5", "--window", "0.5",
    ]);
    assert_eq!(num(&v, "n_grains"), 30.0, "{v}");
    assert!(close(num(&v, "window"), 0.5, 1e-9), "{v}");
    for f in [
        "cpu_per_t0",
        "events_per_t0",
        "pairs_per_t0",
        "plate_per_t0",
    ] {
        assert!(num(&v, f) > 0.0, "{f}: {v}");
    }
    assert!(num(&v, "pairs_per_t0") + num(&v, "plate_per_t0") <= num(&v, "events_per_t0"));
    let bins = list(&v, "bins");
    assert_eq!(bins.len(), 16);
    assert!(close(sum(bins, "event_share"), 1.0, 1e-9), "{v}");
    assert_eq!(sum(bins, "grains"), 30.0, "every grain starts in one bin");
    assert!(bins.iter().all(|b| num(b, "still") <= num(b, "grains")));
    // The observer's interval means over the window are the displacements again (grains
    // wrapping round the 8 l0 box included: saltating grains cross it in the window), and
    // Σ q by height is the flux before the kicks.
    let f = &v["flux"];
    assert_eq!(num(f, "observer_samples"), 5.0, "{f}");
    let (d, o, k) = (
        num(f, "from_displacements"),
        num(f, "observer"),
        num(f, "before_kicks"),
    );
    assert!(o > 1.0 && close(d, o, 1e-9), "{f}");
    assert!(close(sum(bins, "q"), k, 1e-9), "{f}");
    assert!(num(f, "mid_interval").is_finite(), "{f}");
}

#[test]
fn awake_intervals_account_for_every_sleep_and_list_the_awake_grains() {
    let v = diagnose(&[
        "awake",
        "--numerics",
        "production",
        "--u-star",
        "0",
        "--t-end",
        "2.5",
        "--every",
        "1",
    ]);
    let n = num(&v, "n_grains");
    let intervals = list(&v, "intervals");
    let t: Vec<f64> = intervals.iter().map(|i| num(i, "t")).collect();
    assert_eq!(t.len(), 3, "{t:?}");
    assert!(close(t[0], 1.0, 1e-9) && close(t[2], 2.5, 1e-9), "{t:?}");
    // Every grain starts awake: the sleeps minus the wakes so far are the sleepers.
    let mut asleep = 0.0;
    for i in intervals {
        asleep += num(i, "falls_asleep") - num(i, "wakes");
        assert_eq!(num(i, "awake"), n - asleep, "{i}");
        assert!(list(i, "busiest").len() <= 4);
    }
    assert!(asleep > 0.0, "a still bed with no fluid falls asleep: {v}");
    let awake = list(&v, "awake_grains");
    assert_eq!(awake.len() as f64, n - asleep);
    for g in awake {
        for nb in list(g, "neighbours") {
            assert!(num(nb, "gap") < 0.05, "{nb}");
        }
    }
}

#[test]
fn churn_bands_hold_every_grain_and_the_age_shares_sum_to_one() {
    let run = |extra: &[&str]| {
        let args = [
            &["churn", "--u-star", "2", "--t-end", "2", "--settle", "1"],
            extra,
        ]
        .concat();
        diagnose(&args)
    };
    let v = run(&[]);
    assert_eq!(v["sleeping"], true);
    let n = num(&v, "n_grains");
    let intervals = list(&v, "intervals");
    assert_eq!(intervals.len(), 4, "every 0.5 t0 of 2");
    let mut asleep = 0.0;
    for i in intervals {
        asleep += num(i, "falls_asleep") - num(i, "wakes");
        assert_eq!(num(i, "asleep"), asleep, "{i}");
        assert!(num(i, "events_per_t0") >= 0.0);
    }
    assert!(close(num(&v, "settled_time"), 1.0, 1e-6), "{v}");
    let bands = list(&v, "bands");
    assert!(close(sum(bands, "grains"), n, 1e-9), "{v}");
    let awake = num(&v["touching_no_sleeper"], "grains") + num(&v["touching_a_sleeper"], "grains");
    assert!(close(awake, sum(bands, "awake"), 1e-9), "{v}");
    let ages: Vec<f64> = list(&v, "by_age")
        .iter()
        .map(|a| a.as_f64().unwrap())
        .collect();
    assert!(close(ages.iter().sum(), 1.0, 1e-9), "{ages:?}");
    assert!(num(&v, "contacts") > 0.0);

    let off = run(&["--no-sleep"]);
    assert_eq!(off["sleeping"], false);
    assert!(
        list(&off, "intervals")
            .iter()
            .all(|i| num(i, "asleep") == 0.0),
        "{off}"
    );
}

#[test]
fn stop_runs_are_prefixes_and_the_summary_is_over_the_seeds() {
    let v = diagnose(&[
        "stop",
        "--t-max",
        "4",
        "--seeds",
        "2",
        "--seed",
        "3",
        "--min-steady",
        "1",
        "--target-rel-err",
        "0.5",
    ]);
    assert_eq!(num(&v, "min_steady"), 1.0);
    assert_eq!(num(&v, "target_rel_err"), 0.5);
    let runs = list(&v, "runs");
    let seeds: Vec<f64> = runs.iter().map(|r| num(r, "seed")).collect();
    assert_eq!(seeds, [3.0, 4.0]);
    for r in runs {
        assert!(
            num(r, "t_stop") <= 4.0 + 1e-9 && num(r, "t_stop") > 0.0,
            "{r}"
        );
        assert!(num(r, "q_fixed") > 0.0 && num(r, "q_stop") > 0.0, "{r}");
    }
    let s = &v["summary"];
    let mean_q = (num(&runs[0], "q_fixed") + num(&runs[1], "q_fixed")) / 2.0;
    assert!(close(num(&s["q_fixed"], "mean"), mean_q, 1e-12), "{s}");
    assert_eq!(num(&s["q_fixed"], "n"), 2.0);
    let saved = num(s, "simulated_saved");
    assert!((0.0..1.0).contains(&saved), "{s}");
    assert!(
        close(saved, 1.0 - num(s, "mean_t_stop") / 4.0, 1e-12),
        "{s}"
    );
}

#[test]
fn observers_summary_splits_the_flux_exactly() {
    let v = diagnose(&["observers", "summary", "--t-end", "3"]);
    assert!(num(&v, "split_residual") < 1e-9, "{v}");
    let q = num(&v["q_sat"], "mean");
    let parts = num(&v["q_creep_sat"], "mean") + num(&v["q_saltation_sat"], "mean");
    assert!(q > 0.0 && close(parts, q, 0.1), "{v}");
    let fr: Vec<f64> = list(&v, "fractions")
        .iter()
        .map(|a| a.as_f64().unwrap())
        .collect();
    assert!(close(fr.iter().sum(), 1.0, 1e-9), "{fr:?}");
    assert!(num(&v, "bed_surface") > 0.0);
}

#[test]
fn observers_cost_and_segregation_report_every_run() {
    let v = diagnose(&[
        "observers",
        "cost",
        "--warmup",
        "0.2",
        "--window",
        "0.3",
        "--repeats",
        "2",
    ]);
    for side in ["on", "off"] {
        let runs = list(&v, side);
        assert_eq!(runs.len(), 2, "{v}");
        assert!(runs.iter().all(|r| r.as_f64().unwrap() > 0.0), "{v}");
    }
    assert!(close(
        num(&v, "ratio"),
        num(&v, "median_on") / num(&v, "median_off"),
        1e-12
    ));

    let v = diagnose(&["observers", "segregation", "--t-end", "2", "--seeds", "2"]);
    let seeds = list(&v, "seeds");
    assert_eq!(seeds.len(), 2);
    assert_eq!(num(&v["start"], "n"), 2.0);
    let mean_start = (num(&seeds[0], "start") + num(&seeds[1], "start")) / 2.0;
    assert!(close(num(&v["start"], "mean"), mean_start, 1e-12), "{v}");
    assert!(
        seeds.iter().all(|s| s["at_10"].is_null()),
        "a 2 t0 run has no t = 10: {v}"
    );
}

#[test]
fn bad_flags_are_one_line_errors_naming_them() {
    let cases: [(&[&str], &str); 7] = [
        (&["events", "--window", "0"], "--window 0"),
        (&["events", "--warmup", "-1"], "--warmup -1"),
        (&["awake", "--t-end", "-2"], "--t-end -2"),
        (
            &["churn", "--t-end", "1", "--wake-speed", "0"],
            "--wake-speed 0",
        ),
        (&["stop", "--seeds", "0"], "--seeds 0"),
        (&["observers", "cost", "--repeats", "0"], "--repeats 0"),
        (&["events", "--set", "collision.t_c=-1"], "collision.t_c"),
    ];
    for (args, named) in cases {
        let err = fails(sweep().arg("diagnose").args(args));
        assert!(err.contains(named), "{args:?}: {err}");
    }
}
