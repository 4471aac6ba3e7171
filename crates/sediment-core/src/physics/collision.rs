//! Every contact of the model, each with its prediction and its velocity rule side by side
//! (DynamO's "local" pattern): grain–grain pairs, the plate, the surface and a sleeper, and
//! the TC model's choice of restitution that all of them share.
//!
//! Owns what happens *at* a contact: when it is due (from the exact flights of
//! [`crate::flight`], whose root solvers it calls) and how it changes the velocities, with
//! the impulse and energy each rule hands to the ledgers. It does not schedule events, wake
//! sleepers or decide which grains sleep (see [`crate::simulation`]).

use crate::physics::flight::{fall_time, pair_contact_time, rise_time, static_contact_time};
use crate::physics::grain::Grain;

/// Restitution coefficients in force for one collision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Restitution {
    /// Normal restitution r in [0, 1].
    pub normal: f64,
    /// Tangential restitution β in [−1, 1] (−1: smooth).
    pub tangential: f64,
}

impl Restitution {
    /// What the TC model uses: a fully elastic, smooth collision (energy conserved).
    pub const ELASTIC: Restitution = Restitution {
        normal: 1.0,
        tangential: -1.0,
    };
}

/// Applies docs/model.md's rule to velocities `v1`, `v2` for centres separated by (dx, dy) =
/// x2 − x1 (any length > 0):
///
/// v1' = v1 − (1+r)/2 (K·g12) K − (1+β)/2 (t·g12) t,  v2' = v2 + (same),
///
/// with K = (dx, dy)/|·|, t ⟂ K and g12 = v1 − v2. Returns the normal closing speed K·g12
/// before the collision (positive when approaching).
#[inline]
pub fn collide(v1: &mut [f64; 2], v2: &mut [f64; 2], dx: f64, dy: f64, e: Restitution) -> f64 {
    let inv = 1.0 / (dx * dx + dy * dy).sqrt();
    let (kx, ky) = (dx * inv, dy * inv);
    let (gx, gy) = (v1[0] - v2[0], v1[1] - v2[1]);
    let kn = kx * gx + ky * gy;
    let an = 0.5 * (1.0 + e.normal) * kn;
    let mut jx = an * kx;
    let mut jy = an * ky;
    let ft = 0.5 * (1.0 + e.tangential);
    if ft != 0.0 {
        // t = (−ky, kx)
        let gt = -ky * gx + kx * gy;
        jx -= ft * gt * ky;
        jy += ft * gt * kx;
    }
    v1[0] -= jx;
    v1[1] -= jy;
    v2[0] += jx;
    v2[1] += jy;
    kn
}

/// Kinetic energy of a unit mass at velocity (vx, vy).
#[inline]
pub(crate) fn kinetic(vx: f64, vy: f64) -> f64 {
    0.5 * (vx * vx + vy * vy)
}

/// Gap between the surfaces of grains `a` and `b` at their stored positions (l0), through
/// the nearest periodic image in a box of width `l`; negative when they overlap.
#[inline]
pub fn surface_gap(a: &Grain, b: &Grain, l: f64) -> f64 {
    let dx = min_image(b.x - a.x, l);
    let dy = b.y - a.y;
    (dx * dx + dy * dy).sqrt() - a.radius - b.radius
}

/// Nearest periodic image of a horizontal separation in a box of width `l`.
#[inline]
pub(crate) fn min_image(dx: f64, l: f64) -> f64 {
    if dx > 0.5 * l {
        dx - l
    } else if dx < -0.5 * l {
        dx + l
    } else {
        dx
    }
}

