//! Real roots of low-degree polynomials inside an interval, by recursive bracketing.
//!
//! Owns one robust method: the roots of p′ split [lo, hi] into pieces on which p is
//! monotone, so each piece holds at most one root and a sign change brackets it; a
//! safeguarded Newton iteration then narrows the bracket to round-off. p′ is treated the
//! same way, down to a linear polynomial. Closed forms for cubics and quartics lose digits
//! near double roots, which is exactly where grazing contacts live; bracketing does not.
//! It knows nothing about grains.

/// Largest degree handled (the parabola-against-disk contact is a quartic).
pub const MAX_DEGREE: usize = 4;

/// A polynomial Σ c\[k\] t^k of degree ≤ [`MAX_DEGREE`] (higher coefficients zero).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Poly {
    /// Coefficients, constant term first.
    pub c: [f64; MAX_DEGREE + 1],
}

impl Poly {
    /// p(t), by Horner's rule.
    #[inline]
    pub fn eval(&self, t: f64) -> f64 {
        self.c.iter().rev().fold(0.0, |acc, &ck| acc * t + ck)
    }

    /// p′.
    pub fn derivative(&self) -> Poly {
        let mut c = [0.0; MAX_DEGREE + 1];
        for k in 1..=MAX_DEGREE {
            c[k - 1] = k as f64 * self.c[k];
        }
        Poly { c }
    }

    /// Degree, ignoring zero leading coefficients (0 for the zero polynomial).
    pub fn degree(&self) -> usize {
        (0..=MAX_DEGREE)
            .rev()
            .find(|&k| self.c[k] != 0.0)
            .unwrap_or(0)
    }

    /// The points of (lo, hi) where p changes sign, increasing, written to `out`; returns
    /// how many (at most the degree). A double root without a sign change is not reported.
    pub fn sign_changes(&self, lo: f64, hi: f64, out: &mut [f64; MAX_DEGREE]) -> usize {
        let mut breaks = [0.0; MAX_DEGREE + 1];
        let n_breaks = self.monotone_pieces(lo, hi, &mut breaks);
        let mut n = 0;
        let mut a = lo;
        for &b in breaks[..n_breaks].iter().chain(std::iter::once(&hi)) {
            let (fa, fb) = (self.eval(a), self.eval(b));
            if (fa > 0.0 && fb <= 0.0) || (fa < 0.0 && fb >= 0.0) {
                out[n] = self.bracketed_root(a, b, fa);
                n += 1;
            }
            a = b;
        }
        n
    }

    /// The first t in [lo, hi] where p, decreasing, reaches zero or below: the root of the
    /// first monotone piece that falls to ≤ 0 from above (its end on the positive side),
    /// or the start of that piece if p is already ≤ 0 there. None if p never falls to ≤ 0.
    /// Read p as a gap function: this is the first moment two surfaces close.
    pub fn first_fall_to_zero(&self, lo: f64, hi: f64) -> Option<f64> {
        let mut breaks = [0.0; MAX_DEGREE + 1];
        let n = self.monotone_pieces(lo, hi, &mut breaks);
        let (mut a, mut fa) = (lo, self.eval(lo));
        for &b in breaks[..n].iter().chain(std::iter::once(&hi)) {
            let fb = self.eval(b);
            if fb <= 0.0 && fb < fa {
                return Some(if fa > 0.0 {
                    self.bracketed_root(a, b, fa)
                } else {
                    a
                });
            }
            (a, fa) = (b, fb);
        }
        None
    }

    /// Interior points of (lo, hi) that split it into pieces where p is monotone: the sign
    /// changes of p′. Returns how many were written to `out`.
    pub fn monotone_pieces(&self, lo: f64, hi: f64, out: &mut [f64; MAX_DEGREE + 1]) -> usize {
        if self.degree() <= 1 {
            return 0;
        }
        let mut tmp = [0.0; MAX_DEGREE];
        let n = self.derivative().sign_changes(lo, hi, &mut tmp);
        out[..n].copy_from_slice(&tmp[..n]);
        n
    }

