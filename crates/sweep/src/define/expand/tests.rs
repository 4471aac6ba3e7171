use super::parse;
use super::*;
use crate::define::canonical::{sha256_hex, to_canonical};
use crate::define::FitRange;
use crate::laws::Law;

const DEF: &str = r#"{"name": "t", "seed": 7, "seeds": 2,
        "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}}},
        "profiles": {"log": {"u_star": [2, 4]}, "parabolic": {"u_star": [0.5]}}}"#;

#[test]
fn expansion_order_is_profile_then_u_star_then_seed() {
    let e = parse(DEF).unwrap();
    let got: Vec<(&str, f64, u32)> = e
        .jobs
        .iter()
        .map(|j| (j.profile.name(), j.u_star, j.seed_index))
        .collect();
    assert_eq!(
        got,
        [
            ("log", 2.0, 0),
            ("log", 2.0, 1),
            ("log", 4.0, 0),
            ("log", 4.0, 1),
            ("parabolic", 0.5, 0),
            ("parabolic", 0.5, 1)
        ]
    );
    assert!(e.jobs.iter().enumerate().all(|(i, j)| j.index == i));
}

#[test]
fn a_profile_may_run_more_seeds_and_its_first_seeds_are_the_same_jobs() {
    let base = parse(DEF).unwrap();
    let more = parse(&DEF.replace(
        r#""log": {"u_star": [2, 4]}"#,
        r#""log": {"u_star": [2, 4], "seeds": 3}"#,
    ))
    .unwrap();
    let seeds_at = |e: &Expanded, profile: &str| {
        e.jobs
            .iter()
            .filter(|j| j.profile.name() == profile)
            .map(|j| j.seed_index)
            .collect::<Vec<_>>()
    };
    assert_eq!(seeds_at(&more, "log"), [0, 1, 2, 0, 1, 2]);
    assert_eq!(seeds_at(&more, "parabolic"), [0, 1]);
    let ids = |e: &Expanded| e.jobs.iter().map(|j| j.id.clone()).collect::<BTreeSet<_>>();
    assert!(ids(&base).is_subset(&ids(&more)));
    assert_ne!(more.fingerprint, base.fingerprint);
    let none = DEF.replace(
        r#""log": {"u_star": [2, 4]}"#,
        r#""log": {"u_star": [2, 4], "seeds": 0}"#,
    );
    let err = parse(&none).unwrap_err().to_string();
    assert!(err.contains("`profiles.log.seeds`: must be >= 1"), "{err}");
}

const CHAINED: &str = r#"{"name": "t", "seed": 7, "seeds": 2,
        "continuation": {"direction": "both"},
        "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}}},
        "profiles": {"log": {"u_star": [4, 2, 3]}}}"#;

