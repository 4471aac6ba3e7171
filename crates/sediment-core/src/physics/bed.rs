//! Initial configurations: a seeded, overlap-free bed on the plate, or a lattice gas.
//!
//! Owns the construction of the grains at t = 0 from a [`BedSpec`] and the seed. The bed is
//! built by sequential deposition: each grain (sizes shuffled from the seed, exactly
//! round(N × large_fraction) large) tries `DEPOSITION_TRIES` random x positions and settles at
//! the lowest height where it clears every grain already placed by a small gap. This packs
//! "fairly compactly" (a little looser than random close packing) and is overlap-free by
//! construction. It does not read a scenario: the spec is resolved from one in
//! `simulation/params.rs` (a bed's N = layers × round(L / mean diameter) is the scenario's
//! `Scenario::bed_size`).

use crate::physics::grain::{Grain, GrainSet};
use rand::seq::SliceRandom;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Candidate x positions per deposited grain; more packs denser and costs O(N²) each.
pub const DEPOSITION_TRIES: usize = 16;

/// Clearance left between deposited grains, as a fraction of the small diameter.
pub const DEPOSITION_GAP: f64 = 1e-3;

/// What an initial state is built from: the box, the two grain sizes and their mix, and
/// the layout. Lengths in l0, speeds in l0/t0.
#[derive(Debug, Clone, PartialEq)]
pub struct BedSpec {
    /// Box width L, periodic.
    pub width: f64,
    /// Box height h.
    pub height: f64,
    /// Diameter of the small grains.
    pub d_small: f64,
    /// Diameter of the large grains.
    pub d_large: f64,
    /// Fraction of the grains that are large, in [0, 1].
    pub large_fraction: f64,
    /// Largest diameter present: a lattice leaves room for it at the walls.
    pub max_diameter: f64,
    /// Where the grains are put.
    pub layout: Layout,
}

/// Where the grains of an initial state are put.
#[derive(Debug, Clone, PartialEq)]
pub enum Layout {
    /// `n` grains deposited on the plate one by one, each velocity component uniform in
    /// ±`speed`.
    Deposit {
        /// Number of grains.
        n: usize,
        /// Bound of each velocity component.
        speed: f64,
    },
    /// `n` grains on a lattice over the whole box, velocity components uniform in ±`speed`
    /// and then the mean removed.
    Lattice {
        /// Number of grains.
        n: usize,
        /// Bound of each velocity component.
        speed: f64,
    },
    /// These grains, as they are.
    Given(Vec<Grain>),
}

/// Builds the initial grains (a spec resolved from a valid scenario assumed).
pub fn initial_grains(spec: &BedSpec, rng: &mut ChaCha8Rng) -> GrainSet {
    match spec.layout {
        Layout::Deposit { n, speed } => deposit_bed(spec, n, speed, rng),
        Layout::Lattice { n, speed } => lattice(spec, n, speed, rng),
        Layout::Given(ref grains) => GrainSet {
            grains: grains.clone(),
        },
    }
}

/// The radii a fresh initial state of the spec has, sorted ascending: what a bed handed
/// on from another run must hold ([`crate::BedState`]). No RNG is drawn: the seed only
/// shuffles which grain gets which size.
pub fn initial_radii(spec: &BedSpec) -> Vec<f64> {
    let mut r = match spec.layout {
        Layout::Deposit { n, .. } | Layout::Lattice { n, .. } => size_mix(spec, n),
        Layout::Given(ref grains) => grains.iter().map(|g| g.radius).collect(),
    };
    r.sort_by(f64::total_cmp);
    r
}

/// `n` radii, exactly round(n × large_fraction) large ones first.
fn size_mix(spec: &BedSpec, n: usize) -> Vec<f64> {
    let n_large = (n as f64 * spec.large_fraction).round() as usize;
    (0..n)
        .map(|k| {
            let d = if k < n_large {
                spec.d_large
            } else {
                spec.d_small
            };
            0.5 * d
        })
        .collect()
}

fn radii(spec: &BedSpec, n: usize, rng: &mut ChaCha8Rng) -> Vec<f64> {
    let mut r = size_mix(spec, n);
    r.shuffle(rng);
    r
}

fn deposit_bed(spec: &BedSpec, n: usize, speed: f64, rng: &mut ChaCha8Rng) -> GrainSet {
    let l = spec.width;
    let gap = DEPOSITION_GAP * spec.d_small;
    let radii = radii(spec, n, rng);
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

fn lattice(spec: &BedSpec, n: usize, speed: f64, rng: &mut ChaCha8Rng) -> GrainSet {
    let (l, h) = (spec.width, spec.height);
    let radii = radii(spec, n, rng);
    let dmax = spec.max_diameter;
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

    /// docs/model.md's standard scene: six layers of 62 grains in the 32 × 16 box.
    fn standard() -> BedSpec {
        BedSpec {
            width: 32.0,
            height: 16.0,
            d_small: 0.5,
            d_large: 0.6,
            large_fraction: 0.2,
            max_diameter: 0.6,
            layout: Layout::Deposit {
                n: 372,
                speed: 0.01,
            },
        }
    }

    #[test]
    fn bed_is_seeded_overlap_free_and_inside_the_box() {
        let s = standard();
        let a = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(7));
        let b = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(7));
        let c = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(8));
        assert_eq!(a, b);
        assert_ne!(a, c);
        assert_eq!(a.len(), 372);
        assert!(min_gap(&a, s.width) > 0.0);
        for g in &a.grains {
            assert!(g.y >= g.radius && g.y <= s.height - g.radius);
            assert!((0.0..s.width).contains(&g.x));
        }
        let n_large = a.grains.iter().filter(|g| g.radius == 0.3).count();
        assert_eq!(n_large, (a.len() as f64 * 0.2).round() as usize);
        // Six layers of ~0.5 diameters: compact means the top is well below 2× that.
        let top = a.grains.iter().map(|g| g.y).fold(0.0, f64::max);
        assert!(top < 6.0 * 0.52 * 1.3, "bed top at {top}");
    }

    #[test]
    fn initial_radii_are_the_fresh_states_radii_for_every_seed() {
        let mut s = standard();
        for seed in [1, 2] {
            let mut a: Vec<f64> = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(seed))
                .grains
                .iter()
                .map(|g| g.radius)
                .collect();
            a.sort_by(f64::total_cmp);
            assert_eq!(a, initial_radii(&s));
        }
        s.layout = Layout::Lattice { n: 10, speed: 0.0 };
        assert_eq!(
            initial_radii(&s),
            [[0.25; 8].as_slice(), &[0.3; 2]].concat()
        );
    }

    #[test]
    fn lattice_is_overlap_free() {
        let s = BedSpec {
            width: 40.0,
            height: 40.0,
            d_small: 1.0,
            large_fraction: 0.0,
            max_diameter: 1.0,
            layout: Layout::Lattice {
                n: 1000,
                speed: 1.0,
            },
            ..standard()
        };
        let a = initial_grains(&s, &mut ChaCha8Rng::seed_from_u64(1));
        assert_eq!(a.len(), 1000);
        assert!(min_gap(&a, 40.0) > 0.0);
        assert!(a.momentum_x().abs() < 1e-12);
    }
}
