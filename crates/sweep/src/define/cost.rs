//! The cost model: a job's projected CPU time before it runs, and a sweep's remaining time
//! from those projections corrected by what its jobs have measured so far.
//!
//! Owns the measured cost table (CPU seconds per simulated t0 against profile and u*) and
//! the arithmetic of projections and ETAs. It reads no file and prints nothing: the runner,
//! the progress display and `sweep status` feed it jobs and measurements.
//!
//! **The prior.** [`LOG`] and [`PARABOLIC`] are the mean job seconds per t0 of the
//! standard scene (L = 32, six layers, N = 372) under the production numerics preset,
//! fitted to the committed sweeps that ran it: the mean, because a sweep's summed job time
//! is what a forecast has to get right. Between grid points the cost is interpolated in
//! log u* and log cost; outside, the nearest end holds. The measurements, the sweeps left
//! out and the table this one replaced are in docs/notes/cost-model.md;
//! `tests/committed_results.rs` recomputes the table and holds each sweep's projection
//! within 30 % of its summed job time.
//!
//! **Other boxes.** A job is projected as table × t_end × [`grain_factor`], (N ln N) /
//! (372 ln 372) for N grains: an event costs O(log N) in the event queue, and the events
//! per t0 grow as N at fixed u*. Not fitted (docs/notes/cost-model.md, *The grain factor*).
//!
//! **The correction.** Other numerics (a smaller t_c, sleeping), other boxes and another
//! machine move the cost by factors the table cannot know, so the ETA scales the
//! projections by the ratio of measured to projected time over the work already done
//! (finished jobs and the simulated time of running ones), per decade of projected cost
//! per t0 ([`Eta::new`]).

use crate::define::expand::SweepJob;
use sediment_core::scenario::InitialState;
use sediment_core::{Profile, Scenario};
use std::collections::BTreeMap;

/// Job seconds per t0 of the standard scene, log profile (quadratic drag): (u*, s/t0), the mean
/// over the committed sweeps under the preset (measured: docs/notes/cost-model.md).
pub const LOG: [(f64, f64); 23] = [
    (1.0, 0.0429),
    (1.2, 0.15),
    (1.25, 0.134),
    (1.3, 0.161),
    (1.35, 0.268),
    (1.4, 0.38),
    (1.45, 0.483),
    (1.5, 0.527),
    (1.6, 0.567),
    (1.75, 0.412),
    (2.0, 0.329),
    (2.5, 0.146),
    (3.0, 0.105),
    (4.0, 0.0549),
    (5.0, 0.034),
    (6.0, 0.0236),
    (8.0, 0.0198),
    (10.0, 0.0184),
    (12.0, 0.0178),
    (15.0, 0.0189),
    (20.0, 0.0312),
    (25.0, 0.0285),
    (30.0, 0.0486),
];

/// Job seconds per t0 of the standard scene, parabolic profile (linear drag): (u*, s/t0), the mean
/// over the committed sweeps under the preset (measured: docs/notes/cost-model.md).
pub const PARABOLIC: [(f64, f64); 22] = [
    (0.05, 0.0555),
    (0.06, 0.0455),
    (0.07, 0.0478),
    (0.08, 0.0566),
    (0.09, 0.131),
    (0.1, 0.341),
    (0.11, 0.383),
    (0.12, 0.441),
    (0.15, 0.453),
    (0.2, 0.384),
    (0.3, 0.201),
    (0.5, 0.11),
    (0.75, 0.0357),
    (1.0, 0.0242),
    (1.25, 0.0223),
    (1.5, 0.0203),
    (1.75, 0.0218),
    (2.0, 0.0195),
    (2.5, 0.0274),
    (3.0, 0.0396),
    (4.0, 0.0745),
    (5.0, 0.0883),
];

/// Grains of the standard scene, the table's N.
pub const STANDARD_GRAINS: f64 = 372.0;

