//! Initial configurations: a seeded, overlap-free bed on the plate, or a lattice gas.
//!
//! Owns the construction of the grains at t = 0 from the scenario and the seed. The bed is
//! built by sequential deposition: each grain (sizes shuffled from the seed, exactly
//! round(N × large_fraction) large) tries `DEPOSITION_TRIES` random x positions and settles at
//! the lowest height where it clears every grain already placed by a small gap. This packs
//! "fairly compactly" (a little looser than random close packing) and is overlap-free by
//! construction. N = layers × round(L / mean diameter).

use crate::grain::{Grain, GrainSet};
use crate::scenario::{InitialState, Scenario};
use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Candidate x positions per deposited grain; more packs denser and costs O(N²) each.
pub const DEPOSITION_TRIES: usize = 16;

/// Clearance left between deposited grains, as a fraction of the small diameter.
pub const DEPOSITION_GAP: f64 = 1e-3;

/// Builds the initial grains (valid scenario assumed).
pub fn initial_grains(s: &Scenario, rng: &mut ChaCha8Rng) -> GrainSet {
    match s.grains.init {
        InitialState::Bed { layers, speed } => deposit_bed(s, layers, speed, rng),
        InitialState::Lattice { n, speed } => lattice(s, n as usize, speed, rng),
        InitialState::Explicit { ref grains } => GrainSet {
            grains: grains
                .iter()
                .map(|e| Grain::new(e.x, e.y, e.vx, e.vy, 0.5 * e.d, 0.0))
                .collect(),
        },
    }
}

/// Number of grains a bed of `layers` layers holds in the scenario's box.
pub fn bed_size(s: &Scenario, layers: u32) -> usize {
    layers as usize * (s.domain.width / s.mean_diameter()).round().max(1.0) as usize
}

/// The radii a fresh initial state of the scenario has, sorted ascending: what a bed handed
/// on from another run must hold ([`crate::BedState`]). No RNG is drawn: the seed only
/// shuffles which grain gets which size.
pub fn initial_radii(s: &Scenario) -> Vec<f64> {
    let mut r = match s.grains.init {
        InitialState::Bed { layers, .. } => size_mix(s, bed_size(s, layers)),
        InitialState::Lattice { n, .. } => size_mix(s, n as usize),
        InitialState::Explicit { ref grains } => grains.iter().map(|e| 0.5 * e.d).collect(),
    };
    r.sort_by(f64::total_cmp);
    r
}

/// `n` radii, exactly round(n × large_fraction) large ones first.
fn size_mix(s: &Scenario, n: usize) -> Vec<f64> {
    let n_large = (n as f64 * s.grains.large_fraction).round() as usize;
    (0..n)
        .map(|k| {
            let d = if k < n_large {
                s.grains.d_large
            } else {
                s.grains.d_small
            };
            0.5 * d
        })
        .collect()
}

fn radii(s: &Scenario, n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut r = size_mix(s, n);
    r.shuffle(rng);
    r
}

fn deposit_bed(s: &Scenario, layers: u32, speed: f64, rng: &mut ChaCha8Rng) -> GrainSet {
    let l = s.domain.width;
    let gap = DEPOSITION_GAP * s.grains.d_small;
    let radii = radii(s, bed_size(s, layers), rng);
    let mut grains: Vec<Grain> = Vec::with_capacity(radii.len());
    for r in radii {
        let (mut best_x, mut best_y) = (0.0, f64::INFINITY);
        for _ in 0..DEPOSITION_TRIES {
            let x = rng.random::<f64>() * l;
            let y = rest_height(&grains, x, r, gap, l);
            if y < best_y {
                (best_x, best_y) = (x, y);
            }
        }
        grains.push(Grain::new(
            best_x,
            best_y,
            speed * (2.0 * rng.random::<f64>() - 1.0),
            speed * (2.0 * rng.random::<f64>() - 1.0),
            r,
            0.0,
        ));
    }
    GrainSet { grains }
}

