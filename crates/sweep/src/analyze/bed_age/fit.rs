//! The decay forms ([`crate::decay`]) fitted to one u*'s window means of q at the
//! windows' mean ages, by weighted least squares (weights 1/q_sem², each σ floored as the
//! flux-law fits floor it, [`SIGMA_FLOOR_REL`]).
//!
//! Each form is linear in all its parameters but one (T, p): that one is scanned over a
//! grid, as `scripts/bed-age.py` does (T over 400 log-spaced values from 1/100 to 10 times
//! the last edge, p over 0 … 2 in steps of 0.005), the linear ones solved at each, and the
//! best grid value refined by a golden-section search between its neighbours, so a form
//! is fitted to its least-squares optimum and not to the grid's nearest value. The
//! standard errors are those of every parameter at the optimum, from the weighted Jacobian
//! ([`unscaled_stderr`], the flux-law fits' convention: not rescaled by χ²/dof); they
//! include the nonlinear parameter's uncertainty, so they are larger than the script's,
//! which held it fixed. The windows are taken as independent, which each seed's
//! persistent state makes optimistic.

use crate::analyze::fit::{unscaled_stderr, SIGMA_FLOOR_REL};
use crate::decay::DecayForm;
use crate::quote::num;
use crate::store::{BedAgeFit, BedAgeWindow};
use nalgebra::{DMatrix, DVector};

/// Golden-section steps: the bracket between two grid neighbours shrinks by 0.618 a step,
/// so 60 steps leave 10⁻¹² of it.
const GOLDEN_STEPS: usize = 60;

/// The points a fit uses: age, q and floored σ of each window with a finite mean q and
/// standard error (two seeds at least) at a positive age.
struct Points {
    t: Vec<f64>,
    q: Vec<f64>,
    sigma: Vec<f64>,
}

impl Points {
    fn of(windows: &[BedAgeWindow]) -> Points {
        let usable: Vec<&BedAgeWindow> = windows
            .iter()
            .filter(|w| w.age_mean > 0.0 && w.q_mean.is_finite() && w.q_sem.is_finite())
            .collect();
        let q_max = usable.iter().fold(0.0_f64, |m, w| m.max(w.q_mean.abs()));
        let floor = SIGMA_FLOOR_REL * q_max;
        Points {
            t: usable.iter().map(|w| w.age_mean).collect(),
            q: usable.iter().map(|w| w.q_mean).collect(),
            sigma: usable.iter().map(|w| w.q_sem.max(floor)).collect(),
        }
    }

    /// Σ ((model − q)/σ)².
    fn chi2(&self, model: impl Fn(f64) -> f64) -> f64 {
        (0..self.t.len())
            .map(|i| ((model(self.t[i]) - self.q[i]) / self.sigma[i]).powi(2))
            .sum()
    }
}

/// Every form fitted to the windows of one u* (rows in [`DecayForm::ALL`]'s order), the
/// one of lowest χ²/dof marked preferred; `t_scale` is the last window edge (the scan of
/// T is set by it). A bed at rest in every window is fitted by none.
pub(super) fn fit_forms(
    ensemble: &str,
    u_star: f64,
    windows: &[BedAgeWindow],
    t_scale: f64,
) -> Vec<BedAgeFit> {
    let at_rest = windows.iter().all(|w| w.n_moving == 0);
    let points = Points::of(windows);
    let mut rows: Vec<BedAgeFit> = DecayForm::ALL
        .into_iter()
        .map(|form| {
            let result = if at_rest {
                Err("bed at rest: no seed moves in any window".to_string())
            } else {
                fit(form, &points, t_scale)
            };
            row(ensemble, u_star, form, &points, result)
        })
        .collect();
    let reduced = |r: &BedAgeFit| r.chi2 / r.dof as f64;
    let best = rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r.fitted() && reduced(r).is_finite())
        .min_by(|a, b| reduced(a.1).total_cmp(&reduced(b.1)))
        .map(|(i, _)| i);
    if let Some(i) = best {
        rows[i].preferred = true;
    }
    rows
}

/// A fitted form: its parameters, their errors, χ² and a note (empty: nothing to say).
struct Fitted {
    values: Vec<f64>,
    stderr: Vec<f64>,
    chi2: f64,
    note: String,
}

fn row(
    ensemble: &str,
    u_star: f64,
    form: DecayForm,
    points: &Points,
    result: Result<Fitted, String>,
) -> BedAgeFit {
    let n = points.t.len();
    let dof = n.saturating_sub(form.param_names().len()) as u64;
    let (values, stderr, chi2, note) = match result {
        Ok(f) => (f.values, f.stderr, f.chi2, f.note),
        Err(why) => (Vec::new(), Vec::new(), f64::NAN, why),
    };
    BedAgeFit {
        ensemble: ensemble.to_string(),
        u_star,
        form: form.name().to_string(),
        values,
        stderr,
        chi2,
        dof,
        n_points: n as u64,
        preferred: false,
        note,
    }
}

