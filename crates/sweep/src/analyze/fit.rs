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

use crate::laws::Law;
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

/// σ below this fraction of the largest |q| is raised to it (see the module doc).
pub const SIGMA_FLOOR_REL: f64 = 1e-4;

/// Singular values of the column-scaled Jacobian below this fraction of the largest mean
/// a parameter combination the data do not determine.
const RANK_TOL: f64 = 1e-10;

/// Solver budget, in evaluations per parameter-plus-one (the crate's default is 100);
/// the strongly correlated cubic parameters can need more than that near a degenerate
/// optimum, and a few thousand evaluations of a few dozen points cost nothing.
const PATIENCE: usize = 1000;

/// The coordinates the solver moves in. For the polynomial laws these are the
/// coefficients of x (A u*² + B u* + C) with x = max(u* − u_t, 0), i.e. a = A, b = B/A,
/// c = C/A: the model is linear in them, so the solver can pass through A = 0 to a
/// negative a, which in (a, b, c) would need b and c to go through infinity. The other
/// laws are solved in their own parameters.
impl Law {
    fn has_coefficients(self) -> bool {
        matches!(self, Law::QuadraticShifted | Law::Cubic)
    }

    /// Law parameters from solver coordinates (b and c are infinite when A = 0).
    fn params_from_coeffs(self, c: &[f64]) -> Vec<f64> {
        if !self.has_coefficients() {
            return c.to_vec();
        }
        let mut p = c.to_vec();
        p[2..].iter_mut().for_each(|v| *v /= c[0]);
        p
    }

    /// q at `u` from solver coordinates.
    fn eval_coeffs(self, c: &[f64], u: f64) -> f64 {
        if !self.has_coefficients() {
            return self.eval(c, u);
        }
        let x = u - c[1];
        if x <= 0.0 {
            return 0.0;
        }
        x * self.coefficient_factor(c, u)
    }

    /// ∂q/∂c_k at `u`, written into `out`.
    fn gradient_coeffs(self, c: &[f64], u: f64, out: &mut [f64]) {
        if !self.has_coefficients() {
            return self.gradient(c, u, out);
        }
        let x = u - c[1];
        if x <= 0.0 {
            out.iter_mut().for_each(|g| *g = 0.0);
            return;
        }
        // q = x (A u^k + B u^(k-1) + ...): ∂q/∂u_t = −factor, ∂q/∂coefficient = x u^power.
        let degree = c.len() - 2; // 1 for the shifted quadratic, 2 for the cubic
        out[0] = x * u.powi(degree as i32);
        out[1] = -self.coefficient_factor(c, u);
        for (k, g) in out[2..].iter_mut().enumerate() {
            *g = x * u.powi((degree - 1 - k) as i32);
        }
    }

    /// A u + B, or A u² + B u + C.
    fn coefficient_factor(self, c: &[f64], u: f64) -> f64 {
        match self {
            Law::QuadraticShifted => c[0] * u + c[2],
            Law::Cubic => (c[0] * u + c[2]) * u + c[3],
            _ => unreachable!("only the polynomial laws have coefficients"),
        }
    }
}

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

/// One Levenberg–Marquardt run from `start` (solver coordinates): (χ², the optimum).
fn solve(law: Law, data: &Data, start: Vec<f64>) -> Result<(f64, Vec<f64>), FitError> {
    let (problem, report) = LevenbergMarquardt::new()
        .with_patience(PATIENCE)
        .minimize(Problem::new(law, data, start));
    if !report.termination.was_successful() {
        return Err(FitError::NoConvergence(format!(
            "{} law: Levenberg-Marquardt stopped without converging ({:?}) after {} evaluations",
            law.name(),
            report.termination,
            report.number_of_evaluations
        )));
    }
    let chi2 = problem.weighted_residuals().norm_squared();
    Ok((chi2, problem.params.iter().copied().collect()))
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

/// Starting points by variable projection: for fixed u_t (and n) every law is linear in
/// its remaining coefficients, e.g. the cubic is x (A u*² + B u* + C) with
/// x = max(u* − u_t, 0), so those are solved exactly. The profile χ²(u_t), minimised over
/// n, is scanned on a grid and each of its local minima is a start; so is each real root
/// of the law's polynomial fitted without a threshold, where the profile of the cubic has
/// sharp minima a grid misses. Cheap (a few thousand tiny solves) and it keeps the
/// strongly correlated cubic out of the wrong basin.
fn starting_values(law: Law, data: &Data) -> Vec<Vec<f64>> {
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
        Law::Quadratic | Law::Bagnold | Law::Power | Law::Carneiro => Vec::new(),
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
fn with_largest_root_as_threshold(law: Law, p: &[f64], data: &Data) -> Option<Vec<f64>> {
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
    }
}

/// The weighted residuals r_i = (law(u_i) − q_i)/σ_i as a least-squares problem in the
/// solver coordinates.
struct Problem<'a> {
    law: Law,
    data: &'a Data,
    params: DVector<f64>,
}

