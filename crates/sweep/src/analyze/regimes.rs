//! The flux splits across u*: per u*, statistics over seeds of the steady creep and
//! saltation fluxes of each of the three splits (contact-free flights, hops from the bed,
//! grains faster than the velocity PDF's interior minimum, each the same way), the
//! segregation index, the top-wall hits and the hop classes' height densities; and the
//! four u* each split defines, two by flux — the saltation onset (q_saltation first equals
//! q_creep) and the u* where 90 % of the flux is saltation — and two by number — where
//! half, and where 90 %, of the moving grains saltate.
//!
//! **Flux and number answer different questions.** Fast grains carry most of the flux as
//! soon as a few exist, so the onset by flux says where saltation dominates transport,
//! the onset by number where it dominates what one sees of the grains (a movie, the PDF's
//! slow peak).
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
use sediment_core::SplitCriterion;

/// Saltation fraction at which "all" the flux (or the moving grains) counts as saltation.
pub const ALL_SALTATING_FRACTION: f64 = 0.9;

/// Share of the moving grains at which saltation sets in by number.
pub const ONSET_BY_NUMBER_SHARE: f64 = 0.5;

/// A split's name in figures and text.
pub fn label(c: SplitCriterion) -> &'static str {
    match c {
        SplitCriterion::Hop => "hops",
        SplitCriterion::FreeFlight => "contact-free flights",
        SplitCriterion::Pdf => "PDF: faster than its minimum",
    }
}

/// The splits an ensemble holds, the lead criterion's first, each with its
/// [`label`]: the hop split, the velocity-PDF split, the contact-free flights' (a split
/// is left out where its table is empty, as in a summary aggregated before it).
pub fn splits(r: &RegimesTable, n_u: usize) -> Vec<(&'static str, &SplitTable)> {
    use SplitCriterion::*;
    let order = if r.lead_criterion == FreeFlight.name() {
        [FreeFlight, Hop, Pdf]
    } else {
        [Hop, Pdf, FreeFlight]
    };
    order
        .into_iter()
        .map(|c| (label(c), r.split(c)))
        .filter(|(_, t)| t.q_creep_mean.len() == n_u && n_u > 0)
        .collect()
}

/// The regimes table of one ensemble from its points (u* ascending, records per u*).
pub fn table(points: &[(f64, Vec<&JobRecord>)]) -> RegimesTable {
    let mut t = RegimesTable {
        splits: SplitCriterion::ALL.map(|c| split(points, c)),
        lead_criterion: points
            .iter()
            .flat_map(|(_, rs)| rs.iter())
            .map(|r| r.regimes.lead_criterion.clone())
            .find(|c| !c.is_empty())
            .unwrap_or_default(),
        ..RegimesTable::default()
    };
    heights(points, &mut t);
    grain_stress(points, &mut t);
    for (_, rs) in points {
        let (m, s) = mean_sem(rs, |r| {
            (r.segregation_index_sat, r.segregation_index_sat_stderr)
        });
        t.segregation_mean.push(m);
        t.segregation_sem.push(s);
        t.top_hits_mean.push(stats::mean_finite(
            rs.iter().map(|r| r.regimes.top_hits_per_t0),
        ));
        let (m, s) = mean_sem(rs, |r| (r.bed_surface_steady, f64::NAN));
        t.bed_surface_mean.push(m);
        t.bed_surface_sem.push(s);
    }
    t
}

/// The hop classes' densities and the height-resolved PDF, averaged over seeds per u*
/// where every job has them on the same bins.
fn heights(points: &[(f64, Vec<&JobRecord>)], t: &mut RegimesTable) {
    let all = || points.iter().flat_map(|(_, rs)| rs.iter());
    let Some(first) = all().next() else { return };
    let edges = first.profile_y_edges.clone();
    let bins = edges.len().saturating_sub(1);
    let same_bins = all().all(|r| r.profile_y_edges == edges);
    let densities = |r: &JobRecord| {
        let h = &r.regimes.hop;
        [
            h.density_rest.clone(),
            h.density_creep.clone(),
            h.density_saltation.clone(),
        ]
    };
    if bins > 0 && same_bins && all().all(|r| densities(r).iter().all(|d| d.len() == bins)) {
        t.density_y_edges = edges;
        for c in 0..3 {
            for (_, rs) in points {
                let d: Vec<[Vec<f64>; 3]> = rs.iter().map(|r| densities(r)).collect();
                let v: Vec<&[f64]> = d.iter().map(|d| d[c].as_slice()).collect();
                t.hop_density[c].extend(stats::mean_vectors(&v, bins));
            }
        }
    }
    let h_edges = first.pdf_height_edges.clone();
    let cells = first.pdf_by_height.len();
    let one_height = h_edges.len() <= 2;
    if !one_height && all().all(|r| r.pdf_height_edges == h_edges && r.pdf_by_height.len() == cells)
    {
        t.pdf_height_edges = h_edges;
        for (_, rs) in points {
            let v: Vec<&[f64]> = rs.iter().map(|r| r.pdf_by_height.as_slice()).collect();
            t.pdf_by_height.extend(stats::mean_vectors(&v, cells));
        }
    }
}

