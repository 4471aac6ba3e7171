//! Prediction: each grain's next cell crossing, wall contact and pair contacts.
//!
//! Part of [`super`]: the same `Simulation`, seen from the scheduling side, including the
//! from-scratch predictions of a rebuild. Nothing here changes a velocity; it writes only
//! the queue, the per-grain `other` entries and the grains' clocks (streaming to now). The
//! contact times themselves are the contacts' own ([`crate::collision`]); this module
//! decides which contacts to ask, up to which horizon, and where their times go.

use super::{Params, Schedule, Simulation};
use crate::physics::cells::Reach;
use crate::physics::collision::PairApproach;
use crate::physics::event_queue::{Event, EventKind, Face};
use crate::physics::flight::{fall_time, rise_time, stream};
use crate::physics::grain::{Grain, GrainId, GrainSet};

impl Simulation {
    /// Predicts grain `i`'s next event afresh at the current time.
    ///
    /// A pair time goes into `i`'s entry only, never into the partner's: the pair's next
    /// collision is found by whichever of the two changed velocity last, and sits in that
    /// one's entry until it happens or a counter says it is stale. Offering it to the
    /// partner as well (the classic one-event-per-particle scheme) changes no event; it
    /// only costs a queue update per offer.
    pub(super) fn predict(&mut self, i: GrainId) {
        self.settle(i, Reach::Block, None);
    }

    /// After a crossing only the strip of cells that just came into reach holds new pair
    /// candidates; the earlier candidates are kept in `other` (still valid: the grain's
    /// trajectory did not change, and stale partners are caught when they reach the top).
    pub(super) fn predict_after_crossing(&mut self, i: GrainId, face: Face) {
        let kept = self.scratch.sched.other[i];
        self.settle(i, Reach::NewStrip(face), Some(kept));
    }

    /// Streams `i` to now and sets its entries from its crossing, its walls, `kept` (earlier
    /// candidates still valid) and the pair candidates within `reach`.
    fn settle(&mut self, i: GrainId, reach: Reach, kept: Option<Event>) {
        let now = self.state.t_now;
        debug_assert!(
            !self.state.grains.grains[i].asleep,
            "sleepers are never predicted"
        );
        stream(&mut self.state.grains.grains[i], now, self.params.gravity);
        let crossing = self.crossing_event(i);
        let mut best = earlier(kept.unwrap_or(Event::NONE), self.wall_event(i));
        let gi = self.state.grains.grains[i];
        self.scratch.cells.for_each_in(i, reach, |j| {
            pair_candidate(
                &self.params,
                &self.state.grains,
                &self.scratch.sched,
                now,
                &gi,
                j,
                &mut best,
            )
        });
        self.scratch.sched.other[i] = best;
        self.scratch.sched.queue.set(i, earlier(best, crossing));
    }

    /// Grain `i`'s next cell crossing (grain streamed to now).
    pub(super) fn crossing_event(&self, i: GrainId) -> Event {
        let now = self.state.t_now;
        let p = &self.params;
        let g = &self.state.grains.grains[i];
        let cells = &self.scratch.cells;
        let (col, row) = cells.col_row(i);
        let mut best = Event::NONE;
        let mut consider = |tau: Option<f64>, face: Face| {
            if let Some(tau) = tau {
                if now + tau < best.t {
                    best = Event {
                        t: now + tau,
                        kind: EventKind::Crossing(face),
                    };
                }
            }
        };
        // Nothing is needed beyond the next sync point: an edge farther than the grain can
        // move by then costs a compare instead of a division or a square root.
        let h = self.scratch.sched.t_next_sync - now;
        if g.vx > 0.0 {
            let gap = (col + 1) as f64 * cells.cw - g.x;
            if gap <= g.vx * h {
                consider(Some((gap / g.vx).max(0.0)), Face::Right);
            }
        } else if g.vx < 0.0 {
            let gap = g.x - col as f64 * cells.cw;
            if gap <= -g.vx * h {
                consider(Some((gap / -g.vx).max(0.0)), Face::Left);
            }
        }
        let reach_y = g.vy.abs() * h + 0.5 * p.gravity * h * h;
        let (top, bottom) = ((row + 1) as f64 * cells.ch, row as f64 * cells.ch);
        let up = if row + 1 < cells.ncy && top - g.y <= reach_y {
            rise_time(g.y, g.vy, p.gravity, top)
        } else {
            None
        };
        if up.is_some() {
            // It reaches the upper edge before it could turn and come down: no fall to
            // solve.
            consider(up, Face::Up);
        } else if row > 0 && g.y - bottom <= reach_y {
            consider(fall_time(g.y, g.vy, p.gravity, bottom), Face::Down);
        }
        best
    }

