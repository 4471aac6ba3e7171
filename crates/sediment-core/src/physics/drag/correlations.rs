//! Drag-coefficient correlations C_D(Re) and the exact slip relaxation each one implies.
//!
//! Owns the published formulas and the closed-form time integral that makes the empirical
//! kick an exact flow. It does not know grains, fluids or kicks ([`super::Drag`] turns a
//! slip into a Reynolds number and back), nor names: a scenario names a correlation with
//! its own `CdModelChoice`, resolved to a [`CdModel`] in `simulation/params.rs`.
//!
//! **The relaxation.** With u_f frozen, the slip w = v − u_f keeps its direction and its
//! magnitude obeys dw/dt = −(3/4)(ρ_f/ρ_p)(C_D(Re)/d) w², Re = w d/ν. In y = ln Re this is
//! dy/dt = −a H(y) with a = (3/4)(ρ_f/ρ_p) ν/d² (1/t0) and H = C_D Re. Each correlation
//! below has a closed-form antiderivative Φ(y) = ∫ dy/H, normalised so that Φ → 0 as
//! Re → ∞ (Φ ≈ −1/(C_D∞ Re) there, ≈ ln(Re)/K in the Stokes regime C_D ≈ K/Re). The kick
//! solves Φ(y₁) = Φ(y₀) − aΔt: exactly for Schiller–Naumann (explicit inverse), by Newton's
//! method to round-off for Dallavalle and Cheng. Φ is increasing and concave in y (H > 0
//! grows with Re for all three), so after the first step every Newton iterate lies below the
//! root and climbs to it monotonically: y₁ ≤ y₀ always, whatever aΔt (no overshoot of u_f,
//! no instability). The normalisation keeps |Φ|·H of order one (times ln Re at most), so the
//! root is found to a few ulp of y, i.e. the slip to a few ulp relative.

/// An established correlation C_D(Re) for the drag coefficient of a grain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CdModel {
    /// Dallavalle (1948, *Micromeritics*, 2nd ed., Pitman): C_D = (0.63 + 4.8/√Re)², a fit of
    /// the sphere drag curve; Stokes limit 23.04/Re, C_D∞ = 0.3969. The form aeolian and
    /// fluvial grain models use (e.g. Jiménez & Madsen 2003 for sand settling).
    Dallavalle,
    /// Cheng (1997, J. Hydraul. Eng. 123(2), 149–152): C_D = [(32/Re)^(2/3) + 1]^(3/2), for
    /// natural sediment grains (rougher and less round than spheres): Stokes limit 32/Re,
    /// C_D∞ = 1. Its terminal velocity is Cheng's settling formula.
    Cheng,
    /// Schiller & Naumann (1933, Z. Ver. Dtsch. Ing. 77, 318–320): C_D = 24/Re (1 + 0.15
    /// Re^0.687) for Re ≤ 1000, 0.44 beyond (the Newton regime), for spheres. Stokes limit
    /// exactly 24/Re; C_D jumps by +0.3 % at Re = 1000.
    SchillerNaumann,
}

/// Dallavalle's constants: C_D = (A + B/√Re)².
const DV_A: f64 = 0.63;
const DV_B: f64 = 4.8;
/// ln(B/A) = ln(4.8/0.63).
const LN_B_OVER_A: f64 = 2.030_651_377_510_404;
/// Cheng's k = 32^(1/3): C_D Re = (k² + Re^(2/3))^(3/2).
const CHENG_K: f64 = 3.174_802_103_936_399;
/// Schiller–Naumann: b, exponent p, switch Reynolds number and Newton-regime C_D.
const SN_B: f64 = 0.15;
const SN_P: f64 = 0.687;
const SN_RE_C: f64 = 1000.0;
const SN_CD_NEWTON: f64 = 0.44;

