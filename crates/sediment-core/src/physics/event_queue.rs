//! The scheduler: each grain's next event in a tournament tree keyed by time.
//!
//! Owns one entry per grain (its earliest predicted event) and a complete 4-ary tree of
//! winners, so peeking is O(1) and changing one grain's entry is O(log N). Lazy
//! invalidation lives in the entries: a pair entry records its partner's event counter, and
//! is stale when that counter has moved on. Ties in time go to the lower grain id, so the
//! order is deterministic. It does not predict events (see [`crate::simulation`]).

#[cfg(doc)]
use crate::physics::event::Contact;
use crate::physics::grain::GrainId;

/// What a grain's next event is: a [`Contact`] of the grain that owns the entry, in the
/// compact form an entry keeps (the variants are the contact's, the partner a `u32` with
/// its counter for lazy invalidation, so an [`Event`] stays 16 bytes), or a cell crossing.
/// The loop turns an entry into its [`Contact`] when it executes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// No event predicted.
    None,
    /// [`Contact::Pair`] (or [`Contact::Sleeper`], if the partner sleeps) with `partner`,
    /// valid while the partner's counter equals `partner_count`.
    Pair {
        /// The other grain.
        partner: u32,
        /// The partner's event counter when the event was predicted.
        partner_count: u32,
    },
    /// [`Contact::Plate`].
    Plate,
    /// [`Contact::TopWall`].
    TopWall,
    /// Leaving the current cell through the given face: bookkeeping, not a contact.
    Crossing(Face),
}

/// A face of a cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    /// x increases.
    Right,
    /// x decreases.
    Left,
    /// y increases.
    Up,
    /// y decreases.
    Down,
}

/// A predicted event: its absolute time (t0) and kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Event {
    /// When it happens.
    pub t: f64,
    /// What happens.
    pub kind: EventKind,
}

impl Event {
    /// The "nothing predicted" entry.
    pub const NONE: Event = Event {
        t: f64::INFINITY,
        kind: EventKind::None,
    };
}

/// A tree node: the earliest time below it and its grain.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Node {
    t: f64,
    i: u32,
}

/// One entry per grain and the tree of minima over them.
///
/// The tree is 4-ary: each internal node holds the winner (time and id) of its four
/// children, which sit together in one 64-byte group. Walking up from a leaf reads one
/// group per level, log₄ N levels (7 at N = 10 000), each a match of two pairs that run in
/// parallel and a final. Against the binary tree (14 levels, each depending on the last)
/// this made the N = 10 000 gas faster (docs/notes/gas-speed.md).
#[derive(Debug, Clone)]
pub struct EventQueue {
    events: Vec<Event>,
    /// Levels 1 (the root's children) to `depth` (the leaves, one per grain slot), level l
    /// at `groups[offset[l]..]`: node x of level l is `groups[offset[l] + x / 4][x % 4]`.
    groups: Vec<[Node; 4]>,
    offset: Vec<usize>,
    depth: usize,
    root: Node,
}

impl EventQueue {
    /// Queue for `n` grains, all with no event.
    pub fn new(n: usize) -> Self {
        let last = n.saturating_sub(1) as u32;
        let mut depth = 1;
        while 4usize.pow(depth as u32) < n {
            depth += 1;
        }
        let mut offset = vec![0; depth + 1];
        for l in 2..=depth {
            offset[l] = offset[l - 1] + 4usize.pow(l as u32 - 2);
        }
        let total = offset[depth] + 4usize.pow(depth as u32 - 1);
        let empty = Node {
            t: f64::INFINITY,
            i: last,
        };
        let mut q = EventQueue {
            events: vec![Event::NONE; n],
            groups: vec![[empty; 4]; total],
            offset,
            depth,
            root: empty,
        };
        for i in 0..n {
            q.set_deferred(i, Event::NONE);
        }
        q.rebuild_tree();
        q
    }

    /// The entry of grain `i`.
    #[inline]
    pub fn get(&self, i: GrainId) -> Event {
        self.events[i]
    }

