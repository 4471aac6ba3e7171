//! Compares the job files of two results directories object by object: the same job ids,
//! and in each file the same groups, datasets and attributes with bit-identical values
//! (floats compared as bit patterns, through `sweep::store::dump`), except the provenance
//! attributes `git_commit` and `wall_seconds`, which say which binary ran and how long.
//!
//! `cargo run --release -p sweep --example compare_job_files -- DIR_A DIR_B [--ignore ATTR ...]`
//! (or `scripts/compare-job-files.sh DIR_A DIR_B [--ignore ATTR ...]`). Exits non-zero on
//! any difference. `--ignore` leaves out one more attribute, by name: what a change of the
//! identity scheme alters by design (`params_hash` when it changed on 2026-12-23).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Attributes that record provenance, not results.
const PROVENANCE: [&str; 2] = ["git_commit", "wall_seconds"];

fn job_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir.join("jobs"))
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "h5"))
        .collect();
    v.sort();
    v
}

/// The positional arguments, and the attributes named by `--ignore`.
fn split_ignored(args: &[String]) -> (Vec<&String>, Vec<&str>) {
    let (mut dirs, mut ignore) = (Vec::new(), Vec::new());
    let mut it = args.iter();
    while let Some(x) = it.next() {
        match (x.as_str(), it.clone().next()) {
            ("--ignore", Some(name)) => {
                ignore.push(name.as_str());
                it.next();
            }
            _ => dirs.push(x),
        }
    }
    (dirs, ignore)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (dirs, ignore) = split_ignored(&args);
    let [a, b] = dirs.as_slice() else {
        eprintln!("usage: compare_job_files DIR_A DIR_B [--ignore ATTR ...]");
        return ExitCode::from(2);
    };
    let left_out: Vec<&str> = PROVENANCE.iter().copied().chain(ignore).collect();
    let (fa, fb) = (job_files(Path::new(a)), job_files(Path::new(b)));
    let names = |v: &[PathBuf]| -> Vec<String> {
        v.iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect()
    };
    if names(&fa) != names(&fb) {
        eprintln!(
            "different job sets:\n  {a}: {:?}\n  {b}: {:?}",
            names(&fa),
            names(&fb)
        );
        return ExitCode::FAILURE;
    }
    let mut differ = 0;
    let mut lines = 0;
    for (pa, pb) in fa.iter().zip(&fb) {
        let da = sweep::store::dump(pa, &left_out).expect("dump A");
        let db = sweep::store::dump(pb, &left_out).expect("dump B");
        lines += da.len();
        if da != db {
            differ += 1;
            let first = da.iter().zip(&db).find(|(x, y)| x != y);
            eprintln!("{} differs; first: {first:?}", pa.display());
        }
    }
    println!(
        "{} job files compared ({lines} objects, {left_out:?} left out): {}",
        fa.len(),
        if differ == 0 {
            "all identical".to_string()
        } else {
            format!("{differ} differ")
        }
    );
    if differ == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