/// The contact model of one run: restitution, the TC time, gravity and the box.
///
/// **TC model**: each grain remembers its last contact (walls and sleepers included); a
/// contact less than t_c after either grain's last one is elastic and smooth
/// ([`Restitution::ELASTIC`]). **Bounce speed**: a grain leaving an immovable surface
/// leaves at no less than it. Off the plate it is the TC bounce speed g·t_c, or a grain
/// resting on it would be found in contact again at the same instant forever (the bounce
/// then has period ≈ 2 t_c, the TC model's own time scale); off a sleeper it is
/// [`Self::bounce_speed`], never below g·t_c. **Velocity floor**
/// ([`Self::elastic_speed`], `collision.elastic_speed`, off by default, DynamO's ElasticV):
/// a contact closing slower than it is elastic too, so a resting contact's chatter runs at
/// the floor's speed rather than at g·t_c. Only [`Outcome::tc_elastic`] counts TC choices;
/// the floor is not counted. "Floor" names the velocity floor alone.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Contacts {
    /// Restitution of an ordinary (non-TC) collision.
    pub restitution: Restitution,
    /// TC time t_c (t0).
    pub t_c: f64,
    /// The velocity floor: normal closing speed (l0/t0) below which a contact is elastic
    /// (0: never).
    pub elastic_speed: f64,
    /// Least speed (l0/t0) at which a grain leaves a sleeper: the stillness policy's
    /// `bounce_speed`, raised to the TC bounce speed g·t_c where it is below
    /// ([`Contacts::with_bounce_speed`]).
    pub bounce_speed: f64,
    /// Gravity g (l0/t0²).
    pub gravity: f64,
    /// Box width L (l0), periodic in x.
    pub width: f64,
    /// Box height h (l0): the surface.
    pub height: f64,
}

/// What a rule handed to the ledgers.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Outcome {
    /// Horizontal impulse given to the grains from outside them (l0/t0; mass 1).
    pub impulse_x: f64,
    /// Change of the grains' kinetic energy.
    pub d_energy: f64,
    /// The TC model made the contact elastic.
    pub tc_elastic: bool,
}

/// Relative state of a pair at one instant, as the pair's contact time needs it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PairApproach {
    dx: f64,
    dy: f64,
    dvx: f64,
    dvy: f64,
    sigma: f64,
    v_scale: f64,
}

/// Sum of the absolute velocity components of grain `gi` and a partner moving at (vx, vy).
#[inline]
fn speed_scale(gi: &Grain, vx: f64, vy: f64) -> f64 {
    gi.vx.abs() + gi.vy.abs() + vx.abs() + vy.abs()
}

impl PairApproach {
    /// Grain `gi` at `now`, partner `gj` on an earlier clock of its own: the partner is
    /// carried along its parabola to `now` without being changed.
    #[inline]
    pub fn extrapolated(c: &Contacts, now: f64, gi: &Grain, gj: &Grain) -> Self {
        let dt = now - gj.t;
        let dx = min_image(gj.x + gj.vx * dt - gi.x, c.width);
        let dy = gj.y + (gj.vy - 0.5 * c.gravity * dt) * dt - gi.y;
        let dvy = gj.vy - c.gravity * dt - gi.vy;
        PairApproach {
            dx,
            dy,
            dvx: gj.vx - gi.vx,
            dvy,
            sigma: gi.radius + gj.radius,
            v_scale: speed_scale(gi, gj.vx, dvy + gi.vy),
        }
    }

    /// Both grains on the same clock.
    #[inline]
    pub fn simultaneous(c: &Contacts, gi: &Grain, gj: &Grain) -> Self {
        PairApproach {
            dx: min_image(gj.x - gi.x, c.width),
            dy: gj.y - gi.y,
            dvx: gj.vx - gi.vx,
            dvy: gj.vy - gi.vy,
            sigma: gi.radius + gj.radius,
            v_scale: speed_scale(gi, gj.vx, gj.vy),
        }
    }

    /// **Prediction**: time until the pair touches, if before `horizon`
    /// ([`pair_contact_time`]).
    #[inline]
    pub fn time(&self, horizon: f64) -> Option<f64> {
        pair_contact_time(
            self.dx,
            self.dy,
            self.dvx,
            self.dvy,
            self.sigma,
            self.v_scale,
            horizon,
        )
    }
}

impl Contacts {
    /// The TC model's choice for a contact at `now` of grains last in contact at the given
    /// instants: elastic (and so counted) if either was less than t_c ago.
    #[inline]
    pub fn tc_elastic(&self, now: f64, last_contacts: &[f64]) -> bool {
        last_contacts.iter().any(|&t| now - t < self.t_c)
    }

