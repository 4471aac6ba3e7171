//! Is the steady part steady? The stationarity test of q(t) after the MSER cut, and the
//! correlation-aware error of its mean.
//!
//! Owns two statistics of a series, both pure functions that the engine (end of run), the
//! adaptive stop rule and the sweep (job files written before the test existed) share:
//!
//! - **the integrated autocorrelation time** τ_int = 1 + 2 Σ_{t≥1} ρ(t) (in samples, so
//!   that the variance of a mean of n samples is σ² τ_int / n), estimated with Sokal's
//!   automatic window (Sokal 1997, "Monte Carlo methods in statistical mechanics", in
//!   *Functional Integration*, Plenum, §3: the smallest window M with M ≥ c τ_int(M), c =
//!   [`WINDOW_C`] = 4, his choice for a roughly exponential decay), from the series'
//!   residuals about its own mean or least-squares line, or about those of consecutive
//!   segments ([`long_run_variance`]). Each fitted parameter lowers every autocovariance by
//!   about σ² τ_int / n, so the windowed sum is low by a factor 1 − (2M + 1) p / n for p
//!   parameters; it is divided by that factor (first order; it matters here: q's
//!   correlation time is 10–50 samples on the model's beds and a run holds a few hundred of
//!   them). The window is capped at a quarter of a segment; a series whose window is not
//!   found below the cap (τ_int above about a sixteenth of the series) is flagged
//!   (`window_found = false`) and its τ_int is then a lower bound;
//! - **the split-window drift test** ([`drift_test`]): the difference D = x̄_last − x̄_first
//!   of the means of the last and first thirds of the steady part, over its error
//!   σ_D = √(S (1/n_first + 1/n_last)), with S = σ² τ_int the long-run variance of the
//!   residuals about the steady part's least-squares line (about the plain mean, a drift
//!   adds to every lag's covariance and the window runs to its cap, so the drift would
//!   inflate its own error), and z = D / σ_D. The middle third separates the two windows,
//!   so their means are nearly independent for a correlation time shorter than a third.
//!   The verdict is `drifting` when |z| exceeds `steady.drift_z` (default 3: a two-sided
//!   normal tail of 0.27 %; measured 1.0 % on stationary AR(1) series of 50 τ_int, whose
//!   estimated error scatters, and 4–6 % on the model's saltating beds, whose z scatter
//!   with sd 1.2–1.3: BENCHMARKS.md, *Stationarity test*), `steady` otherwise. The p-value
//!   is the two-sided normal tail.
//!
//! [`analyze`] applies both to the part of a series after [`steady::mser_truncation`]'s cut
//! (the same cut as [`steady::analyze`]), and also returns the error of q_sat from τ_int
//! about the whole steady part's mean (`q_sat_err_iat`), beside the batch-means error that
//! `steady` reports.

use crate::observers::steady;
use crate::output::Stationarity;
use crate::scenario::SteadyConfig;

/// Sokal's window constant c: the window is the smallest M with M ≥ c τ_int(M).
pub const WINDOW_C: f64 = 4.0;

/// Fewest samples [`drift_test`] analyses (ten per third).
pub const MIN_SAMPLES: usize = 30;

/// The integrated autocorrelation time of a series and the long-run variance it implies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iat {
    /// τ_int in samples: S / Γ(0), ≥ 0.
    pub tau: f64,
    /// The window M (lags summed), in samples.
    pub window: usize,
    /// Whether Sokal's condition M ≥ c τ_int(M) was met below the cap.
    pub window_found: bool,
    /// The variance Γ(0) of the residuals.
    pub variance: f64,
    /// The long-run variance S = Γ(0) + 2 Σ_{t=1}^{M} Γ(t), corrected for the subtracted
    /// means: the variance of a mean of n samples is S / n.
    pub long_run_variance: f64,
}