/// One form fitted to `p`, or why it cannot be.
fn fit(form: DecayForm, p: &Points, t_scale: f64) -> Result<Fitted, String> {
    let k = form.param_names().len();
    if p.t.len() <= k {
        return Err(format!(
            "{} windows with a standard error for {k} parameters: no degree of freedom",
            p.t.len()
        ));
    }
    if p.q.iter().all(|&q| q == 0.0) {
        return Err("bed at rest: q is 0 in every window".into());
    }
    let (values, note) = if form.is_nonlinear() {
        scanned(form, p, t_scale)?
    } else {
        (
            linear(form, p, f64::NAN).ok_or("singular least squares")?.0,
            String::new(),
        )
    };
    let chi2 = p.chi2(|t| form.eval(&values, t));
    let mut jac = DMatrix::zeros(p.t.len(), k);
    let mut g = vec![0.0; k];
    for i in 0..p.t.len() {
        form.gradient(&values, p.t[i], &mut g);
        for (c, v) in g.iter().enumerate() {
            jac[(i, c)] = v / p.sigma[i];
        }
    }
    let stderr = unscaled_stderr(&jac).unwrap_or_else(|| vec![f64::NAN; k]);
    Ok(Fitted {
        values,
        stderr,
        chi2,
        note,
    })
}

/// The linear parameters at nonlinear parameter `g` by weighted least squares, and χ².
fn linear(form: DecayForm, p: &Points, g: f64) -> Option<(Vec<f64>, f64)> {
    let n = p.t.len();
    let cols = form.linear_columns(g, 1.0).len();
    let mut a = DMatrix::zeros(n, cols);
    for i in 0..n {
        for (c, v) in form.linear_columns(g, p.t[i]).into_iter().enumerate() {
            a[(i, c)] = v / p.sigma[i];
        }
    }
    let b = DVector::from_fn(n, |i, _| p.q[i] / p.sigma[i]);
    let beta = a.clone().svd(true, true).solve(&b, 1e-14).ok()?;
    let chi2 = (&a * &beta - &b).norm_squared();
    chi2.is_finite()
        .then(|| (beta.iter().copied().collect(), chi2))
}

/// The scan of a form's nonlinear parameter: (its grid, whether the grid is logarithmic).
fn scan_grid(form: DecayForm, t_scale: f64) -> (Vec<f64>, bool) {
    match form {
        DecayForm::Exponential => {
            let (lo, hi) = ((t_scale / 100.0).ln(), (10.0 * t_scale).ln());
            let grid = (0..400)
                .map(|i| (lo + (hi - lo) * i as f64 / 399.0).exp())
                .collect();
            (grid, true)
        }
        _ => ((0..=400).map(|i| 2.0 * i as f64 / 400.0).collect(), false),
    }
}

/// The nonlinear parameter scanned then refined, the linear ones solved at it: the
/// parameters in the form's order, and a note where the optimum is at the scan's end.
fn scanned(form: DecayForm, p: &Points, t_scale: f64) -> Result<(Vec<f64>, String), String> {
    let (grid, log) = scan_grid(form, t_scale);
    let chi2 = |g: f64| linear(form, p, g).map_or(f64::INFINITY, |l| l.1);
    let k = (0..grid.len())
        .min_by(|&a, &b| chi2(grid[a]).total_cmp(&chi2(grid[b])))
        .filter(|&k| chi2(grid[k]).is_finite())
        .ok_or("no value of the scan gives a finite chi2")?;
    let (lo, hi) = (grid[k.saturating_sub(1)], grid[(k + 1).min(grid.len() - 1)]);
    let g = if log {
        golden(|x| chi2(x.exp()), lo.ln(), hi.ln()).exp()
    } else {
        golden(chi2, lo, hi)
    };
    let g = if chi2(g) <= chi2(grid[k]) { g } else { grid[k] };
    let name = form.param_names()[form.param_names().len() - 1];
    let note = if k == 0 || k == grid.len() - 1 {
        format!(
            "{name} at the end of its scan ({} to {}): the windows do not bound it",
            num(grid[0]),
            num(grid[grid.len() - 1])
        )
    } else {
        String::new()
    };
    let mut values = linear(form, p, g).ok_or("singular least squares")?.0;
    values.push(g);
    Ok((values, note))
}

/// The minimum of `f` on [a, b] by golden-section search.
fn golden(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..GOLDEN_STEPS {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - r * (b - a);
            fc = f(c);
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + r * (b - a);
            fd = f(d);
        }
    }
    0.5 * (a + b)
}