/// The table's job seconds per t0 at `u_star`, interpolated in log–log.
pub fn seconds_per_t0(profile: Profile, u_star: f64) -> f64 {
    let table: &[(f64, f64)] = match profile {
        Profile::Log => &LOG,
        Profile::Parabolic => &PARABOLIC,
    };
    let (first, last) = (table[0], table[table.len() - 1]);
    if u_star.is_nan() || u_star <= first.0 {
        return first.1;
    }
    if u_star >= last.0 {
        return last.1;
    }
    let k = table.partition_point(|&(u, _)| u <= u_star);
    let ((u0, c0), (u1, c1)) = (table[k - 1], table[k]);
    let f = (u_star / u0).ln() / (u1 / u0).ln();
    (c0.ln() + f * (c1 / c0).ln()).exp()
}

/// Grains of a scenario's initial state, as the bed builder counts them.
pub fn grains(s: &Scenario) -> f64 {
    match &s.grains.init {
        InitialState::Bed { layers, .. } => s.bed_size(*layers) as f64,
        InitialState::Lattice { n, .. } => f64::from(*n),
        InitialState::Explicit { grains } => grains.len() as f64,
    }
}

/// The cost of a scenario's grains relative to the standard scene's at the same u* and
/// t_end: (N ln N) / (372 ln 372) (module docs, *Other boxes*).
pub fn grain_factor(s: &Scenario) -> f64 {
    let n = grains(s).max(2.0);
    n * n.ln() / (STANDARD_GRAINS * STANDARD_GRAINS.ln())
}

/// Projected job seconds of a whole scenario run.
pub fn projected_seconds(s: &Scenario) -> f64 {
    seconds_per_t0(s.fluid.profile, s.fluid.u_star) * s.run.t_end * grain_factor(s)
}

/// Projected job seconds of a sweep job.
pub fn projected(job: &SweepJob) -> f64 {
    projected_seconds(&job.scenario)
}

/// A sweep's forecast before anything runs (what `sweep prepare --dry-run` prints).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Forecast {
    /// Projected job seconds of every job.
    pub job_seconds: f64,
    /// Wall seconds on the given workers: the job seconds spread evenly, but never less
    /// than the dearest chain (a continuation sweep's links run in order on one worker;
    /// without continuation each job is a chain of its own).
    pub wall_seconds: f64,
}

/// The forecast of chains of jobs, each given as its links' projected seconds, on
/// `threads` workers.
pub fn forecast(chains: &[Vec<f64>], threads: usize) -> Forecast {
    let sums: Vec<f64> = chains.iter().map(|c| c.iter().sum()).collect();
    let job_seconds: f64 = sums.iter().sum();
    let longest = sums.iter().copied().fold(0.0, f64::max);
    Forecast {
        job_seconds,
        wall_seconds: (job_seconds / threads.max(1) as f64).max(longest),
    }
}

/// The decade of a job's projected seconds per t0: jobs of one decade share a measured
/// ratio in the ETA.
fn class(projected: f64, t_end: f64) -> i32 {
    let rate = projected / t_end;
    if rate > 0.0 && rate.is_finite() {
        rate.log10().floor() as i32
    } else {
        i32::MIN
    }
}

/// Where one job of a sweep stands, for the ETA.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Standing {
    /// Finished: its measured job seconds.
    Done { seconds: f64 },
    /// Running or interrupted: simulated time reached of `t_end`, and job seconds so far.
    Partial { t: f64, seconds: f64 },
    /// Not started.
    Pending,
}

/// The remaining time of a sweep: projections corrected by the measured work.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eta {
    /// Projected job seconds of the whole sweep (the table alone).
    pub projected_total: f64,
    /// The factor the projections of the work left were scaled by: measured / projected per
    /// decade of cost ([`Eta::new`]), averaged over that work (1 before anything is
    /// measured).
    pub correction: f64,
    /// Corrected job seconds still to run.
    pub remaining: f64,
    /// Corrected job seconds still to run of the dearest job left.
    pub longest: f64,
}