/// Sokal-windowed τ_int and long-run variance of `x` about the means of `segments` equal
/// consecutive parts (1: about its own mean), or, with `detrend`, about each part's
/// least-squares line. `None` if a part has fewer than 8 samples.
pub fn long_run_variance(x: &[f64], segments: usize, detrend: bool) -> Option<Iat> {
    let k = segments.max(1);
    let n = x.len();
    let bounds: Vec<usize> = (0..=k).map(|j| j * n / k).collect();
    let parts: Vec<&[f64]> = bounds.windows(2).map(|w| &x[w[0]..w[1]]).collect();
    let shortest = parts.iter().map(|p| p.len()).min()?;
    if shortest < 8 {
        return None;
    }
    let resid: Vec<Vec<f64>> = parts
        .iter()
        .map(|p| {
            let len = p.len() as f64;
            let m = p.iter().sum::<f64>() / len;
            let c = (len - 1.0) / 2.0;
            let slope = if detrend {
                let sxy: f64 = p
                    .iter()
                    .enumerate()
                    .map(|(i, v)| (i as f64 - c) * (v - m))
                    .sum();
                let sxx = len * (len * len - 1.0) / 12.0;
                sxy / sxx
            } else {
                0.0
            };
            p.iter()
                .enumerate()
                .map(|(i, v)| v - m - slope * (i as f64 - c))
                .collect()
        })
        .collect();
    // Parameters fitted per part: the mean, and the slope with `detrend`.
    let fitted = k * if detrend { 2 } else { 1 };
    // Autocovariance at lag t, pooled over the parts, each pair counted once (unbiased
    // normalisation, so the window's sum is not shrunk by the lag weights).
    let gamma = |t: usize| -> f64 {
        let (mut s, mut c) = (0.0, 0usize);
        for r in &resid {
            if r.len() > t {
                s += r.iter().zip(&r[t..]).map(|(a, b)| a * b).sum::<f64>();
                c += r.len() - t;
            }
        }
        s / c.max(1) as f64
    };
    let g0 = gamma(0);
    let cap = (shortest / 4).max(1);
    if g0 <= 0.0 {
        return Some(Iat {
            tau: 1.0,
            window: 0,
            window_found: true,
            variance: 0.0,
            long_run_variance: 0.0,
        });
    }
    let mut sum = g0;
    let mut window = cap;
    let mut found = false;
    for m in 1..=cap {
        sum += 2.0 * gamma(m);
        if m as f64 >= WINDOW_C * sum / g0 {
            window = m;
            found = true;
            break;
        }
    }
    // Each part's mean lowers every lag's covariance by ≈ S / n_part (its slope by about as
    // much again): the sum over 2M + 1 lags is low by (2M + 1) · (parameters fitted) / n.
    let shrink = 1.0 - (2 * window + 1) as f64 * fitted as f64 / n as f64;
    let s = (sum / shrink.max(0.25)).max(0.0);
    Some(Iat {
        tau: s / g0,
        window,
        window_found: found,
        variance: g0,
        long_run_variance: s,
    })
}

/// Two-sided normal tail P(|Z| > |z|) (erfc by Numerical Recipes' Chebyshev fit, relative
/// error below 1.2·10⁻⁷).
pub fn two_sided_p(z: f64) -> f64 {
    let x = z.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.5 * x);
    let poly = -x * x - 1.265_512_23
        + t * (1.000_023_68
            + t * (0.374_091_96
                + t * (0.096_784_18
                    + t * (-0.186_288_06
                        + t * (0.278_868_07
                            + t * (-1.135_203_98
                                + t * (1.488_515_87 + t * (-0.822_152_23 + t * 0.170_872_77))))))));
    (t * poly.exp()).min(1.0)
}

