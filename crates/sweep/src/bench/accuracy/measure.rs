//! Runs the accuracy benchmark's jobs, in parallel, and reduces each run to the figures the
//! statistics need: the saturated flux, the velocity distribution and the wall time.
//!
//! Owns the thread pool, the thread CPU clock and the progress lines on stderr. Each run is
//! timed on its own thread: its wall seconds (one core's, inflated if other work shares the
//! core) and its thread's CPU seconds (what it would take on an idle core), so the
//! parallelism changes the elapsed time of the benchmark, not the figures; every result
//! apart from the times is the same for any thread count.

use super::plan::{self, Budget, SceneRun, SCENES};
use anyhow::{anyhow, Context, Result};
use rayon::prelude::*;
use sediment_core::perf::{self, TimedOutput};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::Instant;

/// One run reduced at one length.
#[derive(Debug, Clone)]
pub struct RunFigures {
    /// The length (t0).
    pub t_end: f64,
    /// Wall seconds of the run up to this length, one core.
    pub wall_seconds: f64,
    /// CPU seconds of the run's thread up to this length.
    pub cpu_seconds: f64,
    /// Events up to this length.
    pub events: u64,
    /// Saturated flux of this run (MSER truncation, mean of the rest).
    pub q_sat: f64,
    /// Probability of each velocity bin over the steady part, with the underflow first
    /// and the overflow last (bins + 2 values summing to 1).
    pub pdf: Vec<f64>,
    /// Number of grains.
    pub n_grains: usize,
}

/// What every job produced, in the order of `jobs`.
pub struct Measurements {
    /// Per job, one entry per requested length (ascending).
    pub runs: Vec<Vec<RunFigures>>,
    /// Elapsed wall seconds of the whole benchmark.
    pub elapsed_seconds: f64,
}

impl Measurements {
    /// The figures of the run of `scene`, `config`, `seed` at `t_end`.
    pub fn get(
        &self,
        jobs: &[SceneRun],
        scene: usize,
        config: plan::NumericsSetting,
        seed: u64,
        t_end: f64,
    ) -> Option<&RunFigures> {
        let k = jobs
            .iter()
            .position(|j| j.scene == scene && j.config == config && j.seed == seed)?;
        self.runs[k].iter().find(|r| r.t_end == t_end)
    }
}

/// Runs every job on `threads` worker threads, the most expensive-looking first.
pub fn run_all(budget: &Budget, jobs: &[SceneRun], threads: usize) -> Result<Measurements> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("building the thread pool")?;
    // Resting contacts cost ~1/t_c events per t0: long, fine-t_c runs go first so that
    // no single one is left running alone at the end.
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    let cost = |j: &SceneRun| j.t_ends.last().copied().unwrap_or(0.0) / j.config.t_c;
    order.sort_by(|&a, &b| cost(&jobs[b]).total_cmp(&cost(&jobs[a])).then(a.cmp(&b)));
    let done = AtomicUsize::new(0);
    // After a failure the remaining runs are skipped: the benchmark fails either way, and a
    // full run is hours long.
    let failed = AtomicBool::new(false);
    let start = Instant::now();
    let results: Vec<(usize, Result<Vec<RunFigures>>)> = pool.install(|| {
        order
            .par_iter()
            .with_max_len(1)
            .filter(|_| !failed.load(Ordering::Relaxed))
            .map(|&k| {
                let r = run_one(budget, &jobs[k]);
                if r.is_err() {
                    failed.store(true, Ordering::Relaxed);
                }
                let n = done.fetch_add(1, Ordering::Relaxed) + 1;
                eprintln!(
                    "[{n}/{}] {}: {}",
                    jobs.len(),
                    label(&jobs[k]),
                    match &r {
                        Ok(f) => f.last().map_or(String::new(), |f| format!(
                            "{} t0 in {:.1} s ({:.1} s of CPU)",
                            f.t_end, f.wall_seconds, f.cpu_seconds
                        )),
                        Err(e) => format!("failed: {e:#}"),
                    }
                );
                (k, r)
            })
            .collect()
    });
    let mut runs: Vec<Option<Vec<RunFigures>>> = vec![None; jobs.len()];
    for (k, r) in results {
        runs[k] = Some(r?);
    }
    let runs = runs
        .into_iter()
        .enumerate()
        .map(|(k, r)| r.with_context(|| format!("{} was not run", label(&jobs[k]))))
        .collect::<Result<Vec<_>>>()?;
    Ok(Measurements {
        runs,
        elapsed_seconds: start.elapsed().as_secs_f64(),
    })
}

