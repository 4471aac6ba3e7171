//! The engine's one event type: what happens to grains at an instant.
//!
//! A [`Contact`] is a collision or a wall contact, the events of the model. The queue keeps
//! each grain's next one in a compact form ([`crate::event_queue::EventKind`], beside the
//! cell crossings that are bookkeeping and not events of the model); the loop executes it
//! ([`crate::simulation`]), shows it to an [`crate::EventHandler`] first, and reports it to
//! the observers ([`crate::observers`]) just before the grains' velocities change. All of
//! them speak this type. The contact rules themselves are in [`crate::collision`].

use crate::physics::grain::GrainId;

/// A collision or a wall contact, at the instant it is applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Contact {
    /// Two awake grains collide: first the grain whose queue entry the collision was,
    /// then its partner. The observers take the two in this order (their sums, and so
    /// their bits, depend on it); compare pairs with [`Contact::unordered`].
    Pair(GrainId, GrainId),
    /// A flying grain (first) meets a sleeper (second): the sleeper's rule, which wakes it
    /// or bounces the flyer off it ([`crate::collision`], *Sleepers*).
    Sleeper(GrainId, GrainId),
    /// A grain touches the bottom plate.
    Plate(GrainId),
    /// A grain is reflected by the top wall (the fluid surface of docs/model.md's box).
    TopWall(GrainId),
}

impl Contact {
    /// The contact of grains `i` (first) and `j`, given which of them sleeps: a sleeper
    /// contact, flyer first, when one does. The one rule the loop and the brute-force
    /// search both classify a two-grain contact by.
    #[inline]
    pub fn between(i: GrainId, j: GrainId, i_asleep: bool, j_asleep: bool) -> Self {
        match (i_asleep, j_asleep) {
            (false, true) => Contact::Sleeper(i, j),
            (true, false) => Contact::Sleeper(j, i),
            _ => Contact::Pair(i, j),
        }
    }

    /// The same contact with a pair's grains in id order: what two readings of one
    /// collision (the loop's and a brute-force search's) agree on.
    #[inline]
    pub fn unordered(self) -> Self {
        match self {
            Contact::Pair(i, j) => Contact::Pair(i.min(j), i.max(j)),
            other => other,
        }
    }

    /// The first grain: a pair's queue-entry owner, a sleeper contact's flyer, a wall
    /// contact's one grain.
    #[inline]
    pub fn first(self) -> GrainId {
        match self {
            Contact::Pair(i, _)
            | Contact::Sleeper(i, _)
            | Contact::Plate(i)
            | Contact::TopWall(i) => i,
        }
    }

    /// The other grain of a two-grain contact.
    #[inline]
    pub fn second(self) -> Option<GrainId> {
        match self {
            Contact::Pair(_, j) | Contact::Sleeper(_, j) => Some(j),
            Contact::Plate(_) | Contact::TopWall(_) => None,
        }
    }
}
