//! Drag laws and the kicks that couple them to event-driven flight.
//!
//! Owns the velocity update of one grain over a kick interval. Each kick integrates the
//! relaxation dv/dt = −γ(|w|) w, w = v − u_f, *exactly* for u_f frozen at the grain's height,
//! so it is stable (never overshoots u_f) for any γΔt:
//! - linear law, γ constant: w ← w e^{−γΔt};
//! - quadratic law, γ = c|w| with c = (3/4)(C_D ρ_f/ρ_p)/d: the direction of w is kept and
//!   |w| ← |w| / (1 + c|w|Δt);
//! - empirical law, γ = (3/4)(ρ_f/ρ_p)(C_D(Re)/d)|w| with Re = |w|d/ν: the direction of w is
//!   kept and ln Re is advanced along the closed-form integral of its correlation
//!   ([`correlations`]), solved to round-off.
//!
//! All three are exact flows, so two half kicks compose into one full kick up to round-off;
//! the Strang scheme relies on that. Which grains are kicked and when is decided by
//! [`crate::simulation`], which resolves the law from a scenario (`simulation/params.rs`).
//! The laws are accelerations (force per unit mass); see the crate docs for how the
//! grains' unit mass enters.

pub mod correlations;

pub use correlations::CdModel;

/// A drag law with its coefficient resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drag {
    /// F = γ (u_f − v), γ in 1/t0.
    Linear {
        /// γ (1/t0).
        gamma: f64,
    },
    /// F = (3/4)(cd_rho / d) |u_f − v| (u_f − v).
    Quadratic {
        /// C_D ρ_f/ρ_p.
        cd_rho: f64,
    },
    /// F = (3/4)(ρ_f/ρ_p)(C_D(Re)/d) |u_f − v| (u_f − v), Re = |u_f − v| d/ν.
    Empirical {
        /// The correlation C_D(Re).
        model: CdModel,
        /// ρ_f/ρ_p (> 0).
        density_ratio: f64,
        /// Kinematic viscosity ν (l0²/t0, > 0).
        viscosity: f64,
    },
    /// No drag.
    None,
}

impl Drag {
    /// Relaxes velocity (vx, vy) of a grain of diameter `d` towards (u_f, 0) over `dt`.
    #[inline]
    pub fn kick(&self, vx: &mut f64, vy: &mut f64, u_f: f64, d: f64, dt: f64) {
        let wx = *vx - u_f;
        let wy = *vy;
        let factor = match *self {
            Drag::Linear { gamma } => (-gamma * dt).exp(),
            Drag::Quadratic { cd_rho } => {
                let c = 0.75 * cd_rho / d;
                let w = (wx * wx + wy * wy).sqrt();
                1.0 / (1.0 + c * w * dt)
            }
            Drag::Empirical {
                model,
                density_ratio,
                viscosity,
            } => {
                let w = (wx * wx + wy * wy).sqrt();
                if w == 0.0 {
                    return;
                }
                // dy/dt = −a C_D(Re) Re in y = ln Re, a = (3/4)(ρ_f/ρ_p) ν/d².
                let a = 0.75 * density_ratio * viscosity / (d * d);
                let y0 = (w * d / viscosity).ln();
                let y1 = model.relax(y0, a * dt);
                (y1 - y0).exp().min(1.0)
            }
            Drag::None => return,
        };
        *vx = u_f + wx * factor;
        *vy = wy * factor;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_kick_is_the_exact_exponential() {
        let (mut vx, mut vy) = (0.0, 2.0);
        Drag::Linear { gamma: 1.0 }.kick(&mut vx, &mut vy, 3.0, 0.5, 0.7);
        assert!((vx - (3.0 - 3.0 * (-0.7f64).exp())).abs() < 1e-15);
        assert!((vy - 2.0 * (-0.7f64).exp()).abs() < 1e-15);
    }

    #[test]
    fn quadratic_kick_solves_dw_dt_equals_minus_c_w_squared() {
        let (mut vx, mut vy) = (1.0, 0.0);
        let c = 0.75 * 0.0667 / 0.5;
        Drag::Quadratic { cd_rho: 0.0667 }.kick(&mut vx, &mut vy, 5.0, 0.5, 2.0);
        let w = 4.0 / (1.0 + c * 4.0 * 2.0);
        assert!((vx - (5.0 - w)).abs() < 1e-14);
    }

    #[test]
    fn kicks_never_overshoot_for_huge_gamma_dt() {
        for drag in [Drag::Linear { gamma: 1e6 }, Drag::Quadratic { cd_rho: 1e6 }] {
            let (mut vx, mut vy) = (-50.0, 30.0);
            drag.kick(&mut vx, &mut vy, 4.0, 0.5, 1e3);
            assert!(
                vx <= 4.0 && vx > -50.0 && (0.0..30.0).contains(&vy),
                "{drag:?}: {vx} {vy}"
            );
        }
    }

    #[test]
    fn empirical_kick_keeps_the_slip_direction_and_never_overshoots() {
        for model in CdModel::ALL {
            let drag = Drag::Empirical {
                model,
                density_ratio: 0.168,
                viscosity: 0.1,
            };
            for dt in [1e-4, 0.01, 1.0, 1e3, 1e9] {
                let (mut vx, mut vy) = (-50.0, 30.0);
                drag.kick(&mut vx, &mut vy, 4.0, 0.5, dt);
                let (wx, wy) = (vx - 4.0, vy);
                assert!(
                    wx <= 0.0 && wx > -54.0 && (0.0..30.0).contains(&wy),
                    "{model:?}"
                );
                // Same direction: the slip is scaled, not turned.
                assert!((wx * 30.0 + wy * 54.0).abs() <= 1e-12 * 54.0, "{model:?}");
            }
            // A grain at rest relative to the fluid stays there.
            let (mut vx, mut vy) = (4.0, 0.0);
            drag.kick(&mut vx, &mut vy, 4.0, 0.5, 0.01);
            assert_eq!((vx, vy), (4.0, 0.0));
        }
    }

    #[test]
    fn two_half_kicks_equal_one_full_kick() {
        for drag in [
            Drag::Linear { gamma: 1.3 },
            Drag::Quadratic { cd_rho: 0.0667 },
        ] {
            let (mut ax, mut ay) = (0.3, -1.0);
            let (mut bx, mut by) = (0.3, -1.0);
            drag.kick(&mut ax, &mut ay, 6.0, 0.6, 0.01);
            drag.kick(&mut bx, &mut by, 6.0, 0.6, 0.005);
            drag.kick(&mut bx, &mut by, 6.0, 0.6, 0.005);
            assert!(
                (ax - bx).abs() < 1e-13 && (ay - by).abs() < 1e-13,
                "{drag:?}"
            );
        }
    }
}
