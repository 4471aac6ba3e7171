//! The flux splits across u*: per u*, statistics over seeds of the steady creep and
//! saltation fluxes (the contact-free flights' split and the hop split, each the same way),
//! the segregation index and the top-wall hits; and the two u* each split defines — the
//! saltation onset (q_saltation first equals q_creep) and the u* where 90 % of the flux
//! is saltation.
//!
//! Owns these statistics and the crossing rule. Mean and standard error per u* as for q
//! ([`super::aggregate`]): with n ≥ 2 seeds the seeds' scatter over √n, with one seed its
//! batch-means error; non-finite values (observer off, no steady state) are left out.
//!
//! **Crossings.** A crossing is the first u* (ascending) at which a difference d(u*)
//! (q_saltation − q_creep, or the saltation fraction − 0.9) goes from negative to ≥ 0,
//! interpolated linearly between the two grid points; it is NaN if d never does so inside
//! the grid, including when d ≥ 0 already at the smallest u* (the crossing then lies
//! below the grid). The value stored is the crossing of the ensemble means; its error is
//! the standard error of the crossings of each seed's own curve (seed index k at every
//! u*), NaN with fewer than two such crossings.

use super::stats;
use crate::store::{JobRecord, RegimesTable, SplitTable};

/// Saltation fraction at which "all" the flux counts as saltation.
pub const ALL_SALTATING_FRACTION: f64 = 0.9;

/// The regimes table of one ensemble from its points (u* ascending, records per u*).
pub fn table(points: &[(f64, Vec<&JobRecord>)]) -> RegimesTable {
    let mut t = RegimesTable {
        free: split(points, |r| {
            (
                (r.q_creep_sat, r.q_creep_sat_stderr),
                (r.q_saltation_sat, r.q_saltation_sat_stderr),
            )
        }),
        hop: split(points, |r| (r.hop_q_creep_sat, r.hop_q_saltation_sat)),
        ..RegimesTable::default()
    };
    for (_, rs) in points {
        let (m, s) = mean_sem(rs, |r| {
            (r.segregation_index_sat, r.segregation_index_sat_stderr)
        });
        t.segregation_mean.push(m);
        t.segregation_sem.push(s);
        t.top_hits_mean
            .push(stats::mean_finite(rs.iter().map(|r| r.top_hits_per_t0)));
    }
    t
}

/// One split across u*: `value` gives a job's steady (creep, saltation), each as (value,
/// batch-means error).
type SplitOf = fn(&JobRecord) -> ((f64, f64), (f64, f64));

fn split(points: &[(f64, Vec<&JobRecord>)], value: SplitOf) -> SplitTable {
    let mut t = SplitTable::default();
    for (_, rs) in points {
        let (m, s) = mean_sem(rs, |r| value(r).0);
        t.q_creep_mean.push(m);
        t.q_creep_sem.push(s);
        let (m, s) = mean_sem(rs, |r| value(r).1);
        t.q_saltation_mean.push(m);
        t.q_saltation_sem.push(s);
    }
    t.saltation_fraction = t
        .q_creep_mean
        .iter()
        .zip(&t.q_saltation_mean)
        .map(|(&c, &s)| fraction(c, s))
        .collect();
    let u: Vec<f64> = points.iter().map(|p| p.0).collect();
    let onset: Vec<f64> = t
        .q_creep_mean
        .iter()
        .zip(&t.q_saltation_mean)
        .map(|(&c, &s)| onset_difference(c, s))
        .collect();
    let all: Vec<f64> = t
        .saltation_fraction
        .iter()
        .map(|f| f - ALL_SALTATING_FRACTION)
        .collect();
    t.saltation_onset_u_star = first_crossing(&u, &onset);
    t.all_saltating_u_star = first_crossing(&u, &all);
    t.saltation_onset_u_star_err = seed_error(points, |r| {
        let ((c, _), (s, _)) = value(r);
        onset_difference(c, s)
    });
    t.all_saltating_u_star_err = seed_error(points, |r| {
        let ((c, _), (s, _)) = value(r);
        fraction(c, s) - ALL_SALTATING_FRACTION
    });
    t
}

/// q_saltation − q_creep, the difference whose crossing is the saltation onset; NaN where
/// the flux is not positive, as for [`fraction`]: a bed at rest (both 0) has no split, and
/// its 0 − 0 must not read as "saltation has caught up" (it did, at the resting points
/// between a drifting u* = 0.05 and the threshold of a parabolic run).
fn onset_difference(creep: f64, saltation: f64) -> f64 {
    if creep + saltation > 0.0 {
        saltation - creep
    } else {
        f64::NAN
    }
}