    /// Restitution in force for a contact the TC model did (`elastic`) or did not make
    /// elastic.
    #[inline]
    pub fn restitution(&self, elastic: bool) -> Restitution {
        if elastic {
            Restitution::ELASTIC
        } else {
            self.restitution
        }
    }

    /// The TC bounce speed (l0/t0): the least at which a grain leaves an immovable surface,
    /// g·t_c. The plate's bounce speed, and the least a sleeper's can be.
    #[inline]
    pub fn tc_bounce_speed(&self) -> f64 {
        self.gravity * self.t_c
    }

    /// These contacts with [`Self::bounce_speed`] set from the stillness policy's: never
    /// below the TC bounce speed, so a bounce off a sleeper needs one `max`, not two.
    pub fn with_bounce_speed(self, bounce_speed: f64) -> Self {
        let bounce_speed = bounce_speed.max(self.tc_bounce_speed());
        Contacts {
            bounce_speed,
            ..self
        }
    }

    // ----- grain–grain pair -----

    /// **Rule** of a pair contact at `now`, both grains streamed to `now`: docs/model.md's
    /// collision ([`collide`]) with the TC choice, if they approach (a pair found touching
    /// but receding is left alone: `None`); both TC clocks are stamped either way. Grain–grain
    /// collisions conserve momentum, so the outcome's impulse is 0.
    #[inline]
    pub fn pair_rule(&self, now: f64, a: &mut Grain, b: &mut Grain) -> Option<Outcome> {
        let (gi, gj) = (*a, *b);
        let dx = min_image(gj.x - gi.x, self.width);
        let dy = gj.y - gi.y;
        let dot = dx * (gj.vx - gi.vx) + dy * (gj.vy - gi.vy);
        a.t_last_collision = now;
        b.t_last_collision = now;
        let approaching = dot < 0.0;
        if !approaching {
            return None;
        }
        let tc = self.tc_elastic(now, &[gi.t_last_collision, gj.t_last_collision]);
        // At contact |d| = σ: the closing speed is −dot/σ.
        let slow = -dot < self.elastic_speed * (gi.radius + gj.radius);
        let (mut vi, mut vj) = ([gi.vx, gi.vy], [gj.vx, gj.vy]);
        collide(&mut vi, &mut vj, dx, dy, self.restitution(tc || slow));
        [a.vx, a.vy] = vi;
        [b.vx, b.vy] = vj;
        Some(Outcome {
            impulse_x: 0.0,
            d_energy: kinetic(vi[0], vi[1]) + kinetic(vj[0], vj[1])
                - kinetic(gi.vx, gi.vy)
                - kinetic(gj.vx, gj.vy),
            tc_elastic: tc,
        })
    }

    // ----- the plate (y = 0) -----

    /// **Prediction**: time until grain `g` (at its own clock) touches the plate.
    #[inline]
    pub fn plate_time(&self, g: &Grain) -> Option<f64> {
        fall_time(g.y, g.vy, self.gravity, g.radius)
    }

    /// **Rule** of the rough plate: the whole velocity reverses (v → −v), and a grain
    /// resting exactly on it (v_y = 0) leaves at the TC bounce speed g·t_c.
    #[inline]
    pub fn plate_rule(&self, g: &mut Grain) -> Outcome {
        let impulse_x = -2.0 * g.vx;
        let vy0 = g.vy;
        g.vx = -g.vx;
        g.vy = (-g.vy).max(self.tc_bounce_speed());
        Outcome {
            impulse_x,
            d_energy: 0.5 * (g.vy * g.vy - vy0 * vy0),
            tc_elastic: false,
        }
    }

    // ----- the surface (y = h) -----

    /// **Prediction**: time until grain `g` (at its own clock) touches the surface.
    #[inline]
    pub fn surface_time(&self, g: &Grain) -> Option<f64> {
        rise_time(g.y, g.vy, self.gravity, self.height - g.radius)
    }