    /// Sets grain `i`'s entry without updating the tree (call `rebuild_tree` after a batch).
    #[inline]
    pub fn set_deferred(&mut self, i: GrainId, e: Event) {
        self.events[i] = e;
        self.groups[self.offset[self.depth] + i / 4][i % 4] = Node {
            t: e.t,
            i: i as u32,
        };
    }

    /// Sets grain `i`'s entry and restores the tree.
    ///
    /// Re-plays every match on the path from `i`'s leaf to the root, always all of them: a
    /// walk that stops as soon as nothing changes does fewer matches, but where it stops is
    /// data-dependent and mispredicted about once per call (cachegrind's branch simulation
    /// on the N = 2000 gas), which costs more than the matches it saves.
    #[inline]
    pub fn set(&mut self, i: GrainId, e: Event) {
        self.set_deferred(i, e);
        let mut x = i;
        for l in (2..=self.depth).rev() {
            let w = winner(&self.groups[self.offset[l] + x / 4]);
            x /= 4;
            self.groups[self.offset[l - 1] + x / 4][x % 4] = w;
        }
        self.root = winner(&self.groups[0]);
    }

    /// Recomputes every internal node, O(N).
    pub fn rebuild_tree(&mut self) {
        for l in (2..=self.depth).rev() {
            for g in 0..4usize.pow(l as u32 - 1) {
                let w = winner(&self.groups[self.offset[l] + g]);
                self.groups[self.offset[l - 1] + g / 4][g % 4] = w;
            }
        }
        self.root = winner(&self.groups[0]);
    }

    /// The grain with the earliest event and that event.
    #[inline]
    pub fn peek(&self) -> (GrainId, Event) {
        let i = self.root.i as usize;
        (i, self.events[i])
    }
}

/// Winner of four sibling nodes; ties go to the leftmost, whose subtree holds the lowest
/// ids, so ties in time go to the lower id without comparing ids.
#[inline]
fn winner(g: &[Node; 4]) -> Node {
    let left = if g[1].t < g[0].t { g[1] } else { g[0] };
    let right = if g[3].t < g[2].t { g[3] } else { g[2] };
    if right.t < left.t {
        right
    } else {
        left
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(t: f64) -> Event {
        Event {
            t,
            kind: EventKind::Plate,
        }
    }

    #[test]
    fn peek_always_returns_the_minimum() {
        // Sizes at and around the 4-ary tree's level boundaries, with partial leaf groups.
        for n in [1, 2, 4, 5, 16, 17, 37, 64, 65, 1000] {
            check_against_a_scan(n);
        }
    }

    #[test]
    fn an_empty_queue_peeks_an_infinite_entry() {
        let q = EventQueue::new(5);
        assert_eq!(q.peek().1, Event::NONE);
    }

    #[test]
    fn a_deferred_batch_is_ordered_after_rebuild() {
        let mut q = EventQueue::new(70);
        for i in 0..70 {
            q.set_deferred(i, at(((i * 37) % 70) as f64));
        }
        q.rebuild_tree();
        assert_eq!(q.peek().0, 0);
        q.set(0, at(100.0));
        // (i · 37) mod 70 = 1 first at i = 53.
        assert_eq!(q.peek(), (53, at(1.0)));
    }

    fn check_against_a_scan(n: usize) {
        let mut q = EventQueue::new(n);
        let mut times = vec![f64::INFINITY; n];
        let mut state = 12345u64;
        for _ in 0..2000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let i = (state >> 33) as usize % n;
            let t = ((state >> 11) % 1000) as f64;
            times[i] = t;
            q.set(i, at(t));
            let (best, e) = q.peek();
            let min = times.iter().cloned().fold(f64::INFINITY, f64::min);
            assert_eq!(e.t, min);
            let first = times.iter().position(|&x| x == min).unwrap();
            assert_eq!(best, first, "ties go to the lowest id");
        }
    }
}
