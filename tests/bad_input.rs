//! Bad input: each is a one-line `error: …` on stderr, a non-zero exit code, and nothing
//! written under a final name.

#[path = "support.rs"]
mod support;
use support::*;

/// `sweep run DEF --out DIR` must fail and leave DIR without a sweep.json or job file.
fn run_refused(name: &str, def: &str) -> String {
    let d = scratch(name);
    let path = write(&d, "def.json", def);
    let out = d.join("out");
    let msg = fails(sweep().arg("run").arg(&path).arg("--out").arg(&out));
    assert!(
        !out.exists(),
        "{name}: output directory was created: {:?}",
        files(&out)
    );
    msg
}

#[test]
fn malformed_json_is_refused() {
    let msg = run_refused("malformed", r#"{"name": "x", "seed": 1,"#);
    assert!(
        msg.contains("def.json") && msg.contains("not valid"),
        "{msg}"
    );
}

#[test]
fn unknown_definition_field_is_refused_by_name() {
    let def = tiny_def("x", 1.0, &[2.0], &[], 1).replace(r#""seeds""#, r#""seedz""#);
    let msg = run_refused("unknown-top", &def);
    assert!(msg.contains("seedz"), "{msg}");
}

#[test]
fn unknown_scenario_field_is_refused_by_name() {
    let def = tiny_def("x", 1.0, &[2.0], &[], 1).replace(r#""t_end""#, r#""t_ende""#);
    let msg = run_refused("unknown-scenario", &def);
    assert!(msg.contains("t_ende") && msg.contains("base"), "{msg}");
}

#[test]
fn empty_grids_are_refused() {
    let msg = run_refused(
        "empty-u",
        &tiny_def("x", 1.0, &[], &[], 1).replace(
            r#""profiles": {}"#,
            r#""profiles": {"log": {"u_star": []}}"#,
        ),
    );
    assert!(
        msg.contains("profiles.log.u_star") && msg.contains("empty"),
        "{msg}"
    );
    let msg = run_refused("empty-profiles", &tiny_def("x", 1.0, &[], &[], 1));
    assert!(msg.contains("profiles") && msg.contains("empty"), "{msg}");
    let msg = run_refused("zero-seeds", &tiny_def("x", 1.0, &[2.0], &[], 0));
    assert!(msg.contains("seeds"), "{msg}");
}

#[test]
fn negative_u_star_is_refused_with_its_position() {
    let msg = run_refused("negative", &tiny_def("x", 1.0, &[2.0, -3.0], &[], 1));
    assert!(
        msg.contains("profiles.log.u_star[1]") && msg.contains("-3"),
        "{msg}"
    );
}

#[test]
fn a_burst_rule_out_of_range_is_refused_by_name() {
    let with = |rule: &str| {
        tiny_def("x", 1.0, &[2.0], &[], 1).replacen('{', &format!(r#"{{"bursts": {rule}, "#), 1)
    };
    let msg = run_refused("bursts-k0", &with(r#"{"k": 0}"#));
    assert!(
        msg.contains("def.json") && msg.contains("`bursts.k`: 0: must be finite and > 0"),
        "{msg}"
    );
    let msg = run_refused("bursts-kneg", &with(r#"{"k": -2}"#));
    assert!(msg.contains("`bursts.k`: -2"), "{msg}");
    let msg = run_refused("bursts-floor", &with(r#"{"q_floor": -0.1}"#));
    assert!(
        msg.contains("`bursts.q_floor`") && msg.contains(">= 0"),
        "{msg}"
    );
    let msg = run_refused("bursts-field", &with(r#"{"kk": 5}"#));
    assert!(msg.contains("bursts") && msg.contains("kk"), "{msg}");
}

#[test]
fn invalid_scenario_value_names_the_field() {
    let def = tiny_def("x", 1.0, &[2.0], &[], 1).replace(r#""t_end": 1"#, r#""t_end": -1"#);
    let msg = run_refused("bad-value", &def);
    assert!(msg.contains("run.t_end"), "{msg}");
}

#[test]
fn unwritable_output_directory_is_refused() {
    // Root ignores permission bits, so make the output's parent a regular file instead.
    let d = scratch("unwritable");
    let def = write(&d, "def.json", &tiny_def("x", 1.0, &[2.0], &[], 1));
    let blocker = write(&d, "not-a-dir", "");
    let msg = fails(
        sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(blocker.join("out")),
    );
    assert!(msg.contains("not-a-dir"), "{msg}");
    assert_eq!(files(&d), ["def.json", "not-a-dir"]);
    let msg = fails(
        sweep()
            .args([
                "single",
                "--profile",
                "log",
                "--u-star",
                "2",
                "--t-end",
                "0.1",
                "--out",
            ])
            .arg(blocker.join("run.h5")),
    );
    assert!(msg.contains("not-a-dir"), "{msg}");
    assert_eq!(files(&d), ["def.json", "not-a-dir"]);
}

#[test]
fn missing_definition_file_is_refused() {
    let d = scratch("missing");
    let msg = fails(
        sweep()
            .arg("run")
            .arg(d.join("nope.json"))
            .arg("--out")
            .arg(d.join("out")),
    );
    assert!(msg.contains("nope.json"), "{msg}");
}

#[test]
fn bad_flags_are_refused() {
    let d = scratch("flags");
    let def = write(&d, "def.json", &tiny_def("x", 1.0, &[2.0], &[], 1));
    let out = d.join("out");
    let msg = fails(
        sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(&out)
            .args(["--threads", "0"]),
    );
    assert!(msg.contains("--threads"), "{msg}");
    let msg = fails(
        sweep()
            .arg("run")
            .arg(&def)
            .arg("--out")
            .arg(&out)
            .args(["--checkpoint-seconds", "-1"]),
    );
    assert!(msg.contains("--checkpoint-seconds"), "{msg}");
    assert!(!out.exists());
}

#[test]
fn single_rejects_bad_overrides() {
    let d = scratch("single");
    let out = d.join("run.h5");
    let msg = fails(
        sweep()
            .args(["single", "--set", "fluid.u_stra=3", "--out"])
            .arg(&out),
    );
    assert!(msg.contains("u_stra"), "{msg}");
    let msg = fails(
        sweep()
            .args(["single", "--set", "novalue", "--out"])
            .arg(&out),
    );
    assert!(msg.contains("novalue"), "{msg}");
    let msg = fails(
        sweep()
            .args(["single", "--u-star", "-1", "--out"])
            .arg(&out),
    );
    assert!(msg.contains("fluid.u_star"), "{msg}");
    assert!(files(&d).is_empty());
}

#[test]
fn commands_on_a_directory_without_a_sweep_are_refused() {
    let d = scratch("nodir");
    for cmd in ["status", "aggregate", "plot"] {
        let msg = fails(sweep().arg(cmd).arg(d.join("nothing")));
        assert!(msg.contains("sweep.json"), "{cmd}: {msg}");
    }
    let msg = fails(
        sweep()
            .arg("run-job")
            .arg(d.join("nothing"))
            .args(["--index", "0"]),
    );
    assert!(msg.contains("sweep.json"), "{msg}");
    assert!(files(&d).is_empty());
}

#[test]
fn run_job_index_out_of_range_is_refused() {
    let d = scratch("index");
    let def = write(&d, "def.json", &tiny_def("x", 1.0, &[2.0], &[], 2));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let msg = fails(sweep().arg("run-job").arg(&out).args(["--index", "2"]));
    assert!(msg.contains("--index 2") && msg.contains("2 jobs"), "{msg}");
    assert!(support::job_files(&out).is_empty());
}

#[test]
fn help_has_examples() {
    for cmd in [
        "run",
        "status",
        "aggregate",
        "plot",
        "single",
        "run-job",
        "prepare",
    ] {
        let text = ok(sweep().args([cmd, "--help"]));
        assert!(
            text.contains("Example"),
            "{cmd} --help lacks examples:\n{text}"
        );
    }
}

/// The log profile's open choices (issue 26): a κ or a C_D ρ_f/ρ_p out of range, in `base`
/// or in a `vary` list, is one line naming the field and its allowed range.
#[test]
fn kappa_and_cd_out_of_range_are_refused_by_name() {
    let base = tiny_def("x", 1.0, &[2.0], &[], 1);
    let cases = [
        (
            "kappa-base",
            base.replace(r#""run": {"#, r#""fluid": {"kappa": 0}, "run": {"#),
            "fluid.kappa",
        ),
        (
            "cd-base",
            base.replace(r#""run": {"#, r#""drag": {"cd_rho": -0.65}, "run": {"#),
            "drag.cd_rho",
        ),
        (
            "kappa-vary",
            base.replace(
                r#""profiles": {"log""#,
                r#""vary": {"fluid.kappa": [0.4, -0.921]}, "profiles": {"log""#,
            ),
            "fluid.kappa",
        ),
    ];
    for (name, def, field) in cases {
        let msg = run_refused(name, &def);
        assert!(
            msg.contains(field) && msg.contains("must be") && msg.lines().count() == 1,
            "{name}: {msg}"
        );
    }
}