impl<'a> Problem<'a> {
    fn new(law: Law, data: &'a Data, start: Vec<f64>) -> Self {
        Problem {
            law,
            data,
            params: DVector::from_vec(start),
        }
    }

    fn weighted_residuals(&self) -> DVector<f64> {
        let c = self.params.as_slice();
        weighted_residuals(self.data, |u| self.law.eval_coeffs(c, u))
    }

    fn weighted_jacobian(&self) -> DMatrix<f64> {
        let c = self.params.as_slice();
        weighted_jacobian(self.data, c.len(), |u, g| self.law.gradient_coeffs(c, u, g))
    }
}

/// (model(u_i) − q_i)/σ_i.
fn weighted_residuals(data: &Data, model: impl Fn(f64) -> f64) -> DVector<f64> {
    DVector::from_fn(data.len(), |i, _| {
        (model(data.u[i]) - data.q[i]) / data.sigma[i]
    })
}

/// ∂model(u_i)/∂p_k / σ_i, with `gradient(u, out)` filling the k entries of one row.
fn weighted_jacobian(
    data: &Data,
    n_params: usize,
    gradient: impl Fn(f64, &mut [f64]),
) -> DMatrix<f64> {
    let mut jac = DMatrix::zeros(data.len(), n_params);
    let mut grad = vec![0.0; n_params];
    for i in 0..data.len() {
        gradient(data.u[i], &mut grad);
        for (k, g) in grad.iter().enumerate() {
            jac[(i, k)] = g / data.sigma[i];
        }
    }
    jac
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.params.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.params.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        // A trial step into overflow gives an infinite residual, which the solver rejects
        // and retries with a shorter step; NaN would poison its norms instead.
        Some(
            self.weighted_residuals()
                .map(|r| if r.is_nan() { f64::INFINITY } else { r }),
        )
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let jac = self.weighted_jacobian();
        jac.iter().all(|v| v.is_finite()).then_some(jac)
    }
}

