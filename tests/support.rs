//! Shared helpers of the command-line tests (included with `#[path]`, not a test itself).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// How tests turn the tiny sweep's t_c back to docs/model.md's default (slow resting beds).
pub const TC_DEFAULT: (&str, &str) = ("\"t_c\": 1e-4", "\"t_c\": 1e-6");

/// The `sweep` binary under test.
pub fn sweep() -> Command {
    Command::new(env!("CARGO_BIN_EXE_sweep"))
}

/// The repository's root (the tests run in the sweep crate's directory).
#[allow(dead_code)]
pub fn repo_root() -> PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fresh, empty directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir()
        .join("sweep-cli-tests")
        .join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A tiny sweep: box width 6, two layers, short runs: well under a second per job.
/// t_c = 1e-4 (not docs/model.md's 1e-6) keeps the TC model's event count of a resting bed
/// small; tests that need a job lasting seconds put 1e-6 back (see [`TC_DEFAULT`]). Under
/// the `bare` numerics (no shortcut): these tests check the runner, the store and the
/// report on beds that rattle and move as the assertions expect; the production preset's
/// shortcuts are exercised by the sleep tests, `sweep bench sleep`'s test and the committed sweeps.
/// The saltation height is spelled at its value before the default moved (1 → 2 d), which
/// keeps these sweeps' job ids and so their engine seeds: the tests' expectations of one
/// seed's 2 t0 (a law that fits, a figure that draws) were written against those beds.
pub fn tiny_def(name: &str, t_end: f64, log_u: &[f64], parabolic_u: &[f64], seeds: u32) -> String {
    let mut profiles = Vec::new();
    if !log_u.is_empty() {
        profiles.push(format!(r#""log": {{"u_star": {log_u:?}}}"#));
    }
    if !parabolic_u.is_empty() {
        profiles.push(format!(r#""parabolic": {{"u_star": {parabolic_u:?}}}"#));
    }
    format!(
        r#"{{"name": "{name}", "seed": 42, "seeds": {seeds}, "numerics": "bare",
  "base": {{"box": {{"width": 6, "height": 8}},
           "grains": {{"init": {{"kind": "bed", "layers": 2, "speed": 0.01}}}},
           "run": {{"t_end": {t_end}}},
           "collision": {{"t_c": 1e-4}},
           "observe": {{"pdf": {{"bins": 20, "v_min": -2, "v_max": 18, "height_bins": 1}}, "profiles": {{"bins": 8}},
                       "regimes": {{"saltation_height": 1}}}},
           "steady": {{"mser_batch": 2, "batches": 4}}}},
  "profiles": {{{}}}}}"#,
        profiles.join(", ")
    )
}

/// Writes the definition `text` to `dir/<name>.json`, runs it on 2 threads into
/// `dir/<out>` and returns that directory.
pub fn run_definition(dir: &Path, name: &str, text: &str, out: &str) -> PathBuf {
    let def = write(dir, &format!("{name}.json"), text);
    let out = dir.join(out);
    ok(sweep()
        .arg("run")
        .arg(&def)
        .arg("--out")
        .arg(&out)
        .args(["--threads", "2"]));
    out
}

/// Starts `sweep run DEF --out OUT` on one thread with a checkpoint every 0.2 s, as a child
/// to be killed mid-job (the resume tests).
pub fn spawn_killable_run(def: &Path, out: &Path) -> std::process::Child {
    sweep()
        .arg("run")
        .arg(def)
        .arg("--out")
        .arg(out)
        .args(["--threads", "1", "--checkpoint-seconds", "0.2"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap()
}

/// Writes `text` to `dir/file` and returns the path.
pub fn write(dir: &Path, file: &str, text: &str) -> PathBuf {
    let p = dir.join(file);
    std::fs::write(&p, text).unwrap();
    p
}

/// Runs the command and returns its output, printing it on failure for diagnosis.
pub fn run(cmd: &mut Command) -> Output {
    cmd.output().expect("sweep binary runs")
}

/// Runs the command and asserts success.
pub fn ok(cmd: &mut Command) -> String {
    let out = run(cmd);
    assert!(
        out.status.success(),
        "command failed: {cmd:?}\nstdout:\n{}\nstderr:\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Runs the command, asserts failure with a one-line `error: ...` reason, returns it.
pub fn fails(cmd: &mut Command) -> String {
    let out = run(cmd);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        !out.status.success(),
        "command succeeded: {cmd:?}\n{stderr}"
    );
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(
        lines.len(),
        1,
        "expected one line of reason, got:\n{stderr}"
    );
    assert!(lines[0].starts_with("error: "), "{stderr}");
    lines[0].to_string()
}

/// Files under `dir`, recursively, relative, sorted.
pub fn files(dir: &Path) -> Vec<String> {
    fn walk(base: &Path, d: &Path, out: &mut Vec<String>) {
        if let Ok(rd) = std::fs::read_dir(d) {
            for e in rd.flatten() {
                let p = e.path();
                if p.is_dir() {
                    walk(base, &p, out);
                } else {
                    out.push(p.strip_prefix(base).unwrap().display().to_string());
                }
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// The job files of a results directory.
pub fn job_files(dir: &Path) -> Vec<PathBuf> {
    files(&dir.join("jobs"))
        .into_iter()
        .filter(|f| f.ends_with(".h5"))
        .map(|f| dir.join("jobs").join(f))
        .collect()
}

/// Opens, for reading, a private copy of the HDF5 file at `path`.
///
/// Why a copy: HDF5 opens files without close-on-exec, so a `sweep` child that a test
/// running in parallel spawns while this process holds the file inherits the descriptor
/// and its lock for the child's whole life; a later `sweep` that opens the file then fails
/// with "unable to lock file, errno = 11" (the movie test's flake in CI). A copy has its own
/// inode: whatever a child inherits from it never locks the file under test.
pub fn open_h5_copy(path: &Path) -> hdf5::File {
    hdf5::File::open(private_copy(path)).unwrap()
}

/// Edits the HDF5 file at `path` in place through `edit`, on a private copy that then
/// replaces the file with a fresh inode (see [`open_h5_copy`] for why). The tests use it
/// to make a file as an older writer wrote it, so its checksum goes too: files written
/// before checksums had none (an edit that kept it would be an altered file, refused).
pub fn edit_h5(path: &Path, edit: impl FnOnce(&hdf5::File)) {
    let copy = private_copy(path);
    let file = hdf5::File::open_rw(&copy).unwrap();
    edit(&file);
    if file.attr("content_sha256").is_ok() {
        file.delete_attr("content_sha256").unwrap();
    }
    file.close().unwrap();
    std::fs::remove_file(path).unwrap();
    std::fs::copy(&copy, path).unwrap();
}

/// A copy of `path` in this process's own directory of copies, under a fresh name (see
/// [`open_h5_copy`] for why tests read copies).
pub fn private_copy(path: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static NEXT: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir()
        .join("sweep-cli-tests")
        .join(format!("h5-copies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let copy = dir.join(format!("{}.h5", NEXT.fetch_add(1, Ordering::Relaxed)));
    std::fs::copy(path, &copy).unwrap();
    copy
}
