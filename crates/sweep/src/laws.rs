//! The flux laws of MODEL.md ("Flux laws to fit"): their names, formulas, parameters, and
//! their value and gradient at a u*.
//!
//! Owns what a law *is*, which the sweep definition (fit ranges by law name), the fits
//! ([`crate::analyze::fit`], which owns how a law is fitted), the figures and the report
//! all read. Pure arithmetic: it imports nothing of the crate.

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
    /// q = a (u* − u_t)(u*² + u_t²) + q0 above u_t: the DEM saltation law of Carneiro,
    /// Pähtz & Herrmann (PRL 107, 098001, 2011), whose q0 is the jump of the flux at onset.
    /// The jump pins u_t between two grid points, which the fit's linearised errors do not
    /// see (they take the smooth part's slope): its errors are upper bounds (they cover the
    /// truth in every draw of the fit tests, where the other laws' cover 68 %).
    Carneiro,
}

impl Law {
    /// Every law: MODEL.md's five in its order, then Carneiro's.
    pub const ALL: [Law; 6] = [
        Law::Quadratic,
        Law::QuadraticShifted,
        Law::Cubic,
        Law::Bagnold,
        Law::Power,
        Law::Carneiro,
    ];

    /// Name used in files: "quadratic" "quadratic_shifted" "cubic" "bagnold" "power"
    /// "carneiro".
    pub fn name(self) -> &'static str {
        match self {
            Law::Quadratic => "quadratic",
            Law::QuadraticShifted => "quadratic_shifted",
            Law::Cubic => "cubic",
            Law::Bagnold => "bagnold",
            Law::Power => "power",
            Law::Carneiro => "carneiro",
        }
    }

    /// The law as a formula; (u* − u_t) stands for max(u* − u_t, 0).
    pub fn formula(self) -> &'static str {
        match self {
            Law::Quadratic => "q = a (u* - u_t)^2",
            Law::QuadraticShifted => "q = a (u* - u_t) (u* + b)",
            Law::Cubic => "q = a (u* - u_t) (u*^2 + b u* + c)",
            Law::Bagnold => "q = a u*^3",
            Law::Power => "q = a (u* - u_t)^n",
            Law::Carneiro => "q = a (u* - u_t) (u*^2 + u_t^2) + q0",
        }
    }

    /// Names of the parameters, in the order of `FitResult::values`.
    pub fn param_names(self) -> &'static [&'static str] {
        match self {
            Law::Quadratic => &["a", "u_t"],
            Law::QuadraticShifted => &["a", "u_t", "b"],
            Law::Cubic => &["a", "u_t", "b", "c"],
            Law::Bagnold => &["a"],
            Law::Power => &["a", "u_t", "n"],
            Law::Carneiro => &["a", "u_t", "q0"],
        }
    }

    /// q at `u_star` for the given parameters (in `param_names` order). Laws with a
    /// threshold are 0 for u* ≤ u_t: no transport below threshold, and no fractional
    /// power of a negative number in the free-exponent law (Carneiro's jumps to q0 just
    /// above it).
    ///
    /// # Panics
    /// If `params` is shorter than `param_names()`.
    pub fn eval(self, params: &[f64], u_star: f64) -> f64 {
        let p = params;
        if self == Law::Bagnold {
            return p[0] * u_star.powi(3);
        }
        let x = u_star - p[1];
        if x <= 0.0 {
            return 0.0;
        }
        match self {
            Law::Quadratic => p[0] * x * x,
            Law::QuadraticShifted => p[0] * x * (u_star + p[2]),
            Law::Cubic => p[0] * x * (u_star * u_star + p[2] * u_star + p[3]),
            Law::Power => p[0] * x.powf(p[2]),
            Law::Carneiro => p[0] * x * (u_star * u_star + p[1] * p[1]) + p[2],
            Law::Bagnold => unreachable!("handled above"),
        }
    }

    /// ∂q/∂p_k at `u_star`, written into `out` (one entry per parameter).
    pub fn gradient(self, p: &[f64], u: f64, out: &mut [f64]) {
        if self == Law::Bagnold {
            out[0] = u.powi(3);
            return;
        }
        let x = u - p[1];
        if x <= 0.0 {
            // The law is identically 0 there, whatever the parameters.
            out.iter_mut().for_each(|g| *g = 0.0);
            return;
        }
        match self {
            Law::Quadratic => {
                out[0] = x * x;
                out[1] = -2.0 * p[0] * x;
            }
            Law::QuadraticShifted => {
                out[0] = x * (u + p[2]);
                out[1] = -p[0] * (u + p[2]);
                out[2] = p[0] * x;
            }
            Law::Cubic => {
                let poly = u * u + p[2] * u + p[3];
                out[0] = x * poly;
                out[1] = -p[0] * poly;
                out[2] = p[0] * x * u;
                out[3] = p[0] * x;
            }
            Law::Power => {
                let xn = x.powf(p[2]);
                out[0] = xn;
                out[1] = -p[0] * p[2] * xn / x;
                out[2] = p[0] * xn * x.ln();
            }
            Law::Carneiro => {
                // The jump at u_t has no derivative; the fit's grid over u_t finds it.
                let w = u * u + p[1] * p[1];
                out[0] = x * w;
                out[1] = p[0] * (2.0 * p[1] * x - w);
                out[2] = 1.0;
            }
            Law::Bagnold => unreachable!("handled above"),
        }
    }
}