/// Unscaled standard errors and χ²_red at the optimum, in the law's own parameters
/// (the covariance of (a, b, c) is that of the coefficients carried through b = B/A,
/// c = C/A to first order, which is what the Jacobian in (a, b, c) gives directly).
fn summarise(law: Law, data: &Data, values: Vec<f64>) -> Result<FitResult, FitError> {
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

/// sqrt(diag((JᵀJ)⁻¹)) for the weighted Jacobian J, via the SVD of J with its columns
/// scaled to unit norm: forming JᵀJ would square the condition number, and without the
/// scaling parameters of very different sizes (a ~ 1e-3, n ~ 2) would look degenerate.
fn standard_errors(law: Law, jac: &DMatrix<f64>) -> Result<Vec<f64>, FitError> {
    let scale: Vec<f64> = jac.column_iter().map(|c| c.norm()).collect();
    let undetermined = || {
        FitError::NoConvergence(format!(
            "{} law: the data do not determine all of {:?} at the optimum (singular JᵀWJ)",
            law.name(),
            law.param_names()
        ))
    };
    if scale.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return Err(undetermined());
    }
    let mut scaled = jac.clone();
    for (k, mut col) in scaled.column_iter_mut().enumerate() {
        col /= scale[k];
    }
    if !scaled.iter().all(|v| v.is_finite()) {
        return Err(undetermined());
    }
    let svd = scaled.svd(false, true);
    let s = &svd.singular_values;
    let s_max = s.max();
    if s.iter().any(|&v| v <= RANK_TOL * s_max) {
        return Err(undetermined());
    }
    let v_t = svd.v_t.as_ref().expect("SVD was asked for V^T");
    // (JᵀJ)⁻¹ = D⁻¹ V S⁻² Vᵀ D⁻¹, and only its diagonal is needed.
    let stderr = (0..scale.len())
        .map(|k| {
            let var: f64 = (0..s.len()).map(|j| (v_t[(j, k)] / s[j]).powi(2)).sum();
            var.sqrt() / scale[k]
        })
        .collect();
    Ok(stderr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A standard normal deviate (Box–Muller), so the tests need no distribution crate.
    fn normal(rng: &mut ChaCha8Rng) -> f64 {
        let u1: f64 = 1.0 - rng.random::<f64>(); // in (0, 1], so ln is finite
        let u2: f64 = rng.random();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// Synthetic ensemble means of `law` at `n` u* in [lo, hi], with Gaussian noise of
    /// σ = 3 % of the true flux plus an absolute 2e-3 (above the σ floor, so the weights
    /// are exactly the ones the noise was drawn with), and those σ returned.
    fn synthetic(law: Law, truth: &[f64], lo: f64, hi: f64, n: usize, seed: u64) -> [Vec<f64>; 3] {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let u: Vec<f64> = (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect();
        let sigma: Vec<f64> = u
            .iter()
            .map(|&u| 0.03 * law.eval(truth, u).abs() + 2e-3)
            .collect();
        let q = u
            .iter()
            .zip(&sigma)
            .map(|(&u, &s)| law.eval(truth, u) + s * normal(&mut rng))
            .collect();
        [u, q, sigma]
    }

    fn assert_recovers(fit: &FitResult, truth: &[f64]) {
        for (k, name) in fit.law.param_names().iter().enumerate() {
            let pull = (fit.values[k] - truth[k]) / fit.stderr[k];
            assert!(
                pull.abs() < 3.0,
                "{} {name}: fitted {} ± {}, true {} ({pull:.1} σ)",
                fit.law.name(),
                fit.values[k],
                fit.stderr[k],
                truth[k]
            );
        }
    }

    /// χ²_red of correctly weighted Gaussian noise has standard deviation sqrt(2/dof).
    fn assert_chi2_red_near_one(fit: &FitResult) {
        let tol = 3.0 * (2.0 / fit.dof as f64).sqrt();
        assert!(
            (fit.chi2_red - 1.0).abs() < tol,
            "{}: chi2_red {} with dof {} (tolerance {tol})",
            fit.law.name(),
            fit.chi2_red,
            fit.dof
        );
    }

    fn truth(law: Law) -> Vec<f64> {
        match law {
            Law::Quadratic => vec![2.0, 0.3],
            Law::QuadraticShifted => vec![1.5, 0.3, 0.4],
            Law::Cubic => vec![0.8, 0.3, 0.5, 0.2],
            Law::Bagnold => vec![1.2],
            Law::Power => vec![2.0, 0.3, 1.5],
            Law::Carneiro => vec![1.2, 0.3, 0.1],
        }
    }

    /// u* from 0.1 to 1.5 puts 7 of the 50 points below u_t = 0.3, as in a real sweep.
    const U_LO: f64 = 0.1;
    const U_HI: f64 = 1.5;

    #[test]
    fn each_law_recovers_its_parameters_within_three_standard_errors() {
        for (seed, law) in Law::ALL.into_iter().enumerate() {
            let truth = truth(law);
            let [u, q, s] = synthetic(law, &truth, U_LO, U_HI, 50, seed as u64);
            let fit = fit(law, &u, &q, &s).unwrap_or_else(|e| panic!("{}: {e}", law.name()));
            assert_recovers(&fit, &truth);
            assert_chi2_red_near_one(&fit);
            assert_eq!((fit.n_points, fit.dof), (50, 50 - truth.len()));
            assert_eq!((fit.u_star_min, fit.u_star_max), (U_LO, U_HI));
        }
    }

    /// The unscaled standard errors are right when σ is: over many noise draws about
    /// 68.3 % of the fitted values lie within one standard error of the truth. Tolerance:
    /// 3 binomial standard deviations counting one trial per draw (the parameters of one
    /// fit are correlated, so that is the conservative count).
    #[test]
    fn standard_errors_cover_the_truth_68_percent_of_the_time() {
        const DRAWS: usize = 100;
        for law in Law::ALL {
            let truth = truth(law);
            let (mut within, mut total) = (0, 0);
            for seed in 0..DRAWS as u64 {
                let [u, q, s] = synthetic(law, &truth, U_LO, U_HI, 50, 1000 + seed);
                let fit = fit(law, &u, &q, &s).unwrap_or_else(|e| panic!("{}: {e}", law.name()));
                for (k, t) in truth.iter().enumerate() {
                    total += 1;
                    within += usize::from((fit.values[k] - t).abs() < fit.stderr[k]);
                }
            }
            let fraction = within as f64 / total as f64;
            let tol = 3.0 * (0.683 * 0.317 / DRAWS as f64).sqrt();
            if law == Law::Carneiro {
                // Its jump pins u_t between two data points, which the linearised
                // covariance (the smooth part's slope only) does not see: its errors are
                // upper bounds, so they must cover at least 68 % (see Law::Carneiro).
                assert!(fraction > 0.683 - tol, "carneiro: {fraction} within 1σ");
                continue;
            }
            assert!(
                (fraction - 0.683).abs() < tol,
                "{}: {fraction} within 1σ",
                law.name()
            );
        }
    }

    #[test]
    fn shifted_quadratic_names_the_larger_root_the_threshold() {
        // With every point above both roots (0.3 and −b = −0.4) the curve alone cannot tell
        // which root is u_t; the convention says the larger, where the flux starts.
        let law = Law::QuadraticShifted;
        for seed in 0..10 {
            let [u, q, s] = synthetic(law, &truth(law), 0.35, U_HI, 40, 50 + seed);
            let fit = fit(law, &u, &q, &s).unwrap();
            assert!(
                fit.values[1] >= -fit.values[2],
                "u_t {} < -b {}",
                fit.values[1],
                -fit.values[2]
            );
            assert!(
                (fit.values[1] - 0.3).abs() < 4.0 * fit.stderr[1],
                "u_t {:?}",
                fit.values
            );
        }
    }

    #[test]
    fn all_zero_flux_is_an_error_not_a_fit() {
        let u = [0.1, 0.2, 0.3, 0.4, 0.5];
        for law in Law::ALL {
            let r = fit(law, &u, &[0.0; 5], &[0.0; 5]);
            assert!(
                matches!(r, Err(FitError::TooFewPoints(_))),
                "{}: {r:?}",
                law.name()
            );
        }
    }

    #[test]
    fn chi2_red_is_near_one_across_seeds_and_grows_when_sigma_is_understated() {
        let law = Law::Quadratic;
        let mut mean = 0.0;
        for seed in 0..20 {
            let [u, q, s] = synthetic(law, &truth(law), U_LO, U_HI, 30, 100 + seed);
            let good = fit(law, &u, &q, &s).unwrap();
            assert_chi2_red_near_one(&good);
            mean += good.chi2_red / 20.0;
            let halved: Vec<f64> = s.iter().map(|s| s / 2.0).collect();
            let bad = fit(law, &u, &q, &halved).unwrap();
            let ratio = bad.chi2_red / good.chi2_red;
            assert!(
                (ratio - 4.0).abs() < 1e-3,
                "σ/2 must give 4x chi2_red, got {ratio}"
            );
        }
        // The mean of 20 fits with dof 28 has standard deviation sqrt(2/28/20) ≈ 0.06.
        assert!((mean - 1.0).abs() < 0.2, "mean chi2_red {mean}");
    }

    #[test]
    fn stderr_is_not_rescaled_by_chi2_red() {
        let law = Law::Quadratic;
        let [u, q, s] = synthetic(law, &truth(law), U_LO, U_HI, 30, 7);
        let base = fit(law, &u, &q, &s).unwrap();
        // Doubling the scatter about the law but not σ quadruples χ² and leaves the
        // (unscaled) standard errors almost unchanged.
        let q2: Vec<f64> = u
            .iter()
            .zip(&q)
            .map(|(&u, &q)| 2.0 * q - law.eval(&base.values, u))
            .collect();
        let noisy = fit(law, &u, &q2, &s).unwrap();
        assert!(noisy.chi2_red > 3.0 * base.chi2_red);
        for k in 0..2 {
            let ratio = noisy.stderr[k] / base.stderr[k];
            assert!((ratio - 1.0).abs() < 0.1, "stderr ratio {ratio}");
        }
    }

    #[test]
    fn free_exponent_recovers_two_on_quadratic_data() {
        let [u, q, s] = synthetic(Law::Quadratic, &truth(Law::Quadratic), U_LO, U_HI, 40, 11);
        let fit = fit(Law::Power, &u, &q, &s).unwrap();
        assert_recovers(&fit, &[2.0, 0.3, 2.0]);
        assert!(
            fit.stderr[2] < 0.2,
            "n should be well determined: ± {}",
            fit.stderr[2]
        );
    }

    #[test]
    fn too_few_points_is_an_error_for_every_law() {
        for law in Law::ALL {
            let n = law.param_names().len(); // dof would be 0
            let [u, q, s] = synthetic(law, &truth(law), 0.5, 1.5, n.max(2), 3);
            let result = fit(law, &u[..n], &q[..n], &s[..n]);
            assert!(
                matches!(result, Err(FitError::TooFewPoints(_))),
                "{}: {result:?}",
                law.name()
            );
        }
    }

    /// The quick sweep's grid (log u* = 1, 2, 4, 8, 16), q of `law` at `truth` with 5 %
    /// errors (plus 10⁻³, above the σ floor).
    fn quick_grid(law: Law, truth: &[f64]) -> [Vec<f64>; 3] {
        let u = vec![1.0, 2.0, 4.0, 8.0, 16.0];
        let q: Vec<f64> = u.iter().map(|&u| law.eval(truth, u)).collect();
        let s = q.iter().map(|q| 0.05 * q.abs() + 1e-3).collect();
        [u, q, s]
    }

    #[test]
    fn a_fit_through_its_points_or_outside_its_domain_is_flagged_not_a_result() {
        // A bed at rest at u* = 1 and moving above: the cubic's four parameters pass
        // through the four moving points (issue #40: χ²_red 0.000 on five points).
        let [u, q, s] = quick_grid(Law::Cubic, &[0.05, 1.2, 1.0, 2.0]);
        let cubic = fit(Law::Cubic, &u, &q, &s).unwrap();
        assert_eq!((cubic.n_points, cubic.dof), (5, 1));
        assert!(cubic.chi2_red < 1e-3, "{}", cubic.chi2_red);
        assert!(cubic.values[1] > 1.0 && cubic.values[1] < 2.0, "{cubic:?}");
        assert!(
            cubic
                .flags
                .iter()
                .any(|f| f.starts_with("4 points above u_t for 4 parameters (dof 0 <= 0")),
            "{:?}",
            cubic.flags
        );
        // Two parameters on those points: determined, inside the domain, a result.
        let quadratic = fit(Law::Quadratic, &u, &q, &s).unwrap();
        assert!(quadratic.flags.is_empty(), "{:?}", quadratic.flags);
        // A flux that never stops: the free power law finds its u_t below 0.
        let [u, q, s] = quick_grid(Law::Power, &[0.3, -0.5, 2.0]);
        let power = fit(Law::Power, &u, &q, &s).unwrap();
        assert!((power.values[1] + 0.5).abs() < 0.05, "{:?}", power.values);
        assert_eq!(power.flags.len(), 1, "{:?}", power.flags);
        assert!(power.flags[0].starts_with("u_t = -0."), "{:?}", power.flags);
        // The same check that aggregation stores is what `flags` gives from the values.
        assert_eq!(power.flags, flags(Law::Power, &power.values, &u));
    }

    #[test]
    fn the_quick_sweeps_out_of_domain_fits_are_flagged() {
        // The quick sweep's parabolic ensemble means and errors as `sweep aggregate` read
        // them (sweeps/quick.json, 2 seeds, run at 17ab06a on 2026-12-24): the fits issue
        // #40 saw printed as results.
        let u = [0.05, 0.1, 0.3, 1.0, 3.0];
        let q = [
            0.0,
            2.456324463530333,
            26.809477313196233,
            246.37499636122988,
            3520.353392198812,
        ];
        let s = [
            0.0,
            0.08204310410680815,
            1.1663507355119318,
            0.15654635342470158,
            0.35305506613985926,
        ];
        let flagged = |law: Law| {
            let f = fit(law, &u, &q, &s).unwrap();
            (f.values.clone(), f.flags)
        };
        let (power, why) = flagged(Law::Power);
        assert!(
            power[1] < 0.0 && why.iter().any(|w| w.starts_with("u_t = -")),
            "{why:?}"
        );
        let (carneiro, why) = flagged(Law::Carneiro);
        assert!(carneiro[1] < 0.0 && carneiro[2] < 0.0, "{carneiro:?}");
        assert!(why.iter().any(|w| w.starts_with("q0 = -")), "{why:?}");
        let (_, why) = flagged(Law::Cubic);
        assert!(
            why.iter()
                .any(|w| w.starts_with("4 points above u_t for 4 parameters")),
            "{why:?}"
        );
        // The two-parameter quadratic is a bad fit there (chi2_red ~ 190), but a result.
        let (quadratic, why) = flagged(Law::Quadratic);
        assert!(
            quadratic[1] > 0.0 && why.is_empty(),
            "{quadratic:?} {why:?}"
        );
    }

    #[test]
    fn non_finite_points_are_left_out_and_can_leave_too_few() {
        let nan = f64::NAN;
        let r = fit(
            Law::Quadratic,
            &[0.5, 0.7, 0.9],
            &[0.1, nan, 0.7],
            &[0.01, 0.01, 0.01],
        );
        assert!(matches!(r, Err(FitError::TooFewPoints(_))), "{r:?}");
    }

    #[test]
    fn zero_flux_points_below_threshold_do_not_break_the_fit() {
        for law in [
            Law::Quadratic,
            Law::QuadraticShifted,
            Law::Cubic,
            Law::Power,
        ] {
            let truth = truth(law);
            let [mut u, mut q, mut s] = synthetic(law, &truth, 0.35, 1.5, 30, 21);
            // Below u_t = 0.3: exact zeros with σ = 0 (every seed gave no flux) and tiny
            // negative means with tiny σ, as the flux estimator produces there.
            for (i, &us) in [0.05, 0.1, 0.15, 0.2, 0.25, 0.28].iter().enumerate() {
                u.push(us);
                q.push(if i % 2 == 0 { 0.0 } else { -1e-9 });
                s.push(if i % 2 == 0 { 0.0 } else { 1e-9 });
            }
            let fit = fit(law, &u, &q, &s).unwrap_or_else(|e| panic!("{}: {e}", law.name()));
            assert_recovers(&fit, &truth);
            assert!(
                fit.chi2_red < 2.0,
                "{}: chi2_red {}",
                law.name(),
                fit.chi2_red
            );
            assert_eq!(
                (fit.n_points, fit.u_star_min, fit.u_star_max),
                (36, 0.05, 1.5)
            );
        }
    }

    #[test]
    fn eval_is_zero_below_threshold_and_finite_for_a_fractional_exponent() {
        assert_eq!(Law::Power.eval(&[2.0, 0.3, 1.5], 0.1), 0.0);
        assert_eq!(Law::Cubic.eval(&[1.0, 0.3, 0.5, 0.2], 0.3), 0.0);
        assert!((Law::Quadratic.eval(&[2.0, 0.3], 0.8) - 0.5).abs() < 1e-12);
        assert!((Law::Bagnold.eval(&[2.0], 0.5) - 0.25).abs() < 1e-12);
    }

    /// Central differences of `eval` against `gradient` at a few u* above threshold.
    fn assert_gradient_matches(
        name: &str,
        p: &[f64],
        eval: impl Fn(&[f64], f64) -> f64,
        gradient: impl Fn(&[f64], f64, &mut [f64]),
    ) {
        let mut grad = vec![0.0; p.len()];
        for u in [0.4, 0.9, 1.4] {
            gradient(p, u, &mut grad);
            for k in 0..p.len() {
                let h = 1e-6 * p[k].abs().max(1e-3);
                let (mut hi, mut lo) = (p.to_vec(), p.to_vec());
                hi[k] += h;
                lo[k] -= h;
                let fd = (eval(&hi, u) - eval(&lo, u)) / (2.0 * h);
                let ok = (fd - grad[k]).abs() < 1e-6 * (1.0 + fd.abs());
                assert!(ok, "{name} ∂{k} at u* = {u}: {fd} vs {}", grad[k]);
            }
        }
    }

    #[test]
    fn analytic_jacobians_match_finite_differences() {
        for law in Law::ALL {
            let p = truth(law);
            assert_gradient_matches(
                law.name(),
                &p,
                |p, u| law.eval(p, u),
                |p, u, g| law.gradient(p, u, g),
            );
            // Solver coordinates: for the polynomial laws A = a, B = a b, C = a c.
            let mut c = p.clone();
            if law.has_coefficients() {
                c[2..].iter_mut().for_each(|v| *v *= p[0]);
            }
            for (x, y) in law.params_from_coeffs(&c).iter().zip(&p) {
                assert!((x - y).abs() < 1e-12, "{}: params_from_coeffs", law.name());
            }
            let name = format!("{} (solver coordinates)", law.name());
            assert_gradient_matches(
                &name,
                &c,
                |c, u| law.eval_coeffs(c, u),
                |c, u, g| law.gradient_coeffs(c, u, g),
            );
        }
    }

    #[test]
    fn cubic_converges_where_the_data_want_a_through_zero() {
        // Flux rising as (u* − u_t)^1.7 pulls the cubic towards a ≤ 0 with large b, c;
        // in (a, b, c) the solver cannot pass a = 0 and ran out of patience on all 20
        // of these draws; in the coefficients x (A u*² + B u* + C) it does not.
        let truth = [2.0, 0.3, 1.7];
        for seed in 0..20 {
            let [u, q, s] = synthetic(Law::Power, &truth, U_LO, U_HI, 50, 300 + seed);
            let r = fit(Law::Cubic, &u, &q, &s);
            assert!(r.is_ok(), "seed {seed}: {r:?}");
        }
    }

    /// The jump of Carneiro's law is found between the two grid points that bracket it,
    /// and its height within its error, in every draw.
    #[test]
    fn carneiro_locates_the_jump_between_the_points_that_bracket_it() {
        let truth = [1.2, 0.3, 0.1];
        let spacing = (U_HI - U_LO) / 49.0;
        for seed in 0..20 {
            let [u, q, s] = synthetic(Law::Carneiro, &truth, U_LO, U_HI, 50, 500 + seed);
            let f = fit(Law::Carneiro, &u, &q, &s).unwrap();
            assert!(
                (f.values[1] - truth[1]).abs() < spacing,
                "seed {seed}: u_t {} against {} (points {spacing} apart)",
                f.values[1],
                truth[1]
            );
            assert!(
                (f.values[2] - truth[2]).abs() < 3.0 * f.stderr[2],
                "seed {seed}: {f:?}"
            );
        }
    }

    #[test]
    fn names_formulas_and_parameter_lists_agree() {
        let counts = [2, 3, 4, 1, 3, 3];
        for (law, n) in Law::ALL.into_iter().zip(counts) {
            assert_eq!(law.param_names().len(), n, "{}", law.name());
            assert!(law.formula().starts_with("q = a"));
        }
        assert_eq!(Law::QuadraticShifted.name(), "quadratic_shifted");
    }
}