impl Eta {
    /// From each job's projection (whole run) and standing, with its `t_end`.
    ///
    /// The measured ratio is taken per decade of projected seconds per t0 ([`class`]): a
    /// shortcut that makes resting beds nearly free leaves moving ones as dear as they
    /// were, and one ratio for the sweep would carry the first onto the second. A decade
    /// with nothing measured yet takes the sweep's ratio, but never less than 1 (the table
    /// as it is): the ETA errs long rather than short until that decade is measured.
    pub fn new(jobs: &[(f64, f64, Standing)]) -> Eta {
        let mut done: BTreeMap<i32, (f64, f64)> = BTreeMap::new();
        let mut total = 0.0;
        for &(proj, t_end, st) in jobs {
            total += proj;
            let (seconds, share) = match st {
                Standing::Done { seconds } => (seconds, 1.0),
                Standing::Partial { t, seconds } if t > 0.0 => (seconds, (t / t_end).min(1.0)),
                _ => continue,
            };
            let d = done.entry(class(proj, t_end)).or_default();
            d.0 += seconds;
            d.1 += proj * share;
        }
        let (measured, projected_done) = done
            .values()
            .fold((0.0, 0.0), |a, d| (a.0 + d.0, a.1 + d.1));
        let sweep_ratio = if measured > 0.0 && projected_done > 0.0 {
            measured / projected_done
        } else {
            1.0
        };
        let ratio = |c: i32| match done.get(&c) {
            Some(&(m, p)) if m > 0.0 && p > 0.0 => m / p,
            _ => sweep_ratio.max(1.0),
        };
        let (mut left, mut left_corrected, mut longest) = (0.0, 0.0, 0.0f64);
        for &(proj, t_end, st) in jobs {
            let l = match st {
                Standing::Done { .. } => 0.0,
                Standing::Partial { t, .. } => proj * (1.0 - t / t_end).max(0.0),
                Standing::Pending => proj,
            };
            let corrected = l * ratio(class(proj, t_end));
            left += l;
            left_corrected += corrected;
            longest = longest.max(corrected);
        }
        let correction = if measured == 0.0 {
            1.0
        } else if left > 0.0 {
            left_corrected / left
        } else {
            sweep_ratio
        };
        Eta {
            projected_total: total,
            correction,
            remaining: left_corrected,
            longest,
        }
    }

    /// Wall seconds to finish on `threads` workers: the remaining work spread evenly, but
    /// never less than the dearest single job left.
    pub fn wall_seconds(&self, threads: usize) -> f64 {
        (self.remaining / threads.max(1) as f64).max(self.longest)
    }
}

/// Seconds as `1 h 23 min`, `4 min 5 s` or `12 s`.
pub fn human(seconds: f64) -> String {
    if !seconds.is_finite() {
        return "?".into();
    }
    let s = seconds.round() as u64;
    match s {
        0..=59 => format!("{s} s"),
        60..=3599 => format!("{} min {} s", s / 60, s % 60),
        _ => format!("{} h {} min", s / 3600, (s % 3600) / 60),
    }
}

