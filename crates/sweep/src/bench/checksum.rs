//! `sweep bench checksum DIR`: what the content digests cost on a results directory's
//! files: per file, the median time to hash its content ([`store::digest`]) beside the
//! median time to read it as aggregation does (layout check and full read, digest
//! included), and the files' total size. Prints figures; asserts nothing (the machine is
//! shared: targets belong here, not in tests).

use crate::output;
use crate::results::sweep_dir::SweepDir;
use crate::store::{self, digest};
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `sweep bench checksum`.
#[derive(clap::Args, Debug)]
#[command(after_help = "Example:
  sweep run sweeps/quick.json --out /tmp/q && sweep aggregate /tmp/q && sweep bench checksum /tmp/q")]
pub struct ChecksumArgs {
    /// A results directory with job files (and, after `sweep aggregate`, summary.h5).
    pub dir: PathBuf,
    /// Timed repetitions per file (the median is reported).
    #[arg(long, default_value_t = 7)]
    pub repeats: usize,
}

/// Runs the benchmark and prints one line per kind of file.
pub fn run(a: &ChecksumArgs) -> Result<()> {
    anyhow::ensure!(a.repeats >= 1, "--repeats must be at least 1");
    let dir = SweepDir::new(&a.dir);
    let jobs = job_files(&dir)?;
    if jobs.is_empty() {
        bail!("{}: no job files to time", dir.jobs_dir().display());
    }
    let read_job = |p: &Path| store::read_job(p).map(|_| ());
    line("job file", &jobs, a.repeats, &read_job)?;
    let summary = dir.summary();
    if summary.exists() {
        let read_summary = |p: &Path| store::read_summary(p).map(|_| ());
        line("summary.h5", &[summary], a.repeats, &read_summary)?;
    }
    Ok(())
}

fn job_files(dir: &SweepDir) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let listing = std::fs::read_dir(dir.jobs_dir())
        .with_context(|| format!("listing {}", dir.jobs_dir().display()))?;
    for entry in listing {
        let p = entry?.path();
        if p.extension().is_some_and(|e| e == "h5") {
            out.push(p);
        }
    }
    out.sort();
    Ok(out)
}

/// Medians over files of the per-file median times, and the digest's share of the read.
fn line(
    kind: &str,
    files: &[PathBuf],
    repeats: usize,
    read: &dyn Fn(&Path) -> Result<(), store::StoreError>,
) -> Result<()> {
    let mut hash = Vec::new();
    let mut full = Vec::new();
    let mut bytes = 0;
    for p in files {
        bytes += std::fs::metadata(p)?.len();
        let file = hdf5::File::open(p).with_context(|| format!("opening {}", p.display()))?;
        hash.push(median_seconds(repeats, || {
            digest::content_digest(&file)
                .map(|_| ())
                .map_err(Into::into)
        })?);
        full.push(median_seconds(repeats, || read(p).map_err(Into::into))?);
    }
    let (h, r) = (median(&mut hash), median(&mut full));
    output::line(&format!(
        "{kind}: {} files, {:.1} kB each on average; digest {:.2} ms, full read {:.2} ms \
         (digest included: {:.0} % of the read), median per file",
        files.len(),
        bytes as f64 / files.len() as f64 / 1e3,
        h * 1e3,
        r * 1e3,
        100.0 * h / r
    ));
    Ok(())
}

fn median_seconds(repeats: usize, mut f: impl FnMut() -> Result<()>) -> Result<f64> {
    let mut t = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let start = Instant::now();
        f()?;
        t.push(start.elapsed().as_secs_f64());
    }
    Ok(median(&mut t))
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}
