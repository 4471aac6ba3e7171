//! Adaptive run length: the rule that may end a run before `run.t_end`, and the record of
//! which rule ended it.
//!
//! Owns the decision, not the loop: [`crate::simulation`] asks [`at_sync`] after the
//! samples of each sync point, and stops when it answers. The decision is a pure function
//! of the scenario, the sync-point number and the flux series, so it never depends on wall
//! time, and a restored checkpoint (which holds the series and the sync count) reaches the
//! same decision at the same sync point. Nothing is serialised here but the verdict.
//!
//! A check runs the end-of-run analysis ([`steady::analyze`]: MSER truncation, batch
//! means) on the series so far. The run stops when all of these hold:
//! 1. **the transient is over**: MSER's cut lies strictly inside its search range
//!    (d < k/2 batches). A minimum at the edge of the range means the series still drifts;
//!    on a slow ramp, batch means alone can look converged while the mean is still moving;
//! 2. **the steady part is long enough**: at least `stop.min_steady` of simulated time, and
//!    at least two samples per batch so the error has all its `steady.batches` batches;
//! 3. **the error is small enough**: error ≤ `stop.target_rel_err` · |q_sat|
//!    ([`StopReason::RelErr`]), or else error ≤ `stop.abs_err` ([`StopReason::AbsErr`]).
//!    The absolute floor is what lets a run below threshold stop: there q_sat ≈ 0 and no
//!    relative target can be met.
//!
//! The error is the larger of two batch-means estimates: the reported one
//! (`steady.batches` batches) and one with a quarter as many, four times longer batches
//! ([`coarse_batches`]). Batch means underestimate the error when the batches are not much
//! longer than the correlation time of q(t), and a run stopped early has short batches
//! (1 t0 for 20 t0 of steady part, while q(t) at log u* = 2 stays correlated over several
//! t0). The pair is a two-point blocking analysis (Flyvbjerg & Petersen 1989, J. Chem.
//! Phys. 91:461: the estimate grows with the block length until the blocks outlast the
//! correlations), so the rule does not trust batches that are visibly too short. Since
//! it is never below the reported error, a stopped run's reported `q_sat_stderr` meets the
//! target too.
//!
//! With `stop.require_stationary` the rule asks two more things of the steady part: that it
//! passes the stationarity test ([`crate::stationarity`]: the means of its last and first
//! thirds within `steady.drift_z` errors of each other), and that the error from q's
//! integrated autocorrelation time (`q_sat_err_iat`), which sees correlations longer than
//! the batches, meets the target too. A run whose q still falls as its bed ages then goes
//! on (to `run.t_end` at most) instead of stopping on a small batch-means error.
//!
//! Checks happen every `stop.check_interval` (rounded to whole drag intervals: sync points
//! are where the engine can stop) and at `run.t_end`, so a run that reaches `run.t_end`
//! with the rule on was checked there and missed the target ([`StopReason::MaxTime`]).
//!
//! What one run cannot show, the rule cannot see. After the transient, q(t) relaxes over
//! tens of t0 by more than MSER can resolve against the noise (about +1 % at log u* = 10),
//! and near threshold runs wander between long-lived states, so the seed scatter of q_sat
//! is several times the per-run error whatever the run length (measured at log u* = 2:
//! six times, at 22 t0 and at 100 t0 alike). `stop.min_steady` is the guard: BENCHMARKS.md
//! ("Adaptive run length") measures the bias of stopped runs against it. Stopping at the
//! first check that meets the target also favours moments when the error happens to be
//! estimated low (optional stopping).

use crate::observers::stationarity;
use crate::observers::steady;
use crate::output::{FluxSeries, SteadyState, StopReason, StopRecord};
use crate::scenario::{Scenario, SteadyConfig};

/// The adaptive rule resolved from a scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    target_rel_err: f64,
    abs_err: f64,
    min_steady: f64,
    /// Sync points between checks, >= 1.
    every: u64,
    dt_sample: f64,
    steady: SteadyConfig,
    require_stationary: bool,
}

/// What one check found.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// The analysis of the series so far (`None`: too short to analyse).
    pub steady: Option<SteadyState>,
    /// MSER's cut lies strictly inside its search range.
    pub transient_over: bool,
    /// Duration of the steady part (t0).
    pub steady_duration: f64,
    /// The error the rule compares with the target: the larger of the reported batch-means
    /// error and the one from [`coarse_batches`] batches (NaN without analysis).
    pub error: f64,
    /// The error target max(target_rel_err · |q_sat|, abs_err) (NaN without analysis).
    pub target: f64,
    /// The stationarity test of the steady part (`None`: not asked for, or too short).
    pub stationarity: Option<crate::output::Stationarity>,
    /// The rule that is met, if the run may stop.
    pub verdict: Option<StopReason>,
}