/// `1 job`, `3 jobs`.
pub fn count(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_is_read_at_its_points_and_interpolated_between_them() {
        for (u, c) in LOG {
            assert!((seconds_per_t0(Profile::Log, u) - c).abs() < 1e-12 * c);
        }
        for (u, c) in PARABOLIC {
            assert!((seconds_per_t0(Profile::Parabolic, u) - c).abs() < 1e-12 * c);
        }
        // Geometric mean halfway in log u*: between the first two points at √(u0 · u1).
        let mid = seconds_per_t0(Profile::Log, (LOG[0].0 * LOG[1].0).sqrt());
        assert!((mid - (LOG[0].1 * LOG[1].1).sqrt()).abs() < 1e-9);
        // Beyond the ends the nearest end holds.
        assert_eq!(seconds_per_t0(Profile::Log, 0.5), LOG[0].1);
        assert_eq!(
            seconds_per_t0(Profile::Parabolic, 9.0),
            PARABOLIC[PARABOLIC.len() - 1].1
        );
        // Ascending grids, positive costs.
        for t in [&LOG[..], &PARABOLIC[..]] {
            assert!(t.windows(2).all(|w| w[1].0 > w[0].0));
            assert!(t.iter().all(|&(_, c)| c > 0.0));
        }
    }

    #[test]
    fn the_standard_scene_is_projected_from_the_table_and_a_wider_box_costs_more() {
        let mut s = Scenario::default();
        s.fluid.u_star = 2.0;
        s.run.t_end = 100.0;
        assert_eq!(grains(&s), STANDARD_GRAINS);
        let at_2 = 100.0 * seconds_per_t0(Profile::Log, 2.0);
        assert!((projected_seconds(&s) - at_2).abs() < 1e-9);
        s.domain.width = 64.0;
        let n = s.bed_size(6) as f64;
        assert!(n > 700.0);
        let factor = n * n.ln() / (STANDARD_GRAINS * STANDARD_GRAINS.ln());
        assert!(factor > n / STANDARD_GRAINS, "superlinear in N");
        assert!((projected_seconds(&s) - at_2 * factor).abs() < 1e-9);
    }

    #[test]
    fn the_eta_scales_projections_by_the_measured_ratio() {
        // Two done jobs measured at twice their projection, one halfway, one pending.
        let jobs = [
            (10.0, 100.0, Standing::Done { seconds: 20.0 }),
            (10.0, 100.0, Standing::Done { seconds: 20.0 }),
            (
                40.0,
                100.0,
                Standing::Partial {
                    t: 50.0,
                    seconds: 40.0,
                },
            ),
            (40.0, 100.0, Standing::Pending),
        ];
        let eta = Eta::new(&jobs);
        assert_eq!(eta.projected_total, 100.0);
        assert!((eta.correction - 2.0).abs() < 1e-12);
        assert!((eta.remaining - 2.0 * (20.0 + 40.0)).abs() < 1e-9);
        assert!((eta.wall_seconds(2) - 80.0).abs() < 1e-9);
        assert!(
            (eta.wall_seconds(8) - 80.0).abs() < 1e-9,
            "the longest job bounds it"
        );
        // Nothing measured yet: the table as it is.
        let fresh = Eta::new(&[(5.0, 1.0, Standing::Pending)]);
        assert_eq!((fresh.correction, fresh.remaining), (1.0, 5.0));
    }

    #[test]
    fn a_decade_of_cost_learns_its_own_ratio_and_an_unmeasured_one_errs_long() {
        // Resting beds (20 s/t0 in the table) measured ten times cheaper, as sleeping makes
        // them; moving beds (1 s/t0) not measured yet, and one more resting bed to run.
        let jobs = [
            (2000.0, 100.0, Standing::Done { seconds: 200.0 }),
            (2000.0, 100.0, Standing::Pending),
            (100.0, 100.0, Standing::Pending),
            (100.0, 100.0, Standing::Pending),
        ];
        let eta = Eta::new(&jobs);
        // 2000 × 0.1 for the resting one, 2 × 100 × max(0.1, 1) for the moving ones.
        assert!((eta.remaining - 400.0).abs() < 1e-9, "{}", eta.remaining);
        assert!((eta.correction - 400.0 / 2200.0).abs() < 1e-12);
        // Once a moving bed is measured (at 0.9 of its projection), its decade follows it.
        let mut later = jobs;
        later[2].2 = Standing::Done { seconds: 90.0 };
        let eta = Eta::new(&later);
        assert!(
            (eta.remaining - (200.0 + 90.0)).abs() < 1e-9,
            "{}",
            eta.remaining
        );
    }

    #[test]
    fn a_forecast_spreads_the_work_but_waits_for_the_dearest_chain() {
        let jobs = [vec![10.0], vec![10.0], vec![20.0], vec![40.0]];
        let f = forecast(&jobs, 2);
        assert_eq!((f.job_seconds, f.wall_seconds), (80.0, 40.0));
        assert_eq!(
            forecast(&jobs, 8).wall_seconds,
            40.0,
            "the dearest job bounds it"
        );
        // The same links chained: one worker runs them in order.
        let chained = forecast(&[vec![10.0, 10.0, 20.0, 40.0]], 4);
        assert_eq!((chained.job_seconds, chained.wall_seconds), (80.0, 80.0));
        assert_eq!(forecast(&[], 2).wall_seconds, 0.0);
    }

    #[test]
    fn durations_read_as_a_person_would_say_them() {
        assert_eq!(human(12.4), "12 s");
        assert_eq!(human(245.0), "4 min 5 s");
        assert_eq!(human(5000.0), "1 h 23 min");
        assert_eq!(human(f64::NAN), "?");
        assert_eq!(
            (count(1, "job"), count(2, "job")),
            ("1 job".into(), "2 jobs".into())
        );
    }
}
