//! Scenario builders shared by the engine's integration tests.
#![allow(dead_code)]

use sediment_core::scenario::{DragLawChoice, InitialState};
use sediment_core::Scenario;

/// An elastic gas of `n` equal unit disks at packing fraction `phi` in a square box: no
/// gravity, no drag, r = 1. Sync points every `dt` t0 (used as check points).
pub fn elastic_gas(n: u32, phi: f64, dt: f64, t_end: f64) -> Scenario {
    let mut s = Scenario::default();
    let d = 1.0;
    // Centres live in [d/2, h − d/2] vertically: size the box by the accessible area.
    let area = n as f64 * std::f64::consts::PI * d * d / 4.0 / phi;
    let side = area.sqrt();
    s.domain.width = side;
    s.domain.height = side + d;
    s.grains.d_small = d;
    s.grains.d_large = d;
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n, speed: 1.0 };
    s.gravity = 0.0;
    s.collision.restitution = 1.0;
    s.drag.law = DragLawChoice::None;
    s.drag.interval = dt;
    s.run.t_end = t_end;
    s.run.sample_interval = dt;
    s.observe.pdf = None;
    s.observe.profiles = None;
    s
}

/// One grain of diameter 0.5 alone in the box, at rest at mid-height.
pub fn lone_grain() -> Scenario {
    let mut s = Scenario::default();
    s.domain.width = 8.0;
    s.grains.large_fraction = 0.0;
    s.grains.init = InitialState::Lattice { n: 1, speed: 0.0 };
    s.observe.pdf = None;
    s.observe.profiles = None;
    s
}

/// A small bed (L = 8, three layers) that runs in a fraction of a second.
pub fn small_bed(t_end: f64) -> Scenario {
    let mut s = Scenario::default();
    s.domain.width = 8.0;
    s.domain.height = 8.0;
    s.grains.init = InitialState::Bed {
        layers: 3,
        speed: 0.1,
    };
    s.collision.t_c = 1e-4;
    s.fluid.u_star = 6.0;
    s.run.t_end = t_end;
    s
}