/// A job in words, for progress lines and errors.
pub fn label(j: &SceneRun) -> String {
    let c = &j.config;
    format!(
        "{} t_c={:e} dt_drag={} {:?} sleep={} seed {}",
        SCENES[j.scene].name,
        c.t_c,
        c.dt_drag,
        c.scheme,
        if c.sleep { "on" } else { "off" },
        j.seed
    )
    .to_lowercase()
}

fn run_one(budget: &Budget, job: &SceneRun) -> Result<Vec<RunFigures>> {
    let s = plan::scenario(budget, job);
    let outs =
        perf::run_to_lengths(&s, &job.t_ends, thread_cpu_seconds).with_context(|| label(job))?;
    outs.iter()
        .map(|o| reduce(o).with_context(|| format!("{} at t_end = {}", label(job), o.t_end)))
        .collect()
}

fn reduce(o: &TimedOutput) -> Result<RunFigures> {
    let out = &o.output;
    let steady = out
        .steady
        .as_ref()
        .ok_or_else(|| anyhow!("no steady state: the flux series is too short to analyse"))?;
    let pdf = out
        .pdf
        .as_ref()
        .ok_or_else(|| anyhow!("no velocity PDF in the run's output"))?;
    Ok(RunFigures {
        t_end: o.t_end,
        wall_seconds: o.wall_seconds,
        cpu_seconds: o.cpu_seconds,
        events: o.events,
        q_sat: steady.q_sat,
        pdf: probabilities(pdf, out.n_grains),
        n_grains: out.n_grains,
    })
}

/// CPU time of the calling thread (POSIX `CLOCK_THREAD_CPUTIME_ID`), in seconds.
///
/// Why `unsafe`: std has no thread CPU clock, and on this shared machine identical runs of
/// the quick benchmark differed 3× in wall time while their CPU times agreed; comparisons
/// of cost must not depend on who else holds the core. One libc call, nothing retained.
pub fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the call only writes it.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

/// The PDF as probabilities of underflow, each bin and overflow. The engine's density is
/// normalised over the in-range samples; the tails are grain samples out of range.
fn probabilities(pdf: &sediment_core::VelocityPdf, n_grains: usize) -> Vec<f64> {
    let total = (pdf.samples as f64 * n_grains as f64).max(1.0);
    let (under, over) = (pdf.underflow as f64 / total, pdf.overflow as f64 / total);
    let in_range = (1.0 - under - over).max(0.0);
    let mut p = Vec::with_capacity(pdf.density.len() + 2);
    p.push(under);
    p.extend(
        pdf.density
            .iter()
            .zip(pdf.v_edges.windows(2))
            .map(|(d, w)| d * (w[1] - w[0]) * in_range),
    );
    p.push(over);
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_cpu_clock_advances_with_work() {
        let t0 = thread_cpu_seconds();
        let mut x = 0u64;
        for i in 0..5_000_000u64 {
            x = x.wrapping_mul(31).wrapping_add(i);
        }
        std::hint::black_box(x);
        let t1 = thread_cpu_seconds();
        assert!(t0.is_finite() && t1 > t0, "{t0} -> {t1}");
    }

    #[test]
    fn probabilities_sum_to_one_with_the_tails() {
        let pdf = sediment_core::VelocityPdf {
            v_edges: vec![0.0, 1.0, 2.0],
            height_edges: vec![0.0, 16.0],
            density: vec![0.25, 0.75],
            underflow: 2,
            overflow: 6,
            samples: 4,
            // 4 samples x 10 grains = 40 grain samples, 32 in range.
        };
        let p = probabilities(&pdf, 10);
        assert_eq!(p.len(), 4);
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!((p[0] - 0.05).abs() < 1e-12 && (p[3] - 0.15).abs() < 1e-12);
        assert!((p[1] - 0.2).abs() < 1e-12 && (p[2] - 0.6).abs() < 1e-12);
    }
}
