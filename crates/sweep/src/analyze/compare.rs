//! `sweep compare REF DIR`: does a sweep reproduce a reference sweep, point by point?
//!
//! This is the bias test of a numerical shortcut (a sleeping scheme, a velocity floor, a
//! larger t_c): run the shortcut as a sweep with the reference's settings otherwise, then
//! compare. For every (ensemble, u*) point both sweeps have, over the seeds of each:
//! - **scalars** (q_sat, q_creep, q_saltation, transient length): the difference of the
//!   seed means in units of its standard error, z = (test − ref) / √(sem_ref² + sem_test²);
//!   |z| > 2 is flagged. Seeds without a steady state are left out of that statistic.
//! - **the velocity PDF**: a permutation test on the seeds' own PDFs. The statistic is
//!   T = Σ over bins of the squared difference of the two seed means over its variance (the
//!   bins where the seeds vary); its null distribution comes from every relabelling of the
//!   pooled seeds into two groups of the same sizes (all of them up to 20 000, else 20 000
//!   drawn with a fixed seed), and p is the share with T at least the observed one. p < 0.05
//!   is flagged. A permutation test needs no assumption about how the bins correlate. With
//!   it, the total variation distance of the two ensemble PDFs says how large a resolved
//!   difference is (the share of samples in other bins).
//! - **cost**: the ratio of the mean events per job (deterministic) and of the mean wall
//!   seconds per job (as measured, so it depends on what else the machine ran).
//!
//! It reads the test sweep's job files (each seed's record) and the reference's, or, when
//! the reference has none left (a committed overnight sweep keeps only its `summary.h5`),
//! the reference's summary: its per-job q_sat and transient length, its ensembles' q_creep
//! and q_saltation moments and its wall seconds. From a summary there is no PDF test (it
//! keeps only the ensemble PDF) and no event ratio (it keeps no event counts). It writes
//! nothing.
//!
//! `until`: both sweeps read over the same window, every job's scalars as if its run had
//! ended at t = `until` ([`super::window`]); it needs both sweeps' job files. Runs of
//! different lengths compare only this way where q still relaxes.
//!
//! A continuation sweep's branch ensembles (`log;branch=up`) are compared with the
//! reference's ensemble of the same label, else with the fresh ensemble they continue
//! (`log`): a continued sweep against the same grid run fresh.

use super::aggregate::{self, grouped};
use super::stats::{self, MeanSem};
use super::window;
use crate::define::Branch;
use crate::results::sweep_dir::SweepDir;
use crate::store::{self, JobRecord, Summary};
use anyhow::{bail, Context};
use rand::seq::SliceRandom;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use sediment_core::SplitCriterion;
use serde::Serialize;
use std::collections::BTreeMap;

/// |z| beyond which a scalar difference is flagged.
pub const Z_FLAG: f64 = 2.0;
/// Permutation p below which a PDF difference is flagged.
pub const P_FLAG: f64 = 0.05;
/// Relabellings enumerated in full up to this many; drawn at random beyond.
const MAX_PERMUTATIONS: usize = 20_000;

/// One scalar statistic at one point.
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    /// What is compared (`q_sat`, `q_creep`, `q_saltation`, `transient`).
    pub name: &'static str,
    /// Reference: seeds, mean, standard error.
    pub reference: MeanSem,
    /// Test sweep: the same.
    pub test: MeanSem,
    /// (test − ref) / combined standard error (0 when both agree exactly).
    pub z: f64,
}

/// The PDF test at one point.
#[derive(Debug, Clone, Serialize)]
pub struct PdfTest {
    /// Bins where the seeds' PDFs vary (those in T).
    pub bins: usize,
    /// The observed statistic.
    pub t: f64,
    /// Share of relabellings with T at least the observed one.
    pub p: f64,
    /// Relabellings evaluated.
    pub permutations: usize,
    /// How far apart the two ensemble PDFs are: the total variation distance, half the
    /// integral of |p_test − p_ref| (the share of samples that would have to move bin; 0
    /// to 1). The test says whether a difference is resolved, this how large it is.
    pub tv_distance: f64,
}

