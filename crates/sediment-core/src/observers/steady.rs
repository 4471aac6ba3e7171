//! Steady state of a time series: end of the transient, saturated mean and its error bar.
//!
//! The transient is truncated by MSER-m (White 1997, "An effective truncation heuristic for
//! bias reduction in simulation output", Simulation 69:323; MSER-5 as in White, Cobb &
//! Spratt 2000): the series is cut into batches of m samples, and the truncation point d
//! (in batches, d ≤ k/2) minimises the squared standard error of the remaining batch means,
//! MSER(d) = Σ_{j>d} (Z_j − Z̄_d)² / (k − d)². The saturated value is the mean of the raw
//! samples after the cut; its standard error is from non-overlapping batch means with B
//! batches (Schmeiser 1982, "Batch size effects in the analysis of simulation output",
//! Oper. Res. 30:556, recommends 10 ≤ B ≤ 30), which accounts for correlation when batches
//! are longer than the correlation time. Pure functions; the engine and the sweep share them.

use crate::output::SteadyState;
use crate::scenario::SteadyConfig;

/// MSER-m truncation point in samples (a multiple of `m`), or `None` if fewer than two
/// batches exist.
pub fn mser_truncation(series: &[f64], m: usize) -> Option<usize> {
    let m = m.max(1);
    let k = series.len() / m;
    if k < 2 {
        return None;
    }
    let z: Vec<f64> = series[..k * m]
        .chunks_exact(m)
        .map(|c| c.iter().sum::<f64>() / m as f64)
        .collect();
    // Suffix sums give every MSER(d) in O(k).
    let (mut s1, mut s2) = (0.0, 0.0);
    let mut best = (f64::INFINITY, 0);
    let mut scores = vec![0.0; k];
    for d in (0..k).rev() {
        s1 += z[d];
        s2 += z[d] * z[d];
        let n = (k - d) as f64;
        let ss = (s2 - s1 * s1 / n).max(0.0);
        scores[d] = ss / (n * n);
    }
    for (d, &score) in scores.iter().enumerate().take(k / 2 + 1) {
        if score < best.0 {
            best = (score, d);
        }
    }
    Some(best.1 * m)
}

/// Mean and batch-means standard error of `x` with `batches` batches (fewer if `x` is short:
/// at least 2 samples per batch). `None` if fewer than 4 samples.
pub fn batch_means(x: &[f64], batches: usize) -> Option<(f64, f64)> {
    if x.len() < 4 {
        return None;
    }
    let b = batches.clamp(2, x.len() / 2);
    let size = x.len() / b;
    // Drop the remainder at the start: the end of a run is the most converged part.
    let x = &x[x.len() - b * size..];
    let means: Vec<f64> = x
        .chunks_exact(size)
        .map(|c| c.iter().sum::<f64>() / size as f64)
        .collect();
    let mean = means.iter().sum::<f64>() / b as f64;
    let var = means.iter().map(|m| (m - mean) * (m - mean)).sum::<f64>() / (b - 1) as f64;
    Some((mean, (var / b as f64).sqrt()))
}

/// Steady-state summary of a series sampled every `dt` starting at t = 0.
pub fn analyze(series: &[f64], dt: f64, cfg: &SteadyConfig) -> Option<SteadyState> {
    let m = cfg.mser_batch as usize;
    let first = mser_truncation(series, m)?;
    let (q_sat, q_sat_stderr) = batch_means(&series[first..], cfg.batches as usize)?;
    Some(SteadyState {
        q_sat,
        q_sat_stderr,
        transient_length: first as f64 * dt,
        first_steady_sample: first,
        method: format!(
            "MSER-{m} truncation (White 1997); batch means, {} batches (Schmeiser 1982)",
            cfg.batches
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        // Sum of uniforms: close enough to Gaussian, variance 1.
        (0..n)
            .map(|_| (0..12).map(|_| rng.random::<f64>()).sum::<f64>() - 6.0)
            .collect()
    }

    #[test]
    fn mser_finds_the_end_of_an_exponential_transient() {
        let x: Vec<f64> = noise(2000, 3)
            .iter()
            .enumerate()
            .map(|(i, e)| 5.0 - 5.0 * (-(i as f64) / 50.0).exp() + 0.1 * e)
            .collect();
        let cut = mser_truncation(&x, 5).unwrap();
        // The bias falls below the noise (0.1 / √5 per batch) near 50 ln(5/0.045) ≈ 235.
        assert!((100..500).contains(&cut), "cut at {cut}");
    }

    #[test]
    fn stationary_series_is_barely_truncated() {
        let x = noise(1000, 4);
        assert!(mser_truncation(&x, 5).unwrap() < 250);
    }

    #[test]
    fn batch_means_error_covers_the_true_mean_for_white_noise() {
        // For iid unit noise, stderr ≈ 1/√n; check the estimate within 40 % (20 batches:
        // the relative sd of the estimate is ≈ 1/√(2·19) ≈ 16 %).
        let x = noise(4000, 5);
        let (mean, se) = batch_means(&x, 20).unwrap();
        let expected = 1.0 / (4000f64).sqrt();
        assert!((se / expected - 1.0).abs() < 0.4, "se {se} vs {expected}");
        assert!(mean.abs() < 4.0 * expected);
    }

    #[test]
    fn batch_means_error_grows_with_correlation() {
        // AR(1) with φ = 0.9: the true stderr is √((1+φ)/(1−φ)) ≈ 4.36 × the naive one.
        let e = noise(20000, 6);
        let mut x = vec![0.0; e.len()];
        for i in 1..e.len() {
            x[i] = 0.9 * x[i - 1] + e[i];
        }
        let (_, se) = batch_means(&x, 20).unwrap();
        let sd = (1.0 / (1.0 - 0.81f64)).sqrt();
        let naive = sd / (x.len() as f64).sqrt();
        let ratio = se / naive;
        assert!(ratio > 3.0 && ratio < 6.0, "ratio {ratio}");
    }

    #[test]
    fn analyze_reports_transient_in_time_units() {
        let x: Vec<f64> = (0..1000).map(|i| if i < 200 { 0.0 } else { 1.0 }).collect();
        let s = analyze(&x, 0.1, &SteadyConfig::default()).unwrap();
        assert!((s.transient_length - 20.0).abs() < 1e-9);
        assert_eq!(s.first_steady_sample, 200);
        assert!((s.q_sat - 1.0).abs() < 1e-12);
    }

    #[test]
    fn too_short_series_has_no_steady_state() {
        assert!(analyze(&[1.0, 2.0, 3.0], 0.1, &SteadyConfig::default()).is_none());
    }
}