#[test]
fn a_continuation_expands_into_chains_whose_ids_name_their_predecessors() {
    let e = parse(CHAINED).unwrap();
    let got: Vec<(f64, u32, String)> = e
        .jobs
        .iter()
        .map(|j| (j.u_star, j.seed_index, j.ensemble()))
        .collect();
    let up = "log;branch=up".to_string();
    let down = "log;branch=down".to_string();
    let chain = |k| {
        vec![
            (2.0, k, up.clone()),
            (3.0, k, up.clone()),
            (4.0, k, up.clone()),
            (3.0, k, down.clone()),
            (2.0, k, down.clone()),
        ]
    };
    assert_eq!(got, [chain(0), chain(1)].concat());
    for pair in e
        .jobs
        .windows(2)
        .filter(|w| w[0].seed_index == w[1].seed_index)
    {
        assert_eq!(pair[1].after.as_deref(), Some(pair[0].id.as_str()));
    }
    // A chain's first link is the fresh job itself; the same u* one link on is not.
    let fresh = parse(&CHAINED.replace(r#""continuation": {"direction": "both"},"#, "")).unwrap();
    let fresh_2 = fresh
        .jobs
        .iter()
        .find(|j| j.u_star == 2.0 && j.seed_index == 0);
    assert_eq!(e.jobs[0].id, fresh_2.unwrap().id);
    assert_eq!(e.jobs[0].after, None);
    assert_ne!(
        e.jobs[4].id, e.jobs[0].id,
        "log u*=2 down starts from another bed"
    );
    assert_eq!(e.chain_from(1).len(), 4);
    assert_eq!(e.chain_heads(&[1, 2, 3, 4, 7, 8, 9]), [1, 7]);
}

#[test]
fn a_continuation_that_cannot_apply_is_refused_naming_the_field() {
    let one = CHAINED.replace("[4, 2, 3]", "[2]");
    let err = parse(&one).unwrap_err().to_string();
    assert!(
        err.contains("`profiles.log.u_star`: continuation needs at least 2"),
        "{err}"
    );
    let bed = CHAINED.replace(
        r#""profiles""#,
        r#""vary": {"box.width": [6, 8]}, "profiles""#,
    );
    let err = parse(&bed).unwrap_err().to_string();
    assert!(
        err.contains("`vary.box.width`") && err.contains("one bed"),
        "{err}"
    );
    let typo = CHAINED.replace(r#""direction": "both""#, r#""direction": "sideways""#);
    let err = parse(&typo).unwrap_err().to_string();
    assert!(err.contains("continuation.direction"), "{err}");
}

#[test]
fn scenario_carries_grid_values_and_base() {
    let e = parse(DEF).unwrap();
    let j = &e.jobs[2];
    assert_eq!(j.scenario.fluid.u_star, 4.0);
    assert_eq!(j.scenario.domain.width, 6.0);
    assert_eq!(j.scenario.run.seed, j.engine_seed);
    assert_eq!(j.params_hash, params_hash(&j.scenario));
}

#[test]
fn fingerprint_ignores_checkpoint_interval_only() {
    let a = parse(DEF).unwrap();
    let mut def = a.def.clone();
    def.checkpoint_seconds = Some(1.0);
    assert_eq!(fingerprint(&def), a.fingerprint);
    def.seeds = 3;
    assert_ne!(fingerprint(&def), a.fingerprint);
}

#[test]
fn vary_multiplies_the_grid() {
    let text = DEF.replace(
        r#""profiles""#,
        r#""vary": {"collision.restitution": [0.4, 0.6]}, "profiles""#,
    );
    let e = parse(&text).unwrap();
    assert_eq!(e.jobs.len(), 12);
    assert_eq!(e.jobs[1].scenario.collision.restitution, 0.4);
    assert_eq!(e.jobs[2].scenario.collision.restitution, 0.6);
    assert_eq!(e.jobs[2].ensemble(), "log;collision.restitution=0.6");
}

#[test]
fn one_at_a_time_runs_the_base_then_each_value_alone() {
    let text = DEF.replace(
        r#""profiles""#,
        r#""vary_mode": "one_at_a_time",
               "vary": {"collision.restitution": [0.3, 0.6], "fluid.y0": [0.25, 0.5]},
               "profiles""#,
    );
    let e = parse(&text).unwrap();
    // Per u* point: base, restitution 0.3 and 0.6, y0 0.25 (y0 0.5 is the base's own).
    let ensembles: Vec<String> = e.jobs[..8].iter().map(|j| j.ensemble()).collect();
    assert_eq!(
        ensembles,
        [
            "log",
            "log",
            "log;collision.restitution=0.3",
            "log;collision.restitution=0.3",
            "log;collision.restitution=0.6",
            "log;collision.restitution=0.6",
            "log;fluid.y0=0.25",
            "log;fluid.y0=0.25"
        ]
    );
    assert_eq!(e.jobs.len(), 3 * 4 * 2);
    let y0 = &e.jobs[6].scenario;
    assert_eq!(
        (y0.fluid.y0, y0.collision.restitution),
        (0.25, e.jobs[0].scenario.collision.restitution)
    );
    assert!(e.jobs.iter().enumerate().all(|(i, j)| j.index == i));
    let product = parse(&text.replace(r#""vary_mode": "one_at_a_time","#, "")).unwrap();
    assert_eq!(product.jobs.len(), 3 * 4 * 2);
    assert_ne!(product.fingerprint, e.fingerprint);
}

#[test]
fn an_unknown_vary_mode_is_refused_by_name() {
    let text = DEF.replace(r#""profiles""#, r#""vary_mode": "all", "profiles""#);
    let err = parse(&text).unwrap_err().to_string();
    assert!(err.contains("vary_mode"), "{err}");
    assert!(err.contains("one_at_a_time"), "{err}");
}

#[test]
fn the_stop_rule_flows_from_base_and_vary_into_every_job() {
    let text = DEF
        .replace(
            r#""base": {"#,
            r#""base": {"stop": {"enabled": true, "min_steady": 0.5}, "#,
        )
        .replace(
            r#""profiles""#,
            r#""vary": {"stop.target_rel_err": [0.01, 0.05]}, "profiles""#,
        );
    let e = parse(&text).unwrap();
    assert_eq!(e.jobs.len(), 12);
    assert!(e.jobs.iter().all(|j| j.scenario.stop.enabled));
    assert_eq!(e.jobs[0].scenario.stop.min_steady, 0.5);
    assert_eq!(e.jobs[0].scenario.stop.target_rel_err, 0.01);
    assert_eq!(e.jobs[2].scenario.stop.target_rel_err, 0.05);
    // The rule is a parameter: it changes the job's identity.
    let plain = parse(DEF).unwrap();
    assert_ne!(plain.jobs[0].id, e.jobs[0].id);
    // A bad value is refused naming the field, before anything runs.
    let bad = DEF.replace(
        r#""base": {"#,
        r#""base": {"stop": {"target_rel_err": 2}, "#,
    );
    assert!(
        err_of(&bad).contains("stop.target_rel_err"),
        "{}",
        err_of(&bad)
    );
    // min_steady must fit under the maximum run length (t_end 100 by default here).
    let long = DEF.replace(
        r#""base": {"#,
        r#""base": {"stop": {"enabled": true, "min_steady": 500}, "#,
    );
    assert!(
        err_of(&long).contains("stop.min_steady"),
        "{}",
        err_of(&long)
    );
}

fn err_of(text: &str) -> String {
    parse(text).unwrap_err().to_string()
}

#[test]
fn bad_definitions_name_the_field() {
    let neg = DEF.replace("[2, 4]", "[2, -4]");
    assert!(
        err_of(&neg).contains("profiles.log.u_star[1]"),
        "{}",
        err_of(&neg)
    );
    let empty = DEF.replace("[2, 4]", "[]");
    assert!(err_of(&empty).contains("profiles.log.u_star"));
    let dup = DEF.replace("[2, 4]", "[2, 2]");
    assert!(err_of(&dup).contains("appears twice"));
    let unknown = DEF.replace(r#""width": 6"#, r#""widht": 6"#);
    assert!(err_of(&unknown).contains("widht"), "{}", err_of(&unknown));
    let profile = DEF.replace(r#""parabolic""#, r#""laminar""#);
    assert!(err_of(&profile).contains("profiles.laminar"));
    let top = DEF.replace(r#""seeds""#, r#""seedz""#);
    assert!(err_of(&top).contains("seedz"));
    let grid = DEF.replace(r#""width": 6"#, r#""width": 6}, "run": {"seed": 3"#);
    assert!(err_of(&grid).contains("base.run.seed"), "{}", err_of(&grid));
    let invalid = DEF.replace(r#""width": 6"#, r#""width": -6"#);
    assert!(
        err_of(&invalid).contains("box.width"),
        "{}",
        err_of(&invalid)
    );
    assert!(err_of("{").contains("not valid"));
    let none = r#"{"name": "t", "seed": 1, "seeds": 1, "profiles": {}}"#;
    assert!(err_of(none).contains("empty"));
}

#[test]
fn fit_ranges_leave_the_fingerprint_of_definitions_without_them_unchanged() {
    // The fingerprint of DEF as computed before `fits` existed, with `base` as the jobs
    // see it (the production preset's fields under it): resuming a directory prepared
    // with it must still find its definition unchanged.
    let plain = parse(DEF).unwrap();
    assert_eq!(
        plain.fingerprint,
        sha256_hex(&to_canonical(&serde_json::json!({
            "name": "t", "seed": 7, "seeds": 2,
            "base": {"box": {"width": 6}, "grains": {"init": {"kind": "bed", "layers": 2, "speed": 0.01}}, "collision": {"t_c": 1e-5, "elastic_speed": 0.1}, "sleep": {"policy": {"stillness": {}}}},
            "profiles": {"log": {"u_star": [2.0, 4.0], "base": {}}, "parabolic": {"u_star": [0.5], "base": {}}},
            "vary": {}
        })))
    );
    let text = DEF.replace(
        r#""log": {"u_star": [2, 4]}"#,
        r#""log": {"u_star": [2, 4], "fits": {"bagnold": {"u_star_min": 2}}}"#,
    );
    let ranged = parse(&text).unwrap();
    assert_ne!(ranged.fingerprint, plain.fingerprint);
    let ids = |e: &Expanded| e.jobs.iter().map(|j| j.id.clone()).collect::<Vec<_>>();
    assert_eq!(ids(&ranged), ids(&plain), "a fit range is no job parameter");
}

#[test]
fn a_burst_rule_enters_the_fingerprint_and_no_job_id() {
    let plain = parse(DEF).unwrap();
    let with = |rule: &str| DEF.replacen('{', &format!(r#"{{"bursts": {rule}, "#), 1);
    // The defaults spelled out are no change at all (as if the section were absent).
    let spelled = parse(&with(r#"{"k": 5, "q_floor": 0.02, "settle": 5}"#)).unwrap();
    assert_eq!(spelled.fingerprint, plain.fingerprint);
    let other = parse(&with(r#"{"settle": 1}"#)).unwrap();
    assert_ne!(other.fingerprint, plain.fingerprint);
    assert_eq!(other.def.bursts.settle, 1.0);
    let ids = |e: &Expanded| e.jobs.iter().map(|j| j.id.clone()).collect::<Vec<_>>();
    assert_eq!(ids(&other), ids(&plain), "a burst rule is no job parameter");
    let msg = err_of(&with(r#"{"k": 0}"#));
    assert!(
        msg.contains("`bursts.k`: 0: must be finite and > 0"),
        "{msg}"
    );
    assert!(err_of(&with(r#"{"q_flor": 1}"#)).contains("q_flor"));
}

#[test]
fn bed_age_windows_enter_the_fingerprint_no_job_id_and_fit_the_run() {
    let plain = parse(DEF).unwrap();
    let with = |w: &str| DEF.replacen('{', &format!(r#"{{"bed_age": {{"windows": {w}}}, "#), 1);
    let aged = parse(&with("[0, 40, 100]")).unwrap();
    assert_ne!(aged.fingerprint, plain.fingerprint);
    let ids = |e: &Expanded| e.jobs.iter().map(|j| j.id.clone()).collect::<Vec<_>>();
    assert_eq!(
        ids(&aged),
        ids(&plain),
        "bed-age windows are no job parameter"
    );
    // Absent, the section serialises to nothing: the fingerprint of before it existed.
    let v = serde_json::to_value(&plain.def).unwrap();
    assert!(v.get("bed_age").is_none(), "{v}");
    // DEF runs the default 100 t0.
    let msg = err_of(&with("[0, 40, 101]"));
    assert!(
        msg.contains("`bed_age.windows[2]`: 101: the last edge must be <= run.t_end (100, the shortest job's)"),
        "{msg}"
    );
    assert!(err_of(&with("[0, 40]")).contains("`bed_age.windows`: 2 edges"));
    assert!(err_of(&with("[0, -40, 100]")).contains("`bed_age.windows[1]`"));
}

const RANGED: &str = r#"{"name": "t", "seed": 7, "seeds": 1,
        "base": {"box": {"width": 6}},
        "fits": {"quadratic": {"u_star_max": 4}, "cubic": {"u_star_min": 1, "u_star_max": 5}},
        "profiles": {"log": {"u_star": [1, 2, 3, 4, 5, 6],
                             "fits": {"quadratic": {"u_star_min": 2}}},
                     "parabolic": {"u_star": [1, 2, 3, 4, 5]}}}"#;

#[test]
fn a_profile_range_overrides_the_sweep_range_law_by_law() {
    let e = parse(RANGED).unwrap();
    let q = e.fit_range("log", Law::Quadratic);
    assert_eq!((q.u_star_min, q.u_star_max), (Some(2.0), None));
    assert_eq!(
        e.fit_range("parabolic", Law::Quadratic).u_star_max,
        Some(4.0)
    );
    assert_eq!(e.fit_range("log", Law::Cubic).u_star_min, Some(1.0));
    assert_eq!(e.fit_range("log", Law::Power), FitRange::default());
    assert!(q.contains(2.0) && q.contains(1e9) && !q.contains(1.9));
}

#[test]
fn bad_fit_ranges_name_the_field() {
    let law = RANGED.replace(r#""cubic""#, r#""cubik""#);
    assert!(
        err_of(&law).contains("`fits.cubik`: unknown law"),
        "{}",
        err_of(&law)
    );
    let in_profile = RANGED.replace(
        r#""fits": {"quadratic": {"u_star_min": 2}}"#,
        r#""fits": {"linear": {}}"#,
    );
    assert!(
        err_of(&in_profile).contains("profiles.log.fits.linear"),
        "{}",
        err_of(&in_profile)
    );
    let neg = RANGED.replace(r#""u_star_max": 4"#, r#""u_star_max": -4"#);
    assert!(
        err_of(&neg).contains("fits.quadratic.u_star_max"),
        "{}",
        err_of(&neg)
    );
    let upside = RANGED.replace(
        r#""u_star_min": 1, "u_star_max": 5"#,
        r#""u_star_min": 5, "u_star_max": 1"#,
    );
    assert!(
        err_of(&upside).contains("`fits.cubic`: u_star_min 5 is above"),
        "{}",
        err_of(&upside)
    );
    let key = RANGED.replace(r#""u_star_max": 4"#, r#""u_star_mx": 4"#);
    assert!(err_of(&key).contains("u_star_mx"), "{}", err_of(&key));
    // Four cubic parameters need five points: [2, 5] holds four of the grid's.
    let few = RANGED.replace(
        r#""u_star_min": 1, "u_star_max": 5"#,
        r#""u_star_min": 2, "u_star_max": 5"#,
    );
    let msg = err_of(&few);
    assert!(
        msg.contains("fits.cubic") && msg.contains("holds 4") && msg.contains("at least 5"),
        "{msg}"
    );
    assert!(!msg.contains('\n'));
    // The profile's own range is the one named when it is the one too narrow.
    let narrow = RANGED.replace(r#""u_star_min": 2}"#, r#""u_star_min": 5.5}"#);
    assert!(
        err_of(&narrow).contains("profiles.log.fits.quadratic"),
        "{}",
        err_of(&narrow)
    );
}