/// Everything compared at one (ensemble, u*) point.
#[derive(Debug, Clone, Serialize)]
pub struct PointComparison {
    /// Ensemble label.
    pub ensemble: String,
    /// Shear velocity.
    pub u_star: f64,
    /// The scalar statistics.
    pub scalars: Vec<Difference>,
    /// The PDF test (None: the two sweeps bin velocities differently, too few seeds, or
    /// a reference read from its summary).
    pub pdf: Option<PdfTest>,
    /// Mean events per job, test / reference (NaN, `null` in JSON, for a reference read
    /// from its summary).
    pub events_ratio: f64,
    /// Mean wall seconds per job, test / reference.
    pub wall_ratio: f64,
}

impl PointComparison {
    /// Whether any statistic here is flagged.
    pub fn flagged(&self) -> bool {
        self.scalars.iter().any(|d| d.z.abs() > Z_FLAG)
            || self.pdf.as_ref().is_some_and(|p| p.p < P_FLAG)
    }
}

/// The comparison of two sweeps: every point both have, in the test sweep's order.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// Reference sweep's name.
    pub reference: String,
    /// Test sweep's name.
    pub test: String,
    /// Where the reference's seeds were read: `job files` or `summary.h5`.
    pub reference_source: &'static str,
    /// The points.
    pub points: Vec<PointComparison>,
}

/// The scalar statistics compared, in table order.
const SCALARS: [&str; 4] = ["q_sat", "q_creep", "q_saltation", "transient"];

/// One sweep at one point, as the comparison uses it: each of [`SCALARS`]' moments over
/// the seeds, the seeds' own PDFs where it has them, and its mean cost per job.
struct Side {
    scalars: [MeanSem; 4],
    pdf: Option<SeedPdfs>,
    /// Mean events per job (NaN: not recorded).
    events: f64,
    /// Mean wall seconds per job.
    wall: f64,
}

/// The seeds' PDFs over common bin edges.
struct SeedPdfs {
    edges: Vec<f64>,
    seeds: Vec<Vec<f64>>,
}

/// A sweep's points: per ensemble label, (u*, side) in ascending u*.
type Points = BTreeMap<String, Vec<(f64, Side)>>;

/// Compares the finished jobs of `test` with those of `reference` (or, when `reference`
/// has no job files but a summary.h5, with that), each job read up to `until` if given.
pub fn run(
    reference: &SweepDir,
    test: &SweepDir,
    until: Option<f64>,
) -> anyhow::Result<Comparison> {
    let (test_name, test_points) = from_job_files(test, until)?;
    let from_jobs = has_job_files(reference) || !reference.summary().exists();
    if until.is_some() && !from_jobs {
        bail!(
            "--until reads every job's q(t) again, and {} has only its summary.h5, no job files",
            reference.root.display()
        );
    }
    let (ref_name, ref_points, reference_source) = if from_jobs {
        let (name, points) = from_job_files(reference, until)?;
        (name, points, "job files")
    } else {
        let path = reference.summary();
        let sm = store::read_summary(&path)
            .with_context(|| format!("reading the reference's {}", path.display()))?;
        (sm.sweep_name.clone(), from_summary(&sm), "summary.h5")
    };
    let mut points = Vec::new();
    for (label, test_at) in &test_points {
        // A continuation's branch is compared with the reference's own branch, else with
        // the fresh ensemble it continues (`log;branch=up` against `log`).
        let Some(ref_at) = ref_points
            .get(label)
            .or_else(|| ref_points.get(Branch::strip(label)))
        else {
            continue;
        };
        for (u, t) in test_at {
            if let Some((_, r)) = ref_at.iter().find(|(v, _)| v.to_bits() == u.to_bits()) {
                points.push(compare_point(label, *u, r, t));
            }
        }
    }
    if points.is_empty() {
        bail!(
            "{} and {} share no (ensemble, u*) point: nothing to compare",
            reference.root.display(),
            test.root.display()
        );
    }
    Ok(Comparison {
        reference: ref_name,
        test: test_name,
        reference_source,
        points,
    })
}