impl Rule {
    /// The rule of `s`, or `None` if `stop.enabled` is false.
    pub fn from_scenario(s: &Scenario) -> Option<Rule> {
        let st = &s.stop;
        st.enabled.then(|| Rule {
            target_rel_err: st.target_rel_err,
            abs_err: st.abs_err,
            min_steady: st.min_steady,
            every: ((st.check_interval / s.drag.interval).round() as u64).max(1),
            dt_sample: s.run.sample_interval,
            steady: s.steady.clone(),
            require_stationary: st.require_stationary,
        })
    }

    /// Whether sync point number `sync` (1 = the first after t = 0) is a check.
    pub fn due(&self, sync: u64) -> bool {
        sync % self.every == 0
    }

    /// Checks the flux series `q` (sampled every `run.sample_interval` from t = 0).
    pub fn check(&self, q: &[f64]) -> Check {
        let Some(st) = steady::analyze(q, self.dt_sample, &self.steady) else {
            return Check {
                steady: None,
                transient_over: false,
                steady_duration: 0.0,
                error: f64::NAN,
                target: f64::NAN,
                stationarity: None,
                verdict: None,
            };
        };
        let m = self.steady.mser_batch.max(1) as usize;
        let search_end = (q.len() / m) / 2 * m;
        let transient_over = st.first_steady_sample < search_end;
        let n_steady = q.len() - st.first_steady_sample;
        let steady_duration = n_steady as f64 * self.dt_sample;
        let long_enough =
            steady_duration >= self.min_steady && n_steady >= 2 * self.steady.batches as usize;
        let coarse = steady::batch_means(
            &q[st.first_steady_sample..],
            coarse_batches(self.steady.batches),
        )
        .map_or(f64::INFINITY, |(_, se)| se);
        let stationarity = self
            .require_stationary
            .then(|| {
                stationarity::drift_test(
                    &q[st.first_steady_sample..],
                    self.dt_sample,
                    self.steady.drift_z,
                    st.first_steady_sample,
                )
            })
            .flatten();
        // Asked for, the test must exist (a steady part of 30 samples at least) and pass.
        let stationary =
            !self.require_stationary || stationarity.as_ref().is_some_and(|t| t.steady);
        let iat = stationarity.as_ref().map_or(0.0, |t| t.q_sat_err_iat);
        let error = st.q_sat_stderr.max(coarse).max(iat);
        let rel = self.target_rel_err * st.q_sat.abs();
        let target = rel.max(self.abs_err);
        // A zero target is no target: a series that is exactly zero has zero error but no
        // relative error, and `abs_err = 0` means "no floor".
        let verdict = if !(transient_over && long_enough && stationary) {
            None
        } else if rel > 0.0 && error <= rel {
            Some(StopReason::RelErr)
        } else if self.abs_err > 0.0 && error <= self.abs_err {
            Some(StopReason::AbsErr)
        } else {
            None
        };
        Check {
            steady: Some(st),
            transient_over,
            steady_duration,
            error,
            target,
            stationarity,
            verdict,
        }
    }

    fn describe(&self, s: &Scenario) -> String {
        let stationary = if self.require_stationary {
            format!(
                "; and the steady part passes the stationarity test (|z| <= {}), the error of \
                 q_sat from tau_int also meeting the target",
                self.steady.drift_z
            )
        } else {
            String::new()
        };
        format!(
            "adaptive: stop once the transient is over (MSER cut inside its search range), \
             the steady part lasts >= {} t0, and the larger of the batch-means errors of q_sat \
             with {} and {} batches is <= max({} |q_sat|, {} l0^2/t0); \
             checked every {} t0 and at run.t_end = {} t0{}",
            self.min_steady,
            self.steady.batches,
            coarse_batches(self.steady.batches),
            self.target_rel_err,
            self.abs_err,
            self.every as f64 * s.drag.interval,
            s.run.t_end,
            stationary
        )
    }
}

/// Batches of the coarse error estimate: a quarter of `batches`, at least 3 (5 for the
/// default 20), so each batch is four times longer than the reported estimate's.
pub fn coarse_batches(batches: u32) -> usize {
    (batches as usize / 4).max(3)
}

