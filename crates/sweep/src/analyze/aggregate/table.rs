//! The table `sweep aggregate` prints: per ensemble and u*, the statistics and the
//! stationarity test, the regime splits, bursts and threshold lines, the windows of bed
//! age, the fits; then the
//! headline figures. It computes nothing: every number comes from the [`Aggregate`].

use super::{range_text, Aggregate, FitAttempt};
use crate::analyze::{bed_age, bursts, fluid, regimes, stationarity};
use crate::define::Branch;
use crate::store::{self, EnsembleTable, Summary};

/// The printed table: per ensemble and u*, then the fits.
pub fn table(agg: &Aggregate) -> String {
    let mut out = String::new();
    let missing: usize = agg.not_done.values().sum();
    if missing > 0 {
        let states: Vec<String> = agg
            .not_done
            .iter()
            .map(|(s, n)| format!("{n} {s}"))
            .collect();
        out.push_str(&format!(
            "note: {missing} of {} jobs are not done ({}) and are left out (`sweep status` says why)\n",
            agg.summary.jobs_total,
            states.join(", ")
        ));
    }
    for e in &agg.summary.ensembles {
        // Run lengths only say something when the adaptive rule could shorten them.
        let adaptive = agg
            .records
            .iter()
            .any(|(j, r)| j.ensemble() == e.label && r.stop.adaptive);
        out.push_str(&format!("\n{}\n", e.label));
        out.push_str(&format!(
            "{:>8}  {:>12}  {:>10}  {:>5}  {:>10}  {:>10}  {:>9}",
            "u*", "q_mean", "q_sem", "seeds", "transient", "pdf peak v", "pdf out %"
        ));
        if adaptive {
            out.push_str(&format!("  {:>8}  {:>9}", "t_stop", "converged"));
        }
        out.push_str(&format!("  {:>12}", "steady"));
        out.push('\n');
        let bins = e.pdf_edges.len().saturating_sub(1);
        for i in 0..e.u_star.len() {
            let peak = pdf_peak(&e.pdf_edges, &e.pdf[i * bins..(i + 1) * bins]);
            out.push_str(&format!(
                "{:>8}  {:>12.5e}  {:>10.3e}  {:>5}  {:>10.2}  {:>10.2}  {:>9.2}",
                e.u_star[i],
                e.q_mean[i],
                e.q_sem[i],
                e.n_seeds[i],
                e.transient_mean[i],
                peak,
                100.0 * e.pdf_outside[i]
            ));
            if adaptive {
                let runs = agg.records.iter().filter(|(j, _)| {
                    j.ensemble() == e.label && j.u_star.to_bits() == e.u_star[i].to_bits()
                });
                out.push_str(&format!(
                    "  {:>8.1}  {:>9}",
                    e.t_stop_mean[i],
                    format!("{}/{}", e.n_converged[i], runs.count())
                ));
            }
            let ei = agg
                .summary
                .ensembles
                .iter()
                .position(|x| x.label == e.label)
                .unwrap_or(0);
            out.push_str(&format!(
                "  {:>12}",
                stationarity::cell(agg.summary.stationarity.as_ref(), ei, i, e.n_runs[i])
            ));
            out.push('\n');
        }
        if let Some(st) = &agg.summary.stationarity {
            out.push_str(&stationarity::legend(st));
        }
        out.push_str(&pdf_range_warning(e));
        out.push_str(&regimes_lines(e));
        out.push_str(&fluid::lines(e));
        out.push_str(&burst_line(&agg.summary, e));
        out.push_str(&threshold_line(&agg.summary, e));
        out.push_str(&bed_age::table::lines(
            agg.summary.bed_age.as_ref(),
            &e.label,
        ));
        out.push_str("fits (weighted by q_sem):\n");
        for a in agg.fits.iter().filter(|a| a.ensemble == e.label) {
            out.push_str(&fit_line(a));
            out.push_str(&fit_drift_line(agg, e, a));
        }
    }
    if agg.summary.ensembles.len() > 1 {
        out.push_str(&headline_lines(&agg.summary.headline));
    }
    out
}

/// One line on a branch ensemble's threshold (empty for any other ensemble): the mean
/// crossing over seeds with its error, the grid's half step, and the censored seeds.
fn threshold_line(sm: &Summary, e: &EnsembleTable) -> String {
    let Some(t) = sm.thresholds.iter().find(|t| t.ensemble == e.label) else {
        return String::new();
    };
    let what = match Branch::of_label(&e.label) {
        Some(Branch::Down) => "transport stops (down branch reaches q <= q_floor)",
        _ => "transport starts (up branch leaves q <= q_floor)",
    };
    format!(
        "threshold, {what}: u* = {:.4} +- {:.4} over {} seeds (grid half step {:.4}); \
         censored: {} across at the first point, {} never\n",
        t.u_star, t.u_star_err, t.crossed, t.half_step, t.censored_start, t.censored_end
    )
}