/// Lowest height at which a disk of radius `r` at `x` clears the plate and every grain.
fn rest_height(grains: &[Grain], x: f64, r: f64, gap: f64, l: f64) -> f64 {
    let mut y = r + gap;
    for g in grains {
        let mut dx = (g.x - x).abs();
        if dx > 0.5 * l {
            dx = l - dx;
        }
        let s = r + g.radius + gap;
        if dx < s {
            y = y.max(g.y + (s * s - dx * dx).sqrt());
        }
    }
    y
}

fn lattice(s: &Scenario, n: usize, speed: f64, rng: &mut ChaCha8Rng) -> GrainSet {
    let (l, h) = (s.domain.width, s.domain.height);
    let radii = radii(s, n, rng);
    let dmax = s.max_diameter();
    let usable = h - dmax;
    let spacing = (l * usable / n as f64).sqrt();
    let nx = ((l / spacing).floor() as usize).max(1);
    let ny = n.div_ceil(nx);
    let (sx, sy) = (l / nx as f64, usable / ny as f64);
    let mut grains: Vec<Grain> = (0..n)
        .map(|k| {
            Grain::new(
                (k % nx) as f64 * sx + 0.5 * sx,
                0.5 * dmax + ((k / nx) as f64 + 0.5) * sy,
                speed * (2.0 * rng.random::<f64>() - 1.0),
                speed * (2.0 * rng.random::<f64>() - 1.0),
                radii[k],
                0.0,
            )
        })
        .collect();
    let (mx, my) = grains
        .iter()
        .fold((0.0, 0.0), |(a, b), g| (a + g.vx, b + g.vy));
    for g in &mut grains {
        g.vx -= mx / n as f64;
        g.vy -= my / n as f64;
    }
    GrainSet { grains }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn min_gap(set: &GrainSet, l: f64) -> f64 {
        let g = &set.grains;
        let mut worst = f64::INFINITY;
        for i in 0..g.len() {
            for j in i + 1..g.len() {
                let mut dx = (g[i].x - g[j].x).abs();
                if dx > 0.5 * l {
                    dx = l - dx;
                }
                let dy = g[i].y - g[j].y;
                worst = worst.min((dx * dx + dy * dy).sqrt() - g[i].radius - g[j].radius);
            }
        }
        worst
    }

    #[test]
    fn bed_is_seeded_overlap_free_and_inside_the_box() {
        let s = Scenario::default();
        let a = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(7));
        let b = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(7));
        let c = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(8));
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_eq!(a.len(), bed_size(&s, 6));
        assert!(min_gap(&a, s.domain.width) > 0.0);
        for g in &a.grains {
            assert!(g.y >= g.radius && g.y <= s.domain.height - g.radius);
            assert!((0.0..s.domain.width).contains(&g.x));
        }
        let n_large = a.grains.iter().filter(|g| g.radius == 0.3).count();
        assert_eq!(n_large, (a.len() as f64 * 0.2).round() as usize);
        // Six layers of ~0.5 diameters: compact means the top is well below 2× that.
        let top = a.grains.iter().map(|g| g.y).fold(0.0, f64::max);
        assert!(top < 6.0 * 0.52 * 1.3, "bed top at {top}");
    }

    #[test]
    fn initial_radii_are_the_fresh_states_radii_for_every_seed() {
        let mut s = Scenario::default();
        for seed in [1, 2] {
            let mut a: Vec<f64> = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(seed))
                .grains
                .iter()
                .map(|g| g.radius)
                .collect();
            a.sort_by(f64::total_cmp);
            assert_eq!(a, initial_radii(&s));
        }
        s.grains.init = InitialState::Lattice { n: 10, speed: 0.0 };
        assert_eq!(
            initial_radii(&s),
            [[0.25; 8].as_slice(), &[0.3; 2]].concat()
        );
    }

    #[test]
    fn lattice_is_overlap_free() {
        let mut s = Scenario::default();
        s.grains.large_fraction = 0.0;
        s.grains.d_small = 1.0;
        s.domain.width = 40.0;
        s.domain.height = 40.0;
        s.grains.init = InitialState::Lattice {
            n: 1000,
            speed: 1.0,
        };
        let a = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(1));
        assert_eq!(a.len(), 1000);
        assert!(min_gap(&a, 40.0) > 0.0);
        assert!(a.momentum_x().abs() < 1e-12);
    }
}
