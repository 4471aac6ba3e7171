//! The `fluid` section: the velocity profile, u*, y0 and κ, their defaults and ranges. The
//! profile's formula is [`crate::fluid`]'s; the drag it exerts is the `drag` section's. The
//! optional feedback of the grains on the fluid is its subsection `fluid.feedback`
//! (`feedback.rs`).

use super::feedback::Feedback;
use super::{err, non_negative, positive, ScenarioError};
use serde::{Deserialize, Serialize};

/// The fluid velocity profile u_f(y) = u* f(y).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Fluid {
    /// Logarithmic or parabolic.
    pub profile: Profile,
    /// Shear velocity u* (l0/t0), ≥ 0.
    pub u_star: f64,
    /// Height y0 (l0) below which the fluid does nothing, in [0, h).
    pub y0: f64,
    /// von Kármán constant κ > 0 (log profile only).
    pub kappa: f64,
    /// Fluid feedback (two-way coupling): absent, the profile is fixed (the source's model);
    /// present, the grains' drag slows it ([`Feedback`]). Absent serialises as absent, so a
    /// scenario without it reads and hashes as before the section existed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feedback: Option<Feedback>,
}

/// Velocity profiles of docs/model.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Profile {
    /// u_f = (u*/κ) ln(y/y0) for y > y0 (turbulent, aeolian).
    Log,
    /// u_f = u* (y − y0)(h − (y + y0)/2) for y > y0 (laminar open channel).
    Parabolic,
}

impl Profile {
    /// Every profile, in the order files and messages list them.
    pub const ALL: [Profile; 2] = [Profile::Log, Profile::Parabolic];

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Profile::Log => "log",
            Profile::Parabolic => "parabolic",
        }
    }

    /// The profile of that name, if there is one.
    pub fn from_name(name: &str) -> Option<Profile> {
        Profile::ALL.into_iter().find(|p| p.name() == name)
    }
}

impl Default for Fluid {
    fn default() -> Self {
        Fluid {
            profile: Profile::Log,
            u_star: 10.0,
            y0: 0.5,
            kappa: 0.4,
            feedback: None,
        }
    }
}

/// The fastest fluid a scenario may ask for: the profile's speed at the surface, in l0/t0.
/// Far beyond any studied scene (log u* = 30 gives 260, parabolic u* = 5 gives 600 in the
/// standard box), it keeps every grain speed, energy and event time finite: u* = 1e308
/// would otherwise run until a grain's velocity overflows. With fluid feedback on the profile
/// never exceeds the fixed one (the fluid's stress stays within [0, τ]), so the bound holds.
pub const MAX_SURFACE_SPEED: f64 = 1e4;

impl Fluid {
    /// `height`: the box's depth, which y0 must lie below.
    pub(super) fn validate(&self, height: f64) -> Result<(), ScenarioError> {
        non_negative("fluid.u_star", self.u_star)?;
        if !(self.y0.is_finite() && self.y0 >= 0.0 && self.y0 < height) {
            return Err(err(
                "fluid.y0",
                self.y0,
                format!("in [0, box.height = {height})"),
            ));
        }
        if self.profile == Profile::Log && self.y0 <= 0.0 {
            return Err(err("fluid.y0", self.y0, "> 0 for the log profile".into()));
        }
        positive("fluid.kappa", self.kappa)?;
        let max = self.max_u_star(height);
        if self.u_star > max {
            return Err(err(
                "fluid.u_star",
                self.u_star,
                format!(
                    "in [0, {max:.4e}] for this {} profile (its speed at the surface, \
                     u* f(box.height), at most {MAX_SURFACE_SPEED:e} l0/t0)",
                    self.profile.name()
                ),
            ));
        }
        Ok(())
    }

    /// The largest u* whose profile stays below [`MAX_SURFACE_SPEED`] at the surface.
    fn max_u_star(&self, height: f64) -> f64 {
        let shape_at_surface = match self.profile {
            Profile::Log => (height / self.y0).ln() / self.kappa,
            Profile::Parabolic => (height - self.y0) * (height - self.y0) / 2.0,
        };
        MAX_SURFACE_SPEED / shape_at_surface
    }
}
