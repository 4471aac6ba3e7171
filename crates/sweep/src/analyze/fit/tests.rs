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
        Law::Owen => vec![2.0, 0.3],
        Law::Kawamura => vec![0.8, 0.3],
        Law::Lettau => vec![1.0, 0.3],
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
    let counts = [2, 3, 4, 1, 3, 3, 2, 2, 2];
    for (law, n) in Law::ALL.into_iter().zip(counts) {
        assert_eq!(law.param_names().len(), n, "{}", law.name());
        assert!(law.formula().starts_with("q = a"));
    }
    assert_eq!(Law::QuadraticShifted.name(), "quadratic_shifted");
}