impl CdModel {
    /// Every correlation, in the order the docs list them.
    pub const ALL: [CdModel; 3] = [
        CdModel::Dallavalle,
        CdModel::Cheng,
        CdModel::SchillerNaumann,
    ];

    /// C_D at Reynolds number `re` > 0.
    pub fn cd(self, re: f64) -> f64 {
        match self {
            CdModel::Dallavalle => {
                let c = DV_A + DV_B / re.sqrt();
                c * c
            }
            CdModel::Cheng => ((32.0 / re).powf(2.0 / 3.0) + 1.0).powf(1.5),
            CdModel::SchillerNaumann => {
                if re <= SN_RE_C {
                    24.0 / re * (1.0 + SN_B * re.powf(SN_P))
                } else {
                    SN_CD_NEWTON
                }
            }
        }
    }

    /// K of the Stokes limit C_D → K/Re (Re → 0): the linear law's γ is (3/4)K ν ρ_f/(ρ_p d²).
    pub fn stokes_constant(self) -> f64 {
        match self {
            CdModel::Dallavalle => DV_B * DV_B,
            CdModel::Cheng => 32.0,
            CdModel::SchillerNaumann => 24.0,
        }
    }

    /// C_D∞, the limit of fast slip (the quadratic law's C_D).
    pub fn cd_infinity(self) -> f64 {
        match self {
            CdModel::Dallavalle => DV_A * DV_A,
            CdModel::Cheng => 1.0,
            CdModel::SchillerNaumann => SN_CD_NEWTON,
        }
    }

    /// H(y) = C_D Re at Re = e^y: the rate dy/dt = −a H of the relaxation.
    pub fn h(self, y: f64) -> f64 {
        match self {
            CdModel::Dallavalle => {
                let c = DV_A * (0.5 * y).exp() + DV_B;
                c * c
            }
            CdModel::Cheng => {
                let u = CHENG_K.hypot((y / 3.0).exp());
                u * u * u
            }
            CdModel::SchillerNaumann => {
                let re = y.exp();
                if re <= SN_RE_C {
                    24.0 * (1.0 + SN_B * (SN_P * y).exp())
                } else {
                    SN_CD_NEWTON * re
                }
            }
        }
    }

    /// Φ(y) = −∫_y^∞ dy'/H(y'), the time-like coordinate of the relaxation (Φ → 0 as
    /// Re → ∞; dΦ/dt = −a along a relaxing slip). Finite for every finite y.
    pub fn phi(self, y: f64) -> f64 {
        match self {
            CdModel::Dallavalle => {
                // s = √Re: ∫ 2 ds/(s (A s + B)²) = (2/B²) g(x), x = B/(A s), g(x) = x/(1+x) − ln(1+x).
                let zeta = LN_B_OVER_A - 0.5 * y;
                2.0 / (DV_B * DV_B) * dallavalle_g(zeta)
            }
            CdModel::Cheng => {
                // u = √(k² + Re^(2/3)), κ = k/u: Φ = (3/k³)(κ − artanh κ).
                let k = CHENG_K;
                let z = (y / 3.0).exp();
                let u = k.hypot(z);
                let kappa = k / u;
                let core = if kappa < 0.5 {
                    // Half-angle: artanh κ = 2 artanh κ', κ' = κ/(1 + √(1 − κ²)) < 0.27, and
                    // √(1 − κ²) = z/u; 2κ' − κ = κκ'² (no cancellation).
                    let kp = kappa / (1.0 + z / u);
                    -(2.0 * odd_series_tail(kp) + kappa * kp * kp)
                } else {
                    // artanh κ = ln((u + k)/z), exact, and finite even where κ rounds to 1.
                    kappa - ((u + k).ln() - y / 3.0)
                };
                3.0 / (k * k * k) * core
            }
            CdModel::SchillerNaumann => {
                let y_c = SN_RE_C.ln();
                if y >= y_c {
                    -1.0 / (SN_CD_NEWTON * y.exp())
                } else {
                    sn_phi_c() + (sn_l(y) - sn_l(y_c)) / (24.0 * SN_P)
                }
            }
        }
    }

