//! The quiescent-bed shortcut: which grains sleep, how a flying grain meets a sleeper, and
//! how sleepers wake.
//!
//! Part of [`super`]. A sleeper is frozen (v = 0, no gravity, no drag, no queue entry) and
//! is an immovable disk to the others. Grains fall asleep only at sync points (all grains
//! at one time); they wake mid-interval when an impact is hard enough, and at sync points
//! when a grain faster than the wake speed touches them. Momentum handed to the frozen bed is booked in
//! `MomentumLedger::bed_x`. The contact with a sleeper (its time and its bounce rule) is in
//! [`crate::collision`]; this module decides only whether a contact wakes the sleeper.

use super::Simulation;
use crate::physics::collision::{kinetic, min_image};
use crate::physics::event::Contact;
use crate::physics::flight::stream;
use crate::physics::grain::GrainId;
use crate::scenario::Stillness;

/// Cosine below which two contact normals of a grain with sleepers count as opposite
/// (more than 143° apart): squeezed between them rather than resting in a pocket.
const PINNED_COS: f64 = -0.8;

/// Speed (l0/t0) above which a grain on the plate meeting a sleeper beside or below it counts
/// as squeezed ([`Simulation::pinned`]): well above TC rattling (≈ g·t_c), far below
/// hopping; a grain merely rattling beside a sleeper is slower and leaves it asleep.
const PINNED_SPEED: f64 = 0.05;

impl Simulation {
    /// The stillness policy in force. Called only where grains may sleep (a sleeper
    /// exists or a sync point's sleep pass runs with the policy on).
    fn stillness(&self) -> &Stillness {
        self.params
            .sleep
            .stillness()
            .expect("sleepers exist only under the stillness policy")
    }

    /// Gap (l0) under which two surfaces count as touching.
    fn contact_gap(&self) -> f64 {
        self.stillness().contact_gap
    }

    /// At a sync point (all grains streamed to now, before the rebuild): sleepers touching a
    /// grain faster than the wake speed wake, then grains still for a whole window that touch
    /// the plate or a sleeper, rest on nothing awake and lie amid stillness fall asleep,
    /// from the plate up.
    pub(super) fn update_sleep(&mut self) {
        let Some(&rule) = self.params.sleep.stillness() else {
            return;
        };
        let wake = self.params.sleep.wake.speed;
        let wake2 = wake * wake;
        self.count_still_syncs();
        let (mut sleepers, mut moving, mut candidates) = (Vec::new(), Vec::new(), Vec::new());
        for (i, g) in self.state.grains.grains.iter().enumerate() {
            if g.asleep {
                sleepers.push(i);
                continue;
            }
            // Only a grain moving as fast as a waking impact wakes what it touches: a
            // woken grain settling its last gap must not wake the next, and so on through
            // the bed.
            if g.vx * g.vx + g.vy * g.vy > wake2 {
                moving.push(i);
            }
            if g.rest_syncs >= rule.window {
                candidates.push(i);
            }
        }
        if sleepers.len() < moving.len() {
            // The same sleepers wake either way; scan around the fewer (a saltating bed
            // has a few sleepers under many fast grains, and none costs no scan at all).
            self.wake_if_touched(&sleepers, wake2);
        } else {
            let mut woken = Vec::new();
            for i in moving {
                self.wake_touching(i, &mut woken);
            }
        }
        // From the plate up, so a still cluster freezes in one sync point: each grain sees
        // the sleepers below it that fell asleep in this pass. Only candidates are sorted:
        // the others cannot fall asleep in this pass, and where nothing is still (a
        // saltating bed) the pass costs one sweep over the grains.
        let y = |i: GrainId| self.state.grains.grains[i].y;
        candidates.sort_by(|&a, &b| y(a).total_cmp(&y(b)).then(a.cmp(&b)));
        for i in candidates {
            let g = &self.state.grains.grains[i];
            if !g.asleep
                && g.rest_syncs >= rule.window
                && self.supported(i)
                && self.rests_on_sleepers(i)
                && self.amid_stillness(i)
            {
                self.fall_asleep(i);
            }
        }
        let asleep = self.state.grains.grains.iter().filter(|g| g.asleep).count();
        self.state.counters.sleeper_syncs += asleep as u64;
    }