/// One line on the ensemble's bursts (empty without any): how many, in how many jobs,
/// the rule, and at each u* that has some the mean rate per t0 and the mean burst flux
/// (l0²/t0, [`bursts`]' module docs).
fn burst_line(sm: &Summary, e: &EnsembleTable) -> String {
    let Some(b) = &sm.bursts else {
        return String::new();
    };
    let mine: Vec<usize> = (0..sm.jobs.ensemble.len())
        .filter(|&k| sm.jobs.ensemble[k] == e.label)
        .collect();
    let count: u64 = mine.iter().map(|&k| b.jobs.count[k]).sum();
    if count == 0 {
        return String::new();
    }
    let with = mine.iter().filter(|&&k| b.jobs.count[k] > 0).count();
    let flagged = mine
        .iter()
        .filter(|&&k| b.jobs.intermittent[k] == 0)
        .count();
    let p = sm
        .ensembles
        .iter()
        .position(|x| x.label == e.label)
        .map(|i| &b.ensembles[i]);
    let rates: Vec<String> = p.map_or(Vec::new(), |p| {
        (0..e.u_star.len())
            .filter(|&i| p.count[i] > 0)
            .map(|i| {
                // The pooled count and time: for rare bursts the honest error is √count.
                let pooled = p
                    .time
                    .get(i)
                    .map_or(String::new(), |t| format!(" ({} in {t:.0} t0)", p.count[i]));
                let flux = p.burst_flux_mean.get(i).map_or(String::new(), |&m| {
                    format!(", flux {}", crate::quote::pm(m, p.burst_flux_sem[i]))
                });
                format!(
                    "{}: {}{pooled}{flux}",
                    e.u_star[i],
                    crate::quote::pm(p.rate_mean[i], p.rate_sem[i])
                )
            })
            .collect()
    });
    let left_out = if flagged > 0 {
        format!(", {flagged} not intermittent and left out")
    } else {
        String::new()
    };
    format!(
        "bursts ({}): {count} in {with} of {} jobs{left_out}; rate per t0 and burst flux (l0²/t0) at u* {}\n",
        bursts::rule_text(b),
        mine.len(),
        rates.join(", ")
    )
}

/// The headline figures of every ensemble, a line each (`headline` of summary.h5).
fn headline_lines(rows: &[store::HeadlineRow]) -> String {
    use crate::store::headline_col as col;
    let pm = |v: &[f64; 22], k: usize| crate::quote::pm(v[k], v[k + 1]);
    let mut out = String::from(
        "\nheadline (resting–moving grid u*; u_t, b shifted quadratic; u_t, n power law; q at the reference u*; ratio; hop onset by flux, by number):\n",
    );
    for r in rows {
        let v = &r.values;
        out.push_str(&format!(
            "{}\n  {}–{} | u_t {} b {} | u_t {} n {} | q({}) = {}, q({}) = {}, ratio {} | {} {}\n",
            r.ensemble,
            v[col::LAST_RESTING],
            v[col::FIRST_MOVING],
            pm(v, col::U_T_SHIFTED),
            pm(v, col::B_SHIFTED),
            pm(v, col::U_T_POWER),
            pm(v, col::N_POWER),
            v[col::Q_LOW],
            pm(v, col::Q_LOW + 1),
            v[col::Q_HIGH],
            pm(v, col::Q_HIGH + 1),
            pm(v, col::Q_RATIO),
            pm(v, col::HOP_ONSET),
            pm(v, col::HOP_ONSET_BY_NUMBER),
        ));
    }
    out
}

/// Share of the samples outside the PDF range above which the table warns (1 %).
pub const PDF_OUTSIDE_WARN: f64 = 0.01;

/// A line naming the u* whose PDFs miss more than [`PDF_OUTSIDE_WARN`] of the samples
/// (empty if none do).
pub fn pdf_range_warning(e: &EnsembleTable) -> String {
    let cut: Vec<String> = e
        .u_star
        .iter()
        .zip(&e.pdf_outside)
        .filter(|(_, &f)| f > PDF_OUTSIDE_WARN)
        .map(|(u, f)| format!("{u} ({:.1} %)", 100.0 * f))
        .collect();
    if cut.is_empty() {
        return String::new();
    }
    let (lo, hi) = (e.pdf_edges[0], e.pdf_edges[e.pdf_edges.len() - 1]);
    format!(
        "warning: the PDF range [{lo}, {hi}] l0/t0 misses more than 1 % of the samples at u* = {}: widen observe.pdf (v_min, v_max) to see them\n",
        cut.join(", ")
    )
}

