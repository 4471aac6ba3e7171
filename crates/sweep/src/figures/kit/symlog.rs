//! A symmetric-log axis for plotters: logarithmic above a linear threshold `c`, linear
//! through zero below it, so a flux figure shows zero and negative sub-threshold fluxes
//! next to fluxes four decades larger (a log axis has to leave them out).
//!
//! Owns the transform t(v) = sign(v) · log10(1 + |v| / c), its tick positions (0 and the
//! decades ±10^k at or above c) and nothing else; the figures decide c.

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use std::ops::Range;

/// An axis from `lo` to `hi` (lo < hi), linear within ±`c` and logarithmic outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymLog {
    lo: f64,
    hi: f64,
    c: f64,
}

impl SymLog {
    /// The axis over [lo, hi] with linear threshold `c` > 0.
    ///
    /// # Panics
    /// If `c` is not positive and finite or `lo` ≥ `hi` (a caller's bug).
    pub fn new(lo: f64, hi: f64, c: f64) -> SymLog {
        assert!(c.is_finite() && c > 0.0, "SymLog: threshold {c}");
        assert!(lo < hi, "SymLog: empty range {lo}..{hi}");
        SymLog { lo, hi, c }
    }

    /// The linear threshold.
    pub fn threshold(&self) -> f64 {
        self.c
    }

    /// The transformed coordinate of `v`.
    pub fn t(&self, v: f64) -> f64 {
        v.signum() * (1.0 + v.abs() / self.c).log10()
    }

    /// The inverse of [`SymLog::t`].
    pub fn inverse(&self, t: f64) -> f64 {
        t.signum() * self.c * (10f64.powf(t.abs()) - 1.0)
    }

    /// A padded range for `values` with threshold `c`: widened by 5 % of the transformed
    /// span on both sides, so no point sits on the frame.
    pub fn padded(values: impl Iterator<Item = f64>, c: f64) -> SymLog {
        let probe = SymLog::new(0.0, 1.0, c);
        let (lo, hi) = values
            .filter(|v| v.is_finite())
            .fold((0.0_f64, 0.0_f64), |(l, h), v| (l.min(v), h.max(v)));
        let (tl, th) = (probe.t(lo), probe.t(hi.max(c)));
        let pad = 0.05 * (th - tl).max(f64::EPSILON);
        SymLog::new(probe.inverse(tl - pad), probe.inverse(th + pad), c)
    }
}

impl Ranged for SymLog {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let (t0, t1) = (self.t(self.lo), self.t(self.hi));
        let f = (self.t(*value) - t0) / (t1 - t0);
        (limit.0 as f64 + f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // 0, then ±10^k from the first decade at or above c outwards.
        let k0 = self.c.log10().ceil() as i32;
        let mut points = vec![0.0];
        for k in k0..k0 + 40 {
            let v = 10f64.powi(k);
            if v > self.hi.max(-self.lo) {
                break;
            }
            points.extend([v, -v]);
        }
        points.retain(|v| (self.lo..=self.hi).contains(v));
        points.sort_by(f64::total_cmp);
        let max = hint.max_num_points().max(2);
        if points.len() > max {
            // Keep zero and every other decade until it fits.
            let step = points.len().div_ceil(max);
            let zero = points.iter().position(|&v| v == 0.0).unwrap_or(0);
            points = points
                .iter()
                .enumerate()
                .filter(|(i, _)| i.abs_diff(zero) % step == 0)
                .map(|(_, &v)| v)
                .collect();
        }
        points
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transform_is_linear_near_zero_logarithmic_far_out_and_invertible() {
        let s = SymLog::new(-1.0, 1e4, 0.1);
        assert_eq!(s.t(0.0), 0.0);
        let slope = |v: f64| s.t(v) / v;
        assert!((slope(1e-3) / slope(2e-3) - 1.0).abs() < 1e-2);
        assert!(((s.t(1e4) - s.t(1e3)) - 1.0).abs() < 1e-4);
        for v in [-3.0, -0.05, 0.0, 0.02, 7.0, 1234.5] {
            assert!((s.inverse(s.t(v)) - v).abs() <= 1e-9 * v.abs().max(1.0));
        }
        assert_eq!(s.t(-5.0), -s.t(5.0));
    }

    #[test]
    fn a_padded_range_holds_zero_negatives_and_the_largest_value() {
        let s = SymLog::padded([-0.01, 0.0, 1e-9, 3000.0].into_iter(), 0.1);
        let r = s.range();
        assert!(r.start < -0.01 && r.end > 3000.0, "{r:?}");
        assert!(s.map(&0.0, (0, 1000)) > s.map(&-0.01, (0, 1000)));
        assert!(s.map(&3000.0, (0, 1000)) < 1000);
    }

    #[test]
    fn key_points_are_zero_and_decades_inside_the_range() {
        let s = SymLog::new(-0.05, 5000.0, 0.1);
        let k = s.key_points(20usize);
        assert_eq!(k, vec![0.0, 0.1, 1.0, 10.0, 100.0, 1000.0]);
        let few = s.key_points(3usize);
        assert!(few.len() <= 4 && few.contains(&0.0), "{few:?}");
    }
}