    /// ln Re after relaxing from ln Re = `y0` for a time with aΔt = `a_dt` ≥ 0: the root
    /// y₁ ≤ y₀ of Φ(y₁) = Φ(y₀) − aΔt (see the module docs).
    pub fn relax(self, y0: f64, a_dt: f64) -> f64 {
        if a_dt <= 0.0 {
            return y0;
        }
        let target = self.phi(y0) - a_dt;
        let y1 = match self {
            CdModel::SchillerNaumann => sn_inverse(target),
            _ => self.newton(y0, a_dt, target),
        };
        y1.min(y0)
    }

    /// dH/dy at y (Dallavalle and Cheng), for the starting guess.
    fn h_slope(self, y: f64) -> f64 {
        match self {
            CdModel::Dallavalle => {
                let e = DV_A * (0.5 * y).exp();
                (e + DV_B) * e
            }
            CdModel::Cheng => {
                let z2 = (2.0 * y / 3.0).exp();
                CHENG_K.hypot(z2.sqrt()) * z2
            }
            CdModel::SchillerNaumann => unreachable!("Schiller–Naumann inverts explicitly"),
        }
    }

    /// Newton's method on the concave, increasing Φ(y) − target. Every iterate after the
    /// first step lies left of the root (the tangent of a concave function lies above it) and
    /// climbs to it; the error after a step is at most step²/2 (|H'/H| ≤ 1 for both
    /// correlations), which is the stopping rule. The start is the exact flow of H frozen as
    /// H₀e^{β(y−y₀)}, β = H'/H at y₀: y₀ − ln(1 + βτH₀)/β (τ = aΔt), exact in the Stokes
    /// (β = 0) and Newton (β = 1) limits; it takes 1–4 iterations, 2 on average.
    fn newton(self, y0: f64, a_dt: f64, target: f64) -> f64 {
        let h0 = self.h(y0);
        let beta = self.h_slope(y0) / h0;
        let x = a_dt * h0;
        let mut y = y0
            - if beta * x > 1e-12 {
                (beta * x).ln_1p() / beta
            } else {
                x
            };
        for _ in 0..100 {
            let step = (target - self.phi(y)) * self.h(y);
            y += step;
            if step * step <= f64::EPSILON * (1.0 + y.abs()) {
                break;
            }
        }
        y
    }
}

/// g(x) = x/(1+x) − ln(1+x) ≤ 0 at x = e^ζ, accurate for every ζ (g ≈ −x²/2 for small x).
fn dallavalle_g(zeta: f64) -> f64 {
    if zeta > 0.0 {
        let e = (-zeta).exp(); // 1/x
        1.0 / (1.0 + e) - zeta - e.ln_1p()
    } else {
        let x = zeta.exp();
        let t = x / (1.0 + x);
        if t < 0.3 {
            // g = t + ln(1 − t) and 1 − t = (1 − σ)/(1 + σ) with σ = t/(2 − t), so
            // g = t − 2 artanh σ = −tσ − 2(artanh σ − σ): all terms one sign, σ < 0.18.
            let sigma = t / (2.0 - t);
            -t * sigma - 2.0 * odd_series_tail(sigma)
        } else {
            t + (-t).ln_1p()
        }
    }
}

/// Σ_{n≥1} κ^(2n+1)/(2n+1) = artanh κ − κ, for 0 ≤ κ < 0.3 (converges as κ²).
fn odd_series_tail(kappa: f64) -> f64 {
    let k2 = kappa * kappa;
    let (mut sum, mut p, mut n) = (0.0_f64, kappa * k2, 3.0);
    loop {
        sum += p / n;
        p *= k2;
        n += 2.0;
        if p <= 1e-17 * sum {
            break sum;
        }
    }
}