/// The drift test of a steady part `x` sampled every `dt` (see the module doc), with
/// verdict threshold `drift_z` on |z|. `first_sample` is recorded as given (where `x`
/// starts in its run). `None` if `x` has fewer than [`MIN_SAMPLES`] samples.
pub fn drift_test(x: &[f64], dt: f64, drift_z: f64, first_sample: usize) -> Option<Stationarity> {
    let n = x.len();
    if n < MIN_SAMPLES {
        return None;
    }
    let third = n / 3;
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let first = &x[..third];
    let last = &x[n - third..];
    let (mean_first, mean_last) = (mean(first), mean(last));
    let split = long_run_variance(x, 1, true)?;
    let whole = long_run_variance(x, 1, false)?;
    let difference = mean_last - mean_first;
    let difference_err = (split.long_run_variance * 2.0 / third as f64).sqrt();
    let z = if difference_err > 0.0 {
        difference / difference_err
    } else if difference == 0.0 {
        0.0
    } else {
        difference.signum() * f64::INFINITY
    };
    Some(Stationarity {
        mean_first,
        mean_last,
        difference,
        difference_err,
        z,
        p_value: two_sided_p(z),
        z_threshold: drift_z,
        steady: z.abs() <= drift_z,
        tau_int: whole.tau * dt,
        window: whole.window as f64 * dt,
        window_found: whole.window_found && split.window_found,
        q_sat_err_iat: (whole.long_run_variance / n as f64).sqrt(),
        first_steady_sample: first_sample,
        method: method_text(drift_z),
    })
}

/// The test in words, with its threshold.
pub fn method_text(drift_z: f64) -> String {
    format!(
        "split-window drift test: z = (mean of last third - mean of first third of the steady \
         part after the MSER cut) / its error from the long-run variance about the part's \
         least-squares line (integrated autocorrelation time, Sokal window c = {WINDOW_C}, corrected for \
         the subtracted means); drifting if |z| > {drift_z}. q_sat_err_iat: the error of the \
         steady mean from tau_int about its own mean"
    )
}

/// The test on the part of `series` (sampled every `dt` from t = 0) after the MSER cut of
/// `cfg` (the cut [`steady::analyze`] makes), with threshold `cfg.drift_z`.
pub fn analyze(series: &[f64], dt: f64, cfg: &SteadyConfig) -> Option<Stationarity> {
    let first = steady::mser_truncation(series, cfg.mser_batch as usize)?;
    drift_test(&series[first..], dt, cfg.drift_z, first)
}

#[cfg(test)]
mod tests_support {
    use super::*;
    pub use rand::{Rng, SeedableRng};
    pub use rand_chacha::ChaCha8Rng;

