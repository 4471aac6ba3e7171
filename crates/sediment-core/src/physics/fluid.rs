//! The fluid's horizontal velocity profile u_f(y).
//!
//! Owns docs/model.md's two profiles. Below y0 the fluid does nothing (u_f = 0 and no drag).
//! It does not compute forces (see [`crate::drag`]) nor read a scenario (a profile is
//! resolved from one in `simulation/params.rs`).

/// A profile with its parameters resolved: u* in l0/t0, y0 (the height below which the
/// fluid does nothing) and h (the surface) in l0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FluidProfile {
    /// u_f = (u*/κ) ln(y/y0) for y > y0 (turbulent, aeolian).
    Log {
        /// Shear velocity u* (l0/t0).
        u_star: f64,
        /// Height (l0) below which the fluid does nothing.
        y0: f64,
        /// von Kármán constant κ.
        kappa: f64,
    },
    /// u_f = u* (y − y0)(h − (y + y0)/2) for y > y0 (laminar open channel).
    Parabolic {
        /// Shear velocity u* (l0/t0).
        u_star: f64,
        /// Height (l0) below which the fluid does nothing.
        y0: f64,
        /// Surface height h (l0).
        h: f64,
    },
}

impl FluidProfile {
    /// Height (l0) below which the fluid does nothing.
    #[inline]
    pub fn y0(&self) -> f64 {
        match *self {
            FluidProfile::Log { y0, .. } | FluidProfile::Parabolic { y0, .. } => y0,
        }
    }

    /// True where the fluid acts on a grain centred at height `y`.
    #[inline]
    pub fn acts_at(&self, y: f64) -> bool {
        y > self.y0()
    }

    /// u_f(y) (l0/t0); only meaningful where [`Self::acts_at`].
    #[inline]
    pub fn velocity(&self, y: f64) -> f64 {
        match *self {
            FluidProfile::Log { u_star, y0, kappa } => u_star / kappa * (y / y0).ln(),
            FluidProfile::Parabolic { u_star, y0, h } => u_star * (y - y0) * (h - 0.5 * (y + y0)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_profile_is_zero_at_y0_and_logarithmic_above() {
        let f = FluidProfile::Log {
            u_star: 2.0,
            y0: 0.5,
            kappa: 0.4,
        };
        assert_eq!(f.velocity(0.5), 0.0);
        assert!((f.velocity(0.5 * std::f64::consts::E) - 5.0).abs() < 1e-12);
    }

    #[test]
    fn parabolic_profile_has_zero_slope_at_the_surface() {
        let f = FluidProfile::Parabolic {
            u_star: 1.5,
            y0: 0.5,
            h: 16.0,
        };
        assert_eq!(f.velocity(0.5), 0.0);
        let eps = 1e-6;
        let slope = (f.velocity(16.0) - f.velocity(16.0 - eps)) / eps;
        assert!(slope.abs() < 1e-4, "{slope}");
    }
}
