//! Compares the job files of two results directories object by object: the same job ids,
//! and in each file the same groups, datasets and attributes with bit-identical values
//! (floats compared as bit patterns, through `sweep::store::dump`), except the provenance
//! attributes `git_commit` and `wall_seconds`, which say which binary ran and how long.
//!
//! `cargo run --release -p sweep --example compare_job_files -- DIR_A DIR_B [--ignore ATTR ...]`
//! (or `scripts/compare-job-files.sh DIR_A DIR_B [--ignore ATTR ...]`). Exits non-zero on
//! any difference. `--ignore` leaves out one more attribute, by name: what a change of the
//! identity scheme alters by design (`params_hash` when it changed on 2026-12-23).
//!
//! `--by-record GROUP` compares the objects below `GROUP` (and `GROUP` itself) not as
//! stored but as the records they read into, so that a layout change that moves values
//! between groups is checked value by value: `--by-record regimes` reads both sides'
//! regimes and flux splits with `sweep::store::read_job_regimes` (which reads the layout
//! before 2026-12-24 too) and reports, per field, in how many files it differs and by
//! how much. The root checksum is left out with it (the bytes changed by design). Groups
//! only one side has are reported, not failed.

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

/// `--by-record GROUP`, taken out of the arguments.
fn by_record(args: &mut Vec<String>) -> Option<String> {
    let k = args.iter().position(|a| a == "--by-record")?;
    let group = args.get(k + 1).cloned();
    args.drain(k..(k + 2).min(args.len()));
    group
}

/// Per field of the regimes and their splits: files where it differs, largest |a − b|.
type FieldDiffs = std::collections::BTreeMap<String, (usize, f64)>;

fn compare_regimes(pa: &Path, pb: &Path, diffs: &mut FieldDiffs) {
    use sediment_core::record::{Record, Value};
    let (a, b) = (
        sweep::store::read_job_regimes(pa).expect("regimes A"),
        sweep::store::read_job_regimes(pb).expect("regimes B"),
    );
    let mut pairs = vec![("regimes".to_string(), a.fields(), b.fields())];
    for c in sediment_core::SplitCriterion::ALL {
        pairs.push((
            format!("regimes/{}", c.name()),
            a.split(c).fields(),
            b.split(c).fields(),
        ));
    }
    let bits = |v: &Value| -> Vec<u64> {
        match v {
            Value::F64(x) => vec![x.to_bits()],
            Value::U64(x) => vec![*x],
            Value::F64s(x) => x.iter().map(|x| x.to_bits()).collect(),
            Value::U64s(x) => x.clone(),
            Value::Str(s) => s.bytes().map(u64::from).collect(),
        }
    };
    let floats = |v: &Value| -> Vec<f64> {
        match v {
            Value::F64(x) => vec![*x],
            Value::F64s(x) => x.clone(),
            _ => Vec::new(),
        }
    };
    for (group, fa, fb) in pairs {
        for ((name, va), (_, vb)) in fa.iter().zip(&fb) {
            if bits(va) == bits(vb) {
                continue;
            }
            let (xa, xb) = (floats(va), floats(vb));
            let worst = if xa.len() == xb.len() && !xa.is_empty() {
                xa.iter()
                    .zip(&xb)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max)
            } else {
                f64::NAN
            };
            let e = diffs.entry(format!("{group}/{name}")).or_insert((0, 0.0));
            e.0 += 1;
            e.1 = e.1.max(worst);
        }
    }
}

fn main() -> ExitCode {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let record_group = by_record(&mut args);
    let (dirs, mut ignore) = split_ignored(&args);
    if record_group.is_some() {
        ignore.push("content_sha256");
    }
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
    let mut fields = FieldDiffs::new();
    let outside = |d: Vec<String>| -> Vec<String> {
        match &record_group {
            Some(g) => d
                .into_iter()
                .filter(|l| !l.starts_with(&format!("/{g}")))
                .filter(|l| !l.starts_with("/grain_stress"))
                .collect(),
            None => d,
        }
    };
    for (pa, pb) in fa.iter().zip(&fb) {
        let da = outside(sweep::store::dump(pa, &left_out).expect("dump A"));
        let db = outside(sweep::store::dump(pb, &left_out).expect("dump B"));
        if record_group.is_some() {
            compare_regimes(pa, pb, &mut fields);
        }
        lines += da.len();
        if da != db {
            differ += 1;
            let first = da.iter().zip(&db).find(|(x, y)| x != y);
            eprintln!("{} differs; first: {first:?}", pa.display());
        }
    }
    for (name, (n, worst)) in &fields {
        println!(
            "{name}: differs in {n} of {} files (largest |a - b| {worst:e})",
            fa.len()
        );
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