    /// Unit Gaussian noise (Box–Muller).
    pub fn gauss(n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
        (0..n)
            .map(|_| {
                let u: f64 = 1.0 - rng.random::<f64>();
                let v: f64 = rng.random::<f64>();
                (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
            })
            .collect()
    }

    /// Stationary AR(1) x_i = φ x_{i−1} + e_i of unit innovations, started in its
    /// stationary distribution.
    pub fn ar1(n: usize, phi: f64, rng: &mut ChaCha8Rng) -> Vec<f64> {
        let e = gauss(n, rng);
        let mut x = Vec::with_capacity(n);
        let mut v = e[0] / (1.0 - phi * phi).sqrt();
        x.push(v);
        for ei in &e[1..] {
            v = phi * v + ei;
            x.push(v);
        }
        x
    }

    /// The share of `draws` AR(1) series of `n` samples that the test calls drifting at
    /// threshold `z`, after adding a linear drift of total size `drift` (in units of the
    /// series' sd).
    pub fn alarm_rate(n: usize, phi: f64, drift: f64, z: f64, draws: usize, seed: u64) -> f64 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let sd = 1.0 / (1.0 - phi * phi).sqrt();
        let alarms = (0..draws)
            .filter(|_| {
                let x: Vec<f64> = ar1(n, phi, &mut rng)
                    .iter()
                    .enumerate()
                    .map(|(i, v)| v + drift * sd * i as f64 / n as f64)
                    .collect();
                !drift_test(&x, 0.1, z, 0).unwrap().steady
            })
            .count();
        alarms as f64 / draws as f64
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::*;
    use super::*;

    #[test]
    fn the_normal_tail_is_right() {
        assert!((two_sided_p(0.0) - 1.0).abs() < 1e-6);
        assert!((two_sided_p(1.959_964) - 0.05).abs() < 1e-6);
        assert!((two_sided_p(-3.0) - 0.002_699_8).abs() < 1e-6);
        assert!((two_sided_p(2.575_829) - 0.01).abs() < 1e-6);
    }

    #[test]
    fn tau_of_ar1_matches_the_exact_value() {
        // τ_int = (1 + φ)/(1 − φ): 19 at φ = 0.9, 3 at φ = 0.5. 200 000 samples: the relative
        // sd of the estimate is √(2(2M + 1)/n) ≈ 3 % at M ≈ 5τ = 95.
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for phi in [0.5, 0.9] {
            let exact = (1.0 + phi) / (1.0 - phi);
            let iat = long_run_variance(&ar1(200_000, phi, &mut rng), 1, false).unwrap();
            assert!(iat.window_found);
            assert!(
                (iat.tau / exact - 1.0).abs() < 0.1,
                "φ = {phi}: τ = {} against {exact}",
                iat.tau
            );
            // Γ(0) = 1/(1 − φ²), so S = τ / (1 − φ²).
            let s_exact = exact / (1.0 - phi * phi);
            assert!((iat.long_run_variance / s_exact - 1.0).abs() < 0.12);
        }
    }

    #[test]
    fn the_mean_correction_keeps_the_long_run_variance_unbiased() {
        // 300 draws of 3000 samples at φ = 0.9 (τ = 19: 150 τ, a 300 t0 run at τ_int = 2 t0):
        // the mean of S / S_exact within 12 % of 1, where the uncorrected sum is low by
        // (2M + 1)/n ≈ 5 %, and by 3 × that about the thirds' means. (Shorter series read
        // high: +10–30 % at 600–1000 samples, from the window's selection; BENCHMARKS.md.)
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        let phi: f64 = 0.9;
        let s_exact = (1.0 + phi) / (1.0 - phi) / (1.0 - phi * phi);
        for (k, detrend) in [(1, false), (1, true), (3, false)] {
            let draws = 300;
            let mean: f64 = (0..draws)
                .map(|_| {
                    long_run_variance(&ar1(3000, phi, &mut rng), k, detrend)
                        .unwrap()
                        .long_run_variance
                })
                .sum::<f64>()
                / draws as f64;
            assert!(
                (mean / s_exact - 1.0).abs() < 0.12,
                "k = {k}, detrend {detrend}: mean S / exact = {}",
                mean / s_exact
            );
        }
    }

    #[test]
    fn white_noise_has_tau_one() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        let iat = long_run_variance(&gauss(50_000, &mut rng), 1, false).unwrap();
        assert!((iat.tau - 1.0).abs() < 0.1, "τ = {}", iat.tau);
        assert!(iat.window_found && iat.window <= 10);
    }

    #[test]
    fn stationary_ar1_passes_at_about_the_stated_rate() {
        // 2000 draws of 1000 samples at φ = 0.9 (τ = 19: 100 t0 at 0.1 t0 per sample with
        // τ_int ≈ 2 t0, as at log u* = 10). The nominal two-sided rates are 0.27 % at
        // |z| > 3 and 5 % at 1.96; the estimated error's own scatter (≈ 50 τ per run)
        // fattens the tails, and the rates measured are 1.0–1.5 % and 6–8 % (binomial sd
        // 0.27 % and 0.6 %; measured here, other draws: 1.0 % and 6.3 %). Stated tolerance:
        // at most 2.5 % at 3, 4–11 % at 1.96.
        let at3 = alarm_rate(1000, 0.9, 0.0, 3.0, 2000, 21);
        assert!(at3 <= 0.025, "false alarms at |z| > 3: {at3}");
        let at196 = alarm_rate(1000, 0.9, 0.0, 1.959_964, 2000, 22);
        assert!(
            (0.05..=0.11).contains(&at196),
            "false alarms at 1.96: {at196}"
        );
    }