    /// An awake grain within the policy's `displacement` of its anchor (where its rest spell
    /// began) adds a sync point at rest; one beyond it starts a new spell anchored where it
    /// is now.
    fn count_still_syncs(&mut self) {
        let (width, limit) = (self.params.width, self.stillness().displacement);
        let anchors = &mut self.state.rest_anchors;
        if anchors.len() != self.state.grains.len() {
            // First use: every spell begins here.
            *anchors = self
                .state
                .grains
                .grains
                .iter()
                .map(|g| (g.x, g.y))
                .collect();
        }
        for (g, a) in self.state.grains.grains.iter_mut().zip(anchors.iter_mut()) {
            if g.asleep {
                continue;
            }
            let (dx, dy) = (min_image(g.x - a.0, width), g.y - a.1);
            if dx * dx + dy * dy <= limit * limit {
                g.rest_syncs = g.rest_syncs.saturating_add(1);
            } else {
                *a = (g.x, g.y);
                g.rest_syncs = 0;
            }
        }
    }

    /// True if nothing awake touches grain `i` from below (within `contact_gap`): the
    /// frozen region grows from the plate up, so a sleeper never rests on an awake grain,
    /// which the plate would bounce into it at the TC rate (the pinned case of
    /// [`Self::hit_sleeper`]; measured: without this rule a still bed under the
    /// stillness policy wakes and re-sleeps without end).
    fn rests_on_sleepers(&self, i: GrainId) -> bool {
        let mut awake_below = false;
        self.scratch.cells.for_each_neighbour(i, |j| {
            awake_below |= !self.state.grains.grains[j].asleep && self.rests_on(i, j);
        });
        !awake_below
    }

    /// True if every awake grain touching `i` (within `contact_gap`) has been at rest for a
    /// whole window. Why: a grain beside a moving one, frozen, becomes an immovable disk on
    /// which the moving grain, where it had lain on one that fell with it, chatters as on
    /// the plate (measured at parabolic u* = 0.1: 2.3× the events of an awake grain
    /// touching no sleeper; docs/notes/sleeping.md, *Sleeping amid stillness*).
    fn amid_stillness(&self, i: GrainId) -> bool {
        let (gap, window) = (self.contact_gap(), self.stillness().window);
        let mut still = true;
        self.scratch.cells.for_each_neighbour(i, |j| {
            let g = &self.state.grains.grains[j];
            still &= g.asleep || g.rest_syncs >= window || self.surface_gap(i, j) >= gap;
        });
        still
    }

    /// True if grain `i` touches the plate or a sleeper (within `contact_gap`).
    fn supported(&self, i: GrainId) -> bool {
        let gap = self.contact_gap();
        let g = &self.state.grains.grains[i];
        if g.y - g.radius < gap {
            return true;
        }
        let mut found = false;
        self.scratch.cells.for_each_neighbour(i, |j| {
            found |= self.state.grains.grains[j].asleep && self.surface_gap(i, j) < gap;
        });
        found
    }

    /// Gap between the surfaces of `i` and `j` at their own clocks' positions (l0).
    fn surface_gap(&self, i: GrainId, j: GrainId) -> f64 {
        let g = &self.state.grains.grains;
        crate::physics::collision::surface_gap(&g[i], &g[j], self.params.width)
    }

    fn fall_asleep(&mut self, i: GrainId) {
        let g = &mut self.state.grains.grains[i];
        self.state.ledger.bed_x -= g.vx;
        self.state.energy.bed -= kinetic(g.vx, g.vy);
        (g.vx, g.vy) = (0.0, 0.0);
        g.asleep = true;
        g.rest_syncs = 0;
        self.state.counters.falls_asleep += 1;
    }

