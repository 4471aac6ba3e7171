//! Weighted least-squares fits of the flux laws of docs/model.md ("Flux laws to fit").
//!
//! Owns: the choice of the points and weights that enter a fit, the coordinates each law
//! ([`crate::laws`]: formulas, parameters, evaluation) is solved in, the Levenberg–Marquardt solve, and the parameter
//! uncertainties and goodness of fit. Does not own: how the ensemble means and standard
//! errors are computed from the runs, where results are stored, or how they are plotted.
//!
//! Conventions (also in `docs/fits-and-plots.md`):
//! - every finite point enters the fit; a law with a threshold is zero for u* ≤ u_t, so
//!   the ~zero fluxes below threshold constrain u_t instead of being thrown away;
//! - each σ is floored at [`SIGMA_FLOOR_REL`] × max|q|, so a point whose seeds all gave
//!   exactly zero (σ = 0) cannot take an infinite weight;
//! - standard errors are the square roots of the diagonal of (JᵀWJ)⁻¹ at the optimum,
//!   *not* rescaled by χ²_red: they are the errors the quoted σ imply, and χ²_red says
//!   whether those σ (and the law) are believable.
//!
//! Parts: `problem.rs` (the coordinates each law is solved in, the weighted residuals and
//! Jacobian, one Levenberg–Marquardt run), `start.rs` (starting points by variable
//! projection), `uncertainty.rs` (standard errors and χ²_red at the optimum); this file
//! selects the points, runs the solver from each start and flags fits that are no result.

mod problem;
mod start;
#[cfg(test)]
mod tests;
mod uncertainty;

use crate::laws::Law;
use problem::solve;
use start::{starting_values, with_largest_root_as_threshold};
use uncertainty::summarise;
pub(crate) use uncertainty::unscaled_stderr;

/// σ below this fraction of the largest |q| is raised to it (see the module doc).
pub const SIGMA_FLOOR_REL: f64 = 1e-4;

/// Singular values of the column-scaled Jacobian below this fraction of the largest mean
/// a parameter combination the data do not determine.
const RANK_TOL: f64 = 1e-10;

/// A fitted law.
#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    /// The law.
    pub law: Law,
    /// Fitted parameter values, in `law.param_names()` order.
    pub values: Vec<f64>,
    /// Their standard errors, from the unscaled covariance (JᵀWJ)⁻¹.
    pub stderr: Vec<f64>,
    /// Reduced χ²: Σ((q − law)/σ)² / dof, with the floored σ.
    pub chi2_red: f64,
    /// Degrees of freedom: points used minus parameters.
    pub dof: usize,
    /// Smallest u* used.
    pub u_star_min: f64,
    /// Largest u* used.
    pub u_star_max: f64,
    /// Number of points used.
    pub n_points: usize,
    /// Why the fit is no result, one phrase each ([`flags`]); empty: it is one.
    pub flags: Vec<String>,
}

/// Why a fitted law is no result, one phrase per reason; empty where it is one. Two
/// kinds: its parameters outside the law's physical domain ([`Law::domain_violations`]),
/// and no more points that determine it than it has parameters. Only the points above
/// the fitted u_t count for the latter (all points for Bagnold's law): below u_t the law
/// is identically 0 whatever its parameters, so those rows of the Jacobian vanish, and
/// with k parameters through k points above u_t the law interpolates them (χ²_red ≈ 0
/// says nothing). `u_star` are the u* of the points the fit used.
pub fn flags(law: Law, values: &[f64], u_star: &[f64]) -> Vec<String> {
    let mut out = law.domain_violations(values);
    let k = values.len();
    let above = match law {
        Law::Bagnold => u_star.len(),
        _ => u_star.iter().filter(|&&u| u > values[1]).count(),
    };
    if above <= k {
        let whose = if law == Law::Bagnold {
            ""
        } else {
            " above u_t"
        };
        out.push(format!(
            "{above} points{whose} for {k} parameters (dof {} <= 0: the law passes through them)",
            above as i64 - k as i64
        ));
    }
    out
}