/// Schiller–Naumann below Re_c: Φ = Φ_c + (L(y) − L(y_c))/(24p), L(y) = ln(Re^p/(1 + b Re^p)).
fn sn_l(y: f64) -> f64 {
    SN_P * y - (SN_B * (SN_P * y).exp()).ln_1p()
}

/// Φ at Re_c (from the Newton branch, −1/(C_D Re)).
fn sn_phi_c() -> f64 {
    -1.0 / (SN_CD_NEWTON * SN_RE_C)
}

/// The explicit inverse of the Schiller–Naumann Φ.
fn sn_inverse(target: f64) -> f64 {
    if target >= sn_phi_c() {
        // Newton branch: 1/Re = −C_D Φ.
        -(-SN_CD_NEWTON * target).ln()
    } else {
        // Re^p/(1 + b Re^p) = Q  ⇒  Re^p = Q/(1 − bQ), with Q < 1/b since target < Φ_c.
        let l = sn_l(SN_RE_C.ln()) + 24.0 * SN_P * (target - sn_phi_c());
        let q = l.exp();
        (l - (-SN_B * q).ln_1p()) / SN_P
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn h_is_cd_times_re() {
        for m in CdModel::ALL {
            for re in [1e-6_f64, 0.3, 7.0, 999.0, 1001.0, 3e5] {
                let (h, want) = (m.h(re.ln()), m.cd(re) * re);
                assert!(
                    (h - want).abs() < 1e-13 * want,
                    "{m:?} Re={re}: {h} vs {want}"
                );
            }
        }
    }

    #[test]
    fn phi_is_the_antiderivative_of_one_over_h() {
        // Centred difference against 1/H; step 1e-4 in ln Re gives ~1e-8 relative accuracy.
        for m in CdModel::ALL {
            for re in [1e-8, 1e-3, 0.5, 3.0, 40.0, 500.0, 2e3, 1e6, 1e12] {
                let (y, e) = (f64::ln(re), 1e-4);
                let fd = (m.phi(y + e) - m.phi(y - e)) / (2.0 * e);
                let want = 1.0 / m.h(y);
                assert!(
                    (fd - want).abs() < 1e-7 * want,
                    "{m:?} Re={re}: {fd} vs {want}"
                );
            }
        }
    }

    #[test]
    fn phi_vanishes_at_infinity_as_minus_one_over_cd_re() {
        for m in CdModel::ALL {
            let re = 1e14_f64;
            let want = -1.0 / (m.cd_infinity() * re);
            let got = m.phi(re.ln());
            // Dallavalle's C_D approaches C_D∞ as 1 + 2(B/A)/√Re: 1.5e-6 here.
            assert!(
                (got - want).abs() < 2e-6 * want.abs(),
                "{m:?}: {got} vs {want}"
            );
        }
    }

    #[test]
    fn phi_is_continuous_across_the_schiller_naumann_switch() {
        let m = CdModel::SchillerNaumann;
        let y_c = SN_RE_C.ln();
        let (below, above) = (m.phi(y_c - 1e-12), m.phi(y_c + 1e-12));
        assert!((below - above).abs() < 1e-14, "{below} vs {above}");
    }

    #[test]
    fn relax_inverts_phi_to_round_off() {
        for m in CdModel::ALL {
            for re0 in [1e-5, 0.7, 30.0, 900.0, 1200.0, 1e5] {
                for a_dt in [1e-9, 1e-4, 0.01, 1.0, 1e3] {
                    let y0 = f64::ln(re0);
                    let y1 = m.relax(y0, a_dt);
                    assert!(y1 <= y0);
                    let back = m.phi(y0) - m.phi(y1);
                    let tol = 1e-12 * a_dt + 64.0 * f64::EPSILON * m.phi(y0).abs();
                    assert!(
                        (back - a_dt).abs() <= tol,
                        "{m:?} Re0={re0} aΔt={a_dt}: {back}"
                    );
                }
            }
        }
    }
}