    /// Wakes sleeper `j` at rest at the current time and appends it to `woken`, then also
    /// every sleeper resting on a grain it wakes, up the bed ([`Self::rests_on`]), so that, as when falling asleep
    /// ([`Self::rests_on_sleepers`]), no sleeper rests on an awake grain. Why: a sleeper
    /// left resting on a woken grain is the pinned case of [`Self::hit_sleeper`] one layer
    /// up. Measured on the parabolic bed that never fell asleep (u* = 0.05, seed 4,
    /// `examples/awake.rs`, now `sweep diagnose awake`): a grain driven round a cavity by
    /// the fluid woke the cavity's walls one level deep, and the woken column, squeezed
    /// between the plate and the sleepers still resting on it, rattled at up to 3·10⁷ events per t0 a grain until it
    /// slept again a t0 later, to be woken again (with the load woken: 10⁶ events per t0 in
    /// all).
    fn wake(&mut self, j: GrainId, woken: &mut Vec<GrainId>) {
        let mut next = woken.len();
        self.wake_one(j);
        woken.push(j);
        while next < woken.len() {
            let w = woken[next];
            next += 1;
            let mut above = Vec::new();
            self.scratch.cells.for_each_neighbour(w, |k| {
                if self.state.grains.grains[k].asleep && self.rests_on(k, w) {
                    above.push(k);
                }
            });
            for k in above {
                if self.state.grains.grains[k].asleep {
                    self.wake_one(k);
                    woken.push(k);
                }
            }
        }
    }

    /// True if grain `k` rests on grain `w`: they touch (within `contact_gap`) and `w`
    /// is the lower. The one definition of "below" for falling asleep and for waking.
    fn rests_on(&self, k: GrainId, w: GrainId) -> bool {
        let g = &self.state.grains.grains;
        k != w && g[w].y < g[k].y && self.surface_gap(k, w) < self.contact_gap()
    }

    /// Wakes sleeper `j` alone; its old queue entries go stale.
    fn wake_one(&mut self, j: GrainId) {
        let now = self.state.t_now;
        let g = &mut self.state.grains.grains[j];
        debug_assert!(g.asleep);
        g.asleep = false;
        g.t = now;
        g.rest_syncs = 0;
        self.scratch.sched.count[j] = self.scratch.sched.count[j].wrapping_add(1);
        self.state.counters.wakes += 1;
    }

    /// Wakes every sleeper of `sleepers` that an awake grain faster than √`wake2` touches
    /// (within `contact_gap`), and their load: what [`Self::wake_touching`] over
    /// those grains does.
    fn wake_if_touched(&mut self, sleepers: &[GrainId], wake2: f64) {
        let gap = self.contact_gap();
        let grains = &self.state.grains.grains;
        let touched: Vec<GrainId> = sleepers
            .iter()
            .copied()
            .filter(|&j| {
                let mut hit = false;
                self.scratch.cells.for_each_neighbour(j, |i| {
                    let g = &grains[i];
                    hit |= !g.asleep
                        && g.vx * g.vx + g.vy * g.vy > wake2
                        && self.surface_gap(i, j) < gap;
                });
                hit
            })
            .collect();
        let mut woken = Vec::new();
        for j in touched {
            if self.state.grains.grains[j].asleep {
                self.wake(j, &mut woken);
            }
        }
    }

    /// Wakes every sleeper touching grain `i` (no cascade sideways; the load above each
    /// wakes with it, [`Self::wake`]) and appends them to `woken`.
    fn wake_touching(&mut self, i: GrainId, woken: &mut Vec<GrainId>) {
        let gap = self.contact_gap();
        let mut touching = Vec::new();
        self.scratch.cells.for_each_neighbour(i, |j| {
            if self.state.grains.grains[j].asleep && self.surface_gap(i, j) < gap {
                touching.push(j);
            }
        });
        for j in touching {
            if self.state.grains.grains[j].asleep {
                self.wake(j, woken);
            }
        }
    }

