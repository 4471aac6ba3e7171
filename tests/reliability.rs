//! Nothing silently wrong: a value changed in a finished file is found and never trusted,
//! a garbled checkpoint is named and set aside, a full disk gives one line per error, and
//! every numeric and text input has a bound named in one line. Each test does to real
//! files what a crash, a bad disk or a hostile user would.

#[path = "support.rs"]
mod support;
use std::path::{Path, PathBuf};
use support::*;

/// A finished two-job sweep (log u* = 3 and 5) in a fresh directory: its definition file
/// and its results directory.
fn finished_sweep(name: &str) -> (PathBuf, PathBuf) {
    let d = scratch(name);
    let out = run_definition(&d, name, &tiny_def(name, 2.0, &[3.0, 5.0], &[], 1), "out");
    (d.join(format!("{name}.json")), out)
}

fn read_attr(path: &Path, group: &str, name: &str) -> f64 {
    let f = open_h5_copy(path);
    let loc = if group.is_empty() {
        f.as_group().unwrap()
    } else {
        f.group(group).unwrap()
    };
    loc.attr(name).unwrap().read_scalar::<f64>().unwrap()
}

/// Changes `n` bytes of the first place where `value`'s bytes lie in the file, in place
/// (what a bit rot or `dd conv=notrunc` does: the file keeps its size and structure). The
/// value may lie in several objects (q_sat is also in the stop record); one copy changed
/// is what a bad sector does.
fn flip_bytes_of(path: &Path, value: f64, n: usize) {
    let mut bytes = std::fs::read(path).unwrap();
    let needle = value.to_le_bytes();
    let at: Vec<usize> = bytes
        .windows(8)
        .enumerate()
        .filter(|(_, w)| *w == needle)
        .map(|(i, _)| i)
        .collect();
    assert!(!at.is_empty(), "{value} is not in {}", path.display());
    for b in &mut bytes[at[0] + 8 - n..at[0] + 8] {
        *b ^= 0x41;
    }
    std::fs::write(path, bytes).unwrap();
}

fn status_of(out: &Path, id: &str) -> (String, String) {
    let st: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(out).arg("--json"))).unwrap();
    let job = st["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|j| j["id"] == id)
        .unwrap()
        .clone();
    let s = |k: &str| job[k].as_str().unwrap_or("").to_string();
    (s("state"), s("reason"))
}

fn id_of(job_file: &Path) -> String {
    job_file.file_stem().unwrap().to_string_lossy().into_owned()
}

/// A changed job file: status fails it naming the checksum, aggregate refuses to
/// summarise naming the job, run moves it aside and reruns it to the same value.
fn altered_job_is_caught(def: &Path, out: &Path, victim: &Path, q_sat: f64) {
    let id = id_of(victim);
    let (state, reason) = status_of(out, &id);
    assert_eq!(state, "failed", "{reason}");
    assert!(reason.contains("checksum mismatch"), "{reason}");
    let msg = fails(sweep().arg("aggregate").arg(out));
    assert!(
        msg.contains(&id) && msg.contains("checksum mismatch"),
        "{msg}"
    );
    assert!(!out.join("summary.h5").exists() || msg.contains("nothing is summarised"));
    let ran = ok(sweep().arg("run").arg(def).arg("--out").arg(out));
    let aside = out.join("jobs").join(format!("{id}.h5.invalid-1"));
    assert!(aside.exists(), "not moved aside: {:?}", files(out));
    assert!(ran.contains("1 finished now"), "{ran}");
    assert_eq!(
        read_attr(victim, "steady", "q_sat").to_bits(),
        q_sat.to_bits()
    );
    ok(sweep().arg("aggregate").arg(out));
}

#[test]
fn a_flipped_byte_in_a_stored_q_sat_is_caught_and_the_job_rerun() {
    let (def, out) = finished_sweep("flip-attr");
    let victim = job_files(&out)[0].clone();
    let q_sat = read_attr(&victim, "steady", "q_sat");
    flip_bytes_of(&victim, q_sat, 1);
    altered_job_is_caught(&def, &out, &victim, q_sat);
}

