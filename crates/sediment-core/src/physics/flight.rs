//! Free flight under gravity and the contact-time roots that follow from it.
//!
//! Owns the exact parabolic streaming of a grain and the quadratic roots for pair contacts
//! (relative motion is a straight line because both grains feel the same gravity) and for
//! reaching a horizontal level (plate, surface, cell rows), and the quartic root of a
//! flying grain against a sleeping (immovable) one. A sleeper does not fall: streaming it
//! only moves its clock. It does not decide which roots become events.
//!
//! Round-off robustness follows the "stable algorithm" of Bannerman et al. (Comp. Part. Mech.
//! 2014): a root is never negative; a pair or a level found already overlapped while still
//! approaching has its contact *now* (τ = 0); one overlapped but receding has none.

use crate::physics::grain::Grain;
use crate::physics::roots::Poly;

/// Moves a grain along its exact parabola to time `t` (≥ its own time); a sleeper stays put.
#[inline]
pub fn stream(g: &mut Grain, t: f64, gravity: f64) {
    let gravity = if g.asleep { 0.0 } else { gravity };
    let dt = t - g.t;
    if dt != 0.0 {
        g.x += g.vx * dt;
        g.y += (g.vy - 0.5 * gravity * dt) * dt;
        g.vy -= gravity * dt;
        g.t = t;
    }
}

/// Height and vertical velocity of a grain at time `t`, without changing it.
#[inline]
pub fn vertical_at(g: &Grain, t: f64, gravity: f64) -> (f64, f64) {
    let gravity = if g.asleep { 0.0 } else { gravity };
    let dt = t - g.t;
    (g.y + (g.vy - 0.5 * gravity * dt) * dt, g.vy - gravity * dt)
}

/// Normal closing speeds below this many ulps of the grains' speeds cannot be reversed by a
/// collision in floating point (the change is lost when added to the velocities).
pub const UNRESOLVABLE_ULPS: f64 = 8.0;

/// Time until two disks at separation (dx, dy), relative velocity (dvx, dvy) = v2 − v1 and
/// contact distance `sigma` touch, or `None` if they never do or provably not before
/// `horizon`. Overlapped (or touching) and approaching gives `Some(0.0)`; receding or
/// tangent gives `None`. `v_scale` is the sum of the absolute velocity components of both
/// grains: touching pairs whose closing speed is below [`UNRESOLVABLE_ULPS`] ulps of it move
/// together as far as f64 can tell, and colliding them would change nothing and repeat
/// forever at the same instant, so they get `None`. A contact with τ ≥ c / 2|b| ≥
/// `horizon` (from √disc ≤ |b|) gives `None` without the square root: the engine needs no
/// time beyond the grain's best candidate or the next sync point, where every entry is
/// predicted afresh (pass `f64::INFINITY` for every contact).
#[inline]
pub fn pair_contact_time(
    dx: f64,
    dy: f64,
    dvx: f64,
    dvy: f64,
    sigma: f64,
    v_scale: f64,
    horizon: f64,
) -> Option<f64> {
    let b = dx * dvx + dy * dvy;
    if b >= 0.0 {
        return None;
    }
    let c = dx * dx + dy * dy - sigma * sigma;
    if c <= 0.0 {
        let resolvable = -b > UNRESOLVABLE_ULPS * f64::EPSILON * v_scale * sigma;
        return resolvable.then_some(0.0);
    }
    if c >= -2.0 * b * horizon {
        return None;
    }
    let vv = dvx * dvx + dvy * dvy;
    let disc = b * b - vv * c;
    if disc < 0.0 {
        return None;
    }
    // c / (−b + √disc) is the smaller root without the cancellation of (−b − √disc)/vv.
    Some(c / (disc.sqrt() - b))
}

/// Time until a flying grain touches an immovable disk (a sleeper), within `horizon`: the
/// first τ in [0, horizon] at which the gap closes, or `None`. (rx, ry) is the grain's
/// centre minus the sleeper's (nearest image), (vx, vy) its velocity, `sigma` the contact
/// distance. The relative motion is a parabola, so |r(τ)|² − σ² is a quartic; its first
/// fall to zero is found by conservative advancement, bracketing where that does not
/// converge ([`Poly::first_fall_to_zero`]). Overlapped and
/// approaching gives `Some(0.0)`; overlapped and receding looks for the return.
#[inline]
pub fn static_contact_time(
    rx: f64,
    ry: f64,
    vx: f64,
    vy: f64,
    gravity: f64,
    sigma: f64,
    horizon: f64,
) -> Option<f64> {
    let b = rx * vx + ry * vy;
    let c = rx * rx + ry * ry - sigma * sigma;
    if c <= 0.0 && b < 0.0 {
        return Some(0.0);
    }
    // Out of reach before the horizon: the common case, and no quartic needed.
    let reach = sigma + (vx.abs() + vy.abs()) * horizon + 0.5 * gravity * horizon * horizon;
    if c > 0.0 && rx * rx + ry * ry > reach * reach {
        return None;
    }
    let quartic = Poly {
        c: [
            c,
            2.0 * b,
            vx * vx + vy * vy - gravity * ry,
            -gravity * vy,
            0.25 * gravity * gravity,
        ],
    };
    quartic.first_fall_to_zero(0.0, horizon)
}