    #[test]
    fn white_noise_passes_at_about_the_nominal_rate() {
        // Measured 6.4 % at 1.96 (nominal 5 %, binomial sd 0.5 %).
        let r = alarm_rate(1000, 0.0, 0.0, 1.959_964, 2000, 23);
        assert!((0.04..=0.08).contains(&r), "false alarms at 1.96: {r}");
    }

    #[test]
    fn a_linear_drift_of_known_size_fails() {
        // A linear drift of 3 sd of the series over 1000 samples at φ = 0.9: the thirds'
        // means differ by 2 sd = 4.6 against σ_D ≈ √(2 S / 333) = 0.78, z ≈ 6 on average
        // (a 1 sd drift: z ≈ 2). Measured at |z| > 3 over other draws: 96 %, and 20 % at 1 sd.
        let at3sd = alarm_rate(1000, 0.9, 3.0, 3.0, 300, 24);
        assert!(at3sd >= 0.9, "power at a 3 sd drift: {at3sd}");
        assert!(alarm_rate(1000, 0.9, 6.0, 3.0, 300, 28) >= 0.99);
        // The sign: a fall gives z < 0.
        let mut rng = ChaCha8Rng::seed_from_u64(25);
        let x: Vec<f64> = ar1(1000, 0.5, &mut rng)
            .iter()
            .enumerate()
            .map(|(i, v)| v + 10.0 - 0.01 * i as f64)
            .collect();
        let st = drift_test(&x, 0.1, 3.0, 0).unwrap();
        assert!(!st.steady && st.z < -3.0, "{st:?}");
        // D is close to the drift between the thirds' centres: −0.01 · 667 = −6.67.
        assert!((st.difference + 6.67).abs() < 0.5, "{st:?}");
    }

    #[test]
    fn the_iat_error_of_the_mean_covers_ar1_draws() {
        // The sd over draws of the mean of 1000 samples at φ = 0.9 is √(S/n) = 0.138; the
        // mean reported error within 15 % of it, and the batch-means error (20 batches of
        // 50 samples ≈ 2.6 τ) lower.
        let mut rng = ChaCha8Rng::seed_from_u64(26);
        let phi: f64 = 0.9;
        let s_exact = (1.0 + phi) / (1.0 - phi) / (1.0 - phi * phi);
        let truth = (s_exact / 1000.0).sqrt();
        let draws = 400;
        let (mut iat, mut bm) = (0.0, 0.0);
        for _ in 0..draws {
            let x = ar1(1000, phi, &mut rng);
            iat += drift_test(&x, 0.1, 3.0, 0).unwrap().q_sat_err_iat;
            bm += steady::batch_means(&x, 20).unwrap().1;
        }
        let (iat, bm) = (iat / draws as f64, bm / draws as f64);
        assert!((iat / truth - 1.0).abs() < 0.15, "iat {iat} vs {truth}");
        assert!(bm < iat, "batch means {bm} vs iat {iat}");
    }

    #[test]
    fn analyze_cuts_the_transient_first() {
        let mut rng = ChaCha8Rng::seed_from_u64(27);
        let x: Vec<f64> = gauss(1200, &mut rng)
            .iter()
            .enumerate()
            .map(|(i, e)| if i < 200 { 0.0 } else { 5.0 + 0.1 * e })
            .collect();
        let st = analyze(&x, 0.1, &SteadyConfig::default()).unwrap();
        assert_eq!(st.first_steady_sample, 200);
        assert!(st.steady, "{st:?}");
        assert!(
            st.tau_int < 0.2,
            "white noise: τ ≈ 1 sample = 0.1 t0, {st:?}"
        );
    }

    #[test]
    fn constant_and_short_series() {
        let st = drift_test(&[2.0; 100], 0.1, 3.0, 0).unwrap();
        assert!(st.steady && st.z == 0.0 && st.q_sat_err_iat == 0.0);
        assert!(drift_test(&[1.0; 29], 0.1, 3.0, 0).is_none());
    }
}