/// τ_g(y) per u*: mean and standard error over the seeds where every job has it on the
/// same bins (one seed: its own batch-means error).
fn grain_stress(points: &[(f64, Vec<&JobRecord>)], t: &mut RegimesTable) {
    let all = || points.iter().flat_map(|(_, rs)| rs.iter());
    let Some(edges) = all()
        .next()
        .and_then(|r| r.grain_stress.as_ref())
        .map(|g| &g.y_edges)
    else {
        return;
    };
    let bins = edges.len().saturating_sub(1);
    let same = all().all(|r| r.grain_stress.as_ref().is_some_and(|g| &g.y_edges == edges));
    if bins == 0 || !same {
        return;
    }
    t.grain_stress_y_edges = edges.clone();
    for (_, rs) in points {
        for b in 0..bins {
            let (m, s) = mean_sem(rs, |r| {
                let g = r.grain_stress.as_ref().expect("checked above");
                (g.tau[b], g.tau_stderr[b])
            });
            t.grain_stress_tau.push(m);
            t.grain_stress_tau_sem.push(s);
        }
    }
}

/// A job's steady (creep, saltation) under criterion `c`, each as (value, per-run error).
fn steady_of(r: &JobRecord, c: SplitCriterion) -> ((f64, f64), (f64, f64)) {
    let s = r.regimes.split(c);
    (
        (s.q_creep_sat, s.q_creep_sat_stderr),
        (s.q_saltation_sat, s.q_saltation_sat_stderr),
    )
}

fn split(points: &[(f64, Vec<&JobRecord>)], c: SplitCriterion) -> SplitTable {
    let value = |r: &JobRecord| steady_of(r, c);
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
    by_number(points, |r| r.regimes.split(c).saltating_share, &mut t);
    t
}

/// The split by number: the share of the moving grains that saltate, and where it
/// crosses one half and 90 %.
fn by_number(
    points: &[(f64, Vec<&JobRecord>)],
    share: impl Fn(&JobRecord) -> f64,
    t: &mut SplitTable,
) {
    for (_, rs) in points {
        let (m, s) = mean_sem(rs, |r| (share(r), f64::NAN));
        t.share_mean.push(m);
        t.share_sem.push(s);
    }
    let u: Vec<f64> = points.iter().map(|p| p.0).collect();
    let less = |level: f64| -> Vec<f64> { t.share_mean.iter().map(|f| f - level).collect() };
    t.onset_by_number_u_star = first_crossing(&u, &less(ONSET_BY_NUMBER_SHARE));
    t.all_by_number_u_star = first_crossing(&u, &less(ALL_SALTATING_FRACTION));
    t.onset_by_number_u_star_err = seed_error(points, |r| share(r) - ONSET_BY_NUMBER_SHARE);
    t.all_by_number_u_star_err = seed_error(points, |r| share(r) - ALL_SALTATING_FRACTION);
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
    stats::over_seeds(rs.iter().map(|r| value(r)))
}

/// Why a crossing of `level` by `share` (per u*, ascending) is NaN, in words: no value
/// at all, already above it at the first u* that has one (the crossing lies below it), or
/// never reached (with the highest value and where).
pub fn missing_crossing(u: &[f64], share: &[f64], level: f64) -> String {
    let pts: Vec<(f64, f64)> = u
        .iter()
        .zip(share)
        .map(|(&u, &s)| (u, s))
        .filter(|p| p.1.is_finite())
        .collect();
    match pts.first() {
        None => "no value".into(),
        Some(&(u0, s0)) if s0 >= level => format!("≤ {u0} (first u* with a value, {s0:.2})"),
        Some(_) => {
            let (u_max, s_max) = pts
                .iter()
                .copied()
                .fold(
                    (f64::NAN, f64::NEG_INFINITY),
                    |a, p| if p.1 > a.1 { p } else { a },
                );
            format!("not reached (at most {s_max:.2}, at u* = {u_max})")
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