/// Time until a grain at height `y` moving up at `vy` under `gravity` rises to `level`
/// (≥ y up to round-off), or `None` if it turns back first.
#[inline]
pub fn rise_time(y: f64, vy: f64, gravity: f64, level: f64) -> Option<f64> {
    if vy <= 0.0 {
        return None;
    }
    let c = level - y;
    if c <= 0.0 {
        return Some(0.0);
    }
    let disc = vy * vy - 2.0 * gravity * c;
    if disc < 0.0 {
        return None;
    }
    Some(2.0 * c / (vy + disc.sqrt()))
}

/// Time until a grain at height `y` with vertical velocity `vy` falls to `level`
/// (≤ y up to round-off), or `None` if it never does (no gravity and not moving down).
#[inline]
pub fn fall_time(y: f64, vy: f64, gravity: f64, level: f64) -> Option<f64> {
    let c = y - level;
    if vy < 0.0 {
        if c <= 0.0 {
            return Some(0.0);
        }
        let s = (vy * vy + 2.0 * gravity * c).sqrt();
        return Some(2.0 * c / (s - vy));
    }
    if gravity <= 0.0 {
        return None;
    }
    // Moving up (or at rest): it comes down through `level` after the apex.
    let s = (vy * vy + 2.0 * gravity * c).max(0.0).sqrt();
    Some(((vy + s) / gravity).max(0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stream_follows_the_parabola() {
        let mut g = Grain {
            t_last_collision: 0.0,
            ..Grain::new(1.0, 2.0, 0.5, 3.0, 0.25, 1.0)
        };
        stream(&mut g, 1.5, 12.0);
        assert!((g.x - 1.25).abs() < 1e-15);
        assert!((g.y - (2.0 + 3.0 * 0.5 - 6.0 * 0.25)).abs() < 1e-14);
        assert!((g.vy - (3.0 - 6.0)).abs() < 1e-15);
    }

    #[test]
    fn head_on_pair_meets_at_the_gap_over_the_closing_speed() {
        let t = pair_contact_time(2.0, 0.0, -1.0, 0.0, 1.0, 1.0, f64::INFINITY).unwrap();
        assert!((t - 1.0).abs() < 1e-15);
    }

    #[test]
    fn a_contact_provably_beyond_the_horizon_is_not_solved() {
        // Head on, gap 1 at closing speed 1: contact at τ = 1.
        let at = |horizon| pair_contact_time(2.0, 0.0, -1.0, 0.0, 1.0, 1.0, horizon);
        assert_eq!(at(1.5), Some(1.0));
        assert_eq!(at(0.7), None, "c / 2|b| = 3/4 >= 0.7");
        // Between c / 2|b| and τ the root is still solved, and is beyond the horizon: the
        // caller's own comparison rejects it.
        assert_eq!(at(0.9), Some(1.0));
    }

    #[test]
    fn receding_or_missing_pairs_never_meet() {
        assert_eq!(
            pair_contact_time(2.0, 0.0, 1.0, 0.0, 1.0, 1.0, f64::INFINITY),
            None
        );
        assert_eq!(
            pair_contact_time(2.0, 5.0, -1.0, 0.0, 1.0, 1.0, f64::INFINITY),
            None
        );
        // Overlapped but receding: ignored.
        assert_eq!(
            pair_contact_time(0.9, 0.0, 0.1, 0.0, 1.0, 1.0, f64::INFINITY),
            None
        );
    }

    #[test]
    fn overlapped_approaching_pair_collides_now() {
        assert_eq!(
            pair_contact_time(0.999, 0.0, -0.1, 0.0, 1.0, 1.0, f64::INFINITY),
            Some(0.0)
        );
    }

    #[test]
    fn touching_pair_closing_below_round_off_is_left_alone() {
        // Two grains moving at 6 l0/t0 side by side, closing at 1e-16 l0/t0: a collision
        // could not change their velocities, so it must not be scheduled.
        assert_eq!(
            pair_contact_time(1.0, 0.0, -1e-16, 0.0, 1.0, 12.0, f64::INFINITY),
            None
        );
        assert_eq!(
            pair_contact_time(1.0, 0.0, -1e-10, 0.0, 1.0, 12.0, f64::INFINITY),
            Some(0.0)
        );
    }

    #[test]
    fn fall_and_rise_times_solve_the_parabola() {
        let g = 12.0;
        let t = fall_time(2.0, 1.0, g, 0.5).unwrap();
        let y = 2.0 + 1.0 * t - 0.5 * g * t * t;
        assert!((y - 0.5).abs() < 1e-12);
        let t = rise_time(0.5, 5.0, g, 1.0).unwrap();
        let y = 0.5 + 5.0 * t - 0.5 * g * t * t;
        assert!((y - 1.0).abs() < 1e-12);
        assert_eq!(rise_time(0.5, 1.0, g, 2.0), None);
    }

    #[test]
    fn roots_are_never_negative() {
        assert_eq!(fall_time(0.4999999, -1.0, 12.0, 0.5), Some(0.0));
        assert_eq!(rise_time(1.0000001, 1.0, 12.0, 1.0), Some(0.0));
        assert!(fall_time(0.4999999, 1.0, 12.0, 0.5).unwrap() > 0.0);
    }

    /// Gap to a static disk of a grain in free flight, by direct evaluation.
    fn gap(rx: f64, ry: f64, vx: f64, vy: f64, g: f64, sigma: f64, t: f64) -> f64 {
        let (x, y) = (rx + vx * t, ry + vy * t - 0.5 * g * t * t);
        (x * x + y * y).sqrt() - sigma
    }

    #[test]
    fn grain_dropped_onto_a_sleeper_lands_at_the_free_fall_time() {
        // Straight down from 1.5 above contact: τ = √(2·1.5/g).
        let t = static_contact_time(0.0, 2.0, 0.0, 0.0, 12.0, 0.5, 10.0).unwrap();
        assert!((t - (3.0f64 / 12.0).sqrt()).abs() < 1e-15);
        // Thrown up first: rises, turns, then falls onto it.
        let t = static_contact_time(0.0, 2.0, 0.0, 3.0, 12.0, 0.5, 10.0).unwrap();
        let expected = (3.0 + (9.0f64 + 2.0 * 12.0 * 1.5).sqrt()) / 12.0;
        assert!((t - expected).abs() < 1e-14, "{t} vs {expected}");
        // Beyond the horizon: nothing.
        assert_eq!(
            static_contact_time(0.0, 2.0, 0.0, 0.0, 12.0, 0.5, 0.1),
            None
        );
    }

    #[test]
    fn resting_grain_just_bounced_off_a_sleeper_comes_back_later() {
        // On top of the sleeper, leaving at a tiny speed: the return is at 2 v / g.
        let v = 12.0 * 1e-5;
        let t = static_contact_time(0.0, 0.5, 0.0, v, 12.0, 0.5, 1.0).unwrap();
        assert!(
            (t - 2.0 * v / 12.0).abs() < 1e-12 * t.max(1e-300) + 1e-18,
            "{t}"
        );
        // Overlapped by round-off and approaching: now.
        assert_eq!(
            static_contact_time(0.0, 0.5 - 1e-16, 0.0, -1e-3, 12.0, 0.5, 1.0),
            Some(0.0)
        );
    }

    #[test]
    fn static_contact_matches_dense_sampling_of_the_gap() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (g, sigma, horizon) = (12.0, 0.55, 0.4);
        let mut hits = 0;
        for _ in 0..5000 {
            let (rx, ry): (f64, f64) = (rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5));
            if (rx * rx + ry * ry).sqrt() <= sigma {
                continue;
            }
            let (vx, vy) = (rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            let got = static_contact_time(rx, ry, vx, vy, g, sigma, horizon);
            let steps = 20_000;
            let first = (1..=steps)
                .map(|k| horizon * k as f64 / steps as f64)
                .find(|&t| gap(rx, ry, vx, vy, g, sigma, t) <= 0.0);
            match (got, first) {
                (Some(t), Some(s)) => {
                    hits += 1;
                    assert!(
                        t <= s && s - t <= 2.0 * horizon / steps as f64,
                        "{t} vs {s}"
                    );
                    assert!(gap(rx, ry, vx, vy, g, sigma, t).abs() < 1e-12);
                }
                // A graze thinner than the sampling step is allowed to be found only here.
                (Some(t), None) => assert!(gap(rx, ry, vx, vy, g, sigma, t).abs() < 1e-9),
                (None, Some(s)) => panic!("missed contact at {s}: {rx} {ry} {vx} {vy}"),
                (None, None) => {}
            }
        }
        assert!(hits > 500, "only {hits} contacts sampled");
    }
}