/// Why a fit failed.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// Not enough usable points for the law's parameters (dof ≥ 1 is required).
    #[error("{0}")]
    TooFewPoints(String),
    /// The solver did not converge, or the optimum leaves parameters undetermined.
    #[error("{0}")]
    NoConvergence(String),
}

/// Weighted least squares; sigma are the standard errors of q.
///
/// Points with a non-finite u*, q or σ, or a negative σ, are left out; every other point
/// enters, with σ floored at [`SIGMA_FLOOR_REL`] × max|q| (see the module doc).
///
/// # Panics
/// If the three slices differ in length (a caller's bug, not a property of the data).
pub fn fit(law: Law, u_star: &[f64], q: &[f64], sigma: &[f64]) -> Result<FitResult, FitError> {
    assert!(
        u_star.len() == q.len() && q.len() == sigma.len(),
        "fit: u_star, q and sigma have lengths {}, {}, {}",
        u_star.len(),
        q.len(),
        sigma.len()
    );
    let data = Data::select(u_star, q, sigma);
    let n_params = law.param_names().len();
    if data.len() <= n_params {
        return Err(FitError::TooFewPoints(format!(
            "{} law has {n_params} parameters but only {} usable points (need at least {})",
            law.name(),
            data.len(),
            n_params + 1
        )));
    }
    if data.q.iter().all(|&q| q == 0.0) {
        // Nothing to scale a law to; the solver would return a ≈ 0 and noise for the rest.
        return Err(FitError::TooFewPoints(format!(
            "{} law: none of the {} usable points has a non-zero flux",
            law.name(),
            data.len()
        )));
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    let mut last_failure = None;
    for start in starting_values(law, &data) {
        match solve(law, &data, start) {
            Ok((chi2, coeffs)) if best.as_ref().is_none_or(|b| chi2 < b.0) => {
                best = Some((chi2, coeffs))
            }
            Ok(_) => {}
            Err(e) => last_failure = Some(e),
        }
    }
    let Some((_, coeffs)) = best else {
        return Err(last_failure.unwrap_or_else(|| {
            FitError::NoConvergence(format!("{} law: no starting point", law.name()))
        }));
    };
    let mut values = law.params_from_coeffs(&coeffs);
    // The solver may cross to an equivalent curve that names another root u_t.
    if let Some(canonical) = with_largest_root_as_threshold(law, &values, &data) {
        values = canonical;
    }
    summarise(law, &data, values)
}

/// The points that enter a fit, with floored σ.
struct Data {
    u: Vec<f64>,
    q: Vec<f64>,
    sigma: Vec<f64>,
}

impl Data {
    fn select(u_star: &[f64], q: &[f64], sigma: &[f64]) -> Data {
        let usable: Vec<(f64, f64, f64)> = (0..u_star.len())
            .map(|i| (u_star[i], q[i], sigma[i]))
            .filter(|(u, q, s)| u.is_finite() && q.is_finite() && s.is_finite() && *s >= 0.0)
            .collect();
        let q_max = usable.iter().fold(0.0_f64, |m, p| m.max(p.1.abs()));
        // With every flux exactly zero there is no scale (and no law to find); any
        // positive floor keeps the weights finite so the fit can fail cleanly.
        let floor = if q_max > 0.0 {
            SIGMA_FLOOR_REL * q_max
        } else {
            1.0
        };
        Data {
            u: usable.iter().map(|p| p.0).collect(),
            q: usable.iter().map(|p| p.1).collect(),
            sigma: usable.iter().map(|p| p.2.max(floor)).collect(),
        }
    }

    fn len(&self) -> usize {
        self.u.len()
    }

    /// The u* range of the points, as (min, max).
    fn u_range(&self) -> (f64, f64) {
        let min = self.u.iter().copied().fold(f64::INFINITY, f64::min);
        let max = self.u.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (min, max)
    }
}