    /// The root in [a, b] of p, monotone there with p(a) = `fa` and p(b) of the other sign
    /// (or zero). Returns the end of the final bracket on the side of p(a)'s sign, so that a
    /// decreasing gap function is still positive there.
    fn bracketed_root(&self, lo: f64, hi: f64, f_lo: f64) -> f64 {
        let dp = self.derivative();
        let same = |f: f64| if f_lo > 0.0 { f > 0.0 } else { f < 0.0 };
        let (mut a, mut b) = (lo, hi);
        let mut t = 0.5 * (a + b);
        for _ in 0..100 {
            let ft = self.eval(t);
            if same(ft) {
                a = t;
            } else {
                b = t;
            }
            let tol = 2.0 * f64::EPSILON * a.abs().max(b.abs());
            if b - a <= tol {
                break;
            }
            let step = ft / dp.eval(t);
            let next = t - step;
            if !(next > a && next < b) {
                t = 0.5 * (a + b);
                continue;
            }
            let tol = 2.0 * f64::EPSILON * next.abs().max(f64::MIN_POSITIVE);
            if step.abs() <= tol {
                // Newton has converged from one side; probe either side of its answer
                // to close the bracket instead of creeping towards it.
                let (p, q) = ((next - tol).max(a), (next + tol).min(b));
                if same(self.eval(p)) {
                    a = p;
                }
                if !same(self.eval(q)) {
                    b = q;
                }
                if b - a <= 3.0 * tol {
                    break;
                }
                t = 0.5 * (a + b);
                continue;
            }
            t = next;
        }
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn from_roots(roots: &[f64]) -> Poly {
        let mut c = [0.0; MAX_DEGREE + 1];
        c[0] = 1.0;
        for &r in roots {
            let mut next = [0.0; MAX_DEGREE + 1];
            for k in 0..MAX_DEGREE {
                next[k + 1] += c[k];
                next[k] -= r * c[k];
            }
            c = next;
        }
        Poly { c }
    }

    #[test]
    fn finds_every_simple_root_of_a_quartic_in_order() {
        let p = from_roots(&[-1.0, 0.25, 0.5, 3.0]);
        let mut out = [0.0; MAX_DEGREE];
        let n = p.sign_changes(0.0, 10.0, &mut out);
        assert_eq!(n, 3);
        for (got, want) in out[..n].iter().zip([0.25, 0.5, 3.0]) {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn close_roots_are_separated() {
        let p = from_roots(&[1.0, 1.0 + 1e-7, 2.0, 5.0]);
        let mut out = [0.0; MAX_DEGREE];
        let n = p.sign_changes(0.0, 4.0, &mut out);
        assert_eq!(n, 3);
        // Conditioning: |p′| ≈ 4e-7 at these roots, so ~1e-9 is what f64 can resolve.
        assert!((out[0] - 1.0).abs() < 1e-8 && (out[1] - 1.0 - 1e-7).abs() < 1e-8);
        assert!(out[0] < out[1]);
    }

    #[test]
    fn a_double_root_is_at_most_a_touch_where_it_is() {
        // Round-off decides whether p dips below zero at a double root: either answer is
        // right (a grazing contact), but nothing may be reported anywhere else.
        let p = from_roots(&[1.0, 1.0, 3.0, 4.0]);
        let mut out = [0.0; MAX_DEGREE];
        let n = p.sign_changes(0.0, 2.5, &mut out);
        assert!(n <= 2);
        assert!(
            out[..n].iter().all(|r| (r - 1.0).abs() < 1e-6),
            "{:?}",
            &out[..n]
        );
    }

    #[test]
    fn returned_end_keeps_the_sign_of_the_left_end() {
        // Decreasing through the root: the answer must be on the positive side.
        for root in [1e-9, 0.3, 0.7, 123.456] {
            let p = Poly {
                c: [root * root, -2.0 * root, 0.0, 0.0, 0.0],
            };
            // p = root² − 2 root t: decreasing, zero at t = root / 2.
            let mut out = [0.0; MAX_DEGREE];
            let n = p.sign_changes(0.0, 1e3, &mut out);
            assert_eq!(n, 1);
            assert!(p.eval(out[0]) >= 0.0);
            let err = (out[0] - 0.5 * root).abs();
            assert!(
                err <= 8.0 * f64::EPSILON * root,
                "root {root}: off by {err:e}"
            );
        }
    }

    #[test]
    fn first_fall_skips_rising_pieces_and_reports_overlap_at_the_turn() {
        // (t − 1)(t − 2)(t − 4)(t − 5): positive, falls through 1, rises through 2, ...
        let p = from_roots(&[1.0, 2.0, 4.0, 5.0]);
        assert!((p.first_fall_to_zero(0.0, 10.0).unwrap() - 1.0).abs() < 1e-14);
        // Starting inside (1, 2), where p < 0 and the first piece is still falling to
        // the minimum: report the start, the surfaces are already closing.
        assert_eq!(p.first_fall_to_zero(1.2, 10.0), Some(1.2));
        // Starting past the minimum, p rises to a maximum before falling through 4.
        assert!((p.first_fall_to_zero(1.8, 10.0).unwrap() - 4.0).abs() < 1e-13);
        assert_eq!(p.first_fall_to_zero(4.2, 10.0), Some(4.2));
        assert_eq!(p.first_fall_to_zero(4.9, 10.0), None);
        assert_eq!(p.first_fall_to_zero(5.5, 10.0), None);
        assert_eq!(p.first_fall_to_zero(0.0, 0.5), None);
    }

    #[test]
    fn random_quartics_agree_with_dense_sampling() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..2000 {
            let mut c = [0.0; MAX_DEGREE + 1];
            for ck in &mut c {
                *ck = rng.random_range(-1.0..1.0);
            }
            let p = Poly { c };
            let mut out = [0.0; MAX_DEGREE];
            let n = p.sign_changes(0.0, 3.0, &mut out);
            let samples = 30_000;
            let mut expected = vec![];
            let mut prev = p.eval(0.0);
            for k in 1..=samples {
                let t = 3.0 * k as f64 / samples as f64;
                let f = p.eval(t);
                if (prev > 0.0 && f <= 0.0) || (prev < 0.0 && f >= 0.0) {
                    expected.push(t);
                }
                prev = f;
            }
            // Sampling can miss a pair of roots closer than its step; it never invents one.
            assert!(n >= expected.len(), "{p:?}: {n} vs {expected:?}");
            for e in &expected {
                assert!(
                    out[..n]
                        .iter()
                        .any(|r| (r - e).abs() <= 3.0 / samples as f64),
                    "{p:?}: sampled root {e} not found in {:?}",
                    &out[..n]
                );
            }
        }
    }
}