/// The engine's question at sync point number `sync` (after its samples): may the run stop
/// here, and by which rule? `at_end` says the sync point is `run.t_end`, which is always a
/// check. `None` when the rule is off, the point is not a check, or the target is unmet.
pub fn at_sync(
    s: &Scenario,
    sync: u64,
    at_end: bool,
    flux: Option<&FluxSeries>,
) -> Option<StopReason> {
    let rule = Rule::from_scenario(s)?;
    if !(at_end || rule.due(sync)) {
        return None;
    }
    rule.check(&flux?.q).verdict
}

/// The record of a finished run: `stopped` is what [`at_sync`] answered (if it ended the
/// run), `t_stop` the time reached.
pub fn record(s: &Scenario, t_stop: f64, stopped: Option<StopReason>) -> StopRecord {
    let rule = Rule::from_scenario(s);
    StopRecord {
        reason: stopped.unwrap_or(StopReason::MaxTime),
        t_stop,
        t_max: s.run.t_end,
        adaptive: rule.is_some(),
        rule: match rule {
            Some(r) => r.describe(s),
            None => format!("fixed length: run.t_end = {} t0", s.run.t_end),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn rule(rel: f64, abs: f64, min_steady: f64) -> Rule {
        let mut s = Scenario::default();
        s.stop.enabled = true;
        s.stop.target_rel_err = rel;
        s.stop.abs_err = abs;
        s.stop.min_steady = min_steady;
        Rule::from_scenario(&s).unwrap()
    }

    /// `n` samples of mean `mean` with white noise of standard deviation `sd`.
    fn series(n: usize, mean: f64, sd: f64, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| mean + sd * ((0..12).map(|_| rng.random::<f64>()).sum::<f64>() - 6.0))
            .collect()
    }

    #[test]
    fn disabled_rule_never_answers() {
        let s = Scenario::default();
        assert!(Rule::from_scenario(&s).is_none());
        let flux = FluxSeries {
            t: vec![],
            q: vec![1.0; 1000],
        };
        assert_eq!(at_sync(&s, 100, true, Some(&flux)), None);
        let r = record(&s, 100.0, None);
        assert_eq!(r.reason, StopReason::MaxTime);
        assert!(!r.adaptive && r.rule.starts_with("fixed"), "{r:?}");
    }

    #[test]
    fn quiet_stationary_series_meets_the_relative_target() {
        // 30 t0 of white noise, sd 1 around 10: stderr ≈ 1/√300 ≈ 0.06 ≪ 2 % of 10.
        let c = rule(0.02, 0.0, 20.0).check(&series(300, 10.0, 1.0, 1));
        assert!(c.transient_over, "{c:?}");
        assert_eq!(c.verdict, Some(StopReason::RelErr), "{c:?}");
        let st = c.steady.unwrap();
        assert!(st.q_sat_stderr <= 0.02 * st.q_sat.abs());
    }

    #[test]
    fn noisy_series_does_not_meet_a_tight_target() {
        let c = rule(0.001, 0.0, 20.0).check(&series(300, 10.0, 1.0, 2));
        assert_eq!(c.verdict, None, "{c:?}");
        assert!(c.steady.unwrap().q_sat_stderr > c.target);
    }

    #[test]
    fn correlated_series_is_judged_by_the_longer_batches() {
        // AR(1) with φ = 0.95 (integrated correlation time ≈ 20 samples) around 10: the 20
        // batches of 20 samples are too short and underestimate the error; batches of 80
        // see more of it. A target between the two must not be met.
        let e = series(400, 0.0, 1.0, 7);
        let mut q = vec![10.0; e.len()];
        let mut x = 0.0;
        for (qi, ei) in q.iter_mut().zip(&e) {
            x = 0.95 * x + ei;
            *qi += 0.1 * x;
        }
        let c = rule(0.5, 0.0, 10.0).check(&q);
        let st = c.steady.as_ref().unwrap();
        assert!(c.transient_over, "{c:?}");
        assert!(c.error > 1.5 * st.q_sat_stderr, "{c:?}");
        let between = 0.5 * (st.q_sat_stderr + c.error) / st.q_sat.abs();
        assert_eq!(rule(between, 0.0, 10.0).check(&q).verdict, None);
        let above = 1.01 * c.error / st.q_sat.abs();
        assert_eq!(
            rule(above, 0.0, 10.0).check(&q).verdict,
            Some(StopReason::RelErr)
        );
    }

    #[test]
    fn too_short_a_steady_part_waits() {
        // Would meet the error target, but 30 t0 of series cannot hold 40 t0 of steady part.
        let c = rule(0.02, 0.0, 40.0).check(&series(300, 10.0, 1.0, 3));
        assert!(c.steady_duration < 40.0);
        assert_eq!(c.verdict, None);
    }

    #[test]
    fn a_drifting_series_is_not_over_its_transient() {
        // A slow ramp, +20 % over the run, with little noise. MSER cuts at the edge of its
        // range, and the batch means of the second half vary by only ≈ 0.29 / √20 ≈ 0.065,
        // 0.6 % of q: the error alone would pass a 2 % target while the mean still moves.
        let q: Vec<f64> = series(400, 0.0, 0.05, 4)
            .iter()
            .enumerate()
            .map(|(i, e)| 10.0 + 2.0 * i as f64 / 400.0 + e)
            .collect();
        let c = rule(0.02, 0.0, 10.0).check(&q);
        let st = c.steady.as_ref().unwrap();
        assert!(
            st.q_sat_stderr < c.target,
            "the error alone would pass: {c:?}"
        );
        assert!(!c.transient_over, "{c:?}");
        assert_eq!(c.verdict, None);
    }

    fn stationary_rule(rel: f64, min_steady: f64) -> Rule {
        let mut s = Scenario::default();
        s.stop.enabled = true;
        s.stop.target_rel_err = rel;
        s.stop.abs_err = 0.0;
        s.stop.min_steady = min_steady;
        s.stop.require_stationary = true;
        Rule::from_scenario(&s).unwrap()
    }

    #[test]
    fn a_slow_drift_inside_the_steady_part_waits_for_the_test() {
        // A fall of 5 % over 1000 samples of white noise of sd 1 around 10: MSER keeps
        // nearly all of it (the fall is small against a batch's noise), the errors meet a
        // 2 % target, but the thirds' means differ by ≈ 0.33 against an error of
        // √(2/333) ≈ 0.08: z ≈ −4.
        let q: Vec<f64> = series(1000, 0.0, 1.0, 8)
            .iter()
            .enumerate()
            .map(|(i, e)| 10.0 - 0.5 * i as f64 / 1000.0 + e)
            .collect();
        let plain = rule(0.02, 0.0, 10.0).check(&q);
        assert!(plain.transient_over, "{plain:?}");
        assert_eq!(plain.verdict, Some(StopReason::RelErr), "{plain:?}");
        let c = stationary_rule(0.02, 10.0).check(&q);
        let t = c.stationarity.as_ref().unwrap();
        assert!(!t.steady && t.z < -3.0, "{t:?}");
        assert_eq!(c.verdict, None, "{c:?}");
    }

    #[test]
    fn a_stationary_series_passes_the_test_and_stops() {
        let q = series(600, 10.0, 1.0, 9);
        let c = stationary_rule(0.02, 10.0).check(&q);
        assert!(c.stationarity.as_ref().unwrap().steady, "{c:?}");
        assert_eq!(c.verdict, Some(StopReason::RelErr), "{c:?}");
        assert!(c.error >= c.stationarity.as_ref().unwrap().q_sat_err_iat);
    }

    #[test]
    fn zero_flux_stops_on_the_absolute_floor_only() {
        let q = series(300, 0.0, 1e-3, 5);
        assert_eq!(rule(0.02, 0.0, 20.0).check(&q).verdict, None);
        assert_eq!(
            rule(0.02, 1e-3, 20.0).check(&q).verdict,
            Some(StopReason::AbsErr)
        );
    }

    #[test]
    fn an_exactly_zero_series_needs_the_floor() {
        let q = vec![0.0; 300];
        assert_eq!(rule(0.02, 0.0, 20.0).check(&q).verdict, None);
        assert_eq!(
            rule(0.02, 1e-3, 20.0).check(&q).verdict,
            Some(StopReason::AbsErr)
        );
    }

    #[test]
    fn checks_happen_every_check_interval_and_at_the_end() {
        let mut s = Scenario::default();
        s.stop.enabled = true;
        s.stop.check_interval = 0.05; // five drag intervals of 0.01
        let r = Rule::from_scenario(&s).unwrap();
        let due: Vec<u64> = (1..=12).filter(|&k| r.due(k)).collect();
        assert_eq!(due, [5, 10]);
        let flux = FluxSeries {
            t: vec![],
            q: series(300, 10.0, 1.0, 6),
        };
        s.stop.min_steady = 1.0;
        assert_eq!(at_sync(&s, 7, false, Some(&flux)), None, "not a check");
        assert_eq!(at_sync(&s, 7, true, Some(&flux)), Some(StopReason::RelErr));
        assert_eq!(at_sync(&s, 10, false, None), None, "no flux, no verdict");
    }
}
