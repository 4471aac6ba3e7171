//! Weighted least-squares fits of the flux laws of MODEL.md (stub; owned by the fit/plot engineer).

/// The flux laws of MODEL.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// q = a (u* − u_t)².
    Quadratic,
    /// q = a (u* − u_t)(u* + b).
    QuadraticShifted,
    /// q = a (u* − u_t)(u*² + b u* + c).
    Cubic,
    /// q = a u*³.
    Bagnold,
    /// q = a (u* − u_t)^n.
    Power,
}

impl Law {
    /// Every law, in MODEL.md's order.
    pub const ALL: [Law; 5] = [
        Law::Quadratic,
        Law::QuadraticShifted,
        Law::Cubic,
        Law::Bagnold,
        Law::Power,
    ];

    /// Name used in files: "quadratic" "quadratic_shifted" "cubic" "bagnold" "power".
    pub fn name(self) -> &'static str {
        match self {
            Law::Quadratic => "quadratic",
            Law::QuadraticShifted => "quadratic_shifted",
            Law::Cubic => "cubic",
            Law::Bagnold => "bagnold",
            Law::Power => "power",
        }
    }

    /// The law as a formula.
    pub fn formula(self) -> &'static str {
        todo!()
    }

    /// Names of the parameters, in the order of `FitResult::values`.
    pub fn param_names(self) -> &'static [&'static str] {
        todo!()
    }

    /// q at `u_star` for the given parameters.
    pub fn eval(self, params: &[f64], u_star: f64) -> f64 {
        let _ = (params, u_star);
        todo!()
    }
}

/// A fitted law.
#[derive(Debug, Clone, PartialEq)]
pub struct FitResult {
    /// The law.
    pub law: Law,
    /// Fitted parameter values.
    pub values: Vec<f64>,
    /// Their standard errors.
    pub stderr: Vec<f64>,
    /// Reduced χ².
    pub chi2_red: f64,
    /// Degrees of freedom.
    pub dof: usize,
    /// Smallest u* used.
    pub u_star_min: f64,
    /// Largest u* used.
    pub u_star_max: f64,
    /// Number of points used.
    pub n_points: usize,
}

/// Why a fit failed.
#[derive(Debug, thiserror::Error)]
pub enum FitError {
    /// Not enough points for the law's parameters.
    #[error("{0}")]
    TooFewPoints(String),
    /// The solver did not converge.
    #[error("{0}")]
    NoConvergence(String),
}

/// Weighted least squares over the points the law can describe (the fit engineer chooses and
/// documents the selection); sigma are standard errors.
pub fn fit(law: Law, u_star: &[f64], q: &[f64], sigma: &[f64]) -> Result<FitResult, FitError> {
    let _ = (law, u_star, q, sigma);
    Err(FitError::NoConvergence("fitting is not built yet".into()))
}
