//! The grain–grain collision rule of MODEL.md and the TC model's choice of restitution.
//!
//! Owns the velocity update of an instantaneous binary collision between equal masses. It
//! does not move grains or find contacts.

/// Restitution coefficients in force for one collision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restitution {
    /// Normal restitution r in [0, 1].
    pub normal: f64,
    /// Tangential restitution β in [−1, 1] (−1: smooth).
    pub tangential: f64,
}

impl Restitution {
    /// What the TC model uses: a fully elastic, smooth collision (energy conserved).
    pub const ELASTIC: Restitution = Restitution {
        normal: 1.0,
        tangential: -1.0,
    };
}

/// Applies MODEL.md's rule to velocities `v1`, `v2` for centres separated by (dx, dy) =
/// x2 − x1 (any length > 0):
///
/// v1' = v1 − (1+r)/2 (K·g12) K − (1+β)/2 (t·g12) t,  v2' = v2 + (same),
///
/// with K = (dx, dy)/|·|, t ⟂ K and g12 = v1 − v2. Returns the normal closing speed K·g12
/// before the collision (positive when approaching).
#[inline]
pub fn collide(v1: &mut [f64; 2], v2: &mut [f64; 2], dx: f64, dy: f64, e: Restitution) -> f64 {
    let inv = 1.0 / (dx * dx + dy * dy).sqrt();
    let (kx, ky) = (dx * inv, dy * inv);
    let (gx, gy) = (v1[0] - v2[0], v1[1] - v2[1]);
    let kn = kx * gx + ky * gy;
    let an = 0.5 * (1.0 + e.normal) * kn;
    let mut jx = an * kx;
    let mut jy = an * ky;
    let ft = 0.5 * (1.0 + e.tangential);
    if ft != 0.0 {
        // t = (−ky, kx)
        let gt = -ky * gx + kx * gy;
        jx -= ft * gt * ky;
        jy += ft * gt * kx;
    }
    v1[0] -= jx;
    v1[1] -= jy;
    v2[0] += jx;
    v2[1] += jy;
    kn
}

#[cfg(test)]
mod tests {
    use super::*;

    fn energy(a: &[f64; 2], b: &[f64; 2]) -> f64 {
        0.5 * (a[0] * a[0] + a[1] * a[1] + b[0] * b[0] + b[1] * b[1])
    }

    /// The formula written out literally, for comparison.
    fn model_md(
        v1: [f64; 2],
        v2: [f64; 2],
        k: [f64; 2],
        r: f64,
        beta: f64,
    ) -> ([f64; 2], [f64; 2]) {
        let t = [-k[1], k[0]];
        let g = [v1[0] - v2[0], v1[1] - v2[1]];
        let kg = k[0] * g[0] + k[1] * g[1];
        let tg = t[0] * g[0] + t[1] * g[1];
        let d = |c: usize| (1.0 + r) / 2.0 * kg * k[c] + (1.0 + beta) / 2.0 * tg * t[c];
        ([v1[0] - d(0), v1[1] - d(1)], [v2[0] + d(0), v2[1] + d(1)])
    }

    #[test]
    fn rule_matches_model_md_formula() {
        let cases = [
            ([1.0, 0.3], [-0.5, 0.2], [0.6, 0.8], 0.4, -1.0),
            ([2.0, -1.0], [0.1, 0.7], [1.0, 0.0], 1.0, -1.0),
            ([0.3, 0.9], [-1.2, -0.4], [-0.28, 0.96], 0.0, 0.5),
            ([0.3, 0.9], [-1.2, -0.4], [0.8, -0.6], 0.7, 1.0),
        ];
        for (v1, v2, k, r, beta) in cases {
            let (e1, e2) = model_md(v1, v2, k, r, beta);
            let (mut a, mut b) = (v1, v2);
            collide(
                &mut a,
                &mut b,
                2.5 * k[0],
                2.5 * k[1],
                Restitution {
                    normal: r,
                    tangential: beta,
                },
            );
            for c in 0..2 {
                assert!((a[c] - e1[c]).abs() < 1e-14 && (b[c] - e2[c]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn momentum_is_conserved_to_round_off() {
        let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
        let p0 = [a[0] + b[0], a[1] + b[1]];
        collide(
            &mut a,
            &mut b,
            0.3,
            0.4,
            Restitution {
                normal: 0.4,
                tangential: 0.2,
            },
        );
        assert!((a[0] + b[0] - p0[0]).abs() < 1e-15);
        assert!((a[1] + b[1] - p0[1]).abs() < 1e-15);
    }

    #[test]
    fn elastic_smooth_collision_conserves_energy_to_round_off() {
        let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
        let e0 = energy(&a, &b);
        collide(&mut a, &mut b, 0.3, 0.4, Restitution::ELASTIC);
        assert!((energy(&a, &b) - e0).abs() < 1e-15 * e0.max(1.0) * 4.0);
    }

    #[test]
    fn inelastic_collision_loses_the_predicted_energy() {
        // ΔE = −(1 − r²)/4 (K·g12)² for two unit masses and smooth disks.
        for r in [0.0, 0.4, 0.9] {
            let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
            let e0 = energy(&a, &b);
            let kn = collide(
                &mut a,
                &mut b,
                0.6,
                0.8,
                Restitution {
                    normal: r,
                    tangential: -1.0,
                },
            );
            let expected = -(1.0 - r * r) / 4.0 * kn * kn;
            assert!((energy(&a, &b) - e0 - expected).abs() < 1e-14, "r = {r}");
        }
    }

    #[test]
    fn normal_relative_velocity_is_reversed_and_scaled_by_r() {
        let (mut a, mut b) = ([1.0, 0.0], [-1.0, 0.5]);
        let kn = collide(
            &mut a,
            &mut b,
            1.0,
            0.0,
            Restitution {
                normal: 0.4,
                tangential: -1.0,
            },
        );
        let after = a[0] - b[0];
        assert!((after + 0.4 * kn).abs() < 1e-15);
        assert!((a[1] - 0.0).abs() < 1e-15 && (b[1] - 0.5).abs() < 1e-15);
    }
}
