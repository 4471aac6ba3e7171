//! The accuracy benchmark's statistics: ensembles over seeds, bias against the reference
//! with its statistical error, the PDF distance, the observed order of convergence and the
//! Pareto front.
//!
//! Pure functions of numbers; no runs, no printing. Means and standard errors are the
//! crate's one implementation, [`crate::analyze::stats`].

use crate::analyze::stats::{self, MeanSem};

/// The ensemble of `values` (one per seed), by the crate's one mean and standard error
/// ([`crate::analyze::stats::mean_sem`]).
pub fn ensemble(values: &[f64]) -> MeanSem {
    stats::mean_sem(values)
}

/// Element-wise mean of equally long vectors (each seed's PDF weighs the same).
pub fn mean_vector(vs: &[&[f64]]) -> Vec<f64> {
    stats::mean_vectors(vs, vs.first().map_or(0, |v| v.len()))
}

/// L1 distance Σ |p_i − q_i| between two discrete distributions over the same bins: 0 for
/// equal ones, 2 for disjoint ones; twice the total-variation distance.
pub fn l1(p: &[f64], q: &[f64]) -> f64 {
    p.iter().zip(q).map(|(a, b)| (a - b).abs()).sum()
}

/// A row's saturated flux against the reference's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// (q_row − q_ref) / |q_ref|.
    pub bias_rel: f64,
    /// sqrt(se_row² + se_ref²) / |q_ref|: the standard error of that difference for
    /// independent ensembles (conservative if the shared seeds correlate them). For the
    /// reference itself: se_ref / |q_ref|, its own error.
    pub stat_err_rel: f64,
    /// |bias| <= 2 × stat_err: the difference is not resolved (within noise).
    pub within_noise: bool,
}

/// Compares `row` with `reference`; `same` when the row is the reference.
pub fn compare(row: &MeanSem, reference: &MeanSem, same: bool) -> Comparison {
    let scale = reference.mean.abs();
    if same {
        return Comparison {
            bias_rel: 0.0,
            stat_err_rel: reference.sem / scale,
            within_noise: true,
        };
    }
    let bias_rel = (row.mean - reference.mean) / scale;
    let stat_err_rel = row.sem.hypot(reference.sem) / scale;
    Comparison {
        bias_rel,
        stat_err_rel,
        within_noise: bias_rel.abs() <= 2.0 * stat_err_rel,
    }
}

/// Observed order of convergence p from three step sizes in constant ratio r, by
/// Richardson: p = ln(|q(h1) − q(h2)| / |q(h2) − q(h3)|) / ln r. `points` are (h, ensemble)
/// with h descending. Uses the coarsest triple whose two differences are both resolved (each
/// beyond 2 standard errors) and of one sign; otherwise says why there is no order.
pub fn observed_order(points: &[(f64, MeanSem)]) -> Result<f64, String> {
    if points.len() < 3 {
        return Err(format!("needs three drag intervals, has {}", points.len()));
    }
    let mut reason = "every difference between successive intervals is within noise (2 sigma)";
    for w in points.windows(3) {
        let [(h1, a), (h2, b), (h3, c)] = [w[0], w[1], w[2]];
        let r = h1 / h2;
        if (h2 / h3 - r).abs() > 1e-9 * r || r <= 1.0 {
            continue;
        }
        let (d1, d2) = (a.mean - b.mean, b.mean - c.mean);
        let resolved = |d: f64, x: &MeanSem, y: &MeanSem| d.abs() > 2.0 * x.sem.hypot(y.sem);
        if !(resolved(d1, &a, &b) && resolved(d2, &b, &c)) {
            continue;
        }
        if d1.signum() != d2.signum() {
            reason = "resolved differences change sign (not in the asymptotic range)";
            continue;
        }
        return Ok((d1 / d2).abs().ln() / r.ln());
    }
    Err(reason.to_string())
}

/// For each (cost, error) point, whether no other point is at most as costly and at most
/// as wrong while strictly better in one of the two.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(c, e)| {
            !points
                .iter()
                .any(|&(c2, e2)| c2 <= c && e2 <= e && (c2 < c || e2 < e))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exact(mean: f64) -> MeanSem {
        MeanSem {
            n: 5,
            mean,
            sem: 1e-6,
        }
    }

    #[test]
    fn ensemble_error_is_the_seed_scatter_over_root_n() {
        let e = ensemble(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(e.mean, 2.5);
        // sample variance 5/3, sem = sqrt(5/3 / 4)
        assert!((e.sem - (5.0f64 / 12.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn bias_within_two_combined_sigma_is_noise() {
        let r = MeanSem {
            n: 5,
            mean: 100.0,
            sem: 0.6,
        };
        let row = MeanSem {
            n: 5,
            mean: 101.5,
            sem: 0.8,
        };
        let c = compare(&row, &r, false);
        assert!((c.bias_rel - 0.015).abs() < 1e-12);
        assert!((c.stat_err_rel - 0.01).abs() < 1e-12);
        assert!(c.within_noise);
        let far = MeanSem { mean: 103.0, ..row };
        assert!(!compare(&far, &r, false).within_noise);
        let same = compare(&r, &r, true);
        assert_eq!(same.bias_rel, 0.0);
        assert!((same.stat_err_rel - 0.006).abs() < 1e-12);
    }

    #[test]
    fn l1_of_disjoint_distributions_is_two() {
        assert_eq!(l1(&[1.0, 0.0], &[0.0, 1.0]), 2.0);
        assert_eq!(l1(&[0.5, 0.5], &[0.5, 0.5]), 0.0);
        let m = mean_vector(&[&[1.0, 0.0], &[0.0, 1.0]]);
        assert_eq!(m, vec![0.5, 0.5]);
    }

    #[test]
    fn observed_order_recovers_first_and_second_order() {
        for p in [1.0, 2.0] {
            let pts: Vec<(f64, MeanSem)> = [0.04, 0.02, 0.01, 0.005]
                .iter()
                .map(|&h: &f64| (h, exact(100.0 + 300.0 * h.powf(p))))
                .collect();
            let got = observed_order(&pts).unwrap();
            assert!((got - p).abs() < 1e-6, "{got} for {p}");
        }
    }

    #[test]
    fn observed_order_refuses_noise() {
        let noisy = |m: f64| MeanSem {
            n: 5,
            mean: m,
            sem: 1.0,
        };
        let pts = vec![
            (0.04, noisy(100.0)),
            (0.02, noisy(101.0)),
            (0.01, noisy(100.5)),
        ];
        assert!(observed_order(&pts).unwrap_err().contains("noise"));
        assert!(observed_order(&pts[..2]).is_err());
    }

    #[test]
    fn pareto_front_drops_dominated_points() {
        let front = pareto_front(&[(1.0, 0.1), (2.0, 0.05), (3.0, 0.2), (2.0, 0.05)]);
        assert_eq!(front, vec![true, true, false, true]);
    }
}