    /// **Rule** of the smooth, elastic surface: v_y reverses.
    #[inline]
    pub fn surface_rule(&self, g: &mut Grain) {
        g.vy = -g.vy;
    }

    // ----- a sleeper (an immovable disk) -----

    /// **Prediction**: time until flying grain `gi` (at now) touches sleeper `gj`, up to
    /// `horizon` ([`static_contact_time`]: a quartic, since only `gi` falls).
    #[inline]
    pub fn sleeper_time(&self, gi: &Grain, gj: &Grain, horizon: f64) -> Option<f64> {
        static_contact_time(
            min_image(gi.x - gj.x, self.width),
            gi.y - gj.y,
            gi.vx,
            gi.vy,
            self.gravity,
            gi.radius + gj.radius,
            horizon,
        )
    }

    /// **Contact** of flying grain `gi` with sleeper `gj` at `now`: the unit normal from
    /// `gi` to `gj`, `gi`'s closing speed along it (positive when approaching) and the TC
    /// choice on `gi`'s own clock (its last contact was less than t_c ago), the sleeper
    /// having none. The sleeping code reads it to decide whether the contact wakes the
    /// sleeper; otherwise [`Self::sleeper_rule`] applies it.
    #[inline]
    pub fn sleeper_contact(&self, now: f64, gi: &Grain, gj: &Grain) -> SleeperContact {
        let dx = min_image(gj.x - gi.x, self.width);
        let dy = gj.y - gi.y;
        let inv = 1.0 / (dx * dx + dy * dy).sqrt();
        let (kx, ky) = (dx * inv, dy * inv);
        SleeperContact {
            normal: (kx, ky),
            closing: gi.vx * kx + gi.vy * ky,
            recent: self.tc_elastic(now, &[gi.t_last_collision]),
        }
    }

    /// **Rule** of a soft contact with a sleeper at `now`: grain `g` bounces off it as off a
    /// wall along the contact's normal, with the contact's TC choice, and leaves at no less
    /// than [`Self::bounce_speed`]. Its TC clock is stamped.
    #[inline]
    pub fn sleeper_rule(&self, now: f64, g: &mut Grain, c: &SleeperContact) -> Outcome {
        let (n, closing, tc) = (c.normal, c.closing, c.recent);
        let e = self.restitution(tc || (closing > 0.0 && closing < self.elastic_speed));
        let (kx, ky) = n;
        let rebound = if closing > 0.0 {
            e.normal * closing
        } else {
            -closing
        };
        let away = rebound.max(self.bounce_speed);
        let (tx, ty) = (-ky, kx);
        let tangential = (1.0 + e.tangential) * (g.vx * tx + g.vy * ty);
        let (vx0, e0) = (g.vx, kinetic(g.vx, g.vy));
        g.vx -= (closing + away) * kx + tangential * tx;
        g.vy -= (closing + away) * ky + tangential * ty;
        g.t_last_collision = now;
        Outcome {
            impulse_x: g.vx - vx0,
            d_energy: kinetic(g.vx, g.vy) - e0,
            tc_elastic: tc,
        }
    }
}

/// A flying grain meeting a sleeper (`Contacts::sleeper_contact`).
#[derive(Debug, Clone, Copy)]
pub struct SleeperContact {
    /// Unit normal from the grain to the sleeper.
    pub normal: (f64, f64),
    /// The grain's closing speed along it (l0/t0), positive when approaching.
    pub closing: f64,
    /// The TC choice: the grain's last contact was less than t_c ago.
    pub recent: bool,
}

