//! The least-squares problem the solver sees: the coordinates each law is solved in (for
//! the polynomial laws, coefficients in which the model is linear), the weighted residuals
//! and Jacobian, and one Levenberg–Marquardt run. Does not choose where a run starts
//! ([`super::start`]) nor what the optimum's errors are ([`super::uncertainty`]).

use super::{Data, FitError};
use crate::laws::Law;
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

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
    pub(super) fn has_coefficients(self) -> bool {
        matches!(self, Law::QuadraticShifted | Law::Cubic)
    }

    /// Law parameters from solver coordinates (b and c are infinite when A = 0).
    pub(super) fn params_from_coeffs(self, c: &[f64]) -> Vec<f64> {
        if !self.has_coefficients() {
            return c.to_vec();
        }
        let mut p = c.to_vec();
        p[2..].iter_mut().for_each(|v| *v /= c[0]);
        p
    }

    /// q at `u` from solver coordinates.
    pub(super) fn eval_coeffs(self, c: &[f64], u: f64) -> f64 {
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
    pub(super) fn gradient_coeffs(self, c: &[f64], u: f64, out: &mut [f64]) {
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

/// One Levenberg–Marquardt run from `start` (solver coordinates): (χ², the optimum).
pub(super) fn solve(law: Law, data: &Data, start: Vec<f64>) -> Result<(f64, Vec<f64>), FitError> {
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
pub(super) fn weighted_residuals(data: &Data, model: impl Fn(f64) -> f64) -> DVector<f64> {
    DVector::from_fn(data.len(), |i, _| {
        (model(data.u[i]) - data.q[i]) / data.sigma[i]
    })
}

/// ∂model(u_i)/∂p_k / σ_i, with `gradient(u, out)` filling the k entries of one row.
pub(super) fn weighted_jacobian(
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
