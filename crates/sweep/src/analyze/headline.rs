//! The headline figures of each ensemble, one row apiece: where the bed starts to move on
//! the grid, the fitted threshold and shape of the shifted quadratic and the free power
//! law, the flux at two reference u* and their ratio, and the hop split's saltation
//! onsets. What a reader compares first between two readings of the model, and what
//! `sensitivity_<profile>` draws.
//!
//! Computed from the ensembles and fits alone (no job file), so a committed summary holds
//! everything it needs. The statistics themselves (means, fits, crossings) are computed
//! elsewhere; this module picks and combines them.

use crate::define::expand::label_profile;
use crate::laws::Law;
use crate::store::{headline_col as col, EnsembleTable, FitRecord, HeadlineRow};

/// Mean saturated flux (l0²/t0) from which a grid point counts as moving: above the
/// resting bed's rattle (≤ 10⁻³ under the production preset) and below the smallest flux
/// of a bed that moves on its own (≈ 0.1 at the log threshold).
pub const MOVING_Q: f64 = 0.05;

/// The two u* the flux is quoted at, per profile, both in the saltation regime with a
/// ratio of 4: log 5 and 20 (issue 26's q(20)/q(5)), parabolic 0.5 and 2.
pub fn reference_u_stars(profile: &str) -> (f64, f64) {
    match profile {
        "parabolic" => (0.5, 2.0),
        _ => (5.0, 20.0),
    }
}

/// Each profile's lead ensemble: the one labelled by the profile alone (no `vary`
/// values), else the profile's first.
pub fn lead_ensembles(ensembles: &[EnsembleTable]) -> Vec<&EnsembleTable> {
    let mut leads: Vec<&EnsembleTable> = Vec::new();
    for e in ensembles {
        let profile = label_profile(&e.label);
        match leads
            .iter_mut()
            .find(|l| label_profile(&l.label) == profile)
        {
            Some(l) if e.label == profile => *l = e,
            Some(_) => {}
            None => leads.push(e),
        }
    }
    leads
}

/// Index of the lowest grid u* whose mean flux reaches [`MOVING_Q`].
pub fn first_moving(e: &EnsembleTable) -> Option<usize> {
    e.q_mean.iter().position(|&q| q >= MOVING_Q)
}

/// One row per ensemble, in the ensembles' order.
pub fn rows(ensembles: &[EnsembleTable], fits: &[FitRecord]) -> Vec<HeadlineRow> {
    ensembles.iter().map(|e| row(e, fits)).collect()
}

fn row(e: &EnsembleTable, fits: &[FitRecord]) -> HeadlineRow {
    let mut v = [f64::NAN; 22];
    if let Some(i) = first_moving(e) {
        v[col::FIRST_MOVING] = e.u_star[i];
        if i > 0 {
            v[col::LAST_RESTING] = e.u_star[i - 1];
        }
    }
    // A fit flagged as no result (outside its law's domain) gives no headline figure.
    let param = |law: Law, k: usize| {
        fits.iter()
            .find(|f| f.ensemble == e.label && f.law == law.name() && !f.flagged())
            .map_or((f64::NAN, f64::NAN), |f| (f.values[k], f.stderr[k]))
    };
    for (at, law, k) in [
        (col::U_T_SHIFTED, Law::QuadraticShifted, 1),
        (col::B_SHIFTED, Law::QuadraticShifted, 2),
        (col::U_T_POWER, Law::Power, 1),
        (col::N_POWER, Law::Power, 2),
    ] {
        (v[at], v[at + 1]) = param(law, k);
    }
    let (lo, hi) = reference_u_stars(label_profile(&e.label));
    let low = flux_at(e, lo);
    let high = flux_at(e, hi);
    (v[col::Q_LOW], v[col::Q_LOW + 1], v[col::Q_LOW + 2]) = (lo, low.0, low.1);
    (v[col::Q_HIGH], v[col::Q_HIGH + 1], v[col::Q_HIGH + 2]) = (hi, high.0, high.1);
    (v[col::Q_RATIO], v[col::Q_RATIO + 1]) = ratio(high, low);
    let hop = e.regimes.split(sediment_core::SplitCriterion::Hop);
    (v[col::HOP_ONSET], v[col::HOP_ONSET + 1]) =
        (hop.saltation_onset_u_star, hop.saltation_onset_u_star_err);
    (v[col::HOP_ONSET_BY_NUMBER], v[col::HOP_ONSET_BY_NUMBER + 1]) =
        (hop.onset_by_number_u_star, hop.onset_by_number_u_star_err);
    HeadlineRow {
        ensemble: e.label.clone(),
        values: v,
    }
}

/// Mean flux and its error at a grid u* (NaN: not on the grid).
fn flux_at(e: &EnsembleTable, u_star: f64) -> (f64, f64) {
    e.u_star
        .iter()
        .position(|&u| u == u_star)
        .map_or((f64::NAN, f64::NAN), |i| (e.q_mean[i], e.q_sem[i]))
}