/// Two distinct grains of one slice, mutably.
#[inline]
pub(crate) fn pair_mut(grains: &mut [Grain], i: usize, j: usize) -> (&mut Grain, &mut Grain) {
    debug_assert_ne!(i, j);
    if i < j {
        let (lo, hi) = grains.split_at_mut(j);
        (&mut lo[i], &mut hi[0])
    } else {
        let (lo, hi) = grains.split_at_mut(i);
        (&mut hi[0], &mut lo[j])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn energy(a: &[f64; 2], b: &[f64; 2]) -> f64 {
        0.5 * (a[0] * a[0] + a[1] * a[1] + b[0] * b[0] + b[1] * b[1])
    }

    /// The formula written out literally, for comparison.
    fn model_md(
        v1: [f64; 2],
        v2: [f64; 2],
        k: [f64; 2],
        r: f64,
        beta: f64,
    ) -> ([f64; 2], [f64; 2]) {
        let t = [-k[1], k[0]];
        let g = [v1[0] - v2[0], v1[1] - v2[1]];
        let kg = k[0] * g[0] + k[1] * g[1];
        let tg = t[0] * g[0] + t[1] * g[1];
        let d = |c: usize| (1.0 + r) / 2.0 * kg * k[c] + (1.0 + beta) / 2.0 * tg * t[c];
        ([v1[0] - d(0), v1[1] - d(1)], [v2[0] + d(0), v2[1] + d(1)])
    }

    #[test]
    fn rule_matches_model_md_formula() {
        let cases = [
            ([1.0, 0.3], [-0.5, 0.2], [0.6, 0.8], 0.4, -1.0),
            ([2.0, -1.0], [0.1, 0.7], [1.0, 0.0], 1.0, -1.0),
            ([0.3, 0.9], [-1.2, -0.4], [-0.28, 0.96], 0.0, 0.5),
            ([0.3, 0.9], [-1.2, -0.4], [0.8, -0.6], 0.7, 1.0),
        ];
        for (v1, v2, k, r, beta) in cases {
            let (e1, e2) = model_md(v1, v2, k, r, beta);
            let (mut a, mut b) = (v1, v2);
            collide(
                &mut a,
                &mut b,
                2.5 * k[0],
                2.5 * k[1],
                Restitution {
                    normal: r,
                    tangential: beta,
                },
            );
            for c in 0..2 {
                assert!((a[c] - e1[c]).abs() < 1e-14 && (b[c] - e2[c]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn momentum_is_conserved_to_round_off() {
        let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
        let p0 = [a[0] + b[0], a[1] + b[1]];
        collide(
            &mut a,
            &mut b,
            0.3,
            0.4,
            Restitution {
                normal: 0.4,
                tangential: 0.2,
            },
        );
        assert!((a[0] + b[0] - p0[0]).abs() < 1e-15);
        assert!((a[1] + b[1] - p0[1]).abs() < 1e-15);
    }

    #[test]
    fn elastic_smooth_collision_conserves_energy_to_round_off() {
        let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
        let e0 = energy(&a, &b);
        collide(&mut a, &mut b, 0.3, 0.4, Restitution::ELASTIC);
        assert!((energy(&a, &b) - e0).abs() < 1e-15 * e0.max(1.0) * 4.0);
    }

    #[test]
    fn inelastic_collision_loses_the_predicted_energy() {
        // ΔE = −(1 − r²)/4 (K·g12)² for two unit masses and smooth disks.
        for r in [0.0, 0.4, 0.9] {
            let (mut a, mut b) = ([1.3, -0.2], [-0.7, 0.9]);
            let e0 = energy(&a, &b);
            let kn = collide(
                &mut a,
                &mut b,
                0.6,
                0.8,
                Restitution {
                    normal: r,
                    tangential: -1.0,
                },
            );
            let expected = -(1.0 - r * r) / 4.0 * kn * kn;
            assert!((energy(&a, &b) - e0 - expected).abs() < 1e-14, "r = {r}");
        }
    }

    #[test]
    fn normal_relative_velocity_is_reversed_and_scaled_by_r() {
        let (mut a, mut b) = ([1.0, 0.0], [-1.0, 0.5]);
        let kn = collide(
            &mut a,
            &mut b,
            1.0,
            0.0,
            Restitution {
                normal: 0.4,
                tangential: -1.0,
            },
        );
        let after = a[0] - b[0];
        assert!((after + 0.4 * kn).abs() < 1e-15);
        assert!((a[1] - 0.0).abs() < 1e-15 && (b[1] - 0.5).abs() < 1e-15);
    }
}