    /// True if grain `i`, meeting sleeper `j` along the unit normal `n` (from `i` to `j`) at
    /// `closing` speed, is squeezed against it: it also touches (within `contact_gap`)
    /// the plate, with `j` above it or while still faster than [`PINNED_SPEED`], or another
    /// sleeper on the far side (normals within 37° of opposite, [`PINNED_COS`]).
    ///
    /// The plate reverses the whole velocity (v → −v), so it sends a grain straight back
    /// into any sleeper above it: the two contacts repeat along one path whose length is the
    /// gap (measured in the 30-layer stress scene: 3·10⁻¹¹ t0 a cycle at a gap of 10⁻¹⁶).
    /// Any path between the plate and a sleeper beside it retraces itself the same way, and
    /// with every contact inside t_c (elastic) a grain wedged there keeps its energy for
    /// ever (0.07–0.36 l0/t0 for 8 t0, measured by the deleted `examples/trapped.rs`, now
    /// the test `a_grain_thrown_up_…_sleeps_again` of `tests/sleep.rs`); a grain merely
    /// rattling beside a sleeper on the plate is slower than [`PINNED_SPEED`] and leaves it
    /// asleep.
    /// A fixed disk reflects only the normal component, so only a sleeper opposite traps the
    /// grain; in an ordinary pocket of the sleeping surface (normals about 60° apart) the
    /// reflections turn the grain out of it, and gravity and the TC bounce speed keep its bounces
    /// about t_c apart.
    fn pinned(&self, i: GrainId, j: GrainId, n: (f64, f64), closing: f64) -> bool {
        let gap = self.contact_gap();
        let g = &self.state.grains.grains[i];
        if g.y - g.radius < gap && (n.1 > 0.0 || closing > PINNED_SPEED) {
            return true;
        }
        let mut found = false;
        self.scratch.cells.for_each_neighbour(i, |k| {
            let gk = &self.state.grains.grains[k];
            if found || k == j || !gk.asleep || self.surface_gap(i, k) >= gap {
                return;
            }
            let dx = min_image(gk.x - g.x, self.params.width);
            let dy = gk.y - g.y;
            let d = (dx * dx + dy * dy).sqrt();
            found = (dx * n.0 + dy * n.1) / d < PINNED_COS;
        });
        found
    }

    /// Flying grain `i` meets sleeper `j`. A hard impact wakes `j` and the sleepers touching
    /// it and is an ordinary collision; a soft one bounces `i` off `j` as off a wall.
    pub(super) fn hit_sleeper(&mut self, i: GrainId, j: GrainId) {
        let now = self.state.t_now;
        self.state
            .observers
            .contact(&self.state.grains, Contact::Sleeper(i, j), now);
        let p = self.params;
        stream(&mut self.state.grains.grains[i], now, p.gravity);
        let (gi, gj) = (self.state.grains.grains[i], self.state.grains.grains[j]);
        let c = p.contacts.sleeper_contact(now, &gi, &gj);
        // A grain met by a sleeper less than t_c after its last collision, while it also
        // touches the plate or another sleeper on the far side, is pinned: the sleeper rests
        // on an awake grain, and bounced between two immovable surfaces whose gap cannot
        // open, the grain would meet them ever faster (a sleeper resting on a grain that was
        // woken beneath it). Waking the sleeper lets the gap open as in an awake bed.
        let pinned = || p.pinned_wake() && c.recent && self.pinned(i, j, c.normal, c.closing);
        if c.closing > p.sleep.wake.speed || pinned() {
            // The waker's rest spell restarts with the sleeper's: two still grains that
            // woke each other then come to rest together and freeze in one sync point,
            // instead of waking each other in turn for ever (measured on two grains side
            // by side on the plate, through the pinned rule).
            self.state.grains.grains[i].rest_syncs = 0;
            let mut woken = Vec::new();
            self.wake(j, &mut woken);
            self.wake_touching(j, &mut woken);
            self.pair_collision(i, j);
            // `j` first: the collision predicted it.
            for &k in &woken[1..] {
                self.predict(k);
            }
            return;
        }
        let g = &mut self.state.grains.grains[i];
        let out = p.contacts.sleeper_rule(now, g, &c);
        self.state.ledger.bed_x += out.impulse_x;
        self.state.energy.bed += out.d_energy;
        self.state.counters.sleeper_bounces += 1;
        self.state.counters.tc_elastic += out.tc_elastic as u64;
        self.after_change(i);
    }
}
