//! `sweep bench stress` end to end, short forms: every scene reported, every invariant
//! within the limits it prints.

#[path = "support.rs"]
mod support;
use serde_json::Value;
use support::*;

#[test]
fn bench_stress_reports_every_scene_within_its_limits() {
    let out = ok(sweep().args(["bench", "stress", "--json"]));
    let v: Value = serde_json::from_str(&out).expect("one JSON object");
    assert_eq!(v["long"], false);
    let scenes = v["scenes"].as_array().unwrap();
    assert_eq!(scenes.len(), sediment_core::stress::scenes(false).len());
    for s in scenes {
        let name = s["name"].as_str().unwrap();
        assert!(s["events"].as_u64().unwrap() > 0, "{name}");
        assert!(s["max_overlap"].as_f64().unwrap() <= 1e-9, "{name}");
        assert!(s["momentum_residual"].as_f64().unwrap() <= 1e-9, "{name}");
        assert!(s["energy_residual"].as_f64().unwrap() <= 1e-9, "{name}");
        assert!(s["peak_events_per_t0"].as_f64().unwrap() > 0.0, "{name}");
    }
}