#[test]
fn four_flipped_bytes_inside_the_flux_series_are_caught() {
    let (def, out) = finished_sweep("flip-dataset");
    let victim = job_files(&out)[1].clone();
    let q_sat = read_attr(&victim, "steady", "q_sat");
    let q: Vec<f64> = open_h5_copy(&victim)
        .dataset("flux/q")
        .unwrap()
        .read_raw()
        .unwrap();
    // A sample whose bytes lie once in the file (the series is in no other dataset).
    let pick = *q
        .iter()
        .rev()
        .find(|v| {
            let bytes = std::fs::read(&victim).unwrap();
            bytes.windows(8).filter(|w| *w == v.to_le_bytes()).count() == 1
        })
        .unwrap();
    flip_bytes_of(&victim, pick, 4);
    altered_job_is_caught(&def, &out, &victim, q_sat);
}

#[test]
fn a_truncated_job_file_is_caught_and_the_job_rerun() {
    let (def, out) = finished_sweep("truncate");
    let victim = job_files(&out)[0].clone();
    let q_sat = read_attr(&victim, "steady", "q_sat");
    let len = std::fs::metadata(&victim).unwrap().len();
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(&victim)
        .unwrap();
    f.set_len(len / 2).unwrap();
    drop(f);
    let (state, reason) = status_of(&out, &id_of(&victim));
    assert_eq!(state, "failed", "{reason}");
    assert!(!reason.contains('\n'));
    ok(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    assert_eq!(
        read_attr(&victim, "steady", "q_sat").to_bits(),
        q_sat.to_bits()
    );
}

#[test]
fn an_altered_summary_or_movie_file_is_refused_by_what_reads_it() {
    let (_def, out) = finished_sweep("flip-summary");
    ok(sweep().arg("aggregate").arg(&out));
    let summary = out.join("summary.h5");
    let before = std::fs::read(&summary).unwrap();
    let f = open_h5_copy(&summary);
    let q: Vec<f64> = f.dataset("jobs/q_sat").unwrap().read_raw().unwrap();
    drop(f);
    flip_bytes_of(&summary, q[0], 2);
    for cmd in ["plot", "report"] {
        let msg = fails(sweep().arg(cmd).arg(&out));
        assert!(
            msg.contains("summary.h5") && msg.contains("checksum mismatch"),
            "{cmd}: {msg}"
        );
    }
    std::fs::write(&summary, before).unwrap();
    ok(sweep().arg("plot").arg(&out));
    // The movie clips the report embeds: a frame's position changed.
    let movies = out.join("movies.h5");
    let f = open_h5_copy(&movies);
    let clip = f.group("movie").unwrap().member_names().unwrap()[0].clone();
    let y: Vec<f32> = f
        .dataset(&format!("movie/{clip}/y"))
        .unwrap()
        .read_raw()
        .unwrap();
    drop(f);
    let mut bytes = std::fs::read(&movies).unwrap();
    let needle = y[y.len() / 2].to_le_bytes();
    let at = bytes.windows(4).position(|w| w == needle).unwrap();
    bytes[at + 3] ^= 0x41;
    std::fs::write(&movies, bytes).unwrap();
    let msg = fails(sweep().arg("report").arg(&out));
    assert!(
        msg.contains("movies.h5") && msg.contains("checksum mismatch"),
        "{msg}"
    );
}

#[test]
fn garbled_checkpoints_are_named_by_status_and_set_aside_by_run() {
    let d = scratch("garbled-ckpt");
    let def = write(&d, "g.json", &tiny_def("g", 2.0, &[3.0, 5.0], &[], 1));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let st: serde_json::Value =
        serde_json::from_str(&ok(sweep().arg("status").arg(&out).arg("--json"))).unwrap();
    let ids: Vec<String> = st["jobs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|j| j["id"].as_str().unwrap().to_string())
        .collect();
    let ckpt = |id: &str| out.join("jobs").join(format!("{id}.ckpt.json"));
    std::fs::write(ckpt(&ids[0]), [0xff, 0xfe, 0x00, 0x13, 0x37, 0x80]).unwrap();
    std::fs::write(ckpt(&ids[1]), "{\"sim_time\": \"soon\"}").unwrap();
    for (id, why) in [(&ids[0], "not text"), (&ids[1], "not a checkpoint")] {
        let (state, reason) = status_of(&out, id);
        assert_eq!(state, "interrupted", "{reason}");
        assert!(
            reason.contains("checkpoint unreadable") && reason.contains(why),
            "{reason}"
        );
    }
    let ran = run(sweep().arg("run").arg(&def).arg("--out").arg(&out));
    assert!(ran.status.success());
    let said = format!(
        "{}{}",
        String::from_utf8_lossy(&ran.stdout),
        String::from_utf8_lossy(&ran.stderr)
    );
    for id in &ids {
        assert!(
            said.lines()
                .any(|l| l.contains(id.as_str()) && l.contains("rejected") && l.contains("t = 0")),
            "no line names {id}'s rejected checkpoint:\n{said}"
        );
        assert!(ckpt(id)
            .with_file_name(format!("{id}.ckpt.json.rejected-1"))
            .exists());
    }
    ok(sweep().arg("aggregate").arg(&out));
}

/// Every line of `text` that looks like an error is one whole line (no continuation).
fn assert_one_line_errors(text: &str, cause: &str) {
    let errors: Vec<&str> = text.lines().filter(|l| l.contains(cause)).collect();
    assert!(!errors.is_empty(), "no line names {cause:?}:\n{text}");
    for l in text.lines() {
        assert!(
            !l.starts_with(',') && !l.trim_start().starts_with("filename ="),
            "a continued error line:\n{text}"
        );
    }
}

fn full_disk_run(def: &Path, out: &Path, shell_prefix: &str) -> (String, String) {
    let cmd = format!(
        "{shell_prefix} exec '{}' run '{}' --out '{}' --threads 1",
        env!("CARGO_BIN_EXE_sweep"),
        def.display(),
        out.display()
    );
    let r = run(std::process::Command::new("bash").arg("-c").arg(cmd));
    assert!(!r.status.success(), "a run on a full disk succeeded");
    let stderr = String::from_utf8_lossy(&r.stderr).into_owned();
    let last = stderr.lines().last().unwrap_or("").to_string();
    assert!(last.starts_with("error: "), "{stderr}");
    (stderr, ok(sweep().arg("status").arg(out)))
}

#[test]
fn a_file_size_limit_gives_one_line_errors_in_the_run_and_in_status() {
    // The job files hit RLIMIT_FSIZE (EFBIG) where sweep.json did not: prepared first.
    let d = scratch("fsize");
    let def = write(&d, "f.json", &tiny_def("f", 2.0, &[3.0], &[], 1));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&def).arg("--out").arg(&out));
    let (stderr, status) = full_disk_run(&def, &out, "trap '' XFSZ; ulimit -f 16;");
    assert_one_line_errors(&stderr, "File too large (errno 27)");
    assert_one_line_errors(&status, "File too large (errno 27)");
    assert_eq!(
        status.lines().filter(|l| l.contains(" failed ")).count(),
        1,
        "{status}"
    );
}