/// The flux splits per u* (the lead criterion's first), each split's saltation share by
/// flux and by number, and the four u* each split defines.
fn regimes_lines(e: &EnsembleTable) -> String {
    let r = &e.regimes;
    let splits = regimes::splits(r, e.u_star.len());
    let Some((_, lead)) = splits.first() else {
        return String::new();
    };
    let mut out = format!(
        "regime split: {} (observe.regimes.criterion); saltation share by flux (q) and by number of moving grains (n):\n",
        if r.lead_criterion.is_empty() { "hop" } else { &r.lead_criterion }
    );
    out.push_str(&format!(
        "{:>8}  {:>12}  {:>12}",
        "u*", "q_creep", "q_saltation"
    ));
    for (name, _) in &splits {
        let short = name.split(':').next().unwrap_or(name);
        out.push_str(&format!(
            "  {:>10}  {:>10}",
            format!("{short:.6} q"),
            format!("{short:.6} n")
        ));
    }
    out.push_str(&format!("  {:>11}  {:>9}\n", "segregation", "top hits"));
    for i in 0..e.u_star.len() {
        out.push_str(&format!(
            "{:>8}  {:>12.4e}  {:>12.4e}",
            e.u_star[i], lead.q_creep_mean[i], lead.q_saltation_mean[i]
        ));
        for (_, t) in &splits {
            let n = t.share_mean.get(i).copied().unwrap_or(f64::NAN);
            out.push_str(&format!("  {:>10.3}  {:>10.3}", t.saltation_fraction[i], n));
        }
        out.push_str(&format!(
            "  {:>11.3}  {:>9.3}\n",
            r.segregation_mean[i], r.top_hits_mean[i]
        ));
    }
    for (name, t) in &splits {
        let at = |u: f64, err: f64, share: &[f64], level: f64| {
            if u.is_finite() {
                format!("u* = {u:.4} ± {err:.2}")
            } else {
                regimes::missing_crossing(&e.u_star, share, level)
            }
        };
        let (half, all) = (
            regimes::ONSET_BY_NUMBER_SHARE,
            regimes::ALL_SALTATING_FRACTION,
        );
        let f = &t.saltation_fraction;
        out.push_str(&format!(
            "{name}: by flux, onset {} and 90 % {}; by number, half {} and 90 % {}\n",
            at(
                t.saltation_onset_u_star,
                t.saltation_onset_u_star_err,
                f,
                0.5
            ),
            at(t.all_saltating_u_star, t.all_saltating_u_star_err, f, all),
            at(
                t.onset_by_number_u_star,
                t.onset_by_number_u_star_err,
                &t.share_mean,
                half
            ),
            at(
                t.all_by_number_u_star,
                t.all_by_number_u_star_err,
                &t.share_mean,
                all
            ),
        ));
    }
    out
}

fn pdf_peak(edges: &[f64], pdf: &[f64]) -> f64 {
    let best = pdf
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i);
    match best {
        Some(i) if pdf[i] > 0.0 => 0.5 * (edges[i] + edges[i + 1]),
        _ => f64::NAN,
    }
}

/// Under a fit, how many of its points are drifting (empty when none is).
fn fit_drift_line(agg: &Aggregate, e: &EnsembleTable, a: &FitAttempt) -> String {
    let (Some(st), Ok(_)) = (&agg.summary.stationarity, &a.result) else {
        return String::new();
    };
    let Some(ei) = agg
        .summary
        .ensembles
        .iter()
        .position(|x| x.label == e.label)
    else {
        return String::new();
    };
    let u: Vec<f64> = (0..e.u_star.len())
        .filter(|&i| e.q_mean[i].is_finite() && e.q_sem[i].is_finite())
        .filter(|&i| a.range.contains(e.u_star[i]))
        .map(|i| e.u_star[i])
        .collect();
    let n = stationarity::drifting_in(st, e, ei, &u);
    if n == 0 {
        return String::new();
    }
    format!(
        "      {n} of its {} points drifting (kept in the fit; their q_sat is the mean over a bed still changing)\n",
        u.len()
    )
}

pub(super) fn fit_line(a: &FitAttempt) -> String {
    let name = a.law.name();
    match &a.result {
        Ok(f) => {
            let params: Vec<String> = a
                .law
                .param_names()
                .iter()
                .zip(f.values.iter().zip(&f.stderr))
                .map(|(p, (v, s))| format!("{p} = {v:.4} ± {s:.2e}"))
                .collect();
            let mut line = format!(
                "  {name:18} {}: {}; chi2_red = {:.3}; fitted {} (u* in [{}, {}], {} points)\n",
                a.law.formula(),
                params.join(", "),
                f.chi2_red,
                range_text(a.range.lo(), a.range.hi()),
                f.u_star_min,
                f.u_star_max,
                f.n_points
            );
            if !f.flags.is_empty() {
                line.push_str(&format!(
                    "  {:18} FLAGGED, not a result: {}\n",
                    "",
                    f.flags.join("; ")
                ));
            }
            line
        }
        Err(e) => format!(
            "  {name:18} not fitted ({}): {e}\n",
            range_text(a.range.lo(), a.range.hi())
        ),
    }
}
