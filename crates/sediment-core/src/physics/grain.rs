//! The grains: per-grain state that defines the system (what a checkpoint stores).
//!
//! Owns the `Grain` record and the `GrainSet` container. It does not know how grains move
//! (see [`crate::flight`]) or collide (see [`crate::collision`]).

use serde::{Deserialize, Serialize};

/// "Never collided": far enough in the past that any TC test with it fails, yet finite so
/// it survives JSON.
pub const T_NEVER: f64 = -1.0e300;

/// One disk. Its position and velocity are valid at its own time `t`: grains are advanced
/// only when an event touches them, so two grains generally hold different times.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Grain {
    /// Horizontal position (l0); kept in [0, L) up to round-off at cell crossings.
    pub x: f64,
    /// Height of the centre above the plate (l0), in [radius, h − radius].
    pub y: f64,
    /// Horizontal velocity (l0/t0); constant in free flight.
    pub vx: f64,
    /// Vertical velocity (l0/t0) at time `t`.
    pub vy: f64,
    /// The grain's own clock: the instant (t0) its state refers to.
    pub t: f64,
    /// Radius (l0).
    pub radius: f64,
    /// Instant (t0) of its last collision with a grain or a wall: the TC model's clock.
    pub t_last_collision: f64,
    /// Frozen by the quiescent-bed shortcut: at rest (v = 0), out of gravity, drag and the
    /// event queue, an immovable disk to the others until woken.
    #[serde(default)]
    pub asleep: bool,
    /// Consecutive sync points at which the grain lay still (within the stillness policy's
    /// `displacement` of where its rest spell began).
    #[serde(default)]
    pub rest_syncs: u32,
}

impl Grain {
    /// An awake grain with its clock at `t` that has never collided.
    pub fn new(x: f64, y: f64, vx: f64, vy: f64, radius: f64, t: f64) -> Self {
        Grain {
            x,
            y,
            vx,
            vy,
            t,
            radius,
            t_last_collision: T_NEVER,
            asleep: false,
            rest_syncs: 0,
        }
    }
}

/// Index of a grain in a [`GrainSet`].
pub type GrainId = usize;

/// All grains of a simulation, indexed by [`GrainId`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GrainSet {
    /// The grains; the index is the grain's id for the whole run.
    pub grains: Vec<Grain>,
}

impl GrainSet {
    /// Number of grains N.
    pub fn len(&self) -> usize {
        self.grains.len()
    }

    /// True when there are no grains.
    pub fn is_empty(&self) -> bool {
        self.grains.is_empty()
    }

    /// Total horizontal momentum Σ v_x (mass 1 each).
    pub fn momentum_x(&self) -> f64 {
        self.grains.iter().map(|g| g.vx).sum()
    }
}
