//! The statistics of each ensemble over its seeds, per u*: the mean saturated flux and
//! its standard error (the parent module's docs say which), the transient, run-length and
//! PDF means, and the q(t) series kept for the figures. The regime split's statistics are
//! [`crate::analyze::regimes`].

use crate::analyze::{fluid, regimes, stats};
use crate::define::SweepJob;
use crate::store::summary::FluxSeriesTable;
use crate::store::{EnsembleTable, JobRecord};
use anyhow::bail;
use std::collections::BTreeMap;

/// Groups records by ensemble, then by u* (ascending).
pub fn grouped(records: &[(SweepJob, JobRecord)]) -> BTreeMap<String, Vec<(f64, Vec<&JobRecord>)>> {
    let mut by: BTreeMap<String, Vec<(f64, Vec<&JobRecord>)>> = BTreeMap::new();
    for (j, r) in records {
        let points = by.entry(j.ensemble()).or_default();
        match points
            .iter_mut()
            .find(|(u, _)| u.to_bits() == j.u_star.to_bits())
        {
            Some((_, rs)) => rs.push(r),
            None => points.push((j.u_star, vec![r])),
        }
    }
    for points in by.values_mut() {
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, rs) in points.iter_mut() {
            rs.sort_by_key(|r| r.meta.seed_index);
        }
    }
    by
}

pub(super) fn ensembles(records: &[(SweepJob, JobRecord)]) -> anyhow::Result<Vec<EnsembleTable>> {
    grouped(records)
        .into_iter()
        .map(|(label, points)| ensemble(label, &points))
        .collect()
}

fn ensemble(label: String, points: &[(f64, Vec<&JobRecord>)]) -> anyhow::Result<EnsembleTable> {
    let edges = points[0].1[0].pdf_edges.clone();
    let mut t = EnsembleTable {
        label,
        u_star: Vec::new(),
        q_mean: Vec::new(),
        q_sem: Vec::new(),
        n_seeds: Vec::new(),
        transient_mean: Vec::new(),
        t_stop_mean: Vec::new(),
        n_converged: Vec::new(),
        n_runs: Vec::new(),
        pdf: Vec::new(),
        pdf_edges: edges,
        pdf_outside: Vec::new(),
        flux: flux_series(points),
        regimes: regimes::table(points),
        fluid: fluid::table(points),
    };
    for (u, rs) in points {
        if rs.iter().any(|r| r.pdf_edges != t.pdf_edges) {
            bail!(
                "ensemble {}: jobs have different PDF bins; cannot average",
                t.label
            );
        }
        let (mean, sem, n) = mean_sem(rs);
        t.u_star.push(*u);
        t.q_mean.push(mean);
        t.q_sem.push(sem);
        t.n_seeds.push(n as u64);
        t.transient_mean
            .push(stats::mean_finite(rs.iter().map(|r| r.transient_length)));
        t.t_stop_mean
            .push(stats::mean_finite(rs.iter().map(|r| r.stop.t_stop)));
        t.n_converged
            .push(rs.iter().filter(|r| r.stop.converged()).count() as u64);
        t.n_runs.push(rs.len() as u64);
        t.pdf_outside
            .push(stats::mean_finite(rs.iter().map(|r| r.pdf_outside)));
        let pdfs: Vec<&[f64]> = rs.iter().map(|r| r.pdf.as_slice()).collect();
        t.pdf.extend(stats::mean_vectors(
            &pdfs,
            t.pdf_edges.len().saturating_sub(1),
        ));
    }
    Ok(t)
}

/// The q(t) series the figures show per u*: the run of the lowest seed index, and the
/// mean over every run at that u* of q at the samples all of them have.
fn flux_series(points: &[(f64, Vec<&JobRecord>)]) -> FluxSeriesTable {
    let cols = points
        .iter()
        .map(|(_, rs)| rs[0].flux.t.len())
        .max()
        .unwrap_or(0);
    let mut f = FluxSeriesTable {
        cols,
        ..FluxSeriesTable::default()
    };
    let padded = |v: &[f64]| {
        let mut row = v.to_vec();
        row.resize(cols, f64::NAN);
        row
    };
    for (_, rs) in points {
        let first = rs[0];
        let n = rs.iter().map(|r| r.flux.q.len()).min().unwrap_or(0);
        let mean: Vec<f64> = (0..n)
            .map(|i| stats::mean(&rs.iter().map(|r| r.flux.q[i]).collect::<Vec<_>>()))
            .collect();
        f.first_seed.push(u64::from(first.meta.seed_index));
        f.t.extend(padded(&first.flux.t));
        f.q_first.extend(padded(&first.flux.q));
        f.n_first.push(first.flux.q.len() as u64);
        f.q_mean.extend(padded(&mean));
        f.n_mean.push(n as u64);
    }
    f
}

/// Mean, standard error and count of the finite saturated fluxes; with one seed, its
/// own batch-means error (see the module docs).
fn mean_sem(rs: &[&JobRecord]) -> (f64, f64, usize) {
    let finite: Vec<&JobRecord> = rs.iter().copied().filter(|r| r.q_sat.is_finite()).collect();
    let qs: Vec<f64> = finite.iter().map(|r| r.q_sat).collect();
    match qs.len() {
        0 => (f64::NAN, f64::NAN, 0),
        1 => (qs[0], finite[0].q_sat_stderr, 1),
        n => {
            let m = stats::mean_sem(&qs);
            (m.mean, m.sem, n)
        }
    }
}
