//! Starting points for the solver, by variable projection: for a fixed threshold (and
//! exponent) every law is linear in its other coefficients, so those are solved exactly
//! and the profile χ²(u_t) is scanned; also the convention that u_t is the largest real
//! root of a polynomial law ([`with_largest_root_as_threshold`]). Does not run the solver
//! ([`super::problem`]).

use super::{Data, RANK_TOL};
use crate::laws::Law;
use nalgebra::{DMatrix, DVector};

/// Starting points by variable projection: for fixed u_t (and n) every law is linear in
/// its remaining coefficients, e.g. the cubic is x (A u*² + B u* + C) with
/// x = max(u* − u_t, 0), so those are solved exactly. The profile χ²(u_t), minimised over
/// n, is scanned on a grid and each of its local minima is a start; so is each real root
/// of the law's polynomial fitted without a threshold, where the profile of the cubic has
/// sharp minima a grid misses. Cheap (a few thousand tiny solves) and it keeps the
/// strongly correlated cubic out of the wrong basin.
pub(super) fn starting_values(law: Law, data: &Data) -> Vec<Vec<f64>> {
    let profile: Vec<(f64, Vec<f64>)> = threshold_grid(law, data)
        .into_iter()
        .filter_map(|u_t| best_at_threshold(law, data, u_t))
        .collect();
    let mut starts: Vec<Vec<f64>> = local_minima(&profile);
    starts.extend(
        polynomial_roots(law, data)
            .into_iter()
            .filter_map(|u_t| best_at_threshold(law, data, u_t))
            .map(|(_, p)| p),
    );
    if starts.is_empty() {
        // Only data with no usable information leave nothing; the solver then says so.
        starts.push(neutral_params(law, data));
    }
    starts
}

