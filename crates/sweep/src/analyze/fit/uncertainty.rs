//! The uncertainties and goodness of fit at an optimum: unscaled standard errors from the
//! SVD of the weighted Jacobian, χ²_red, and the [`FitResult`] that carries them. Does not
//! find the optimum ([`super::problem`]).

use super::problem::{weighted_jacobian, weighted_residuals};
use super::{flags, Data, FitError, FitResult, RANK_TOL};
use crate::laws::Law;
use nalgebra::DMatrix;

/// Unscaled standard errors and χ²_red at the optimum, in the law's own parameters
/// (the covariance of (a, b, c) is that of the coefficients carried through b = B/A,
/// c = C/A to first order, which is what the Jacobian in (a, b, c) gives directly).
pub(super) fn summarise(law: Law, data: &Data, values: Vec<f64>) -> Result<FitResult, FitError> {
    if !values.iter().all(|v| v.is_finite()) {
        return Err(FitError::NoConvergence(format!(
            "{} law: the optimum is at a = 0 or not finite ({values:?}); the data prefer \
             a law of lower degree",
            law.name()
        )));
    }
    let chi2 = weighted_residuals(data, |u| law.eval(&values, u)).norm_squared();
    if !chi2.is_finite() {
        return Err(FitError::NoConvergence(format!(
            "{} law: chi2 is not finite at the optimum {values:?}",
            law.name()
        )));
    }
    let jac = weighted_jacobian(data, values.len(), |u, g| law.gradient(&values, u, g));
    let stderr = standard_errors(law, &jac)?;
    let dof = data.len() - values.len();
    let (u_star_min, u_star_max) = data.u_range();
    Ok(FitResult {
        law,
        stderr,
        chi2_red: chi2 / dof as f64,
        dof,
        u_star_min,
        u_star_max,
        n_points: data.len(),
        flags: flags(law, &values, &data.u),
        values,
    })
}

/// [`unscaled_stderr`] for a law's fit, or why the data do not determine it.
fn standard_errors(law: Law, jac: &DMatrix<f64>) -> Result<Vec<f64>, FitError> {
    unscaled_stderr(jac).ok_or_else(|| {
        FitError::NoConvergence(format!(
            "{} law: the data do not determine all of {:?} at the optimum (singular JᵀWJ)",
            law.name(),
            law.param_names()
        ))
    })
}

/// sqrt(diag((JᵀJ)⁻¹)) for the weighted Jacobian J (rows: points, columns: parameters),
/// via the SVD of J with its columns scaled to unit norm: forming JᵀJ would square the
/// condition number, and without the scaling parameters of very different sizes (a ~ 1e-3,
/// n ~ 2) would look degenerate. `None`: the data do not determine every parameter (a
/// column of zeros, or a singular value below [`RANK_TOL`] of the largest). Also the
/// errors of the bed-age decay fits.
pub(crate) fn unscaled_stderr(jac: &DMatrix<f64>) -> Option<Vec<f64>> {
    let scale: Vec<f64> = jac.column_iter().map(|c| c.norm()).collect();
    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return None;
    }
    let mut scaled = jac.clone();
    for (k, mut col) in scaled.column_iter_mut().enumerate() {
        col /= scale[k];
    }
    if !scaled.iter().all(|v| v.is_finite()) {
        return None;
    }
    let svd = scaled.svd(false, true);
    let s = &svd.singular_values;
    let s_max = s.max();
    if s.len() < scale.len() || s.iter().any(|&v| v <= RANK_TOL * s_max) {
        return None;
    }
    let v_t = svd.v_t.as_ref().expect("SVD was asked for V^T");
    // (JᵀJ)⁻¹ = D⁻¹ V S⁻² Vᵀ D⁻¹, and only its diagonal is needed.
    let stderr = (0..scale.len())
        .map(|k| {
            let var: f64 = (0..s.len()).map(|j| (v_t[(j, k)] / s[j]).powi(2)).sum();
            var.sqrt() / scale[k]
        })
        .collect();
    Some(stderr)
}
