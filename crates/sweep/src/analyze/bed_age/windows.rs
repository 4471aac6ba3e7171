//! One window of bed age at one u*: each seed's means over its samples in the window, and
//! their mean and standard error over the seeds.
//!
//! φ, the packing fraction, is the grains' area over width × bed surface
//! (`final_state/radius`, `regimes/bed_surface`): every grain counts, the moving ones
//! too, so it is a bulk proxy of the bed's packing, not the packing of its resting part.

use super::MOVING;
use crate::analyze::stats;
use crate::store::{AgeSeries, BedAgeWindow};

/// One seed's means over a window.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SeedWindow {
    /// Mean sample time (t0).
    age: f64,
    /// Mean q.
    q: f64,
    /// Mean segregation index over its finite samples (NaN: none).
    segregation: f64,
    /// Mean φ over its finite samples (NaN: none).
    phi: f64,
}

/// The means of `s` over (lo, hi]; `None` where it has no q sample there (a run that
/// ended before the window).
fn seed_window(s: &AgeSeries, lo: f64, hi: f64) -> Option<SeedWindow> {
    let inside = |t: &f64| *t > lo && *t <= hi;
    let picked = |t: &[f64], v: &[f64]| -> Vec<f64> {
        t.iter()
            .zip(v)
            .filter(|(t, _)| inside(t))
            .map(|(_, v)| *v)
            .collect()
    };
    let q = picked(&s.t, &s.q);
    if q.is_empty() {
        return None;
    }
    let ages: Vec<f64> = s.t.iter().copied().filter(inside).collect();
    let phi: Vec<f64> = picked(&s.bed_t, &s.bed_surface)
        .into_iter()
        .map(|y| s.grain_area / (s.width * y))
        .collect();
    Some(SeedWindow {
        age: stats::mean(&ages),
        q: stats::mean(&q),
        segregation: stats::mean_finite(picked(&s.segregation_t, &s.segregation)),
        phi: stats::mean_finite(phi),
    })
}

/// The row of window (lo, hi] at `u_star` of `ensemble`, over the seeds' series: each
/// number the mean and standard error over the seeds of their window means (those with
/// samples there; for segregation and φ, those with a finite mean).
pub fn window_row(
    ensemble: &str,
    u_star: f64,
    lo: f64,
    hi: f64,
    seeds: &[&AgeSeries],
) -> BedAgeWindow {
    let per: Vec<SeedWindow> = seeds
        .iter()
        .filter_map(|s| seed_window(s, lo, hi))
        .collect();
    let over = |f: fn(&SeedWindow) -> f64| {
        let v: Vec<f64> = per.iter().map(f).filter(|v| v.is_finite()).collect();
        stats::mean_sem(&v)
    };
    let (q, segregation, phi) = (over(|w| w.q), over(|w| w.segregation), over(|w| w.phi));
    BedAgeWindow {
        ensemble: ensemble.to_string(),
        u_star,
        age_lo: lo,
        age_hi: hi,
        age_mean: stats::mean(&per.iter().map(|w| w.age).collect::<Vec<_>>()),
        n_seeds: per.len() as u64,
        n_moving: per.iter().filter(|w| w.q > MOVING).count() as u64,
        q_mean: q.mean,
        q_sem: q.sem,
        segregation_mean: segregation.mean,
        segregation_sem: segregation.sem,
        phi_mean: phi.mean,
        phi_sem: phi.sem,
    }
}