    /// Grain `i`'s next wall contact, looked for only in the boundary rows: a grain cannot
    /// reach a wall without first crossing into them, which re-predicts it.
    pub(super) fn wall_event(&self, i: GrainId) -> Event {
        let now = self.state.t_now;
        let p = &self.params;
        let g = &self.state.grains.grains[i];
        let (_, row) = self.scratch.cells.col_row(i);
        let mut best = Event::NONE;
        if row + 1 == self.scratch.cells.ncy {
            if let Some(tau) = p.contacts.surface_time(g) {
                best = Event {
                    t: now + tau,
                    kind: EventKind::TopWall,
                };
            }
        }
        if row == 0 {
            if let Some(tau) = p.contacts.plate_time(g) {
                best = earlier(
                    best,
                    Event {
                        t: now + tau,
                        kind: EventKind::Plate,
                    },
                );
            }
        }
        best
    }

    /// Grain `i`'s next event without touching the queue (all grains at `t_now`).
    pub(super) fn predict_value(&self, i: GrainId) -> Event {
        let now = self.state.t_now;
        let p = self.params;
        let grains = &self.state.grains.grains;
        let gi = grains[i];
        let mut best = self.wall_event(i);
        let t_sync = self.scratch.sched.t_next_sync;
        self.scratch.cells.for_each_neighbour(i, |j| {
            let gj = &grains[j];
            if gj.asleep {
                let horizon = t_sync.min(best.t) - now;
                if let Some(tau) = p.contacts.sleeper_time(&gi, gj, horizon) {
                    if now + tau < best.t {
                        best = pair_event(now + tau, j, 0);
                    }
                }
                return;
            }
            let tau =
                PairApproach::simultaneous(&p.contacts, &gi, gj).time(t_sync.min(best.t) - now);
            if let Some(tau) = tau {
                if now + tau < best.t {
                    best = pair_event(now + tau, j, 0);
                }
            }
        });
        best
    }
}

/// The earlier of two events (the first on a tie).
#[inline]
pub(super) fn earlier(a: Event, b: Event) -> Event {
    if b.t < a.t {
        b
    } else {
        a
    }
}

/// Pair time of a grain (at now, state `gi`) with neighbour `j`: kept in `best` if earlier.
#[inline]
fn pair_candidate(
    p: &Params,
    grains: &GrainSet,
    scratch: &Schedule,
    now: f64,
    gi: &Grain,
    j: GrainId,
    best: &mut Event,
) {
    let gj = &grains.grains[j];
    if gj.asleep {
        // Sleepers hold no queue entry: nothing to offer. Only a contact before the
        // grain's best candidate matters, and a short horizon rejects most sleepers
        // without solving their quartic.
        let horizon = scratch.t_next_sync.min(best.t) - now;
        if let Some(tau) = p.contacts.sleeper_time(gi, gj, horizon) {
            if now + tau < best.t {
                *best = pair_event(now + tau, j, scratch.count[j]);
            }
        }
        return;
    }
    let horizon = scratch.t_next_sync.min(best.t) - now;
    let Some(tau) = PairApproach::extrapolated(&p.contacts, now, gi, gj).time(horizon) else {
        return;
    };
    let t = now + tau;
    if t < best.t {
        *best = pair_event(t, j, scratch.count[j]);
    }
}

fn pair_event(t: f64, partner: GrainId, partner_count: u32) -> Event {
    Event {
        t,
        kind: EventKind::Pair {
            partner: partner as u32,
            partner_count,
        },
    }
}
