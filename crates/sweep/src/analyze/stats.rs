//! The few statistics every part of the crate shares: the mean, the sample variance and
//! the standard error of the mean over independent values (seeds), the element-wise mean
//! of equally long vectors (histograms), the median, and the per-u* rule over seeds
//! ([`over_seeds`]).
//!
//! Pure functions of numbers. What counts as a value (finite fluxes only, one per seed)
//! is the caller's choice; these functions do not filter, so a NaN in is a NaN out, except
//! [`over_seeds`], which is that choice: it leaves non-finite values out.
//! The order of the floating-point operations is fixed (sum in order, then divide), so
//! every caller gets the same bits for the same values.

/// Arithmetic mean; NaN for no values.
pub fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// Sample variance (divisor n − 1) about `mean`; NaN for fewer than two values.
pub fn sample_variance(values: &[f64], mean: f64) -> f64 {
    if values.len() < 2 {
        return f64::NAN;
    }
    values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (values.len() - 1) as f64
}

/// Mean and standard error of the mean of independent values (also `sweep compare`'s
/// moments and the accuracy benchmark's ensembles; serialised as `n`, `mean`, `sem`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MeanSem {
    /// Number of values.
    pub n: usize,
    /// Their mean (NaN if `n` = 0).
    pub mean: f64,
    /// Sample standard deviation / √n (NaN if `n` < 2).
    pub sem: f64,
}

/// The mean of `values` and its standard error from their scatter.
pub fn mean_sem(values: &[f64]) -> MeanSem {
    let n = values.len();
    let m = mean(values);
    MeanSem {
        n,
        mean: m,
        sem: (sample_variance(values, m) / n as f64).sqrt(),
    }
}

/// Mean of the finite values only; NaN if there are none.
pub fn mean_finite(values: impl IntoIterator<Item = f64>) -> f64 {
    let v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        f64::NAN
    } else {
        mean(&v)
    }
}

/// Element-wise mean of vectors of length `len` (each vector weighs the same; a shorter
/// one contributes only where it has values). Each element is the sum of `x / n` in
/// order, the form aggregation has always used for ensemble PDFs.
pub fn mean_vectors(vs: &[&[f64]], len: usize) -> Vec<f64> {
    let mut out = vec![0.0; len];
    for v in vs {
        for (o, x) in out.iter_mut().zip(v.iter()) {
            *o += x / vs.len() as f64;
        }
    }
    out
}

/// Mean and standard error over seeds of per-seed (value, own error) pairs, the non-finite
/// values left out: with n ≥ 2 the seeds' scatter over √n, with one seed its own error,
/// with none NaN. The rule every per-u* table over seeds follows.
pub fn over_seeds(values: impl IntoIterator<Item = (f64, f64)>) -> (f64, f64) {
    let v: Vec<(f64, f64)> = values.into_iter().filter(|v| v.0.is_finite()).collect();
    match v.len() {
        0 => (f64::NAN, f64::NAN),
        1 => v[0],
        _ => {
            let m = mean_sem(&v.iter().map(|x| x.0).collect::<Vec<_>>());
            (m.mean, m.sem)
        }
    }
}

/// The median of `v` (NaN for none).
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    match s.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => s[n / 2],
        n => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_sem_of_known_values() {
        let m = mean_sem(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(m.n, 4);
        assert_eq!(m.mean, 2.5);
        // Sample variance 5/3; sem = sqrt(5/12).
        assert!((m.sem - (5.0f64 / 12.0).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn too_few_values_give_nan_not_a_panic() {
        assert!(mean(&[]).is_nan());
        let one = mean_sem(&[3.0]);
        assert_eq!(one.mean, 3.0);
        assert!(one.sem.is_nan());
        assert!(mean_finite([f64::NAN, f64::INFINITY]).is_nan());
        assert_eq!(mean_finite([1.0, f64::NAN, 3.0]), 2.0);
    }

    #[test]
    fn vectors_average_element_wise() {
        let a = [1.0, 0.0, 2.0];
        let b = [3.0, 2.0];
        assert_eq!(mean_vectors(&[&a, &b], 3), vec![2.0, 1.0, 1.0]);
    }
}