/// Whether `dir/jobs` holds any job file (a damaged one included: that is an error to
/// report, not a reason to read the summary instead).
fn has_job_files(dir: &SweepDir) -> bool {
    std::fs::read_dir(dir.jobs_dir()).is_ok_and(|entries| {
        entries
            .flatten()
            .any(|e| e.path().extension().is_some_and(|x| x == "h5"))
    })
}

/// A sweep's points from its finished job files, each read up to `until` if given.
fn from_job_files(dir: &SweepDir, until: Option<f64>) -> anyhow::Result<(String, Points)> {
    let aggregate::Finished {
        expanded: def,
        mut records,
        ..
    } = aggregate::finished_records(dir)?;
    if let Some(t) = until {
        for (job, record) in &mut records {
            *record = window::until(job, record, &dir.job_h5(&job.id), t)?;
        }
    }
    let points = grouped(&records)
        .into_iter()
        .map(|(label, at)| {
            let sides = at.iter().map(|(u, rs)| (*u, side_of_records(rs))).collect();
            (label, sides)
        })
        .collect();
    Ok((def.def.name, points))
}

fn side_of_records(rs: &[&JobRecord]) -> Side {
    type Pick = fn(&JobRecord) -> f64;
    // In SCALARS' order.
    let picks: [Pick; 4] = [
        |r| r.q_sat,
        |r| r.regimes.free_flight.q_creep_sat,
        |r| r.regimes.free_flight.q_saltation_sat,
        |r| r.transient_length,
    ];
    let same_bins = rs.iter().all(|r| r.pdf_edges == rs[0].pdf_edges);
    let pdf = same_bins.then(|| SeedPdfs {
        edges: rs[0].pdf_edges.clone(),
        seeds: rs.iter().map(|r| r.pdf.clone()).collect(),
    });
    let mean_of = |pick: Pick| stats::mean(&rs.iter().map(|r| pick(r)).collect::<Vec<_>>());
    Side {
        scalars: picks.map(|pick| moments(&finite(rs.iter().map(|r| pick(r))))),
        pdf,
        events: mean_of(|r| r.meta.events as f64),
        wall: mean_of(|r| r.meta.wall_seconds),
    }
}

/// A sweep's points from its summary.h5: q_sat and the transient length from the per-job
/// columns (the same moments as from the job files), q_creep and q_saltation from the
/// ensembles' moments (their seed count taken as q_sat's), no PDFs, no event counts.
fn from_summary(sm: &Summary) -> Points {
    let jobs = &sm.jobs;
    let mut points = Points::new();
    for e in &sm.ensembles {
        let at = e.u_star.iter().enumerate().map(|(i, &u)| {
            let here: Vec<usize> = (0..jobs.job_id.len())
                .filter(|&k| jobs.ensemble[k] == e.label && jobs.u_star[k].to_bits() == u.to_bits())
                .collect();
            let column = |c: &[f64]| moments(&finite(here.iter().map(|&k| c[k])));
            let q_sat = column(&jobs.q_sat);
            let ensemble_moments = |mean: &[f64], sem: &[f64]| MeanSem {
                n: q_sat.n,
                mean: mean.get(i).copied().unwrap_or(f64::NAN),
                sem: sem.get(i).copied().unwrap_or(f64::NAN),
            };
            let r = e.regimes.split(SplitCriterion::FreeFlight);
            let side = Side {
                // In SCALARS' order.
                scalars: [
                    q_sat,
                    ensemble_moments(&r.q_creep_mean, &r.q_creep_sem),
                    ensemble_moments(&r.q_saltation_mean, &r.q_saltation_sem),
                    column(&jobs.transient_length),
                ],
                pdf: None,
                events: f64::NAN,
                wall: stats::mean(
                    &here
                        .iter()
                        .map(|&k| jobs.wall_seconds[k])
                        .collect::<Vec<_>>(),
                ),
            };
            (u, side)
        });
        points.insert(e.label.clone(), at.collect());
    }
    points
}

