//! The flux laws of docs/model.md ("Flux laws to fit"): their names, formulas, parameters, and
//! their value and gradient at a u*.
//!
//! Owns what a law *is*, which the sweep definition (fit ranges by law name), the fits
//! ([`crate::analyze::fit`], which owns how a law is fitted), the figures and the report
//! all read. Pure arithmetic: it imports nothing of the crate.

/// The flux laws of docs/model.md, each with its physical domain: the parameters for which
/// the formula is a flux law at all (q = 0 up to a threshold u_t ≥ 0, then positive and
/// growing without bound). A fit outside it is no result ([`Law::domain_violations`]).
/// Common to every law with a threshold: u_t ≥ 0 (a negative threshold is the law
/// reaching below still fluid: the data hold no threshold it can find) and a > 0 (a
/// flux falling below zero above the threshold).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// q = a (u* − u_t)². Domain: a > 0, u_t ≥ 0.
    Quadratic,
    /// q = a (u* − u_t)(u* + b). Domain: a > 0, u_t ≥ 0, u_t + b ≥ 0 (the factor u* + b
    /// positive above u_t; else the flux starts negative).
    QuadraticShifted,
    /// q = a (u* − u_t)(u*² + b u* + c). Domain: a > 0, u_t ≥ 0, no real root of
    /// u*² + b u* + c above u_t (else the flux falls back to zero there and turns negative).
    Cubic,
    /// q = a u*³. Domain: a > 0.
    Bagnold,
    /// q = a (u* − u_t)^n. Domain: a > 0, u_t ≥ 0, [`POWER_N_MIN`] ≤ n ≤ [`POWER_N_MAX`].
    Power,
    /// q = a (u* − u_t)(u*² + u_t²) + q0 above u_t: the DEM saltation law of Carneiro,
    /// Pähtz & Herrmann (PRL 107, 098001, 2011), whose q0 is the jump of the flux at onset.
    /// The jump pins u_t between two grid points, which the fit's linearised errors do not
    /// see (they take the smooth part's slope): its errors are upper bounds (they cover the
    /// truth in every draw of the fit tests, where the other laws' cover 68 %).
    /// Domain: a > 0, u_t ≥ 0, q0 ≥ 0 (a flux that jumps up at onset, not down to a
    /// negative one).
    Carneiro,
    /// q = a (u*² − u_t²) above u_t: Owen's (1964) law as Ungar & Haff (1987) derived it
    /// from the fluid's momentum balance, the saturated flux of a transport that slows the
    /// fluid at the bed to its threshold speed. Domain: a > 0, u_t ≥ 0. Opt-in
    /// ([`Law::opt_in`]).
    Owen,
    /// q = a (u* − u_t)(u* + u_t)²: Kawamura's (1951) law, Owen's with the excess momentum
    /// flux carried at the speed u* + u_t. Domain: a > 0, u_t ≥ 0. Opt-in.
    Kawamura,
    /// q = a (u* − u_t) u*²: Lettau & Lettau's (1978) law, Bagnold's u*³ shifted by the
    /// threshold. Domain: a > 0, u_t ≥ 0. Opt-in.
    Lettau,
}

/// The free exponent's physical range, from docs/model.md's laws themselves: they rise from
/// their threshold as (u* − u_t)¹ (the shifted quadratic and the cubic at u_t) to u*³
/// (Bagnold's, the fluid's momentum-flux bound) far above it. n < 1 is a flux rising
/// infinitely steeply at u_t (a jump, which Carneiro's q0 describes); n > 3 outgrows
/// Bagnold's law.
pub const POWER_N_MIN: f64 = 1.0;
/// See [`POWER_N_MIN`].
pub const POWER_N_MAX: f64 = 3.0;

impl Law {
    /// Every law: docs/model.md's five in its order, then Carneiro's, then the three
    /// opt-in laws of the fluid-feedback sweeps (Owen's and its shifted forms).
    pub const ALL: [Law; 9] = [
        Law::Quadratic,
        Law::QuadraticShifted,
        Law::Cubic,
        Law::Bagnold,
        Law::Power,
        Law::Carneiro,
        Law::Owen,
        Law::Kawamura,
        Law::Lettau,
    ];

    /// Whether the law is fitted only where a sweep definition's `fits` (or a profile's)
    /// names it; the others are fitted on every ensemble. The laws added with fluid
    /// feedback are, so that `sweep aggregate` of every sweep defined before them writes
    /// the fits its committed summary holds.
    pub fn opt_in(self) -> bool {
        matches!(self, Law::Owen | Law::Kawamura | Law::Lettau)
    }

