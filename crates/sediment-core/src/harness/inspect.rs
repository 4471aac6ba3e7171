//! Read-only diagnostics of a running simulation, for tests, stress runs and benchmarks
//! (behind the `harness` feature, with [`crate::stress`] and [`crate::perf`]: the methods
//! it adds to [`Simulation`] are not the engine's API).
//!
//! Owns the checks that are too costly for the event loop itself: the largest overlap, the
//! total energy, and the engine's next *physical* event (so it can be compared with a brute
//! force search over every pair and wall). It reads the simulation through its public API
//! only and changes nothing; to look at the loop's own events, pass an
//! [`crate::EventHandler`] to [`Simulation::step_with`].

use crate::physics::collision::min_image;
use crate::physics::event::Contact;
use crate::physics::flight::vertical_at;
use crate::simulation::Simulation;

impl Simulation {
    /// Largest overlap of any pair at the current time, as a fraction of the pair's contact
    /// distance (0 if none overlap). O(N²): for tests.
    pub fn max_overlap(&self) -> f64 {
        let t = self.time();
        let g = &self.grains().grains;
        let (l, gravity) = (self.scenario().domain.width, self.scenario().gravity);
        let mut worst: f64 = 0.0;
        for i in 0..g.len() {
            let (yi, _) = vertical_at(&g[i], t, gravity);
            let xi = g[i].x + g[i].vx * (t - g[i].t);
            for j in i + 1..g.len() {
                let (yj, _) = vertical_at(&g[j], t, gravity);
                let xj = g[j].x + g[j].vx * (t - g[j].t);
                let dx = min_image((xj - xi).rem_euclid(l), l);
                let sigma = g[i].radius + g[j].radius;
                let d = (dx * dx + (yj - yi) * (yj - yi)).sqrt();
                worst = worst.max((sigma - d) / sigma);
            }
        }
        worst
    }

    /// Total kinetic energy Σ v²/2 plus potential energy Σ g y at the current time.
    pub fn total_energy(&self) -> f64 {
        let t = self.time();
        let gravity = self.scenario().gravity;
        self.grains()
            .grains
            .iter()
            .map(|g| {
                let (y, vy) = vertical_at(g, t, gravity);
                0.5 * (g.vx * g.vx + vy * vy) + gravity * y
            })
            .sum()
    }

    /// The brute-force next contact from the current state: every pair (nearest image) and
    /// every wall, O(N²).
    pub fn brute_force_next_event(&self) -> Option<(f64, Contact)> {
        let t = self.time();
        let s = self.scenario();
        let (l, h, gravity) = (s.domain.width, s.domain.height, s.gravity);
        let g = &self.grains().grains;
        let state: Vec<(f64, f64, f64, f64, f64)> = g
            .iter()
            .map(|gr| {
                let (y, vy) = vertical_at(gr, t, gravity);
                (gr.x + gr.vx * (t - gr.t), y, gr.vx, vy, gr.radius)
            })
            .collect();
        let mut best: Option<(f64, Contact)> = None;
        let mut consider = |tau: Option<f64>, e: Contact| {
            if let Some(tau) = tau {
                if best.is_none_or(|(bt, _)| t + tau < bt) {
                    best = Some((t + tau, e));
                }
            }
        };
        for (i, &(x, y, vx, vy, r)) in state.iter().enumerate() {
            consider(
                crate::physics::flight::fall_time(y, vy, gravity, r),
                Contact::Plate(i),
            );
            consider(
                crate::physics::flight::rise_time(y, vy, gravity, h - r),
                Contact::TopWall(i),
            );
            for (j, &(xj, yj, vxj, vyj, rj)) in state.iter().enumerate().skip(i + 1) {
                let dx = min_image((xj - x).rem_euclid(l), l);
                let v_scale = vx.abs() + vy.abs() + vxj.abs() + vyj.abs();
                let tau = crate::physics::flight::pair_contact_time(
                    dx,
                    yj - y,
                    vxj - vx,
                    vyj - vy,
                    r + rj,
                    v_scale,
                    f64::INFINITY,
                );
                consider(tau, Contact::between(i, j, g[i].asleep, g[j].asleep));
            }
        }
        best
    }
}