/// a / b with the independent errors propagated to first order.
fn ratio(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let r = a.0 / b.0;
    (
        r,
        r.abs() * ((a.1 / a.0).powi(2) + (b.1 / b.0).powi(2)).sqrt(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::store::{RegimesTable, SplitTable};

    fn ensemble(label: &str, u: &[f64], q: &[f64]) -> EnsembleTable {
        let mut e = crate::store::schema_tests::summary().ensembles[0].clone();
        e.label = label.into();
        e.u_star = u.to_vec();
        e.q_mean = q.to_vec();
        e.q_sem = q.iter().map(|q| q * 0.01).collect();
        let mut splits: [SplitTable; 3] = Default::default();
        splits[sediment_core::SplitCriterion::Hop.index()] = SplitTable {
            saltation_onset_u_star: 2.5,
            saltation_onset_u_star_err: 0.1,
            ..SplitTable::default()
        };
        e.regimes = RegimesTable {
            splits,
            ..RegimesTable::default()
        };
        e
    }

    fn fit(ensemble: &str, law: Law, values: &[f64]) -> FitRecord {
        FitRecord {
            ensemble: ensemble.into(),
            law: law.name().into(),
            formula: law.formula().into(),
            params: law.param_names().iter().map(|p| p.to_string()).collect(),
            values: values.to_vec(),
            stderr: values.iter().map(|v| v / 100.0).collect(),
            chi2_red: 1.0,
            dof: 3,
            n_points: 6,
            u_star_min: 1.0,
            u_star_max: 5.0,
            requested_u_star_min: f64::NEG_INFINITY,
            requested_u_star_max: 5.0,
            flag: Some(String::new()),
        }
    }

    #[test]
    fn a_row_picks_the_bracket_the_fits_the_reference_fluxes_and_the_onsets() {
        let e = ensemble(
            "log;fluid.y0=1",
            &[1.0, 1.5, 2.0, 5.0, 20.0],
            &[0.0, 0.01, 0.3, 40.0, 400.0],
        );
        let fits = [
            fit("log;fluid.y0=1", Law::QuadraticShifted, &[2.0, 1.6, 0.5]),
            fit("log;fluid.y0=1", Law::Power, &[3.0, 1.7, 1.2]),
            fit("log", Law::Power, &[9.0, 9.0, 9.0]),
        ];
        let r = &rows(&[e], &fits)[0];
        let v = r.values;
        assert_eq!((v[col::LAST_RESTING], v[col::FIRST_MOVING]), (1.5, 2.0));
        assert_eq!((v[col::U_T_SHIFTED], v[col::B_SHIFTED]), (1.6, 0.5));
        assert_eq!(
            (v[col::U_T_POWER], v[col::N_POWER], v[col::N_POWER + 1]),
            (1.7, 1.2, 0.012)
        );
        assert_eq!((v[col::Q_LOW], v[col::Q_LOW + 1]), (5.0, 40.0));
        assert_eq!((v[col::Q_HIGH], v[col::Q_HIGH + 1]), (20.0, 400.0));
        assert_eq!(v[col::Q_RATIO], 10.0);
        // 1 % on each flux: sqrt(2) % on the ratio.
        assert!((v[col::Q_RATIO + 1] - 10.0 * 2e-4f64.sqrt()).abs() < 1e-12);
        assert_eq!((v[col::HOP_ONSET], v[col::HOP_ONSET + 1]), (2.5, 0.1));
        assert!(v[col::HOP_ONSET_BY_NUMBER].is_nan());
    }

    #[test]
    fn the_lead_ensemble_is_the_base_one_else_the_first_of_its_profile() {
        let e = |label: &str| EnsembleTable {
            label: label.into(),
            ..crate::store::schema_tests::summary().ensembles[0].clone()
        };
        let all = [
            e("log;drag.cd_rho=0.2"),
            e("log"),
            e("parabolic;fluid.y0=1"),
            e("parabolic;fluid.y0=2"),
        ];
        let leads: Vec<&str> = lead_ensembles(&all)
            .iter()
            .map(|e| e.label.as_str())
            .collect();
        assert_eq!(leads, ["log", "parabolic;fluid.y0=1"]);
    }

    #[test]
    fn a_flagged_fit_gives_no_headline_figure_and_an_unchecked_one_still_does() {
        let e = ensemble("log", &[1.0, 2.0, 5.0], &[0.0, 0.3, 40.0]);
        let mut power = fit("log", Law::Power, &[3.0, -0.096, 2.0]);
        power.flag = Some("u_t = -0.096 < 0".into());
        let mut shifted = fit("log", Law::QuadraticShifted, &[2.0, 1.6, 0.5]);
        shifted.flag = None; // a summary aggregated before the check
        let v = rows(&[e], &[power, shifted])[0].values;
        assert!(v[col::U_T_POWER].is_nan() && v[col::N_POWER + 1].is_nan());
        assert_eq!((v[col::U_T_SHIFTED], v[col::B_SHIFTED]), (1.6, 0.5));
    }

    #[test]
    fn missing_points_and_fits_are_nan_not_a_guess() {
        let e = ensemble("parabolic", &[0.05, 0.1, 1.0], &[0.1, 0.2, 3.0]);
        let v = rows(&[e], &[])[0].values;
        assert_eq!(v[col::FIRST_MOVING], 0.05);
        assert!(
            v[col::LAST_RESTING].is_nan(),
            "the first point already moves"
        );
        assert!(v[col::U_T_SHIFTED].is_nan() && v[col::N_POWER].is_nan());
        assert_eq!(v[col::Q_LOW], 0.5);
        assert!(v[col::Q_LOW + 1].is_nan() && v[col::Q_RATIO].is_nan());
    }
}
