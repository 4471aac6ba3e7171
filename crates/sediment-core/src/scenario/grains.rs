//! The `grains` section: the two grain sizes and the initial configuration (a deposited bed
//! or explicit grains), with their defaults and validation. Building the initial state is
//! [`crate::bed`]'s.

use super::{err, in_range, non_negative, positive, Scenario, ScenarioError};
use serde::{Deserialize, Serialize};

/// Grain sizes and the initial configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Grains {
    /// Diameter of the small grains (l0).
    pub d_small: f64,
    /// Diameter of the large grains (l0).
    pub d_large: f64,
    /// Fraction of grains that are large, in [0, 1]; assigned at random from the seed.
    pub large_fraction: f64,
    /// How the initial state is built.
    pub init: InitialState,
}

/// Initial configurations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case", tag = "kind")]
pub enum InitialState {
    /// A bed of `layers` layers resting on the plate, built by seeded deposition
    /// ([`crate::bed`]): N = layers × round(L / mean diameter).
    Bed {
        /// Number of layers.
        layers: u32,
        /// Each velocity component drawn uniformly in ±`speed` (l0/t0).
        speed: f64,
    },
    /// `n` grains on a triangular lattice spread over the whole box at the packing fraction
    /// the box implies, with velocity components uniform in ±`speed`: the elastic-gas tests.
    Lattice {
        /// Number of grains.
        n: u32,
        /// Each velocity component drawn uniformly in ±`speed`, then the mean removed.
        speed: f64,
    },
    /// Grains given one by one (e.g. a configuration saved from another run, or contacts and
    /// exact ties for stress tests). Touching is allowed, overlapping is not.
    Explicit {
        /// The grains.
        grains: Vec<ExplicitGrain>,
    },
}

/// One grain of an [`InitialState::Explicit`] configuration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplicitGrain {
    /// Horizontal position (l0), in [0, L).
    pub x: f64,
    /// Height of the centre (l0), in [d/2, h − d/2].
    pub y: f64,
    /// Horizontal velocity (l0/t0).
    pub vx: f64,
    /// Vertical velocity (l0/t0).
    pub vy: f64,
    /// Diameter (l0), > 0; the cell list uses the largest of these and the mixture's.
    pub d: f64,
}

impl Default for Grains {
    fn default() -> Self {
        Grains {
            d_small: 0.5,
            d_large: 0.6,
            large_fraction: 0.2,
            init: InitialState::Bed {
                layers: 6,
                speed: 0.01,
            },
        }
    }
}

impl Grains {
    /// The sizes and the mix; the initial state is checked with the box
    /// ([`Scenario::validate_init`]).
    pub(super) fn validate_sizes(&self) -> Result<(), ScenarioError> {
        positive("grains.d_small", self.d_small)?;
        positive("grains.d_large", self.d_large)?;
        in_range("grains.large_fraction", self.large_fraction, 0.0, 1.0)
    }
}

impl Scenario {
    /// Number of grains a bed of `layers` layers holds in the box: layers × round(L / mean
    /// diameter), one a layer at least.
    pub fn bed_size(&self, layers: u32) -> usize {
        layers as usize * (self.domain.width / self.mean_diameter()).round().max(1.0) as usize
    }

    pub(super) fn validate_init(&self) -> Result<(), ScenarioError> {
        match self.grains.init {
            InitialState::Bed { layers, speed } => {
                if layers < 1 {
                    return Err(err("grains.init.layers", layers, ">= 1".into()));
                }
                non_negative("grains.init.speed", speed)?;
                // Deposition packs at most a little looser than random close packing; a bed
                // needs about layers × d_max of height plus room to move.
                let need = (layers as f64 + 2.0) * self.max_diameter();
                if need > self.domain.height {
                    return Err(err(
                        "grains.init.layers",
                        layers,
                        format!(
                            "small enough that (layers + 2) × d_max = {need} fits under box.height = {}",
                            self.domain.height
                        ),
                    ));
                }
            }
            InitialState::Explicit { ref grains } => self.validate_explicit(grains)?,
            InitialState::Lattice { n, speed } => {
                if n < 1 {
                    return Err(err("grains.init.n", n, ">= 1".into()));
                }
                non_negative("grains.init.speed", speed)?;
                let dmax = self.max_diameter();
                let area = self.domain.width * (self.domain.height - dmax);
                let phi = n as f64 * std::f64::consts::PI * dmax * dmax / 4.0 / area;
                if phi > 0.85 {
                    return Err(err(
                        "grains.init.n",
                        n,
                        format!("small enough for a lattice in the box (packing fraction {phi:.3} > 0.85)"),
                    ));
                }
            }
        }
        Ok(())
    }

    fn validate_explicit(&self, grains: &[ExplicitGrain]) -> Result<(), ScenarioError> {
        const F: &str = "grains.init.grains";
        if grains.is_empty() {
            return Err(err(F, 0, "a non-empty list".into()));
        }
        let (l, h) = (self.domain.width, self.domain.height);
        for (k, g) in grains.iter().enumerate() {
            let r = 0.5 * g.d;
            let ok = [g.x, g.y, g.vx, g.vy, g.d].iter().all(|v| v.is_finite());
            if !ok || g.d <= 0.0 || !(0.0..l).contains(&g.x) || g.y < r || g.y > h - r {
                return Err(err(
                    F,
                    format!("grain {k} {g:?}"),
                    format!("finite, d > 0, x in [0, {l}), y in [d/2, {h} - d/2]"),
                ));
            }
        }
        for (a, ga) in grains.iter().enumerate() {
            for (b, gb) in grains.iter().enumerate().skip(a + 1) {
                let mut dx = (ga.x - gb.x).abs();
                dx = dx.min(l - dx);
                let dy = ga.y - gb.y;
                let sigma = 0.5 * (ga.d + gb.d);
                if dx * dx + dy * dy < sigma * sigma * (1.0 - 1e-12) {
                    return Err(err(
                        F,
                        format!("grains {a} and {b}"),
                        "not overlapping".into(),
                    ));
                }
            }
        }
        Ok(())
    }
}