/// q_saltation / (q_creep + q_saltation); NaN where the flux is not positive.
fn fraction(creep: f64, saltation: f64) -> f64 {
    let q = creep + saltation;
    if q > 0.0 {
        saltation / q
    } else {
        f64::NAN
    }
}

fn mean_sem(rs: &[&JobRecord], value: impl Fn(&JobRecord) -> (f64, f64)) -> (f64, f64) {
    let v: Vec<(f64, f64)> = rs
        .iter()
        .map(|r| value(r))
        .filter(|v| v.0.is_finite())
        .collect();
    match v.len() {
        0 => (f64::NAN, f64::NAN),
        1 => v[0],
        _ => {
            let m = stats::mean_sem(&v.iter().map(|x| x.0).collect::<Vec<_>>());
            (m.mean, m.sem)
        }
    }
}

/// First upward zero crossing of `d` over ascending `u` (module docs); NaN if none.
pub fn first_crossing(u: &[f64], d: &[f64]) -> f64 {
    let pts: Vec<(f64, f64)> = u
        .iter()
        .zip(d)
        .map(|(&u, &d)| (u, d))
        .filter(|p| p.1.is_finite())
        .collect();
    match pts.first() {
        Some(p) if p.1 < 0.0 => {}
        _ => return f64::NAN,
    }
    pts.windows(2)
        .find(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
        .map_or(f64::NAN, |w| {
            let ((u0, d0), (u1, d1)) = (w[0], w[1]);
            u0 + (u1 - u0) * (-d0) / (d1 - d0)
        })
}

/// Standard error of the crossings of each seed index's own curve of `d`.
fn seed_error(points: &[(f64, Vec<&JobRecord>)], d: impl Fn(&JobRecord) -> f64) -> f64 {
    let mut seeds: Vec<u32> = points
        .iter()
        .flat_map(|(_, rs)| rs.iter().map(|r| r.meta.seed_index))
        .collect();
    seeds.sort_unstable();
    seeds.dedup();
    let crossings: Vec<f64> = seeds
        .iter()
        .filter_map(|&k| {
            let (u, v): (Vec<f64>, Vec<f64>) = points
                .iter()
                .filter_map(|(u, rs)| {
                    rs.iter()
                        .find(|r| r.meta.seed_index == k)
                        .map(|r| (*u, d(r)))
                })
                .unzip();
            Some(first_crossing(&u, &v)).filter(|c| c.is_finite())
        })
        .collect();
    if crossings.len() < 2 {
        f64::NAN
    } else {
        stats::mean_sem(&crossings).sem
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_is_interpolated_between_the_grid_points_around_it() {
        let u = [1.0, 2.0, 4.0, 8.0];
        // −3 at 2, +1 at 4: a quarter of the way back from 4, at 3.5.
        assert_eq!(first_crossing(&u, &[-5.0, -3.0, 1.0, 2.0]), 3.5);
        // The first crossing counts, not a later one.
        assert_eq!(first_crossing(&u, &[-1.0, 1.0, -1.0, 1.0]), 1.5);
    }

    #[test]
    fn a_bed_at_rest_is_no_saltation_onset() {
        // A drifting bed (creep only), three resting points (no flux at all), then a
        // creeping bed that saltates from u* = 1.5 on: the onset is between 1 and 1.5.
        let (c, s) = (
            [1e-6, 0.0, 0.0, 0.0, 1.0, 2.0],
            [0.0, 0.0, 0.0, 0.0, 0.5, 4.0],
        );
        let u = [0.05, 0.06, 0.07, 0.08, 1.0, 1.5];
        let d: Vec<f64> = c
            .iter()
            .zip(&s)
            .map(|(&c, &s)| onset_difference(c, s))
            .collect();
        assert!(d[1..4].iter().all(|x| x.is_nan()));
        let onset = first_crossing(&u, &d);
        assert!(onset > 1.0 && onset < 1.5, "{onset}");
    }

    #[test]
    fn a_crossing_outside_the_grid_is_nan() {
        let u = [1.0, 2.0, 4.0];
        assert!(first_crossing(&u, &[-3.0, -2.0, -1.0]).is_nan());
        // Already past it at the smallest u*: it lies below the grid.
        assert!(first_crossing(&u, &[0.5, 1.0, 2.0]).is_nan());
        assert!(first_crossing(&u, &[f64::NAN, f64::NAN, f64::NAN]).is_nan());
    }
}
