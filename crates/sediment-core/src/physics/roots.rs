//! Real roots of low-degree polynomials inside an interval.
//!
//! Owns two methods. Bracketing, the robust one: the roots of p′ split [lo, hi] into
//! pieces on which p is monotone, so each piece holds at most one root and a sign change
//! brackets it; a safeguarded Newton iteration then narrows the bracket to round-off. p′
//! is treated the same way, down to a linear polynomial. Closed forms for cubics and
//! quartics lose digits near double roots, which is exactly where grazing contacts live;
//! bracketing does not. Conservative advancement, the fast one for the first fall to zero:
//! a quadratic lower bound of p steps onto its first root from the positive side, falling
//! back to bracketing where it does not converge. It knows nothing about grains.

/// Largest degree handled (the parabola-against-disk contact is a quartic).
pub const MAX_DEGREE: usize = 4;

/// Steps of conservative advancement before [`Poly::first_fall_to_zero`] falls back to
/// bracketing: quadratic convergence needs 3–6 from a simple root.
const ADVANCE_STEPS: usize = 24;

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
        self.advance_to_first_fall(lo, hi)
            .unwrap_or_else(|| self.bracket_first_fall(lo, hi))
    }

    /// [`Self::first_fall_to_zero`] by conservative advancement. From a point `a`, the
    /// quadratic p(a) + p′(a) s + ½ m s², with m the least value of p″ on [a, hi], lies
    /// below p on [a, hi] (Taylor), so where p(a) > 0 its first positive root is a step
    /// that cannot pass p's first root, and the steps converge on it quadratically from the
    /// positive side; if the bound has no root before `hi`, neither has p. Where p(a) ≤ 0
    /// and p rises (a grain just bounced off, overlapped by round-off), a concave bound's
    /// second root cannot pass p's return to zero either (p′ > 0 up to the bound's first
    /// root, so p cannot turn before it). Several times cheaper than bracketing every
    /// monotone piece, which is what a grain resting on a sleeper pays at every bounce
    /// (docs/notes/sleeping.md, "A cheaper sleeper contact"). `None` where it does not apply (p ≤ 0 and not
    /// rising under a concave bound) or did not converge in [`ADVANCE_STEPS`] (a graze,
    /// where p′ vanishes at the root): the caller brackets instead.
    fn advance_to_first_fall(&self, lo: f64, hi: f64) -> Option<Option<f64>> {
        let d1 = self.derivative();
        let d2 = d1.derivative();
        let (mut a, mut fa) = (lo, self.eval(lo));
        for _ in 0..ADVANCE_STEPS {
            let m = d2.least_on(a, hi);
            if !m.is_finite() {
                // An unbounded horizon gives no bound to step with.
                return None;
            }
            let slope = d1.eval(a);
            let disc = slope * slope - 2.0 * m * fa;
            if fa <= 0.0 && !(slope > 0.0 && m < 0.0 && disc >= 0.0) {
                return None;
            }
            if disc < 0.0 {
                return Some(None);
            }
            // The bound's root ahead (its second where p(a) ≤ 0), in the form without
            // cancellation.
            let step = if slope <= 0.0 {
                2.0 * fa / (disc.sqrt() - slope)
            } else if m < 0.0 {
                (slope + disc.sqrt()) / -m
            } else {
                return Some(None);
            };
            if step.is_nan() {
                return None;
            }
            let next = a + step;
            if next > hi {
                return Some(None);
            }
            let f_next = self.eval(next);
            if f_next <= 0.0 {
                // At the root to round-off (the bound is exact there, up to round-off in
                // m and in p): the answer is the last point before it where p > 0.
                return self
                    .last_positive_before(&d1, a, next, fa, f_next)
                    .map(Some);
            }
            if next - a <= 2.0 * f64::EPSILON * next {
                return Some(Some(next));
            }
            (a, fa) = (next, f_next);
        }
        None
    }

    /// The root of p in (a, b], p(b) = `fb` ≤ 0, where b is at the root up to round-off
    /// and p(a) = `fa`: a Newton step back from b (`d1` = p′), then a few ulps down, and a
    /// bracket (if p(a) > 0) only if neither lands where p > 0. The end on the positive
    /// side, as [`Self::bracketed_root`]; `None` if p(a) ≤ 0 and no point was found.
    fn last_positive_before(&self, d1: &Poly, a: f64, b: f64, fa: f64, fb: f64) -> Option<f64> {
        let mut t = b;
        if fb < 0.0 {
            let back = b - fb / d1.eval(b);
            if back > a && back < b {
                t = back;
            }
        }
        for _ in 0..4 {
            if t <= a {
                break;
            }
            if self.eval(t) > 0.0 {
                return Some(t);
            }
            t = next_down(t);
        }
        (fa > 0.0).then(|| self.bracketed_root(a, t.max(a), fa))
    }

    /// The least value of p (degree ≤ 2) on [a, b]; −∞ if an end is not finite (Horner's
    /// rule at ∞ gives NaN where a higher coefficient is zero, and no bound is needed there).
    fn least_on(&self, a: f64, b: f64) -> f64 {
        debug_assert!(self.degree() <= 2);
        if !(a.is_finite() && b.is_finite()) {
            return f64::NEG_INFINITY;
        }
        let mut least = self.eval(a).min(self.eval(b));
        let (c1, c2) = (self.c[1], self.c[2]);
        if c2 > 0.0 {
            let vertex = -c1 / (2.0 * c2);
            if vertex > a && vertex < b {
                least = least.min(self.eval(vertex));
            }
        }
        least
    }

    /// [`Self::first_fall_to_zero`] by bracketing each monotone piece in turn.
    fn bracket_first_fall(&self, lo: f64, hi: f64) -> Option<f64> {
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

/// The largest f64 below finite `t` (`f64::next_down`, stable only since Rust 1.86, above
/// this crate's MSRV).
fn next_down(t: f64) -> f64 {
    let bits = t.to_bits();
    if t > 0.0 {
        f64::from_bits(bits - 1)
    } else if t == 0.0 {
        -f64::from_bits(1)
    } else {
        f64::from_bits(bits + 1)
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

    /// |r(t)|² − σ² for a parabola r(t) = r + v t − ½ g t² ŷ against a fixed disk.
    fn gap_quartic(r: (f64, f64), v: (f64, f64), g: f64, sigma: f64) -> Poly {
        let b = r.0 * v.0 + r.1 * v.1;
        Poly {
            c: [
                r.0 * r.0 + r.1 * r.1 - sigma * sigma,
                2.0 * b,
                v.0 * v.0 + v.1 * v.1 - g * r.1,
                -g * v.1,
                0.25 * g * g,
            ],
        }
    }

    #[test]
    fn advancement_finds_the_first_root_that_bracketing_finds() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(13);
        let (mut converged, mut roots, mut tried) = ([0; 2], 0, [0; 2]);
        for k in 0..20_000 {
            let p = if k % 2 == 0 {
                let mut c = [0.0f64; MAX_DEGREE + 1];
                for ck in &mut c {
                    *ck = rng.random_range(-1.0..1.0);
                }
                c[0] = c[0].abs();
                Poly { c }
            } else {
                // Grains near a sleeper: the gap functions the engine solves.
                let r = (rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2));
                let v = (rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5));
                gap_quartic(r, v, 12.0, 0.55)
            };
            let p = if k % 10 == 1 {
                // Just bounced off the top of the sleeper, overlapped by round-off.
                let angle: f64 = rng.random_range(0.3..2.8);
                let (nx, ny) = (angle.cos(), angle.sin());
                let (r, speed) = (0.55 * (1.0 - 1e-15), rng.random_range(1e-5..0.3));
                gap_quartic((r * nx, r * ny), (speed * nx, speed * ny), 12.0, 0.55)
            } else {
                p
            };
            let hi = rng.random_range(0.001..2.0);
            // Starts with p > 0, and bounces (p ≤ 0, rising).
            let kind = usize::from(p.eval(0.0) <= 0.0);
            let applies = kind == 0 || k % 10 == 1;
            tried[kind] += usize::from(applies);
            let bracketed = p.bracket_first_fall(0.0, hi);
            let Some(advanced) = p.advance_to_first_fall(0.0, hi) else {
                continue;
            };
            converged[kind] += usize::from(applies);
            match (advanced, bracketed) {
                (Some(a), Some(b)) => {
                    roots += 1;
                    assert!(p.eval(a) >= 0.0, "{p:?}: p({a}) < 0");
                    assert!((a - b).abs() <= 1e-9 * b.max(1e-3), "{p:?}: {a} vs {b}");
                }
                (None, None) => {}
                // Only a graze (a double root within round-off) may be seen by one only.
                (Some(t), None) | (None, Some(t)) => {
                    let scale: f64 = p.c.iter().map(|c| c.abs()).sum();
                    assert!(p.eval(t).abs() <= 1e-12 * scale, "{p:?}: {t}");
                }
            }
        }
        assert!(roots > 2000, "only {roots} roots compared");
        // Every start with p > 0 converges but for grazes, and so does every bounce.
        for kind in 0..2 {
            let (c, t) = (converged[kind], tried[kind]);
            assert!(t > 500 && c * 100 >= t * 99, "{kind}: {c} of {t} converged");
        }
    }

    #[test]
    fn an_unbounded_horizon_is_left_to_bracketing() {
        // The engine's horizons are finite; an infinite one gives advancement no bound
        // (p″ = 1 − t is unbounded below here, and Horner's rule at ∞ reads NaN, which a
        // bound once took for 1 and so missed the root at 3.492).
        let cubic = Poly {
            c: [1.0, 0.0, 0.5, -1.0 / 6.0, 0.0],
        };
        assert_eq!(cubic.advance_to_first_fall(0.0, f64::INFINITY), None);
        let t = cubic.first_fall_to_zero(0.0, 1e3).unwrap();
        assert!((t - 3.492_033_301_171_8).abs() < 1e-12, "{t}");
    }

    #[test]
    fn next_down_is_the_float_below() {
        for t in [1.0, 3.7e-300, -2.5, f64::MIN_POSITIVE] {
            let d = next_down(t);
            // Below t, and adjacent: same sign, so one step of the bit pattern.
            assert!(d < t && d.to_bits().abs_diff(t.to_bits()) == 1, "{t}: {d}");
        }
        assert_eq!(next_down(0.0), -f64::from_bits(1));
    }

    #[test]
    fn a_graze_is_found_or_missed_as_bracketing_finds_or_misses_it() {
        // (t − 1)² (t − 3)(t − 4) ± δ on [0, 2.5]: a near-touch at t = 1, clear of zero
        // (δ > 0) or dipping through it for ±√(−δ/6) (δ < 0), where p′ nearly vanishes at
        // the root and advancement slows down.
        for delta in [1e-12, -1e-12, -1e-6] {
            let mut p = from_roots(&[1.0, 1.0, 3.0, 4.0]);
            p.c[0] += delta;
            let (got, bracketed) = (
                p.first_fall_to_zero(0.0, 2.5),
                p.bracket_first_fall(0.0, 2.5),
            );
            match got {
                None => assert!(delta > 0.0 && bracketed.is_none()),
                Some(t) => {
                    // Within the root's conditioning (|p′| ≈ 5·10⁻³ there for δ = −10⁻⁶).
                    let b = bracketed.unwrap();
                    assert!((t - b).abs() < 1e-11 && p.eval(t) >= 0.0, "{t} vs {b}");
                    let dip = (-delta / 6.0).sqrt();
                    assert!((t - (1.0 - dip)).abs() < 1e-3 * dip, "δ = {delta}: {t}");
                }
            }
        }
    }

    #[test]
    fn a_grain_leaving_a_sleeper_slowly_returns_at_twice_its_rise_time() {
        // On top of the sleeper (gap 0), leaving at v = g t_c: back at 2 v / g to round-off.
        // Touching by round-off on either side: the return is found by advancement.
        for (v, gap) in [1.2e-4, 1e-2, 0.3]
            .into_iter()
            .flat_map(|v| [(v, 1e-20), (v, -1e-20)])
        {
            let p = gap_quartic((0.0, 0.55), (0.0, v), 12.0, 0.55);
            let p = Poly {
                c: [gap, p.c[1], p.c[2], p.c[3], p.c[4]],
            };
            let t = p.advance_to_first_fall(0.0, 1.0).unwrap().unwrap();
            assert!((t - 2.0 * v / 12.0).abs() <= 1e-9 * t, "{v}: {t}");
            assert_eq!(p.first_fall_to_zero(0.0, 1.0), Some(t));
        }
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