/// The least-χ² parameters with the threshold fixed at `u_t` (and n on its grid).
fn best_at_threshold(law: Law, data: &Data, u_t: f64) -> Option<(f64, Vec<f64>)> {
    exponent_grid(law)
        .into_iter()
        .filter_map(|n| {
            let (coeffs, chi2) = linear_solve(law, data, u_t, n)?;
            let start = solver_start(law, &coeffs, u_t, n);
            starts_at_threshold(law, &law.params_from_coeffs(&start)).then_some((chi2, start))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
}

/// The parameters at the local minima of a profile (ends included), at most a few.
fn local_minima(profile: &[(f64, Vec<f64>)]) -> Vec<Vec<f64>> {
    const MAX_STARTS: usize = 4;
    let chi2 = |i: usize| profile[i].0;
    let mut minima: Vec<usize> = (0..profile.len())
        .filter(|&i| {
            (i == 0 || chi2(i) <= chi2(i - 1)) && (i + 1 == profile.len() || chi2(i) <= chi2(i + 1))
        })
        .collect();
    minima.sort_by(|&a, &b| chi2(a).total_cmp(&chi2(b)));
    minima.truncate(MAX_STARTS);
    minima.into_iter().map(|i| profile[i].1.clone()).collect()
}

/// Real roots of the weighted least-squares polynomial of the law's degree (cubic or
/// quadratic), a candidate u_t each; none for the other laws.
fn polynomial_roots(law: Law, data: &Data) -> Vec<f64> {
    let degree = match law {
        Law::Cubic => 3,
        Law::QuadraticShifted => 2,
        _ => return Vec::new(),
    };
    let mut design = DMatrix::zeros(data.len(), degree + 1);
    for i in 0..data.len() {
        for j in 0..=degree {
            design[(i, j)] = data.u[i].powi((degree - j) as i32) / data.sigma[i];
        }
    }
    let rhs = DVector::from_fn(data.len(), |i, _| data.q[i] / data.sigma[i]);
    let Some(c) = least_squares(design, &rhs) else {
        return Vec::new();
    };
    // Companion matrix of the monic polynomial u^d + (c1/c0) u^(d-1) + ...
    let mut companion = DMatrix::zeros(degree, degree);
    for j in 0..degree {
        companion[(0, j)] = -c[j + 1] / c[0];
    }
    for i in 1..degree {
        companion[(i, i - 1)] = 1.0;
    }
    if !companion.iter().all(|v| v.is_finite()) {
        return Vec::new();
    }
    companion
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im.abs() <= 1e-9 * z.re.abs().max(1.0))
        .map(|z| z.re)
        .collect()
}

/// Real roots of the factor that multiplies (u* − u_t): −b, or those of u*² + b u* + c.
fn factor_roots(law: Law, p: &[f64]) -> Vec<f64> {
    match law {
        Law::QuadraticShifted => vec![-p[2]],
        Law::Cubic => {
            let disc = p[2] * p[2] - 4.0 * p[3];
            if disc < 0.0 {
                return Vec::new();
            }
            let root = disc.sqrt();
            vec![(-p[2] - root) / 2.0, (-p[2] + root) / 2.0]
        }
        Law::Quadratic
        | Law::Bagnold
        | Law::Power
        | Law::Carneiro
        | Law::Owen
        | Law::Kawamura
        | Law::Lettau => Vec::new(),
    }
}

/// Whether u_t is the largest real root of the law's polynomial, i.e. where the flux
/// starts. Above all its roots a(u* − u_t)(u* + b) is the same curve whether u_t or −b is
/// called the threshold; this convention picks the physical one.
fn starts_at_threshold(law: Law, p: &[f64]) -> bool {
    factor_roots(law, p).iter().all(|&r| r <= p[1])
}

/// The same curve on the data with u_t renamed to the largest root, when that is exact:
/// no data point lies between the old u_t and that root (where the clamp at u_t differs).
pub(super) fn with_largest_root_as_threshold(law: Law, p: &[f64], data: &Data) -> Option<Vec<f64>> {
    let roots = factor_roots(law, p);
    let top = *roots.last()?;
    let u_t = p[1];
    if top <= u_t || data.u.iter().any(|&u| u > u_t && u < top) {
        return None;
    }
    Some(match law {
        Law::QuadraticShifted => vec![p[0], top, -u_t],
        // (u − u_t)(u − r_low) = u² − (u_t + r_low) u + u_t r_low
        Law::Cubic => vec![p[0], top, -(u_t + roots[0]), u_t * roots[0]],
        _ => unreachable!("only laws with factor roots get here"),
    })
}

/// Candidate thresholds, from a span below the data up to just under the largest u* (a
/// threshold above every point would leave no point with flux).
fn threshold_grid(law: Law, data: &Data) -> Vec<f64> {
    if law == Law::Bagnold {
        return vec![0.0]; // unused
    }
    const STEPS: usize = 128;
    let (lo, hi) = data.u_range();
    let span = (hi - lo).max(f64::EPSILON);
    let (first, last) = (lo - span, hi - 0.05 * span);
    (0..=STEPS)
        .map(|i| first + (last - first) * i as f64 / STEPS as f64)
        .collect()
}

/// Candidate exponents for the free-exponent law (a dummy single value for the others).
fn exponent_grid(law: Law) -> Vec<f64> {
    match law {
        Law::Power => (2..=20).map(|i| 0.25 * i as f64).collect(), // 0.5 ..= 5
        _ => vec![0.0],
    }
}

/// The law's linear coefficients at u*, for fixed u_t and n.
fn linear_basis(law: Law, u: f64, u_t: f64, n: f64) -> Vec<f64> {
    let x = (u - u_t).max(0.0);
    match law {
        Law::Quadratic => vec![x * x],
        Law::QuadraticShifted => vec![x * u, x],
        Law::Cubic => vec![x * u * u, x * u, x],
        Law::Bagnold => vec![u.powi(3)],
        Law::Power => vec![if x > 0.0 { x.powf(n) } else { 0.0 }],
        Law::Carneiro => {
            let above = if x > 0.0 { 1.0 } else { 0.0 };
            vec![x * (u * u + u_t * u_t), above]
        }
        Law::Owen => vec![x * (u + u_t)],
        Law::Kawamura => vec![x * (u + u_t) * (u + u_t)],
        Law::Lettau => vec![x * u * u],
    }
}

/// Weighted linear least squares of q on the law's linear basis: (coefficients, χ²).
fn linear_solve(law: Law, data: &Data, u_t: f64, n: f64) -> Option<(Vec<f64>, f64)> {
    let k = linear_basis(law, 0.0, 0.0, 1.0).len();
    let mut design = DMatrix::zeros(data.len(), k);
    for i in 0..data.len() {
        for (j, f) in linear_basis(law, data.u[i], u_t, n).into_iter().enumerate() {
            design[(i, j)] = f / data.sigma[i];
        }
    }
    let rhs = DVector::from_fn(data.len(), |i, _| data.q[i] / data.sigma[i]);
    let coeffs = least_squares(design.clone(), &rhs)?;
    let chi2 = (design * &coeffs - rhs).norm_squared();
    (chi2.is_finite() && coeffs[0] != 0.0).then(|| (coeffs.iter().copied().collect(), chi2))
}

/// The minimum-norm least-squares solution of `design · x = rhs`, if the inputs are
/// finite (nalgebra's SVD panics on NaN singular values, e.g. from 1/σ overflowing).
fn least_squares(design: DMatrix<f64>, rhs: &DVector<f64>) -> Option<DVector<f64>> {
    let finite = design.iter().chain(rhs.iter()).all(|v| v.is_finite());
    finite.then(|| design.svd(true, true).solve(rhs, RANK_TOL).ok())?
}

/// Solver coordinates from the linear coefficients at fixed u_t and n.
fn solver_start(law: Law, coeffs: &[f64], u_t: f64, n: f64) -> Vec<f64> {
    match law {
        Law::Quadratic => vec![coeffs[0], u_t],
        Law::QuadraticShifted => vec![coeffs[0], u_t, coeffs[1]],
        Law::Cubic => vec![coeffs[0], u_t, coeffs[1], coeffs[2]],
        Law::Bagnold => vec![coeffs[0]],
        Law::Power => vec![coeffs[0], u_t, n],
        Law::Carneiro => vec![coeffs[0], u_t, coeffs[1]],
        Law::Owen | Law::Kawamura | Law::Lettau => vec![coeffs[0], u_t],
    }
}

/// A harmless start (in solver coordinates) for degenerate data, e.g. all fluxes zero.
fn neutral_params(law: Law, data: &Data) -> Vec<f64> {
    let u_t = data.u_range().0;
    match law {
        Law::Quadratic => vec![1.0, u_t],
        Law::QuadraticShifted => vec![1.0, u_t, 0.0],
        Law::Cubic => vec![1.0, u_t, 0.0, 0.0],
        Law::Bagnold => vec![1.0],
        Law::Power => vec![1.0, u_t, 2.0],
        Law::Carneiro => vec![1.0, u_t, 0.0],
        Law::Owen | Law::Kawamura | Law::Lettau => vec![1.0, u_t],
    }
}