fn compare_point(label: &str, u_star: f64, reference: &Side, test: &Side) -> PointComparison {
    let scalars = SCALARS
        .iter()
        .zip(reference.scalars.iter().zip(&test.scalars))
        .map(|(name, (a, b))| difference_of(name, *a, *b))
        .collect();
    let pdf = match (&reference.pdf, &test.pdf) {
        (Some(a), Some(b)) if a.edges == b.edges => {
            let widths: Vec<f64> = a.edges.windows(2).map(|w| w[1] - w[0]).collect();
            pdf_test(&a.seeds, &b.seeds, &widths)
        }
        _ => None,
    };
    PointComparison {
        ensemble: label.to_string(),
        u_star,
        scalars,
        pdf,
        events_ratio: test.events / reference.events,
        wall_ratio: test.wall / reference.wall,
    }
}

fn finite(values: impl Iterator<Item = f64>) -> Vec<f64> {
    values.filter(|v| v.is_finite()).collect()
}

/// The z-score of `test` against `reference` (seed values of one statistic).
pub fn difference(name: &'static str, reference: &[f64], test: &[f64]) -> Difference {
    difference_of(name, moments(reference), moments(test))
}

/// The z-score of one statistic from the two sides' moments.
fn difference_of(name: &'static str, a: MeanSem, b: MeanSem) -> Difference {
    let delta = b.mean - a.mean;
    let sigma = (a.sem.powi(2) + b.sem.powi(2)).sqrt();
    let z = if delta == 0.0 { 0.0 } else { delta / sigma };
    Difference {
        name,
        reference: a,
        test: b,
        z,
    }
}

fn moments(values: &[f64]) -> MeanSem {
    let MeanSem { n, mean, sem } = stats::mean_sem(values);
    MeanSem { n, mean, sem }
}

/// The permutation test of two groups of per-seed PDFs (each a density over the same
/// bins, of these `widths`); None if either group has fewer than two seeds.
pub fn pdf_test(reference: &[Vec<f64>], test: &[Vec<f64>], widths: &[f64]) -> Option<PdfTest> {
    let (na, nb) = (reference.len(), test.len());
    if na < 2 || nb < 2 {
        return None;
    }
    let pooled: Vec<&[f64]> = reference.iter().chain(test).map(|v| v.as_slice()).collect();
    let bins = pooled[0].len();
    let varying: Vec<usize> = (0..bins)
        .filter(|&k| pooled.iter().any(|v| v[k] != pooled[0][k]))
        .collect();
    let observed: Vec<usize> = (0..na).collect();
    let t_obs = statistic(&pooled, &observed, &varying);
    let labellings = relabellings(na + nb, na);
    let at_least = labellings
        .iter()
        .filter(|g| statistic(&pooled, g, &varying) >= t_obs * (1.0 - 1e-12))
        .count();
    let mean_of =
        |group: &[Vec<f64>], k: usize| stats::mean(&group.iter().map(|v| v[k]).collect::<Vec<_>>());
    let tv_distance = 0.5
        * (0..bins)
            .map(|k| (mean_of(test, k) - mean_of(reference, k)).abs() * widths[k])
            .sum::<f64>();
    Some(PdfTest {
        bins: varying.len(),
        t: t_obs,
        p: at_least as f64 / labellings.len() as f64,
        permutations: labellings.len(),
        tv_distance,
    })
}