    /// Name used in files: "quadratic" "quadratic_shifted" "cubic" "bagnold" "power"
    /// "carneiro" "owen" "kawamura" "lettau".
    pub fn name(self) -> &'static str {
        match self {
            Law::Quadratic => "quadratic",
            Law::QuadraticShifted => "quadratic_shifted",
            Law::Cubic => "cubic",
            Law::Bagnold => "bagnold",
            Law::Power => "power",
            Law::Carneiro => "carneiro",
            Law::Owen => "owen",
            Law::Kawamura => "kawamura",
            Law::Lettau => "lettau",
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
            Law::Owen => "q = a (u*^2 - u_t^2)",
            Law::Kawamura => "q = a (u* - u_t) (u* + u_t)^2",
            Law::Lettau => "q = a (u* - u_t) u*^2",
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
            Law::Owen | Law::Kawamura | Law::Lettau => &["a", "u_t"],
        }
    }

    /// Why `params` (in `param_names` order) lie outside the law's domain (the enum's
    /// docs), one phrase per condition broken (`u_t = -0.096 < 0`); empty inside it.
    /// Checked on the values, not their errors: a value outside is what the fit reports.
    ///
    /// # Panics
    /// If `params` is shorter than `param_names()`.
    pub fn domain_violations(self, params: &[f64]) -> Vec<String> {
        let p = params;
        let mut out = Vec::new();
        let mut need = |ok: bool, what: String| {
            // NaN fails every condition: a parameter that is not a number is no result.
            if !ok {
                out.push(what);
            }
        };
        need(p[0] > 0.0, format!("a = {} <= 0", short(p[0])));
        if self == Law::Bagnold {
            return out;
        }
        need(p[1] >= 0.0, format!("u_t = {} < 0", short(p[1])));
        match self {
            Law::QuadraticShifted => need(
                p[1] + p[2] >= 0.0,
                format!(
                    "u_t + b = {} < 0 (the flux starts negative)",
                    short(p[1] + p[2])
                ),
            ),
            Law::Cubic => {
                let top = largest_real_root(p[2], p[3]);
                need(
                    top.is_none_or(|r| r <= p[1]),
                    format!(
                        "u*^2 + b u* + c has a root at u* = {} above u_t (the flux falls back to 0 there)",
                        short(top.unwrap_or(f64::NAN))
                    ),
                );
            }
            Law::Power => need(
                (POWER_N_MIN..=POWER_N_MAX).contains(&p[2]),
                format!("n = {} outside [{POWER_N_MIN}, {POWER_N_MAX}]", short(p[2])),
            ),
            Law::Carneiro => need(p[2] >= 0.0, format!("q0 = {} < 0", short(p[2]))),
            Law::Quadratic | Law::Bagnold | Law::Owen | Law::Kawamura | Law::Lettau => {}
        }
        out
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
            Law::Owen => p[0] * x * (u_star + p[1]),
            Law::Kawamura => p[0] * x * (u_star + p[1]) * (u_star + p[1]),
            Law::Lettau => p[0] * x * u_star * u_star,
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
            Law::Owen => {
                out[0] = x * (u + p[1]);
                out[1] = -2.0 * p[0] * p[1];
            }
            Law::Kawamura => {
                let s = u + p[1];
                out[0] = x * s * s;
                // ∂/∂u_t of (u − u_t)(u + u_t)² = (u + u_t)(2 (u − u_t) − (u + u_t)).
                out[1] = p[0] * s * (2.0 * x - s);
            }
            Law::Lettau => {
                out[0] = x * u * u;
                out[1] = -p[0] * u * u;
            }
            Law::Bagnold => unreachable!("handled above"),
        }
    }
}

/// The larger real root of u² + b u + c (None: no real root; NaN coefficients give NaN).
fn largest_real_root(b: f64, c: f64) -> Option<f64> {
    let disc = b * b - 4.0 * c;
    (disc >= 0.0 || disc.is_nan()).then(|| (-b + disc.sqrt()) / 2.0)
}

/// A parameter in a flag's phrase: four significant digits.
fn short(v: f64) -> String {
    format!("{}", format!("{v:.3e}").parse::<f64>().unwrap_or(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_law_inside_its_domain_has_no_violation_and_each_condition_is_named() {
        let inside = [
            (Law::Quadratic, vec![2.0, 1.2]),
            (Law::QuadraticShifted, vec![2.0, 1.2, -1.2]),
            (Law::Cubic, vec![2.0, 1.2, -1.0, 0.2]),
            (Law::Cubic, vec![2.0, 1.2, 0.0, 1.0]),
            (Law::Bagnold, vec![0.1]),
            (Law::Power, vec![10.0, 0.0, 1.0]),
            (Law::Power, vec![10.0, 1.3, 3.0]),
            (Law::Carneiro, vec![3.0, 1.3, 0.0]),
        ];
        for (law, p) in &inside {
            assert!(law.domain_violations(p).is_empty(), "{law:?} {p:?}");
        }
        // The quick sweep's power law and Carneiro's law (issue #40).
        assert_eq!(
            Law::Power.domain_violations(&[3.0, -0.096, 2.0]),
            ["u_t = -0.096 < 0"]
        );
        assert_eq!(
            Law::Carneiro.domain_violations(&[0.8, -0.88, -69.0]),
            ["u_t = -0.88 < 0", "q0 = -69 < 0"]
        );
        assert_eq!(
            Law::Bagnold.domain_violations(&[-8.17e-4]),
            ["a = -0.000817 <= 0"]
        );
        assert_eq!(
            Law::Power.domain_violations(&[8.6, 1.34, 0.499]),
            ["n = 0.499 outside [1, 3]"]
        );
        assert_eq!(
            Law::QuadraticShifted.domain_violations(&[2.0, 1.2, -1.5])[0],
            "u_t + b = -0.3 < 0 (the flux starts negative)"
        );
        // The committed log sweep's cubic: a < 0 and its factor vanishes at u* = 31.2,
        // where the flux it draws up to u* = 5 would turn back to 0.
        let v = Law::Cubic.domain_violations(&[-0.134, 1.25, -29.2, -61.9]);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(
            v[1].starts_with("u*^2 + b u* + c has a root at u* = 31.18 "),
            "{v:?}"
        );
        // Not a number is outside every domain.
        assert!(!Law::Quadratic
            .domain_violations(&[f64::NAN, 1.0])
            .is_empty());
        assert!(!Law::Cubic
            .domain_violations(&[1.0, 1.0, f64::NAN, 0.0])
            .is_empty());
    }
}
