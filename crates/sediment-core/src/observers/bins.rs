//! Binning shared by the histogram and profile observers: the box geometry a sample needs
//! and the bins over a range. Owns nothing else.

use serde::{Deserialize, Serialize};

/// The box a sample reads its grains in.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub(crate) struct BoxGeometry {
    /// Box width L (l0).
    pub width: f64,
    /// Box height h (l0).
    pub height: f64,
    /// Gravity g (l0/t0²).
    pub gravity: f64,
}

/// The bin of `v` among `n` equal bins over [lo, hi) (`None`: outside).
pub(crate) fn bin_of(v: f64, lo: f64, hi: f64, n: usize) -> Option<usize> {
    if !(v >= lo && v < hi) {
        return None;
    }
    Some((((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1))
}

/// The `n + 1` edges of `n` equal bins over [lo, hi].
pub(crate) fn edges(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| lo + (hi - lo) * k as f64 / n as f64)
        .collect()
}
