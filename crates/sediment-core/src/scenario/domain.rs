//! The `box` section: the simulation box's width and depth, its default and checks. That
//! the grains fit in it is checked with the scenario ([`super::Scenario::validate`]).

use super::{positive, ScenarioError};
use serde::{Deserialize, Serialize};

/// The box: periodic in x, plate at y = 0, reflecting fluid surface at y = h.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Domain {
    /// Box width L (l0), periodic.
    pub width: f64,
    /// Fluid depth h (l0): the surface wall's height.
    pub height: f64,
}

impl Default for Domain {
    fn default() -> Self {
        Domain {
            width: 32.0,
            height: 16.0,
        }
    }
}

impl Domain {
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        positive("box.width", self.width)?;
        positive("box.height", self.height)
    }
}