#[test]
fn a_full_tmpfs_gives_one_line_errors_where_the_test_can_mount_one() {
    let d = scratch("tmpfs");
    let mnt = d.join("mnt");
    std::fs::create_dir_all(&mnt).unwrap();
    let mounted = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=300k", "tmpfs"])
        .arg(&mnt)
        .output()
        .is_ok_and(|o| o.status.success());
    if !mounted {
        // Not root: the RLIMIT_FSIZE test above covers the same code path with EFBIG.
        eprintln!("tmpfs not mountable here; the file-size-limit test covers disk-full");
        return;
    }
    let def = write(
        &d,
        "t.json",
        &tiny_def("t", 2.0, &[3.0, 4.0, 5.0, 6.0], &[], 2),
    );
    let out = mnt.join("out");
    let result = std::panic::catch_unwind(|| {
        let (stderr, status) = full_disk_run(&def, &out, "");
        assert_one_line_errors(&stderr, "No space left on device (errno 28)");
        assert_one_line_errors(&status, "No space left on device (errno 28)");
    });
    let _ = std::process::Command::new("umount").arg(&mnt).status();
    if let Err(p) = result {
        std::panic::resume_unwind(p);
    }
}

#[test]
fn huge_and_malformed_inputs_get_one_line_naming_the_field() {
    let d = scratch("bounds");
    let single = |args: &[&str]| {
        fails(
            sweep()
                .arg("single")
                .args(args)
                .arg("--out")
                .arg(d.join("s.h5")),
        )
    };
    let m = single(&["--u-star", "1e308"]);
    assert!(
        m.contains("fluid.u_star") && m.contains("1e308") && m.contains("1.1542e3"),
        "{m}"
    );
    let m = single(&["--t-end", "1e308"]);
    assert!(m.contains("run.t_end") && m.contains("1e5"), "{m}");
    let m = single(&["--seed", "-3"]);
    assert!(m.contains("--seed") && m.contains("integer from 0"), "{m}");
    assert!(!d.join("s.h5").exists());

    let refused = |name: &str, text: &str| {
        let p = write(&d, &format!("{name}.json"), text);
        fails(
            sweep()
                .arg("prepare")
                .arg(&p)
                .arg("--out")
                .arg(d.join(name)),
        )
    };
    let base = tiny_def("b", 2.0, &[3.0], &[], 1);
    let m = refused("array", &format!("[{base}]"));
    assert!(m.contains("JSON object") && m.contains("array"), "{m}");
    let m = refused("ustar", &base.replace("[3.0]", "[1e308]"));
    assert!(m.contains("fluid.u_star"), "{m}");
    let long = base.replace(
        r#""seed": 42"#,
        &format!(r#""seed": 42, "description": "{}""#, "x".repeat(5000)),
    );
    let m = refused("description", &long);
    assert!(m.contains("description") && m.contains("4096"), "{m}");
    let huge = base.replace(
        r#""seed": 42"#,
        &format!(r#""seed": 42, "description": "{}""#, "x".repeat(2 << 20)),
    );
    let m = refused("huge", &huge);
    assert!(m.contains("bytes") && m.contains("at most"), "{m}");
    let m = refused("seed", &base.replace(r#""seed": 42"#, r#""seed": -3"#));
    assert!(m.contains("`seed`"), "{m}");
}

#[test]
fn a_number_written_as_5_or_5_0_is_the_same_definition() {
    let d = scratch("five");
    let a = write(&d, "a.json", &tiny_def("five", 2.0, &[3.0], &[], 1));
    let text = std::fs::read_to_string(&a).unwrap();
    let (int, float) = (r#""run": {"t_end": 2}"#, r#""run": {"t_end": 2.0}"#);
    assert!(text.contains(int), "{text}");
    let b = write(&d, "b.json", &text.replace(int, float));
    let out = d.join("out");
    ok(sweep().arg("prepare").arg(&a).arg("--out").arg(&out));
    let said = ok(sweep().arg("prepare").arg(&b).arg("--out").arg(&out));
    assert!(said.contains("same definition"), "{said}");
    // A reworded description is commentary, not another sweep.
    let reworded = text.replace(r#""seed": 42"#, r#""seed": 42, "description": "reworded""#);
    let e = write(&d, "e.json", &reworded);
    let said = ok(sweep().arg("prepare").arg(&e).arg("--out").arg(&out));
    assert!(said.contains("same definition"), "{said}");
    // A different number is still a different definition.
    let c = write(&d, "c.json", &text.replace(int, r#""run": {"t_end": 2.5}"#));
    let m = fails(sweep().arg("prepare").arg(&c).arg("--out").arg(&out));
    assert!(m.contains("different sweep definition"), "{m}");
}
