//! The decay forms of the flux against bed age (docs/notes/bed-age.md): their names,
//! formulas, parameters, and their value and gradient at an age t.
//!
//! Owns what a form *is*, which the bed-age fits ([`crate::analyze::bed_age`], which own
//! how a form is fitted), the figure and the report read. Pure arithmetic, as
//! [`crate::laws`] is for the flux laws: it imports nothing of the crate.

/// How the window means of q fall with the bed's age t (t0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DecayForm {
    /// q = q_inf + A exp(−t/T): an approach to a floor q_inf (which may be 0, armouring).
    Exponential,
    /// q = A t^(−p): a decline without a floor.
    Power,
    /// q = a − b ln t: a decline without a floor, reaching 0 at t = exp(a/b).
    Logarithmic,
}

/// The most parameters a form has (the exponential's three).
pub const MAX_PARAMS: usize = 3;

impl DecayForm {
    /// Every form, in the order tables list them.
    pub const ALL: [DecayForm; 3] = [
        DecayForm::Exponential,
        DecayForm::Power,
        DecayForm::Logarithmic,
    ];

    /// Name used in files: "exponential" "power" "logarithmic".
    pub fn name(self) -> &'static str {
        match self {
            DecayForm::Exponential => "exponential",
            DecayForm::Power => "power",
            DecayForm::Logarithmic => "logarithmic",
        }
    }

    /// The form of a file's name (`None`: not a form).
    pub fn from_name(name: &str) -> Option<DecayForm> {
        DecayForm::ALL.into_iter().find(|f| f.name() == name)
    }

    /// The formula, in the names of [`DecayForm::param_names`].
    pub fn formula(self) -> &'static str {
        match self {
            DecayForm::Exponential => "q = q_inf + A exp(-t/T)",
            DecayForm::Power => "q = A t^-p",
            DecayForm::Logarithmic => "q = a - b ln t",
        }
    }

    /// Parameter names, in the order of every parameter vector: the linear ones first,
    /// then the one the model is nonlinear in (T, p), if any.
    pub fn param_names(self) -> &'static [&'static str] {
        match self {
            DecayForm::Exponential => &["q_inf", "A", "T"],
            DecayForm::Power => &["A", "p"],
            DecayForm::Logarithmic => &["a", "b"],
        }
    }

    /// q at age `t` for parameters `p`.
    pub fn eval(self, p: &[f64], t: f64) -> f64 {
        match self {
            DecayForm::Exponential => p[0] + p[1] * (-t / p[2]).exp(),
            DecayForm::Power => p[0] * t.powf(-p[1]),
            DecayForm::Logarithmic => p[0] - p[1] * t.ln(),
        }
    }

    /// ∂q/∂p_k at age `t`, written into `out` (as long as the parameters).
    pub fn gradient(self, p: &[f64], t: f64, out: &mut [f64]) {
        match self {
            DecayForm::Exponential => {
                let e = (-t / p[2]).exp();
                out[0] = 1.0;
                out[1] = e;
                out[2] = p[1] * e * t / (p[2] * p[2]);
            }
            DecayForm::Power => {
                let x = t.powf(-p[1]);
                out[0] = x;
                out[1] = -p[0] * x * t.ln();
            }
            DecayForm::Logarithmic => {
                out[0] = 1.0;
                out[1] = -t.ln();
            }
        }
    }

    /// The columns of the linear parameters at age `t` when the nonlinear one is `g` (the
    /// model is their sum weighted by those parameters): what a fit at fixed `g` solves.
    pub fn linear_columns(self, g: f64, t: f64) -> Vec<f64> {
        match self {
            DecayForm::Exponential => vec![1.0, (-t / g).exp()],
            DecayForm::Power => vec![t.powf(-g)],
            DecayForm::Logarithmic => vec![1.0, -t.ln()],
        }
    }

    /// Whether the form has a nonlinear parameter (the last of its parameters).
    pub fn is_nonlinear(self) -> bool {
        !matches!(self, DecayForm::Logarithmic)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_parameters_match_the_formula() {
        for f in DecayForm::ALL {
            assert_eq!(DecayForm::from_name(f.name()), Some(f));
            assert!(f.param_names().len() <= MAX_PARAMS);
            for name in f.param_names() {
                assert!(f.formula().contains(name), "{name} in {}", f.formula());
            }
        }
        assert_eq!(DecayForm::from_name("cubic"), None);
    }

    #[test]
    fn the_gradient_is_the_derivative_and_the_columns_the_linear_part() {
        let params: [&[f64]; 3] = [&[2.0, 1.5, 120.0], &[6.0, 0.15], &[5.7, 0.5]];
        for (f, p) in DecayForm::ALL.into_iter().zip(params) {
            let t = 70.0;
            let mut g = vec![0.0; p.len()];
            f.gradient(p, t, &mut g);
            for k in 0..p.len() {
                let h = 1e-6 * p[k].abs();
                let (mut up, mut down) = (p.to_vec(), p.to_vec());
                up[k] += h;
                down[k] -= h;
                let numeric = (f.eval(&up, t) - f.eval(&down, t)) / (2.0 * h);
                assert!(
                    (numeric - g[k]).abs() < 1e-6 * g[k].abs().max(1e-3),
                    "{f:?} {k}"
                );
            }
            let cols = f.linear_columns(p[p.len() - 1], t);
            let linear = if f.is_nonlinear() {
                &p[..p.len() - 1]
            } else {
                p
            };
            let sum: f64 = cols.iter().zip(linear).map(|(c, v)| c * v).sum();
            assert!((sum - f.eval(p, t)).abs() < 1e-12, "{f:?}");
        }
    }
}
