//! The `collision` section: the restitutions, the TC time and the velocity floor, their
//! defaults and ranges. The rules they parametrise are [`crate::collision`]'s.

use super::{in_range, non_negative, positive, ScenarioError};
use serde::{Deserialize, Serialize};

/// The pair collision rule and the TC model (docs/model.md).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Collision {
    /// Normal restitution r in [0, 1].
    pub restitution: f64,
    /// Tangential restitution β in [−1, 1]; −1 means smooth disks (no tangential change).
    pub tangential_restitution: f64,
    /// TC time t_c (t0) > 0: a pair collision is elastic when either grain collided (with a
    /// grain or a wall) less than t_c ago.
    pub t_c: f64,
    /// Normal closing speed (l0/t0) below which a collision (pair or sleeper bounce) is
    /// elastic, ≥ 0 (DynamO's ElasticV); 0, the default, is off.
    pub elastic_speed: f64,
}

impl Default for Collision {
    fn default() -> Self {
        Collision {
            restitution: 0.4,
            tangential_restitution: -1.0,
            t_c: 1e-6,
            elastic_speed: 0.0,
        }
    }
}

impl Collision {
    pub(super) fn validate(&self) -> Result<(), ScenarioError> {
        in_range("collision.restitution", self.restitution, 0.0, 1.0)?;
        in_range(
            "collision.tangential_restitution",
            self.tangential_restitution,
            -1.0,
            1.0,
        )?;
        positive("collision.t_c", self.t_c)?;
        non_negative("collision.elastic_speed", self.elastic_speed)
    }
}
