//! The bed surface: the packing-fraction profile of the grains over height and the height
//! where it falls to a fraction of its interior value.
//!
//! Owns the exact area of a disk between two heights (a difference of circular-segment
//! areas) and the surface estimate read off the profile. Pure functions of the grains at
//! one instant; [`crate::regimes`] calls them at every sample and for
//! [`crate::Simulation::regimes_now`]. It does not classify grains.
//!
//! **Profile.** The box [0, h] is cut into equal slabs no thicker than a tenth of the
//! smallest diameter; slab k holds φ_k = (area of all disks inside it) / (L Δz), exact up to
//! round-off (each disk contributes A(z_top) − A(z_bottom), with A(u) = r² acos(−u/r) +
//! u √(r² − u²) its area below the height u measured from its centre).
//!
//! **Interior value.** φ_int is the largest mean of φ over a window one mean diameter thick.
//! Averaging over a diameter removes the layering (a triangular packing oscillates between
//! 0.68 and 1 in thin slabs) and the maximum needs no prior guess of where the bed is; near
//! the plate the first layer is as dense as the interior, so it does not bias φ_int down.
//! **Surface.** y_s is the highest height where φ equals `fraction` × φ_int: the highest slab
//! with φ_k ≥ fraction · φ_int and linear interpolation between its centre and the next
//! one's. Scanning from the top makes dips inside the bed (between layers) irrelevant; a
//! grain in flight adds at most d/L (≈ 0.016 in the standard scene) to a slab, far below
//! φ_int/2 ≈ 0.4. An empty box has y_s = 0.

use crate::physics::flight::vertical_at;
use crate::physics::grain::GrainSet;
use std::f64::consts::PI;

/// Slab thickness as a fraction of the smallest diameter (the "≤ d/10").
pub const SLAB_PER_DIAMETER: f64 = 0.1;

/// Geometry of the packing-fraction profile: slabs of equal thickness over [0, h].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Slabs {
    /// Number of slabs.
    pub n: usize,
    /// Slab thickness Δz (l0), ≤ `SLAB_PER_DIAMETER` × the smallest diameter.
    pub dz: f64,
    /// Box width L (l0).
    pub width: f64,
    /// Window of the interior average, in slabs (one mean diameter).
    pub window: usize,
}

impl Slabs {
    /// Slabs over [0, `height`] no thicker than d_min/10, window one `d_mean`.
    pub fn new(width: f64, height: f64, d_min: f64, d_mean: f64) -> Self {
        let n = (height / (SLAB_PER_DIAMETER * d_min)).ceil().max(1.0) as usize;
        let dz = height / n as f64;
        let window = ((d_mean / dz).round() as usize).clamp(1, n);
        Slabs {
            n,
            dz,
            width,
            window,
        }
    }
}

/// Area of a disk of radius `r` below the height `u` above its centre (l0²).
#[inline]
pub fn area_below(r: f64, u: f64) -> f64 {
    if u <= -r {
        0.0
    } else if u >= r {
        PI * r * r
    } else {
        r * r * (-u / r).acos() + u * (r * r - u * u).sqrt()
    }
}

/// Area fraction φ_k of every slab with the grains at time `t` (positions advanced along
/// their parabolas, not changed), written into `phi` (resized to `slabs.n`).
pub fn area_fraction(grains: &GrainSet, t: f64, gravity: f64, slabs: Slabs, phi: &mut Vec<f64>) {
    phi.clear();
    phi.resize(slabs.n, 0.0);
    let dz = slabs.dz;
    let top = slabs.n - 1;
    for g in &grains.grains {
        let (y, _) = vertical_at(g, t, gravity);
        let r = g.radius;
        let lo = (((y - r) / dz).floor().max(0.0) as usize).min(top);
        let hi = (((y + r) / dz).floor().max(0.0) as usize).min(top);
        let mut below = 0.0;
        for (k, slot) in phi.iter_mut().enumerate().take(hi + 1).skip(lo) {
            let upper = if k == hi {
                PI * r * r
            } else {
                area_below(r, (k + 1) as f64 * dz - y)
            };
            *slot += upper - below;
            below = upper;
        }
    }
    let norm = 1.0 / (slabs.width * dz);
    for p in phi.iter_mut() {
        *p *= norm;
    }
}

/// Interior area fraction: the largest mean of `phi` over `window` consecutive slabs.
pub fn interior_fraction(phi: &[f64], window: usize) -> f64 {
    let w = window.clamp(1, phi.len().max(1));
    if phi.len() < w {
        return 0.0;
    }
    let mut sum: f64 = phi[..w].iter().sum();
    let mut best = sum;
    for k in w..phi.len() {
        sum += phi[k] - phi[k - w];
        best = best.max(sum);
    }
    best / w as f64
}

/// Height (l0) where `phi` falls to `fraction` × its interior value, scanning from the top
/// (see the module docs); 0 for an empty profile.
pub fn surface_height(phi: &[f64], slabs: Slabs, fraction: f64) -> f64 {
    let level = fraction * interior_fraction(phi, slabs.window);
    if level <= 0.0 {
        return 0.0;
    }
    let centre = |k: usize| (k as f64 + 0.5) * slabs.dz;
    match phi.iter().rposition(|&p| p >= level) {
        None => 0.0,
        Some(k) if k + 1 == phi.len() => centre(k),
        Some(k) => {
            let (a, b) = (phi[k], phi[k + 1]);
            centre(k) + (a - level) / (a - b) * slabs.dz
        }
    }
}

/// Bed surface y_s (l0) of `grains` at time `t`; `scratch` is reused between calls.
pub fn bed_surface(
    grains: &GrainSet,
    t: f64,
    gravity: f64,
    slabs: Slabs,
    fraction: f64,
    scratch: &mut Vec<f64>,
) -> f64 {
    area_fraction(grains, t, gravity, slabs, scratch);
    surface_height(scratch, slabs, fraction)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::grain::Grain;

    #[test]
    fn segment_area_is_the_integral_of_the_chord() {
        let r = 0.3;
        assert_eq!(area_below(r, -r), 0.0);
        assert!((area_below(r, 0.0) - 0.5 * PI * r * r).abs() < 1e-15);
        // Midpoint rule on the chord 2√(r² − u²).
        let (a, b, n) = (-0.1, 0.25, 100_000);
        let h = (b - a) / n as f64;
        let integral: f64 = (0..n)
            .map(|k| {
                let u: f64 = a + (k as f64 + 0.5) * h;
                2.0 * (r * r - u * u).sqrt() * h
            })
            .sum();
        assert!((area_below(r, b) - area_below(r, a) - integral).abs() < 1e-9);
    }

    #[test]
    fn profile_integrates_to_the_grains_area() {
        let grains = GrainSet {
            grains: vec![
                Grain::new(1.0, 0.25, 0.0, 0.0, 0.25, 0.0),
                Grain::new(3.0, 1.234, 0.0, 0.0, 0.3, 0.0),
            ],
        };
        let slabs = Slabs::new(8.0, 4.0, 0.5, 0.55);
        assert!(slabs.dz <= 0.05 + 1e-15);
        let mut phi = Vec::new();
        area_fraction(&grains, 0.0, 12.0, slabs, &mut phi);
        let area: f64 = phi.iter().sum::<f64>() * slabs.width * slabs.dz;
        let expected = PI * (0.25f64 * 0.25 + 0.3 * 0.3);
        assert!((area - expected).abs() < 1e-13, "{area} vs {expected}");
    }
}
