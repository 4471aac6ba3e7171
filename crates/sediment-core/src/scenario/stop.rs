//! The `stop` section: the adaptive run length's rule, its defaults and validation. The
//! rule's evaluation during a run is [`crate::stopping`]'s.

use super::{err, non_negative, positive, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// Adaptive run length ([`crate::stopping`]). Off by default: every run lasts `run.t_end`.
/// On, `run.t_end` becomes the maximum: at every check (each `check_interval`, and at
/// `run.t_end`) the flux series is analysed as at the end of a run, and the run stops once
/// the transient is over, the steady part lasts at least `min_steady`, and the standard
/// error of q_sat is at most max(`target_rel_err` · |q_sat|, `abs_err`). The absolute floor
/// exists because a relative target can never be met where q_sat ≈ 0 (below threshold).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Stop {
    /// Whether a run may stop before `run.t_end`. Needs `observe.flux`.
    pub enabled: bool,
    /// Target standard error of q_sat relative to |q_sat|, in [0, 1); 0 leaves only
    /// `abs_err`.
    pub target_rel_err: f64,
    /// Absolute floor of the target (l0²/t0), >= 0: a run whose q_sat standard error is
    /// below it stops even if the relative target is out of reach (q_sat ≈ 0). 0 = no floor.
    pub abs_err: f64,
    /// Minimum duration of the steady part (t0) after the MSER cut, >= 0.
    pub min_steady: f64,
    /// Simulated time between checks (t0), >= `drag.interval`; rounded to a whole number of
    /// drag intervals, since checks happen at sync points.
    pub check_interval: f64,
    /// Also require the steady part to pass the stationarity test (|z| ≤ `steady.drift_z`,
    /// [`crate::stationarity`]) and compare the target with the larger of the batch-means
    /// errors and the error from q's integrated autocorrelation time. Off by default, which
    /// keeps the rule (and every run it stopped) as it was.
    pub require_stationary: bool,
}

impl Default for Stop {
    fn default() -> Self {
        Stop {
            enabled: false,
            target_rel_err: 0.02,
            abs_err: 1e-3,
            min_steady: 50.0,
            check_interval: 1.0,
            require_stationary: false,
        }
    }
}

impl Scenario {
    pub(super) fn validate_stop(&self) -> Result<(), ScenarioError> {
        let s = &self.stop;
        if !(s.target_rel_err.is_finite() && (0.0..1.0).contains(&s.target_rel_err)) {
            return Err(err(
                "stop.target_rel_err",
                s.target_rel_err,
                "in [0, 1)".into(),
            ));
        }
        non_negative("stop.abs_err", s.abs_err)?;
        if s.target_rel_err == 0.0 && s.abs_err == 0.0 {
            return Err(err(
                "stop.abs_err",
                s.abs_err,
                "> 0 when stop.target_rel_err = 0 (otherwise no target can be met)".into(),
            ));
        }
        non_negative("stop.min_steady", s.min_steady)?;
        positive("stop.check_interval", s.check_interval)?;
        // Cross-checks against the run only matter if the rule is on: a disabled rule's
        // defaults must not reject a short run, nor a gas that syncs every 100 t0.
        if s.enabled {
            if s.check_interval < self.drag.interval {
                return Err(err(
                    "stop.check_interval",
                    s.check_interval,
                    format!(">= drag.interval = {}", self.drag.interval),
                ));
            }
            if !self.observe.flux {
                return Err(err(
                    "stop.enabled",
                    s.enabled,
                    "false unless observe.flux = true (the rule reads q(t))".into(),
                ));
            }
            if s.min_steady >= self.run.t_end {
                return Err(err(
                    "stop.min_steady",
                    s.min_steady,
                    format!("< run.t_end = {} (the maximum run length)", self.run.t_end),
                ));
            }
        }
        Ok(())
    }
}