/// T for the split of `pooled` into `group` (indices) and the rest: Σ over `bins` of
/// (mean_a − mean_b)² / (var_a / n_a + var_b / n_b), bins with no variance left out.
fn statistic(pooled: &[&[f64]], group: &[usize], bins: &[usize]) -> f64 {
    let mut in_group = vec![false; pooled.len()];
    for &i in group {
        in_group[i] = true;
    }
    let mut t = 0.0;
    let mut a = Vec::with_capacity(group.len());
    let mut b = Vec::with_capacity(pooled.len() - group.len());
    for &k in bins {
        a.clear();
        b.clear();
        for (i, v) in pooled.iter().enumerate() {
            if in_group[i] {
                a.push(v[k]);
            } else {
                b.push(v[k]);
            }
        }
        let (ma, mb) = (stats::mean(&a), stats::mean(&b));
        let var = stats::sample_variance(&a, ma) / a.len() as f64
            + stats::sample_variance(&b, mb) / b.len() as f64;
        if var > 0.0 {
            t += (ma - mb).powi(2) / var;
        }
    }
    t
}

/// Groups of `k` out of `n` indices: every one if there are at most
/// [`MAX_PERMUTATIONS`] (the observed split `0..k` among them), else that many drawn
/// with a fixed seed, the observed split first.
fn relabellings(n: usize, k: usize) -> Vec<Vec<usize>> {
    if binomial(n, k) <= MAX_PERMUTATIONS as f64 {
        let mut out = Vec::new();
        combinations(n, k, 0, &mut Vec::new(), &mut out);
        return out;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(0x5eed);
    let mut all: Vec<usize> = (0..n).collect();
    let mut out = vec![(0..k).collect::<Vec<_>>()];
    while out.len() < MAX_PERMUTATIONS {
        all.shuffle(&mut rng);
        out.push(all[..k].to_vec());
    }
    out
}

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

fn combinations(n: usize, k: usize, start: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
    if cur.len() == k {
        out.push(cur.clone());
        return;
    }
    for i in start..n {
        if n - i < k - cur.len() {
            break;
        }
        cur.push(i);
        combinations(n, k, i + 1, cur, out);
        cur.pop();
    }
}

/// The comparison as a table: one block per point, flagged lines marked `!`.
pub fn table(c: &Comparison) -> String {
    let mut s = format!(
        "{} against the reference {} (read from its {})\n",
        c.test, c.reference, c.reference_source
    );
    s.push_str(&format!(
        "{:<12} {:>6}  {:<12} {:>24} {:>24} {:>8}\n",
        "ensemble", "u*", "statistic", "reference", "test", "z"
    ));
    let pm = |m: &MeanSem| format!("{:.4e} ± {:.1e} ({})", m.mean, m.sem, m.n);
    let mut flagged = 0;
    for p in &c.points {
        for d in &p.scalars {
            let mark = if d.z.abs() > Z_FLAG { " !" } else { "" };
            s.push_str(&format!(
                "{:<12} {:>6}  {:<12} {:>24} {:>24} {:>8.2}{mark}\n",
                p.ensemble,
                p.u_star,
                d.name,
                pm(&d.reference),
                pm(&d.test),
                d.z
            ));
        }
        match &p.pdf {
            Some(t) => {
                let mark = if t.p < P_FLAG { " !" } else { "" };
                s.push_str(&format!(
                    "{:<12} {:>6}  {:<12} T = {:.1} over {} bins, permutation p = {:.3} ({} relabellings); distance {:.4}{mark}\n",
                    p.ensemble, p.u_star, "pdf", t.t, t.bins, t.p, t.permutations, t.tv_distance
                ));
            }
            None => s.push_str(&format!(
                "{:<12} {:>6}  {:<12} not compared (different bins, fewer than 2 seeds, or a reference without job files)\n",
                p.ensemble, p.u_star, "pdf"
            )),
        }
        let events = if p.events_ratio.is_nan() {
            "events not recorded".to_string()
        } else {
            format!("events {:.3}×", p.events_ratio)
        };
        s.push_str(&format!(
            "{:<12} {:>6}  {:<12} {events}, wall {:.3}× the reference's per job\n",
            p.ensemble, p.u_star, "cost", p.wall_ratio
        ));
        flagged += usize::from(p.flagged());
    }
    s.push_str(&format!(
        "{flagged} of {} points flagged (|z| > {Z_FLAG} or PDF p < {P_FLAG})\n",
        c.points.len()
    ));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_branch_is_matched_with_the_fresh_ensemble_it_continues() {
        assert_eq!(Branch::strip("log;branch=up"), "log");
        assert_eq!(
            Branch::strip("log;fluid.kappa=0.4;branch=down"),
            "log;fluid.kappa=0.4"
        );
        assert_eq!(Branch::strip("log;fluid.kappa=0.4"), "log;fluid.kappa=0.4");
    }

    #[test]
    fn equal_samples_give_z_zero_and_a_shift_is_flagged() {
        let a = [1.0, 1.1, 0.9, 1.05, 0.95];
        assert_eq!(difference("q_sat", &a, &a).z, 0.0);
        let shifted: Vec<f64> = a.iter().map(|x| x + 1.0).collect();
        let d = difference("q_sat", &a, &shifted);
        // Combined sem = √2 · 0.0354; a shift of 1 is z ≈ 20.
        assert!(d.z > 15.0 && d.z < 25.0, "z = {}", d.z);
    }

    #[test]
    fn an_exact_zero_against_a_scattered_reference_is_flagged() {
        let d = difference("q_sat", &[0.018, 0.020, 0.019, 0.021], &[0.0; 4]);
        assert!(d.z < -Z_FLAG, "z = {}", d.z);
    }

    #[test]
    fn relabellings_enumerate_every_split_once() {
        let all = relabellings(10, 5);
        assert_eq!(all.len(), 252);
        assert_eq!(all[0], vec![0, 1, 2, 3, 4]);
        let mut sorted = all.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), 252);
        assert_eq!(relabellings(40, 20).len(), MAX_PERMUTATIONS);
    }

    /// PDFs of seeds drawn from one distribution: the test should not flag them more
    /// often than its level; a shifted peak must be flagged.
    #[test]
    fn pdf_test_holds_its_level_and_sees_a_shift() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let pdf = |rng: &mut ChaCha8Rng, centre: f64| -> Vec<f64> {
            use rand::Rng;
            // A density over 20 bins of width 1.
            let mut h = vec![0.0; 20];
            for _ in 0..400 {
                let x: f64 = centre + rng.random_range(-3.0..3.0) + rng.random_range(-3.0..3.0);
                h[(x.clamp(0.0, 19.999)) as usize] += 1.0 / 400.0;
            }
            h
        };
        let mut rejected = 0;
        let trials = 100;
        for _ in 0..trials {
            let a: Vec<_> = (0..5).map(|_| pdf(&mut rng, 10.0)).collect();
            let b: Vec<_> = (0..5).map(|_| pdf(&mut rng, 10.0)).collect();
            rejected += usize::from(pdf_test(&a, &b, &[1.0; 20]).unwrap().p < P_FLAG);
        }
        // Level 5 %: 100 trials give 5 ± 2.2; 12 or more would be 3σ off.
        assert!(
            rejected < 12,
            "{rejected} of {trials} same-distribution pairs flagged"
        );
        let a: Vec<_> = (0..5).map(|_| pdf(&mut rng, 10.0)).collect();
        let b: Vec<_> = (0..5).map(|_| pdf(&mut rng, 11.0)).collect();
        let t = pdf_test(&a, &b, &[1.0; 20]).unwrap();
        assert!(t.p < P_FLAG, "a shifted peak: p = {}", t.p);
        // Two triangles of half-width 6 shifted by 1: about 1/6 of the mass moves.
        assert!(
            t.tv_distance > 0.1 && t.tv_distance < 0.25,
            "{}",
            t.tv_distance
        );
        let same = pdf_test(&a, &a, &[1.0; 20]).unwrap();
        assert_eq!((same.tv_distance, same.p), (0.0, 1.0));
        // The smallest p with 5 + 5 seeds is 2/252 (the split and its mirror image).
        assert!(t.p >= 2.0 / 252.0 - 1e-12);
    }
}
